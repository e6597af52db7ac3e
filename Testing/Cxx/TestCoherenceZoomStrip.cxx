// SPDX-License-Identifier: BSD-3-Clause
// The README's zoom strip: the same torus (its own texture coordinates) at 1x, 4x and
// 16x, hatched with the halftone line screen (top) and the default stroke map (bottom),
// with scale coherence. It checks what the strip shows: in the middle of every view
// the strokes crossed per pixel row (or column) stay within a factor 1.6 of the 1x view's, and the
// mean ink within 0.1 (the views see different parts of the surface, so the tone
// varies with the light); without scale coherence the 16x view has under a quarter of
// the 1x view's strokes. The picture goes to <tempdir>/TestCoherenceZoomStrip.png.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>

using vtkHatchingTest::Check;

namespace
{
/// Ink/paper transitions inside [x0, x0 + n) x [y0, y0 + n), per row or per column,
/// whichever is more (strokes may run either way).
double Transitions(vtkImageData* image, int x0, int y0, int n)
{
  int d[3];
  image->GetDimensions(d);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int c = rgb->GetNumberOfComponents();
  auto ink = [&](int x, int y)
  {
    const unsigned char* p = rgb->GetPointer((y * d[0] + x) * c);
    return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0 < 0.5;
  };
  long rows = 0;
  long columns = 0;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 1; i < n; ++i)
    {
      rows += ink(x0 + i, y0 + j) != ink(x0 + i - 1, y0 + j) ? 1 : 0;
      columns += ink(x0 + j, y0 + i) != ink(x0 + j, y0 + i - 1) ? 1 : 0;
    }
  }
  return static_cast<double>(std::max(rows, columns)) / n;
}
}

int TestCoherenceZoomStrip(int argc, char* argv[])
{
  const int view = 200;
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(3 * view, 2 * view);
  auto torus = vtkHatchingTest::MakeTorus();
  vtkHatchingStyle* styles[2] = { nullptr, nullptr };
  const double zooms[3] = { 1.0, 4.0, 16.0 };
  for (int row = 0; row < 2; ++row)
  {
    for (int col = 0; col < 3; ++col)
    {
      vtkNew<vtkRenderer> renderer;
      renderer->SetBackground(1.0, 1.0, 1.0);
      renderer->SetViewport(col / 3.0, (1 - row) / 2.0, (col + 1) / 3.0, (2 - row) / 2.0);
      vtkNew<vtkHatchingPolyDataMapper> mapper;
      mapper->SetInputConnection(torus->GetOutputPort());
      if (styles[row])
      {
        mapper->SetStyle(styles[row]);
      }
      else
      {
        styles[row] = mapper->GetStyle();
        styles[row]->SetScaleCoherence(true);
        if (row == 0)
        {
          styles[row]->SetModeToHalftone();
          styles[row]->SetAngle(30.0);
        }
      }
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetDiffuse(0.9);
      actor->GetProperty()->SetAmbient(0.1);
      renderer->AddActor(actor);
      vtkNew<vtkLight> light;
      light->SetLightTypeToCameraLight();
      light->SetPosition(-1.0, 1.0, 1.0);
      renderer->AddLight(light);
      window->AddRenderer(renderer);
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetPosition(0.0, -3.0, 3.0);
      camera->SetFocalPoint(0.0, -1.0, 0.35); // a point near the torus' front
      camera->SetViewUp(0.0, 0.0, 1.0);
      renderer->ResetCameraClippingRange();
      camera->Zoom(zooms[col] * 0.8);
      renderer->ResetCameraClippingRange();
    }
  }
  window->Render();
  auto image = vtkHatchingTest::Capture(window);
  vtkHatchingTest::Save(image, argc, argv, "TestCoherenceZoomStrip");

  bool ok = true;
  const int n = 60; // the middle of each view
  for (int row = 0; row < 2; ++row)
  {
    const int y0 = (1 - row) * view + (view - n) / 2;
    double t[3];
    double ink[3];
    for (int col = 0; col < 3; ++col)
    {
      const int x0 = col * view + (view - n) / 2;
      t[col] = Transitions(image, x0, y0, n);
      ink[col] = vtkHatchingTest::MeanInk(image, x0, x0 + n, y0, y0 + n);
    }
    std::ostringstream what;
    what << (row ? "stroke map" : "line screen")
         << ": strokes crossed per row at 1x, 4x, 16x: " << t[0] / 2 << ", " << t[1] / 2 << ", "
         << t[2] / 2 << "; ink " << ink[0] << ", " << ink[1] << ", " << ink[2];
    bool same = true;
    for (int col = 1; col < 3; ++col)
    {
      same &= t[col] <= 1.6 * t[0] && t[col] >= t[0] / 1.6 && std::abs(ink[col] - ink[0]) < 0.1;
    }
    ok &= Check(same && t[0] > 4.0, what.str());
  }

  // without scale coherence the strokes grow with the zoom
  styles[0]->SetScaleCoherence(false);
  window->Render();
  auto plain = vtkHatchingTest::Capture(window);
  const int y0 = view + (view - n) / 2;
  const double t1 = Transitions(plain, (view - n) / 2, y0, n);
  const double t16 = Transitions(plain, 2 * view + (view - n) / 2, y0, n);
  ok &= Check(t16 < t1 / 4.0,
    "line screen without scale coherence: strokes per row " + vtkHatchingTest::Num(t1 / 2) +
      " at 1x, " + vtkHatchingTest::Num(t16 / 2) + " at 16x");
  return ok ? 0 : 1;
}
