// SPDX-License-Identifier: BSD-3-Clause
// Strokes follow the surface when it rotates in its own plane: the ink pattern turns
// with it, for every built-in style on the mesh's texture coordinates (with scale
// coherence), while a screen-space pattern does not turn.
//
// A unit quad, unlit at I = 0.5, fills a 256x256 window, turned by 35 degrees about its
// normal. Checked for each style:
// - the picture of the turned quad against the first picture turned by 35 degrees
//   (bilinear, 3x3 box filtered, central disk of radius 100 pixels): mean ink
//   difference below 0.05 and under a third of that against the first picture as it is;
//   for the screen-space pattern the other way round;
// - the dominant stroke direction, from the structure tensor of the luminance (sum of
//   the outer products of its Scharr gradient over the central 128x128 pixels), turns
//   by 35 degrees (within 3; screen space: by 0, within 3), for the patterns that have
//   one: the line and cross-hatch screens (coherence above 0.5 in both pictures); the
//   dot screen and the default stroke map's crossing layers have none (their angle and
//   coherence are printed);
// - a quarter turn gives the first picture turned by 90 degrees, pixel for pixel (mean
//   ink difference below 0.03; a pattern fixed to the screen differs by more than 0.1).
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
#include <sstream>

using vtkHatchingTest::Check;
using vtkHatchingTest::LineDifference;
using vtkHatchingTest::Orientation;

