// SPDX-License-Identifier: BSD-3-Clause
#include "vtkStrokeMapSource.h"

#include "vtkHatchingMath.h"

#include "vtkDataArray.h"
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
#include <numeric>

vtkStandardNewMacro(vtkStrokeMapSource);

namespace
{
/// SplitMix64: small, fast and the same on every platform (unlike std:: distributions).
class Random
{
public:
  explicit Random(std::uint64_t seed)
    : State(seed)
  {
  }
  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// uniform in [0,1)
  double Uniform() { return static_cast<double>(this->Next() >> 11) * (1.0 / 9007199254740992.0); }
  /// uniform in [-1,1)
  double Signed() { return 2.0 * this->Uniform() - 1.0; }

private:
  std::uint64_t State;
};

int Gcd(int a, int b)
{
  a = std::abs(a);
  b = std::abs(b);
  while (b)
  {
    const int t = a % b;
    a = b;
    b = t;
  }
  return a;
}

/**
 * A family of closed parallel lines on the size x size torus: direction (p, q) with
 * gcd 1 closes after size * |(p,q)| and its passes lie size / |(p,q)| apart; `count`
 * evenly offset copies make the spacing size / (count |(p,q)|).
 */
struct LineFamily
{
  int P = 1;
  int Q = 0;
  int Count = 1;
  double Angle = 0.0;
  double Spacing = 1.0;
};

LineFamily ChooseFamily(double angleDeg, double spacing, int size)
{
  LineFamily best;
  double bestScore = 1e300;
  const int limit = std::max(1, static_cast<int>(std::ceil(size / spacing)));
  const double want = std::fmod(std::fmod(angleDeg, 180.0) + 180.0, 180.0);
  for (int p = -limit; p <= limit; ++p)
  {
    for (int q = 0; q <= limit; ++q)
    {
      if ((p == 0 && q == 0) || Gcd(p, q) != 1 || (q == 0 && p < 0))
      {
        continue;
      }
      const double length = std::sqrt(static_cast<double>(p * p + q * q));
      if (length > size / spacing + 1e-9)
      {
        continue;
      }
      const int count = std::max(1, static_cast<int>(std::lround(size / (spacing * length))));
      const double actualSpacing = size / (count * length);
      double angle = std::atan2(static_cast<double>(q), static_cast<double>(p)) * 180.0 / M_PI;
      angle = std::fmod(angle + 180.0, 180.0);
      double dAngle = std::abs(angle - want);
      dAngle = std::min(dAngle, 180.0 - dAngle);
      const double score = dAngle + 20.0 * std::abs(actualSpacing - spacing) / spacing;
      if (score < bestScore)
      {
        bestScore = score;
        best.P = p;
        best.Q = q;
        best.Count = count;
        best.Angle = angle;
        best.Spacing = actualSpacing;
      }
    }
  }
  return best;
}

/// Antialiased coverage of a tapered segment a-b with half width `halfWidth`.
void DrawStroke(std::vector<float>& coverage, std::vector<float>& profile, int size, double ax,
  double ay, double bx, double by, double halfWidth, double taper, double margin)
{
  // the profile is measured up to `margin` texels around the stroke, so the paper
  // between strokes knows how far it is from ink
  const double reach = halfWidth + 1.0 + margin;
  const double minX = std::min(ax, bx) - reach;
  const double maxX = std::max(ax, bx) + reach;
  const double minY = std::min(ay, by) - reach;
  const double maxY = std::max(ay, by) + reach;
  const double dx = bx - ax;
  const double dy = by - ay;
  const double len2 = std::max(dx * dx + dy * dy, 1e-12);
  for (int y = static_cast<int>(std::floor(minY)); y <= static_cast<int>(std::ceil(maxY)); ++y)
  {
    const int wy = ((y % size) + size) % size;
    for (int x = static_cast<int>(std::floor(minX)); x <= static_cast<int>(std::ceil(maxX)); ++x)
    {
      const double px = x + 0.5 - ax;
      const double py = y + 0.5 - ay;
      const double t = std::min(1.0, std::max(0.0, (px * dx + py * dy) / len2));
      const double ex = px - t * dx;
      const double ey = py - t * dy;
      const double d = std::sqrt(ex * ex + ey * ey);
      // pen pressure: full width in the middle, thinner towards both ends
      const double along = 1.0 - std::pow(std::abs(2.0 * t - 1.0), 4.0);
      const double hw = halfWidth * (1.0 - taper + taper * along);
      const float c = static_cast<float>(std::min(1.0, std::max(0.0, hw - d + 0.5)));
      const std::size_t i = static_cast<std::size_t>(wy) * size + ((x % size) + size) % size;
      coverage[i] = std::max(coverage[i], c);
      // where the stroke's ink appears first: its centre line, then outwards
      profile[i] = std::min(profile[i], static_cast<float>(d / std::max(hw, 1e-6)));
    }
  }
}
}

