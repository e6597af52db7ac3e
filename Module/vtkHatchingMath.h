// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkHatchingMath.h
 * @brief  CPU mirror (GLM) of the tone functions in glsl/vtkHatchingToneFS.glsl.
 *
 * Every function here has a GLSL twin of the same name (prefixed `hatch` in GLSL)
 * and the same arithmetic. The tests compare both: the CPU predicts the mean ink of
 * a flat, evenly lit patch and the GPU must draw that amount. A change to one side
 * is a change to the other.
 *
 * Conventions:
 * - T is the halftone screen or stroke-map value in [0,1]: 1 is paper, lower values
 *   turn to ink first as the surface darkens.
 * - I is the target intensity in [0,1] (0 black, 1 paper white).
 * - Threshold functions return the *paper* amount of a pixel in [0,1]; ink is 1 - that.
 *
 * This header is used by the module (built-in screens, stroke-map composition) and by
 * the tests. It needs GLM's headers only.
 */

#ifndef vtkHatchingMath_h
#define vtkHatchingMath_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

namespace vtkHatching
{

/// Rec. 709 luminance weights, as in GLSL `hatchLuminance`.
inline float Luminance(const glm::vec3& rgb)
{
  return glm::dot(rgb, glm::vec3(0.2126f, 0.7152f, 0.0722f));
}

/**
 * Freudenberg's smooth threshold taken literally: `clamp(1 - c (1 - (T + I)))`.
 * With T uniform on [0,1] it draws every mid tone 1/(2c) too light (the ramp
 * starts at the hard-threshold edge instead of straddling it).
 */
inline float ThresholdSeed(float T, float I, float c)
{
  return glm::clamp(1.0f - c * (1.0f - (T + I)), 0.0f, 1.0f);
}

/**
 * Paper amount of a ramp `w` wide in T at ink coverage a = 1 - I (GLSL hatchRamp):
 * centred on T = a, so a uniform T inks a in mid tones; near both ends (a below half
 * the ramp, or above 1 minus that) it is moved so the mean ink of a uniform T stays a:
 * none at a = 0 (white is paper) and all at a = 1.
 */
inline float Ramp(float T, float a, float w)
{
  w = std::max(w, 1e-4f);
  const float h = 0.5f * std::min(w, 1.0f);
  float e = a;
  if (a < h)
  {
    e = std::sqrt(4.0f * h * std::max(a, 0.0f)) - h;
  }
  else if (a > 1.0f - h)
  {
    e = 1.0f + h - std::sqrt(4.0f * h * std::max(1.0f - a, 0.0f));
  }
  return glm::clamp(0.5f + (T - e) / w, 0.0f, 1.0f);
}

/**
 * The ramp 1/c wide: `clamp(0.5 + c (T + I - 1))` in mid tones, centred on the
 * hard-threshold edge T + I = 1, so the mean ink of a uniform screen is exactly 1 - I
 * whatever c is; near white and black moved as Ramp() does (I = 1 inks nothing, I = 0
 * everything). This is the default ("calibrated") threshold.
 */
inline float Threshold(float T, float I, float c)
{
  return Ramp(T, 1.0f - I, 1.0f / c);
}

/**
 * Antialiased threshold: the sharpness is derived from the pattern's change across one
 * pixel, w = fwidth(T), so every stroke edge is about one pixel wide at any zoom (a
 * Ramp() w wide). For a halftone screen (`fade` true), a pixel that spans much of a
 * period (w > 0.5) cannot resolve the strokes, and the result fades to the flat tone I,
 * which is what a box filter over the screen gives: no moire, and the tone stays right.
 * Stroke maps have real edges where w is large (stroke against paper), so they do not fade.
 */
inline float ThresholdAntialiased(float T, float I, float w, bool fade = true)
{
  const float edge = Ramp(T, 1.0f - I, w);
  return fade ? glm::mix(edge, I, glm::smoothstep(0.5f, 1.0f, w)) : edge;
}

/// The built-in halftone screens.
enum class Screen : int
{
  Line = 0,       ///< parallel lines whose width follows the light (seed, Fig. 1)
  Dot = 1,        ///< round dots that grow and merge (Euclidean dot)
  CrossHatch = 2, ///< lines in one direction, a second direction from mid tones on
};

/// Triangle wave with period 1: 0 at x = 0.5, 1 at integers. Uniform on [0,1].
inline float TriangleWave(float x)
{
  return std::abs(2.0f * (x - std::floor(x)) - 1.0f);
}

/**
 * Replace every value by its mid-rank, so the values are uniformly distributed on
 * [0,1]: a hard threshold at 1 - I then inks exactly a share 1 - I of the texels.
 * Equal values share one rank, so symmetric spot functions stay symmetric.
 */
inline void EqualizeHistogram(std::vector<float>& values)
{
  const std::size_t n = values.size();
  if (n == 0)
  {
    return;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<float> ranked(n);
  std::size_t i = 0;
  while (i < n)
  {
    std::size_t j = i;
    while (j + 1 < n && values[order[j + 1]] == values[order[i]])
    {
      ++j;
    }
    const float rank = (0.5f * static_cast<float>(i + j) + 0.5f) / static_cast<float>(n);
    for (std::size_t k = i; k <= j; ++k)
    {
      ranked[order[k]] = rank;
    }
    i = j + 1;
  }
  values.swap(ranked);
}

/**
 * One period of a built-in screen as a size x size tile (row-major, y up), values in
 * [0,1], tileable. The texture repeats it; one tile is one screen period.
 */
inline std::vector<float> MakeScreen(Screen screen, int size)
{
  size = std::max(size, 2);
  std::vector<float> tile(static_cast<std::size_t>(size) * size);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      // texel centres; integer texel indices map the triangle wave's peaks and
      // troughs onto texel centres, so linear filtering reproduces it exactly
      const float u = static_cast<float>(x) / size;
      const float v = static_cast<float>(y) / size;
      float value = 0.0f;
      switch (screen)
      {
        case Screen::Line:
          value = TriangleWave(v);
          break;
        case Screen::Dot:
        {
          // PostScript's Euclidean spot function on |x|, |y| in [0,1] (0 at the dot
          // centre, 1 at the cell border); negated so the centre turns to ink first
          const float dx = TriangleWave(u);
          const float dy = TriangleWave(v);
          float spot;
          if (dx + dy <= 1.0f)
          {
            spot = 1.0f - (dx * dx + dy * dy);
          }
          else
          {
            spot = (dx - 1.0f) * (dx - 1.0f) + (dy - 1.0f) * (dy - 1.0f) - 1.0f;
          }
          value = -spot;
          break;
        }
        case Screen::CrossHatch:
          // first direction at once, the second one only past a third of the ink
          value = std::min(TriangleWave(v), 0.35f + TriangleWave(u));
          break;
      }
      tile[static_cast<std::size_t>(y) * size + x] = value;
    }
  }
  if (screen != Screen::Line)
  {
    EqualizeHistogram(tile);
  }
  return tile;
}

