// SPDX-License-Identifier: BSD-3-Clause
// A pattern per region, measured on a flat 2D mesh seen from above (the common case of
// a simulation cross-section): a 256x256 window shows the unit quad exactly, 16x16
// cells of 16 pixels, object-space coordinates.
// - continuity: a region spread over many cells draws the same pixels as one cell, at
//   the cell borders too (no seam);
// - the border between two regions: each side shows its own line direction up to the
//   border pixel (no bleeding), and its own ink;
// - a value nobody listed gets the default pattern (fixed, then automatic);
// - strings, and a point array turned into cells;
// - editing the table changes uniforms only;
// - a missing or non-integer array: a clear error and the style's pattern.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <functional>
#include <sstream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
constexpr int Size = 256;

vtkSmartPointer<vtkPolyData> MakeGrid(int resolution, std::function<int(double, double)> id)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(resolution, resolution);
  plane->Update();
  auto grid = vtkSmartPointer<vtkPolyData>::New();
  grid->DeepCopy(plane->GetOutput());
  vtkNew<vtkIntArray> ids;
  ids->SetName("material");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    double bounds[6];
    grid->GetCellBounds(c, bounds);
    ids->InsertNextValue(id(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3])));
  }
  grid->GetCellData()->AddArray(ids);
  return grid;
}

// ink of pixel (x, y), 0 paper .. 1 ink
double Ink(vtkImageData* image, int x, int y)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int w = image->GetDimensions()[0];
  const unsigned char* p = rgb->GetPointer(3 * (static_cast<vtkIdType>(y) * w + x));
  return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

// mean change of ink from one pixel to the next along x (horizontal) and along y
// (vertical) in [x0,x1) x [y0,y1): horizontal lines change along y only
void Signature(vtkImageData* image, int x0, int x1, int y0, int y1, double& alongX, double& alongY)
{
  alongX = alongY = 0.0;
  int n = 0;
  for (int y = y0; y < y1 - 1; ++y)
  {
    for (int x = x0; x < x1 - 1; ++x)
    {
      alongX += std::abs(Ink(image, x + 1, y) - Ink(image, x, y));
      alongY += std::abs(Ink(image, x, y + 1) - Ink(image, x, y));
      ++n;
    }
  }
  alongX /= n > 0 ? n : 1;
  alongY /= n > 0 ? n : 1;
}

// the same along one pixel column only (differences along y)
double ColumnChange(vtkImageData* image, int x, int y0, int y1)
{
  double change = 0.0;
  for (int y = y0; y < y1 - 1; ++y)
  {
    change += std::abs(Ink(image, x, y + 1) - Ink(image, x, y));
  }
  return change / (y1 - y0 - 1);
}

struct Fixture
{
  vtkHatchingTest::Scene Scene;
  vtkNew<vtkHatchingRegionTable> Table;
  vtkNew<vtkTest::ErrorObserver> Errors;

  Fixture()
  {
    this->Scene = vtkHatchingTest::MakeScene(nullptr, Size, Size);
    vtkHatchingTest::LookAtQuad(this->Scene.Renderer, 0.5);
    this->Scene.Mapper->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Scene.Mapper->AddObserver(vtkCommand::WarningEvent, this->Errors);
    vtkHatchingStyle* style = this->Scene.Mapper->GetStyle();
    style->SetModeToHalftone();
    style->SetCoordinateModeToObjectSpace();
    style->SetObjectUnit(1.0 / 256.0); // a unit is a pixel here: 8-pixel line period
    this->Table->SetArrayName("material");
    this->Scene.Mapper->SetRegionTable(this->Table);
  }

  vtkSmartPointer<vtkImageData> Draw(vtkPolyData* input)
  {
    this->Scene.Mapper->SetInputData(input);
    this->Scene.Window->Render();
    return vtkHatchingTest::Capture(this->Scene.Window);
  }
};

