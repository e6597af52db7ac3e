// SPDX-License-Identifier: BSD-3-Clause
// Renders the example gallery: a few surfaces, each as a halftone line drawing and
// as a cross-hatched stroke-map drawing, written as PNG files.
//
//   vtkHatchingGallery <output folder> [bunny.obj [ch2bet.nii.gz]]
//
// Real data from Debian packages, drawn when installed: the Stanford bunny of
// glmark2-data (/usr/share/glmark2/models/bunny.obj, the default look of a mesh
// without texture coordinates: strokes along its lines of curvature) and the
// brain of mricron-data (/usr/share/mricron/templates/ch2bet.nii.gz, strokes along
// its principal curvature directions; brain-local-*.png: the same with the earlier,
// locally smoothed field). A synthetic field (an isosurface of
// vtkRTAnalyticSource toned by a second scalar) comes with its hatched legend.
#include "RegionFigures.h"
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingLegendActor.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkActor.h"
#include "vtkArrayCalculator.h"
#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkDirectory.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageResample.h"
#include "vtkImageShrink3D.h"
#include "vtkLight.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPNGWriter.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricRandomHills.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkWindowToImageFilter.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
struct Subject
{
  Subject(const std::string& name, vtkAlgorithm* source, int coordinates, double azimuth,
    double elevation, double zoom)
    : Name(name)
    , Source(source)
    , Coordinates(coordinates)
    , Azimuth(azimuth)
    , Elevation(elevation)
    , Zoom(zoom)
  {
  }
  std::string Name;
  vtkSmartPointer<vtkAlgorithm> Source;
  int Coordinates; // vtkHatchingStyle::CoordinateModeType
  double Azimuth;
  double Elevation;
  double Zoom;
  // of the halftone screen (45 on the brain's field: its lines read the folds best);
  // the stroke map is drawn at 0, which on curvature coordinates follows u and v
  double HalftoneAngle = 0.0;
  double StrokeScale = 1.0; // of the pattern
  // the stroke map's input, when not Source: curvature coordinates whose seams jump by
  // whole periods of the pattern at Angle 0 (the halftone's at 45 are sqrt(2) times those)
  vtkSmartPointer<vtkAlgorithm> StrokeMapSource;
  // tone from data, with a legend
  std::string ToneArray;
  vtkSmartPointer<vtkPiecewiseFunction> ToneFunction;
  std::string LegendTitle;
  // where the camera looks from (a direction from the centre) and its view up, when
  // not the default view down -z
  double ViewFrom[3] = { 0.0, 0.0, 0.0 };
  double ViewUp[3] = { 0.0, 1.0, 0.0 };
};

/**
 * The period vtkCurvatureStrokeCoordinates makes its seams' jumps whole multiples of,
 * for the line screen drawn at the pattern Angle 45 (as the curvature-aligned subjects'
 * halftones are): the screen's tile (8 units of the mapper's default ObjectUnit, 1/512 of
 * the bounds' diagonal, at StrokeScale 1) times sqrt(2), whose multiples along u and v
 * are whole tiles of the rotated screen.
 */
double SeamPeriod(vtkAlgorithm* surface)
{
  surface->Update();
  double bounds[6];
  vtkDataSet::SafeDownCast(surface->GetOutputDataObject(0))->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  return std::sqrt(2.0) * 8.0 * diagonal / 512.0;
}