/**
 * Bilinear lookup with GL_REPEAT wrapping and texel centres at (i + 0.5) / size, as
 * `texture()` on a GL_LINEAR sampler does.
 */
inline float SampleRepeat(const float* data, int width, int height, const glm::vec2& st)
{
  const float x = st.x * width - 0.5f;
  const float y = st.y * height - 0.5f;
  const float fx = std::floor(x);
  const float fy = std::floor(y);
  const float ax = x - fx;
  const float ay = y - fy;
  auto wrap = [](long i, int n) { return static_cast<int>(((i % n) + n) % n); };
  const int x0 = wrap(static_cast<long>(fx), width);
  const int x1 = wrap(static_cast<long>(fx) + 1, width);
  const int y0 = wrap(static_cast<long>(fy), height);
  const int y1 = wrap(static_cast<long>(fy) + 1, height);
  const float v00 = data[static_cast<std::size_t>(y0) * width + x0];
  const float v10 = data[static_cast<std::size_t>(y0) * width + x1];
  const float v01 = data[static_cast<std::size_t>(y1) * width + x0];
  const float v11 = data[static_cast<std::size_t>(y1) * width + x1];
  return glm::mix(glm::mix(v00, v10, ax), glm::mix(v01, v11, ax), ay);
}

/**
 * Grey level of each stroke layer from the ink coverage the map has once that layer is
 * drawn (cumulative, layer 0 first). Layer k turns to ink where T < 1 - I, i.e. for
 * I < 1 - level_k; placing the level midway between the coverage before and after the
 * layer rounds the drawn coverage to the nearest available tone, so the mean tone
 * follows 1 - I without a bias. Levels are kept strictly increasing.
 */
inline std::vector<float> LayerLevels(const std::vector<float>& cumulativeCoverage)
{
  std::vector<float> levels(cumulativeCoverage.size());
  float before = 0.0f;
  float last = -1.0f;
  for (std::size_t k = 0; k < cumulativeCoverage.size(); ++k)
  {
    const float after = glm::clamp(cumulativeCoverage[k], before, 1.0f);
    float level = 0.5f * (before + after);
    level = std::max(level, last + 1.0f / 255.0f);
    levels[k] = glm::clamp(level, 0.0f, 254.0f / 255.0f);
    last = levels[k];
    before = after;
  }
  return levels;
}

/**
 * Composite prioritized stroke layers into one stroke map (the seed's Fig. 2). Each
 * layer holds ink coverage in [0,1] per texel; layer 0 has the highest priority. The
 * map starts as paper (1) and is painted from the last layer to the first, each at its
 * own grey level, so a texel covered by several layers keeps the first layer's level.
 */
inline std::vector<float> CompositeLayers(
  const std::vector<std::vector<float>>& layerCoverage, const std::vector<float>& levels)
{
  if (layerCoverage.empty())
  {
    return {};
  }
  std::vector<float> map(layerCoverage[0].size(), 1.0f);
  for (std::size_t k = layerCoverage.size(); k-- > 0;)
  {
    const std::vector<float>& layer = layerCoverage[k];
    for (std::size_t i = 0; i < map.size() && i < layer.size(); ++i)
    {
      map[i] = glm::mix(map[i], levels[k], glm::clamp(layer[i], 0.0f, 1.0f));
    }
  }
  return map;
}

/// Mid-rank values from `from` to `to` for texels `ids`, ordered by `key` (ties share).
template <typename Key>
inline void SpreadByRank(
  std::vector<std::size_t>& ids, Key key, double from, double to, std::vector<float>& map)
{
  std::stable_sort(
    ids.begin(), ids.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  for (std::size_t r = 0; r < ids.size();)
  {
    std::size_t e = r;
    while (e + 1 < ids.size() && key(ids[e + 1]) == key(ids[r]))
    {
      ++e;
    }
    const double rank = (0.5 * static_cast<double>(r + e) + 0.5) / ids.size();
    for (std::size_t q = r; q <= e; ++q)
    {
      map[ids[q]] = static_cast<float>(from + (to - from) * rank);
    }
    r = e + 1;
  }
}

/**
 * Composite stroke layers whose strokes grow from their centre line as the tone darkens
 * (the default of vtkStrokeMapSource), on a width x height tile.
 *
 * `profiles[k]` holds, per texel, the distance to the nearest stroke centre of layer k
 * relative to the stroke's half width (0 on the centre line, below 1 inside a stroke, 1
 * or more outside; a huge value where no stroke measured it). The texels that layer k adds (inside
 * its strokes, not covered by an earlier layer: priority) are ranked from the centre lines outwards
 * and get values spread from C(k-1) to C(k), the share of texels covered before and after the layer
 * (C(-1) = 0). So layer k appears at I = 1 - C(k-1) and reaches full width at
 * I = 1 - C(k): the ink share of a hard threshold is exactly 1 - I and strokes stay
 * black, the seed's halftone line screen applied to every layer. The inner `core` share
 * of a stroke's width appears at once: hairlines sampled on texels would otherwise
 * appear stroke by stroke, depending on where each centre falls between texel centres.
 *
 * With `fill`, the paper left after the last layer is ranked too, by its distance to
 * the nearest ink (wrapping around the tile), and spread from C(last) to 1: in the
 * deepest shadows the strokes merge into solid black, so the map reproduces every tone
 * from white to black. Without it the paper stays 1.
 *
 * `cumulative`, when given, receives C(k) per layer.
 */
inline std::vector<float> CompositeGrowingLayers(const std::vector<std::vector<float>>& profiles,
  int width, int height, bool fill = true, std::vector<float>* cumulative = nullptr,
  float core = 0.5f)
{
  if (cumulative)
  {
    cumulative->clear();
  }
  if (profiles.empty())
  {
    return {};
  }
  const std::size_t n = static_cast<std::size_t>(width) * height;
  std::vector<float> map(n, 1.0f);
  std::vector<bool> covered(n, false);
  std::vector<std::size_t> added;
  double before = 0.0;
  for (const std::vector<float>& profile : profiles)
  {
    added.clear();
    for (std::size_t i = 0; i < n && i < profile.size(); ++i)
    {
      if (!covered[i] && profile[i] < 1.0f)
      {
        added.push_back(i);
        covered[i] = true;
      }
    }
    const double share = static_cast<double>(added.size()) / n;
    SpreadByRank(
      added, [&](std::size_t i) { return std::max(0.0f, profile[i] - core); }, before,
      before + share, map);
    before += share;
    if (cumulative)
    {
      cumulative->push_back(static_cast<float>(before));
    }
  }

  if (fill && before > 0.0 && before < 1.0)
  {
    // Rank the paper by how close it is to a stroke: the relative distance from the
    // profiles where strokes measured it, else breadth-first steps (4-neighbours,
    // wrapping) from the nearest measured texel, after all measured ones.
    std::vector<float> near(n, std::numeric_limits<float>::max());
    for (const std::vector<float>& profile : profiles)
    {
      for (std::size_t i = 0; i < n && i < profile.size(); ++i)
      {
        near[i] = std::min(near[i], profile[i]);
      }
    }
    std::vector<int> steps(n, -1);
    std::vector<std::size_t> queue;
    queue.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      if (near[i] < 1e6f)
      {
        steps[i] = 0;
        queue.push_back(i);
      }
    }
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const std::size_t i = queue[head];
      const int x = static_cast<int>(i % width);
      const int y = static_cast<int>(i / width);
      const int nx[4] = { (x + 1) % width, (x + width - 1) % width, x, x };
      const int ny[4] = { y, y, (y + 1) % height, (y + height - 1) % height };
      for (int k = 0; k < 4; ++k)
      {
        const std::size_t j = static_cast<std::size_t>(ny[k]) * width + nx[k];
        if (steps[j] < 0)
        {
          steps[j] = steps[i] + 1;
          queue.push_back(j);
        }
      }
    }
    std::vector<std::size_t> paper;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!covered[i])
      {
        paper.push_back(i);
      }
    }
    // the last texel stays below paper white (also after 8-bit rounding), so I = 1
    // never inks it
    SpreadByRank(
      paper,
      [&](std::size_t i) { return steps[i] == 0 ? near[i] : 1e6f + static_cast<float>(steps[i]); },
      before, 1.0 - 1.0 / 255.0, map);
  }
  return map;
}

