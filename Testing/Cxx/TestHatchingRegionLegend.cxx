// SPDX-License-Identifier: BSD-3-Clause
// The border lines (vtkHatchingRegionBorders) and the legend swatches
// (vtkHatchingRegionLegendSource) of a region figure.
// - borders: exactly the edges between cells of different regions (cell, point and
//   string arrays; polygon diagonals inside a region are not borders), the mesh
//   outline with BoundaryEdges, an error and no lines for a missing array;
// - legend: a swatch per entry in the table's order carrying its value, label
//   positions, strings with LabelsAsValues, a table edit re-executes; drawn with the
//   figure's style and table, each swatch shows the ink and line direction its region
//   shows in the figure.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingRegionBorders.h"
#include "vtkHatchingRegionLegendSource.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <sstream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// a 4 x 4 grid on [-0.5, 0.5]^2: cells left of x = 0 are region 1, right 2
vtkSmartPointer<vtkPolyData> MakeGrid()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 4);
  plane->Update();
  auto grid = vtkSmartPointer<vtkPolyData>::New();
  grid->DeepCopy(plane->GetOutput());
  vtkNew<vtkIntArray> ids;
  ids->SetName("material");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    double b[6];
    grid->GetCellBounds(c, b);
    ids->InsertNextValue(b[0] + b[1] < 0.0 ? 1 : 2);
  }
  grid->GetCellData()->AddArray(ids);
  return grid;
}

// the number of border lines, and whether they all lie on x = 0
int Borders(vtkPolyData* input, bool boundary, bool* onMiddle = nullptr)
{
  vtkNew<vtkHatchingRegionBorders> borders;
  borders->SetInputData(input);
  borders->SetArrayName("material");
  borders->SetBoundaryEdges(boundary);
  borders->Update();
  vtkPolyData* out = borders->GetOutput();
  if (onMiddle)
  {
    *onMiddle = true;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      double b[6];
      out->GetCellBounds(c, b);
      *onMiddle &= std::abs(b[0]) < 1e-9 && std::abs(b[1]) < 1e-9;
    }
  }
  return static_cast<int>(out->GetNumberOfLines());
}

double Ink(vtkImageData* image, int x, int y)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int w = image->GetDimensions()[0];
  const unsigned char* p = rgb->GetPointer(3 * (static_cast<vtkIdType>(y) * w + x));
  return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

// mean ink change along y over a box: large for horizontal lines, 0 for vertical ones
double ChangeAlongY(vtkImageData* image, int x0, int x1, int y0, int y1)
{
  double change = 0.0;
  int n = 0;
  for (int y = y0; y + 1 < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      change += std::abs(Ink(image, x, y + 1) - Ink(image, x, y));
      ++n;
    }
  }
  return change / n;
}

bool TestBorders()
{
  bool ok = true;
  auto grid = MakeGrid();
  bool middle = false;
  int n = Borders(grid, false, &middle);
  ok &= Check(n == 4 && middle, "borders: the 4 edges on x = 0 (" + Num(n) + " lines)");
  n = Borders(grid, true);
  ok &= Check(n == 4 + 16, "borders with the outline: 4 + 16 lines (" + Num(n) + ")");

  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(grid);
  triangles->Update();
  n = Borders(triangles->GetOutput(), false, &middle);
  ok &= Check(n == 4 && middle, "triangles: the diagonals are not borders (" + Num(n) + ")");

  // strings
  auto strings = MakeGrid();
  auto* ids = vtkIntArray::SafeDownCast(strings->GetCellData()->GetArray("material"));
  vtkNew<vtkStringArray> labels;
  labels->SetName("material");
  for (vtkIdType c = 0; c < ids->GetNumberOfValues(); ++c)
  {
    labels->InsertNextValue(ids->GetValue(c) == 1 ? "sand" : "clay");
  }
  strings->GetCellData()->RemoveArray("material");
  strings->GetCellData()->AddArray(labels);
  n = Borders(strings, false, &middle);
  ok &= Check(n == 4 && middle, "strings: the same 4 edges (" + Num(n) + ")");

  // a point array: 1 left of x = 0, 2 from x = 0 on; cells at the middle have two of
  // each and take the smaller, 1: the border moves one column right, to x = 0.25
  auto points = MakeGrid();
  points->GetCellData()->RemoveArray("material");
  vtkNew<vtkIntArray> pointIds;
  pointIds->SetName("material");
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    pointIds->InsertNextValue(points->GetPoint(i)[0] < 0.1 ? 1 : 2);
  }
  points->GetPointData()->AddArray(pointIds);
  vtkNew<vtkHatchingRegionBorders> borders;
  borders->SetInputData(points);
  borders->SetArrayName("material");
  borders->Update();
  bool atQuarter = borders->GetOutput()->GetNumberOfLines() == 4;
  for (vtkIdType c = 0; c < borders->GetOutput()->GetNumberOfCells(); ++c)
  {
    double b[6];
    borders->GetOutput()->GetCellBounds(c, b);
    atQuarter &= std::abs(b[0] - 0.25) < 1e-9 && std::abs(b[1] - 0.25) < 1e-9;
  }
  ok &= Check(atQuarter,
    "point array: cells take the majority, ties the smaller: 4 edges on "
    "x = 0.25");

  // a missing array
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkHatchingRegionBorders> missing;
  missing->AddObserver(vtkCommand::ErrorEvent, errors);
  missing->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  missing->SetInputData(grid);
  missing->SetArrayName("nothere");
  missing->Update();
  ok &= vtkHatchingTest::Says(
    errors, true, "no cell or point array 'nothere'", "borders, missing array: error");
  ok &= Check(missing->GetOutput()->GetNumberOfLines() == 0, "borders, missing array: no lines");
  return ok;
}