bool TestContinuity()
{
  bool ok = true;
  Fixture f;
  f.Table->SetRegion(1, vtkHatchingRegionTable::Lines, 30.0, 1.0, 0.5, "sand");
  auto many = f.Draw(MakeGrid(16, [](double, double) { return 1; }));
  auto one = f.Draw(MakeGrid(1, [](double, double) { return 1; }));
  // pixels next to the inner cell borders (every 16 pixels), and everywhere
  double border = 0.0;
  int n = 0;
  for (int y = 2; y < Size - 2; ++y)
  {
    for (int x = 2; x < Size - 2; ++x)
    {
      const int cx = x % 16;
      const int cy = y % 16;
      if (cx <= 1 || cx >= 14 || cy <= 1 || cy >= 14)
      {
        border += std::abs(Ink(many, x, y) - Ink(one, x, y));
        ++n;
      }
    }
  }
  border /= n;
  const double all = vtkHatchingTest::MeanDifference(many, one);
  const double ink = vtkHatchingTest::MeanInk(many);
  ok &= Check(border < 0.01 && all < 0.01,
    "continuity: 256 cells draw the pixels of one cell (mean difference at cell borders " +
      Num(border) + ", everywhere " + Num(all) + ")");
  ok &= Check(std::abs(ink - 0.5) < 0.05,
    "continuity: the region draws its tone (ink " + Num(ink) + ", expected 0.5)");
  ok &= Check(!f.Errors->GetError() && !f.Errors->GetWarning(), "continuity: no message");
  return ok;
}

bool TestBorder(int argc, char* argv[])
{
  bool ok = true;
  Fixture f;
  // left half horizontal lines and lighter, right half vertical lines and darker
  f.Table->SetRegion(1, vtkHatchingRegionTable::Lines, 0.0, 1.0, 0.7, "left");
  f.Table->SetRegion(2, vtkHatchingRegionTable::Lines, 90.0, 1.0, 0.3, "right");
  auto image = f.Draw(MakeGrid(16, [](double x, double) { return x < 0 ? 1 : 2; }));
  vtkHatchingTest::Save(image, argc, argv, "TestHatchingRegionsBorder");
  double lx, ly, rx, ry;
  Signature(image, 8, 120, 8, 248, lx, ly);
  Signature(image, 136, 248, 8, 248, rx, ry);
  std::ostringstream s;
  s << "border: left changes along y (" << ly << ") not x (" << lx << "), right along x (" << rx
    << ") not y (" << ry << ")";
  ok &= Check(ly > 0.15 && lx < 0.02 && rx > 0.15 && ry < 0.02, s.str());
  const double leftInk = vtkHatchingTest::MeanInk(image, 8, 120, 8, 248);
  const double rightInk = vtkHatchingTest::MeanInk(image, 136, 248, 8, 248);
  ok &= Check(std::abs(leftInk - 0.3) < 0.05 && std::abs(rightInk - 0.7) < 0.05,
    "border: each side its own ink (left " + Num(leftInk) + ", expected 0.3; right " +
      Num(rightInk) + ", expected 0.7)");
  // the last column of the left region and the first of the right one: horizontal
  // lines alternate along a column, vertical lines are constant along it
  const double last = ColumnChange(image, 127, 8, 248);
  const double first = ColumnChange(image, 128, 8, 248);
  ok &= Check(last > 0.15 && first < 0.02,
    "border: the pixels on each side of the border show their own region (change along "
    "the column: left " +
      Num(last) + ", right " + Num(first) + ")");
  return ok;
}

