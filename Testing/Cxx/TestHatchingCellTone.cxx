// SPDX-License-Identifier: BSD-3-Clause
// Tone from a cell array: one flat tone per cell through the transfer function, read
// in the fragment shader from the per-cell buffer (gl_PrimitiveID). A quad of 32 x 4
// cells, 8 pixels per cell, carries a cell array equal to the cell column's centre
// x in [0,1]; the ink measured inside every cell (away from its edges) must follow the
// transfer function at the cell's value (within 0.02) and be flat inside the cell.
// Then cells made of several triangles (polygons, strips), the tone together with the
// light, a tone function edit (rebuilds the cell buffer once, not the shader) and a
// cell array that also carries regions (one buffer for both).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkStripper.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <sstream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// the worst ink error of a cell against the transfer function (measured 0.009: the
// lightest cell's strokes are few)
const double CellToneBound = 0.02;

constexpr int Size = 256;
constexpr int Columns = 32;
constexpr int Rows = 4;

double Expected(double value)
{
  // the transfer function below: I falls from 0.95 at 0 to 0.1 at 0.75, then stays
  const double I = value < 0.75 ? 0.95 - 0.85 * value / 0.75 : 0.1;
  return 1.0 - I;
}

// worst error of the ink inside each cell (its pixels 2..5 of 8 in x, whole rows
// but the edges in y) against the transfer function, over every cell column
double CellError(vtkImageData* image, std::string& profile, double* worstSpread = nullptr)
{
  double worst = 0.0;
  double spread = 0.0;
  std::ostringstream s;
  const int cell = Size / Columns;
  for (int c = 0; c < Columns; ++c)
  {
    const double value = (c + 0.5) / Columns;
    double lo = 1.0;
    double hi = 0.0;
    double mean = 0.0;
    for (int r = 0; r < Rows; ++r)
    {
      const int y0 = r * Size / Rows + 8;
      const int y1 = (r + 1) * Size / Rows - 8;
      const double ink = vtkHatchingTest::MeanInk(image, c * cell + 1, c * cell + cell - 1, y0, y1);
      lo = std::min(lo, ink);
      hi = std::max(hi, ink);
      mean += ink / Rows;
    }
    worst = std::max(worst, std::abs(mean - Expected(value)));
    spread = std::max(spread, hi - lo);
    if (c % 4 == 0)
    {
      s << " " << static_cast<int>(100 * mean + 0.5) << "/"
        << static_cast<int>(100 * Expected(value) + 0.5);
    }
  }
  profile = s.str();
  if (worstSpread)
  {
    *worstSpread = spread;
  }
  return worst;
}

vtkSmartPointer<vtkPolyData> MakeQuad()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(Columns, Rows);
  plane->Update();
  auto quad = vtkSmartPointer<vtkPolyData>::New();
  quad->DeepCopy(plane->GetOutput());
  vtkNew<vtkDoubleArray> value;
  value->SetName("value");
  for (vtkIdType c = 0; c < quad->GetNumberOfCells(); ++c)
  {
    double bounds[6];
    quad->GetCellBounds(c, bounds);
    value->InsertNextValue(0.5 * (bounds[0] + bounds[1]) + 0.5);
  }
  quad->GetCellData()->AddArray(value);
  return quad;
}
}

