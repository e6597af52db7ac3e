// SPDX-License-Identifier: BSD-3-Clause
// Clipping planes keep working on hatched actors: the clipped half of a mid-grey quad
// shows the paper (no ink), the other half the hatching's 1 - I ink. Clipping is done
// by VTK's clip code in the vertex and fragment shaders (Clip tags), which the hatching
// leaves alone; one run per coordinate mode, since each adds its own varyings.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestIllustrationClipping(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 4);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort());
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);
  scene.Actor->GetProperty()->LightingOff();
  scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();

  // keep x > 0 (the right half), and y < 0.25 (the lower three quarters)
  vtkNew<vtkPlane> keepRight;
  keepRight->SetOrigin(0, 0, 0);
  keepRight->SetNormal(1, 0, 0);
  vtkNew<vtkPlane> keepLow;
  keepLow->SetOrigin(0, 0.25, 0);
  keepLow->SetNormal(0, -1, 0);
  scene.Mapper->AddClippingPlane(keepRight);
  scene.Mapper->AddClippingPlane(keepLow);

  const char* modes[] = { "texture coordinates", "screen space", "object space" };
  for (int mode = 0; mode < 3; ++mode)
  {
    style->SetCoordinateMode(mode);
    scene.Window->Render();
    auto image = vtkHatchingTest::Capture(scene.Window);
    if (mode == 0)
    {
      vtkHatchingTest::Save(image, argc, argv, "TestIllustrationClipping");
    }
    const double clippedLeft = vtkHatchingTest::MeanInk(image, 5, 145, 5, 295);
    // image rows count from the bottom: y = 0.25 is row 225
    const double clippedTop = vtkHatchingTest::MeanInk(image, 155, 295, 235, 295);
    const double kept = vtkHatchingTest::MeanInk(image, 155, 295, 5, 215);
    ok &= Check(clippedLeft < 0.005 && clippedTop < 0.005,
      std::string(modes[mode]) + ": clipped parts are paper (ink " + Num(clippedLeft) + ", " +
        Num(clippedTop) + ")");
    ok &= Check(std::abs(kept - 0.5) < 0.06,
      std::string(modes[mode]) + ": the kept quarter is hatched at I = 0.5 (ink " + Num(kept) +
        ")");
  }
  return ok ? 0 : 1;
}
