// SPDX-License-Identifier: BSD-3-Clause
// Unit test of the CPU mirror (vtkHatchingMath.h) of the shader's tone functions:
// threshold shapes, the seed formula's mid-tone bias, screen histograms, layer levels
// and stroke-map composition.
#include "vtkHatchingMath.h"
#include "vtkHatchingTestUtilities.h"

#include <cmath>
#include <sstream>

using vtkHatchingTest::Check;

namespace
{
// mean ink of a hard-ish threshold over one screen tile, supersampled
double TileInk(
  const std::vector<float>& tile, int size, float I, vtkHatching::ThresholdKind kind, float c)
{
  double ink = 0.0;
  const int n = 256;
  for (int y = 0; y < n; ++y)
  {
    for (int x = 0; x < n; ++x)
    {
      const float t = vtkHatching::SampleRepeat(
        tile.data(), size, size, glm::vec2((x + 0.5f) / n, (y + 0.5f) / n));
      const float paper = kind == vtkHatching::ThresholdKind::Seed
        ? vtkHatching::ThresholdSeed(t, I, c)
        : vtkHatching::Threshold(t, I, c);
      ink += 1.0 - paper;
    }
  }
  return ink / (n * n);
}
}

int TestHatchingMath(int, char*[])
{
  bool ok = true;
  using namespace vtkHatching;

  // threshold shapes
  ok &= Check(Threshold(0.5f, 0.5f, 4.0f) == 0.5f, "calibrated threshold is 0.5 at T + I = 1");
  ok &= Check(Threshold(0.0f, 0.0f, 4.0f) == 0.0f && Threshold(1.0f, 1.0f, 4.0f) == 1.0f,
    "calibrated threshold clamps to ink and paper");
  ok &= Check(ThresholdSeed(0.5f, 0.5f, 4.0f) == 1.0f, "seed threshold is paper at T + I = 1");
  ok &= Check(std::abs(ThresholdSeed(0.4f, 0.5f, 4.0f) - 0.6f) < 1e-6f,
    "seed threshold: 1 - c (1 - (T + I))");
  ok &= Check(ThresholdAntialiased(0.6f, 0.5f, 0.2f) > 1.0f - 1e-6f &&
      ThresholdAntialiased(0.4f, 0.5f, 0.2f) < 1e-6f,
    "antialiased threshold: one-pixel ramp");
  ok &= Check(Threshold(0.0f, 1.0f, 4.0f) == 1.0f && ThresholdAntialiased(0.0f, 1.0f, 0.3f) == 1.0f,
    "white is paper: I = 1 inks not even T = 0");
  ok &= Check(Threshold(1.0f, 0.0f, 4.0f) < 1e-6f && ThresholdAntialiased(1.0f, 0.0f, 0.3f) < 1e-6f,
    "black is ink: I = 0 inks even T = 1");
  ok &= Check(std::abs(ThresholdAntialiased(0.9f, 0.3f, 2.0f) - 0.3f) < 1e-6f,
    "antialiased threshold fades to the flat tone when a pixel spans the screen");

  // built-in screens reproduce tone: mean ink = 1 - I (calibrated), the seed's literal
  // form is 1/(2c) too light in mid tones
  const char* names[] = { "line", "dot", "cross-hatch" };
  for (int s = 0; s < 3; ++s)
  {
    const int size = 64;
    const std::vector<float> tile = MakeScreen(static_cast<Screen>(s), size);
    double maxError = 0.0;
    double lastInk = 2.0;
    bool monotonic = true;
    for (int i = 0; i <= 10; ++i)
    {
      const float I = i / 10.0f;
      const double ink = TileInk(tile, size, I, ThresholdKind::Calibrated, 4.0f);
      // near black and white the ramp is clamped on one side: 1/(8c) at most
      const double expected = 1.0 - I;
      maxError = std::max(maxError, std::abs(ink - expected) * ((i == 0 || i == 10) ? 0.0 : 1.0));
      monotonic &= ink <= lastInk + 1e-9;
      lastInk = ink;
    }
    std::ostringstream what;
    what << names[s] << " screen: mean ink within 0.02 of 1 - I for I in 0.1..0.9 (max error "
         << maxError << ") and monotonic";
    ok &= Check(maxError < 0.02 && monotonic, what.str());

    const double seedInk = TileInk(tile, size, 0.5f, ThresholdKind::Seed, 4.0f);
    std::ostringstream seed;
    seed << names[s] << " screen: the literal seed formula draws I = 0.5 with " << seedInk
         << " ink, 1/(2c) = 0.125 too light";
    ok &= Check(std::abs(seedInk - (0.5 - 0.125)) < 0.02, seed.str());

    // tileable: the screen continues across the tile edge
    float jump = 0.0f;
    for (int k = 0; k < size; ++k)
    {
      jump = std::max(jump, std::abs(tile[k] - tile[(size - 1) * size + k]));
      jump = std::max(jump, std::abs(tile[k * size] - tile[k * size + size - 1]));
    }
    std::ostringstream tiling;
    tiling << names[s] << " screen tiles (largest step across an edge " << jump << ")";
    ok &= Check(jump < 0.2f, tiling.str());
  }

  // the shader computes the line screen instead of sampling it: the same values
  {
    const std::vector<float> tile = MakeScreen(Screen::Line, 64);
    float worst = 0.0f;
    for (int i = 0; i < 1000; ++i)
    {
      const glm::vec2 st(0.37f * i / 1000.0f + 3.1f, 2.9f * i / 1000.0f - 1.7f);
      const float sampled = SampleRepeat(tile.data(), 64, 64, st);
      const float computed = TriangleWave(st.y - 0.5f / 64.0f);
      worst = std::max(worst, std::abs(sampled - computed));
    }
    std::ostringstream what;
    what << "computed line screen equals the sampled tile (worst difference " << worst << ")";
    ok &= Check(worst < 1e-4f, what.str());
  }

  // layer levels: midway between the coverage before and after each layer
  const std::vector<float> levels = LayerLevels({ 0.2f, 0.5f, 0.7f });
  ok &= Check(std::abs(levels[0] - 0.1f) < 1e-6f && std::abs(levels[1] - 0.35f) < 1e-6f &&
      std::abs(levels[2] - 0.6f) < 1e-6f,
    "layer levels are midway between cumulative coverages");
  const std::vector<float> flat = LayerLevels({ 0.3f, 0.3f });
  ok &= Check(flat[1] > flat[0], "levels stay strictly increasing");

  // composition: paper where no layer, the first layer's level where several overlap
  const std::vector<std::vector<float>> layers = { { 1, 0, 1, 0 }, { 0, 1, 1, 0 } };
  const std::vector<float> map = CompositeLayers(layers, { 0.1f, 0.4f });
  ok &= Check(map[0] == 0.1f && map[1] == 0.4f && map[2] == 0.1f && map[3] == 1.0f,
    "composition paints from the last layer to the first");

  // with the threshold, darker intensities show more layers
  auto shown = [&](float I)
  {
    int n = 0;
    for (float level : { 0.1f, 0.4f })
    {
      n += Threshold(level, I, 4.0f) < 0.5f ? 1 : 0;
    }
    return n;
  };
  ok &= Check(shown(0.95f) == 0 && shown(0.7f) == 1 && shown(0.3f) == 2,
    "the threshold shows more layers as I falls");

  return ok ? 0 : 1;
}
