// SPDX-License-Identifier: BSD-3-Clause
// Halftone line screen (seed Fig. 1) on a sphere and a torus under the headlight, on
// their own texture coordinates: lines thicken where the light falls off.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkRegressionTestImage.h"

int TestHatchingLineScreen(int argc, char* argv[])
{
  vtkHatchingTest::Pair pair = vtkHatchingTest::MakePair();
  pair.Sphere->GetStyle()->SetModeToHalftone();
  pair.Sphere->GetStyle()->SetScreenToLine();
  pair.Window->Render();
  return vtkRegressionTestImage(pair.Window) == vtkTesting::FAILED ? 1 : 0;
}
