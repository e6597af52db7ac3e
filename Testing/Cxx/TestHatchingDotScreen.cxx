// SPDX-License-Identifier: BSD-3-Clause
// Halftone dot screen on a sphere and a torus under the headlight, on
// their own texture coordinates: dots grow and merge where the light falls off.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkRegressionTestImage.h"

int TestHatchingDotScreen(int argc, char* argv[])
{
  vtkHatchingTest::Pair pair = vtkHatchingTest::MakePair();
  pair.Sphere->GetStyle()->SetModeToHalftone();
  pair.Sphere->GetStyle()->SetScreenToDot();
  pair.Window->Render();
  return vtkRegressionTestImage(pair.Window) == vtkTesting::FAILED ? 1 : 0;
}