/// Which threshold a prediction uses; mirrors the shader's compile-time switch.
enum class ThresholdKind : int
{
  Calibrated = 0,  ///< Threshold()
  Seed = 1,        ///< ThresholdSeed()
  Antialiased = 2, ///< ThresholdAntialiased()
};

/**
 * Mean ink (0..1) that the shader draws on a flat patch of constant intensity I,
 * simulated pixel by pixel. `pixelToST` maps pixel centres to pattern coordinates
 * exactly as the shader's pattern matrix does for screen-space coordinates; fwidth is
 * computed as the GPU does, from differences inside 2x2 pixel quads.
 */
inline double PredictMeanInk(const std::vector<float>& pattern, int width, int height, float I,
  ThresholdKind kind, float sharpness, const glm::mat2& pixelToST, int pixelsX, int pixelsY,
  bool halftone = true)
{
  auto T = [&](float px, float py)
  { return SampleRepeat(pattern.data(), width, height, pixelToST * glm::vec2(px, py)); };
  double ink = 0.0;
  for (int y = 0; y < pixelsY; ++y)
  {
    for (int x = 0; x < pixelsX; ++x)
    {
      const float cx = x + 0.5f;
      const float cy = y + 0.5f;
      const float t = T(cx, cy);
      float paper = 0.0f;
      switch (kind)
      {
        case ThresholdKind::Calibrated:
          paper = Threshold(t, I, sharpness);
          break;
        case ThresholdKind::Seed:
          paper = ThresholdSeed(t, I, sharpness);
          break;
        case ThresholdKind::Antialiased:
        {
          // coarse derivatives: the quad's left/bottom pixel pair
          const float qx = static_cast<float>(x - (x & 1)) + 0.5f;
          const float qy = static_cast<float>(y - (y & 1)) + 0.5f;
          const float t00 = T(qx, qy);
          const float dx = T(qx + 1.0f, qy) - t00;
          const float dy = T(qx, qy + 1.0f) - t00;
          paper = ThresholdAntialiased(t, I, std::abs(dx) + std::abs(dy), halftone);
          break;
        }
      }
      ink += 1.0 - paper;
    }
  }
  return ink / (static_cast<double>(pixelsX) * pixelsY);
}

//------------------------------------------------------------------------------
// Tone curve (glsl/vtkHatchingToneCurveFS.glsl)

/// Number of samples of a tone curve, at I = i / (ToneCurveSamples - 1).
constexpr int ToneCurveSamples = 65;

/**
 * The intensity the pattern is thresholded at: `curve(I ^ gamma)`, the curve given by
 * ToneCurveSamples values (linear in between), or none (`curve` null).
 */
inline float ApplyToneCurve(float I, float gamma, const float* curve = nullptr)
{
  I = glm::clamp(I, 0.0f, 1.0f);
  if (gamma != 1.0f)
  {
    I = std::pow(I, gamma);
  }
  if (curve)
  {
    const float x = I * static_cast<float>(ToneCurveSamples - 1);
    const int i =
      static_cast<int>(std::min(std::floor(x), static_cast<float>(ToneCurveSamples - 2)));
    I = glm::clamp(glm::mix(curve[i], curve[i + 1], x - static_cast<float>(i)), 0.0f, 1.0f);
  }
  return I;
}

//------------------------------------------------------------------------------
// Scale coherence: octave blending (glsl/vtkHatchingOctavesFS.glsl)

/// Rows (blend f = j / 8) and columns (coverage c = i / 16) of an octave table.
constexpr int OctaveRows = 9;
constexpr int OctaveColumns = 17;

/// Octave k (integer) and blend f in [0,1) of a pattern seen at `rate` tiles per pixel
/// when `target` tiles per pixel are wanted.
struct Octave
{
  float K = 0.0f;
  float F = 0.0f;
};

/// log2 of q > 0 exact at powers of two and linear in between, the float's exponent
/// plus its mantissa (GLSL hatchOctaveSplit).
inline float OctaveLog2(float q)
{
  int e = 0;
  const float m = std::frexp(q, &e); // q = m 2^e, m in [1/2, 1)
  return static_cast<float>(e - 1) + (2.0f * m - 1.0f);
}

/// A float's bits as an integer and back (GLSL floatBitsToInt, intBitsToFloat).
inline std::int32_t FloatBits(float x)
{
  std::int32_t bits = 0;
  std::memcpy(&bits, &x, sizeof(bits));
  return bits;
}

inline float BitsFloat(std::int32_t bits)
{
  float x = 0.0f;
  std::memcpy(&x, &bits, sizeof(x));
  return x;
}

/// The square root from the float's bits (GLSL hatchSqrtBits): exact at powers of four,
/// at most 6.1% above between; x >= 0 (the sign bit is dropped).
inline float SqrtBits(float x)
{
  return BitsFloat(((FloatBits(x) & 0x7fffffff) >> 1) + 0x1fc00000);
}

/// Its inverse (GLSL hatchInverseSqrtBits), within 3.4%.
inline float InverseSqrtBits(float x)
{
  return BitsFloat(0x5f375a86 - ((FloatBits(x) & 0x7fffffff) >> 1));
}

