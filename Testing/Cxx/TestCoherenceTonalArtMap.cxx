// SPDX-License-Identifier: BSD-3-Clause
// vtkTonalArtMapSource: nested multi-level tonal art maps.
//
// - Tones: at every level the strokes of tone j reach its target (j + 1) / n (within
//   0.01 above it; measured 0.004) and a threshold at c inks c of the map (within 0.01).
// - Nesting across tones: the ink of a lighter tone is inside the ink of every darker
//   one, at every level.
// - Nesting across levels (Praun): the ink of tone j at level l is inside the ink of
//   tone j at level l + 1 (same strokes, same width in texels, so half as wide in the
//   tile): at least 98% of the coarse ink lies within a texel of the fine ink, merged
//   2x2. A map of another seed, not nested, falls far below that.
// - Tileable: the texel steps across opposite edges are like those inside the map.
// - Deterministic: the same seed gives the same bytes at every level, another seed
//   other bytes. Also for the stipple kind.
// - Speed: the time for 1024x1024, 8 tones, all levels (down to 16x16) is printed; its
//   CPU time (the machine may be shared) must stay under 2 s (10 s under
//   AddressSanitizer; target 1 s in a Release build; measured about 0.6 s).
// - Use: the finest level as the style's stroke map draws 1 - I on a flat quad (within
//   0.05) with scale coherence.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkTonalArtMapSource.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>
#include <vector>

namespace
{
#if defined(__SANITIZE_ADDRESS__)
const double CpuBound = 10.0; // AddressSanitizer makes the generator 2-4 times slower
#else
const double CpuBound = 2.0;
#endif
}

using vtkHatchingTest::Check;

namespace
{
const unsigned char* Texels(vtkImageData* image, int& n)
{
  int d[3];
  image->GetDimensions(d);
  n = d[0];
  return vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars())->GetPointer(0);
}

std::vector<bool> Ink(vtkImageData* image, double c, int& n)
{
  const unsigned char* t = Texels(image, n);
  std::vector<bool> ink(static_cast<std::size_t>(n) * n);
  for (std::size_t i = 0; i < ink.size(); ++i)
  {
    ink[i] = t[i] / 255.0 < c;
  }
  return ink;
}

/// Share of the coarse ink within `r` texels (coarse) of the fine ink merged 2x2.
double NestedShare(vtkImageData* coarse, double cc, vtkImageData* fine, double cf, int r)
{
  int nc = 0;
  int nf = 0;
  const std::vector<bool> a = Ink(coarse, cc, nc);
  const std::vector<bool> b = Ink(fine, cf, nf);
  std::vector<bool> merged(static_cast<std::size_t>(nc) * nc, false);
  for (int y = 0; y < nf; ++y)
  {
    for (int x = 0; x < nf; ++x)
    {
      if (b[static_cast<std::size_t>(y) * nf + x])
      {
        merged[static_cast<std::size_t>(y / 2) * nc + x / 2] = true;
      }
    }
  }
  long inside = 0;
  long total = 0;
  for (int y = 0; y < nc; ++y)
  {
    for (int x = 0; x < nc; ++x)
    {
      if (!a[static_cast<std::size_t>(y) * nc + x])
      {
        continue;
      }
      ++total;
      bool near = false;
      for (int j = -r; j <= r && !near; ++j)
      {
        for (int i = -r; i <= r && !near; ++i)
        {
          near = merged[static_cast<std::size_t>((y + j + nc) % nc) * nc + (x + i + nc) % nc];
        }
      }
      inside += near ? 1 : 0;
    }
  }
  return total ? static_cast<double>(inside) / total : 1.0;
}

/// Mean |step| across the wrap (column n-1 to 0, row n-1 to 0) over the mean inside.
double SeamRatio(vtkImageData* image)
{
  int n = 0;
  const unsigned char* t = Texels(image, n);
  auto at = [&](int x, int y)
  { return static_cast<double>(t[static_cast<std::size_t>(y) * n + x]); };
  double seam = 0.0;
  double inside = 0.0;
  for (int k = 0; k < n; ++k)
  {
    seam += std::abs(at(0, k) - at(n - 1, k)) + std::abs(at(k, 0) - at(k, n - 1));
    for (int m = 1; m < n; ++m)
    {
      inside += std::abs(at(m, k) - at(m - 1, k)) + std::abs(at(k, m) - at(k, m - 1));
    }
  }
  return (seam / (2.0 * n)) / (inside / (2.0 * n * (n - 1)));
}

bool SameBytes(vtkImageData* a, vtkImageData* b)
{
  return vtkHatchingTest::DifferingBytes(a, b) == 0;
}
}