int TestHatchingCellTone(int argc, char* argv[])
{
  bool ok = true;
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr, Size, Size);
  vtkNew<vtkTest::ErrorObserver> messages;
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, messages);
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  // screen space with an 8-pixel line period: a whole period in every cell
  style->SetCoordinateModeToScreenSpace();
  style->SetModeToHalftone();
  style->SetToneSourceToData();
  style->SetToneArrayName("value");
  vtkNew<vtkPiecewiseFunction> function;
  function->AddPoint(0.0, 0.95);
  function->AddPoint(0.75, 0.1);
  function->AddPoint(1.0, 0.1);
  style->SetToneFunction(function);

  // quads: one cell is two triangles
  auto quad = MakeQuad();
  scene.Mapper->SetInputData(quad);
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(image, argc, argv, "TestHatchingCellTone");
  std::string profile;
  double spread = 0.0;
  double error = CellError(image, profile, &spread);
  ok &= Check(
    error < CellToneBound && spread < 0.02 && !messages->GetWarning() && !messages->GetError(),
    "quads: ink per cell follows the transfer function (worst " + Num(error) +
      ", worst spread between rows " + Num(spread) + "; ink/expected %:" + profile + ")");

  // the same cells as triangles, then as triangle strips (other primitive offsets)
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(quad);
  triangles->Update();
  scene.Mapper->SetInputData(triangles->GetOutput());
  scene.Window->Render();
  error = CellError(vtkHatchingTest::Capture(scene.Window), profile);
  ok &= Check(error < CellToneBound, "triangles: per cell (worst " + Num(error) + ")");
  vtkNew<vtkStripper> strips;
  strips->SetInputData(triangles->GetOutput());
  strips->PassCellDataAsFieldDataOff();
  strips->Update();
  const bool haveStrips = strips->GetOutput()->GetNumberOfStrips() > 0;
  scene.Mapper->SetInputData(strips->GetOutput());
  scene.Window->Render();
  image = vtkHatchingTest::Capture(scene.Window);
  const double stripInk = vtkHatchingTest::MeanInk(image);
  // vtkStripper drops cell data: the array is gone, the mapper warns and uses the light
  ok &= Check(haveStrips && messages->GetWarning() && stripInk < 0.1,
    "strips without the array: warning, light's tone (ink " + Num(stripInk) + ")");
  messages->Clear();

  // lines and vertices before the polygons shift the primitive ids: still per cell
  auto shifted = MakeQuad();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkCellArray> lines;
  for (vtkIdType i = 0; i < 5; ++i)
  {
    verts->InsertNextCell(1, &i);
    const vtkIdType line[2] = { i, i + 1 };
    lines->InsertNextCell(2, line);
  }
  shifted->SetVerts(verts);
  shifted->SetLines(lines);
  vtkNew<vtkDoubleArray> values;
  values->SetName("value");
  auto* old = vtkDoubleArray::SafeDownCast(quad->GetCellData()->GetArray("value"));
  for (vtkIdType c = 0; c < 10; ++c)
  {
    values->InsertNextValue(0.0); // the verts and lines come first in the cell ids
  }
  for (vtkIdType c = 0; c < old->GetNumberOfValues(); ++c)
  {
    values->InsertNextValue(old->GetValue(c));
  }
  shifted->GetCellData()->RemoveArray("value");
  shifted->GetCellData()->AddArray(values);
  scene.Mapper->SetInputData(shifted);
  scene.Window->Render();
  error = CellError(vtkHatchingTest::Capture(scene.Window), profile);
  ok &= Check(error < CellToneBound && !messages->GetWarning(),
    "with vertices and lines first: per cell (worst " + Num(error) + ";" + profile + ")");

  // a tone function edit: the cell buffer is rebuilt once, the shader is not
  scene.Mapper->SetInputData(quad);
  scene.Window->Render();
  const int shaders = scene.Mapper->GetShaderBuildCount();
  const int uploads = scene.Mapper->GetCellBufferUploadCount();
  function->AddPoint(0.0, 0.6);
  scene.Window->Render();
  scene.Window->Render();
  ok &= Check(scene.Mapper->GetShaderBuildCount() == shaders &&
      scene.Mapper->GetCellBufferUploadCount() == uploads + 1,
    "tone function edit: shaders built " + Num(scene.Mapper->GetShaderBuildCount() - shaders) +
      ", cell buffer uploads " + Num(scene.Mapper->GetCellBufferUploadCount() - uploads) +
      " (expected 0 and 1)");
  const double first =
    vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window), 1, 7, 8, 56);
  ok &= Check(std::abs(first - 0.4) < 0.06,
    "the edit shows in the first cell (ink " + Num(first) + ", expected about 0.4)");
  function->AddPoint(0.0, 0.95);

  // data and light: the cell's tone times the light
  style->SetToneSourceToDataAndLight();
  scene.Actor->GetProperty()->SetDiffuse(0.5);
  scene.Window->Render();
  const double dim = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
  scene.Actor->GetProperty()->SetDiffuse(1.0);
  scene.Window->Render();
  const double lit = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
  ok &= Check(dim > lit + 0.15,
    "data and light: half diffuse is darker (ink " + Num(lit) + " lit, " + Num(dim) +
      " at half diffuse)");
  style->SetToneSourceToData();

  // one buffer for both: tone from the cell array and regions from another cell array;
  // the right half is blank, the left half follows the tone
  vtkNew<vtkIntArray> regions;
  regions->SetName("material");
  for (vtkIdType c = 0; c < quad->GetNumberOfCells(); ++c)
  {
    regions->InsertNextValue(old->GetValue(c) < 0.5 ? 1 : 2);
  }
  quad->GetCellData()->AddArray(regions);
  quad->Modified();
  vtkNew<vtkHatchingRegionTable> table;
  table->SetArrayName("material");
  table->SetRegion(1, vtkHatchingRegionTable::Lines, 0.0, 1.0, 1.0);
  table->SetRegion(2, vtkHatchingRegionTable::Blank, 0.0, 1.0, 1.0);
  scene.Mapper->SetRegionTable(table);
  scene.Window->Render();
  image = vtkHatchingTest::Capture(scene.Window);
  double worst = 0.0;
  for (int c = 0; c < Columns / 2; ++c)
  {
    const double ink = vtkHatchingTest::MeanInk(image, c * 8 + 1, c * 8 + 7, 8, Size - 8);
    worst = std::max(worst, std::abs(ink - Expected((c + 0.5) / Columns)));
  }
  const double blank = vtkHatchingTest::MeanInk(image, Size / 2, Size, 0, Size);
  ok &= Check(worst < CellToneBound && blank < 0.01,
    "tone and regions from one buffer: left follows the tone (worst " + Num(worst) +
      "), right blank (ink " + Num(blank) + ")");
  ok &= Check(!messages->GetError() && !messages->GetWarning(), "no other message");
  return ok ? 0 : 1;
}
