// SPDX-License-Identifier: BSD-3-Clause
// Geometry the hatching cannot or should not hatch: polydata with only lines or only
// vertices is drawn exactly as the stock vtkOpenGLPolyDataMapper draws it (compared
// pixel for pixel); degenerate triangles change nothing; NaN points neither crash nor
// stop the valid part of the surface from being hatched.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestGL.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkOpenGLError.h" // GL loader, glGetError
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

using vtkHatchingTest::Check;
using vtkHatchingTest::GLErrors;
using vtkHatchingTest::Num;

namespace
{
// number of pixels whose RGB differs
long DifferingPixels(vtkImageData* a, vtkImageData* b)
{
  auto* ra = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* rb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!ra || !rb || ra->GetNumberOfValues() != rb->GetNumberOfValues())
  {
    return -1;
  }
  long n = 0;
  const int c = ra->GetNumberOfComponents();
  for (vtkIdType i = 0; i < ra->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < c; ++k)
    {
      if (ra->GetValue(i * c + k) != rb->GetValue(i * c + k))
      {
        ++n;
        break;
      }
    }
  }
  return n;
}

// draw `data` with the hatching mapper, then with the stock mapper in the same window
// and camera; returns the number of differing pixels (and the ink of the stock picture)
long CompareWithStock(vtkPolyData* data, double pointSize, double lineWidth, double& stockInk,
  vtkTest::ErrorObserver* observer)
{
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr, 200, 200);
  scene.Mapper->SetInputData(data);
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  scene.Actor->GetProperty()->SetColor(0.2, 0.3, 0.6);
  scene.Actor->GetProperty()->SetPointSize(pointSize);
  scene.Actor->GetProperty()->SetLineWidth(lineWidth);
  scene.Renderer->ResetCamera();
  scene.Window->Render();
  auto hatched = vtkHatchingTest::Capture(scene.Window);
  vtkNew<vtkOpenGLPolyDataMapper> stock;
  stock->SetInputData(data);
  scene.Actor->SetMapper(stock);
  scene.Window->Render();
  auto plain = vtkHatchingTest::Capture(scene.Window);
  stockInk = vtkHatchingTest::MeanInk(plain);
  return DifferingPixels(hatched, plain);
}
}

