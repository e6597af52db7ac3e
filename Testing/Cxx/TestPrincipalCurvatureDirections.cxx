// SPDX-License-Identifier: BSD-3-Clause
// vtkPrincipalCurvatureDirections against analytic principal directions and curvatures:
// - a cylinder (vtkCylinderSource, its normals): max direction around, min along the
//   axis, k1 = 1/r, k2 = 0;
// - a cylinder of irregular triangles (jittered grid, random diagonals, no normals, so
//   the filter computes them);
// - a torus (vtkParametricTorus, with and without the source's normals): max direction
//   along the meridian (around the tube), k1 = 1/r, min along the parallel,
//   k2 = cos v / (R + r cos v);
// - an ellipsoid (vtkParametricEllipsoid, axes 3, 2, 1.2): the shape operator of the
//   implicit surface, compared away from the four umbilics (analytic anisotropy above
//   0.1), and at the six axis ends, where the lines of curvature are the other axes;
// - a noisy torus: the smoothing lowers the angle error, the global field more than
//   the local passes;
// - the global field (the default) against the lines of curvature over the whole
//   surface: on the torus (default length) and the ellipsoid (L = 0.5, umbilics
//   included) within 3 degrees over at least 95% of the area; the ellipsoid's field has
//   4 to 8 singular triangles (4 half-turns are the least a line field on a sphere has).
// The ellipsoid's estimate away from the umbilics and at its axis ends is checked with
// the local passes (the estimate itself).
//
// Errors: angle between estimated and analytic max direction as lines (0..90 degrees),
// curvature errors relative to the larger analytic |k| at the point. The bounds checked
// are about twice the figures measured (printed as "measured") on VTK 9.1, gcc 12.
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkHatchingTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkCylinderSource.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkParametricEllipsoid.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
const double Pi = 3.14159265358979323846;
const double Degree = 180.0 / Pi;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
void Normalize(double a[3])
{
  const double l = std::sqrt(Dot(a, a));
  for (int k = 0; k < 3; ++k)
  {
    a[k] /= l;
  }
}
void Cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/// Analytic values at a point, for outward normals; false where not compared.
struct Truth
{
  double Normal[3];
  double MaxDirection[3];
  double K1;
  double K2;
};
using TruthFunction = std::function<bool(const double p[3], Truth& truth)>;

double Percentile(std::vector<double> values, double q)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const std::size_t k =
    std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())));
  return values[k];
}

double Mean(const std::vector<double>& values)
{
  double s = 0.0;
  for (double v : values)
  {
    s += v;
  }
  return values.empty() ? 0.0 : s / static_cast<double>(values.size());
}

/// +1 when the normals the filter uses (the input's, else the winding) point outward.
double Orientation(vtkPolyData* mesh, const TruthFunction& truth)
{
  double sum = 0.0;
  Truth t;
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  if (normals)
  {
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[3], n[3];
      mesh->GetPoint(i, p);
      normals->GetTuple(i, n);
      if (truth(p, t))
      {
        sum += Dot(n, t.Normal);
      }
    }
    return sum >= 0.0 ? 1.0 : -1.0;
  }
  vtkCellArray* polys = mesh->GetPolys();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, ids);
    if (ids->GetNumberOfIds() < 3)
    {
      continue;
    }
    double p0[3], p1[3], p2[3], e1[3], e2[3], n[3];
    mesh->GetPoint(ids->GetId(0), p0);
    mesh->GetPoint(ids->GetId(1), p1);
    mesh->GetPoint(ids->GetId(2), p2);
    for (int k = 0; k < 3; ++k)
    {
      e1[k] = p1[k] - p0[k];
      e2[k] = p2[k] - p0[k];
    }
    Cross(e1, e2, n);
    if (truth(p0, t))
    {
      sum += Dot(n, t.Normal);
    }
  }
  return sum >= 0.0 ? 1.0 : -1.0;
}

struct Errors
{
  std::vector<double> Angle;    // degrees, max direction as a line
  std::vector<double> K1;       // relative to max(|k1|, |k2|)
  std::vector<double> K2;       // relative to max(|k1|, |k2|)
  double WorstUnit = 0.0;       // | |d| - 1 |
  double WorstTangent = 0.0;    // |d . n| of either direction, analytic n
  double WorstOrthogonal = 0.0; // |max . min|
  bool Ordered = true;          // k1 >= k2 everywhere
  bool Finite = true;
};

