// SPDX-License-Identifier: BSD-3-Clause
// Whole periods across the seams of vtkCurvatureStrokeCoordinates (IntegerJumps, the
// default), on a closed torus (R = 1, r = 0.4: a field without singularities, cut
// along two loops, translations only) and a closed ellipsoid (axes 3, 2, 1.2: four
// umbilics, seams where the line field flips, reflections), both through
// vtkPrincipalCurvatureDirections' global field, the parametric seams merged.
//
// Asserted, per surface (vtkHatchingTest::SeamJumps): the filter has seam edges and
// the test finds that many; across every one, at both its ends, the jump of u and of v
// (u2 - u1 across a translation, u2 + u1 across a reflection) is within 1e-3 periods of
// a whole multiple of the period the filter reports using (its default, 1/64 of the
// bounds' diagonal, and an explicit 0.05), and the same at both ends; the ellipsoid's
// seams include reflections; no seam conflict, warning or error, residual below 1e-6.
// The seam distance array (CurvatureStrokeSeamDistance): 0 on every seam copy, within
// [0, 4 periods], some point farther than a period, and along no triangle edge changing
// faster than the edge's length (it is a distance along them).
// The measurement is shown to see breaks: with IntegerJumps off (the free jumps), more
// than half of the seam edges are off a whole period.
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkParametricEllipsoid.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
const double Tolerance = 1e-3; // periods

vtkSmartPointer<vtkPolyData> Closed(vtkParametricFunction* function, int u, int v)
{
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(function);
  source->SetUResolution(u);
  source->SetVResolution(v);
  source->SetScalarModeToNone();
  source->GenerateNormalsOff();
  vtkNew<vtkCleanPolyData> clean; // merge the parametric seams and poles
  clean->SetInputConnection(source->GetOutputPort());
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  clean->SetTolerance(1e-9);
  clean->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(clean->GetOutput());
  return mesh;
}

bool Assess(
  const std::string& what, vtkPolyData* surface, double length, double period, bool expectFlips)
{
  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->SetInputData(surface);
  if (length > 0.0)
  {
    curvature->SetSmoothingLength(length);
  }
  curvature->Update();
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkCurvatureStrokeCoordinates> strokes;
  strokes->AddObserver(vtkCommand::WarningEvent, observer);
  strokes->AddObserver(vtkCommand::ErrorEvent, observer);
  strokes->SetInputConnection(curvature->GetOutputPort());
  strokes->SetPeriod(period);
  strokes->Update();
  const vtkIdType inputPoints = curvature->GetOutput()->GetNumberOfPoints();
  const double used = strokes->GetUsedPeriod();
  const vtkHatchingTest::SeamMeasure m = vtkHatchingTest::SeamJumps(
    strokes->GetOutput(), inputPoints, "CurvatureStrokeCoordinates", used, Tolerance);
  std::cout << what << ": " << strokes->GetNumberOfSeamEdges() << " seam edges (" << m.Edges
            << " found, " << m.Flips << " reflections), " << strokes->GetNumberOfSeamCurves()
            << " seam curves, period " << used << ", off a whole period: " << m.Off << " (worst "
            << m.WorstOff << " periods), residual " << strokes->GetResidual() << std::endl;
  bool ok = Check(strokes->GetNumberOfSeamEdges() > 0 && m.Edges == strokes->GetNumberOfSeamEdges(),
    what + ": the seam edges are found (" + Num(m.Edges) + " of " +
      Num(strokes->GetNumberOfSeamEdges()) + ")");
  ok &= Check(period > 0.0 ? used == period : used > 0.0, what + ": the period is used");
  ok &= Check(m.Off == 0,
    what + ": every jump is within " + Num(Tolerance) + " periods of a whole period (" +
      Num(m.Off) + " off, worst " + Num(m.WorstOff) + ")");
  ok &= Check(!expectFlips || m.Flips > 0, what + ": seams with reflections are measured");
  ok &= Check(strokes->GetNumberOfSeamConflicts() == 0 && !observer->GetWarning() &&
      !observer->GetError() && strokes->GetResidual() < 1e-6,
    what + ": no conflict, warning or error (" + observer->GetWarningMessage() +
      observer->GetErrorMessage() + ")");

  // the seam distances: 0 on the seam copies, within [0, 4 periods], and no steeper than
  // the mesh's edges (a distance along them)
  vtkPolyData* out = strokes->GetOutput();
  vtkDataArray* distance = out->GetPointData()->GetArray("CurvatureStrokeSeamDistance");
  bool distances = distance && distance->GetNumberOfComponents() == 1 &&
    distance->GetNumberOfTuples() == out->GetNumberOfPoints();
  double largest = 0.0;
  double steepest = 0.0;
  for (vtkIdType i = 0; distances && i < out->GetNumberOfPoints(); ++i)
  {
    const double d = distance->GetTuple1(i);
    distances &= d >= 0.0 && d <= 4.0 * used * (1.0 + 1e-6) && (i < inputPoints || d == 0.0);
    largest = std::max(largest, d);
  }
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  auto cells = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); distances && !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      double a[3];
      double b[3];
      out->GetPoint(pts[k], a);
      out->GetPoint(pts[(k + 1) % npts], b);
      const double edge = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      const double change =
        std::abs(distance->GetTuple1(pts[k]) - distance->GetTuple1(pts[(k + 1) % npts]));
      steepest = std::max(steepest, edge > 0.0 ? change / edge : 0.0);
    }
  }
  ok &= Check(distances && largest > used && steepest <= 1.0 + 1e-4,
    what + ": seam distances 0 on the seam copies, up to 4 periods (largest " + Num(largest) +
      "), changing at most as fast as along the edges (" + Num(steepest) + ")");

  // the free jumps break (the measurement sees them)
  vtkNew<vtkCurvatureStrokeCoordinates> free;
  free->SetInputConnection(curvature->GetOutputPort());
  free->IntegerJumpsOff();
  free->Update();
  const vtkHatchingTest::SeamMeasure f = vtkHatchingTest::SeamJumps(
    free->GetOutput(), inputPoints, "CurvatureStrokeCoordinates", used, Tolerance);
  std::cout << what << ", free jumps: off a whole period: " << f.Off << " of " << f.Edges
            << std::endl;
  ok &= Check(free->GetUsedPeriod() == 0.0 && 2 * f.Off > f.Edges,
    what + ": with free jumps more than half the seam edges are off (" + Num(f.Off) + " of " +
      Num(f.Edges) + ")");
  return ok;
}
}

int TestCurvatureStrokeCoordinatesSeams(int, char*[])
{
  bool ok = true;
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.4);
  auto ring = Closed(torus, 96, 48);
  ok &= Assess("torus, default period", ring, 0.0, 0.0, false);
  ok &= Assess("torus, period 0.05", ring, 0.0, 0.05, false);

  vtkNew<vtkParametricEllipsoid> ellipsoid;
  ellipsoid->SetXRadius(3.0);
  ellipsoid->SetYRadius(2.0);
  ellipsoid->SetZRadius(1.2);
  auto egg = Closed(ellipsoid, 129, 65);
  ok &= Assess("ellipsoid, default period", egg, 0.5, 0.0, true);
  ok &= Assess("ellipsoid, period 0.05", egg, 0.5, 0.05, true);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