/// Octave k and blend f of level L.
inline Octave OctaveOfLevel(float L)
{
  Octave o;
  o.K = std::floor(L);
  o.F = L - o.K;
  return o;
}

/// The octave of a pattern changing by `rate` tiles per pixel where `target` are wanted
/// (GLSL hatchOctaveOf): L = OctaveLog2(target) - OctaveLog2(rate^2) / 2 by the floats'
/// bits, as the GPU takes it from the squared rate, kept within the floats.
inline Octave OctaveOf(float rate, float target)
{
  const float squared = std::max(rate * rate, 1e-24f);
  const std::int32_t bits =
    std::min(std::max(FloatBits(target) + 0x1fc00000 - (FloatBits(squared) >> 1), 0), 0x7effffff);
  return OctaveOfLevel(OctaveLog2(BitsFloat(bits)));
}

/// The same as the GPU takes it from the vertices' rates (GLSL hatchOctaveOfVertexRate,
/// under a parallel projection: w = 1): L = OctaveLog2(1 / (rate / target)).
inline Octave OctaveOfVertexRate(float rate, float target)
{
  const float ratio = glm::clamp(rate / target, std::exp2(-60.0f), std::exp2(60.0f));
  return OctaveOfLevel(OctaveLog2(1.0f / std::max(ratio, 1e-30f)));
}

/// Share of octave k + 1's strokes that octave k holds: 1/2 for line and cross-hatch
/// screens, 1/4 for dots (one in four fine dots is an old one), 0 for stroke maps.
inline float OctaveShare(bool halftone, Screen screen)
{
  if (!halftone)
  {
    return 0.0f;
  }
  return screen == Screen::Dot ? 0.25f : 0.5f;
}

/**
 * The octave table of a pattern: for blend f_j = j / (OctaveRows - 1) and coverage
 * c_i = i / (OctaveColumns - 1), the g for which octave k drawn at coverage
 * (1 - f (1 - share)) g united with octave k + 1 at coverage f g inks c of the
 * surface, measured on the bilinearly filtered pattern (a pixel is ink where
 * T_k < a or T_k+1 < b, i.e. where g > min(T_k / (1 - f (1 - share)), T_k+1 / f), so g
 * is the c-quantile of that value). `offset` is where the octaves are sampled (0.5 +
 * half a texel for the halftone screens, 0 for stroke maps). Row f = 0 is the pattern's
 * own tone correction (its filtered values equalized). Row-major, OctaveRows rows.
 */
inline std::vector<float> OctaveCoverageTable(
  const std::vector<float>& pattern, int width, int height, float share, float offset)
{
  std::vector<float> table(static_cast<std::size_t>(OctaveRows) * OctaveColumns, 0.0f);
  if (pattern.empty() || width < 1 || height < 1)
  {
    for (int j = 0; j < OctaveRows; ++j)
    {
      for (int i = 0; i < OctaveColumns; ++i)
      {
        table[static_cast<std::size_t>(j) * OctaveColumns + i] =
          static_cast<float>(i) / (OctaveColumns - 1);
      }
    }
    return table;
  }
  // samples over one tile of octave k: two per texel, at most 256 x 256
  const int nx = std::min(256, 2 * width);
  const int ny = std::min(256, 2 * height);
  std::vector<float> tk(static_cast<std::size_t>(nx) * ny);
  std::vector<float> tk1(tk.size());
  for (int y = 0; y < ny; ++y)
  {
    for (int x = 0; x < nx; ++x)
    {
      // an irrational sub-sample shift keeps the samples off the texel grid
      const glm::vec2 st((x + 0.382f) / nx, (y + 0.618f) / ny);
      const std::size_t n = static_cast<std::size_t>(y) * nx + x;
      tk[n] = SampleRepeat(pattern.data(), width, height, st + glm::vec2(offset));
      tk1[n] = SampleRepeat(pattern.data(), width, height, 2.0f * st + glm::vec2(offset));
    }
  }
  std::vector<float> y(tk.size());
  for (int j = 0; j < OctaveRows; ++j)
  {
    const float f = static_cast<float>(j) / (OctaveRows - 1);
    const float coarse = 1.0f - f * (1.0f - share);
    for (std::size_t n = 0; n < y.size(); ++n)
    {
      const float a = tk[n] / std::max(coarse, 1e-4f);
      const float b = f > 0.0f ? tk1[n] / f : std::numeric_limits<float>::max();
      y[n] = std::min(a, b);
    }
    std::sort(y.begin(), y.end());
    for (int i = 0; i < OctaveColumns; ++i)
    {
      const float c = static_cast<float>(i) / (OctaveColumns - 1);
      float g = 0.0f;
      if (i == OctaveColumns - 1)
      {
        g = y.back() + 1.0f / 64.0f; // past the last value: all ink
      }
      else if (i > 0)
      {
        const float r = c * static_cast<float>(y.size()) - 0.5f;
        const std::size_t r0 = static_cast<std::size_t>(std::max(0.0f, std::floor(r)));
        const std::size_t r1 = std::min(r0 + 1, y.size() - 1);
        g = glm::mix(y[r0], y[r1], glm::clamp(r - static_cast<float>(r0), 0.0f, 1.0f));
      }
      table[static_cast<std::size_t>(j) * OctaveColumns + i] = g;
    }
  }
  return table;
}

/// g of the union at coverage c and blend f, bilinear in `table` (null: g = c, the line
/// screen's exact value).
inline float OctaveCoverage(const float* table, float c, float f)
{
  if (!table)
  {
    return c;
  }
  const float x = glm::clamp(f, 0.0f, 1.0f) * (OctaveRows - 1);
  const float y = glm::clamp(c, 0.0f, 1.0f) * (OctaveColumns - 1);
  const int j = static_cast<int>(std::min(std::floor(x), static_cast<float>(OctaveRows - 2)));
  const int i = static_cast<int>(std::min(std::floor(y), static_cast<float>(OctaveColumns - 2)));
  const float a = x - j;
  const float b = y - i;
  const float* r0 = table + j * OctaveColumns + i;
  const float* r1 = r0 + OctaveColumns;
  return glm::mix(glm::mix(r0[0], r0[1], b), glm::mix(r1[0], r1[1], b), a);
}

/**
 * The octave layers of a 2D pattern: what the shader samples, in one trilinear fetch,
 * instead of two octaves and the octave table. Layer j, for blend f_j = j / (Depth - 1),
 * holds over one tile of octave k the value whose threshold at c is the union of the
 * two octaves: min(T_k / (1 - f (1 - share)), T_k+1 / f) (octave k + 1 at twice the
 * frequency), T_k = T(p + offset), T_k+1 = T(2 p + offset), bilinear in the pattern,
 * and then equalized over the layer (each texel replaced by the share of the layer's
 * filtered values below it), so that thresholding any layer at c inks about c of the
 * surface without a table. `offset` as for OctaveCoverageTable. The layers have twice the pattern's
 * texels per axis (at most 512), so T_k+1 lands on the pattern's texel centres.
 */