/// Compare the filter's output with the analytic truth (points where `truth` holds).
Errors Compare(vtkPolyData* input, vtkPolyData* output, const TruthFunction& truth)
{
  Errors e;
  const double sign = Orientation(input, truth);
  vtkPointData* pd = output->GetPointData();
  vtkDataArray* dmax = pd->GetArray("MaxCurvatureDirection");
  vtkDataArray* dmin = pd->GetArray("MinCurvatureDirection");
  vtkDataArray* kmax = pd->GetArray("MaxCurvature");
  vtkDataArray* kmin = pd->GetArray("MinCurvature");
  vtkDataArray* aniso = pd->GetArray("CurvatureAnisotropy");
  if (!dmax || !dmin || !kmax || !kmin || !aniso)
  {
    e.Finite = false;
    return e;
  }
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    double p[3], a[3], b[3];
    output->GetPoint(i, p);
    dmax->GetTuple(i, a);
    dmin->GetTuple(i, b);
    const double k1 = kmax->GetTuple1(i);
    const double k2 = kmin->GetTuple1(i);
    const double an = aniso->GetTuple1(i);
    for (int k = 0; k < 3; ++k)
    {
      e.Finite &= std::isfinite(a[k]) && std::isfinite(b[k]);
    }
    e.Finite &=
      std::isfinite(k1) && std::isfinite(k2) && std::isfinite(an) && an >= 0.0 && an <= 1.0 + 1e-6;
    e.Ordered &= k1 >= k2;
    e.WorstUnit = std::max(e.WorstUnit, std::fabs(std::sqrt(Dot(a, a)) - 1.0));
    e.WorstUnit = std::max(e.WorstUnit, std::fabs(std::sqrt(Dot(b, b)) - 1.0));
    e.WorstOrthogonal = std::max(e.WorstOrthogonal, std::fabs(Dot(a, b)));
    Truth t;
    if (!truth(p, t))
    {
      continue;
    }
    e.WorstTangent = std::max(e.WorstTangent, std::fabs(Dot(a, t.Normal)));
    e.WorstTangent = std::max(e.WorstTangent, std::fabs(Dot(b, t.Normal)));
    double want[3];
    double wantK1 = t.K1, wantK2 = t.K2;
    if (sign > 0.0)
    {
      std::copy(t.MaxDirection, t.MaxDirection + 3, want);
    }
    else
    {
      // inward normals: curvatures change sign, max and min swap
      Cross(t.Normal, t.MaxDirection, want);
      wantK1 = -t.K2;
      wantK2 = -t.K1;
    }
    const double c =
      std::min(1.0, std::fabs(Dot(a, want)) / std::sqrt(Dot(a, a) * Dot(want, want)));
    e.Angle.push_back(std::acos(c) * Degree);
    const double scale = std::max(std::fabs(t.K1), std::fabs(t.K2));
    e.K1.push_back(std::fabs(k1 - wantK1) / scale);
    e.K2.push_back(std::fabs(k2 - wantK2) / scale);
  }
  return e;
}

/**
 * Share of the surface's area (a third of each triangle's area to each corner) where
 * the output's "MaxCurvatureDirection" is within `degrees` of the analytic maximum
 * direction, as lines; the normals are taken outward (as `truth` gives them).
 */
