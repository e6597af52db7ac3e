// SPDX-License-Identifier: BSD-3-Clause
// The image tests can fail: the line-screen scene drawn without hatching (exactly
// what a shader that stopped hatching would draw) must not match the line-screen
// baseline, while the hatched scene does. Uses VTK's legacy image difference (the
// 9.1 regression metric) and a plain ink difference, so it holds on every version.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkImageDifference.h"
#include "vtkNew.h"

#include <sstream>

using vtkHatchingTest::Check;

namespace
{
double LegacyError(vtkImageData* image, vtkImageData* baseline)
{
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(image);
  difference->SetImageData(baseline);
  difference->Update();
  return difference->GetThresholdedError();
}
}

int TestHatchingOffFails(int, char*[])
{
  const std::string path = std::string(VTKHATCHING_BASELINE_DIR) + "/TestHatchingLineScreen.png";
  auto baseline = vtkHatchingTest::ReadPNG(path);
  if (!Check(baseline != nullptr, "baseline " + path + " can be read"))
  {
    return 1;
  }

  vtkHatchingTest::Pair pair = vtkHatchingTest::MakePair();
  pair.Sphere->GetStyle()->SetModeToHalftone();
  pair.Sphere->GetStyle()->SetScreenToLine();
  pair.Window->Render();
  auto hatched = vtkHatchingTest::Capture(pair.Window);

  pair.Sphere->HatchingOff();
  pair.Torus->HatchingOff();
  pair.Window->Render();
  auto plain = vtkHatchingTest::Capture(pair.Window);

  bool ok = true;
  const double hatchedError = LegacyError(hatched, baseline);
  const double plainError = LegacyError(plain, baseline);
  std::ostringstream a;
  a << "hatched scene matches the baseline (legacy error " << hatchedError << " <= 0.15)";
  ok &= Check(hatchedError <= 0.15, a.str());
  std::ostringstream b;
  b << "scene without hatching fails against it (legacy error " << plainError << " > 10)";
  ok &= Check(plainError > 10.0, b.str());

  const double inkDifference = vtkHatchingTest::MeanDifference(plain, baseline);
  std::ostringstream c;
  c << "mean ink difference without hatching " << inkDifference << " > 0.1";
  ok &= Check(inkDifference > 0.1, c.str());

  // ink on paper: hatched pixels are mostly ink or paper (grey only on antialiased
  // edges), smooth shading is mostly grey
  const double hatchedGrey = vtkHatchingTest::GreyShare(hatched);
  const double plainGrey = vtkHatchingTest::GreyShare(plain);
  std::ostringstream d;
  d << "grey share: hatched " << hatchedGrey << " < 0.6 x plain " << plainGrey;
  ok &= Check(hatchedGrey < 0.6 * plainGrey, d.str());
  return ok ? 0 : 1;
}
