// SPDX-License-Identifier: BSD-3-Clause
// Several coloured directional lights (VTK's light-kit path): the tone follows the
// luminance of their sum, so the sphere is lit from three sides and dark between.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"

int TestHatchingLights(int argc, char* argv[])
{
  auto sphere = vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
  scene.Mapper->GetStyle()->SetModeToHalftone();
  scene.Mapper->GetStyle()->SetScreenToLine();

  const double positions[3][3] = { { -1, 1, 0.6 }, { 1, 0.8, 0.6 }, { 0, -1, 0.5 } };
  const double colors[3][3] = { { 1.0, 0.6, 0.6 }, { 0.6, 1.0, 0.6 }, { 0.7, 0.7, 1.0 } };
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToCameraLight();
    light->SetPosition(positions[i][0], positions[i][1], positions[i][2]);
    light->SetFocalPoint(0, 0, 0);
    light->SetColor(colors[i][0], colors[i][1], colors[i][2]);
    scene.Renderer->AddLight(light);
  }
  scene.Window->Render();
  return vtkRegressionTestImage(scene.Window) == vtkTesting::FAILED ? 1 : 0;
}
