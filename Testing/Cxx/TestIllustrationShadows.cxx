// SPDX-License-Identifier: BSD-3-Clause
// Shadows with vtkShadowMapPass: shadowed regions hatch darker.
//
// The hatching takes VTK's lit colour after VTK's lighting code, and vtkShadowMapPass
// scales the lighting lines that code accumulates (the hatching keeps them), so a
// shadow lowers the intensity I and the strokes thicken there. A sphere floats above a
// hatched floor under one directional light. The floor's ink is measured at the
// centre of the sphere's shadow (computed from the light direction) and at a lit
// point of the floor, with and without the pass: in the shadow it must rise by more
// than 0.3 (about the light's share of the tone), at the lit point stay within 0.05.
// The picture is also compared with a baseline. Then the sphere's lighting is turned
// off (and its colour made grey, so that it hatches): under the pass it must draw,
// hatched (ink and paper in the middle of its disc) and with VTK's own shading
// (hatching off), with no error or warning from any object, and its pixels there must
// be those it has without the pass (an unlit surface has no light for a shadow to dim).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderPassCollection.h"
#include "vtkSequencePass.h"
#include "vtkShadowMapBakerPass.h"
#include "vtkShadowMapPass.h"
#include "vtkTestErrorObserver.h"

#include "vtkOutputWindow.h"

#include <cmath>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// display position of a world point
void ToDisplay(vtkRenderer* renderer, const double world[3], int pixel[2])
{
  renderer->SetWorldPoint(world[0], world[1], world[2], 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  pixel[0] = static_cast<int>(d[0]);
  pixel[1] = static_cast<int>(d[1]);
}
}