constexpr int OctaveLayerMaxSize = 1024;

struct OctaveLayerSet
{
  int Width = 0;
  int Height = 0;
  int Depth = 0;
  std::vector<float> Values; ///< Depth layers of Width x Height, row-major, layer 0 first
};

inline OctaveLayerSet OctaveLayers(
  const std::vector<float>& pattern, int width, int height, float share, float offset)
{
  OctaveLayerSet set;
  if (pattern.empty() || width < 1 || height < 1)
  {
    set.Width = set.Height = 1;
    set.Depth = OctaveRows;
    set.Values.assign(OctaveRows, 1.0f); // paper
    return set;
  }
  set.Width = std::min(OctaveLayerMaxSize, 2 * width);
  set.Height = std::min(OctaveLayerMaxSize, 2 * height);
  set.Depth = OctaveRows;
  const std::size_t n = static_cast<std::size_t>(set.Width) * set.Height;
  set.Values.resize(n * set.Depth);
  std::vector<float> tk(n);
  std::vector<float> tk1(n);
  for (int y = 0; y < set.Height; ++y)
  {
    for (int x = 0; x < set.Width; ++x)
    {
      const glm::vec2 st((x + 0.5f) / set.Width, (y + 0.5f) / set.Height);
      const std::size_t i = static_cast<std::size_t>(y) * set.Width + x;
      tk[i] = SampleRepeat(pattern.data(), width, height, st + glm::vec2(offset));
      tk1[i] = SampleRepeat(pattern.data(), width, height, 2.0f * st + glm::vec2(offset));
    }
  }
  const int nx = std::min(256, set.Width);
  const int ny = std::min(256, set.Height);
  std::vector<float> sorted(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < set.Depth; ++j)
  {
    const float f = static_cast<float>(j) / (set.Depth - 1);
    const float coarse = std::max(1.0f - f * (1.0f - share), 1e-4f);
    float* layer = set.Values.data() + n * j;
    for (std::size_t i = 0; i < n; ++i)
    {
      // (f = 1 of a map without nesting: octave k + 1 alone)
      layer[i] = f <= 0.0f ? tk[i] / coarse
                           : (coarse <= 1e-4f ? tk1[i] / f : std::min(tk[i] / coarse, tk1[i] / f));
    }
    // equalize by the values the GPU's bilinear filter returns (sampled off the texel
    // grid, as OctaveCoverageTable): each texel becomes the share of filtered values
    // below it (its mid-rank among equal ones). Between two texel values the filtered
    // value is linear, so the inked share at c follows c at every texel value and about
    // linearly in between.
    for (int y = 0; y < ny; ++y)
    {
      for (int x = 0; x < nx; ++x)
      {
        sorted[static_cast<std::size_t>(y) * nx + x] = SampleRepeat(
          layer, set.Width, set.Height, glm::vec2((x + 0.382f) / nx, (y + 0.618f) / ny));
      }
    }
    std::sort(sorted.begin(), sorted.end());
    const float count = static_cast<float>(sorted.size());
    for (std::size_t i = 0; i < n; ++i)
    {
      const auto lo = std::lower_bound(sorted.begin(), sorted.end(), layer[i]);
      const auto hi = std::upper_bound(lo, sorted.end(), layer[i]);
      layer[i] = 0.5f * static_cast<float>((lo - sorted.begin()) + (hi - sorted.begin())) / count;
    }
  }
  return set;
}

/// The layers sampled as the GPU's trilinear fetch does: bilinear and repeating over
/// the tile, linear between layers at f (GLSL hatchOctavePaperAtValid).
inline float SampleOctaveLayers(const OctaveLayerSet& set, const glm::vec2& st, float f)
{
  if (set.Values.empty())
  {
    return 1.0f;
  }
  const float r = glm::clamp(f, 0.0f, 1.0f) * static_cast<float>(set.Depth - 1);
  const int j = std::min(static_cast<int>(std::floor(r)), set.Depth - 2);
  const std::size_t n = static_cast<std::size_t>(set.Width) * set.Height;
  const float v0 = SampleRepeat(set.Values.data() + n * j, set.Width, set.Height, st);
  const float v1 = SampleRepeat(set.Values.data() + n * (j + 1), set.Width, set.Height, st);
  return glm::mix(v0, v1, r - static_cast<float>(j));
}

/// The line screen of octave k (k integer): every octave has a line at y = 0.
inline float OctaveLine(float y, float k)
{
  return TriangleWave(std::exp2(k) * y + 0.5f);
}

/**
 * Paper amount of one octave's value T at ink coverage a (GLSL hatchOctaveThreshold):
 * a Ramp() w wide in T (1/c for the calibrated threshold, a tonal art map's level's
 * change across a pixel). Not for the Seed threshold; the antialiased octave patterns
 * take OctaveRampAntialiased.
 */
inline float OctaveThreshold(float T, float a, float w)
{
  return Ramp(T, a, w);
}

/**
 * Paper amount of an octave value T at ink coverage a under the antialiased threshold
 * (GLSL hatchOctaveRampInverseWidth), iw the inverse of the ramp's width w in T (T's
 * change across a pixel, at most 1), v = a iw the stroke's reach from its line's centre
 * in pixels. At least a pixel wide (v >= 1/2) the ramp a pixel wide centred on T = a,
 * ink clamp(1/2 + v - T iw); thinner, the same slope moved towards T = 0 until the mean
 * is a again, ink clamp(sqrt(2 v) - T iw): over a uniform T both ink a on average, and
 * a = 0 is paper at every T. A halftone screen (`fade`) fades to its flat tone as iw
 * falls from 2 to 1 (a period of four to two pixels). Towards black OctaveBlack.
 */
/// The ink at T = 0 of a stroke reaching v pixels from its line's centre (GLSL
/// hatchOctaveReach): sqrt(2 v) below half a pixel (SqrtBits), 1/2 + v above.
inline float OctaveReach(float v)
{
  return v < 0.5f ? SqrtBits(2.0f * v) : 0.5f + v;
}

inline float OctaveRampInverseWidth(float T, float a, float iw, bool fade)
{
  const float ink = glm::clamp(OctaveReach(a * iw) - T * iw, 0.0f, 1.0f);
  const float paper = 1.0f - ink;
  return fade ? glm::mix(paper, 1.0f - a, glm::clamp(2.0f - iw, 0.0f, 1.0f)) : paper;
}

/**
 * The same with the ramp's width w (GLSL hatchOctaveRampAntialiased), taken as at most
 * 1: a value that runs through all of T within a pixel keeps its box-filtered tone under
 * a ramp T's whole range wide.
 */
