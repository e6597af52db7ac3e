// SPDX-License-Identifier: BSD-3-Clause
// Curvature-aligned strokes on real data, measured on the GPU's picture: the brain of
// Debian's mricron-data (ch2bet.nii.gz) as the gallery makes it at 2 mm
// (vtkHatchingTest::MakeBrainSurface, shrunk by 2, about 88k triangles), its direction
// field made two ways on the same mesh:
// - the earlier field: the principal direction after 8 local passes
//   (SetFieldSmoothingToLocal(), SetSmoothingIterations(8));
// - the global line field (the default GlobalSmoothing), at the gallery's smoothing
//   length of 10 mm;
// each followed by vtkCurvatureStrokeCoordinates at the gallery's period (the line
// screen's tile at Angle 45, vtkCurvatureStrokeCoordinates' default whole periods).
// Both are drawn in CurvatureAligned mode with the same view (the gallery's: from the
// left, superior up, zoom 1.45, 600x600) and the same style: the halftone line screen
// at the gallery's Angle 45, StrokeScale 1, in two lightings, unlit at a uniform grey
// of 0.5 (the strokes alone, every line equally wide) and lit as the gallery is (a key
// light from the upper left, specular 0.3). The stroke map is not measured: its two
// crossing layers have two orientations by design.
//
// Measured per picture: the orientation coherence, (l1 - l2) / (l1 + l2) of the
// structure tensor of the luminance (vtkHatchingTest::StructureTensor: Scharr
// gradients, their products smoothed by a Gaussian of sigma 3 pixels), averaged over
// the surface pixels at least 9 pixels (the smoothing window) from the silhouette
// (vtkHatchingTest::SurfaceInterior; pixels without a gradient, solid ink or paper,
// count as 0).
//
// Checks: each picture has more than 100,000 such pixels; in both lightings the global
// field's mean coherence is at least 0.08 above the earlier field's (measured once:
// grey 0.900 against 0.749, lit 0.808 against 0.693; both fields the same: 0 apart);
// and the global field has fewer singular triangles per unit area than the earlier one,
// both counted as line fields (vtkHatchingTest::SingularTriangles; measured once: 3.72
// against 8.15 per 1000 mm^2). The pictures and maps of the coherence are saved
// (-T). Without mricron-data the test reports skipped (exit 125).
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
const int Size = 600;
const double Sigma = 3.0;  // the structure tensor's window (pixels)
const int Margin = 9;      // surface pixels this close to the silhouette are left out
const double Above = 0.08; // the least difference of the mean coherences
const long MinPixels = 100000;

struct Field
{
  std::string Name;
  vtkSmartPointer<vtkCurvatureStrokeCoordinates> Strokes;
  vtkIdType Singular = 0;
  double Area = 0.0;
};

/// The direction field (earlier or global) and its stroke coordinates on `surface`.
Field MakeField(vtkPolyData* surface, bool earlier, double period)
{
  Field f;
  f.Name = earlier ? "earlier" : "global";
  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->SetInputData(surface);
  if (earlier)
  {
    curvature->SetFieldSmoothingToLocal();
    curvature->SetSmoothingIterations(8);
  }
  else
  {
    curvature->SetSmoothingLength(10.0); // mm, as the gallery
  }
  curvature->Update();
  f.Singular =
    vtkHatchingTest::SingularTriangles(curvature->GetOutput(), "MaxCurvatureDirection", 2, f.Area);
  f.Strokes = vtkSmartPointer<vtkCurvatureStrokeCoordinates>::New();
  f.Strokes->SetInputConnection(curvature->GetOutputPort());
  f.Strokes->SetPeriod(period);
  f.Strokes->Update();
  return f;
}

struct Coherence
{
  long Pixels = 0;
  double Mean = 0.0;
};