double AreaWithin(vtkPolyData* output, const TruthFunction& truth, double degrees)
{
  vtkDataArray* dmax = output->GetPointData()->GetArray("MaxCurvatureDirection");
  if (!dmax)
  {
    return 0.0;
  }
  std::vector<double> area(static_cast<std::size_t>(output->GetNumberOfPoints()), 0.0);
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = output->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, ids);
    if (ids->GetNumberOfIds() != 3)
    {
      continue;
    }
    double p[3][3], e1[3], e2[3], n[3];
    for (int k = 0; k < 3; ++k)
    {
      output->GetPoint(ids->GetId(k), p[k]);
    }
    for (int j = 0; j < 3; ++j)
    {
      e1[j] = p[1][j] - p[0][j];
      e2[j] = p[2][j] - p[0][j];
    }
    Cross(e1, e2, n);
    for (int k = 0; k < 3; ++k)
    {
      area[ids->GetId(k)] += std::sqrt(Dot(n, n)) / 6.0;
    }
  }
  double total = 0.0, within = 0.0;
  const double limit = std::cos(degrees / Degree);
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    double p[3], d[3];
    output->GetPoint(i, p);
    dmax->GetTuple(i, d);
    Truth t;
    if (!truth(p, t))
    {
      continue;
    }
    total += area[i];
    if (std::fabs(Dot(d, t.MaxDirection)) >= limit)
    {
      within += area[i];
    }
  }
  return total > 0.0 ? within / total : 0.0;
}

/// Run the filter with an observer; any warning or error fails the shape.
struct Options
{
  int Field = vtkPrincipalCurvatureDirections::GlobalSmoothing;
  double Length = 0.0; // automatic
  int Smoothing = 4;   // passes of LocalSmoothing
  int Weighting = vtkPrincipalCurvatureDirections::MaxWeights;
};

vtkSmartPointer<vtkPolyData> Run(
  vtkPolyData* mesh, const Options& options, bool& ok, const std::string& what)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkPrincipalCurvatureDirections> filter;
  filter->AddObserver(vtkCommand::WarningEvent, observer);
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->SetFieldSmoothing(options.Field);
  filter->SetSmoothingLength(options.Length);
  filter->SetSmoothingIterations(options.Smoothing);
  filter->SetNormalWeighting(options.Weighting);
  filter->SetInputData(mesh);
  filter->Update();
  ok &= Check(!observer->GetWarning() && !observer->GetError(),
    what + ": no warning on a clean mesh" +
      (observer->GetWarning() ? " (got: " + observer->GetWarningMessage() + ")" : ""));
  ok &= Check(filter->GetNumberOfUndefinedPoints() == 0, what + ": every point has an estimate");
  std::cout << what << ": " << filter->GetNumberOfSingularities() << " singular triangles of "
            << filter->GetNumberOfTriangles() << std::endl;
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

struct Bounds
{
  double MeanAngle;
  double P95Angle;
  double MeanK;
  double P95K;
};

bool Assess(const std::string& what, vtkPolyData* mesh, const TruthFunction& truth,
  const Bounds& bounds, const Options& options = Options(), Errors* keep = nullptr)
{
  bool ok = true;
  auto out = Run(mesh, options, ok, what);
  Errors e = Compare(mesh, out, truth);
  std::vector<double> k;
  k.insert(k.end(), e.K1.begin(), e.K1.end());
  k.insert(k.end(), e.K2.begin(), e.K2.end());
  std::ostringstream m;
  m << std::fixed << std::setprecision(3) << what << " (" << e.Angle.size() << " of "
    << mesh->GetNumberOfPoints() << " points compared): measured angle mean " << Mean(e.Angle)
    << " deg, p95 " << Percentile(e.Angle, 0.95) << " deg, max " << Percentile(e.Angle, 1.0)
    << " deg; k1 rel. error mean " << Mean(e.K1) << ", p95 " << Percentile(e.K1, 0.95)
    << "; k2 rel. error mean " << Mean(e.K2) << ", p95 " << Percentile(e.K2, 0.95)
    << "; worst |d.n| " << e.WorstTangent;
  std::cout << m.str() << std::endl;
  ok &= Check(e.Finite, what + ": all values finite, anisotropy in [0,1]");
  ok &= Check(e.Ordered, what + ": k1 >= k2 everywhere");
  ok &= Check(e.WorstUnit < 1e-5, what + ": directions are unit vectors");
  ok &= Check(e.WorstOrthogonal < 1e-5, what + ": max and min directions are orthogonal");
  ok &= Check(e.WorstTangent < 0.1, what + ": directions are tangent (|d.n| < 0.1)");
  ok &= Check(e.Angle.size() > 100, what + ": enough points compared");
  std::ostringstream b;
  b << what << ": angle error mean < " << bounds.MeanAngle << " deg, p95 < " << bounds.P95Angle
    << " deg";
  ok &=
    Check(Mean(e.Angle) < bounds.MeanAngle && Percentile(e.Angle, 0.95) < bounds.P95Angle, b.str());
  std::ostringstream c;
  c << what << ": curvature error (relative) mean < " << bounds.MeanK << ", p95 < " << bounds.P95K;
  ok &= Check(Mean(k) < bounds.MeanK && Percentile(k, 0.95) < bounds.P95K, c.str());
  if (keep)
  {
    *keep = e;
  }
  return ok;
}

