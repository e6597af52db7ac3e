// SPDX-License-Identifier: BSD-3-Clause
// Ink grows monotonically as the light dims, for every built-in style: a sphere under
// the headlight at intensities 1.0, 0.85, ..., 0.1.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkLight.h"
#include "vtkLightCollection.h"

#include <sstream>

using vtkHatchingTest::Check;

int TestHatchingMonotonic(int, char*[])
{
  auto sphere = vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  scene.Renderer->AddLight(headlight);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();

  const char* names[] = { "line screen", "dot screen", "cross-hatch screen", "stroke map" };
  bool ok = true;
  for (int s = 0; s < 4; ++s)
  {
    if (s < 3)
    {
      style->SetModeToHalftone();
      style->SetScreen(s);
    }
    else
    {
      style->SetModeToStrokeMap();
    }
    std::ostringstream series;
    double last = -1.0;
    bool monotonic = true;
    for (int i = 0; i < 7; ++i)
    {
      headlight->SetIntensity(1.0 - 0.15 * i);
      scene.Window->Render();
      const double ink = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
      series << " " << ink;
      monotonic &= ink > last + 0.005;
      last = ink;
    }
    ok &= Check(monotonic, std::string(names[s]) + ": ink grows as the light dims:" + series.str());
  }
  return ok ? 0 : 1;
}