int TestReliabilityPrimitives(int, char*[])
{
  bool ok = true;
  vtkNew<vtkTest::ErrorObserver> observer;

  auto sphere = vtkHatchingTest::MakeSphere(48);
  sphere->Update();
  vtkPolyData* surface = vtkPolyData::SafeDownCast(sphere->GetOutputDataObject(0));

  // --- only lines ----------------------------------------------------------------
  {
    // the unique edges of the sphere's triangles, as line cells
    vtkNew<vtkPolyData> lines;
    lines->SetPoints(surface->GetPoints());
    vtkNew<vtkCellArray> edgeCells;
    std::set<std::pair<vtkIdType, vtkIdType>> seen;
    vtkCellArray* polys = surface->GetPolys();
    polys->InitTraversal();
    vtkIdType npts;
    const vtkIdType* ids;
    while (polys->GetNextCell(npts, ids))
    {
      for (vtkIdType k = 0; k < npts; ++k)
      {
        vtkIdType e[2] = { ids[k], ids[(k + 1) % npts] };
        if (e[0] > e[1])
        {
          std::swap(e[0], e[1]);
        }
        if (seen.insert({ e[0], e[1] }).second)
        {
          edgeCells->InsertNextCell(2, e);
        }
      }
    }
    lines->SetLines(edgeCells);
    ok &= Check(lines->GetNumberOfLines() > 0 && lines->GetNumberOfPolys() == 0, "lines only");
    double ink = 0;
    const long diff = CompareWithStock(lines, 1.0, 1.0, ink, observer);
    ok &= Check(ink > 0.01, "lines are drawn (stock ink " + Num(ink) + ")");
    ok &=
      Check(diff == 0, "lines only: same pixels as the stock mapper (" + Num(diff) + " differ)");
    const long wide = CompareWithStock(lines, 1.0, 3.0, ink, observer);
    ok &=
      Check(wide == 0, "wide lines: same pixels as the stock mapper (" + Num(wide) + " differ)");
    ok &= Check(!observer->GetWarning() && !observer->GetError(), "lines only: no message");
    observer->Clear();
  }

  // --- only vertices ---------------------------------------------------------------
  {
    vtkNew<vtkPolyData> points;
    points->SetPoints(surface->GetPoints());
    points->GetPointData()->SetNormals(surface->GetPointData()->GetNormals());
    points->GetPointData()->SetTCoords(surface->GetPointData()->GetTCoords());
    vtkNew<vtkCellArray> verts;
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      verts->InsertNextCell(1, &i);
    }
    points->SetVerts(verts);
    double ink = 0;
    const long diff = CompareWithStock(points, 4.0, 1.0, ink, observer);
    ok &= Check(ink > 0.01, "vertices are drawn (stock ink " + Num(ink) + ")");
    ok &=
      Check(diff == 0, "vertices only: same pixels as the stock mapper (" + Num(diff) + " differ)");
    ok &= Check(!observer->GetWarning() && !observer->GetError(), "vertices only: no message");
    observer->Clear();
  }

  // a hatched sphere, camera fixed (NaN points must not move the camera)
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  scene.Window->Render();
  auto reference = vtkHatchingTest::Capture(scene.Window);
  const double referenceInk = vtkHatchingTest::MeanInk(reference);

  // --- degenerate triangles: repeated ids and zero-area (collinear) triangles --------
  {
    vtkNew<vtkPolyData> degenerate;
    degenerate->DeepCopy(surface);
    vtkCellArray* polys = degenerate->GetPolys();
    const vtkIdType n = degenerate->GetNumberOfPoints();
    for (vtkIdType i = 0; i + 2 < n; i += 7)
    {
      const vtkIdType same[3] = { i, i, i };
      const vtkIdType two[3] = { i, i + 1, i + 1 };
      polys->InsertNextCell(3, same);
      polys->InsertNextCell(3, two);
    }
    // exactly collinear: three new points on a line through the sphere's centre
    vtkPoints* pts = degenerate->GetPoints();
    const vtkIdType a = pts->InsertNextPoint(0, 0, 0);
    const vtkIdType b = pts->InsertNextPoint(0.1, 0.1, 0.1);
    const vtkIdType c = pts->InsertNextPoint(0.2, 0.2, 0.2);
    for (vtkDataArray* array :
      { degenerate->GetPointData()->GetNormals(), degenerate->GetPointData()->GetTCoords() })
    {
      for (int k = 0; k < 3; ++k)
      {
        array->InsertNextTuple(array->GetTuple(0));
      }
    }
    const vtkIdType line[3] = { a, b, c };
    polys->InsertNextCell(3, line);
    degenerate->GetPolys()->Modified();
    degenerate->Modified();
    scene.Mapper->SetInputData(degenerate);
    scene.Window->Render();
    auto picture = vtkHatchingTest::Capture(scene.Window);
    const long diff = DifferingPixels(picture, reference);
    ok &= Check(diff == 0, "degenerate triangles change no pixel (" + Num(diff) + " differ)");
    ok &= Check(GLErrors(scene.Window) == 0, "degenerate triangles: no GL error");
    observer->Clear();
  }

  // --- NaN points: a tenth of the points, in bands, become NaN ---------------------
  {
    vtkNew<vtkPolyData> holes;
    holes->DeepCopy(surface);
    vtkPoints* pts = holes->GetPoints();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    vtkIdType bad = 0;
    for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
    {
      double p[3];
      pts->GetPoint(i, p);
      if (p[1] > 0.3 && p[1] < 0.4) // a band above the equator
      {
        pts->SetPoint(i, nan, nan, nan);
        ++bad;
      }
    }
    pts->Modified();
    holes->Modified();
    std::cout << "NaN points: " << bad << " of " << pts->GetNumberOfPoints() << std::endl;
    scene.Mapper->SetInputData(holes);
    scene.Window->Render(); // must not crash
    ok &= Check(GLErrors(scene.Window) == 0, "NaN points: no GL error");
    auto picture = vtkHatchingTest::Capture(scene.Window);
    // the lower half of the window holds only valid triangles: same hatching there
    const double below = vtkHatchingTest::MeanInk(picture, 0, 200, 0, 90);
    const double belowRef = vtkHatchingTest::MeanInk(reference, 0, 200, 0, 90);
    const double ink = vtkHatchingTest::MeanInk(picture);
    ok &= Check(std::abs(below - belowRef) < 0.01,
      "NaN points: the valid lower half is hatched as before (ink " + Num(below) + " against " +
        Num(belowRef) + ")");
    ok &= Check(ink > 0.5 * referenceInk && ink < referenceInk + 0.05,
      "NaN points: the picture is still hatched (ink " + Num(ink) + ", without NaN " +
        Num(referenceInk) + ")");
    const double bounds0 = scene.Mapper->GetBounds()[0];
    ok &= Check(std::isfinite(bounds0), "NaN points: bounds stay finite (" + Num(bounds0) + ")");
    observer->Clear();
  }
  return ok ? 0 : 1;
}