/// Deterministic random numbers in [0,1).
struct Random
{
  std::uint64_t State;
  double Next()
  {
    this->State = this->State * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(this->State >> 11) * (1.0 / 9007199254740992.0);
  }
};

/// A cylinder of radius r about the y axis, y in [0, h], irregular triangles, no normals.
vtkSmartPointer<vtkPolyData> IrregularCylinder(double r, double h, int around, int along)
{
  Random random{ 7 };
  vtkNew<vtkPoints> points;
  for (int j = 0; j < along; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      const double ji = (j == 0 || j == along - 1) ? 0.0 : 0.6 * (random.Next() - 0.5);
      const double u = 2.0 * Pi * (i + 0.6 * (random.Next() - 0.5)) / around;
      const double y = h * (j + ji) / (along - 1);
      points->InsertNextPoint(r * std::sin(u), y, r * std::cos(u));
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j + 1 < along; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      const vtkIdType a = j * around + i;
      const vtkIdType b = j * around + (i + 1) % around;
      const vtkIdType c = (j + 1) * around + (i + 1) % around;
      const vtkIdType d = (j + 1) * around + i;
      if (random.Next() < 0.5)
      {
        const vtkIdType t1[3] = { a, b, c };
        const vtkIdType t2[3] = { a, c, d };
        polys->InsertNextCell(3, t1);
        polys->InsertNextCell(3, t2);
      }
      else
      {
        const vtkIdType t1[3] = { a, b, d };
        const vtkIdType t2[3] = { b, c, d };
        polys->InsertNextCell(3, t1);
        polys->InsertNextCell(3, t2);
      }
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// Cylinder about the y axis: max direction around, min along the axis.
TruthFunction CylinderTruth(double r)
{
  return [r](const double p[3], Truth& t)
  {
    const double rho = std::sqrt(p[0] * p[0] + p[2] * p[2]);
    t.Normal[0] = p[0] / rho;
    t.Normal[1] = 0.0;
    t.Normal[2] = p[2] / rho;
    t.MaxDirection[0] = -p[2] / rho;
    t.MaxDirection[1] = 0.0;
    t.MaxDirection[2] = p[0] / rho;
    t.K1 = 1.0 / r;
    t.K2 = 0.0;
    return true;
  };
}

/// Torus about the z axis: x = (R + r cos v) cos u, y = (R + r cos v) sin u, z = r sin v.
TruthFunction TorusTruth(double R, double r)
{
  return [R, r](const double p[3], Truth& t)
  {
    const double u = std::atan2(p[1], p[0]);
    const double rho = std::sqrt(p[0] * p[0] + p[1] * p[1]);
    const double v = std::atan2(p[2], rho - R);
    t.Normal[0] = std::cos(v) * std::cos(u);
    t.Normal[1] = std::cos(v) * std::sin(u);
    t.Normal[2] = std::sin(v);
    // meridian (around the tube), the direction of 1/r
    t.MaxDirection[0] = -std::sin(v) * std::cos(u);
    t.MaxDirection[1] = -std::sin(v) * std::sin(u);
    t.MaxDirection[2] = std::cos(v);
    t.K1 = 1.0 / r;
    t.K2 = std::cos(v) / (R + r * std::cos(v));
    return true;
  };
}

/**
 * Ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1: the second fundamental form of a level set
 * is H / |grad F| on the tangent plane (H the Hessian of F), here diag(1/a^2, 1/b^2,
 * 1/c^2) / |(x/a^2, y/b^2, z/c^2)| for F = (x^2/a^2 + ...) / 2. Compared where the
 * analytic anisotropy |k1-k2|/(|k1|+|k2|) exceeds `minAnisotropy`.
 */
bool EllipsoidTruthAt(
  double a, double b, double c, double minAnisotropy, const double p[3], Truth& t)
{
  const double h[3] = { 1.0 / (a * a), 1.0 / (b * b), 1.0 / (c * c) };
  double g[3] = { p[0] * h[0], p[1] * h[1], p[2] * h[2] };
  const double gl = std::sqrt(Dot(g, g));
  for (int k = 0; k < 3; ++k)
  {
    t.Normal[k] = g[k] / gl;
  }
  // tangent frame
  double axis[3] = { 1.0, 0.0, 0.0 };
  if (std::fabs(t.Normal[0]) > 0.6)
  {
    axis[0] = 0.0;
    axis[1] = 1.0;
  }
  double e1[3], e2[3];
  Cross(t.Normal, axis, e1);
  Normalize(e1);
  Cross(t.Normal, e1, e2);
  auto form = [&](const double x[3], const double y[3])
  { return (h[0] * x[0] * y[0] + h[1] * x[1] * y[1] + h[2] * x[2] * y[2]) / gl; };
  const double s11 = form(e1, e1), s12 = form(e1, e2), s22 = form(e2, e2);
  const double mean = 0.5 * (s11 + s22);
  const double rad = std::sqrt(0.25 * (s11 - s22) * (s11 - s22) + s12 * s12);
  t.K1 = mean + rad;
  t.K2 = mean - rad;
  const double theta = 0.5 * std::atan2(2.0 * s12, s11 - s22);
  for (int k = 0; k < 3; ++k)
  {
    t.MaxDirection[k] = std::cos(theta) * e1[k] + std::sin(theta) * e2[k];
  }
  return (t.K1 - t.K2) / (std::fabs(t.K1) + std::fabs(t.K2)) > minAnisotropy;
}

vtkSmartPointer<vtkPolyData> Parametric(vtkParametricFunction* function, int u, int v, bool normals)
{
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(function);
  source->SetUResolution(u);
  source->SetVResolution(v);
  source->SetGenerateNormals(normals);
  source->SetScalarModeToNone();
  // merge the seams (and the poles of the ellipsoid); drop the triangles that collapse
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(source->GetOutputPort());
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  clean->ConvertStripsToPolysOff();
  clean->SetTolerance(1e-9);
  clean->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(clean->GetOutput());
  return mesh;
}

/// The point of `mesh` nearest to `p`.
vtkIdType Nearest(vtkPolyData* mesh, const double p[3])
{
  vtkIdType best = -1;
  double bestD = 1e300;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double q[3];
    mesh->GetPoint(i, q);
    const double d =
      (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
    if (d < bestD)
    {
      bestD = d;
      best = i;
    }
  }
  return best;
}

/// Move every point along the analytic normal by uniform noise in [-amplitude, amplitude].
void AddNormalNoise(vtkPolyData* mesh, const TruthFunction& truth, double amplitude)
{
  Random random{ 11 };
  vtkNew<vtkPoints> points;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    Truth t;
    truth(p, t);
    const double s = amplitude * (2.0 * random.Next() - 1.0);
    points->InsertNextPoint(p[0] + s * t.Normal[0], p[1] + s * t.Normal[1], p[2] + s * t.Normal[2]);
  }
  mesh->SetPoints(points);
  mesh->GetPointData()->SetNormals(nullptr);
}
}

