// SPDX-License-Identifier: BSD-3-Clause
// Antialiasing with scale coherence: no moire, no shimmer and the right tone at a
// distance and at grazing angles.
//
// A large quad with its own texture coordinates (the pattern is on the surface), unlit
// at I = 0.6, fills a 256x256 window:
// - Distance: the camera zooms out 16x (parallel scale x 2^(i/4), 17 steps). At every
//   step the mean ink stays within 0.03 of its mean (and within 0.05 of 1 - I), grey
//   pixels (ink amount between 0.1 and 0.9) stay below 0.40, and moire (large-scale
//   beating of the pattern against the pixels) is absent: the mean ink of the 64
//   blocks of 32x32 pixels varies by less than 0.03 (standard deviation). The same
//   zoom without octaves (a screen with a 2-pixel period at the start) turns the
//   sub-pixel screen grey (over half the pixels) or beats against the pixels.
// - Grazing: the quad tilted by 0, 60, 75 and 82 degrees away from the view: the same
//   bounds on tone and grey, block variation below 0.04 (the octave follows the most
//   compressed direction, so at 82 degrees the pattern is stretched about 7x along the
//   other one: fewer, longer strokes per block).
// - Shimmer: moving the camera by quarter pixels (8 frames, tilted 75 degrees) changes
//   the mean ink by less than 0.01.
// - A wanted tile under four pixels (2.5, line screen, four zoom steps over an octave):
//   the screen fades towards its flat tone where its drawn period nears the tile (over
//   90% of the pixels grey at one step) with its mean ink within 0.05 of 1 - I.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

using vtkHatchingTest::Check;

namespace
{
/// Standard deviation of the mean ink of 32x32-pixel blocks.
double BlockDeviation(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  std::vector<double> blocks;
  for (int y = 0; y + 32 <= d[1]; y += 32)
  {
    for (int x = 0; x + 32 <= d[0]; x += 32)
    {
      blocks.push_back(vtkHatchingTest::MeanInk(image, x, x + 32, y, y + 32));
    }
  }
  double mean = 0.0;
  for (double b : blocks)
  {
    mean += b / blocks.size();
  }
  double var = 0.0;
  for (double b : blocks)
  {
    var += (b - mean) * (b - mean) / blocks.size();
  }
  return std::sqrt(var);
}

/// Keep the parallel view, looking at (x, y, 0) from far enough for a tilted quad.
void Frame(vtkRenderer* renderer, double x, double y)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(x, y, 500.0);
  camera->SetFocalPoint(x, y, 0.0);
  renderer->ResetCameraClippingRange();
}

struct Style
{
  const char* Name;
  int Mode;
  int Screen;
};

struct Series
{
  std::vector<double> Ink;
  std::vector<double> Grey;
  std::vector<double> Blocks;
  void Add(vtkImageData* image)
  {
    this->Ink.push_back(vtkHatchingTest::MeanInk(image));
    this->Grey.push_back(vtkHatchingTest::GreyShare(image));
    this->Blocks.push_back(BlockDeviation(image));
  }
  bool Check(const std::string& name, double I, double blockBound) const
  {
    double mean = 0.0;
    for (double v : this->Ink)
    {
      mean += v / this->Ink.size();
    }
    double spread = 0.0;
    for (double v : this->Ink)
    {
      spread = std::max(spread, std::abs(v - mean));
    }
    const double grey = *std::max_element(this->Grey.begin(), this->Grey.end());
    const double blocks = *std::max_element(this->Blocks.begin(), this->Blocks.end());
    std::ostringstream what;
    what << name << ": ink " << mean << " (1 - I = " << 1.0 - I << "), max |ink - mean| " << spread
         << " <= 0.03; grey share at most " << grey << " <= 0.40; block deviation "
         << "at most " << blocks << " < " << blockBound;
    return vtkHatchingTest::Check(
      spread <= 0.03 && std::abs(mean - (1.0 - I)) <= 0.05 && grey <= 0.40 && blocks < blockBound,
      what.str());
  }
};
}

