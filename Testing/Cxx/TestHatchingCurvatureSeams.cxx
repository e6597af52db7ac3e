// SPDX-License-Identifier: BSD-3-Clause
// The built-in stroke map runs across a seam of curvature coordinates as the line screen
// does: no break where the coordinates jump by whole periods.
//
// A unit quad cut along x = 0 (its points there duplicated), with curvature coordinates
// (u, v) = (x, y) on the left and, on the right, the two relations
// vtkCurvatureStrokeCoordinates leaves across a line field's seam: a reflection
// (u, v) = (3P - x, 5P - y) and a translation (x + 3P, y + 5P), P the line screen's
// period (8 ObjectUnit). The seam distance array is |x|. Unlit at grey I under a
// parallel projection, 400x400: the first direction's strokes run along x, across the
// seam. Per image row, the ink 3.5 pixels left and right of the seam is compared (the
// mean absolute difference D over the rows), and the same for the pairs of columns 7
// pixels further left and right (C, their mean: the strokes' own change beside the seam).
// Asserted, for both relations at I = 0.85 (the first direction alone) and 0.55 (both):
// D at most C and under 0.08, and the mean ink within 0.05 of 1 - I (measured once: D
// 0.030 to 0.039, C 0.051 to 0.066). And that D sees a break: with jumps 0.3 periods off
// the whole ones, D at least 2 C (measured 0.30 against 0.049).
// Shown red: without the seam distances (the strokes keep their jitter up to the seam,
// a step in every row: D 0.16 to 0.23 against C 0.013 to 0.16, the test's last argument
// --no-seams) and with 28 rows per tile along the axes (not whole fractions of P: D 0.30
// to 0.44).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

using vtkHatchingTest::Check;

namespace
{
/// The cut quad: `reflect` chooses the right half's relation to the left's.
vtkSmartPointer<vtkPolyData> MakeCutQuad(
  double period, bool reflect, bool seamDistances, double offset = 0.0)
{
  const int n = 24; // cells per half along x and along y
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetName("CurvatureStrokeCoordinates");
  coordinates->SetNumberOfComponents(2);
  vtkNew<vtkFloatArray> seams;
  seams->SetName("CurvatureStrokeSeamDistance");
  vtkNew<vtkCellArray> polys;
  for (int half = 0; half < 2; ++half)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        const double x = half == 0 ? -0.5 + 0.5 * i / n : 0.5 * i / n;
        const double y = -0.5 + static_cast<double>(j) / n;
        points->InsertNextPoint(x, y, 0.0);
        double u = x;
        double v = y;
        if (half == 1)
        {
          const double cu = (3.0 + offset) * period;
          const double cv = (5.0 + offset) * period;
          u = reflect ? cu - x : x + cu;
          v = reflect ? cv - y : y + cv;
        }
        coordinates->InsertNextTuple2(u, v);
        seams->InsertNextValue(static_cast<float>(std::abs(x)));
      }
    }
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType a = first + j * (n + 1) + i;
        const vtkIdType t0[3] = { a, a + 1, a + n + 2 };
        const vtkIdType t1[3] = { a, a + n + 2, a + n + 1 };
        polys->InsertNextCell(3, t0);
        polys->InsertNextCell(3, t1);
      }
    }
  }
  vtkNew<vtkPolyData> quad;
  quad->SetPoints(points);
  quad->SetPolys(polys);
  quad->GetPointData()->AddArray(coordinates);
  if (seamDistances)
  {
    quad->GetPointData()->AddArray(seams);
  }
  return quad;
}

/// Mean absolute difference of the ink of columns x0 and x1 over the rows [y0, y1).
double ColumnDifference(vtkImageData* image, int x0, int x1, int y0, int y1)
{
  double sum = 0.0;
  for (int y = y0; y < y1; ++y)
  {
    sum += std::abs(vtkHatchingTest::MeanInk(image, x0, x0 + 1, y, y + 1) -
      vtkHatchingTest::MeanInk(image, x1, x1 + 1, y, y + 1));
  }
  return sum / (y1 - y0);
}
}

int TestHatchingCurvatureSeams(int argc, char* argv[])
{
  const int size = 400;
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr, size, size);
  scene.Actor->GetProperty()->LightingOff();
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToStrokeMap(); // the built-in map
  style->SetScaleCoherence(true);
  style->SetCoordinateModeToCurvatureAligned();
  const double unit = 0.004;
  style->SetObjectUnit(unit);
  const double period = 8.0 * unit;
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);

  // D across the seam and C beside it (the mean of the pairs of columns 7 pixels to
  // the left and to the right of the seam's pair), and the mean ink
  const int seam = size / 2; // between columns seam - 1 and seam
  auto measure = [&](const std::string& name, double& D, double& C) -> double
  {
    scene.Window->Render();
    vtkSmartPointer<vtkImageData> image = vtkHatchingTest::Capture(scene.Window);
    vtkHatchingTest::Save(image, argc, argv, name);
    const int y0 = 20;
    const int y1 = size - 20;
    D = ColumnDifference(image, seam - 4, seam + 3, y0, y1);
    C = 0.5 *
      (ColumnDifference(image, seam - 11, seam - 4, y0, y1) +
        ColumnDifference(image, seam + 3, seam + 10, y0, y1));
    return vtkHatchingTest::MeanInk(image, 10, size - 10, 10, size - 10);
  };

  bool ok = true;
  const bool seamDistances = !(argc > 1 && std::string(argv[argc - 1]) == "--no-seams");
  for (const bool reflect : { true, false })
  {
    scene.Mapper->SetInputData(MakeCutQuad(period, reflect, seamDistances));
    for (const double I : { 0.85, 0.55 })
    {
      scene.Actor->GetProperty()->SetColor(I, I, I);
      std::ostringstream name;
      name << "TestHatchingCurvatureSeams-" << (reflect ? "reflection" : "translation") << "-"
           << static_cast<int>(100 * I);
      double D = 0.0;
      double C = 0.0;
      const double ink = measure(name.str(), D, C);
      std::ostringstream what;
      what << (reflect ? "reflection" : "translation") << " seam, I = " << I
           << ": ink difference across the seam " << D << " at most beside it (" << C
           << ") and under 0.08, mean ink " << ink << " within 0.05 of " << 1.0 - I;
      ok &= Check(D <= C && D < 0.08 && std::abs(ink - (1.0 - I)) < 0.05, what.str());
    }
  }
  // the measure sees a break: jumps 0.3 periods off the whole ones shift the rows
  scene.Mapper->SetInputData(MakeCutQuad(period, true, seamDistances, 0.3));
  scene.Actor->GetProperty()->SetColor(0.85, 0.85, 0.85);
  double D = 0.0;
  double C = 0.0;
  measure("TestHatchingCurvatureSeams-off", D, C);
  std::ostringstream what;
  what << "jumps off the whole periods: difference across the seam " << D
       << " at least twice beside it (" << C << ")";
  ok &= Check(D >= 2.0 * C, what.str());
  return ok ? 0 : 1;
}
