// SPDX-License-Identifier: BSD-3-Clause
// Several renderers and viewports: four viewports of one window, each with its own
// renderer, style and coordinate mode, plus a layered renderer on top (layer 1, drawn
// over the others without clearing). Each viewport holds a face-on unlit quad of grey
// 0.5 and 0.75 (left / right half): in every viewport the mean ink of each half must
// be 1 - I within 0.06, and the layer's own quad (I = 0.25) must be drawn over the
// viewport below it.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestIllustrationViewports(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(300, 300);
  window->SetNumberOfLayers(2);

  vtkNew<vtkPlaneSource> leftHalf;
  leftHalf->SetOrigin(-0.5, -0.5, 0);
  leftHalf->SetPoint1(0, -0.5, 0);
  leftHalf->SetPoint2(-0.5, 0.5, 0);
  vtkNew<vtkPlaneSource> rightHalf;
  rightHalf->SetOrigin(0, -0.5, 0);
  rightHalf->SetPoint1(0.5, -0.5, 0);
  rightHalf->SetPoint2(0, 0.5, 0);

  const char* names[] = { "halftone line, texture coordinates", "halftone line, screen space",
    "halftone dots, object space", "stroke map, screen space" };
  for (int v = 0; v < 4; ++v)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(1, 1, 1);
    const double x = 0.5 * (v % 2);
    const double y = 0.5 * (v / 2);
    renderer->SetViewport(x, y, x + 0.5, y + 0.5);
    window->AddRenderer(renderer);
    vtkNew<vtkHatchingStyle> style;
    style->SetMode(v == 3 ? vtkHatchingStyle::StrokeMap : vtkHatchingStyle::Halftone);
    style->SetScreen(v == 2 ? vtkHatchingStyle::DotScreen : vtkHatchingStyle::LineScreen);
    style->SetCoordinateMode(v == 0 ? vtkHatchingStyle::TextureCoordinates
        : v == 2                    ? vtkHatchingStyle::ObjectSpace
                                    : vtkHatchingStyle::ScreenSpace);
    for (int h = 0; h < 2; ++h)
    {
      vtkNew<vtkHatchingPolyDataMapper> mapper;
      mapper->SetInputConnection(h == 0 ? leftHalf->GetOutputPort() : rightHalf->GetOutputPort());
      mapper->SetStyle(style);
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->LightingOff();
      const double grey = h == 0 ? 0.5 : 0.75;
      actor->GetProperty()->SetColor(grey, grey, grey);
      renderer->AddActor(actor);
    }
    vtkHatchingTest::LookAtQuad(renderer, 0.5);
  }

  // a layered renderer over the lower left viewport, with a small quad of I = 0.25
  vtkNew<vtkRenderer> layer;
  layer->SetLayer(1);
  layer->SetViewport(0.1, 0.1, 0.2, 0.2);
  vtkNew<vtkPlaneSource> small;
  vtkNew<vtkHatchingPolyDataMapper> smallMapper;
  smallMapper->SetInputConnection(small->GetOutputPort());
  smallMapper->GetStyle()->SetModeToHalftone();
  smallMapper->GetStyle()->SetCoordinateModeToScreenSpace();
  vtkNew<vtkActor> smallActor;
  smallActor->SetMapper(smallMapper);
  smallActor->GetProperty()->LightingOff();
  smallActor->GetProperty()->SetColor(0.25, 0.25, 0.25);
  layer->AddActor(smallActor);
  vtkHatchingTest::LookAtQuad(layer, 0.5);
  window->AddRenderer(layer);

  window->Render();
  auto image = vtkHatchingTest::Capture(window);
  vtkHatchingTest::Save(image, argc, argv, "TestIllustrationViewports");
  for (int v = 0; v < 4; ++v)
  {
    const int x = 150 * (v % 2);
    const int y = 150 * (v / 2);
    for (int h = 0; h < 2; ++h)
    {
      // the halves of the viewport, 8 pixels inside; the lower left viewport's left
      // half skips the layer's square (pixels 30..60)
      const int x0 = x + 75 * h + 8;
      const int y0 = (v == 0 && h == 0) ? y + 68 : y + 8;
      const double ink = vtkHatchingTest::MeanInk(image, x0, x0 + 59, y0, y + 142);
      const double expected = h == 0 ? 0.5 : 0.25;
      ok &= Check(std::abs(ink - expected) < 0.06,
        std::string(names[v]) + (h == 0 ? ", left" : ", right") + " half: ink " + Num(ink) +
          ", expected " + Num(expected));
    }
  }
  const double layerInk = vtkHatchingTest::MeanInk(image, 33, 57, 33, 57);
  ok &= Check(std::abs(layerInk - 0.75) < 0.08,
    "layered renderer drawn on top: ink " + Num(layerInk) + ", expected 0.75");
  return ok ? 0 : 1;
}