/// Draws `field` as the gallery does (line screen, Angle 45), unlit grey or lit, and
/// measures the mean coherence of the picture.
Coherence Draw(const Field& field, bool lit, int argc, char* argv[])
{
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr, Size, Size);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetCoordinateModeToCurvatureAligned();
  scene.Mapper->SetInputConnection(field.Strokes->GetOutputPort());
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetAngle(45.0);
  if (lit)
  {
    scene.Actor->GetProperty()->SetSpecular(0.3);
    scene.Actor->GetProperty()->SetSpecularPower(30.0);
    vtkNew<vtkLight> light; // a key light from the upper left instead of the headlight
    light->SetLightTypeToCameraLight();
    light->SetPosition(-1.0, 1.0, 1.0);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    scene.Renderer->AddLight(light);
  }
  else
  {
    scene.Actor->GetProperty()->LightingOff();
    scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  }
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  scene.Renderer->ResetCamera();
  const double* f = camera->GetFocalPoint();
  camera->SetPosition(f[0] - 1.0, f[1], f[2]); // from the left, superior up
  camera->SetViewUp(0.0, 0.0, 1.0);
  scene.Renderer->ResetCamera();
  camera->Zoom(1.45);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  auto depth = vtkHatchingTest::CaptureDepth(scene.Window);
  vtkHatchingTest::Save(image, argc, argv,
    "TestCurvatureStrokeCoordinatesBrainPicture-" + field.Name + (lit ? "-lit" : "-grey"));

  const std::vector<double> tensor = vtkHatchingTest::StructureTensor(image, Sigma);
  const std::vector<unsigned char> inner = vtkHatchingTest::SurfaceInterior(depth, Margin);
  Coherence c;
  double sum = 0.0;
  // the coherence per measured pixel, for a person to look at: black 0, white 1, the
  // pixels left out light blue
  vtkNew<vtkImageData> map;
  map->DeepCopy(image);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(map->GetPointData()->GetScalars());
  const int nc = rgb->GetNumberOfComponents();
  for (std::size_t i = 0; i < inner.size(); ++i)
  {
    unsigned char* pixel = rgb->GetPointer(static_cast<vtkIdType>(i) * nc);
    if (inner[i])
    {
      const double coherence = vtkHatchingTest::TensorCoherence(&tensor[3 * i]);
      sum += coherence;
      ++c.Pixels;
      pixel[0] = pixel[1] = pixel[2] = static_cast<unsigned char>(255.0 * coherence + 0.5);
    }
    else
    {
      pixel[0] = 200;
      pixel[1] = 220;
      pixel[2] = 255;
    }
  }
  vtkHatchingTest::Save(map, argc, argv,
    "TestCurvatureStrokeCoordinatesBrainPicture-" + field.Name + (lit ? "-lit" : "-grey") +
      "-coherence");
  c.Mean = c.Pixels ? sum / c.Pixels : 0.0;
  return c;
}
}

int TestCurvatureStrokeCoordinatesBrainPicture(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> volume = vtkHatchingTest::ReadBrain();
  if (!volume)
  {
    return 125;
  }
  bool ok = true;
  auto surface = vtkHatchingTest::MakeBrainSurface(volume.GetPointer(), 2);
  // the gallery's period: the line screen's tile (8 units of the mapper's default
  // ObjectUnit, 1/512 of the bounds' diagonal) times sqrt 2, whole tiles at Angle 45
  const double diagonal = surface->GetLength();
  const double period = std::sqrt(2.0) * 8.0 * diagonal / 512.0;
  const Field earlier = MakeField(surface, true, period);
  const Field global = MakeField(surface, false, period);

  for (int lit = 0; lit < 2; ++lit)
  {
    const Coherence before = Draw(earlier, lit != 0, argc, argv);
    const Coherence after = Draw(global, lit != 0, argc, argv);
    const std::string what = lit ? "lit" : "grey";
    ok &= Check(before.Pixels > MinPixels && after.Pixels > MinPixels,
      what + ": " + Num(before.Pixels) + " and " + Num(after.Pixels) +
        " surface pixels away from the silhouette (> " + Num(MinPixels) + ")");
    ok &= Check(after.Mean >= before.Mean + Above,
      what + ": mean coherence of the global field's picture " + Num(after.Mean) + ", at least " +
        Num(Above) + " above the earlier field's, " + Num(before.Mean) + " (difference " +
        Num(after.Mean - before.Mean) + ")");
  }
  const double before = earlier.Singular / earlier.Area;
  const double after = global.Singular / global.Area;
  ok &= Check(earlier.Singular > 0 && after < before,
    "singular triangles per 1000 mm^2: global field " + Num(1000.0 * after) + " (" +
      Num(global.Singular) + "), below the earlier field's " + Num(1000.0 * before) + " (" +
      Num(earlier.Singular) + ")");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
