// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTonalArtMapSource.h"

#include "vtkHatchingMath.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

vtkStandardNewMacro(vtkTonalArtMapSource);

namespace
{
/// SplitMix64: the same numbers on every platform.
class Random
{
public:
  explicit Random(std::uint64_t seed)
    : State(seed)
  {
  }
  double Uniform()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
  double Signed() { return 2.0 * this->Uniform() - 1.0; }

private:
  std::uint64_t State;
};

/// A stroke in tile coordinates ([0,1) wraps): a slightly bent polyline, or a dot.
struct Stroke
{
  double X[5];
  double Y[5];
  int Points = 5;
};

/// One level being built.
struct Level
{
  int N = 0;
  std::vector<unsigned char> Covered;
  std::vector<signed char> Tone;
  std::vector<float> Profile; // distance to the nearest stroke centre / half width
  long Count = 0;
  int Strokes = 0;
};

int Wrap(int i, int n)
{
  return ((i % n) + n) % n;
}

/// Share of the stroke's centre line (sampled about every texel) over paper at `level`.
double Gain(const Stroke& s, const Level& level)
{
  int samples = 0;
  int paper = 0;
  for (int p = 0; p + 1 < s.Points || (s.Points == 1 && p == 0); ++p)
  {
    const double x0 = s.X[p] * level.N;
    const double y0 = s.Y[p] * level.N;
    const double x1 = (s.Points == 1 ? s.X[p] : s.X[p + 1]) * level.N;
    const double y1 = (s.Points == 1 ? s.Y[p] : s.Y[p + 1]) * level.N;
    const int steps = std::max(1, static_cast<int>(std::hypot(x1 - x0, y1 - y0)));
    for (int k = 0; k < steps; ++k)
    {
      const double t = (k + 0.5) / steps;
      const int x = Wrap(static_cast<int>(std::floor(x0 + t * (x1 - x0))), level.N);
      const int y = Wrap(static_cast<int>(std::floor(y0 + t * (y1 - y0))), level.N);
      ++samples;
      paper += level.Covered[static_cast<std::size_t>(y) * level.N + x] ? 0 : 1;
    }
  }
  return samples ? static_cast<double>(paper) / samples : 0.0;
}

/// Mark texel (x, y) (wrapped) at distance d from the centre line of a stroke.
inline void Mark(Level& level, int x, int y, double d, double hw, int tone)
{
  if (d >= hw)
  {
    return;
  }
  const std::size_t i = static_cast<std::size_t>(Wrap(y, level.N)) * level.N + Wrap(x, level.N);
  level.Profile[i] = std::min(level.Profile[i], static_cast<float>(d / hw));
  if (!level.Covered[i])
  {
    level.Covered[i] = 1;
    level.Tone[i] = static_cast<signed char>(tone);
    ++level.Count;
  }
}

/// Draw the stroke at `level` (texel centres within half a width of the centre line).
/// Each segment is scanned along its major axis, a few texels across it only.
void Draw(const Stroke& s, Level& level, double width, int tone)
{
  const double hw = 0.5 * width;
  const int segments = std::max(1, s.Points - 1);
  for (int p = 0; p < segments; ++p)
  {
    const double ax = s.X[p] * level.N;
    const double ay = s.Y[p] * level.N;
    const double bx = (s.Points == 1 ? s.X[0] : s.X[p + 1]) * level.N;
    const double by = (s.Points == 1 ? s.Y[0] : s.Y[p + 1]) * level.N;
    const double dx = bx - ax;
    const double dy = by - ay;
    const double len2 = std::max(dx * dx + dy * dy, 1e-12);
    auto distance = [&](double px, double py)
    {
      px -= ax;
      py -= ay;
      const double t = std::min(1.0, std::max(0.0, (px * dx + py * dy) / len2));
      const double ex = px - t * dx;
      const double ey = py - t * dy;
      return std::sqrt(ex * ex + ey * ey);
    };
    const bool alongX = std::abs(dx) >= std::abs(dy);
    // major axis m, minor axis n: the centre line's minor coordinate at m, +- the
    // capsule's reach across
    const double m0 = alongX ? std::min(ax, bx) : std::min(ay, by);
    const double m1 = alongX ? std::max(ax, bx) : std::max(ay, by);
    const double slope = alongX ? (std::abs(dx) > 1e-12 ? dy / dx : 0.0) : dx / dy;
    const double a0 = alongX ? ax : ay;
    const double n0 = alongX ? ay : ax;
    const double across = hw * std::sqrt(1.0 + slope * slope) + 1.0;
    for (int m = static_cast<int>(std::floor(m0 - hw - 1.0));
         m <= static_cast<int>(std::ceil(m1 + hw + 1.0)); ++m)
    {
      const double mc = std::min(m1, std::max(m0, m + 0.5));
      const double nc = n0 + (mc - a0) * slope;
      for (int n = static_cast<int>(std::floor(nc - across));
           n <= static_cast<int>(std::ceil(nc + across)); ++n)
      {
        const int x = alongX ? m : n;
        const int y = alongX ? n : m;
        Mark(level, x, y, distance(x + 0.5, y + 0.5), hw, tone);
      }
    }
  }
  ++level.Strokes;
}
}