inline float OctaveRampAntialiased(float T, float a, float w, bool fade)
{
  return OctaveRampInverseWidth(T, a, 1.0f / glm::clamp(w, 1e-4f, 1.0f), fade);
}

/// Towards black all ink (GLSL hatchOctaveBlack): the factor of the paper at coverage c.
inline float OctaveBlack(float c)
{
  return glm::clamp(100.0f * (1.0f - c), 0.0f, 1.0f);
}

/**
 * The inverse of the line screen octave's change across a pixel at blend f for the
 * wanted `rate` (tiles per pixel; GLSL hatchOctavePaperAtValid): the change is
 * 2 rate 2^-f, 2^-f being 1 / (1 + f) for OctaveLog2, twice that for octave k + 1
 * (`next`); its inverse (1 + f) (1 / (2 rate)) (1 or 1/2), no division per pixel.
 */
inline float LineOctaveInverseSlope(float rate, float f, bool next)
{
  return (1.0f + f) * (0.5f / rate) * (next ? 0.5f : 1.0f);
}

//------------------------------------------------------------------------------
// The built-in stroke map, computed (glsl/vtkHatchingCrossHatchFS.glsl)

/// Rows per tile and direction at octave k (GLSL HATCH_CROSS_ROWS).
constexpr float CrossHatchRows = 28.0f;
/// 1 / a stroke's length in rows at its birth (HATCH_CROSS_LENGTH).
constexpr float CrossHatchLength = 0.15f;
/// Coverage of the first direction's rows before the second's start (HATCH_CROSS_FIRST).
constexpr float CrossHatchFirst = 0.2f;
/// The most a stroke is shifted across its row, in rows (HATCH_CROSS_JITTER).
constexpr float CrossHatchJitter = 0.45f;

/// GLSL fract.
inline float Fract(float x)
{
  return x - std::floor(x);
}

/**
 * One direction's ink at its coverage x before the clamp (GLSL hatchCrossRow): v across
 * and u along the rows of octave k + 1, blend f (g2 = 2 - f), iw the inverse of its
 * rows' t's change across a pixel, `salt` the direction's, `jitter` the most a stroke
 * is shifted across its row (less towards the seams of curvature coordinates).
 */
inline float CrossHatchRow(float v, float u, float f, float g2, float x, float iw, float salt,
  float jitter = CrossHatchJitter)
{
  const float h = v + 0.5f;
  const float i = std::floor(h);
  std::int32_t lsb = static_cast<std::int32_t>(i) | 0x100000;
  lsb &= -lsb;
  const float inv = BitsFloat(0x7f000000 - FloatBits(static_cast<float>(lsb)));
  const float m = i * inv;
  const float j = std::floor(u * (CrossHatchLength * inv) + m * 0.618034f);
  const float n = Fract(j * 0.7548776662f + m * 0.2849201455f + salt);
  const float t = std::abs(2.0f * Fract((h - i) + (n - 0.5f) * jitter) - 1.0f);
  const bool old = lsb != 1;
  const bool spill = !old && t > f;
  const float a = x * (old || spill ? g2 : f);
  return OctaveReach(a * iw) - (spill ? 2.0f - t : t) * iw;
}

/**
 * Each direction's coverage (x_a, x_b) of the computed cross-hatching at ink coverage c
 * (GLSL hatchCrossCoverages): the first to CrossHatchFirst, then the second to it, then
 * both at 1 - sqrt(1 - c).
 */
inline glm::vec2 CrossHatchCoverages(float c)
{
  const float H = CrossHatchFirst;
  const float both = 1.0f - std::sqrt(std::max(1.0f - c, 0.0f));
  return glm::vec2(
    std::min(c, std::max(H, both)), std::max(std::min((c - H) * (1.0f / (1.0f - H)), both), 0.0f));
}

/**
 * Paper amount of the computed cross-hatching (GLSL hatchCrossHatchPaper) at pattern
 * coordinates st whose screen derivatives are dx and dy, octave k (2^k `scale`, blend
 * f, `extra` octaves per axis) and ink coverage c; the antialiased ramp or the
 * calibrated one (`sharpness`).
 */
inline float CrossHatchPaper(const glm::vec2& st, const glm::vec2& dx, const glm::vec2& dy,
  float scale, float f, const glm::vec2& extra, float c, bool antialiased, float sharpness)
{
  const glm::vec2 S = scale * glm::exp2(extra) * (2.0f * CrossHatchRows * 0.70710678f);
  const glm::vec2 p = S * st;
  const float va = p.x + p.y;
  const float vb = p.y - p.x;
  const glm::vec2 x = CrossHatchCoverages(c);
  const float g2 = 2.0f - f;
  glm::vec2 iw(sharpness);
  if (antialiased)
  {
    const glm::vec2 sx = S * dx;
    const glm::vec2 sy = S * dy;
    const glm::vec2 ga(sx.x + sx.y, sy.x + sy.y);
    const glm::vec2 gb(sx.y - sx.x, sy.y - sy.x);
    const glm::vec2 q = glm::max(glm::vec2(glm::dot(ga, ga), glm::dot(gb, gb)), 2.5e-9f);
    iw = glm::max(0.5f * glm::vec2(InverseSqrtBits(q.x), InverseSqrtBits(q.y)), 1.0f);
  }
  const float ink = std::max(
    CrossHatchRow(va, vb, f, g2, x.x, iw.x, 0.0f), CrossHatchRow(vb, -va, f, g2, x.y, iw.y, 0.5f));
  return (1.0f - glm::clamp(ink, 0.0f, 1.0f)) * OctaveBlack(c);
}

/// Most extra octaves the less compressed axis of a 2D pattern gets.
constexpr float OctaveMaxExtra = 6.0f;

/**
 * Extra octaves of the s and t axes of a 2D pattern on a mesh's texture coordinates
 * (GLSL hatchOctaveOf, HATCH_OCTAVE_AXES) whose coordinates change by `rates` =
 * (|grad s|, |grad t|) along the surface: the axis that changes faster gets none, the
 * other the rounded log2 of their ratio, so the pattern keeps its aspect on
 * anisotropic coordinates. On a quad facing the camera the surface's rates are the
 * screen's.
 */
inline glm::vec2 OctaveExtra(const glm::vec2& rates)
{
  const glm::vec2 r = glm::max(rates, glm::vec2(1e-15f));
  const float axes = std::log2(r.y / r.x); // (the inverse ratio's log2 is its negative)
  return glm::clamp(glm::floor(glm::vec2(axes, -axes) + 0.5f), 0.0f, OctaveMaxExtra);
}

