// SPDX-License-Identifier: BSD-3-Clause
// A tonal art map's levels chosen by the zoom (vtkHatchingStyle::SetTonalArtMap):
// zooming in 16x onto a flat patch keeps the tone and the strokes' width in pixels,
// because the mapper draws coarser levels when the patch is small on screen and finer
// ones (more strokes per tile, the same width in texels) when it is large.
//
// A map of 5 levels (32 to 512 texels, hatching) on a quad with its own texture
// coordinates, unlit at I = 0.75, in a 256x256 window; StrokeScale puts one tile at 32
// pixels in the widest view (the coarsest level at one texel per pixel) and at 512
// pixels after a 16x zoom (the finest level), in 33 steps of 2^(1/8). At every step:
// - the mean ink stays within 0.03 of its mean over the sequence, which is within 0.05
//   of 1 - I;
// - the strokes' width in pixels (ink pixels per run of ink along rows and columns)
//   stays within a factor 1.5 of its mean over the sequence.
// The same measure must catch a map drawn at one level: the coarsest level as a plain
// stroke map (a level choice stuck at the start) gets strokes 16x wider over the same
// zoom, and the test checks that it sees at least 4x. The mean ink read back at four
// zooms (each between another pair of levels, blended half and half) is within 0.02 of
// what the CPU twin (vtkHatching::PredictMeanInkTonalArtMap: level choice, blend, tone
// table, ramp) predicts.
#include "vtkHatchingMath.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkTonalArtMapSource.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <sstream>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
/// Mean length in pixels of the runs of ink (ink amount above 0.5) along rows and columns.
double StrokeWidth(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int n = rgb->GetNumberOfComponents();
  auto ink = [&](int x, int y)
  {
    const unsigned char* p = rgb->GetPointer((y * d[0] + x) * n);
    return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0 > 0.5;
  };
  long inked = 0;
  long runs = 0;
  for (int a = 0; a < d[1]; ++a)
  {
    for (int b = 0; b < d[0]; ++b)
    {
      const bool row = ink(b, a);
      const bool column = ink(a, b);
      inked += (row ? 1 : 0) + (column ? 1 : 0);
      runs += (row && (b == 0 || !ink(b - 1, a)) ? 1 : 0) +
        (column && (b == 0 || !ink(a, b - 1)) ? 1 : 0);
    }
  }
  return runs ? static_cast<double>(inked) / runs : 0.0;
}
}

