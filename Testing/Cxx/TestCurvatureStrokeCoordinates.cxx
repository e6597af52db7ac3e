// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvatureStrokeCoordinates against analytic directions. Per triangle, the
// gradients of the two coordinates (u grows along the maximum curvature direction, v
// along the minimum one) are compared with the analytic principal directions:
// - a cylinder of irregular triangles (jittered points, random diagonals): u around,
//   v along the axis; the cut that opens the loop around leaves v continuous;
// - a torus: u along the meridians (around the tube), v along the parallels, whose
//   field is not a gradient (the spacing of its strokes must vary, the direction not);
//   with free jumps across the seams (IntegerJumps off), the default DirectionWeight
//   keeps v's strokes on the parallels at least twice as well as weight 1.
// Angles are between lines (no sign), away from seam triangles (whose corners were
// duplicated). Also: the spacing of the cylinder's v (|grad v| = 1: model units), the
// cylinder has a short seam whose points are added to the output (the output has the
// input's points plus the reported seam points, and there are some), and bad input (no direction
// array, empty mesh, NaN points, non-manifold edges, vertices and lines) gives a clear message and
// a usable output.
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
const double Pi = 3.14159265358979323846;

struct Random
{
  std::uint64_t State;
  double Next()
  {
    this->State = this->State * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(this->State >> 11) * (1.0 / 9007199254740992.0);
  }
};

/// A cylinder of radius r about the y axis, y in [0, h], irregular triangles.
vtkSmartPointer<vtkPolyData> IrregularCylinder(double r, double h, int around, int along)
{
  Random random{ 11 };
  vtkNew<vtkPoints> points;
  for (int j = 0; j < along; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      const double jj = (j == 0 || j == along - 1) ? 0.0 : 0.6 * (random.Next() - 0.5);
      const double a = 2.0 * Pi * (i + 0.6 * (random.Next() - 0.5)) / around;
      points->InsertNextPoint(r * std::sin(a), h * (j + jj) / (along - 1), r * std::cos(a));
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
      const bool flip = random.Next() < 0.5;
      const vtkIdType t1[3] = { a, b, flip ? c : d };
      const vtkIdType t2[3] = { flip ? a : b, c, d };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// Analytic unit directions at p: along which u and v should grow.
using Truth = std::function<void(const double p[3], double du[3], double dv[3])>;

/// Gradient of the scalar s (per corner) over triangle (a, b, c) in its plane.
bool Gradient(const double a[3], const double b[3], const double c[3], double sa, double sb,
  double sc, double g[3])
{
  double e1[3], e2[3];
  for (int k = 0; k < 3; ++k)
  {
    e1[k] = b[k] - a[k];
    e2[k] = c[k] - a[k];
  }
  const double d11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  const double d12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
  const double d22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
  const double det = d11 * d22 - d12 * d12;
  if (!(det > 0.0))
  {
    return false;
  }
  // g = alpha e1 + beta e2 with g.e1 = sb - sa, g.e2 = sc - sa
  const double r1 = sb - sa;
  const double r2 = sc - sa;
  const double alpha = (r1 * d22 - r2 * d12) / det;
  const double beta = (r2 * d11 - r1 * d12) / det;
  for (int k = 0; k < 3; ++k)
  {
    g[k] = alpha * e1[k] + beta * e2[k];
  }
  return true;
}

double LineAngle(const double g[3], const double d[3])
{
  const double gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(gl > 0.0))
  {
    return 90.0;
  }
  const double c = std::fabs(g[0] * d[0] + g[1] * d[1] + g[2] * d[2]) / gl;
  return std::acos(std::min(1.0, c)) * 180.0 / Pi;
}

struct Stats
{
  double MeanU = 0, P95U = 0, MeanV = 0, P95V = 0, MeanLengthV = 0;
  vtkIdType Used = 0;
};

double Percentile(std::vector<double> values, double q)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * (values.size() - 1))];
}

