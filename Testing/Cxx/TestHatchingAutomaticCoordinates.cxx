// SPDX-License-Identifier: BSD-3-Clause
// A mesh without texture coordinates is drawn along its lines of curvature by default.
// A torus (ring radius 1, tube 0.4, 160 x 64, no texture coordinates, seams merged,
// point normals) is drawn by a vtkHatchingPolyDataMapper, 600x600, seen obliquely in
// parallel projection, in the default TextureCoordinates mode.
//
// Checks:
// - with the default style (stroke map, cross-hatching): the mapper drew with
//   curvature-aligned coordinates (GetUsedCoordinateMode), computed once
//   (GetAutomaticCoordinatesComputeCount), with ink; a second frame computes nothing
//   again, builds no shader, uploads no pattern and no cell buffer, and draws the same
//   picture;
// - with the line screen at Angle 0 (unlit grey 0.5, StrokeScale 0.75: its strokes run
//   along u, the stroke field): the same coordinates (nothing computed), and per pixel, as in
//   TestCurvatureStrokeCoordinatesPicture, the drawn stroke direction (the structure
//   tensor of the luminance, Scharr gradients, Gaussian of sigma 3 pixels, the stroke
//   across its dominant gradient) against the torus's line of maximum curvature through
//   the surface point under the pixel (around the tube), projected to the screen: at
//   least 90% of more than 20,000 surface pixels at least 9 pixels from the silhouette
//   are within 5 degrees;
// - with the default stroke map at unlit grey 0.85 (its first direction alone, whose rows
//   follow u on curvature coordinates): the same measure, the same bound;
// - with AutomaticCoordinates off the mapper draws in object space and the same measure
//   fails: under 90% within 5 degrees (the measure can fail);
// - on again: the coordinates kept from the first frame are drawn (nothing computed),
//   the same picture as before.
// The pictures and maps of the pixels off by more than 5 degrees are saved (-T).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCleanPolyData.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::LineDifference;
using vtkHatchingTest::Num;

