// SPDX-License-Identifier: BSD-3-Clause
// Scale coherence: zooming in 16x onto a flat patch keeps the strokes' width and
// spacing on screen and the tone, while the strokes stay on the surface.
//
// A unit quad with its own texture coordinates (the pattern is attached to it), unlit at
// intensity I, fills a 256x256 window; the camera zooms in from a parallel scale of 0.4
// to 0.025 (16x) in 33 steps of 2^(1/8), so every octave is crossed at 8 blend values.
// For each style, at every step:
// - the mean ink stays within 0.03 of its mean over the sequence (and that mean within
//   0.05 of 1 - I);
// - the share of grey pixels (ink amount between 0.1 and 0.9, neither ink nor paper)
//   stays below 0.30 for the halftone line screen, 0.35 for the dot and cross-hatch
//   screens and 0.40 for the stroke map: what is grey are the strokes' antialiased
//   edges, one pixel wide (a stroke 8 pixels apart crosses a row about every 7 pixels,
//   with two edges), and the strokes fading in; a pattern blurred into grey, as
//   without octaves when zooming out, would make most pixels grey;
// - the number of ink/paper transitions along the rows (twice the number of strokes
//   crossed) stays within a factor 1.6 of the first frame's, where a pattern that
//   scales with the surface (ScaleCoherence off, checked too) loses 16x of them.
// Attachment: moving the quad by 8 pixels moves the ink by 8 pixels (the two pictures
// agree where they overlap), at the 1x and at an in-between zoom.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <vector>

using vtkHatchingTest::Check;