bool TestDefaults()
{
  bool ok = true;
  Fixture f;
  f.Table->SetRegion(1, vtkHatchingRegionTable::Lines, 0.0, 1.0, 0.5);
  // id 7 is in nobody's table: fixed default first (dots), then the automatic one
  auto grid = MakeGrid(16, [](double x, double) { return x < 0 ? 1 : 7; });
  f.Table->AutomaticDefaultsOff();
  f.Table->SetDefaultRegion(vtkHatchingRegionTable::Dots, 0.0, 1.0, 0.6);
  auto image = f.Draw(grid);
  double ax, ay;
  Signature(image, 136, 248, 8, 248, ax, ay);
  double ink = vtkHatchingTest::MeanInk(image, 136, 248, 8, 248);
  ok &= Check(ax > 0.08 && ay > 0.08 && std::abs(ink - 0.4) < 0.05,
    "unknown id, fixed default: dots (change along x " + Num(ax) + ", along y " + Num(ay) +
      "; ink " + Num(ink) + ", expected 0.4)");
  // automatic: 7 mod 8 = vertical lines at intensity 0.7
  f.Table->AutomaticDefaultsOn();
  f.Scene.Window->Render();
  image = vtkHatchingTest::Capture(f.Scene.Window);
  Signature(image, 136, 248, 8, 248, ax, ay);
  ink = vtkHatchingTest::MeanInk(image, 136, 248, 8, 248);
  int pattern;
  double angle, spacing, intensity;
  vtkHatchingRegionTable::GetAutomaticRegion(7, pattern, angle, spacing, intensity);
  ok &= Check(pattern == vtkHatchingRegionTable::Lines && angle == 90.0 && ax > 0.15 && ay < 0.02 &&
      std::abs(ink - (1.0 - intensity)) < 0.05,
    "unknown id, automatic default: vertical lines (change along x " + Num(ax) + ", along y " +
      Num(ay) + "; ink " + Num(ink) + ", expected " + Num(1.0 - intensity) + ")");
  ok &= Check(!f.Errors->GetError(), "defaults: no error");
  return ok;
}

bool TestStringsAndPoints()
{
  bool ok = true;
  Fixture f;
  f.Table->SetRegion(1, vtkHatchingRegionTable::Lines, 0.0, 1.0, 0.5, "sand");
  f.Table->SetRegion(2, vtkHatchingRegionTable::Blank, 0.0, 1.0, 1.0, "water");
  // strings: a cell array of labels
  auto grid = MakeGrid(16, [](double x, double) { return x < 0 ? 1 : 2; });
  vtkNew<vtkStringArray> labels;
  labels->SetName("material");
  auto* ids = vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("material"));
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    labels->InsertNextValue(ids->GetValue(c) == 1 ? "sand" : "water");
  }
  grid->GetCellData()->RemoveArray("material");
  grid->GetCellData()->AddArray(labels);
  auto image = f.Draw(grid);
  double left = vtkHatchingTest::MeanInk(image, 8, 120, 8, 248);
  double right = vtkHatchingTest::MeanInk(image, 136, 248, 8, 248);
  ok &= Check(std::abs(left - 0.5) < 0.05 && right < 0.01,
    "strings: 'sand' lines (ink " + Num(left) + "), 'water' blank (ink " + Num(right) + ")");

  // a point array: cells take the value most of their points have, ties the smallest;
  // points on the column x = 0 say 2, so the cells just left of it (two 1s, two 2s)
  // stay 1 and the border stays at x = 0
  auto points = MakeGrid(16, [](double, double) { return 0; });
  points->GetCellData()->RemoveArray("material");
  vtkNew<vtkIntArray> pointIds;
  pointIds->SetName("material");
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    pointIds->InsertNextValue(points->GetPoint(i)[0] < -1e-6 ? 1 : 2);
  }
  points->GetPointData()->AddArray(pointIds);
  image = f.Draw(points);
  left = vtkHatchingTest::MeanInk(image, 8, 120, 8, 248);
  right = vtkHatchingTest::MeanInk(image, 136, 248, 8, 248);
  ok &= Check(std::abs(left - 0.5) < 0.05 && right < 0.01,
    "point array: cells of 1s lines (ink " + Num(left) + "), cells of 2s blank (ink " + Num(right) +
      ")");
  ok &= Check(!f.Errors->GetError(), "strings and points: no error");
  return ok;
}