namespace
{
const double Pi = 3.14159265358979323846;
const int Size = 600;
const double Sigma = 3.0;  // the structure tensor's window (pixels)
const int Margin = 9;      // surface pixels this close to the silhouette are left out
const double Bound = 5.0;  // degrees
const double Share = 0.90; // of the surface pixels within the bound

/// The torus's two principal directions (unit, world) at a point near its surface:
/// along the parallel (around z) and around the tube. False where undefined.
bool TorusDirections(const double p[3], double parallel[3], double meridian[3])
{
  const double rho = std::hypot(p[0], p[1]);
  if (rho < 1e-9)
  {
    return false;
  }
  parallel[0] = -p[1] / rho;
  parallel[1] = p[0] / rho;
  parallel[2] = 0.0;
  double n[3] = { p[0] - p[0] / rho, p[1] - p[1] / rho, p[2] };
  if (vtkMath::Normalize(n) < 1e-9)
  {
    return false;
  }
  vtkMath::Cross(n, parallel, meridian);
  return vtkMath::Normalize(meridian) > 0.5;
}

struct Measure
{
  long Pixels = 0;
  double Within = 0.0;
  double Median = 0.0;
};

/// Draws the scene and compares the drawn stroke directions with the lines of curvature.
Measure MeasurePicture(vtkHatchingTest::Scene& scene, int argc, char* argv[],
  const std::string& name, vtkSmartPointer<vtkImageData>& image)
{
  scene.Window->Render();
  image = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(image, argc, argv, name);
  auto depthImage = vtkHatchingTest::CaptureDepth(scene.Window);
  vtkDataArray* depth = depthImage->GetPointData()->GetScalars();
  const std::vector<double> js = vtkHatchingTest::StructureTensor(image, Sigma);
  const std::vector<unsigned char> inner = vtkHatchingTest::SurfaceInterior(depthImage, Margin);
  vtkNew<vtkImageData> off; // the pixels off by more than the bound, for a person to look at
  off->DeepCopy(image);
  auto* offRGB = vtkUnsignedCharArray::SafeDownCast(off->GetPointData()->GetScalars());
  const int nc = offRGB->GetNumberOfComponents();

  vtkRenderer* renderer = scene.Renderer;
  auto toDisplayAngle = [renderer](const double p[3], const double d[3])
  {
    double s[2][3];
    for (int k = 0; k < 2; ++k)
    {
      const double e = 1e-3 * k;
      renderer->SetWorldPoint(p[0] + e * d[0], p[1] + e * d[1], p[2] + e * d[2], 1.0);
      renderer->WorldToDisplay();
      renderer->GetDisplayPoint(s[k]);
    }
    return std::atan2(s[1][1] - s[0][1], s[1][0] - s[0][0]) * 180.0 / Pi;
  };
  std::vector<double> angles;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      const vtkIdType at = static_cast<vtkIdType>(y) * Size + x;
      const double* t = &js[3 * at];
      if (!inner[at])
      {
        continue;
      }
      renderer->SetDisplayPoint(x, y, depth->GetComponent(at, 0));
      renderer->DisplayToWorld();
      double h[4];
      renderer->GetWorldPoint(h);
      const double p[3] = { h[0] / h[3], h[1] / h[3], h[2] / h[3] };
      double parallel[3];
      double meridian[3];
      if (!TorusDirections(p, parallel, meridian))
      {
        continue;
      }
      // the line screen at Angle 0 draws along u, the stroke field: the maximum
      // curvature direction, around the tube
      const double stroke = vtkHatchingTest::TensorAngle(t) + 90.0;
      const double error = LineDifference(stroke, toDisplayAngle(p, meridian));
      angles.push_back(error);
      if (error > Bound)
      {
        unsigned char* c = offRGB->GetPointer(at * nc);
        c[0] = 255;
        c[1] = c[1] / 2;
        c[2] = c[2] / 2;
      }
    }
  }
  vtkHatchingTest::Save(off, argc, argv, name + "-off");
  Measure m;
  m.Pixels = static_cast<long>(angles.size());
  if (!angles.empty())
  {
    m.Within = static_cast<double>(
                 std::count_if(angles.begin(), angles.end(), [](double a) { return a <= Bound; })) /
      angles.size();
    std::sort(angles.begin(), angles.end());
    m.Median = angles[angles.size() / 2];
  }
  return m;
}

std::string Describe(const Measure& m)
{
  std::ostringstream what;
  what << Num(100.0 * m.Within) << "% of " << m.Pixels << " surface pixels within " << Bound
       << " deg of the lines of maximum curvature, median " << Num(m.Median) << " deg";
  return what.str();
}
}

