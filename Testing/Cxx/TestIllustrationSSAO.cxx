// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAOPass over hatched actors: the pass adds its position and normal outputs after
// the lighting code (it appends after the Light::Impl tag the hatching keeps), so the
// shaders still compile and the picture is hatched, darkened where the sphere meets
// the plane. Checked: no GL error, the hatching's full-ink and paper pixels are still
// there, the pass adds ink overall (by more than 0.005, less than 0.2 of mean
// difference), and where it adds it (mean ink with the pass minus without, over
// 40x24-pixel boxes about world points projected to the window, each inside it): at
// each of three points where the sphere meets the floor (the foot, left and right of
// it) more than 0.03, and more than three times the most it adds at any of five open
// faces (the sphere facing the camera, the floor in front of it on both sides and far
// behind it on both sides).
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

#include <algorithm>
#include <iostream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// the window position of a world point
void Project(vtkRenderer* renderer, double x, double y, double z, int& px, int& py)
{
  renderer->SetWorldPoint(x, y, z, 1.0);
  renderer->WorldToDisplay();
  double d[3];
  renderer->GetDisplayPoint(d);
  px = static_cast<int>(d[0] + 0.5);
  py = static_cast<int>(d[1] + 0.5);
}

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

  // where the ink was added: boxes of 40x24 pixels about projected points
  struct Place
  {
    const char* Name;
    double X, Y, Z;
    bool Occluded;
  };
  const Place places[] = {
    { "contact (the sphere's foot)", 0.0, 0.12, 0.33, true },
    { "contact, left", -0.3, 0.12, 0.2, true },
    { "contact, right", 0.3, 0.12, 0.2, true },
    { "sphere, facing the camera", 0.0, 0.6, 0.5, false },
    { "floor, front left", -0.55, 0.0, 0.63, false },
    { "floor, front right", 0.55, 0.0, 0.63, false },
    { "floor, back left", -0.75, 0.0, -1.0, false },
    { "floor, back right", 0.75, 0.0, -1.0, false },
  };
  int dims[3];
  image->GetDimensions(dims);
  double contact = 1.0; // the least added at a contact
  double open = 0.0;    // the most added on an open face
  for (const Place& place : places)
  {
    int px = 0, py = 0;
    Project(scene.Renderer, place.X, place.Y, place.Z, px, py);
    const int x0 = px - 20, x1 = px + 20;
    const int y0 = py - 12, y1 = py + 12;
    if (!Check(x0 >= 0 && y0 >= 0 && x1 <= dims[0] && y1 <= dims[1],
          std::string(place.Name) + ": in the window (" + Num(px) + ", " + Num(py) + ")"))
    {
      ok = false;
      continue;
    }
    const double added = vtkHatchingTest::MeanInk(image, x0, x1, y0, y1) -
      vtkHatchingTest::MeanInk(plain, x0, x1, y0, y1);
    std::cout << place.Name << " at (" << px << ", " << py << "): ink added " << added << std::endl;
    if (place.Occluded)
    {
      contact = std::min(contact, added);
    }
    else
    {
      open = std::max(open, added);
    }
  }
  ok &= Check(contact > 0.03 && contact > 3.0 * std::max(open, 0.0),
    "the occlusion adds ink at the contact (" + Num(contact) +
      "), more than three times what it adds on open faces (at most " + Num(open) + ")");
  return ok ? 0 : 1;
}
