// SPDX-License-Identifier: BSD-3-Clause
// vtkPrincipalCurvatureDirections on bad input: a clear warning (or error), a safe output
// (arrays of the right size, finite, zero where undefined), no crash. One case per run,
// chosen by an argument:
//   -nonmanifold  three triangles on one edge, and a fin on a sphere's edge
//   -degenerate   zero-area and repeated-point triangles on a sphere
//   -nan          a NaN point and a NaN input normal on a sphere
//   -empty        no points at all
//   -lines        a polyline only, and points only
//   -names        empty and custom array names
//   -noinput      no input connection (the pipeline's error)
// Away from the defect the sphere keeps k1 = k2 = 1/r.
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkHatchingTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

using vtkHatchingTest::Check;

namespace
{
const char* const Arrays[5] = { "MaxCurvatureDirection", "MinCurvatureDirection", "MaxCurvature",
  "MinCurvature", "CurvatureAnisotropy" };

struct Result
{
  vtkSmartPointer<vtkPolyData> Output;
  std::string Warnings;
  std::string Errors;
  vtkIdType Undefined = 0;
  vtkIdType NonManifold = 0;
  vtkIdType Degenerate = 0;
  vtkIdType InvalidPoints = 0;
};

Result Run(vtkPolyData* input, vtkPrincipalCurvatureDirections* filter = nullptr)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkSmartPointer<vtkPrincipalCurvatureDirections> f = filter;
  if (!f)
  {
    f = vtkSmartPointer<vtkPrincipalCurvatureDirections>::New();
  }
  f->AddObserver(vtkCommand::WarningEvent, observer);
  f->AddObserver(vtkCommand::ErrorEvent, observer);
  f->GetExecutive()->AddObserver(vtkCommand::WarningEvent, observer);
  f->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  if (input)
  {
    f->SetInputData(input);
  }
  f->Update();
  Result r;
  r.Output = vtkSmartPointer<vtkPolyData>::New();
  r.Output->ShallowCopy(f->GetOutput());
  r.Warnings = observer->GetWarningMessage();
  r.Errors = observer->GetErrorMessage();
  r.Undefined = f->GetNumberOfUndefinedPoints();
  r.NonManifold = f->GetNumberOfNonManifoldEdges();
  r.Degenerate = f->GetNumberOfDegenerateTriangles();
  r.InvalidPoints = f->GetNumberOfInvalidPoints();
  f->RemoveObserver(observer);
  f->GetExecutive()->RemoveObserver(observer);
  return r;
}

bool Warns(const Result& r, const std::string& part, const std::string& what)
{
  const bool ok = r.Warnings.find(part) != std::string::npos;
  return Check(ok, what + (ok ? "" : " (got: '" + r.Warnings + "')"));
}

/// The five arrays exist with one tuple per point, are finite, directions unit or zero.
bool SafeOutput(const Result& r, const std::string& what)
{
  bool ok = Check(
    r.Errors.empty(), what + ": no error" + (r.Errors.empty() ? "" : " (got: '" + r.Errors + "')"));
  const vtkIdType n = r.Output->GetNumberOfPoints();
  for (const char* name : Arrays)
  {
    vtkDataArray* a = r.Output->GetPointData()->GetArray(name);
    if (!Check(
          a && a->GetNumberOfTuples() == n, what + ": array " + name + " has a value per point"))
    {
      return false;
    }
    bool finite = true, unitOrZero = true;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double l2 = 0.0;
      for (int k = 0; k < a->GetNumberOfComponents(); ++k)
      {
        const double v = a->GetComponent(i, k);
        finite &= std::isfinite(v);
        l2 += v * v;
      }
      if (a->GetNumberOfComponents() == 3)
      {
        unitOrZero &= l2 == 0.0 || std::fabs(std::sqrt(l2) - 1.0) < 1e-5;
      }
    }
    ok &= Check(finite, what + ": " + name + " is finite");
    if (a->GetNumberOfComponents() == 3)
    {
      ok &= Check(unitOrZero, what + ": " + name + " is unit or zero");
    }
  }
  return ok;
}