/**
 * The metric of a triangle's texture coordinates along its own plane, for the per-axis
 * octaves of 2D patterns (GLSL hatchOctaveOf, HATCH_OCTAVE_AXES): H = (|grad s|^2,
 * grad s . grad t, |grad t|^2), constant on the triangle (s and t are affine on it),
 * from its corners' positions p and coordinates st, divided by its trace (only ratios
 * matter). The mapper averages it per vertex (weighted by area); the vertex shader
 * turns it into OctaveAxes() of the style's pattern axes. Returns false for a triangle
 * without area or whose coordinates do not change (or are not finite).
 */
inline bool TriangleTCoordMetric(const glm::dvec3 p[3], const glm::dvec2 st[3], glm::dvec3& H)
{
  const glm::dvec3 e1 = p[1] - p[0];
  const glm::dvec3 e2 = p[2] - p[0];
  // the metric G of the edges, and grad f . grad g = df^T G^-1 dg for the changes df,
  // dg of f and g along them: the trace's division cancels 1 / det G, so adj(G) suffices
  const double a = glm::dot(e1, e1);
  const double b = glm::dot(e1, e2);
  const double c = glm::dot(e2, e2);
  const double det = a * c - b * b;
  if (!(det > 1e-12 * a * c) || !(a > 0.0) || !(c > 0.0))
  {
    return false; // no area (or not finite)
  }
  const glm::dvec2 ds(st[1].x - st[0].x, st[2].x - st[0].x);
  const glm::dvec2 dt(st[1].y - st[0].y, st[2].y - st[0].y);
  auto inner = [&](const glm::dvec2& f, const glm::dvec2& g)
  { return c * f.x * g.x - b * (f.x * g.y + f.y * g.x) + a * f.y * g.y; };
  const glm::dvec3 h(inner(ds, ds), inner(ds, dt), inner(dt, dt));
  const double trace = h.x + h.z;
  if (!(trace > 0.0) || !std::isfinite(trace) || !std::isfinite(h.y))
  {
    return false;
  }
  H = h / trace;
  return true;
}

/**
 * The frame of a triangle's coordinates st along its own plane: the model-space
 * vectors Ts = dP/ds and Tt = dP/dt (st is affine on the triangle, so P = P0 + Ts (s -
 * s0) + Tt (t - t0) over it), from its corners' positions p and coordinates st. The
 * mapper averages them per vertex (weighted by area) for the octave level the vertex
 * shader takes from them (GLSL hatchOctaveRatesOf: the screen's change of st follows
 * from the screen images of Ts and Tt, no facet normal needed). Returns false for a
 * triangle whose coordinates do not span two directions (or are not finite).
 */
inline bool TriangleCoordinateFrame(
  const glm::dvec3 p[3], const glm::dvec2 st[3], glm::dvec3& Ts, glm::dvec3& Tt)
{
  const glm::dvec3 e1 = p[1] - p[0];
  const glm::dvec3 e2 = p[2] - p[0];
  const glm::dvec2 d1 = st[1] - st[0];
  const glm::dvec2 d2 = st[2] - st[0];
  // e1 = Ts d1.s + Tt d1.t and e2 = Ts d2.s + Tt d2.t
  const double det = d1.x * d2.y - d2.x * d1.y;
  const double scale = glm::dot(d1, d1) * glm::dot(d2, d2);
  if (!(det * det > 1e-24 * scale) || !std::isfinite(det))
  {
    return false;
  }
  Ts = (e1 * d2.y - e2 * d1.y) / det;
  Tt = (e2 * d1.x - e1 * d2.x) / det;
  return std::isfinite(Ts.x + Ts.y + Ts.z + Tt.x + Tt.y + Tt.z);
}

/**
 * The per-axis octave measure of pattern coordinates st = (m.xy . (s, t), m.zw . (s, t))
 * (the style's pattern matrix m) on texture coordinates of metric H
 * (TriangleTCoordMetric; the mapper passes (H_ss, H_st), the trace being 1):
 * log2(|grad st.y| / |grad st.x|) along the surface (GLSL: the vertex shader's
 * hatchOctaveAxesVSOutput). OctaveExtra rounds it to the extra octaves of each axis.
 */
inline float OctaveAxes(const glm::vec3& H, const glm::vec4& m)
{
  const glm::vec2 mx(m.x, m.y);
  const glm::vec2 my(m.z, m.w);
  const float qx = mx.x * (H.x * mx.x + H.y * mx.y) + mx.y * (H.y * mx.x + H.z * mx.y);
  const float qy = my.x * (H.x * my.x + H.y * my.y) + my.y * (H.y * my.x + H.z * my.y);
  return 0.5f * std::log2(std::max(qy, 1e-30f) / std::max(qx, 1e-30f));
}

/**
 * Mean ink that the octave-blended shader draws on a flat patch of intensity I whose
 * pattern coordinates are affine in the pixel centres, st = A (x, y) + b (a quad facing
 * the camera under a parallel projection). `layers` are the pattern's octave layers
 * (OctaveLayers of what the style uploads; null for the line screen, which is
 * computed; `crossHatch` for the built-in stroke map, CrossHatchPaper), `target` the
 * wanted tiles per pixel. Calibrated (`sharpness` c) or
 * Antialiased (a sampled pattern's slope from coarse derivatives over 2x2 pixel quads,
 * as the GPU takes them; the line screen's known, LineOctaveInverseSlope). The level as
 * the GPU takes it from the vertices' rates (`levelFromVertices`: 2D patterns on mesh
 * coordinates) or from the pixels' derivatives.
 */