int TestCoherenceTonalArtMap(int argc, char* argv[])
{
  bool ok = true;
  for (int kind : { vtkTonalArtMapSource::Hatching, vtkTonalArtMapSource::Stipple })
  {
    const std::string name = kind == vtkTonalArtMapSource::Stipple ? "stipple" : "hatching";
    vtkNew<vtkTonalArtMapSource> tam;
    tam->SetStrokeKind(kind);
    tam->SetStrokeWidth(kind == vtkTonalArtMapSource::Stipple ? 2.5 : 1.5);
    tam->Update();
    const int levels = tam->GetNumberOfOutputLevels();
    const int tones = tam->GetNumberOfTones();
    ok &= Check(levels == 3 && tones == 8, name + ": 3 levels, 8 tones");
    vtkHatchingTest::Save(
      tam->GetLevelImage(levels - 1), argc, argv, "TestCoherenceTonalArtMap-" + name);

    double worstTarget = 0.0;
    double worstThreshold = 0.0;
    bool tonesNested = true;
    for (int l = 0; l < levels; ++l)
    {
      int n = 0;
      std::vector<bool> lighter;
      for (int j = 0; j + 1 < tones; ++j)
      {
        const double target = (j + 1.0) / tones;
        const double reached = tam->GetToneCoverage(l, j);
        worstTarget = std::max(worstTarget, reached < target ? 1.0 : reached - target);
        const std::vector<bool> ink = Ink(tam->GetLevelImage(l), target, n);
        double share = 0.0;
        for (bool b : ink)
        {
          share += b ? 1.0 : 0.0;
        }
        worstThreshold = std::max(worstThreshold, std::abs(share / ink.size() - target));
        for (std::size_t i = 0; i < lighter.size(); ++i)
        {
          tonesNested &= !lighter[i] || ink[i];
        }
        lighter = ink;
      }
    }
    ok &= Check(worstTarget <= 0.01,
      name + ": every tone's strokes reach its target at every level (at most " +
        vtkHatchingTest::Num(worstTarget) + " above)");
    ok &= Check(worstThreshold <= 0.01,
      name + ": a threshold at c inks c of every level (worst " +
        vtkHatchingTest::Num(worstThreshold) + ")");
    ok &= Check(tonesNested, name + ": lighter tones' ink is inside darker tones' ink");

    // half the coarse width, less the fine stroke's own half width: about a texel
    const int r = std::max(1, static_cast<int>(std::ceil(0.5 * tam->GetStrokeWidth())) - 1);
    double worstNested = 1.0;
    for (int l = 0; l + 1 < levels; ++l)
    {
      for (int j = 0; j + 1 < tones; ++j)
      {
        worstNested = std::min(worstNested,
          NestedShare(tam->GetLevelImage(l), tam->GetToneCoverage(l, j), tam->GetLevelImage(l + 1),
            tam->GetToneCoverage(l + 1, j), r));
      }
    }
    vtkNew<vtkTonalArtMapSource> other;
    other->SetStrokeKind(kind);
    other->SetStrokeWidth(tam->GetStrokeWidth());
    other->SetSeed(7);
    other->Update();
    const double unrelated = NestedShare(tam->GetLevelImage(0), tam->GetToneCoverage(0, 0),
      other->GetLevelImage(1), other->GetToneCoverage(1, 0), r);
    std::ostringstream nest;
    nest << name << ": coarse ink of each tone inside the finer level's (worst share "
         << worstNested
         << " >= 0.98; against another seed's finer level, lightest tone: " << unrelated
         << " < 0.85)";
    ok &= Check(worstNested >= 0.98 && unrelated < 0.85, nest.str());

    const double seam = SeamRatio(tam->GetLevelImage(levels - 1));
    ok &= Check(seam < 1.5 && seam > 0.5,
      name + ": opposite edges continue (steps across the wrap / inside: " +
        vtkHatchingTest::Num(seam) + ")");

    vtkNew<vtkTonalArtMapSource> again;
    again->SetStrokeKind(kind);
    again->SetStrokeWidth(tam->GetStrokeWidth());
    again->Update();
    bool same = true;
    for (int l = 0; l < levels; ++l)
    {
      same &= SameBytes(tam->GetLevelImage(l), again->GetLevelImage(l));
    }
    ok &=
      Check(same && !SameBytes(tam->GetLevelImage(levels - 1), other->GetLevelImage(levels - 1)),
        name + ": the same seed gives the same maps, another seed others");
  }

  // speed: 1024 x 1024, 8 tones, every level down to 16 x 16
  {
    vtkNew<vtkTonalArtMapSource> big;
    big->SetSize(1024);
    big->SetNumberOfLevels(8);
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpuStart = std::clock();
    big->Update();
    const double cpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream what;
    what << "1024x1024, 8 tones, " << big->GetNumberOfOutputLevels() << " levels ("
         << big->GetNumberOfStrokes(big->GetNumberOfOutputLevels() - 1)
         << " strokes in the finest) made in " << cpu << " s of CPU time (< " << CpuBound << " s), "
         << seconds << " s on the clock";
    ok &= Check(cpu < CpuBound && big->GetNumberOfOutputLevels() == 7, what.str());
  }

  // use: the finest level as a stroke map reproduces the tone
  {
    vtkNew<vtkTonalArtMapSource> tam;
    vtkNew<vtkPlaneSource> plane;
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), 256, 256);
    scene.Actor->GetProperty()->LightingOff();
    vtkHatchingTest::LookAtQuad(scene.Renderer, 0.4);
    vtkHatchingStyle* style = scene.Mapper->GetStyle();
    style->SetStrokeMapConnection(tam->GetOutputPort());
    style->SetScaleCoherence(true);
    double worst = 0.0;
    for (double I : { 0.2, 0.4, 0.6, 0.8 })
    {
      scene.Actor->GetProperty()->SetColor(I, I, I);
      scene.Window->Render();
      auto image = vtkHatchingTest::Capture(scene.Window);
      worst = std::max(worst, std::abs(vtkHatchingTest::MeanInk(image) - (1.0 - I)));
      if (I == 0.4)
      {
        vtkHatchingTest::Save(image, argc, argv, "TestCoherenceTonalArtMap-drawn");
      }
    }
    ok &= Check(worst <= 0.05,
      "drawn as a stroke map: ink within 0.05 of 1 - I (worst " + vtkHatchingTest::Num(worst) +
        ")");
  }
  return ok ? 0 : 1;
}