/// Angle statistics of the coordinates' gradients over the triangles whose corners
/// are all original points (seam triangles have a duplicated corner).
Stats Measure(vtkPolyData* out, vtkIdType originalPoints, const Truth& truth)
{
  Stats s;
  vtkDataArray* uv = out->GetPointData()->GetArray("CurvatureStrokeCoordinates");
  if (!uv)
  {
    return s;
  }
  std::vector<double> au, av;
  double lengthV = 0.0;
  vtkCellArray* polys = out->GetPolys();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, ids);
    bool seam = false;
    double p[3][3];
    double u[3], v[3];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType id = ids->GetId(k);
      seam |= id >= originalPoints;
      out->GetPoint(id, p[k]);
      u[k] = uv->GetComponent(id, 0);
      v[k] = uv->GetComponent(id, 1);
    }
    if (seam)
    {
      continue;
    }
    double gu[3], gv[3];
    if (!Gradient(p[0], p[1], p[2], u[0], u[1], u[2], gu) ||
      !Gradient(p[0], p[1], p[2], v[0], v[1], v[2], gv))
    {
      continue;
    }
    double centre[3];
    for (int k = 0; k < 3; ++k)
    {
      centre[k] = (p[0][k] + p[1][k] + p[2][k]) / 3.0;
    }
    double du[3], dv[3];
    truth(centre, du, dv);
    au.push_back(LineAngle(gu, du));
    av.push_back(LineAngle(gv, dv));
    lengthV += std::sqrt(gv[0] * gv[0] + gv[1] * gv[1] + gv[2] * gv[2]);
  }
  s.Used = static_cast<vtkIdType>(au.size());
  if (s.Used == 0)
  {
    return s;
  }
  for (std::size_t k = 0; k < au.size(); ++k)
  {
    s.MeanU += au[k] / au.size();
    s.MeanV += av[k] / av.size();
  }
  s.P95U = Percentile(au, 0.95);
  s.P95V = Percentile(av, 0.95);
  s.MeanLengthV = lengthV / s.Used;
  return s;
}

std::string Describe(const Stats& s)
{
  std::ostringstream o;
  o << s.Used << " triangles; u: mean " << s.MeanU << " deg, 95% " << s.P95U << " deg; v: mean "
    << s.MeanV << " deg, 95% " << s.P95V << " deg";
  return o.str();
}

struct Run
{
  vtkSmartPointer<vtkPolyData> Output;
  vtkSmartPointer<vtkCurvatureStrokeCoordinates> Filter;
  double Seconds = 0.0;
};

Run Coordinates(vtkPolyData* mesh)
{
  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->SetInputData(mesh);
  Run run;
  run.Filter = vtkSmartPointer<vtkCurvatureStrokeCoordinates>::New();
  run.Filter->SetInputConnection(curvature->GetOutputPort());
  curvature->Update();
  const auto start = std::chrono::steady_clock::now();
  run.Filter->Update();
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.Output = run.Filter->GetOutput();
  return run;
}