inline double PredictMeanInkOctaves(const OctaveLayerSet* layers, bool halftone, float I,
  bool antialiased, float sharpness, const glm::mat2& A, const glm::vec2& b, float target,
  int pixelsX, int pixelsY, bool crossHatch = false, bool levelFromVertices = false)
{
  const bool lineScreen = !layers && !crossHatch;
  // the line screen by the change across its lines, 2D patterns by the change of each
  // coordinate (the more compressed one; the other axis gets extra octaves)
  const glm::vec2 rates(
    glm::length(glm::vec2(A[0].x, A[1].x)), glm::length(glm::vec2(A[0].y, A[1].y)));
  // (a quad facing the camera: the surface's rates are the screen's); the octave
  // follows the higher screen frequency, extra octaves included
  const glm::vec2 extra = lineScreen ? glm::vec2(0.0f) : OctaveExtra(rates);
  const glm::vec2 effective = rates * glm::exp2(extra);
  const float rate = lineScreen ? rates.y : std::max(effective.x, effective.y);
  const Octave o = levelFromVertices ? OctaveOfVertexRate(rate, target) : OctaveOf(rate, target);
  const glm::vec2 s = std::exp2(o.K) * glm::exp2(extra);
  const float f = o.F;
  const float c = 1.0f - I;
  // the union value of the two octaves, thresholded at c: the line screen's from its
  // triangle waves, min(T_k / (1 - f/2), T_k+1 / f), a sampled pattern's from the layers
  const float scaleK = 1.0f / (1.0f - 0.5f * f);
  const float scaleK1 = 1.0f / std::max(f, 1e-6f);
  // `own` (when asked): the factor that takes the value back to the units of the line
  // screen's octave that sets it (1 - f/2 or f; 1 for the layers)
  auto value = [&](float px, float py, float* own, bool* next = nullptr)
  {
    const glm::vec2 st = A * glm::vec2(px, py) + b;
    if (lineScreen)
    {
      const float tk = TriangleWave(s.y * st.y + 0.5f);
      const float tk1 = 1.0f - std::abs(1.0f - 2.0f * tk);
      // (compared without dividing, as the GPU does)
      const bool fine = tk1 * (1.0f - 0.5f * f) < tk * f;
      if (own)
      {
        *own = 1.0f / (fine ? scaleK1 : scaleK);
      }
      if (next)
      {
        *next = fine;
      }
      return fine ? tk1 * scaleK1 : tk * scaleK;
    }
    if (own)
    {
      *own = 1.0f;
    }
    return SampleOctaveLayers(*layers, s * st, f);
  };
  double ink = 0.0;
  for (int y = 0; y < pixelsY; ++y)
  {
    for (int x = 0; x < pixelsX; ++x)
    {
      const float cx = x + 0.5f;
      const float cy = y + 0.5f;
      const float qx = static_cast<float>(x - (x & 1)) + 0.5f;
      const float qy = static_cast<float>(y - (y & 1)) + 0.5f;
      if (crossHatch)
      {
        // the slope from the coordinates' derivatives, the columns of A
        ink += 1.0 -
          CrossHatchPaper(A * glm::vec2(cx, cy) + b, A[0], A[1], std::exp2(o.K), f, extra, c,
            antialiased, sharpness);
        continue;
      }
      float own = 1.0f;
      bool next = false;
      const float t = value(cx, cy, &own, &next);
      if (lineScreen)
      {
        // in the units of the octave that sets the value here, the slope known
        const float paper = antialiased
          ? OctaveRampInverseWidth(t * own, c * own, LineOctaveInverseSlope(target, f, next), true)
          : OctaveThreshold(t * own, c * own, 1.0f / sharpness);
        ink += 1.0 - paper * OctaveBlack(c);
        continue;
      }
      if (antialiased)
      {
        // the inverse slope from the squared one's bits (GLSL hatchOctaveInverseSlope)
        const float t00 = value(qx, qy, nullptr);
        const float dx = value(qx + 1.0f, qy, nullptr) - t00;
        const float dy = value(qx, qy + 1.0f, nullptr) - t00;
        const float iw = glm::clamp(InverseSqrtBits(dx * dx + dy * dy), 1.0f, 1e4f);
        ink += 1.0 - OctaveRampInverseWidth(t, c, iw, halftone) * OctaveBlack(c);
        continue;
      }
      ink += 1.0 - OctaveThreshold(t, c, 1.0f / sharpness);
    }
  }
  return ink / (static_cast<double>(pixelsX) * pixelsY);
}

//------------------------------------------------------------------------------
// Tonal art map levels as mip levels (glsl/vtkHatchingTonalArtMapFS.glsl)

/// The finer of the two levels blended (0 the finest) and the blend towards the next.
struct TonalArtMapLevels
{
  float Level = 0.0f;
  float Blend = 0.0f;
};

/**
 * The levels the shader blends where the finest level's texels are `texelsPerPixel`
 * per pixel (along the more compressed screen direction) in a map of `levels` levels:
 * log2 of it, within [0, levels - 1] (GLSL hatchTamLevelOf).
 */
inline TonalArtMapLevels TonalArtMapLevel(float texelsPerPixel, int levels)
{
  const float lod = glm::clamp(
    std::log2(std::max(texelsPerPixel, 1e-12f)), 0.0f, static_cast<float>(std::max(levels, 1) - 1));
  TonalArtMapLevels l;
  l.Level = std::floor(lod);
  l.Blend = lod - l.Level;
  return l;
}

/**
 * Mean ink that the tonal art map shader draws on a flat patch of intensity I whose
 * pattern coordinates are affine in the pixel centres, st = A (x, y) + b (as
 * PredictMeanInkOctaves). `levels` holds the map's levels finest first (as uploaded:
 * mip level m), each `sizes[m]` texels square, values in [0,1]; `table` the style's
 * octave table (its row f = 0 corrects the filtered tone). Antialiased (coarse
 * derivatives over 2x2 quads) or Calibrated (`sharpness`).
 */
inline double PredictMeanInkTonalArtMap(const std::vector<std::vector<float>>& levels,
  const std::vector<int>& sizes, const float* table, float I, bool antialiased, float sharpness,
  const glm::mat2& A, const glm::vec2& b, int pixelsX, int pixelsY)
{
  const int n = static_cast<int>(std::min(levels.size(), sizes.size()));
  if (n == 0)
  {
    return 0.0;
  }
  const float texelsPerPixel =
    static_cast<float>(sizes[0]) * std::max(glm::length(A[0]), glm::length(A[1]));
  const TonalArtMapLevels l = TonalArtMapLevel(texelsPerPixel, n);
  const int pick[2] = { static_cast<int>(l.Level), std::min(static_cast<int>(l.Level) + 1, n - 1) };
  const float a = OctaveCoverage(table, 1.0f - I, 0.0f);
  auto value = [&](int m, float px, float py)
  {
    const glm::vec2 st = A * glm::vec2(px, py) + b;
    return SampleRepeat(levels[m].data(), sizes[m], sizes[m], st);
  };
  double ink = 0.0;
  for (int y = 0; y < pixelsY; ++y)
  {
    for (int x = 0; x < pixelsX; ++x)
    {
      const float cx = x + 0.5f;
      const float cy = y + 0.5f;
      const float qx = static_cast<float>(x - (x & 1)) + 0.5f;
      const float qy = static_cast<float>(y - (y & 1)) + 0.5f;
      float paper[2];
      for (int k = 0; k < 2; ++k)
      {
        const int m = pick[k];
        float w = 1.0f / sharpness;
        if (antialiased)
        {
          const float t00 = value(m, qx, qy);
          const float dx = value(m, qx + 1.0f, qy) - t00;
          const float dy = value(m, qx, qy + 1.0f) - t00;
          w = std::sqrt(dx * dx + dy * dy);
        }
        paper[k] = OctaveThreshold(value(m, cx, cy), a, w);
      }
      ink += 1.0 - glm::mix(paper[0], paper[1], l.Blend);
    }
  }
  return ink / (static_cast<double>(pixelsX) * pixelsY);
}

} // namespace vtkHatching

#endif
// VTK-HeaderTest-Exclude: vtkHatchingMath.h
