// SPDX-License-Identifier: BSD-3-Clause
// Writes a hatched, outlined figure as an A5 page at 300 dpi (1749 x 2481 pixels, a
// 583 x 827 window saved at magnification 3), with the stroke sizes stated in points:
// the halftone period is 4 points (1.4 mm) on paper whatever the magnification.
//
//   vtkHatchingPrintExport [output.png] [dpi]
//
// The window is rendered offscreen; the picture is saved in tiles by
// vtkHatchingWindowToImageFilter, which keeps the screen-space strokes seamless and
// scales stroke sizes and outline widths for the print.
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingWindowToImageFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTexturedSphereSource.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const std::string output = argc > 1 ? argv[1] : "print-a5.png";
  const double dpi = argc > 2 ? std::atof(argv[2]) : 300.0;
  if (!(dpi >= 10.0 && dpi <= 10000.0))
  {
    std::cerr << "dpi must be between 10 and 10000, not " << (argc > 2 ? argv[2] : "") << "\n";
    return 1;
  }
  // A5 is 148 x 210 mm; the window is a third of the page in pixels
  const int magnification = 3;
  const int page[2] = { static_cast<int>(std::ceil(148.0 / 25.4 * dpi)),
    static_cast<int>(std::ceil(210.0 / 25.4 * dpi)) };
  const int size[2] = { (page[0] + magnification - 1) / magnification,
    (page[1] + magnification - 1) / magnification };

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(size[0], size[1]);
  window->AddRenderer(renderer);

  // one style for the curved objects: stroke map, in points at print time
  vtkNew<vtkHatchingStyle> style;
  style->SetStrokeScale(0.5);

  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(48);
  vtkNew<vtkHatchingPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  sphereMapper->SetStyle(style);
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  sphereActor->SetPosition(-0.6, 1.3, 0);
  sphereActor->SetScale(1.4);
  sphereActor->RotateX(-90);
  renderer->AddActor(sphereActor);

  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.35);
  vtkNew<vtkParametricFunctionSource> torusSource;
  torusSource->SetParametricFunction(torus);
  torusSource->SetUResolution(120);
  torusSource->SetVResolution(48);
  torusSource->GenerateTextureCoordinatesOn();
  torusSource->SetScalarModeToNone();
  vtkNew<vtkHatchingPolyDataMapper> torusMapper;
  torusMapper->SetInputConnection(torusSource->GetOutputPort());
  torusMapper->GetStyle()->SetModeToHalftone();
  torusMapper->GetStyle()->SetStrokeScale(0.5);
  vtkNew<vtkActor> torusActor;
  torusActor->SetMapper(torusMapper);
  torusActor->RotateX(65);
  torusActor->SetPosition(0.4, -0.6, 0);
  renderer->AddActor(torusActor);

  // a cube hatched in screen space (fixed to the paper): the pattern a tiled export
  // would break without the tile offset
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkHatchingPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  cubeMapper->GetStyle()->SetModeToHalftone();
  cubeMapper->GetStyle()->SetCoordinateModeToScreenSpace();
  cubeMapper->GetStyle()->SetAngle(30);
  cubeMapper->GetStyle()->SetStrokeScale(0.5);
  vtkNew<vtkActor> cubeActor;
  cubeActor->SetMapper(cubeMapper);
  cubeActor->RotateX(25);
  cubeActor->RotateY(35);
  cubeActor->SetPosition(0.1, -2.5, 0);
  renderer->AddActor(cubeActor);

  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetPosition(-1, 1, 1);
  key->SetFocalPoint(0, 0, 0);
  renderer->AddLight(key);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, -0.5, 11);
  camera->SetFocalPoint(0, -0.5, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange();

  // contours, 1 point wide on paper
  vtkHatchingOutlinePass::Install(renderer)->SetWidth(1.0);
  window->Render();

  vtkNew<vtkHatchingWindowToImageFilter> print;
  print->SetInput(window);
  print->SetScale(magnification);
  print->SetStrokeUnitsToPoints();
  print->SetDPI(dpi);
  print->SetInputBufferTypeToRGB();
  print->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(print->GetOutputPort());
  writer->SetFileName(output.c_str());
  writer->Write();

  int dims[3];
  print->GetOutput()->GetDimensions(dims);
  std::cout << "wrote " << output << ": " << dims[0] << " x " << dims[1] << " pixels, A5 at "
            << dims[0] / (148.0 / 25.4) << " dpi\n";
  renderer->GetPass()->ReleaseGraphicsResources(window);
  return dims[0] == size[0] * magnification && dims[1] == size[1] * magnification ? 0 : 1;
}
