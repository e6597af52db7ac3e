// SPDX-License-Identifier: BSD-3-Clause
// Curvature-aligned strokes measured on the GPU's picture against the known lines of
// curvature. A torus (ring radius 1, tube 0.4) and a triaxial ellipsoid (radii 1.5, 1,
// 0.7) go through vtkPrincipalCurvatureDirections and vtkCurvatureStrokeCoordinates,
// both with the cross field (the two families of lines of curvature, as cross-hatching
// follows them), and are drawn unlit grey with the line screen in CurvatureAligned mode,
// at Angle 0 (strokes along the maximum curvature direction) and Angle 90 (along the
// minimum one), 600x600, seen obliquely in parallel projection. Per pixel of the
// picture:
// - the drawn stroke direction: the structure tensor of the luminance (Scharr
//   gradients, their products smoothed by a Gaussian of sigma 3 pixels), the stroke
//   running across its dominant gradient;
// - the known direction: the surface point under the pixel (from the depth buffer),
//   its analytic principal direction (torus: around the tube / along the parallels;
//   ellipsoid: the eigenvectors of the shape operator of x^2/a^2 + y^2/b^2 + z^2/c^2),
//   projected to the screen.
// Counted over the surface pixels at least 9 pixels (the smoothing window) from the
// silhouette: for each of the four pictures, the share of pixels whose drawn direction
// is within 3 degrees of the known one must be at least 95%, of more than 20,000 pixels
// (the surface fills the view). The test prints each share with the median and 95th
// percentile of the angle, and saves the pictures and a map of the pixels off by more
// than 3 degrees (-T).
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCleanPolyData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <functional>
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
const double Bound = 3.0;  // degrees
const double Share = 0.95; // of the surface pixels within the bound

/// The principal direction (unit, world) at a point near the surface; `max` picks the
/// maximum curvature one. False where it is undefined.
using DirectionFunction = std::function<bool(const double p[3], bool max, double d[3])>;

bool TorusDirection(const double p[3], bool max, double d[3])
{
  const double rho = std::hypot(p[0], p[1]);
  if (rho < 1e-9)
  {
    return false;
  }
  // along the parallel: around the z axis
  const double parallel[3] = { -p[1] / rho, p[0] / rho, 0.0 };
  if (!max)
  {
    std::copy(parallel, parallel + 3, d);
    return true;
  }
  // around the tube: normal x parallel
  const double ring = 1.0;
  double n[3] = { p[0] - ring * p[0] / rho, p[1] - ring * p[1] / rho, p[2] };
  if (vtkMath::Normalize(n) < 1e-9)
  {
    return false;
  }
  vtkMath::Cross(n, parallel, d);
  return vtkMath::Normalize(d) > 0.5;
}

const double Radii[3] = { 1.5, 1.0, 0.7 };

bool EllipsoidDirection(const double p[3], bool max, double d[3])
{
  // the shape operator of F = sum (x_i / a_i)^2: P H P / |grad F| with P the tangent
  // projector, H = diag(2 / a_i^2); its tangent eigenvectors are the principal directions
  double g[3];
  double h[3];
  for (int i = 0; i < 3; ++i)
  {
    h[i] = 2.0 / (Radii[i] * Radii[i]);
    g[i] = h[i] * p[i];
  }
  double n[3] = { g[0], g[1], g[2] };
  if (vtkMath::Normalize(n) < 1e-12)
  {
    return false;
  }
  double m[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double v = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const double pik = (i == k ? 1.0 : 0.0) - n[i] * n[k];
        const double pkj = (k == j ? 1.0 : 0.0) - n[k] * n[j];
        v += pik * h[k] * pkj;
      }
      m[i][j] = v;
    }
  }
  double* rows[3] = { m[0], m[1], m[2] };
  double w[3];
  double vm[3][3];
  double* vectors[3] = { vm[0], vm[1], vm[2] };
  vtkMath::Jacobi(rows, w, vectors); // eigenvalues descending, vectors in columns
  // the largest two are the curvatures (the normal's is 0); umbilics: equal ones
  if (std::fabs(w[0] - w[1]) < 1e-9 * std::fabs(w[0]))
  {
    return false;
  }
  const int c = max ? 0 : 1;
  for (int i = 0; i < 3; ++i)
  {
    d[i] = vm[i][c];
  }
  return true;
}

