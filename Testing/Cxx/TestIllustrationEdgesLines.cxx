// SPDX-License-Identifier: BSD-3-Clause
// Edge visibility and wide lines (VTK's geometry-shader paths) with the hatching
// mapper: the faces are hatched, the edges and lines drawn in their own colour at the
// requested width.
//
// A face-on quad of 4 x 4 cells (grey 0.5, unlit) with red edges of width 3: the edge
// rows are red, 3 pixels wide (measured across an interior edge), and the cells between
// them are hatched at 1 - I ink. Then a polyline drawn with line width 5 by the same
// kind of mapper: its pixels are blue and the measured width is 5 +- 1; lines are drawn
// as the stock mapper draws them, not hatched.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
bool IsColour(vtkImageData* image, int x, int y, int r, int g, int b)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const unsigned char* p = rgb->GetPointer((y * dims[0] + x) * rgb->GetNumberOfComponents());
  return std::abs(p[0] - r) < 40 && std::abs(p[1] - g) < 40 && std::abs(p[2] - b) < 40;
}

// number of pixels of the colour in column x (rows y0..y1) or row y
int Run(vtkImageData* image, bool column, int fixed, int from, int to, int r, int g, int b)
{
  int n = 0;
  for (int i = from; i < to; ++i)
  {
    n += (column ? IsColour(image, fixed, i, r, g, b) : IsColour(image, i, fixed, r, g, b)) ? 1 : 0;
  }
  return n;
}
}

int TestIllustrationEdgesLines(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 4);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort());
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.55);
  vtkProperty* property = scene.Actor->GetProperty();
  property->LightingOff();
  property->SetColor(0.5, 0.5, 0.5);
  property->EdgeVisibilityOn();
  property->SetEdgeColor(1, 0, 0);
  property->SetLineWidth(3);
  scene.Mapper->GetStyle()->SetModeToHalftone();
  scene.Mapper->GetStyle()->SetCoordinateModeToScreenSpace();
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(image, argc, argv, "TestIllustrationEdges");

  // the quad spans x in [-0.5, 0.5] = pixels 13.6 ... 286.4; the interior vertical edge
  // x = 0 at pixel 150; measure across it at several rows inside a cell
  int width = 0;
  for (int y : { 50, 90, 120 })
  {
    width += Run(image, false, y, 130, 170, 255, 0, 0);
  }
  ok &= Check(width >= 3 * 2 && width <= 3 * 4,
    "edges of width 3: red run across the edge x = 0 is " + Num(width / 3.0) + " pixels");
  // a cell interior (pixels 160..210 x 160..210 lie in cell (2, 2))
  const double ink = vtkHatchingTest::MeanInk(image, 162, 210, 162, 210);
  const int red = Run(image, false, 185, 162, 210, 255, 0, 0);
  ok &= Check(std::abs(ink - 0.5) < 0.07 && red == 0,
    "faces between the edges are hatched at I = 0.5 (ink " + Num(ink) + ", red pixels " + Num(red) +
      ")");

  // wide lines: a horizontal and a vertical polyline, width 5, blue
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(-0.4, -0.2, 0);
  points->InsertNextPoint(0.4, -0.2, 0);
  points->InsertNextPoint(0.2, -0.4, 0);
  points->InsertNextPoint(0.2, 0.4, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType a[2] = { 0, 1 };
  const vtkIdType b[2] = { 2, 3 };
  lines->InsertNextCell(2, a);
  lines->InsertNextCell(2, b);
  vtkNew<vtkPolyData> polyline;
  polyline->SetPoints(points);
  polyline->SetLines(lines);
  scene.Mapper->SetInputData(polyline);
  property->EdgeVisibilityOff();
  property->SetColor(0, 0, 1);
  property->SetLineWidth(5);
  scene.Window->Render();
  image = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(image, argc, argv, "TestIllustrationLines");
  // horizontal line at y = -0.2 -> pixel 95.5; vertical at x = 0.2 -> pixel 204.5
  const int across = Run(image, true, 100, 80, 112, 0, 0, 255);
  const int down = Run(image, false, 200, 188, 222, 0, 0, 255);
  ok &= Check(std::abs(across - 5) <= 1 && std::abs(down - 5) <= 1,
    "lines of width 5: measured " + Num(across) + " and " + Num(down) + " pixels");
  const double lineInk = vtkHatchingTest::MeanInk(image);
  ok &= Check(lineInk < 0.05, "lines only: mostly paper (ink " + Num(lineInk) + ")");
  return ok ? 0 : 1;
}