namespace
{
double InkAt(vtkUnsignedCharArray* rgb, int width, int x, int y)
{
  const unsigned char* p = rgb->GetPointer((y * width + x) * rgb->GetNumberOfComponents());
  return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

/// Ink of `image` at (x, y), bilinear.
double InkBilinear(vtkUnsignedCharArray* rgb, int w, int h, double x, double y)
{
  const int x0 = std::max(0, std::min(w - 2, static_cast<int>(std::floor(x))));
  const int y0 = std::max(0, std::min(h - 2, static_cast<int>(std::floor(y))));
  const double ax = std::max(0.0, std::min(1.0, x - x0));
  const double ay = std::max(0.0, std::min(1.0, y - y0));
  return (1 - ay) * ((1 - ax) * InkAt(rgb, w, x0, y0) + ax * InkAt(rgb, w, x0 + 1, y0)) +
    ay * ((1 - ax) * InkAt(rgb, w, x0, y0 + 1) + ax * InkAt(rgb, w, x0 + 1, y0 + 1));
}

/// Mean ink difference, inside the central disk of radius 100 pixels, between `b` and
/// `a` turned by `degrees` counter-clockwise about the window's centre; both box
/// filtered over 3x3 pixels first, so edges half a pixel apart (resampling) count
/// little and strokes in other places count fully.
double TurnedDifference(vtkImageData* a, vtkImageData* b, double degrees)
{
  int d[3];
  a->GetDimensions(d);
  auto* ra = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* rb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  const double t = degrees * M_PI / 180.0;
  const double c = 0.5 * d[0];
  double sum = 0.0;
  long count = 0;
  for (int y = 0; y < d[1]; ++y)
  {
    for (int x = 0; x < d[0]; ++x)
    {
      const double px = x + 0.5 - c;
      const double py = y + 0.5 - c;
      if (px * px + py * py > 100.0 * 100.0)
      {
        continue;
      }
      double inkA = 0.0;
      double inkB = 0.0;
      for (int j = -1; j <= 1; ++j)
      {
        for (int i = -1; i <= 1; ++i)
        {
          // the point of `a` that the turn brings to (x + i, y + j)
          const double qx = px + i;
          const double qy = py + j;
          const double sx = std::cos(t) * qx + std::sin(t) * qy + c - 0.5;
          const double sy = -std::sin(t) * qx + std::cos(t) * qy + c - 0.5;
          inkA += InkBilinear(ra, d[0], d[1], sx, sy) / 9.0;
          inkB += InkAt(rb, d[0], x + i, y + j) / 9.0;
        }
      }
      sum += std::abs(inkA - inkB);
      ++count;
    }
  }
  return sum / count;
}

/// Mean ink difference of `b` against `a` turned by 90 degrees counter-clockwise.
double QuarterTurnDifference(vtkImageData* a, vtkImageData* b)
{
  int d[3];
  a->GetDimensions(d);
  auto* ra = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* rb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  double sum = 0.0;
  for (int y = 0; y < d[1]; ++y)
  {
    for (int x = 0; x < d[0]; ++x)
    {
      // a point (x, y) about the centre turned by +90 degrees lands on (w-1-y, x)
      sum += std::abs(InkAt(ra, d[0], x, y) - InkAt(rb, d[0], d[0] - 1 - y, x));
    }
  }
  return sum / (static_cast<double>(d[0]) * d[1]);
}

struct Style
{
  const char* Name;
  int Mode;
  int Screen;
  bool Oriented; // one dominant stroke direction (dots and the crossing map have none)
};
}

int TestCoherenceRotation(int, char*[])
{
  const int size = 256;
  vtkNew<vtkPlaneSource> plane;
  plane->SetCenter(0.0, 0.0, 0.0);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), size, size);
  scene.Actor->GetProperty()->LightingOff();
  scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.3); // the turned quad still fills it
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetScaleCoherence(true);
  style->SetAngle(20.0);

  const Style styles[] = {
    { "line screen", vtkHatchingStyle::Halftone, vtkHatchingStyle::LineScreen, true },
    { "dot screen", vtkHatchingStyle::Halftone, vtkHatchingStyle::DotScreen, false },
    { "cross-hatch screen", vtkHatchingStyle::Halftone, vtkHatchingStyle::CrossHatchScreen, true },
    { "stroke map", vtkHatchingStyle::StrokeMap, 0, false },
  };
  bool ok = true;
  for (int coordinates : { vtkHatchingStyle::TextureCoordinates, vtkHatchingStyle::ScreenSpace })
  {
    const bool attached = coordinates == vtkHatchingStyle::TextureCoordinates;
    style->SetCoordinateMode(coordinates);
    for (const Style& s : styles)
    {
      style->SetMode(s.Mode);
      style->SetScreen(s.Screen);
      const std::string name =
        std::string(s.Name) + (attached ? ", texture coordinates" : ", screen space");
      scene.Actor->SetOrientation(0.0, 0.0, 0.0);
      scene.Window->Render();
      auto straight = vtkHatchingTest::Capture(scene.Window);
      scene.Actor->SetOrientation(0.0, 0.0, 35.0);
      scene.Window->Render();
      auto turned = vtkHatchingTest::Capture(scene.Window);
      const double withTurn = TurnedDifference(straight, turned, 35.0);
      const double without = TurnedDifference(straight, turned, 0.0);
      std::ostringstream turn;
      turn << name << ": the quad turned by 35 degrees; its picture against the first one "
           << "turned by 35 degrees differs by " << withTurn << ", against the first one "
           << "as it is by " << without;
      ok &= Check(attached ? withTurn < 0.05 && without > 3.0 * withTurn
                           : without < 0.05 && withTurn > 3.0 * without,
        turn.str());
      double angleStraight = 0.0, coherenceStraight = 0.0, angleTurned = 0.0, coherenceTurned = 0.0;
      Orientation(straight, 64, 192, 64, 192, angleStraight, coherenceStraight);
      Orientation(turned, 64, 192, 64, 192, angleTurned, coherenceTurned);
      const double expected = attached ? 35.0 : 0.0;
      const double angleError = LineDifference(angleTurned - angleStraight, expected);
      std::ostringstream direction;
      direction << name << ": stroke direction " << angleStraight << " deg (coherence "
                << coherenceStraight << "), turned " << angleTurned << " deg (coherence "
                << coherenceTurned << "): turned by " << angleTurned - angleStraight
                << " deg, expected " << expected << " +- 3";
      if (s.Oriented)
      {
        ok &= Check(angleError < 3.0 && coherenceStraight > 0.5 && coherenceTurned > 0.5,
          direction.str() + ", coherence > 0.5");
      }
      else
      {
        std::cout << direction.str() << " (no dominant direction: not checked)" << std::endl;
      }
      scene.Actor->SetOrientation(0.0, 0.0, 90.0);
      scene.Window->Render();
      const double q = QuarterTurnDifference(straight, vtkHatchingTest::Capture(scene.Window));
      std::ostringstream what;
      what << name << ": a quarter turn of the quad gives the picture turned by 90 degrees "
           << (attached ? "" : "only for a pattern on the surface ") << "(mean ink difference " << q
           << ")";
      ok &= Check(attached ? q < 0.03 : q > 0.1, what.str());
    }
  }
  scene.Actor->SetOrientation(0.0, 0.0, 0.0);
  return ok ? 0 : 1;
}