int TestCoherenceTonalArtMapZoom(int argc, char* argv[])
{
  const int size = 256;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-2.0, -2.0, 0.0); // larger than any view, coordinates 0..1 over it
  plane->SetPoint1(2.0, -2.0, 0.0);
  plane->SetPoint2(-2.0, 2.0, 0.0);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), size, size);
  scene.Actor->GetProperty()->LightingOff();
  const double I = 0.75;
  scene.Actor->GetProperty()->SetColor(I, I, I);

  vtkNew<vtkTonalArtMapSource> tam;
  tam->SetSize(512);
  tam->SetNumberOfLevels(5);
  tam->Update();
  const int levels = tam->GetNumberOfOutputLevels();

  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetTonalArtMap(tam);
  style->SetAngle(10.0); // texels off the pixel grid, as on any surface
  // one tile is 512 * StrokeScale units of 1/256 of the coordinates; the window shows
  // parallelScale / 2 of them: 2 * 512 * 0.05 / 1.6 = 32 pixels per tile at the start
  style->SetStrokeScale(0.05);
  const double scale0 = 1.6;
  const int steps = 33; // 16x in steps of 2^(1/8)

  bool ok = Check(levels == 5 && style->GetTonalArtMap() == tam.GetPointer(),
    "a 512-texel map with 5 levels (32 to 512 texels) is the style's tonal art map");

  auto sequence = [&](std::vector<double>& ink, std::vector<double>& width, const char* name)
  {
    for (int i = 0; i < steps; ++i)
    {
      vtkHatchingTest::LookAtQuad(scene.Renderer, scale0 * std::exp2(-i / 8.0));
      scene.Window->Render();
      auto image = vtkHatchingTest::Capture(scene.Window);
      ink.push_back(vtkHatchingTest::MeanInk(image));
      width.push_back(StrokeWidth(image));
      if (i % 16 == 0)
      {
        vtkHatchingTest::Save(image, argc, argv,
          std::string("TestCoherenceTonalArtMapZoom-") + name + "-" + std::to_string(1 << (i / 8)) +
            "x");
      }
    }
  };

  std::vector<double> ink;
  std::vector<double> width;
  // counted from the sequence's first view: going to its parallel camera rebuilds the
  // shader once, as for stock VTK (vtkOpenGLPolyDataMapper's change value holds the
  // camera's ParallelProjection)
  vtkHatchingTest::LookAtQuad(scene.Renderer, scale0);
  scene.Window->Render();
  const int builds = scene.Mapper->GetShaderBuildCount();
  const int uploads = scene.Mapper->GetPatternUploadCount();
  sequence(ink, width, "levels");
  // the level is chosen per pixel from derivatives: zooming changes no shader or texture
  ok &= Check(scene.Mapper->GetShaderBuildCount() == builds &&
      scene.Mapper->GetPatternUploadCount() == uploads,
    "the zoom rebuilds no shader and uploads no level (builds " +
      Num(scene.Mapper->GetShaderBuildCount() - builds) + ", uploads " +
      Num(scene.Mapper->GetPatternUploadCount() - uploads) + ")");

  // the GPU draws what the CPU twin predicts (level choice, blend, tone table, ramp),
  // at zooms inside four different pairs of levels
  {
    std::vector<std::vector<float>> texels;
    std::vector<int> sizes;
    for (int l = levels - 1; l >= 0; --l) // finest first, as uploaded
    {
      vtkImageData* level = tam->GetLevelImage(l);
      int d[3];
      level->GetDimensions(d);
      vtkDataArray* scalars = level->GetPointData()->GetScalars();
      std::vector<float> values(static_cast<std::size_t>(d[0]) * d[1]);
      for (std::size_t i = 0; i < values.size(); ++i)
      {
        values[i] = static_cast<float>(scalars->GetComponent(static_cast<vtkIdType>(i), 0) / 255.0);
      }
      texels.push_back(values);
      sizes.push_back(d[0]);
    }
    float share = 0.0f;
    const std::vector<float>* table = style->GetOctaveTable(share);
    double worst = 0.0;
    for (int i : { 4, 12, 20, 28 })
    {
      const double parallelScale = scale0 * std::exp2(-i / 8.0);
      vtkHatchingTest::LookAtQuad(scene.Renderer, parallelScale);
      scene.Window->Render();
      const double gpu = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
      // pixel -> texture coordinates (the quad spans 4 units for 0..1) -> pattern
      const float perPixel = static_cast<float>(2.0 * parallelScale / size / 4.0);
      const float a = static_cast<float>(style->GetAngle() * M_PI / 180.0);
      const float k = static_cast<float>(256.0 / (style->GetStrokeScale() * 512.0));
      const glm::mat2 M(
        glm::vec2(k * std::cos(a), -k * std::sin(a)), glm::vec2(k * std::sin(a), k * std::cos(a)));
      const glm::mat2 A = M * glm::mat2(perPixel);
      const glm::vec2 b = M * glm::vec2(static_cast<float>((2.0 - parallelScale) / 4.0));
      const double cpu =
        vtkHatching::PredictMeanInkTonalArtMap(texels, sizes, table ? table->data() : nullptr,
          static_cast<float>(I), true, static_cast<float>(style->GetSharpness()), A, b, size, size);
      worst = std::max(worst, std::abs(gpu - cpu));
      std::cout << "  zoom " << Num(std::exp2(i / 8.0)) << "x: GPU " << Num(gpu) << ", CPU twin "
                << Num(cpu) << std::endl;
    }
    ok &= Check(
      worst <= 0.02, "the GPU's ink is the CPU twin's within 0.02 (worst " + Num(worst) + ")");
  }
  ok &= Check(style->GetPatternLevels() == levels,
    "the pattern texture holds the map's " + std::to_string(levels) + " levels as mip levels (" +
      std::to_string(style->GetPatternLevels()) + ")");
  const double meanInk = std::accumulate(ink.begin(), ink.end(), 0.0) / steps;
  const double meanWidth = std::accumulate(width.begin(), width.end(), 0.0) / steps;
  double spread = 0.0;
  double widthLow = 1e9;
  double widthHigh = 0.0;
  for (int i = 0; i < steps; ++i)
  {
    spread = std::max(spread, std::abs(ink[i] - meanInk));
    widthLow = std::min(widthLow, width[i]);
    widthHigh = std::max(widthHigh, width[i]);
    std::cout << "  zoom " << Num(std::exp2(i / 8.0)) << "x: ink " << Num(ink[i])
              << ", stroke width " << Num(width[i]) << " px" << std::endl;
  }
  ok &= Check(spread <= 0.03 && std::abs(meanInk - (1.0 - I)) <= 0.05,
    "16x zoom over the levels: ink within 0.03 of its mean (spread " + Num(spread) + ", mean " +
      Num(meanInk) + ", 1 - I = " + Num(1.0 - I) + ")");
  ok &= Check(meanWidth >= 1.0 && widthHigh <= 1.5 * meanWidth && widthLow >= meanWidth / 1.5,
    "16x zoom over the levels: stroke width " + Num(widthLow) + " to " + Num(widthHigh) +
      " px, within 1.5x of its mean " + Num(meanWidth));

  // the same zoom at one level (the coarsest as a plain stroke map, the same size on
  // the surface): strokes grow
  std::vector<double> inkForced;
  std::vector<double> widthForced;
  style->SetStrokeMapData(tam->GetLevelImage(0));
  style->SetStrokeScale(0.05 * 512 / 32);
  style->SetScaleCoherence(false);
  ok &= Check(style->GetTonalArtMap() == nullptr, "setting a stroke map clears the tonal art map");
  sequence(inkForced, widthForced, "coarsest");
  const double growth = widthForced.back() / std::max(widthForced.front(), 1e-3);
  ok &= Check(growth >= 4.0,
    "one level forced: the measure sees the strokes grow " + Num(growth) +
      "x over the zoom (at least 4x; with the levels " + Num(width.back() / width.front()) + "x)");

  // the level the shader picks is the one the CPU twin predicts: at the widest view the
  // finest level's texels are 16 per pixel, level 4 (the coarsest) alone
  const vtkHatching::TonalArtMapLevels at0 = vtkHatching::TonalArtMapLevel(512.0f / 32.0f, levels);
  ok &= Check(at0.Level == 4.0f && at0.Blend == 0.0f,
    "the CPU twin picks the coarsest level at 16 texels per pixel");
  return ok ? 0 : 1;
}
