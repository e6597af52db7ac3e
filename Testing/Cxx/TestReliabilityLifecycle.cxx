// SPDX-License-Identifier: BSD-3-Clause
// GPU resource lifecycle: ReleaseGraphicsResources then render again (the pattern
// uploaded once more); one mapper in two render windows (at most one upload per frame
// while it alternates between them); a window destroyed (and its context finalized)
// and created again; the stroke map changed between frames (one upload per change);
// offscreen and onscreen switches. Each step compares the picture with the first one,
// byte for byte. The stroke map is a set one (vtkStrokeMapSource), which is uploaded.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestGL.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkOpenGLError.h" // GL loader, glGetError
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"

#include <cstring>
#include <sstream>

using vtkHatchingTest::Check;
using vtkHatchingTest::DifferingBytes;
using vtkHatchingTest::GLErrors;
using vtkHatchingTest::Num;

namespace
{
bool Same(vtkImageData* a, vtkImageData* b, const std::string& what, bool assert = true)
{
  const long d = DifferingBytes(a, b);
  const double ink = vtkHatchingTest::MeanInk(b);
  const std::string text =
    what + ": same picture as the first frame (" + Num(d) + " bytes differ, ink " + Num(ink) + ")";
  if (!assert)
  {
    std::cout << "not asserted (VTK's own mapper fails this here): " << text << std::endl;
    return true;
  }
  return Check(d == 0 && ink > 0.03, text);
}

vtkSmartPointer<vtkRenderWindow> NewWindow(vtkRenderer* renderer)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetMultiSamples(0);
  window->SetSize(200, 200);
  window->AddRenderer(renderer);
  return window;
}
}

