// SPDX-License-Identifier: BSD-3-Clause
// The pattern texture of a style lives on the rendering side, one per render window:
// two mappers with one style in one window upload it once; the same style drawn in a
// second window uploads once more there, and that window draws the same picture; an
// unchanged frame uploads nothing in either; a second style in a window uploads its
// own; a stroke-map change uploads once per window; a window whose graphics resources
// are released (Finalize) uploads again once and draws the same picture; a window
// deleted and replaced by a new one uploads once in the new one. Every step asserts
// the upload counts (GetPatternUploadCount, summed over the mappers) and no error or
// warning.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkTestErrorObserver.h"

#include <iostream>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// A window with two spheres side by side, each drawn by its own mapper with `style`.
struct TwoSpheres
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  std::vector<vtkSmartPointer<vtkHatchingPolyDataMapper>> Mappers;
};

TwoSpheres MakeTwoSpheres(
  vtkAlgorithm* sphere, vtkHatchingStyle* style, vtkCamera* camera, vtkCommand* observer)
{
  TwoSpheres scene;
  scene.Window = vtkSmartPointer<vtkRenderWindow>::New();
  scene.Window->SetMultiSamples(0);
  scene.Window->SetSize(240, 120);
  scene.Renderer = vtkSmartPointer<vtkRenderer>::New();
  scene.Renderer->SetBackground(1.0, 1.0, 1.0);
  scene.Renderer->SetActiveCamera(camera);
  scene.Window->AddRenderer(scene.Renderer);
  for (int i = 0; i < 2; ++i)
  {
    auto mapper = vtkSmartPointer<vtkHatchingPolyDataMapper>::New();
    mapper->SetInputConnection(sphere->GetOutputPort());
    mapper->SetStyle(style);
    mapper->AddObserver(vtkCommand::ErrorEvent, observer);
    mapper->AddObserver(vtkCommand::WarningEvent, observer);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetPosition(1.1 * i, 0.0, 0.0);
    scene.Renderer->AddActor(actor);
    scene.Mappers.push_back(mapper);
  }
  return scene;
}

int Uploads(const TwoSpheres& scene)
{
  int n = 0;
  for (const auto& mapper : scene.Mappers)
  {
    n += mapper->GetPatternUploadCount();
  }
  return n;
}
}

int TestHatchingTextureSharing(int, char*[])
{
  bool ok = true;
  vtkNew<vtkTest::ErrorObserver> observer;
  auto sphere = vtkHatchingTest::MakeSphere(48);
  vtkNew<vtkStrokeMapSource> strokes;
  vtkNew<vtkHatchingStyle> style;
  style->SetStrokeMapConnection(strokes->GetOutputPort());
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.55, 0.0, 4.0);
  camera->SetFocalPoint(0.55, 0.0, 0.0);
  camera->SetViewAngle(30.0);

  TwoSpheres first = MakeTwoSpheres(sphere, style, camera, observer);
  first.Window->Render();
  ok &= Check(Uploads(first) == 1,
    "two mappers with one style in one window: one upload (" + Num(Uploads(first)) + ")");
  first.Window->Render();
  ok &= Check(Uploads(first) == 1, "unchanged frame: no upload");
  auto picture = vtkHatchingTest::Capture(first.Window);
  ok &= Check(vtkHatchingTest::MeanInk(picture) > 0.03,
    "the first window draws ink (" + Num(vtkHatchingTest::MeanInk(picture)) + ")");

  // the same style in a second window: its own upload there, the same picture
  {
    TwoSpheres second = MakeTwoSpheres(sphere, style, camera, observer);
    second.Window->Render();
    ok &= Check(Uploads(second) == 1,
      "the style in a second window: one upload there (" + Num(Uploads(second)) + ")");
    ok &=
      Check(vtkHatchingTest::DifferingBytes(picture, vtkHatchingTest::Capture(second.Window)) == 0,
        "the second window draws the first window's picture");
    first.Window->Render();
    second.Window->Render();
    ok &= Check(Uploads(first) == 1 && Uploads(second) == 1,
      "unchanged frames in both windows: no upload (" + Num(Uploads(first) - 1) + ", " +
        Num(Uploads(second) - 1) + ")");

    // a second style in the first window uploads its own pattern, once
    vtkNew<vtkHatchingStyle> other;
    other->SetModeToHalftone();
    other->SetScreenToDot(); // (the line screen is computed, it uploads nothing)
    first.Mappers[1]->SetStyle(other);
    first.Window->Render();
    first.Window->Render();
    ok &= Check(Uploads(first) == 2,
      "a second style in the window: one upload of its own (" + Num(Uploads(first) - 1) + ")");
    first.Mappers[1]->SetStyle(style);
    first.Window->Render();
    ok &= Check(Uploads(first) == 2, "back to the shared style: no upload (its texture is kept)");
    ok &=
      Check(vtkHatchingTest::DifferingBytes(picture, vtkHatchingTest::Capture(first.Window)) == 0,
        "back to the shared style: the first picture");

    // a stroke-map change: one upload per window
    strokes->SetSeed(5);
    first.Window->Render();
    second.Window->Render();
    ok &= Check(Uploads(first) == 3 && Uploads(second) == 2,
      "a stroke-map change: one upload in each window (" + Num(Uploads(first) - 2) + ", " +
        Num(Uploads(second) - 1) + ")");
    picture = vtkHatchingTest::Capture(first.Window);
    ok &=
      Check(vtkHatchingTest::DifferingBytes(picture, vtkHatchingTest::Capture(second.Window)) == 0,
        "after the change both windows draw the same picture");

    // the window's graphics resources released with its context: uploaded again once
    second.Window->Finalize();
    second.Window->Render();
    second.Window->Render();
    ok &= Check(Uploads(second) == 3,
      "a finalized window uploads again once (" + Num(Uploads(second) - 2) + ")");
    ok &=
      Check(vtkHatchingTest::DifferingBytes(picture, vtkHatchingTest::Capture(second.Window)) == 0,
        "a finalized window draws the same picture again");
    first.Window->Render();
    ok &= Check(Uploads(first) == 3, "the other window's release leaves this one's texture");
  } // the second window, its mappers and actors are deleted here

  // a new window after the second one is gone: one upload there, none in the first
  {
    TwoSpheres third = MakeTwoSpheres(sphere, style, camera, observer);
    third.Window->Render();
    first.Window->Render();
    ok &= Check(Uploads(third) == 1 && Uploads(first) == 3,
      "a new window: one upload there (" + Num(Uploads(third)) + "), none in the first (" +
        Num(Uploads(first) - 3) + ")");
    ok &=
      Check(vtkHatchingTest::DifferingBytes(picture, vtkHatchingTest::Capture(third.Window)) == 0,
        "the new window draws the same picture");
  }

  ok &= Check(!observer->GetError() && !observer->GetWarning(),
    "no error or warning" +
      (observer->GetError() || observer->GetWarning()
          ? ": " + observer->GetErrorMessage() + observer->GetWarningMessage()
          : std::string()));
  return ok ? 0 : 1;
}
