// SPDX-License-Identifier: BSD-3-Clause
// Lightmap, regression image: a lit sphere (halftone lines on its texture coordinates)
// whose detail runs from d = 0 on the left to d = 1 on the right (a point array made by
// vtkElevationFilter along x), with LightmapOctaves 2: the same light gives the same
// tone, drawn with a quarter of the lines, four times as wide, on the left, the full
// pattern on the right, and lines fading in between in the middle.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkElevationFilter.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"

int TestIllustrationLightmap(int argc, char* argv[])
{
  auto sphere = vtkHatchingTest::MakeSphere(96);
  vtkNew<vtkElevationFilter> detail;
  detail->SetInputConnection(sphere->GetOutputPort());
  detail->SetLowPoint(-0.4, 0, 0);
  detail->SetHighPoint(0.4, 0, 0);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(detail->GetOutputPort());
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetLightmapArrayName("Elevation");
  style->SetLightmapOctaves(2.0); // d = 0: a quarter of the lines, four times as wide
  style->SetModeToHalftone();
  style->SetStrokeScale(0.6);
  scene.Mapper->ScalarVisibilityOff();
  scene.Actor->GetProperty()->SetSpecular(0.3);
  vtkNew<vtkLight> light; // from the upper left, as the gallery's
  light->SetLightTypeToCameraLight();
  light->SetPosition(-1, 1, 1);
  light->SetFocalPoint(0, 0, 0);
  scene.Renderer->AddLight(light);
  scene.Window->Render();
  vtkHatchingTest::Save(
    vtkHatchingTest::Capture(scene.Window), argc, argv, "TestIllustrationLightmap");
  const int result = vtkRegressionTestImage(scene.Window);
  return result != vtkTesting::FAILED ? 0 : 1;
}