int TestReliabilityLifecycle(int, char*[])
{
  bool ok = true;
  vtkNew<vtkTest::ErrorObserver> observer;
  auto sphere = vtkHatchingTest::MakeSphere();

  // Not tested: vtkRenderWindow::ReleaseGraphicsResources followed by a render. VTK
  // 9.1's own textured actor fails it (the window's texture units run out: "Hardware
  // does not support the number of textures defined"; textures then fail to be created,
  // and vtkOpenGLTexture can abort in ResampleToPowerOfTwo), so no mapper can pass it.
  // The mapper's own ReleaseGraphicsResources, a new context and a new window are tested.

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
  vtkHatchingPolyDataMapper* mapper = scene.Mapper;
  // a stroke map set, so there is a texture to release and upload again (the built-in
  // one is computed)
  vtkNew<vtkStrokeMapSource> map;
  mapper->GetStyle()->SetStrokeMapConnection(map->GetOutputPort());
  mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  mapper->AddObserver(vtkCommand::WarningEvent, observer);
  scene.Window->Render();
  auto first = vtkHatchingTest::Capture(scene.Window);
  ok &= Check(mapper->GetPatternUploadCount() == 1, "first frame: one upload");

  // --- ReleaseGraphicsResources, then render again ---------------------------------
  {
    mapper->ReleaseGraphicsResources(scene.Window);
    scene.Window->Render();
    ok &=
      Same(first, vtkHatchingTest::Capture(scene.Window), "after mapper ReleaseGraphicsResources");
    ok &= Check(mapper->GetPatternUploadCount() == 2,
      "released texture uploaded again once (uploads " + Num(mapper->GetPatternUploadCount()) +
        ")");
    ok &= Check(GLErrors(scene.Window) == 0, "release and render: no GL error");
    // twice in a row, and on a window the mapper never drew into: harmless
    mapper->ReleaseGraphicsResources(scene.Window);
    mapper->ReleaseGraphicsResources(scene.Window);
    vtkNew<vtkRenderWindow> unused;
    mapper->ReleaseGraphicsResources(unused);
    scene.Window->Render();
    ok &= Same(first, vtkHatchingTest::Capture(scene.Window), "after double release");
  }

  // --- one mapper drawn in two render windows -------------------------------------
  {
    vtkNew<vtkRenderer> renderer2;
    renderer2->SetBackground(1, 1, 1);
    renderer2->SetActiveCamera(scene.Renderer->GetActiveCamera());
    vtkNew<vtkActor> actor2;
    actor2->SetMapper(mapper);
    renderer2->AddActor(actor2);
    auto window2 = NewWindow(renderer2);
    const int uploads = mapper->GetPatternUploadCount();
    for (int round = 0; round < 3; ++round)
    {
      window2->Render();
      ok &= Same(
        first, vtkHatchingTest::Capture(window2), "second window, round " + std::to_string(round));
      ok &= Check(GLErrors(window2) == 0, "second window: no GL error");
      scene.Window->Render();
      ok &= Same(first, vtkHatchingTest::Capture(scene.Window),
        "first window again, round " + std::to_string(round));
      ok &= Check(GLErrors(scene.Window) == 0, "first window: no GL error");
    }
    // the mapper keeps one pattern texture, for the context it drew into last: each
    // frame in the other window uploads it again (6 here), never more than once a frame
    const int alternating = mapper->GetPatternUploadCount() - uploads;
    ok &= Check(alternating >= 1 && alternating <= 6,
      "6 frames alternating between two windows: at most one upload per frame (" +
        Num(alternating) + ")");
    window2->RemoveRenderer(renderer2);
    renderer2->RemoveActor(actor2);
    mapper->ReleaseGraphicsResources(window2);
    scene.Window->Render();
    ok &=
      Same(first, vtkHatchingTest::Capture(scene.Window), "after the second window is gone", true);
  }

  // --- a window destroyed and created again ----------------------------------------
  {
    // Finalize destroys the context; the next Render creates a new one
    scene.Window->Finalize();
    scene.Window->Render();
    ok &= Same(first, vtkHatchingTest::Capture(scene.Window), "after Finalize and a new context");
    // the window object itself deleted (it releases its renderers' resources), a new
    // window takes the same renderer
    vtkSmartPointer<vtkRenderer> renderer = scene.Renderer;
    scene.Window = nullptr;
    scene.Window = NewWindow(renderer);
    scene.Window->Render();
    ok &= Same(first, vtkHatchingTest::Capture(scene.Window), "in a new window object");
    ok &= Check(GLErrors(scene.Window) == 0, "new window: no GL error");
  }

  // --- offscreen and onscreen switches --------------------------------------------
  {
    for (int round = 0; round < 2; ++round)
    {
      scene.Window->SetOffScreenRendering(1);
      scene.Window->Render();
      ok &= Same(
        first, vtkHatchingTest::Capture(scene.Window), "offscreen, round " + std::to_string(round));
      ok &= Check(GLErrors(scene.Window) == 0, "offscreen: no GL error");
      scene.Window->SetOffScreenRendering(0);
      scene.Window->Render();
      ok &= Same(
        first, vtkHatchingTest::Capture(scene.Window), "onscreen, round " + std::to_string(round));
      ok &= Check(GLErrors(scene.Window) == 0, "onscreen: no GL error");
    }
  }

  // --- the stroke map changed between frames: one upload per change ----------------
  {
    vtkNew<vtkStrokeMapSource> source;
    vtkHatchingStyle* style = mapper->GetStyle();
    style->SetStrokeMapConnection(source->GetOutputPort());
    int uploads = mapper->GetPatternUploadCount();
    auto frame = [&](int expected, const std::string& what)
    {
      scene.Window->Render();
      const int got = mapper->GetPatternUploadCount() - uploads;
      uploads = mapper->GetPatternUploadCount();
      return Check(got == expected,
        what + ": " + std::to_string(expected) + " upload(s), got " + std::to_string(got));
    };
    ok &= frame(1, "new stroke-map connection");
    ok &= frame(0, "unchanged frame");
    ok &= frame(0, "unchanged frame");
    auto before = vtkHatchingTest::Capture(scene.Window);
    source->SetSeed(7);
    ok &= frame(1, "seed changed");
    ok &= Check(DifferingBytes(before, vtkHatchingTest::Capture(scene.Window)) > 0,
      "seed changed: the picture changed");
    ok &= frame(0, "unchanged frame");
    source->AddLayer(10.0, 6.0, 1.0);
    ok &= frame(1, "layer added");
    source->Modified(); // modified but equal output: re-executes, so one upload
    ok &= frame(1, "source modified");
    style->SetSharpness(3.0);
    style->SetAngle(15.0);
    style->SetStrokeScale(1.25);
    ok &= frame(0, "numbers changed");
    vtkNew<vtkImageData> data;
    data->DeepCopy(source->GetOutput());
    style->SetStrokeMapData(data);
    ok &= frame(1, "stroke map data set");
    ok &= frame(0, "unchanged frame");
    data->GetPointData()->GetScalars()->SetComponent(0, 0, 17);
    data->Modified();
    ok &= frame(1, "stroke map data modified");
    style->SetModeToHalftone();
    ok &= frame(0, "halftone mode (the line screen is computed: nothing to upload)");
    style->SetScreenToDot();
    ok &= frame(1, "dot screen");
    ok &= frame(0, "unchanged frame");
    style->SetModeToStrokeMap();
    ok &= frame(1, "back to the stroke map");
    ok &= frame(0, "unchanged frame");
  }
  ok &= Check(!observer->GetError() && !observer->GetWarning(),
    "no error or warning from the mapper (got '" + observer->GetErrorMessage() +
      observer->GetWarningMessage() + "')");
  return ok ? 0 : 1;
}