namespace
{
double InkOf(const unsigned char* p)
{
  return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

/// Ink/paper transitions per row (ink amount crossing 0.5), averaged over rows, and
/// the same along columns; the larger of both (strokes may run either way).
double Transitions(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int n = rgb->GetNumberOfComponents();
  auto at = [&](int x, int y) { return InkOf(rgb->GetPointer((y * d[0] + x) * n)) > 0.5; };
  long rows = 0;
  long columns = 0;
  for (int y = 0; y < d[1]; ++y)
  {
    for (int x = 1; x < d[0]; ++x)
    {
      rows += at(x, y) != at(x - 1, y) ? 1 : 0;
      columns += at(y, x) != at(y, x - 1) ? 1 : 0;
    }
  }
  return std::max(rows, columns) / static_cast<double>(d[1]);
}

/// Mean |ink difference| between `a` and `b` shifted by dx pixels, where both overlap.
double ShiftedDifference(vtkImageData* a, vtkImageData* b, int dx)
{
  int d[3];
  a->GetDimensions(d);
  auto* ra = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* rb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  const int n = ra->GetNumberOfComponents();
  double sum = 0.0;
  long count = 0;
  for (int y = 0; y < d[1]; ++y)
  {
    for (int x = 0; x + dx < d[0]; ++x)
    {
      sum += std::abs(
        InkOf(ra->GetPointer((y * d[0] + x) * n)) - InkOf(rb->GetPointer((y * d[0] + x + dx) * n)));
      ++count;
    }
  }
  return count ? sum / count : 1.0;
}

struct Style
{
  const char* Name;
  int Mode;
  int Screen;
  double GreyBound;
};
}

int TestCoherenceZoom(int argc, char* argv[])
{
  const int size = 256;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-2.0, -2.0, 0.0); // larger than any view, coordinates 0..1 over it
  plane->SetPoint1(2.0, -2.0, 0.0);
  plane->SetPoint2(-2.0, 2.0, 0.0);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), size, size);
  scene.Actor->GetProperty()->LightingOff();
  const double I = 0.6;
  scene.Actor->GetProperty()->SetColor(I, I, I);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetAngle(30.0);

  const Style styles[] = {
    { "line screen", vtkHatchingStyle::Halftone, vtkHatchingStyle::LineScreen, 0.30 },
    { "dot screen", vtkHatchingStyle::Halftone, vtkHatchingStyle::DotScreen, 0.35 },
    { "cross-hatch screen", vtkHatchingStyle::Halftone, vtkHatchingStyle::CrossHatchScreen, 0.35 },
    { "stroke map", vtkHatchingStyle::StrokeMap, 0, 0.40 },
  };
  const int steps = 33; // 16x in steps of 2^(1/8)
  const double scale0 = 0.4 * 4.0 / 4.0;

  bool ok = true;
  for (const Style& s : styles)
  {
    style->SetMode(s.Mode);
    style->SetScreen(s.Screen);
    style->SetScaleCoherence(true);
    std::vector<double> ink;
    std::vector<double> grey;
    std::vector<double> transitions;
    for (int i = 0; i < steps; ++i)
    {
      vtkHatchingTest::LookAtQuad(scene.Renderer, scale0 * std::pow(2.0, -i / 8.0));
      scene.Window->Render();
      auto image = vtkHatchingTest::Capture(scene.Window);
      ink.push_back(vtkHatchingTest::MeanInk(image));
      grey.push_back(vtkHatchingTest::GreyShare(image));
      transitions.push_back(Transitions(image));
      if (i == 0 || i == 16 || i == 32)
      {
        vtkHatchingTest::Save(image, argc, argv,
          "TestCoherenceZoom-" + std::string(s.Mode ? "strokemap" : "halftone") +
            std::to_string(s.Screen) + "-" + std::to_string(1 << (i / 8)) + "x");
      }
    }
    double mean = 0.0;
    for (double v : ink)
    {
      mean += v / ink.size();
    }
    double spread = 0.0;
    for (double v : ink)
    {
      spread = std::max(spread, std::abs(v - mean));
    }
    const double maxGrey = *std::max_element(grey.begin(), grey.end());
    const double minGrey = *std::min_element(grey.begin(), grey.end());
    double ratioLow = 1e9;
    double ratioHigh = 0.0;
    for (double t : transitions)
    {
      ratioLow = std::min(ratioLow, t / transitions[0]);
      ratioHigh = std::max(ratioHigh, t / transitions[0]);
    }
    std::ostringstream a;
    a << s.Name << ": 16x zoom, ink " << mean << " (1 - I = " << 1.0 - I << "), max |ink - mean| "
      << spread << " <= 0.03";
    ok &= Check(spread <= 0.03 && std::abs(mean - (1.0 - I)) <= 0.05, a.str());
    std::ostringstream b;
    b << s.Name << ": grey pixel share " << minGrey << " to " << maxGrey << " <= " << s.GreyBound;
    ok &= Check(maxGrey <= s.GreyBound, b.str());
    std::ostringstream c;
    c << s.Name << ": strokes crossed per row " << transitions[0] / 2 << " at 1x, "
      << transitions[steps - 1] / 2 << " at 16x; ratio to 1x in [" << ratioLow << ", " << ratioHigh
      << "] within [1/1.6, 1.6]";
    ok &= Check(ratioLow >= 1.0 / 1.6 && ratioHigh <= 1.6, c.str());

    // the strokes are on the surface: an 8-pixel move of the quad moves them 8 pixels
    // (even, so the GPU's 2x2 pixel quads, whose differences antialias the edges, pair
    // the same pixels)
    for (int i : { 0, 13 })
    {
      const double scale = scale0 * std::pow(2.0, -i / 8.0);
      vtkHatchingTest::LookAtQuad(scene.Renderer, scale);
      scene.Actor->SetPosition(0.0, 0.0, 0.0);
      scene.Window->Render();
      auto before = vtkHatchingTest::Capture(scene.Window);
      scene.Actor->SetPosition(8.0 * 2.0 * scale / size, 0.0, 0.0);
      scene.Window->Render();
      auto after = vtkHatchingTest::Capture(scene.Window);
      scene.Actor->SetPosition(0.0, 0.0, 0.0);
      const double moved = ShiftedDifference(before, after, 8);
      const double still = ShiftedDifference(before, after, 0);
      std::ostringstream m;
      m << s.Name << ", zoom " << std::pow(2.0, i / 8.0) << "x: moved 8 px, the picture moved 8 px "
        << "along (difference " << moved << " <= 0.02, unshifted " << still << ")";
      ok &= Check(moved <= 0.02 && still > 5.0 * moved + 0.02, m.str());
    }
  }

  // without scale coherence the pattern grows with the surface: the test can fail
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetScaleCoherence(false);
  vtkHatchingTest::LookAtQuad(scene.Renderer, scale0);
  scene.Window->Render();
  const double t1 = Transitions(vtkHatchingTest::Capture(scene.Window));
  vtkHatchingTest::LookAtQuad(scene.Renderer, scale0 / 16.0);
  scene.Window->Render();
  const double t16 = Transitions(vtkHatchingTest::Capture(scene.Window));
  std::ostringstream off;
  off << "ScaleCoherence off: strokes crossed per row " << t1 / 2 << " at 1x, " << t16 / 2
      << " at 16x (they grow with the zoom)";
  ok &= Check(t16 < t1 / 4.0, off.str());
  return ok ? 0 : 1;
}
