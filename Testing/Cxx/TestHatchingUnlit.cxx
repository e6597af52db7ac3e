// SPDX-License-Identifier: BSD-3-Clause
// No lighting: the actor's colour alone sets the tone, so a grey sphere gets an even
// hatching whose ink matches 1 - grey.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"

#include <sstream>

int TestHatchingUnlit(int argc, char* argv[])
{
  auto sphere = vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
  scene.Mapper->GetStyle()->SetModeToHalftone();
  scene.Mapper->GetStyle()->SetScreenToLine();
  scene.Actor->GetProperty()->LightingOff();
  scene.Actor->GetProperty()->SetColor(0.6, 0.6, 0.6);
  scene.Window->Render();

  // the middle of the sphere, where the lines are not foreshortened
  auto image = vtkHatchingTest::Capture(scene.Window);
  const double ink = vtkHatchingTest::MeanInk(image, 110, 190, 110, 190);
  std::ostringstream what;
  what << "unlit grey 0.6 draws 0.4 ink in the middle (measured " << ink << ")";
  bool ok = vtkHatchingTest::Check(std::abs(ink - 0.4) < 0.05, what.str());

  ok &= vtkRegressionTestImage(scene.Window) != vtkTesting::FAILED;
  return ok ? 0 : 1;
}