void Render(const Subject& subject, bool strokeMap, const std::string& folder)
{
  vtkNew<vtkHatchingPolyDataMapper> mapper;
  vtkAlgorithm* source =
    strokeMap && subject.StrokeMapSource ? subject.StrokeMapSource.Get() : subject.Source.Get();
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->ScalarVisibilityOff(); // ink from the light (and the tone array), not colours
  mapper->GetStyle()->SetCoordinateMode(subject.Coordinates);
  mapper->GetStyle()->SetAngle(strokeMap ? 0.0 : subject.HalftoneAngle);
  mapper->GetStyle()->SetStrokeScale(subject.StrokeScale);
  if (!subject.ToneArray.empty())
  {
    // density from the data, modulated by the light
    mapper->GetStyle()->SetToneSourceToDataAndLight();
    mapper->GetStyle()->SetToneArrayName(subject.ToneArray.c_str());
    mapper->GetStyle()->SetToneFunction(subject.ToneFunction);
  }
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
  if (subject.ViewFrom[0] != 0.0 || subject.ViewFrom[1] != 0.0 || subject.ViewFrom[2] != 0.0)
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    const double* f = camera->GetFocalPoint();
    camera->SetPosition(
      f[0] + subject.ViewFrom[0], f[1] + subject.ViewFrom[1], f[2] + subject.ViewFrom[2]);
    camera->SetViewUp(subject.ViewUp);
    renderer->ResetCamera();
  }
  renderer->GetActiveCamera()->Azimuth(subject.Azimuth);
  renderer->GetActiveCamera()->Elevation(subject.Elevation);
  renderer->GetActiveCamera()->OrthogonalizeViewUp();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(subject.Zoom);
  vtkNew<vtkHatchingLegendActor> legend;
  if (!subject.LegendTitle.empty())
  {
    legend->SetStyle(mapper->GetStyle()); // the same strokes, the same tone function
    legend->SetTitle(subject.LegendTitle.c_str());
    legend->SetPosition(0.8, 0.15);
    legend->SetSize(0.05, 0.7);
    renderer->AddViewProp(legend);
  }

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
  // (an option is no folder: --help would otherwise create one named so)
  if (argc < 2 || argv[1][0] == '-')
  {
    std::cerr << "usage: " << argv[0] << " <output folder> [bunny.obj [ch2bet.nii.gz]]"
              << std::endl;
    return argc < 2 || std::string(argv[1]) != "--help" ? 2 : 0;
  }
  const std::string folder = argv[1];
  if (!vtkDirectory::MakeDirectory(folder.c_str()))
  {
    std::cerr << "cannot create the folder " << folder << std::endl;
    return 1;
  }
  std::string bunnyPath = argc > 2 ? argv[2] : "/usr/share/glmark2/models/bunny.obj";
  std::string brainPath = argc > 3 ? argv[3] : "/usr/share/mricron/templates/ch2bet.nii.gz";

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
  subjects.push_back(
    Subject("sphere", sphereUp, vtkHatchingStyle::TextureCoordinates, 0.0, 0.0, 1.4));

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
    Subject("hills", hillsSource, vtkHatchingStyle::TextureCoordinates, 0.0, -55.0, 1.15));

  // the bunny has neither normals nor texture coordinates: compute normals and draw it
  // in the default mode, as a user's mesh is drawn: strokes along its lines of
  // curvature, from stroke coordinates the mapper computes once (AutomaticCoordinates)
  if (std::ifstream(bunnyPath).good())
  {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(bunnyPath.c_str());
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(reader->GetOutputPort());
    normals->SplittingOff();
    subjects.push_back(
      Subject("bunny", normals, vtkHatchingStyle::TextureCoordinates, 0.0, 0.0, 1.4));
  }
  else
  {
    std::cout << "no bunny at " << bunnyPath
              << " (apt-get install glmark2-data); drawing the others" << std::endl;
  }

  // the brain (Colin 27, skull stripped) at 2 mm: isosurface, smoothed (the voxel
  // steps would be its curvature), normals, principal directions, stroke coordinates
  if (std::ifstream(brainPath).good())
  {
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName(brainPath.c_str());
    reader->Update();
    double range[2];
    reader->GetOutput()->GetScalarRange(range);
    vtkNew<vtkImageShrink3D> shrink;
    shrink->SetInputConnection(reader->GetOutputPort());
    shrink->SetShrinkFactors(2, 2, 2);
    shrink->AveragingOn();
    vtkNew<vtkFlyingEdges3D> iso;
    iso->SetInputConnection(shrink->GetOutputPort());
    iso->SetValue(0, range[0] + 0.25 * (range[1] - range[0]));
    iso->ComputeNormalsOff();
    iso->ComputeGradientsOff();
    iso->ComputeScalarsOff();
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    smooth->SetInputConnection(iso->GetOutputPort());
    smooth->SetNumberOfIterations(30);
    smooth->SetPassBand(0.02);
    smooth->NormalizeCoordinatesOn();
    smooth->NonManifoldSmoothingOn();
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(smooth->GetOutputPort());
    normals->SplittingOff();
    const double period = SeamPeriod(normals);
    // the field the strokes follow: the global line field (the default), and beside it,
    // for comparison, the earlier one: the principal direction after 8 local passes
    for (const bool earlier : { false, true })
    {
      vtkNew<vtkPrincipalCurvatureDirections> curvature;
      curvature->SetInputConnection(normals->GetOutputPort());
      if (earlier)
      {
        curvature->SetFieldSmoothingToLocal();
        curvature->SetSmoothingIterations(8);
      }
      else
      {
        curvature->SetSmoothingLength(10.0); // mm: about a gyrus; smaller bumps are smoothed over
      }
      vtkNew<vtkCurvatureStrokeCoordinates> strokes;
      strokes->SetInputConnection(curvature->GetOutputPort());
      strokes->SetPeriod(period);
      strokes->Update();
      vtkNew<vtkCurvatureStrokeCoordinates> mapStrokes; // the default period: Angle 0's
      mapStrokes->SetInputConnection(curvature->GetOutputPort());
      Subject brain(earlier ? "brain-local" : "brain", strokes, vtkHatchingStyle::CurvatureAligned,
        0.0, 0.0, 1.45);
      brain.HalftoneAngle = 45.0;
      brain.StrokeMapSource = mapStrokes;
      brain.StrokeScale = 1.0;
      brain.ViewFrom[0] = -1.0; // seen from the left, superior up
      brain.ViewUp[1] = 0.0;
      brain.ViewUp[2] = 1.0;
      subjects.push_back(brain);
    }
  }
  else
  {
    std::cout << "no brain at " << brainPath
              << " (apt-get install mricron-data); drawing the others" << std::endl;
  }

  // a synthetic field: an isosurface of VTK's wavelet source, its ink density set by
  // a second scalar (a smooth wave over the model coordinates), with the legend
  {
    vtkNew<vtkRTAnalyticSource> wavelet;
    vtkNew<vtkImageResample> fine; // 21^3 samples would give a faceted surface
    fine->SetInputConnection(wavelet->GetOutputPort());
    fine->SetMagnificationFactors(4.0, 4.0, 4.0);
    fine->SetInterpolationModeToCubic();
    vtkNew<vtkFlyingEdges3D> iso;
    iso->SetInputConnection(fine->GetOutputPort());
    iso->SetValue(0, 160.0);
    iso->ComputeNormalsOff();
    iso->ComputeScalarsOff();
    vtkNew<vtkPolyDataNormals> isoNormals; // outward, whichever way the gradient points
    isoNormals->SetInputConnection(iso->GetOutputPort());
    isoNormals->SplittingOff();
    isoNormals->AutoOrientNormalsOn();
    vtkNew<vtkArrayCalculator> field;
    field->SetInputConnection(isoNormals->GetOutputPort());
    field->AddCoordinateScalarVariable("x", 0);
    field->AddCoordinateScalarVariable("z", 2);
    field->SetFunction("50 + 50 * sin(x / 3) * cos(z / 4)");
    field->SetResultArrayName("Concentration");
    vtkNew<vtkPiecewiseFunction> tone; // Concentration -> intensity
    tone->AddPoint(0.0, 1.0);
    tone->AddPoint(40.0, 0.85);
    tone->AddPoint(100.0, 0.15);
    // the same isosurface, lit, in the three placements that need no texture
    // coordinates (the README compares them)
    vtkNew<vtkPrincipalCurvatureDirections> curvature;
    curvature->SetInputConnection(isoNormals->GetOutputPort());
    vtkNew<vtkCurvatureStrokeCoordinates> strokes;
    strokes->SetInputConnection(curvature->GetOutputPort());
    strokes->SetPeriod(SeamPeriod(isoNormals));
    subjects.push_back(
      Subject("iso-screen", isoNormals, vtkHatchingStyle::ScreenSpace, 30.0, 20.0, 1.2));
    subjects.push_back(
      Subject("iso-object", isoNormals, vtkHatchingStyle::ObjectSpace, 30.0, 20.0, 1.2));
    vtkNew<vtkCurvatureStrokeCoordinates> mapStrokes; // the default period: Angle 0's
    mapStrokes->SetInputConnection(curvature->GetOutputPort());
    Subject aligned("iso-curvature", strokes, vtkHatchingStyle::CurvatureAligned, 30.0, 20.0, 1.2);
    aligned.HalftoneAngle = 45.0;
    aligned.StrokeMapSource = mapStrokes;
    subjects.push_back(aligned);

    Subject wave("field", field, vtkHatchingStyle::ObjectSpace, 30.0, 20.0, 1.2);
    wave.ToneArray = "Concentration";
    wave.ToneFunction = tone;
    wave.LegendTitle = "Concentration";
    wave.StrokeScale = 1.2;
    subjects.push_back(wave);
  }

  for (const Subject& subject : subjects)
  {
    Render(subject, false, folder);
    Render(subject, true, folder);
  }
  RenderRegionFigures(folder); // a pattern per region: RegionFigures.cxx
  return 0;
}