int TestPrincipalCurvatureDirections(int, char*[])
{
  bool ok = true;

  // cylinder: vtkCylinderSource (one row of quads, its own normals)
  {
    const double r = 0.5;
    vtkNew<vtkCylinderSource> cylinder;
    cylinder->SetRadius(r);
    cylinder->SetHeight(2.0);
    cylinder->SetResolution(128);
    cylinder->CappingOff();
    cylinder->Update();
    ok &= Assess("cylinder (vtkCylinderSource)", cylinder->GetOutput(), CylinderTruth(r),
      Bounds{ 0.1, 0.1, 0.001, 0.001 });
  }

  // cylinder of irregular triangles, normals computed by the filter with either weighting
  {
    const double r = 1.0;
    auto mesh = IrregularCylinder(r, 3.0, 64, 33);
    ok &= Assess(
      "irregular cylinder (Max normals)", mesh, CylinderTruth(r), Bounds{ 0.5, 1.0, 0.04, 0.1 });
    Options area;
    area.Weighting = vtkPrincipalCurvatureDirections::AreaWeights;
    ok &= Assess("irregular cylinder (area-weighted normals)", mesh, CylinderTruth(r),
      Bounds{ 2.5, 5.0, 0.15, 0.4 }, area);
  }

  // torus, with the source's normals and with normals computed by the filter
  const double R = 1.0, r = 0.4;
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(R);
  torus->SetCrossSectionRadius(r);
  {
    ok &= Assess("torus (source normals)", Parametric(torus, 96, 48, true), TorusTruth(R, r),
      Bounds{ 1.0, 1.5, 0.005, 0.01 });
    ok &= Assess("torus (computed normals)", Parametric(torus, 96, 48, false), TorusTruth(R, r),
      Bounds{ 1.0, 1.5, 0.005, 0.01 });
  }

  // ellipsoid, away from the umbilics and at the axis ends
  {
    const double a = 3.0, b = 2.0, c = 1.2;
    vtkNew<vtkParametricEllipsoid> ellipsoid;
    ellipsoid->SetXRadius(a);
    ellipsoid->SetYRadius(b);
    ellipsoid->SetZRadius(c);
    auto mesh = Parametric(ellipsoid, 129, 65, false);
    // the estimate itself (local passes), away from the umbilics
    Options local;
    local.Field = vtkPrincipalCurvatureDirections::LocalSmoothing;
    ok &= Assess(
      "ellipsoid (anisotropy > 0.1, local smoothing)", mesh,
      [=](const double p[3], Truth& t) { return EllipsoidTruthAt(a, b, c, 0.1, p, t); },
      Bounds{ 0.5, 1.5, 0.01, 0.03 }, local);

    // the global field against the lines of curvature over the whole surface, the
    // umbilics included: within 3 degrees over 95% of the area, at a smoothing length
    // of 0.5 (the ellipsoid's radii of curvature are about 0.5 to 7.5)
    Options global;
    global.Length = 0.5;
    bool fine = true;
    auto field = Run(mesh, global, fine, "ellipsoid, global line field, L = 0.5");
    const double share = AreaWithin(
      field, [=](const double p[3], Truth& t) { return EllipsoidTruthAt(a, b, c, -1.0, p, t); },
      3.0);
    ok &= fine &&
      Check(share >= 0.95,
        "ellipsoid, global field (L = 0.5): within 3 deg of the lines of curvature over " +
          Num(100.0 * share) + "% of the area (>= 95%)");
    // a line field on a closed surface of genus 0 turns by 2 turns in all: at least 4
    // half-turns; the ellipsoid needs no more than its 4 umbilics
    vtkNew<vtkPrincipalCurvatureDirections> count;
    count->SetInputData(mesh);
    count->SetSmoothingLength(0.5);
    count->Update();
    ok &= Check(count->GetNumberOfSingularities() >= 4 && count->GetNumberOfSingularities() <= 8,
      "ellipsoid, global field: 4 to 8 singular triangles (" +
        Num(count->GetNumberOfSingularities()) + ")");

    // axis ends: the lines of curvature there are the other two axes
    bool dummy = true;
    auto out = Run(mesh, local, dummy, "ellipsoid axis ends");
    vtkDataArray* dmax = out->GetPointData()->GetArray("MaxCurvatureDirection");
    vtkDataArray* kmax = out->GetPointData()->GetArray("MaxCurvature");
    vtkDataArray* kmin = out->GetPointData()->GetArray("MinCurvature");
    const double radii[3] = { a, b, c };
    double worstAngle = 0.0, worstK = 0.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int side = -1; side <= 1; side += 2)
      {
        double end[3] = { 0.0, 0.0, 0.0 };
        end[axis] = side * radii[axis];
        const vtkIdType i = Nearest(out, end);
        double p[3];
        out->GetPoint(i, p);
        const double gap = std::sqrt((p[0] - end[0]) * (p[0] - end[0]) +
          (p[1] - end[1]) * (p[1] - end[1]) + (p[2] - end[2]) * (p[2] - end[2]));
        // the other axes: curvature radii[axis] / radii[other]^2, larger for the shorter
        Truth t;
        EllipsoidTruthAt(a, b, c, 0.0, p, t);
        const int o1 = (axis + 1) % 3, o2 = (axis + 2) % 3;
        const int shortAxis = radii[o1] < radii[o2] ? o1 : o2;
        const double wantK1 = t.K1, wantK2 = t.K2;
        double d[3];
        dmax->GetTuple(i, d);
        const double angle = std::acos(std::min(1.0, std::fabs(Dot(d, t.MaxDirection)))) * Degree;
        const double k1 = kmax->GetTuple1(i), k2 = kmin->GetTuple1(i);
        const double errK = std::max(std::fabs(k1 - wantK1), std::fabs(k2 - wantK2)) / wantK1;
        std::cout << std::fixed << std::setprecision(4) << "ellipsoid axis end "
                  << "xyz"[axis] << (side > 0 ? "+" : "-") << " (nearest point " << gap
                  << " away, max direction " << std::fabs(t.MaxDirection[shortAxis])
                  << " along the "
                  << "xyz"[shortAxis] << " axis): angle error " << angle << " deg, k1 " << k1
                  << " (" << wantK1 << "), k2 " << k2 << " (" << wantK2 << ")" << std::endl;
        ok &= Check(gap < 0.02 && std::fabs(t.MaxDirection[shortAxis]) > 0.999,
          "ellipsoid: a point next to the axis end, max direction along the shorter axis");
        worstAngle = std::max(worstAngle, angle);
        worstK = std::max(worstK, errK);
      }
    }
    std::ostringstream m;
    m << "ellipsoid axis ends: max direction along the shorter other axis within 2 deg (worst "
      << worstAngle << "), curvatures within 3% (worst " << worstK << ")";
    ok &= Check(worstAngle < 2.0 && worstK < 0.03, m.str());
  }

  // torus: the global field (default length) within 3 degrees over 95% of the area
  {
    auto mesh = Parametric(torus, 96, 48, false);
    bool fine = true;
    auto field = Run(mesh, Options(), fine, "torus, global line field");
    const double share = AreaWithin(field, TorusTruth(R, r), 3.0);
    ok &= fine &&
      Check(share >= 0.95,
        "torus, global field: within 3 deg of the lines of curvature over " + Num(100.0 * share) +
          "% of the area (>= 95%)");
  }

  // noisy torus: the tensor smoothing of the line field lowers the angle error, and
  // the global field more
  {
    auto mesh = Parametric(torus, 96, 48, false);
    AddNormalNoise(mesh, TorusTruth(R, r), 0.002);
    Options raw;
    raw.Field = vtkPrincipalCurvatureDirections::LocalSmoothing;
    raw.Smoothing = 0;
    Options local = raw;
    local.Smoothing = 4;
    Errors before, after, global;
    ok &= Assess("noisy torus, no smoothing", mesh, TorusTruth(R, r),
      Bounds{ 5.0, 12.0, 0.15, 0.3 }, raw, &before);
    ok &= Assess("noisy torus, 4 smoothing passes", mesh, TorusTruth(R, r),
      Bounds{ 1.5, 3.0, 0.15, 0.3 }, local, &after);
    ok &= Assess("noisy torus, global field", mesh, TorusTruth(R, r), Bounds{ 1.5, 3.0, 0.15, 0.3 },
      Options(), &global);
    ok &= Check(Mean(global.Angle) < Mean(after.Angle),
      "the global field is closer to the lines of curvature than the local passes (mean " +
        Num(Mean(global.Angle)) + " against " + Num(Mean(after.Angle)) + " deg)");
    std::ostringstream m;
    m << "smoothing lowers the mean angle error on the noisy torus (" << Mean(before.Angle)
      << " -> " << Mean(after.Angle) << " deg) and its p95 (" << Percentile(before.Angle, 0.95)
      << " -> " << Percentile(after.Angle, 0.95) << " deg)";
    ok &= Check(Mean(after.Angle) < 0.7 * Mean(before.Angle) &&
        Percentile(after.Angle, 0.95) < 0.7 * Percentile(before.Angle, 0.95),
      m.str());
  }

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
