// SPDX-License-Identifier: BSD-3-Clause
// Regression image: a hatched sphere (stroke map), a hatched torus (line screen) and a
// cube drawn by VTK's stock mapper, outlined by vtkHatchingOutlinePass in one call:
// silhouettes against the paper and against each other, the torus's inner contour,
// the cube's creases, all 2 pixels wide.
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"

int TestIllustrationOutline(int argc, char* argv[])
{
  auto sphere = vtkHatchingTest::MakeSphere(64);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
  scene.Actor->SetPosition(-1.0, 0.6, 0.0);
  scene.Actor->SetScale(0.9);

  auto torus = vtkHatchingTest::MakeTorus();
  vtkNew<vtkHatchingPolyDataMapper> torusMapper;
  torusMapper->SetInputConnection(torus->GetOutputPort());
  torusMapper->GetStyle()->SetModeToHalftone();
  torusMapper->GetStyle()->SetStrokeScale(0.75);
  vtkNew<vtkActor> torusActor;
  torusActor->SetMapper(torusMapper);
  torusActor->SetScale(0.6);
  torusActor->RotateX(60);
  torusActor->SetPosition(0.75, 0.75, -0.3);
  scene.Renderer->AddActor(torusActor);

  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> cubeActor;
  cubeActor->SetMapper(cubeMapper);
  cubeActor->GetProperty()->SetColor(0.85, 0.85, 0.85);
  cubeActor->RotateX(25);
  cubeActor->RotateY(35);
  cubeActor->SetPosition(0.1, -0.7, 0.2);
  scene.Renderer->AddActor(cubeActor);

  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 9);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  scene.Renderer->ResetCameraClippingRange();

  vtkHatchingOutlinePass::Install(scene.Renderer)->SetWidth(2.0);
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  scene.Renderer->GetPass()->ReleaseGraphicsResources(scene.Window);
  return result == vtkTesting::FAILED ? 1 : 0;
}