bool TestLegend()
{
  bool ok = true;
  vtkNew<vtkHatchingRegionTable> table;
  table->SetArrayName("material");
  table->SetRegion(1, vtkHatchingRegionTable::Lines, 0.0, 1.0, 0.7, "sand");
  table->SetRegion(2, vtkHatchingRegionTable::Lines, 90.0, 1.0, 0.4, "clay");
  table->SetRegion(5, vtkHatchingRegionTable::Blank, 0.0, 1.0, 1.0, "water");
  vtkNew<vtkHatchingRegionLegendSource> legend;
  legend->SetRegionTable(table);
  legend->SetOrigin(0.6, 0.5, 0.0);
  legend->SetSwatchSize(0.3, 0.2);
  legend->SetGap(0.1);
  legend->Update();
  vtkPolyData* swatches = legend->GetOutput();
  vtkDataArray* values = swatches->GetCellData()->GetArray("material");
  ok &= Check(swatches->GetNumberOfCells() == 3 && values && values->GetTuple1(0) == 1 &&
      values->GetTuple1(1) == 2 && values->GetTuple1(2) == 5,
    "legend: three swatches with the values 1, 2, 5 in the table's order");
  double b[6];
  swatches->GetCellBounds(1, b);
  ok &= Check(std::abs(b[0] - 0.6) < 1e-6 && std::abs(b[1] - 0.9) < 1e-6 &&
      std::abs(b[3] - 0.2) < 1e-6 && std::abs(b[2] - 0.0) < 1e-6,
    "legend: the second swatch spans [0.6, 0.9] x [0, 0.2] (" + Num(b[0]) + " " + Num(b[1]) + " " +
      Num(b[2]) + " " + Num(b[3]) + ")");
  double p[3];
  legend->GetLabelPosition(1, p);
  ok &= Check(p[0] > 0.9 && std::abs(p[1] - 0.1) < 1e-9, "legend: label right of its swatch");
  table->SetRegion(7, vtkHatchingRegionTable::Dots, 0.0, 1.0, 0.5, "salt");
  legend->Update();
  ok &= Check(legend->GetOutput()->GetNumberOfCells() == 4, "legend: a table edit re-executes");
  legend->LabelsAsValuesOn();
  legend->Update();
  auto* names =
    vtkStringArray::SafeDownCast(legend->GetOutput()->GetCellData()->GetAbstractArray("material"));
  ok &= Check(names && names->GetValue(3) == "salt", "legend: labels as values");
  legend->LabelsAsValuesOff();
  table->RemoveRegion(7);
  legend->Update();

  // drawn: the figure (the quad [-0.5, 0.5]^2, left 1, right 2) and its legend in one
  // view with the same style and table
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr, 300, 200);
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5); // y in [-0.5, 0.5]: 200 pixels per unit
  scene.Renderer->GetActiveCamera()->SetFocalPoint(0.25, 0.0, 0.0);
  scene.Renderer->GetActiveCamera()->SetPosition(0.25, 0.0, 1.0);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();
  style->SetCoordinateModeToObjectSpace();
  style->SetObjectUnit(1.0 / 200.0); // shared by both: 8-pixel periods
  scene.Mapper->SetInputData(MakeGrid());
  scene.Mapper->SetRegionTable(table);
  vtkNew<vtkHatchingPolyDataMapper> legendMapper;
  legendMapper->SetInputConnection(legend->GetOutputPort());
  legendMapper->SetStyle(style);
  legendMapper->SetRegionTable(table);
  vtkNew<vtkActor> legendActor;
  legendActor->SetMapper(legendMapper);
  scene.Renderer->AddActor(legendActor);
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  // x = 0.25 is pixel 150; the figure spans pixels 0..200, the legend 220..280
  const double leftInk = vtkHatchingTest::MeanInk(image, 5, 95, 20, 180);
  const double rightInk = vtkHatchingTest::MeanInk(image, 105, 195, 20, 180);
  // swatches: y in [0.3, 0.5] -> pixels 160..200, [0, 0.2] -> 100..140, [-0.3, -0.1] -> 40..80
  const double sand = vtkHatchingTest::MeanInk(image, 222, 278, 164, 196);
  const double clay = vtkHatchingTest::MeanInk(image, 222, 278, 104, 136);
  const double water = vtkHatchingTest::MeanInk(image, 222, 278, 44, 76);
  std::ostringstream s;
  s << "legend drawn: swatch ink equals its region's (sand " << sand << " vs " << leftInk
    << ", clay " << clay << " vs " << rightInk << ", water " << water << ")";
  ok &= Check(std::abs(sand - leftInk) < 0.04 && std::abs(clay - rightInk) < 0.04 &&
      std::abs(leftInk - 0.3) < 0.05 && std::abs(rightInk - 0.6) < 0.05 && water < 0.01,
    s.str());
  const double sandLines = ChangeAlongY(image, 222, 278, 164, 196);
  const double clayLines = ChangeAlongY(image, 222, 278, 104, 136);
  ok &= Check(sandLines > 0.1 && clayLines < 0.02,
    "legend drawn: sand horizontal lines (change along y " + Num(sandLines) +
      "), clay vertical ones (" + Num(clayLines) + ")");
  return ok;
}
}

int TestHatchingRegionLegend(int, char*[])
{
  bool ok = true;
  ok &= TestBorders();
  ok &= TestLegend();
  return ok ? 0 : 1;
}