bool BadInput()
{
  bool ok = true;
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();

  // no direction array: an error naming the filter to run, the input passed through
  {
    vtkNew<vtkCurvatureStrokeCoordinates> filter;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->AddObserver(vtkCommand::WarningEvent, observer);
    filter->SetInputConnection(sphere->GetOutputPort());
    filter->Update();
    ok &= vtkHatchingTest::Says(
      observer, true, "vtkPrincipalCurvatureDirections", "no direction array: error");
    ok &=
      Check(filter->GetOutput()->GetNumberOfPoints() == sphere->GetOutput()->GetNumberOfPoints(),
        "no direction array: the input passed through");
    filter->SetDirectionArrayName("Normals"); // 3 components: used as a field
    filter->Update();
    ok &= Check(!observer->GetError() &&
        filter->GetOutput()->GetPointData()->GetArray("CurvatureStrokeCoordinates"),
      "any 3-component array serves as the field");
    observer->Clear();
  }

  // empty input
  {
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkCurvatureStrokeCoordinates> filter;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->AddObserver(vtkCommand::WarningEvent, observer);
    filter->SetInputData(empty);
    filter->Update();
    ok &= vtkHatchingTest::Says(observer, false, "empty", "empty input: warning");
  }

  // NaN point, a degenerate triangle, a non-manifold fin and a line, on a sphere with
  // directions
  {
    vtkNew<vtkPrincipalCurvatureDirections> curvature;
    curvature->SetInputConnection(sphere->GetOutputPort());
    curvature->Update();
    vtkNew<vtkPolyData> mesh;
    mesh->DeepCopy(curvature->GetOutput());
    vtkPoints* points = mesh->GetPoints();
    const vtkIdType nan = points->InsertNextPoint(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    const vtkIdType far = points->InsertNextPoint(2.0, 2.0, 2.0);
    vtkPointData* pd = mesh->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = pd->GetArray(a);
      for (vtkIdType i = nan; i <= far; ++i)
      {
        for (int k = 0; k < array->GetNumberOfComponents(); ++k)
        {
          array->InsertComponent(i, k, 0.0);
        }
      }
    }
    pd->GetArray("MaxCurvatureDirection")
      ->SetTuple3(far, std::numeric_limits<double>::quiet_NaN(), 0, 0);
    vtkIdType cell[3] = { 0, 1, nan };
    mesh->GetPolys()->InsertNextCell(3, cell);
    vtkIdType degenerate[3] = { 2, 2, 3 };
    mesh->GetPolys()->InsertNextCell(3, degenerate);
    // a fin on the edge of the first triangle: that edge has three triangles
    vtkIdList* first = vtkIdList::New();
    mesh->GetPolys()->GetCellAtId(0, first);
    vtkIdType fin[3] = { first->GetId(0), first->GetId(1), far };
    first->Delete();
    mesh->GetPolys()->InsertNextCell(3, fin);
    vtkNew<vtkCellArray> lines;
    vtkIdType line[2] = { 0, 1 };
    lines->InsertNextCell(2, line);
    mesh->SetLines(lines);
    vtkNew<vtkCurvatureStrokeCoordinates> filter;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->AddObserver(vtkCommand::WarningEvent, observer);
    filter->SetInputData(mesh);
    filter->Update();
    ok &= Check(!observer->GetError(), "bad cells: no error");
    ok &= Check(observer->GetWarning(), "bad cells: warnings");
    observer->Clear();
    vtkPolyData* out = filter->GetOutput();
    vtkDataArray* uv = out->GetPointData()->GetArray("CurvatureStrokeCoordinates");
    bool finite = uv != nullptr;
    for (vtkIdType i = 0; uv && i < uv->GetNumberOfTuples(); ++i)
    {
      finite &= std::isfinite(uv->GetComponent(i, 0)) && std::isfinite(uv->GetComponent(i, 1));
    }
    ok &= Check(finite, "bad cells: every coordinate finite");
    ok &= Check(filter->GetNumberOfTriangles() == sphere->GetOutput()->GetNumberOfPolys() + 1,
      "bad cells: the NaN and degenerate triangles dropped, the fin kept (" +
        Num(filter->GetNumberOfTriangles()) + ")");
    ok &= Check(out->GetNumberOfLines() == 0, "bad cells: lines dropped");
  }
  return ok;
}
}

