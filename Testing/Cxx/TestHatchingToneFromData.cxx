// SPDX-License-Identifier: BSD-3-Clause
// Tone from data: a point array through a transfer function sets the intensity. A
// flat quad carries a known gradient (the array equals x, 0 to 1 across the window);
// the ink measured in each column must follow the transfer function. Then the
// default mapping (low values to paper, high to ink), data times light, a cell array,
// and bad arrays (missing, non-numeric, NaN values) that warn and fall back.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <limits>
#include <sstream>

using vtkHatchingTest::Check;

namespace
{
// worst difference between the ink of 16-pixel-wide columns and the expected ink
double ColumnError(vtkImageData* image, double (*expected)(double), std::string& profile)
{
  double worst = 0.0;
  std::ostringstream s;
  for (int x = 0; x + 16 <= 256; x += 16)
  {
    const double ink = vtkHatchingTest::MeanInk(image, x, x + 16, 0, 256);
    const double value = (x + 8) / 256.0; // the array at the column's centre
    worst = std::max(worst, std::abs(ink - expected(value)));
    s << " " << static_cast<int>(100 * ink + 0.5);
  }
  profile = s.str();
  return worst;
}

double StepFunction(double x)
{
  // the transfer function below: I = 0.9 up to 0.5, then falls to 0.2 at 1
  const double I = x < 0.5 ? 0.9 : 0.9 - 0.7 * (x - 0.5) / 0.5;
  return 1.0 - I;
}

double DefaultMapping(double x)
{
  return x; // low values paper, high values ink
}
}

int TestHatchingToneFromData(int, char*[])
{
  bool ok = true;
  const int size = 256;
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(64, 1);
  plane->Update();
  vtkNew<vtkPolyData> quad;
  quad->ShallowCopy(plane->GetOutput());
  vtkNew<vtkDoubleArray> gradient;
  gradient->SetName("gradient");
  for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
  {
    gradient->InsertNextValue(quad->GetPoint(i)[0] + 0.5); // x from -0.5..0.5 to 0..1
  }
  quad->GetPointData()->AddArray(gradient);

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr, size, size);
  vtkNew<vtkTest::ErrorObserver> warnings;
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  scene.Mapper->SetInputData(quad);
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5); // the quad fills the window exactly

  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetCoordinateModeToScreenSpace();
  style->SetModeToHalftone();
  style->SetToneSourceToData();
  style->SetToneArrayName("gradient");

  // the transfer function
  vtkNew<vtkPiecewiseFunction> function;
  function->AddPoint(0.0, 0.9);
  function->AddPoint(0.5, 0.9);
  function->AddPoint(1.0, 0.2);
  style->SetToneFunction(function);
  scene.Window->Render();
  std::string profile;
  double error = ColumnError(vtkHatchingTest::Capture(scene.Window), StepFunction, profile);
  std::ostringstream a;
  a << "ink per column follows the transfer function within 0.06 (worst " << error
    << "; ink %:" << profile << ")";
  ok &= Check(error < 0.06 && !warnings->GetWarning(), a.str());

  // the default mapping: the array's range, low values paper, high values ink
  style->SetToneFunction(nullptr);
  scene.Window->Render();
  error = ColumnError(vtkHatchingTest::Capture(scene.Window), DefaultMapping, profile);
  std::ostringstream b;
  b << "default mapping: ink = normalized value within 0.06 (worst " << error
    << "; ink %:" << profile << ")";
  ok &= Check(error < 0.06, b.str());

  // data and light: a dimmer light makes the same data darker
  style->SetToneSourceToDataAndLight();
  scene.Window->Render();
  const double lit = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
  scene.Actor->GetProperty()->SetDiffuse(0.5);
  scene.Window->Render();
  const double dim = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
  scene.Actor->GetProperty()->SetDiffuse(1.0);
  std::ostringstream c;
  c << "data and light: ink " << lit << " under full light, " << dim << " at half diffuse";
  ok &= Check(std::abs(lit - 0.5) < 0.05 && dim > lit + 0.15, c.str());
  style->SetToneSourceToData();

  // a missing array: warning, the light sets the tone (a lit quad facing the light)
  style->SetToneArrayName("nothere");
  scene.Window->Render();
  ok &= Check(warnings->GetWarning() &&
      warnings->GetWarningMessage().find("no point array 'nothere'") != std::string::npos,
    "missing array: warning (" + warnings->GetWarningMessage() + ")");
  warnings->Clear();
  ok &= Check(vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window)) < 0.1,
    "missing array: the light's tone is drawn (a fully lit quad is mostly paper)");

  // a non-numeric array
  vtkNew<vtkStringArray> labels;
  labels->SetName("labels");
  labels->SetNumberOfValues(quad->GetNumberOfPoints());
  quad->GetPointData()->AddArray(labels);
  style->SetToneArrayName("labels");
  scene.Window->Render();
  ok &= Check(warnings->GetWarningMessage().find("not numeric") != std::string::npos,
    "non-numeric array: warning (" + warnings->GetWarningMessage() + ")");
  warnings->Clear();

  // a cell array: one flat tone per cell (TestHatchingCellTone measures it)
  vtkNew<vtkDoubleArray> perCell;
  perCell->SetName("percell");
  perCell->SetNumberOfValues(quad->GetNumberOfCells());
  for (vtkIdType c = 0; c < quad->GetNumberOfCells(); ++c)
  {
    perCell->SetValue(c, c % 2); // default mapping: every other cell paper, then ink
  }
  quad->GetCellData()->AddArray(perCell);
  style->SetToneArrayName("percell");
  scene.Window->Render();
  const double cellInk = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
  ok &= Check(!warnings->GetWarning() && std::abs(cellInk - 0.5) < 0.05,
    "cell array: drawn with no warning, cells alternately paper and ink (mean ink " +
      vtkHatchingTest::Num(cellInk) + ", expected 0.5)");
  warnings->Clear();

  // NaN values: warning, drawn as paper, the rest as before
  gradient->SetValue(0, std::numeric_limits<double>::quiet_NaN());
  gradient->Modified();
  quad->Modified();
  style->SetToneArrayName("gradient");
  scene.Window->Render();
  ok &= Check(warnings->GetWarningMessage().find("NaN") != std::string::npos,
    "NaN values: warning (" + warnings->GetWarningMessage() + ")");
  const double withNaN = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
  std::ostringstream d;
  d << "NaN values: the picture is still the data's (ink " << withNaN << ")";
  ok &= Check(std::abs(withNaN - 0.5) < 0.05, d.str());
  return ok ? 0 : 1;
}