//------------------------------------------------------------------------------
vtkStrokeMapSource::vtkStrokeMapSource()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkStrokeMapSource::~vtkStrokeMapSource() = default;

//------------------------------------------------------------------------------
int vtkStrokeMapSource::AddLayer(
  double angle, double spacing, double width, double jitter, double phase)
{
  if (!std::isfinite(angle) || !std::isfinite(spacing) || !std::isfinite(width) ||
    !std::isfinite(jitter) || !std::isfinite(phase) || spacing <= 0.0 || width <= 0.0 ||
    width >= spacing || spacing > this->Size)
  {
    vtkErrorMacro("Layer not added: angle "
      << angle << ", spacing " << spacing << ", width " << width
      << " (spacing and width must be finite and positive, width below spacing, spacing at "
         "most the map size "
      << this->Size << ").");
    return -1;
  }
  Layer layer;
  layer.Angle = angle;
  layer.Spacing = spacing;
  layer.Width = width;
  layer.Jitter = std::min(1.0, std::max(0.0, jitter));
  layer.Phase = phase - std::floor(phase);
  this->Layers.push_back(layer);
  this->Modified();
  return static_cast<int>(this->Layers.size()) - 1;
}

//------------------------------------------------------------------------------
void vtkStrokeMapSource::RemoveAllLayers()
{
  if (!this->Layers.empty())
  {
    this->Layers.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkStrokeMapSource::GetLayerLevel(int layer) const
{
  return layer >= 0 && layer < static_cast<int>(this->Levels.size()) ? this->Levels[layer] : 1.0;
}

double vtkStrokeMapSource::GetLayerCoverage(int layer) const
{
  return layer >= 0 && layer < static_cast<int>(this->Coverage.size()) ? this->Coverage[layer]
                                                                       : 0.0;
}

double vtkStrokeMapSource::GetLayerActualAngle(int layer) const
{
  return layer >= 0 && layer < static_cast<int>(this->ActualAngles.size())
    ? this->ActualAngles[layer]
    : 0.0;
}

double vtkStrokeMapSource::GetLayerActualSpacing(int layer) const
{
  return layer >= 0 && layer < static_cast<int>(this->ActualSpacings.size())
    ? this->ActualSpacings[layer]
    : 0.0;
}

//------------------------------------------------------------------------------
int vtkStrokeMapSource::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    return 1;
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkStrokeMapSource::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int extent[6] = { 0, this->Size - 1, 0, this->Size - 1, 0, 0 };
  if (inputVector[0]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      int in[6];
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), in);
      if (in[1] >= in[0] && in[3] >= in[2])
      {
        extent[1] = in[1] - in[0];
        extent[3] = in[3] - in[2];
      }
    }
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkStrokeMapSource::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // every layer is needed whole, whatever part of the map is asked for
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(i);
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      int whole[6];
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkStrokeMapSource::DrawLayer(int index, const Layer& layer, int size,
  std::vector<float>& coverage, std::vector<float>& profile)
{
  const LineFamily family = ChooseFamily(layer.Angle, layer.Spacing, size);
  this->ActualAngles.push_back(family.Angle);
  this->ActualSpacings.push_back(family.Spacing);

  Random random(
    (static_cast<std::uint64_t>(this->Seed) << 32) ^ (0x51ED2701ull * (index + 1)) ^ 0xA5A5ull);
  const double length = std::sqrt(static_cast<double>(family.P * family.P + family.Q * family.Q));
  const double ux = family.P / length;
  const double uy = family.Q / length;
  const double nx = -uy;
  const double ny = ux;
  const double loopLength = size * length;
  const double passGap = size / length;
  const double jitter = layer.Jitter;
  // pieces of unbroken lines stay below half the map so wrapping is unambiguous
  const double maxPiece = 0.45 * size;
  const bool unbroken = this->StrokeLength <= 0.0;
  const double meanLength = unbroken ? maxPiece : std::min(this->StrokeLength, maxPiece);
  const double halfWidth = 0.5 * layer.Width;

  for (int j = 0; j < family.Count; ++j)
  {
    const double offset = (j + layer.Phase) * passGap / family.Count;
    const double ox = offset * nx;
    const double oy = offset * ny;
    double t = random.Uniform() * meanLength;
    const double end = t + loopLength;
    while (t < end - 1.0)
    {
      double strokeLength =
        unbroken ? meanLength : meanLength * (1.0 + 0.6 * jitter * random.Signed());
      strokeLength = std::min(strokeLength, end - t);
      const double gap = unbroken ? 0.0 : layer.Width * (0.8 + 1.5 * jitter * random.Uniform());
      if (!unbroken && strokeLength + gap > end - t)
      {
        // the last stroke of the loop must not overlap the first
        strokeLength = end - t - gap;
      }
      if (strokeLength > layer.Width)
      {
        // position, angle and width vary a little per stroke, as a hand would
        const double shift = 0.12 * jitter * layer.Spacing * random.Signed();
        const double tilt = 0.03 * jitter * random.Signed();
        const double width = halfWidth * (1.0 + 0.25 * jitter * random.Signed());
        const double cx = ox + shift * nx + (t + 0.5 * strokeLength) * ux;
        const double cy = oy + shift * ny + (t + 0.5 * strokeLength) * uy;
        const double dx = (ux - tilt * uy) * 0.5 * strokeLength;
        const double dy = (uy + tilt * ux) * 0.5 * strokeLength;
        // wrap the centre into the tile; DrawStroke wraps the pixels
        const double wx = cx - size * std::floor(cx / size);
        const double wy = cy - size * std::floor(cy / size);
        DrawStroke(coverage, profile, size, wx - dx, wy - dy, wx + dx, wy + dy, width,
          unbroken ? 0.0 : 0.5 * jitter + 0.1, 0.5 * layer.Spacing);
      }
      t += strokeLength + gap;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkStrokeMapSource::ReadInputLayers(
  vtkInformationVector* inputs, std::vector<std::vector<float>>& coverage, int& width, int& height)
{
  const int n = inputs->GetNumberOfInformationObjects();
  bool warnedColor = false;
  for (int i = 0; i < n; ++i)
  {
    vtkImageData* image = vtkImageData::GetData(inputs, i);
    vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
    int dims[3] = { 0, 0, 0 };
    if (image)
    {
      image->GetDimensions(dims);
    }
    if (!scalars || dims[0] < 1 || dims[1] < 1 ||
      scalars->GetNumberOfTuples() < static_cast<vtkIdType>(dims[0]) * dims[1])
    {
      vtkErrorMacro("Layer image " << i << " is empty (missing or unreadable file?).");
      return false;
    }
    if (dims[2] != 1)
    {
      vtkErrorMacro("Layer image " << i << " is not 2D (" << dims[0] << "x" << dims[1] << "x"
                                   << dims[2] << ").");
      return false;
    }
    if (dims[0] < 4 || dims[1] < 4)
    {
      vtkErrorMacro("Layer image " << i << " is only " << dims[0] << "x" << dims[1]
                                   << " texels (missing or unreadable file?).");
      return false;
    }
    if (i == 0)
    {
      width = dims[0];
      height = dims[1];
    }
    else if (dims[0] != width || dims[1] != height)
    {
      vtkErrorMacro("Layer image " << i << " is " << dims[0] << "x" << dims[1] << " but layer 0 is "
                                   << width << "x" << height
                                   << ": all layers must have the same size.");
      return false;
    }
    const int comps = scalars->GetNumberOfComponents();
    if (comps != 1 && comps != 3 && comps != 4 && comps != 2)
    {
      vtkErrorMacro("Layer image " << i << " has " << comps << " components.");
      return false;
    }
    if (comps >= 3 && !warnedColor)
    {
      vtkWarningMacro("Layer image " << i
                                     << " is in colour; it is converted to luminance (alpha "
                                        "and other channels are ignored).");
      warnedColor = true;
    }
    double scale = 1.0;
    double shift = 0.0;
    const int type = scalars->GetDataType();
    if (type != VTK_FLOAT && type != VTK_DOUBLE)
    {
      shift = -scalars->GetDataTypeMin();
      scale = 1.0 / (scalars->GetDataTypeMax() - scalars->GetDataTypeMin());
    }
    std::vector<float> layer(static_cast<std::size_t>(width) * height);
    for (vtkIdType p = 0; p < static_cast<vtkIdType>(layer.size()); ++p)
    {
      double value;
      if (comps >= 3)
      {
        value = 0.2126 * scalars->GetComponent(p, 0) + 0.7152 * scalars->GetComponent(p, 1) +
          0.0722 * scalars->GetComponent(p, 2);
      }
      else
      {
        value = scalars->GetComponent(p, 0);
      }
      value = (value + shift) * scale;
      layer[static_cast<std::size_t>(p)] =
        static_cast<float>(1.0 - std::min(1.0, std::max(0.0, std::isfinite(value) ? value : 1.0)));
    }
    coverage.push_back(std::move(layer));
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkStrokeMapSource::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Levels.clear();
  this->Coverage.clear();
  this->ActualAngles.clear();
  this->ActualSpacings.clear();

  std::vector<std::vector<float>> coverage;
  std::vector<std::vector<float>> profiles; // procedural layers only
  int width = this->Size;
  int height = this->Size;
  if (inputVector[0]->GetNumberOfInformationObjects() > 0)
  {
    if (!this->ReadInputLayers(inputVector[0], coverage, width, height))
    {
      vtkErrorMacro("Using procedural layers instead of the layer images.");
      coverage.clear();
      width = height = this->Size;
    }
  }

  if (coverage.empty())
  {
    std::vector<Layer> layers = this->Layers;
    if (layers.empty())
    {
      // default: cross-hatching, each direction then its interleaved second pass
      layers = { { 45.0, 8.0, 1.5, 0.35, 0.0 }, { -45.0, 8.0, 1.5, 0.35, 0.0 },
        { 45.0, 8.0, 1.5, 0.35, 0.5 }, { -45.0, 8.0, 1.5, 0.35, 0.5 } };
    }
    width = height = this->Size;
    for (std::size_t k = 0; k < layers.size(); ++k)
    {
      coverage.emplace_back(static_cast<std::size_t>(width) * height, 0.0f);
      profiles.emplace_back(static_cast<std::size_t>(width) * height, 1e9f);
      this->DrawLayer(static_cast<int>(k), layers[k], width, coverage.back(), profiles.back());
    }
  }

  // cumulative coverage of layers 0..k sets the grey level of layer k
  std::vector<float> cumulative;
  std::vector<float> drawn(coverage[0].size(), 0.0f);
  for (const std::vector<float>& layer : coverage)
  {
    double sum = 0.0;
    for (std::size_t i = 0; i < drawn.size(); ++i)
    {
      drawn[i] = std::max(drawn[i], layer[i]);
      sum += drawn[i];
    }
    cumulative.push_back(static_cast<float>(sum / drawn.size()));
  }
  std::vector<float> map;
  if (this->Composition == Growing && !profiles.empty())
  {
    // texel-exact coverage: a texel belongs to the strokes whose half width reaches it
    map = vtkHatching::CompositeGrowingLayers(profiles, width, height, true, &cumulative);
    // a layer starts where the previous one is complete
    float before = 0.0f;
    for (float c : cumulative)
    {
      this->Levels.push_back(before);
      before = std::max(before, c);
    }
  }
  else
  {
    const std::vector<float> levels = vtkHatching::LayerLevels(cumulative);
    map = vtkHatching::CompositeLayers(coverage, levels);
    this->Levels.assign(levels.begin(), levels.end());
  }
  this->Coverage.assign(cumulative.begin(), cumulative.end());

  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkUnsignedCharArray* scalars =
    vtkUnsignedCharArray::SafeDownCast(output->GetPointData()->GetScalars());
  scalars->SetName("StrokeMap");
  unsigned char* out = scalars->GetPointer(0);
  for (std::size_t i = 0; i < map.size(); ++i)
  {
    out[i] =
      static_cast<unsigned char>(std::lround(255.0f * std::min(1.0f, std::max(0.0f, map[i]))));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkStrokeMapSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "StrokeLength: " << this->StrokeLength << "\n";
  os << indent << "Composition: " << (this->Composition == Growing ? "Growing" : "Flat") << "\n";
  os << indent << "Layers: " << this->Layers.size() << "\n";
  for (std::size_t k = 0; k < this->Layers.size(); ++k)
  {
    const Layer& l = this->Layers[k];
    os << indent.GetNextIndent() << k << ": angle " << l.Angle << ", spacing " << l.Spacing
       << ", width " << l.Width << ", jitter " << l.Jitter << ", phase " << l.Phase << "\n";
  }
}
