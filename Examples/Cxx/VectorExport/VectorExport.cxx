// SPDX-License-Identifier: BSD-3-Clause
// Writes a hatched, outlined figure as vector files: every stroke and outline a filled
// path in SVG and PDF (vtkHatchingVectorExporter), and the window's own picture as PNG
// to compare them with.
//
//   vtkHatchingVectorExport [output prefix] [bunny.obj]
//
// writes <prefix>.svg, <prefix>.pdf and <prefix>.png (default prefix: figure). The
// subject is the Stanford bunny of glmark2-data (/usr/share/glmark2/models/bunny.obj,
// strokes placed in object space) when it is there, else a torus.
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingVectorExporter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPNGWriter.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const std::string prefix = argc > 1 ? argv[1] : "figure";
  const std::string bunny = argc > 2 ? argv[2] : "/usr/share/glmark2/models/bunny.obj";

  vtkNew<vtkHatchingPolyDataMapper> mapper;
  vtkNew<vtkOBJReader> reader;
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkParametricFunctionSource> torusSource;
  vtkNew<vtkPolyDataNormals> normals;
  normals->SplittingOff();
  if (std::ifstream(bunny).good())
  {
    reader->SetFileName(bunny.c_str());
    normals->SetInputConnection(reader->GetOutputPort());
  }
  else
  {
    std::cout << "no " << bunny << " (apt-get install glmark2-data): a torus instead" << std::endl;
    torusSource->SetParametricFunction(torus);
    normals->SetInputConnection(torusSource->GetOutputPort());
  }
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->GetStyle()->SetCoordinateModeToObjectSpace(); // no texture coordinates needed
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(30.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  vtkNew<vtkLight> light; // a key light from the upper left
  light->SetLightTypeToCameraLight();
  light->SetPosition(-1.0, 1.0, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(light);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
  vtkHatchingOutlinePass::Install(renderer)->SetWidth(1.5);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(800, 800);
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->SetFileName((prefix + ".png").c_str());
  png->Write();

  vtkNew<vtkHatchingVectorExporter> exporter;
  exporter->SetRenderWindow(window);
  for (const char* extension : { ".svg", ".pdf" })
  {
    const std::string file = prefix + extension;
    exporter->SetFileName(file.c_str());
    exporter->Write();
    if (!exporter->GetWritten())
    {
      return EXIT_FAILURE;
    }
    std::cout << "wrote " << file << ": " << exporter->GetNumberOfPaths() << " outlines, "
              << exporter->GetNumberOfPoints() << " points" << std::endl;
  }
  std::cout << "wrote " << prefix << ".png (the window)" << std::endl;
  return EXIT_SUCCESS;
}