bool TestUniformsOnly()
{
  bool ok = true;
  Fixture f;
  f.Table->SetRegion(1, vtkHatchingRegionTable::Lines, 0.0, 1.0, 0.5);
  f.Table->SetRegion(2, vtkHatchingRegionTable::Dots, 0.0, 1.0, 0.5);
  auto before = f.Draw(MakeGrid(16, [](double x, double) { return x < 0 ? 1 : 2; }));
  f.Scene.Window->Render();
  const int shaders = f.Scene.Mapper->GetShaderBuildCount();
  const int uploads = f.Scene.Mapper->GetCellBufferUploadCount();
  f.Table->SetRegion(1, vtkHatchingRegionTable::Lines, 90.0, 2.0, 0.3);
  f.Scene.Window->Render();
  auto after = vtkHatchingTest::Capture(f.Scene.Window);
  double ax, ay;
  Signature(after, 8, 120, 8, 248, ax, ay);
  const double ink = vtkHatchingTest::MeanInk(after, 8, 120, 8, 248);
  ok &= Check(f.Scene.Mapper->GetShaderBuildCount() == shaders &&
      f.Scene.Mapper->GetCellBufferUploadCount() == uploads,
    "editing an entry rebuilds neither shaders (" +
      Num(f.Scene.Mapper->GetShaderBuildCount() - shaders) + ") nor the cell buffer (" +
      Num(f.Scene.Mapper->GetCellBufferUploadCount() - uploads) + ")");
  ok &= Check(ax > 0.05 && ay < 0.02 && std::abs(ink - 0.7) < 0.05,
    "the edit shows: vertical lines (change along x " + Num(ax) + ", y " + Num(ay) + "), ink " +
      Num(ink));
  return ok;
}

bool TestBadArrays()
{
  bool ok = true;
  Fixture f;
  f.Table->SetRegion(1, vtkHatchingRegionTable::Blank, 0.0, 1.0, 1.0);
  f.Scene.Actor->GetProperty()->SetDiffuse(0.5); // the style's fallback draws half ink
  auto grid = MakeGrid(16, [](double, double) { return 1; });
  // the style's own picture, no table
  f.Scene.Mapper->SetRegionTable(nullptr);
  auto plain = f.Draw(grid);
  f.Scene.Mapper->SetRegionTable(f.Table);

  f.Table->SetArrayName("nothere");
  auto image = f.Draw(grid);
  ok &= vtkHatchingTest::Says(
    f.Errors, true, "no cell or point array 'nothere'", "missing array: error");
  ok &= Check(vtkHatchingTest::MeanDifference(image, plain) < 0.001,
    "missing array: the style's pattern (difference " +
      Num(vtkHatchingTest::MeanDifference(image, plain)) + ")");

  vtkNew<vtkDoubleArray> fractional;
  fractional->SetName("fraction");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    fractional->InsertNextValue(c == 5 ? 1.5 : 1.0);
  }
  grid->GetCellData()->AddArray(fractional);
  f.Table->SetArrayName("fraction");
  image = f.Draw(grid);
  ok &= vtkHatchingTest::Says(
    f.Errors, true, "not integer valued (value 1.5 at tuple 5)", "non-integer array: error");
  ok &= Check(vtkHatchingTest::MeanDifference(image, plain) < 0.001,
    "non-integer array: the style's pattern");
  // reported once, not every frame
  f.Scene.Window->Render();
  ok &= Check(!f.Errors->GetError(), "non-integer array: reported once");

  // integral doubles are fine: region 1 is blank
  fractional->SetValue(5, 1.0);
  fractional->Modified();
  image = f.Draw(grid);
  ok &= Check(!f.Errors->GetError() && vtkHatchingTest::MeanInk(image) < 0.01,
    "integral doubles: a region array (ink " + Num(vtkHatchingTest::MeanInk(image)) + ")");
  return ok;
}
}

int TestHatchingRegions(int argc, char* argv[])
{
  bool ok = true;
  ok &= TestContinuity();
  ok &= TestBorder(argc, argv);
  ok &= TestDefaults();
  ok &= TestStringsAndPoints();
  ok &= TestUniformsOnly();
  ok &= TestBadArrays();
  return ok ? 0 : 1;
}
