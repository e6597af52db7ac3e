// SPDX-License-Identifier: BSD-3-Clause
// Real data, timed: the brain of Debian's mricron-data (ch2bet.nii.gz) as the gallery
// makes it (isosurface at a quarter of the value range, vtkWindowedSincPolyDataFilter
// 30 iterations pass band 0.02, normals), at 2 mm (shrunk by 2, about 88k triangles)
// and at full resolution (1 mm, about 404k triangles).
//
// Printed per resolution: the time of vtkPrincipalCurvatureDirections and of
// vtkCurvatureStrokeCoordinates, the singular triangles of the direction field (where
// it turns by a half-turn, as a line field, and by a quarter-turn, as a cross field,
// per 1000 triangles and per 1000 mm^2), the seam edges and their jumps.
//
// Checks, for the default global line field at a smoothing length of 10 mm: no solver
// error or warning from either filter and a relative residual below 1e-6 (the mesh's
// own warnings, a few degenerate triangles at 1 mm, are allowed); across every seam
// edge (at least 99% of the filter's cut edges are seams of the output), at both ends,
// the jumps of u and v are within 0.02 periods of a whole multiple of the filter's
// (default) period, and on all but 0.1% of the seam edges within 1e-3, with no seam
// conflict (vtkHatchingTest::SeamJumps);
// the processor time of the two filters below 1.5 s at 2 mm and 8 s at 1 mm (the
// targets are 1 s and 4 s; these bounds leave room for a shared machine and catch
// factorisations that spin extra threads, which took up to 1.7 s and 8.3 s; the figures
// are printed); the field has fewer singular triangles per unit area than the earlier
// field (LocalSmoothing of 8 passes, what the gallery used) on the same mesh, both
// counted as line fields, and at 2 mm at most half as many. Wall-clock times are printed
// too. Without mricron-data the test reports skipped (exit 125).
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
/// How far from a whole period a seam's jump may be, in periods (the free jumps are off
/// by up to half a period): 1e-3 on all but a thousandth of the seam edges, and at most
/// SeamWorst on those (a fifth of a pixel at the gallery's zoom, where a period is about
/// ten pixels). VTK 9.7's smoothed brain has 3 of 23,550 edges at 1 mm off by 0.011.
const double SeamTolerance = 1e-3;
const double SeamWorst = 0.02;

/// The global field's smoothing length on the brain, in mm (the gallery's).
const double SmoothingLength = 10.0;

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Measure
{
  double CurvatureSeconds = 0.0;
  double StrokeSeconds = 0.0;
  double CurvatureCPU = 0.0;
  double StrokeCPU = 0.0;
  vtkIdType Triangles = 0;
  double Area = 0.0;
  vtkIdType LineSingular = 0;
  vtkIdType CrossSingular = 0;
  vtkIdType SeamEdges = 0;
  bool Warned = false;
  double Residual = 0.0;
  vtkHatchingTest::SeamMeasure Seams;
  double Period = 0.0;
  vtkIdType Conflicts = 0;
  int Symmetry = 2;
  std::string Warning;
};