struct Measure
{
  long Pixels = 0;
  double Within = 0.0; // share within the bound
  double Median = 0.0;
  double P95 = 0.0;
};

/// Draws the current scene and compares the drawn stroke directions with the known ones.
Measure MeasurePicture(vtkHatchingTest::Scene& scene, const DirectionFunction& known, bool max,
  int argc, char* argv[], const std::string& name)
{
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(image, argc, argv, name);
  auto depthImage = vtkHatchingTest::CaptureDepth(scene.Window);
  vtkDataArray* depth = depthImage->GetPointData()->GetScalars();
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int nc = rgb->GetNumberOfComponents();
  auto at = [](int x, int y) { return static_cast<vtkIdType>(y) * Size + x; };
  // the structure tensor (Scharr gradients, Gaussian of Sigma), the surface less a
  // margin at the silhouette
  const std::vector<double> js = vtkHatchingTest::StructureTensor(image, Sigma);
  const std::vector<unsigned char> inner = vtkHatchingTest::SurfaceInterior(depthImage, Margin);

  vtkRenderer* renderer = scene.Renderer;
  auto toWorld = [renderer](double x, double y, double z, double w[3])
  {
    renderer->SetDisplayPoint(x, y, z);
    renderer->DisplayToWorld();
    double h[4];
    renderer->GetWorldPoint(h);
    for (int i = 0; i < 3; ++i)
    {
      w[i] = h[i] / h[3];
    }
  };
  auto toDisplay = [renderer](const double w[3], double d[2])
  {
    renderer->SetWorldPoint(w[0], w[1], w[2], 1.0);
    renderer->WorldToDisplay();
    double v[3];
    renderer->GetDisplayPoint(v);
    d[0] = v[0];
    d[1] = v[1];
  };

  std::vector<double> angles;
  vtkNew<vtkImageData> off; // the pixels off by more than the bound, for a person to look at
  off->DeepCopy(image);
  auto* offRGB = vtkUnsignedCharArray::SafeDownCast(off->GetPointData()->GetScalars());
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      if (!inner[at(x, y)])
      {
        continue;
      }
      double p[3];
      toWorld(x, y, depth->GetComponent(at(x, y), 0), p);
      double d[3];
      if (!known(p, max, d))
      {
        continue;
      }
      const double eps = 1e-3;
      const double q[3] = { p[0] + eps * d[0], p[1] + eps * d[1], p[2] + eps * d[2] };
      double sp[2], sq[2];
      toDisplay(p, sp);
      toDisplay(q, sq);
      const double expected = std::atan2(sq[1] - sp[1], sq[0] - sp[0]) * 180.0 / Pi;
      const double* t = &js[3 * at(x, y)];
      // the dominant gradient; the stroke runs across it
      const double gradient = vtkHatchingTest::TensorAngle(t);
      const double error = LineDifference(gradient + 90.0, expected);
      angles.push_back(error);
      if (error > Bound)
      {
        unsigned char* c = offRGB->GetPointer(at(x, y) * nc);
        c[0] = 255;
        c[1] = c[1] / 2;
        c[2] = c[2] / 2;
      }
    }
  }
  vtkHatchingTest::Save(off, argc, argv, name + "-off");
  Measure m;
  m.Pixels = static_cast<long>(angles.size());
  if (angles.empty())
  {
    return m;
  }
  const auto within =
    std::count_if(angles.begin(), angles.end(), [](double a) { return a <= Bound; });
  m.Within = static_cast<double>(within) / angles.size();
  std::sort(angles.begin(), angles.end());
  m.Median = angles[angles.size() / 2];
  m.P95 = angles[static_cast<std::size_t>(0.95 * (angles.size() - 1))];
  return m;
}

