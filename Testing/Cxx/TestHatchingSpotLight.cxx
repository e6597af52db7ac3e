// SPDX-License-Identifier: BSD-3-Clause
// A positional spot light over a floor and a sphere (VTK's positional-light path):
// paper inside the cone, denser ink outside it and with distance.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkRegressionTestImage.h"

int TestHatchingSpotLight(int argc, char* argv[])
{
  auto sphere = vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
  scene.Mapper->GetStyle()->SetModeToHalftone();
  scene.Mapper->GetStyle()->SetScreenToDot();

  vtkNew<vtkPlaneSource> floor;
  // normal up: point1 along +z, point2 along +x
  floor->SetOrigin(-1.5, -0.25, -1.5);
  floor->SetPoint1(-1.5, -0.25, 1.5);
  floor->SetPoint2(1.5, -0.25, -1.5);
  vtkNew<vtkHatchingPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floor->GetOutputPort());
  floorMapper->SetStyle(scene.Mapper->GetStyle());
  vtkNew<vtkActor> floorActor;
  floorActor->SetMapper(floorMapper);
  scene.Renderer->AddActor(floorActor);
  scene.Actor->SetScale(0.5);

  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(true);
  spot->SetPosition(0.8, 3.0, 0.6);
  spot->SetFocalPoint(0.0, -0.25, 0.0);
  spot->SetConeAngle(16.0);
  spot->SetExponent(4.0);
  spot->SetAttenuationValues(1.0, 0.0, 0.0);
  scene.Renderer->AddLight(spot);

  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0.0, 2.0, 4.0);
  camera->SetFocalPoint(0.0, -0.3, 0.0);
  camera->SetViewUp(0, 1, 0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  return vtkRegressionTestImage(scene.Window) == vtkTesting::FAILED ? 1 : 0;
}