Measure Run(vtkPolyData* surface, bool local, const std::string& what)
{
  Measure m;
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->AddObserver(vtkCommand::WarningEvent, observer);
  curvature->AddObserver(vtkCommand::ErrorEvent, observer);
  curvature->SetInputData(surface);
  if (local)
  {
    curvature->SetFieldSmoothingToLocal();
    curvature->SetSmoothingIterations(8);
  }
  else
  {
    curvature->SetSmoothingLength(SmoothingLength);
    // other lengths and the cross field, for a person to try
    if (const char* length = std::getenv("VTKHATCHING_SMOOTHING_LENGTH"))
    {
      curvature->SetSmoothingLength(std::atof(length));
    }
    if (const char* symmetry = std::getenv("VTKHATCHING_FIELD_SYMMETRY"))
    {
      curvature->SetFieldSymmetry(std::atoi(symmetry));
    }
  }
  auto start = std::chrono::steady_clock::now();
  auto cpu = std::clock();
  curvature->Update();
  m.CurvatureSeconds = Since(start);
  m.CurvatureCPU = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
  vtkNew<vtkCurvatureStrokeCoordinates> strokes;
  strokes->AddObserver(vtkCommand::WarningEvent, observer);
  strokes->AddObserver(vtkCommand::ErrorEvent, observer);
  strokes->SetInputConnection(curvature->GetOutputPort());
  start = std::chrono::steady_clock::now();
  cpu = std::clock();
  strokes->Update();
  m.StrokeSeconds = Since(start);
  m.StrokeCPU = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
  m.SeamEdges = strokes->GetNumberOfSeamEdges();
  m.Triangles = curvature->GetNumberOfTriangles();
  m.Warning = observer->GetWarningMessage() + observer->GetErrorMessage();
  // warnings about the mesh (a few degenerate triangles at 1 mm) are the input's; those
  // of the solvers are not
  m.Warned = observer->GetError() || m.Warning.find("residual") != std::string::npos ||
    m.Warning.find("could not be solved") != std::string::npos;
  m.Residual = strokes->GetResidual();
  m.Period = strokes->GetUsedPeriod();
  m.Conflicts = strokes->GetNumberOfSeamConflicts();
  m.Seams =
    vtkHatchingTest::SeamJumps(strokes->GetOutput(), curvature->GetOutput()->GetNumberOfPoints(),
      "CurvatureStrokeCoordinates", m.Period, SeamTolerance);
  m.Symmetry = curvature->GetFieldSmoothing() == vtkPrincipalCurvatureDirections::LocalSmoothing
    ? 2
    : curvature->GetFieldSymmetry();
  m.LineSingular =
    vtkHatchingTest::SingularTriangles(curvature->GetOutput(), "MaxCurvatureDirection", 2, m.Area);
  m.CrossSingular =
    vtkHatchingTest::SingularTriangles(curvature->GetOutput(), "MaxCurvatureDirection", 4, m.Area);
  std::cout << std::fixed << std::setprecision(2) << what << " (smoothing length "
            << curvature->GetUsedSmoothingLength() << " mm): " << m.Triangles << " triangles, "
            << m.Area << " mm^2; curvature directions " << m.CurvatureSeconds
            << " s, stroke coordinates " << m.StrokeSeconds << " s, together "
            << m.CurvatureSeconds + m.StrokeSeconds << " s (processor time " << m.CurvatureCPU
            << " s and " << m.StrokeCPU << " s, together " << m.CurvatureCPU + m.StrokeCPU
            << " s); singular triangles: line field " << m.LineSingular << " ("
            << 1000.0 * m.LineSingular / m.Triangles << " per 1000, "
            << 1000.0 * m.LineSingular / m.Area << " per 1000 mm^2), cross field "
            << m.CrossSingular << " (" << 1000.0 * m.CrossSingular / m.Triangles << " per 1000, "
            << 1000.0 * m.CrossSingular / m.Area << " per 1000 mm^2); " << m.SeamEdges
            << " seam edges (" << m.Seams.Flips << " reflections, " << m.Seams.Ambiguous
            << " of them meeting the relation the gradients do not tell, " << m.Seams.Off
            << " off a whole period of " << m.Period << " mm, worst " << m.Seams.WorstOff
            << " periods)" << (m.Warned ? "; warned: " + m.Warning : "") << std::endl;
  return m;
}
}

int TestCurvatureStrokeCoordinatesBrain(int, char*[])
{
  vtkSmartPointer<vtkImageData> volume = vtkHatchingTest::ReadBrain();
  if (!volume)
  {
    return 125;
  }
  bool ok = true;
  const int factors[2] = { 2, 1 };
  const double limits[2] = { 1.5, 8.0 };
  for (int r = 0; r < 2; ++r)
  {
    const std::string what = factors[r] == 2 ? "2 mm" : "1 mm";
    auto surface = vtkHatchingTest::MakeBrainSurface(volume.GetPointer(), factors[r]);
    const Measure local = Run(surface, true, what + ", 8 local passes");
    const Measure m = Run(surface, false, what + ", global field");
    ok &= Check(!m.Warned && m.Residual < 1e-6,
      what + ": no solver error or warning, residual " + Num(m.Residual) + " (" + m.Warning + ")");
    // (a cut edge between two singular tips separates nothing: no seam of the output)
    ok &= Check(m.Period > 0.0 && m.Conflicts == 0 && m.Seams.Edges <= m.SeamEdges &&
        m.Seams.Edges >= 0.99 * m.SeamEdges && m.Seams.Off <= m.Seams.Edges / 1000 &&
        m.Seams.WorstOff <= SeamWorst,
      what + ": across all " + Num(m.Seams.Edges) + " seam edges the jumps are whole periods of " +
        Num(m.Period) + " mm within " + Num(SeamTolerance) + " (" + Num(m.Seams.Off) +
        " off, at most " + Num(m.Seams.Edges / 1000) + "; worst " + Num(m.Seams.WorstOff) +
        " <= " + Num(SeamWorst) + ", " + Num(m.Conflicts) + " conflicts)");
    const double seconds = m.CurvatureCPU + m.StrokeCPU;
    ok &= Check(seconds < limits[r],
      what + ": both filters in " + Num(seconds) + " s of processor time (< " + Num(limits[r]) +
        ")");
    const double before = local.LineSingular / local.Area;
    const double after = (m.Symmetry == 2 ? m.LineSingular : m.CrossSingular) / m.Area;
    // the gallery's resolution: at most half; full resolution: fewer
    const double share = factors[r] == 2 ? 0.5 : 1.0;
    ok &= Check(after <= share * before,
      what + ": singular triangles per 1000 mm^2 " + Num(1000.0 * after) + ", at most " +
        Num(share) + " times those of the local passes, " + Num(1000.0 * before) + " (ratio " +
        Num(after / before) + ")");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
