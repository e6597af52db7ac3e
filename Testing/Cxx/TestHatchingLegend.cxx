// SPDX-License-Identifier: BSD-3-Clause
// The hatched legend (vtkHatchingLegendActor): a sphere toned by its elevation through
// a non-linear transfer function (data times light), with the legend drawn by the
// same style on the right.
// - decoding: the ink measured in 16-pixel bands of the strip (two periods of the
//   line screen) follows 1 - f(value) of the transfer function within 0.06;
// - the legend stays on the paper: after the camera turns, the strip's pixels are
//   unchanged while the sphere's change;
// - bad use: a style whose tone comes from the light draws no legend (with a
//   warning); a label format that is not one double is refused (with a warning);
// - regression image (strip, ticks, labels, title).
#include "vtkHatchingLegendActor.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkElevationFilter.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRegressionTestImage.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <sstream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// the transfer function of the test: I(value)
double Tone(double x)
{
  return x < 0.5 ? 1.0 - 0.4 * x : 0.8 - 1.4 * (x - 0.5);
}

long DifferingPixels(vtkImageData* a, vtkImageData* b, int x0, int x1, int y0, int y1)
{
  int dims[3];
  a->GetDimensions(dims);
  auto* ra = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* rb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  long n = 0;
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(y) * dims[0] + x;
      n += ra->GetValue(3 * i) != rb->GetValue(3 * i) ? 1 : 0;
    }
  }
  return n;
}
}

int TestHatchingLegend(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  vtkNew<vtkElevationFilter> elevation; // "Elevation": 0 at the bottom, 1 at the top
  elevation->SetInputConnection(sphere->GetOutputPort());
  elevation->SetLowPoint(0.0, -0.5, 0.0);
  elevation->SetHighPoint(0.0, 0.5, 0.0);

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
  vtkNew<vtkTest::ErrorObserver> warnings;
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetCoordinateModeToScreenSpace();
  style->SetModeToHalftone();
  style->SetScreenToLine();
  vtkNew<vtkPiecewiseFunction> tone;
  tone->AddPoint(0.0, Tone(0.0));
  tone->AddPoint(0.5, Tone(0.5));
  tone->AddPoint(1.0, Tone(1.0));
  style->SetToneFunction(tone);
  style->SetToneArrayName("Elevation");
  style->SetToneSourceToDataAndLight();
  scene.Mapper->SetInputConnection(elevation->GetOutputPort());
  scene.Renderer->ResetCamera();
  scene.Actor->SetPosition(-0.2, 0.0, 0.0); // left of the legend
  scene.Renderer->GetActiveCamera()->Zoom(1.2);

  vtkNew<vtkHatchingLegendActor> legend;
  legend->AddObserver(vtkCommand::WarningEvent, warnings);
  legend->SetStyle(style);
  legend->SetPosition(0.72, 0.1);
  legend->SetSize(0.08, 0.8);
  legend->SetTitle("Elevation");
  legend->SetNumberOfLabels(5);
  legend->SetLabelFormat("%.2f");
  legend->GetLabelTextProperty()->SetFontSize(11);
  scene.Renderer->AddViewProp(legend);
  scene.Window->Render();
  ok &= Check(!warnings->GetWarning(), "no warning (" + warnings->GetWarningMessage() + ")");

  // decoding: the strip spans x in [216, 240), y in [30, 270)
  auto image = vtkHatchingTest::Capture(scene.Window);
  double worst = 0.0;
  std::ostringstream profile;
  for (int y = 30; y + 16 <= 270; y += 16)
  {
    const double value = (y + 8 - 30) / 240.0;
    const double ink = vtkHatchingTest::MeanInk(image, 219, 237, y, y + 16);
    worst = std::max(worst, std::fabs(ink - (1.0 - Tone(value))));
    profile << " " << static_cast<int>(100.0 * ink + 0.5) << "/"
            << static_cast<int>(100.0 * (1.0 - Tone(value)) + 0.5);
  }
  ok &= Check(worst < 0.06,
    "strip ink follows 1 - f(value) within 0.06 (worst " + Num(worst) +
      "; measured/expected %, bottom to top:" + profile.str() + ")");

  // the legend stays on the paper while the camera turns
  scene.Renderer->GetActiveCamera()->Azimuth(40.0);
  scene.Renderer->GetActiveCamera()->Elevation(20.0);
  scene.Window->Render();
  auto turned = vtkHatchingTest::Capture(scene.Window);
  const long stripChanged = DifferingPixels(image, turned, 216, 242, 28, 272);
  const long sphereChanged = DifferingPixels(image, turned, 40, 160, 60, 240);
  ok &= Check(stripChanged == 0 && sphereChanged > 500,
    "after a camera turn the strip is unchanged (" + Num(stripChanged) +
      " pixels differ) and the sphere is not (" + Num(sphereChanged) + ")");
  scene.Renderer->GetActiveCamera()->Elevation(-20.0);
  scene.Renderer->GetActiveCamera()->OrthogonalizeViewUp();
  scene.Renderer->GetActiveCamera()->Azimuth(-40.0);

  // bad use
  legend->SetLabelFormat("%s");
  ok &= vtkHatchingTest::Says(warnings, false, "printf format", "label format %s refused");
  ok &= Check(std::string(legend->GetLabelFormat()) == "%.2f", "the last good format is kept");
  {
    vtkHatchingTest::Scene lit = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
    vtkNew<vtkHatchingLegendActor> useless;
    useless->AddObserver(vtkCommand::WarningEvent, warnings);
    useless->SetStyle(lit.Mapper->GetStyle()); // tone from the light
    useless->SetPosition(0.9, 0.1);            // the corner, clear of the sphere
    useless->SetSize(0.05, 0.2);
    lit.Renderer->AddViewProp(useless);
    lit.Window->Render();
    ok &= vtkHatchingTest::Says(
      warnings, false, "tone comes from the light", "tone from the light: warning, no legend");
    auto litImage = vtkHatchingTest::Capture(lit.Window);
    ok &= Check(vtkHatchingTest::MeanInk(litImage, 268, 290, 28, 92) < 0.001,
      "tone from the light: nothing drawn where the legend would be");
  }

  scene.Window->Render();
  ok &= vtkRegressionTestImage(scene.Window) != vtkTesting::FAILED;
  return ok ? 0 : 1;
}
