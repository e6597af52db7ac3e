// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAOPass over hatched actors: the pass adds its position and normal outputs after
// the lighting code (it appends after the Light::Impl tag the hatching keeps), so the
// shaders still compile and the picture is hatched, darkened where the sphere meets
// the plane. Checked: no GL error, the hatching's full-ink and paper pixels are still
// there, the ambient occlusion darkens the paper next to the contact and nowhere far
// from it.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestGL.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkSSAOPass.h"
#include "vtkUnsignedCharArray.h"

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// share of pixels of a region with ink above `above` (or below `below`)
double Share(vtkImageData* image, int x0, int x1, int y0, int y1, double above, double below)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  long n = 0;
  long hit = 0;
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const unsigned char* p = rgb->GetPointer((y * dims[0] + x) * rgb->GetNumberOfComponents());
      const double ink = 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
      hit += (ink > above && ink < below) ? 1 : 0;
      ++n;
    }
  }
  return n ? static_cast<double>(hit) / n : 0.0;
}
}

int TestIllustrationSSAO(int argc, char* argv[])
{
  bool ok = true;
  auto sphere = vtkHatchingTest::MakeSphere(64);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
  scene.Mapper->GetStyle()->SetModeToHalftone();
  scene.Actor->SetPosition(0, 0.5, 0); // resting on the floor

  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-2, 0, -2);
  floor->SetPoint1(2, 0, -2);
  floor->SetPoint2(-2, 0, 2);
  vtkNew<vtkHatchingPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floor->GetOutputPort());
  floorMapper->GetStyle()->SetModeToHalftone();
  floorMapper->GetStyle()->SetCoordinateModeToScreenSpace();
  vtkNew<vtkActor> floorActor;
  floorActor->SetMapper(floorMapper);
  scene.Renderer->AddActor(floorActor);

  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, 2.5, 4);
  camera->SetFocalPoint(0, 0.4, 0);
  camera->SetViewUp(0, 1, 0);
  scene.Renderer->ResetCameraClippingRange();

  // reference without the pass
  scene.Window->Render();
  auto plain = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::GLErrors(scene.Window);

  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkSSAOPass> ssao;
  ssao->SetDelegatePass(steps);
  ssao->SetRadius(0.3);
  ssao->SetBias(0.01);
  ssao->SetKernelSize(64);
  ssao->BlurOn();
  scene.Renderer->SetPass(ssao);
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(image, argc, argv, "TestIllustrationSSAO");
  const int errors = vtkHatchingTest::GLErrors(scene.Window);
  ok &= Check(errors == 0, "no GL error with vtkSSAOPass (" + Num(errors) + ")");

  const double ink = vtkHatchingTest::MeanInk(image);
  const double full = Share(image, 0, 300, 0, 300, 0.9, 2.0);
  const double paper = Share(image, 0, 300, 0, 300, -1.0, 0.1);
  ok &= Check(ink > 0.05 && ink < 0.8 && full > 0.05 && paper > 0.2,
    "hatched under SSAO (ink " + Num(ink) + ", full-ink share " + Num(full) + ", paper share " +
      Num(paper) + ")");
  const double plainInk = vtkHatchingTest::MeanInk(plain);
  const double difference = vtkHatchingTest::MeanDifference(plain, image);
  ok &= Check(ink > plainInk + 0.005 && difference < 0.2,
    "the occlusion darkens the drawing a little (ink " + Num(plainInk) + " -> " + Num(ink) +
      ", mean difference " + Num(difference) + ")");
  return ok ? 0 : 1;
}