/// The curvature filters on a surface with normals, cross field.
vtkSmartPointer<vtkCurvatureStrokeCoordinates> StrokeCoordinates(vtkAlgorithmOutput* surface)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(surface);
  normals->SplittingOff();
  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->SetInputConnection(normals->GetOutputPort());
  curvature->SetFieldSymmetryToCrossField();
  auto strokes = vtkSmartPointer<vtkCurvatureStrokeCoordinates>::New();
  strokes->SetInputConnection(curvature->GetOutputPort());
  strokes->SetFieldSymmetryToCrossField();
  strokes->Update();
  return strokes;
}
}

int TestCurvatureStrokeCoordinatesPicture(int argc, char* argv[])
{
  bool ok = true;

  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.4);
  vtkNew<vtkParametricFunctionSource> torusSource;
  torusSource->SetParametricFunction(torus);
  torusSource->SetUResolution(160);
  torusSource->SetVResolution(64);
  torusSource->SetScalarModeToNone();
  vtkNew<vtkCleanPolyData> clean; // merge the parametric seams
  clean->SetInputConnection(torusSource->GetOutputPort());
  clean->SetTolerance(1e-9);
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(160);
  sphere->SetPhiResolution(100);
  vtkNew<vtkTransform> scale;
  scale->Scale(Radii[0], Radii[1], Radii[2]);
  vtkNew<vtkTransformFilter> ellipsoid;
  ellipsoid->SetInputConnection(sphere->GetOutputPort());
  ellipsoid->SetTransform(scale);

  struct Surface
  {
    const char* Name;
    vtkAlgorithmOutput* Port;
    DirectionFunction Known;
    double Elevation;
    double Azimuth;
  };
  const Surface surfaces[2] = { { "torus", clean->GetOutputPort(), TorusDirection, 50.0, 20.0 },
    { "ellipsoid", ellipsoid->GetOutputPort(), EllipsoidDirection, 35.0, 30.0 } };
  for (const Surface& s : surfaces)
  {
    auto strokes = StrokeCoordinates(s.Port);
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr, Size, Size);
    vtkHatchingStyle* style = scene.Mapper->GetStyle();
    style->SetCoordinateModeToCurvatureAligned();
    scene.Mapper->SetInputConnection(strokes->GetOutputPort());
    style->SetModeToHalftone();
    style->SetScreenToLine();
    style->SetStrokeScale(0.75);
    scene.Actor->GetProperty()->LightingOff();
    scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->Elevation(s.Elevation);
    camera->OrthogonalizeViewUp();
    camera->Azimuth(s.Azimuth);
    scene.Renderer->ResetCamera();
    camera->Zoom(1.3);
    scene.Renderer->ResetCameraClippingRange();
    for (int k = 0; k < 2; ++k)
    {
      const bool max = k == 0;
      style->SetAngle(max ? 0.0 : 90.0);
      const std::string name =
        std::string("TestCurvatureStrokeCoordinatesPicture-") + s.Name + (max ? "-max" : "-min");
      const Measure m = MeasurePicture(scene, s.Known, max, argc, argv, name);
      std::ostringstream what;
      what << s.Name << ", strokes along the " << (max ? "maximum" : "minimum")
           << " curvature direction: " << Num(100.0 * m.Within) << "% of " << m.Pixels
           << " surface pixels within " << Bound << " deg (at least " << 100.0 * Share
           << "%); median " << Num(m.Median) << " deg, 95th percentile " << Num(m.P95) << " deg";
      ok &= Check(m.Pixels > 20000 && m.Within >= Share, what.str());
    }
  }
  return ok ? 0 : 1;
}