//------------------------------------------------------------------------------
vtkTonalArtMapSource::vtkTonalArtMapSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkTonalArtMapSource::~vtkTonalArtMapSource() = default;

//------------------------------------------------------------------------------
vtkImageData* vtkTonalArtMapSource::GetLevelImage(int level)
{
  return level >= 0 && level < static_cast<int>(this->Levels.size()) ? this->Levels[level].Get()
                                                                     : nullptr;
}

//------------------------------------------------------------------------------
double vtkTonalArtMapSource::GetToneCoverage(int level, int tone) const
{
  if (level < 0 || level >= static_cast<int>(this->ToneCoverage.size()) || tone < 0 ||
    tone >= static_cast<int>(this->ToneCoverage[level].size()))
  {
    return 0.0;
  }
  return this->ToneCoverage[level][tone];
}

//------------------------------------------------------------------------------
int vtkTonalArtMapSource::GetNumberOfStrokes(int level) const
{
  return level >= 0 && level < static_cast<int>(this->StrokeCounts.size())
    ? this->StrokeCounts[level]
    : 0;
}

//------------------------------------------------------------------------------
int vtkTonalArtMapSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int levels = std::max(1,
    std::min(this->NumberOfLevels, 1 + static_cast<int>(std::floor(std::log2(this->Size / 16.0)))));
  const int step = 1 << (levels - 1);
  const int size = std::max(step, (this->Size / step) * step);
  int extent[6] = { 0, size - 1, 0, size - 1, 0, 0 };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkTonalArtMapSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int nLevels = std::max(1,
    std::min(this->NumberOfLevels, 1 + static_cast<int>(std::floor(std::log2(this->Size / 16.0)))));
  const int step = 1 << (nLevels - 1);
  const int finest = std::max(step, (this->Size / step) * step);
  const int tones = this->NumberOfTones;
  const bool stipple = this->StrokeKind == Stipple;
  const double width = this->StrokeWidth;

  std::vector<Level> levels(nLevels);
  for (int l = 0; l < nLevels; ++l)
  {
    Level& level = levels[l];
    level.N = finest >> (nLevels - 1 - l);
    const std::size_t n = static_cast<std::size_t>(level.N) * level.N;
    level.Covered.assign(n, 0);
    level.Tone.assign(n, -1);
    level.Profile.assign(n, std::numeric_limits<float>::max());
  }
  this->ToneCoverage.assign(nLevels, std::vector<double>(tones, 1.0));

  Random random((static_cast<std::uint64_t>(this->Seed) << 20) ^ 0x7A11ull);
  const double angle0 = this->Angle * M_PI / 180.0;
  const int candidates = 6;
  // strokes tones: 0 .. tones - 2; the last tone fills the paper left
  for (int tone = 0; tone + 1 < tones; ++tone)
  {
    const double target = static_cast<double>(tone + 1) / tones;
    for (int l = 0; l < nLevels; ++l)
    {
      Level& level = levels[l];
      const double total = static_cast<double>(level.N) * level.N;
      // a generous bound on the strokes a level can take for this tone
      const double inkPerStroke = stipple
        ? M_PI * 0.25 * width * width
        : std::max(1.0, this->StrokeLength * levels[0].N * (level.N / levels[0].N) * width);
      const int maxStrokes = static_cast<int>(6.0 * total / inkPerStroke) + 16;
      int drawn = 0;
      int misses = 0;
      while (level.Count < target * total && drawn < maxStrokes && misses < 64)
      {
        Stroke best;
        double bestGain = -1.0;
        for (int c = 0; c < candidates * (1 + misses / 8); ++c)
        {
          Stroke s;
          // centred on paper where a few tries find some (dark tones have little left)
          double cx = random.Uniform();
          double cy = random.Uniform();
          for (int tries = 0; tries < 8 &&
               level.Covered[static_cast<std::size_t>(static_cast<int>(cy * level.N)) * level.N +
                 static_cast<int>(cx * level.N)];
               ++tries)
          {
            cx = random.Uniform();
            cy = random.Uniform();
          }
          if (stipple)
          {
            s.Points = 1;
            s.X[0] = cx;
            s.Y[0] = cy;
          }
          else
          {
            // one direction in light tones, crossing from the middle tone on
            const bool cross = tone >= tones / 2 && random.Uniform() < 0.5;
            const double a = angle0 + (cross ? M_PI / 2.0 : 0.0) + 0.06 * random.Signed();
            const double length = this->StrokeLength * (1.0 + 0.3 * random.Signed());
            const double bend = this->Curvature * random.Signed() * length;
            const double ux = std::cos(a);
            const double uy = std::sin(a);
            for (int p = 0; p < 5; ++p)
            {
              const double t = p / 4.0;
              const double along = (t - 0.5) * length;
              const double across = 4.0 * bend * t * (1.0 - t);
              s.X[p] = cx + along * ux - across * uy;
              s.Y[p] = cy + along * uy + across * ux;
            }
          }
          const double gain = Gain(s, level);
          if (gain > bestGain)
          {
            bestGain = gain;
            best = s;
          }
        }
        if (bestGain <= 0.0)
        {
          ++misses;
          continue;
        }
        misses = 0;
        // Praun's nesting: the stroke goes into this level and every finer one
        for (int m = l; m < nLevels; ++m)
        {
          Draw(best, levels[m], width, tone);
        }
        ++drawn;
      }
    }
    for (int l = 0; l < nLevels; ++l)
    {
      const double total = static_cast<double>(levels[l].N) * levels[l].N;
      this->ToneCoverage[l][tone] = levels[l].Count / total;
    }
  }

  // threshold maps: the texels of each tone ranked from the stroke centres outwards
  // between the coverage before and after the tone; the paper left by its distance to
  // ink (breadth-first, wrapping), up to just below white
  this->Levels.clear();
  this->StrokeCounts.clear();
  for (int l = 0; l < nLevels; ++l)
  {
    Level& level = levels[l];
    const int N = level.N;
    const std::size_t n = static_cast<std::size_t>(N) * N;
    std::vector<float> map(n, 1.0f);
    std::vector<std::vector<std::size_t>> byTone(tones);
    for (std::size_t i = 0; i < n; ++i)
    {
      byTone[level.Tone[i] >= 0 ? level.Tone[i] : tones - 1].push_back(i);
    }
    std::vector<int> steps(n, -1);
    std::vector<std::size_t> queue;
    queue.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      if (level.Covered[i])
      {
        steps[i] = 0;
        queue.push_back(i);
      }
    }
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const std::size_t i = queue[head];
      const int x = static_cast<int>(i % N);
      const int y = static_cast<int>(i / N);
      const int nx[4] = { (x + 1) % N, (x + N - 1) % N, x, x };
      const int ny[4] = { y, y, (y + 1) % N, (y + N - 1) % N };
      for (int k = 0; k < 4; ++k)
      {
        const std::size_t j = static_cast<std::size_t>(ny[k]) * N + nx[k];
        if (steps[j] < 0)
        {
          steps[j] = steps[i] + 1;
          queue.push_back(j);
        }
      }
    }
    double before = 0.0;
    for (int tone = 0; tone < tones; ++tone)
    {
      std::vector<std::size_t>& ids = byTone[tone];
      const double after =
        tone + 1 < tones ? before + static_cast<double>(ids.size()) / n : 1.0 - 1.0 / 255.0;
      if (tone + 1 < tones)
      {
        vtkHatching::SpreadByRank(
          ids, [&](std::size_t i) { return level.Profile[i]; }, before, after, map);
      }
      else
      {
        // ties within a ring broken by a hash of the texel, so any threshold inks its share
        auto key = [&](std::size_t i)
        {
          std::uint32_t h = static_cast<std::uint32_t>(i) * 2654435761u;
          h ^= h >> 15;
          return static_cast<double>(steps[i]) + 0.999 * (h & 0xFFFFF) / 1048576.0;
        };
        vtkHatching::SpreadByRank(ids, key, before, after, map);
      }
      before = after;
    }

    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetExtent(0, N - 1, 0, N - 1, 0, 0);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* scalars = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
    scalars->SetName("TonalArtMap");
    unsigned char* out = scalars->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i)
    {
      out[i] = static_cast<unsigned char>(std::lround(255.0f * map[i]));
    }
    this->Levels.push_back(image);
    this->StrokeCounts.push_back(level.Strokes);
  }

  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->ShallowCopy(this->Levels.back());
  return 1;
}

//------------------------------------------------------------------------------
void vtkTonalArtMapSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "NumberOfTones: " << this->NumberOfTones << "\n";
  os << indent << "StrokeKind: " << (this->StrokeKind == Stipple ? "Stipple" : "Hatching") << "\n";
  os << indent << "StrokeWidth: " << this->StrokeWidth << "\n";
  os << indent << "StrokeLength: " << this->StrokeLength << "\n";
  os << indent << "Curvature: " << this->Curvature << "\n";
  os << indent << "Angle: " << this->Angle << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