int TestCurvatureStrokeCoordinates(int, char*[])
{
  bool ok = true;

  // cylinder: r = 1, height 3, irregular triangles
  {
    auto mesh = IrregularCylinder(1.0, 3.0, 96, 49);
    Run run = Coordinates(mesh);
    Truth truth = [](const double p[3], double du[3], double dv[3])
    {
      const double rho = std::sqrt(p[0] * p[0] + p[2] * p[2]);
      du[0] = p[2] / rho; // around (either sense)
      du[1] = 0.0;
      du[2] = -p[0] / rho;
      dv[0] = 0.0; // along the axis
      dv[1] = 1.0;
      dv[2] = 0.0;
    };
    Stats s = Measure(run.Output, mesh->GetNumberOfPoints(), truth);
    std::cout << "cylinder: " << Describe(s) << "; |grad v| " << s.MeanLengthV << "; "
              << run.Filter->GetNumberOfSeamEdges() << " seam edges, "
              << run.Filter->GetNumberOfSeamPoints() << " seam points, "
              << "residual " << run.Filter->GetResidual() << ", " << run.Seconds << " s"
              << std::endl;
    ok &= Check(s.Used > 0.9 * mesh->GetNumberOfCells(), "cylinder: most triangles measured");
    ok &= Check(s.MeanU < 2.0 && s.P95U < 5.0, "cylinder u (around): mean < 2, 95% < 5 deg");
    ok &= Check(s.MeanV < 2.0 && s.P95V < 5.0, "cylinder v (along): mean < 2, 95% < 5 deg");
    ok &= Check(std::fabs(s.MeanLengthV - 1.0) < 0.05, "cylinder: |grad v| = 1 within 5%");
    // one cut from boundary to boundary opens the loop: about one edge per row
    ok &= Check(
      run.Filter->GetNumberOfSeamEdges() > 0 && run.Filter->GetNumberOfSeamEdges() < 4 * 49,
      "cylinder: a seam, and a short one (" + Num(run.Filter->GetNumberOfSeamEdges()) + " edges)");
    // every seam point is a duplicate appended after the input's points
    ok &= Check(run.Filter->GetNumberOfSeamPoints() > 0 &&
        run.Output->GetNumberOfPoints() ==
          mesh->GetNumberOfPoints() + run.Filter->GetNumberOfSeamPoints(),
      "cylinder: seam points added (" + Num(run.Filter->GetNumberOfSeamPoints()) + ", output " +
        Num(run.Output->GetNumberOfPoints()) + " points, input " + Num(mesh->GetNumberOfPoints()) +
        ")");
  }

  // torus: R = 1, r = 0.4 (parametric source, about z)
  {
    vtkNew<vtkParametricTorus> torus;
    torus->SetRingRadius(1.0);
    torus->SetCrossSectionRadius(0.4);
    vtkNew<vtkParametricFunctionSource> source;
    source->SetParametricFunction(torus);
    source->SetUResolution(120);
    source->SetVResolution(48);
    source->SetScalarModeToNone();
    vtkNew<vtkCleanPolyData> clean; // merge the parametric seams
    clean->SetInputConnection(source->GetOutputPort());
    clean->SetTolerance(1e-9);
    clean->ConvertPolysToLinesOff(); // drop the triangles that collapse
    clean->ConvertLinesToPointsOff();
    clean->ConvertPolysToLinesOff(); // drop the triangles that collapse
    clean->ConvertLinesToPointsOff();
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(clean->GetOutputPort());
    normals->SplittingOff();
    normals->Update();
    vtkPolyData* mesh = normals->GetOutput();
    Run run = Coordinates(mesh);
    Truth truth = [](const double p[3], double du[3], double dv[3])
    {
      const double a = std::atan2(p[1], p[0]);
      const double rho = std::sqrt(p[0] * p[0] + p[1] * p[1]);
      const double b = std::atan2(p[2], rho - 1.0);
      du[0] = -std::sin(b) * std::cos(a); // meridian
      du[1] = -std::sin(b) * std::sin(a);
      du[2] = std::cos(b);
      dv[0] = -std::sin(a); // parallel
      dv[1] = std::cos(a);
      dv[2] = 0.0;
    };
    Stats s = Measure(run.Output, mesh->GetNumberOfPoints(), truth);
    std::cout << "torus: " << Describe(s) << "; " << run.Filter->GetNumberOfSeamEdges()
              << " seam edges, residual " << run.Filter->GetResidual() << ", " << run.Seconds
              << " s" << std::endl;
    ok &= Check(s.Used > 0.9 * mesh->GetNumberOfCells(), "torus: most triangles measured");
    ok &= Check(s.MeanU < 2.0 && s.P95U < 5.0, "torus u (meridians): mean < 2, 95% < 5 deg");
    ok &= Check(s.MeanV < 2.0 && s.P95V < 5.0, "torus v (parallels): mean < 2, 95% < 5 deg");
    // with free jumps (the loops' jumps held to whole periods keep v on the parallels
    // at any weight), the plain Poisson fit (DirectionWeight 1) tilts the parallels'
    // strokes
    run.Filter->IntegerJumpsOff();
    run.Filter->Update();
    Stats weighted = Measure(run.Filter->GetOutput(), mesh->GetNumberOfPoints(), truth);
    std::cout << "torus, free jumps: " << Describe(weighted) << std::endl;
    run.Filter->SetDirectionWeight(1.0);
    run.Filter->Update();
    Stats plain = Measure(run.Filter->GetOutput(), mesh->GetNumberOfPoints(), truth);
    std::cout << "torus, free jumps, DirectionWeight 1: " << Describe(plain) << std::endl;
    ok &= Check(plain.MeanV > 2.0 * weighted.MeanV,
      "torus, free jumps: the direction weight keeps the parallels (mean " + Num(weighted.MeanV) +
        " deg against " + Num(plain.MeanV) + " deg at weight 1)");
  }

  ok &= BadInput();
  return ok ? 0 : 1;
}