/// All arrays of point i are zero.
bool Zero(const Result& r, vtkIdType i)
{
  for (const char* name : Arrays)
  {
    vtkDataArray* a = r.Output->GetPointData()->GetArray(name);
    for (int k = 0; k < a->GetNumberOfComponents(); ++k)
    {
      if (a->GetComponent(i, k) != 0.0)
      {
        return false;
      }
    }
  }
  return true;
}

/// Points farther than `distance` from `centre` keep the unit sphere's curvature.
bool SphereIntact(const Result& r, const double centre[3], double distance, const std::string& what)
{
  vtkDataArray* k1 = r.Output->GetPointData()->GetArray("MaxCurvature");
  vtkDataArray* k2 = r.Output->GetPointData()->GetArray("MinCurvature");
  double worst = 0.0;
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < r.Output->GetNumberOfPoints(); ++i)
  {
    double p[3];
    r.Output->GetPoint(i, p);
    const double d = std::sqrt((p[0] - centre[0]) * (p[0] - centre[0]) +
      (p[1] - centre[1]) * (p[1] - centre[1]) + (p[2] - centre[2]) * (p[2] - centre[2]));
    if (!(d > distance) || std::fabs(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - 1.0) > 1e-6)
    {
      continue;
    }
    worst = std::max(
      worst, std::max(std::fabs(k1->GetTuple1(i) - 1.0), std::fabs(k2->GetTuple1(i) - 1.0)));
    ++count;
  }
  std::ostringstream s;
  s << what << ": away from the defect the sphere keeps k = 1 (" << count << " points, worst error "
    << worst << ")";
  return Check(count > 100 && worst < 0.05, s.str());
}

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(sphere->GetOutput());
  return mesh;
}

