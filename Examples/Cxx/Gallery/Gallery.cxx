// SPDX-License-Identifier: BSD-3-Clause
// Renders the example gallery: a few surfaces, each as a halftone line drawing and
// as a cross-hatched stroke-map drawing, written as PNG files.
//
//   vtkHatchingGallery <output folder> [bunny.obj]
//
// Without a bunny file the Stanford bunny of Debian's glmark2-data package is used
// when it is installed (/usr/share/glmark2/models/bunny.obj).
#include "RegionFigures.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDirectory.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPNGWriter.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricRandomHills.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkWindowToImageFilter.h"

#include <fstream>
#include <iostream>
#include <string>

namespace
{
struct Subject
{
  std::string Name;
  vtkSmartPointer<vtkAlgorithm> Source;
  int Coordinates; // vtkHatchingStyle::CoordinateModeType
  double Azimuth;
  double Elevation;
  double Zoom;
};

void Render(const Subject& subject, bool strokeMap, const std::string& folder)
{
  vtkNew<vtkHatchingPolyDataMapper> mapper;
  mapper->SetInputConnection(subject.Source->GetOutputPort());
  mapper->GetStyle()->SetCoordinateMode(subject.Coordinates);
  if (strokeMap)
  {
    mapper->GetStyle()->SetModeToStrokeMap(); // the default cross-hatching map
  }
  else
  {
    mapper->GetStyle()->SetModeToHalftone();
    mapper->GetStyle()->SetScreenToLine();
  }

  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(30.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0); // paper
  renderer->AddActor(actor);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(subject.Azimuth);
  renderer->GetActiveCamera()->Elevation(subject.Elevation);
  renderer->GetActiveCamera()->OrthogonalizeViewUp();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(subject.Zoom);

  // a key light from the upper left instead of the headlight
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(-1.0, 1.0, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(light);

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  const std::string path =
    folder + "/" + subject.Name + (strokeMap ? "-strokemap" : "-halftone") + ".png";
  writer->SetFileName(path.c_str());
  writer->Write();
  std::cout << "wrote " << path << std::endl;
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: " << argv[0] << " <output folder> [bunny.obj]" << std::endl;
    return 2;
  }
  const std::string folder = argv[1];
  if (!vtkDirectory::MakeDirectory(folder.c_str()))
  {
    std::cerr << "cannot create the folder " << folder << std::endl;
    return 1;
  }
  std::string bunnyPath = argc > 2 ? argv[2] : "/usr/share/glmark2/models/bunny.obj";

  std::vector<Subject> subjects;

  // a sphere with its own texture coordinates, poles up
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(128);
  sphere->SetPhiResolution(64);
  vtkNew<vtkTransform> poleUp;
  poleUp->RotateX(-90.0);
  vtkNew<vtkTransformFilter> sphereUp;
  sphereUp->SetInputConnection(sphere->GetOutputPort());
  sphereUp->SetTransform(poleUp);
  subjects.push_back({ "sphere", sphereUp, vtkHatchingStyle::TextureCoordinates, 0.0, 0.0, 1.4 });

  // a synthetic surface: random hills, a terrain-like height field with its own
  // texture coordinates, seen from above at an angle
  vtkNew<vtkParametricRandomHills> hills;
  hills->SetRandomSeed(5);
  hills->SetNumberOfHills(16);
  hills->AllowRandomGenerationOn();
  vtkNew<vtkParametricFunctionSource> hillsSource;
  hillsSource->SetParametricFunction(hills);
  hillsSource->SetUResolution(160);
  hillsSource->SetVResolution(160);
  hillsSource->GenerateTextureCoordinatesOn();
  hillsSource->SetScalarModeToNone();
  subjects.push_back(
    { "hills", hillsSource, vtkHatchingStyle::TextureCoordinates, 0.0, -55.0, 1.15 });

  // the bunny has neither normals nor texture coordinates: compute normals and place
  // the strokes in object space (triplanar), which needs no coordinates at all
  if (std::ifstream(bunnyPath).good())
  {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(bunnyPath.c_str());
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(reader->GetOutputPort());
    normals->SplittingOff();
    subjects.push_back({ "bunny", normals, vtkHatchingStyle::ObjectSpace, 0.0, 0.0, 1.4 });
  }
  else
  {
    std::cout << "no bunny at " << bunnyPath
              << " (apt-get install glmark2-data); drawing the others" << std::endl;
  }

  for (const Subject& subject : subjects)
  {
    Render(subject, false, folder);
    Render(subject, true, folder);
  }
  RenderRegionFigures(folder); // a pattern per region: RegionFigures.cxx
  return 0;
}