int TestHatchingAutomaticCoordinates(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.4);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(160);
  source->SetVResolution(64);
  source->SetScalarModeToNone();
  source->GenerateTextureCoordinatesOff();
  vtkNew<vtkCleanPolyData> clean; // merge the parametric seams, keep triangles triangles
  clean->SetInputConnection(source->GetOutputPort());
  clean->SetTolerance(1e-9);
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(clean->GetOutputPort());
  normals->SplittingOff();
  normals->Update();
  ok &= Check(
    !normals->GetOutput()->GetPointData()->GetTCoords(), "the torus has no texture coordinates");

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(normals->GetOutputPort(), Size, Size);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->Elevation(50.0);
  camera->OrthogonalizeViewUp();
  camera->Azimuth(20.0);
  scene.Renderer->ResetCamera();
  camera->Zoom(1.3);
  scene.Renderer->ResetCameraClippingRange();
  vtkHatchingPolyDataMapper* mapper = scene.Mapper;

  // the default style: computed once, drawn curvature-aligned, a second frame the same
  scene.Window->Render();
  auto first = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(first, argc, argv, "TestHatchingAutomaticCoordinates-default");
  std::cout << "computed in " << Num(mapper->GetAutomaticCoordinatesSeconds())
            << " s of processor time\n";
  ok &= Check(mapper->GetUsedCoordinateMode() == vtkHatchingStyle::CurvatureAligned,
    "the default style draws the torus with curvature-aligned coordinates");
  ok &= Check(mapper->GetAutomaticCoordinatesComputeCount() == 1, "computed once");
  ok &= Check(vtkHatchingTest::MeanInk(first) > 0.05, "the default style draws ink");
  const int shaders = mapper->GetShaderBuildCount();
  const int patterns = mapper->GetPatternUploadCount();
  const int cells = mapper->GetCellBufferUploadCount();
  scene.Window->Render();
  auto second = vtkHatchingTest::Capture(scene.Window);
  ok &= Check(mapper->GetAutomaticCoordinatesComputeCount() == 1 &&
      mapper->GetShaderBuildCount() == shaders && mapper->GetPatternUploadCount() == patterns &&
      mapper->GetCellBufferUploadCount() == cells,
    "a second frame computes, builds and uploads nothing");
  ok &= Check(
    vtkHatchingTest::DifferingBytes(first, second) == 0, "a second frame draws the same picture");

  // the line screen at Angle 0, unlit grey: strokes along u, measured
  vtkHatchingStyle* style = mapper->GetStyle();
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetStrokeScale(0.75);
  scene.Actor->GetProperty()->LightingOff();
  scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  vtkSmartPointer<vtkImageData> lines;
  const Measure on = MeasurePicture(scene, argc, argv, "TestHatchingAutomaticCoordinates", lines);
  std::cout << "automatic coordinates: " << Describe(on) << "\n";
  ok &= Check(mapper->GetUsedCoordinateMode() == vtkHatchingStyle::CurvatureAligned &&
      mapper->GetAutomaticCoordinatesComputeCount() == 1,
    "another pattern: the same coordinates, not computed again");
  ok &= Check(on.Pixels > 20000 && on.Within >= Share,
    "strokes along the lines of curvature: " + Describe(on) + " (at least " + Num(100.0 * Share) +
      "% of more than 20000)");

  // the default stroke map in a light tone (unlit grey 0.85: its first direction alone,
  // whose rows lie along u on curvature coordinates): along the lines of curvature too
  style->SetModeToStrokeMap();
  scene.Actor->GetProperty()->SetColor(0.85, 0.85, 0.85);
  vtkSmartPointer<vtkImageData> strokes;
  const Measure map =
    MeasurePicture(scene, argc, argv, "TestHatchingAutomaticCoordinates-strokemap", strokes);
  std::cout << "default stroke map: " << Describe(map) << "\n";
  ok &= Check(map.Pixels > 20000 && map.Within >= Share,
    "the default stroke map's first strokes along the lines of curvature: " + Describe(map) +
      " (at least " + Num(100.0 * Share) + "% of more than 20000)");
  style->SetModeToHalftone();
  scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);

  // off: object space, and the measure fails
  style->AutomaticCoordinatesOff();
  vtkSmartPointer<vtkImageData> offImage;
  const Measure off =
    MeasurePicture(scene, argc, argv, "TestHatchingAutomaticCoordinates-objectspace", offImage);
  std::cout << "object space: " << Describe(off) << "\n";
  ok &= Check(mapper->GetUsedCoordinateMode() == vtkHatchingStyle::ObjectSpace,
    "AutomaticCoordinates off draws in object space");
  ok &= Check(off.Within < Share,
    "the measure fails in object space: " + Describe(off) + " (under " + Num(100.0 * Share) + "%)");

  // on again: the kept coordinates
  style->AutomaticCoordinatesOn();
  scene.Window->Render();
  auto again = vtkHatchingTest::Capture(scene.Window);
  ok &= Check(mapper->GetUsedCoordinateMode() == vtkHatchingStyle::CurvatureAligned &&
      mapper->GetAutomaticCoordinatesComputeCount() == 1,
    "on again: the coordinates of the first frame, not computed again");
  ok &= Check(
    vtkHatchingTest::DifferingBytes(lines, again) == 0, "on again: the same picture as before");
  return ok ? 0 : 1;
}