int TestCoherenceAntialiasing(int argc, char* argv[])
{
  const int size = 256;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-128.0, -128.0, 0.0); // coordinates 0..1 over 256 x 256
  plane->SetPoint1(128.0, -128.0, 0.0);
  plane->SetPoint2(-128.0, 128.0, 0.0);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), size, size);
  scene.Actor->GetProperty()->LightingOff();
  const double I = 0.6;
  scene.Actor->GetProperty()->SetColor(I, I, I);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetScaleCoherence(true);
  style->SetAngle(30.0);
  const Style styles[] = {
    { "line screen", vtkHatchingStyle::Halftone, vtkHatchingStyle::LineScreen },
    { "dot screen", vtkHatchingStyle::Halftone, vtkHatchingStyle::DotScreen },
    { "cross-hatch screen", vtkHatchingStyle::Halftone, vtkHatchingStyle::CrossHatchScreen },
    { "stroke map", vtkHatchingStyle::StrokeMap, 0 },
  };
  const double near = 4.0;
  bool ok = true;
  for (const Style& s : styles)
  {
    style->SetMode(s.Mode);
    style->SetScreen(s.Screen);
    scene.Actor->SetOrientation(0.0, 0.0, 0.0);
    Series distance;
    for (int i = 0; i <= 16; ++i)
    {
      vtkHatchingTest::LookAtQuad(scene.Renderer, near * std::pow(2.0, i / 4.0));
      scene.Window->Render();
      distance.Add(vtkHatchingTest::Capture(scene.Window));
    }
    ok &= distance.Check(std::string(s.Name) + ", 16x away", I, 0.03);

    Series grazing;
    vtkHatchingTest::LookAtQuad(scene.Renderer, near);
    for (double tilt : { 0.0, 60.0, 75.0, 82.0 })
    {
      scene.Actor->SetOrientation(tilt, 0.0, 0.0);
      Frame(scene.Renderer, 0.0, 0.0);
      scene.Window->Render();
      auto image = vtkHatchingTest::Capture(scene.Window);
      grazing.Add(image);
      if (tilt == 82.0)
      {
        vtkHatchingTest::Save(
          image, argc, argv, "TestCoherenceAntialiasing-" + std::to_string(s.Mode * 3 + s.Screen));
      }
    }
    ok &= grazing.Check(std::string(s.Name) + ", tilted 0..82 degrees", I, 0.04);

    // shimmer: quarter-pixel camera moves at 75 degrees
    scene.Actor->SetOrientation(75.0, 0.0, 0.0);
    const double pixel = 2.0 * near / size;
    double low = 1.0;
    double high = 0.0;
    for (int frame = 0; frame < 8; ++frame)
    {
      const double dx = 0.25 * frame * pixel;
      Frame(scene.Renderer, dx, 0.3 * dx);
      scene.Window->Render();
      const double ink = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
      low = std::min(low, ink);
      high = std::max(high, ink);
    }
    std::ostringstream shimmer;
    shimmer << s.Name << ": quarter-pixel moves at 75 degrees change the mean ink by " << high - low
            << " < 0.01";
    ok &= Check(high - low < 0.01, shimmer.str());
    scene.Actor->SetOrientation(0.0, 0.0, 0.0);
  }

  // with octaves and a wanted tile under four pixels (2.5), the line screen fades
  // towards its flat tone where its drawn period nears the tile (the mapper compiles that
  // fade in only for tiles under four pixels)
  style->SetModeToHalftone();
  style->SetScreenToLine();
  double tileUnits[2];
  style->GetPatternTileUnits(tileUnits);
  style->SetStrokeScale(2.5 / tileUnits[0]);
  scene.Actor->SetOrientation(0.0, 0.0, 0.0);
  double fineGrey = 0.0;
  double fineTone = 0.0;
  for (int i = 0; i < 4; ++i) // an octave of zoom: every blend f
  {
    vtkHatchingTest::LookAtQuad(scene.Renderer, near * std::pow(2.0, i / 4.0));
    scene.Window->Render();
    auto fine = vtkHatchingTest::Capture(scene.Window);
    fineGrey = std::max(fineGrey, vtkHatchingTest::GreyShare(fine));
    fineTone = std::max(fineTone, std::abs(vtkHatchingTest::MeanInk(fine) - (1.0 - I)));
  }
  ok &= Check(fineGrey > 0.9 && fineTone <= 0.05,
    "a wanted tile of 2.5 pixels: the line screen fades to its flat tone (grey share at most " +
      vtkHatchingTest::Num(fineGrey) +
      " > 0.9 at one of 4 zoom steps), ink within 0.05 of 1 - I (" +
      vtkHatchingTest::Num(fineTone) + ")");
  style->SetStrokeScale(1.0);

  // without octaves, the screen at 16x the distance is finer than a pixel: grey
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetScaleCoherence(false);
  style->SetStrokeScale(1.0 / 64.0); // a period of 2 pixels at the start
  scene.Actor->SetOrientation(0.0, 0.0, 0.0);
  vtkHatchingTest::LookAtQuad(scene.Renderer, near * 16.0);
  scene.Window->Render();
  auto far = vtkHatchingTest::Capture(scene.Window);
  const double grey = vtkHatchingTest::GreyShare(far);
  const double blocks = BlockDeviation(far);
  ok &= Check(grey > 0.5 || blocks > 0.03,
    "ScaleCoherence off, 16x away: the line screen turns grey or beats against the pixels "
    "(grey share " +
      vtkHatchingTest::Num(grey) + ", block deviation " + vtkHatchingTest::Num(blocks) + ")");
  return ok ? 0 : 1;
}