bool NonManifold()
{
  bool ok = true;
  // three triangles on the edge 0-1
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  points->InsertNextPoint(1.0, 0.0, 0.0);
  points->InsertNextPoint(0.5, 1.0, 0.0);
  points->InsertNextPoint(0.5, -1.0, 0.2);
  points->InsertNextPoint(0.5, 0.2, 1.0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType t[3][3] = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  for (const auto& tri : t)
  {
    polys->InsertNextCell(3, tri);
  }
  vtkNew<vtkPolyData> fan;
  fan->SetPoints(points);
  fan->SetPolys(polys);
  Result r = Run(fan);
  ok &= Warns(r, "non-manifold", "three triangles on an edge: a non-manifold warning");
  ok &= Check(r.NonManifold == 1, "three triangles on an edge: one non-manifold edge counted");
  ok &= SafeOutput(r, "three triangles on an edge");

  // a fin on a sphere: one triangle more on an edge of the sphere
  auto sphere = Sphere();
  vtkNew<vtkIdList> pts;
  sphere->GetPolys()->GetCellAtId(sphere->GetNumberOfPolys() / 2, pts);
  double a[3], b[3];
  sphere->GetPoint(pts->GetId(0), a);
  sphere->GetPoint(pts->GetId(1), b);
  const vtkIdType tip = sphere->GetPoints()->InsertNextPoint(
    1.3 * (a[0] + b[0]) / 2.0, 1.3 * (a[1] + b[1]) / 2.0, 1.3 * (a[2] + b[2]) / 2.0);
  const vtkIdType fin[3] = { pts->GetId(0), pts->GetId(1), tip };
  sphere->GetPolys()->InsertNextCell(3, fin);
  sphere->GetPointData()->SetNormals(nullptr);
  r = Run(sphere);
  ok &= Warns(r, "non-manifold", "a fin on a sphere: a non-manifold warning");
  ok &= Check(r.NonManifold == 1, "a fin on a sphere: one non-manifold edge counted");
  ok &= SafeOutput(r, "a fin on a sphere");
  ok &= SphereIntact(r, a, 0.4, "a fin on a sphere");
  return ok;
}

bool Degenerate()
{
  bool ok = true;
  auto sphere = Sphere();
  // three collinear new points, and a triangle that repeats a sphere point
  const vtkIdType p0 = sphere->GetPoints()->InsertNextPoint(2.0, 0.0, 0.0);
  const vtkIdType p1 = sphere->GetPoints()->InsertNextPoint(2.5, 0.0, 0.0);
  const vtkIdType p2 = sphere->GetPoints()->InsertNextPoint(3.0, 0.0, 0.0);
  const vtkIdType flat[3] = { p0, p1, p2 };
  sphere->GetPolys()->InsertNextCell(3, flat);
  const vtkIdType repeated[3] = { 5, 5, 6 };
  sphere->GetPolys()->InsertNextCell(3, repeated);
  // and a triangle of three coincident points
  const vtkIdType c0 = sphere->GetPoints()->InsertNextPoint(0.0, 0.0, 3.0);
  const vtkIdType c1 = sphere->GetPoints()->InsertNextPoint(0.0, 0.0, 3.0);
  const vtkIdType c2 = sphere->GetPoints()->InsertNextPoint(0.0, 0.0, 3.0);
  const vtkIdType point[3] = { c0, c1, c2 };
  sphere->GetPolys()->InsertNextCell(3, point);
  sphere->GetPointData()->SetNormals(nullptr);
  Result r = Run(sphere);
  ok &= Warns(r, "degenerate", "degenerate triangles: a warning");
  ok &= Check(r.Degenerate == 3, "degenerate triangles: three counted");
  ok &= SafeOutput(r, "degenerate triangles");
  ok &=
    Check(Zero(r, p0) && Zero(r, p1) && Zero(r, p2) && Zero(r, c0) && Zero(r, c1) && Zero(r, c2),
      "degenerate triangles: their own points get zero arrays");
  ok &= Check(r.Undefined == 6, "degenerate triangles: exactly those six points are undefined");
  const double origin[3] = { 0.0, 0.0, 0.0 };
  ok &= SphereIntact(r, origin, 0.0, "degenerate triangles");
  return ok;
}

bool NaNPoints()
{
  bool ok = true;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto sphere = Sphere();
  const vtkIdType bad = sphere->GetNumberOfPoints() / 2;
  double where[3];
  sphere->GetPoint(bad, where);
  sphere->GetPoints()->SetPoint(bad, nan, 0.0, nan);
  Result r = Run(sphere);
  ok &= Warns(r, "non-finite", "a NaN point: a warning");
  ok &= Check(r.InvalidPoints == 1, "a NaN point: one counted");
  ok &= SafeOutput(r, "a NaN point");
  ok &= Check(Zero(r, bad), "a NaN point: its arrays are zero");
  ok &= Check(r.Undefined == 1, "a NaN point: only it is undefined");
  ok &= SphereIntact(r, where, 0.4, "a NaN point");

  // a NaN input normal: the computed normal is used there
  sphere = Sphere();
  sphere->GetPointData()->GetNormals()->SetTuple3(bad, nan, nan, nan);
  r = Run(sphere);
  ok &= Warns(r, "input normals", "a NaN input normal: a warning");
  ok &= SafeOutput(r, "a NaN input normal");
  ok &= Check(r.Undefined == 0, "a NaN input normal: every point still has an estimate");
  const double far[3] = { 10.0, 10.0, 10.0 };
  ok &= SphereIntact(r, far, 0.0, "a NaN input normal");
  return ok;
}

bool Empty()
{
  bool ok = true;
  vtkNew<vtkPolyData> empty;
  Result r = Run(empty);
  ok &= Warns(r, "empty", "empty input: a warning");
  ok &= Check(r.Output->GetNumberOfPoints() == 0, "empty input: empty output");
  ok &= SafeOutput(r, "empty input");
  return ok;
}

bool Lines()
{
  bool ok = true;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(10);
  for (int i = 0; i < 10; ++i)
  {
    lines->InsertCellPoint(points->InsertNextPoint(std::cos(0.3 * i), std::sin(0.3 * i), 0.1 * i));
  }
  vtkNew<vtkPolyData> polyline;
  polyline->SetPoints(points);
  polyline->SetLines(lines);
  Result r = Run(polyline);
  ok &= Warns(r, "no usable triangles", "lines only: a warning that there are no triangles");
  ok &= Warns(r, "passed through", "lines only: a warning that lines are passed through");
  ok &= SafeOutput(r, "lines only");
  ok &= Check(r.Output->GetNumberOfLines() == 1, "lines only: the line is kept");
  bool zero = true;
  for (vtkIdType i = 0; i < r.Output->GetNumberOfPoints(); ++i)
  {
    zero &= Zero(r, i);
  }
  ok &= Check(zero && r.Undefined == 10, "lines only: every point gets zero arrays");

  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  r = Run(cloud);
  ok &= Warns(r, "no usable triangles", "points only: a warning");
  ok &= SafeOutput(r, "points only");
  return ok;
}

bool Names()
{
  bool ok = true;
  auto sphere = Sphere();
  vtkNew<vtkPrincipalCurvatureDirections> filter;
  filter->SetMaxCurvatureDirectionArrayName("");
  filter->SetMinCurvatureArrayName(nullptr);
  Result r = Run(sphere, filter);
  ok &= Warns(r, "default", "empty and null array names: a warning");
  ok &= SafeOutput(r, "empty and null array names (defaults used)");

  filter->SetMaxCurvatureDirectionArrayName("dmax");
  filter->SetMinCurvatureDirectionArrayName("dmin");
  filter->SetMaxCurvatureArrayName("k1");
  filter->SetMinCurvatureArrayName("k2");
  filter->SetAnisotropyArrayName("aniso");
  r = Run(sphere, filter);
  vtkPointData* pd = r.Output->GetPointData();
  ok &= Check(r.Warnings.empty(), "custom names: no warning");
  ok &= Check(pd->GetArray("dmax") && pd->GetArray("dmin") && pd->GetArray("k1") &&
      pd->GetArray("k2") && pd->GetArray("aniso") && !pd->GetArray("MaxCurvature"),
    "custom names: the arrays carry them");
  std::ostringstream print;
  filter->Print(print);
  ok &= Check(print.str().find("dmax") != std::string::npos, "PrintSelf shows the names");
  return ok;
}

bool NoInput()
{
  Result r = Run(nullptr);
  // the message itself is not printed: it starts with ctest's failure marker
  const bool ok = r.Errors.find("0 connections") != std::string::npos;
  return Check(ok, "no input connection: the pipeline reports an error that names the port");
}
}

int TestPrincipalCurvatureDirectionsBadInput(int argc, char* argv[])
{
  bool ok = true;
  bool any = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    bool known = true;
    if (a == "-nonmanifold")
    {
      ok &= NonManifold();
    }
    else if (a == "-degenerate")
    {
      ok &= Degenerate();
    }
    else if (a == "-nan")
    {
      ok &= NaNPoints();
    }
    else if (a == "-empty")
    {
      ok &= Empty();
    }
    else if (a == "-lines")
    {
      ok &= Lines();
    }
    else if (a == "-names")
    {
      ok &= Names();
    }
    else if (a == "-noinput")
    {
      ok &= NoInput();
    }
    else
    {
      known = false;
    }
    any |= known;
  }
  if (!any)
  {
    // no case named: run them all
    ok &= NonManifold();
    ok &= Degenerate();
    ok &= NaNPoints();
    ok &= Empty();
    ok &= Lines();
    ok &= Names();
    ok &= NoInput();
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