int TestIllustrationShadows(int argc, char* argv[])
{
  bool ok = true;
  auto sphere = vtkHatchingTest::MakeSphere(64);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
  scene.Mapper->GetStyle()->SetModeToHalftone();
  scene.Mapper->GetStyle()->SetStrokeScale(0.75);
  scene.Actor->SetPosition(0, 1, 0); // radius 0.5, centre 1 above the floor
  scene.Actor->GetProperty()->SetAmbient(0.15);

  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-2.5, 0, -2.5);
  floor->SetPoint1(2.5, 0, -2.5);
  floor->SetPoint2(-2.5, 0, 2.5);
  floor->SetResolution(8, 8);
  vtkNew<vtkHatchingPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floor->GetOutputPort());
  floorMapper->GetStyle()->SetModeToHalftone();
  floorMapper->GetStyle()->SetCoordinateModeToScreenSpace();
  floorMapper->GetStyle()->SetAngle(45);
  vtkNew<vtkActor> floorActor;
  floorActor->SetMapper(floorMapper);
  floorActor->GetProperty()->SetAmbient(0.15);
  floorActor->GetProperty()->SetDiffuse(0.85);
  scene.Renderer->AddActor(floorActor);

  // light from (2, 2, 1): the shadow of the sphere's centre falls at (-1, 0, -0.5)
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(2, 2, 1);
  light->SetFocalPoint(0, 0, 0);
  scene.Renderer->AddLight(light);

  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, 4, 6);
  camera->SetFocalPoint(0, 0.3, 0);
  camera->SetViewUp(0, 1, 0);
  scene.Renderer->ResetCameraClippingRange();

  const double shadowCentre[3] = { -1.0, 0.0, -0.5 };
  const double litPoint[3] = { 1.2, 0.0, 0.8 };
  int shadowPixel[2];
  int litPixel[2];
  ToDisplay(scene.Renderer, shadowCentre, shadowPixel);
  ToDisplay(scene.Renderer, litPoint, litPixel);
  auto inkAround = [](vtkImageData* image, const int p[2])
  { return vtkHatchingTest::MeanInk(image, p[0] - 8, p[0] + 8, p[1] - 5, p[1] + 5); };

  scene.Window->Render();
  auto plain = vtkHatchingTest::Capture(scene.Window);

  vtkNew<vtkShadowMapPass> shadows;
  vtkNew<vtkSequencePass> sequence;
  vtkNew<vtkRenderPassCollection> passes;
  passes->AddItem(shadows->GetShadowMapBakerPass());
  passes->AddItem(shadows);
  sequence->SetPasses(passes);
  vtkNew<vtkCameraPass> cameraPass;
  cameraPass->SetDelegatePass(sequence);
  scene.Renderer->SetPass(cameraPass);
  scene.Window->Render();
  auto shadowed = vtkHatchingTest::Capture(scene.Window);

  const double before = inkAround(plain, shadowPixel);
  const double after = inkAround(shadowed, shadowPixel);
  const double litBefore = inkAround(plain, litPixel);
  const double litAfter = inkAround(shadowed, litPixel);
  ok &= Check(after > before + 0.3,
    "in the sphere's shadow the floor hatches darker: ink " + Num(before) + " -> " + Num(after));
  ok &= Check(std::abs(litAfter - litBefore) < 0.05,
    "a lit point of the floor keeps its tone: ink " + Num(litBefore) + " -> " + Num(litAfter));
  const int result = vtkRegressionTestImage(scene.Window);

  // the sphere unlit: drawn under the pass as without it
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    for (vtkObject* object : std::vector<vtkObject*>{
           scene.Mapper, floorMapper, scene.Window, shadows, vtkOutputWindow::GetInstance() })
    {
      object->AddObserver(vtkCommand::ErrorEvent, observer);
      object->AddObserver(vtkCommand::WarningEvent, observer);
    }
    scene.Actor->GetProperty()->LightingOff();
    scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
    int centre[2];
    const double sphereCentre[3] = { 0.0, 1.0, 0.0 };
    ToDisplay(scene.Renderer, sphereCentre, centre);
    // the pixels of a box inside the sphere's disc
    auto same = [&](vtkImageData* a, vtkImageData* b)
    {
      long differing = 0;
      for (int y = centre[1] - 12; y <= centre[1] + 12; ++y)
      {
        for (int x = centre[0] - 12; x <= centre[0] + 12; ++x)
        {
          for (int c = 0; c < 3; ++c)
          {
            differing += a->GetScalarComponentAsDouble(x, y, 0, c) !=
              b->GetScalarComponentAsDouble(x, y, 0, c);
          }
        }
      }
      return differing;
    };
    for (const bool hatching : { true, false })
    {
      const std::string what = hatching ? "an unlit hatched sphere" : "an unlit sphere, stock";
      scene.Mapper->SetHatching(hatching);
      scene.Window->Render();
      scene.Window->Render();
      auto unlitShadowed = vtkHatchingTest::Capture(scene.Window);
      scene.Renderer->SetPass(nullptr);
      scene.Window->Render();
      auto unlitPlain = vtkHatchingTest::Capture(scene.Window);
      scene.Renderer->SetPass(cameraPass);
      const double ink = vtkHatchingTest::MeanInk(
        unlitShadowed, centre[0] - 12, centre[0] + 12, centre[1] - 12, centre[1] + 12);
      ok &= Check(hatching ? ink > 0.05 && ink < 0.95 : true,
        what + " under the pass draws ink and paper (ink " + Num(ink) + ")");
      ok &= Check(same(unlitShadowed, unlitPlain) == 0,
        what + ": the same pixels with and without the pass (" +
          Num(same(unlitShadowed, unlitPlain)) + " differ)");
    }
    ok &= Check(!observer->GetError() && !observer->GetWarning(),
      "unlit under the pass: no error or warning" +
        (observer->GetError() || observer->GetWarning()
            ? ": " + observer->GetErrorMessage() + observer->GetWarningMessage()
            : std::string()));
  }
  scene.Renderer->SetPass(nullptr);
  cameraPass->ReleaseGraphicsResources(scene.Window);
  shadows->ReleaseGraphicsResources(scene.Window);
  return ok && result != vtkTesting::FAILED ? 0 : 1;
}
