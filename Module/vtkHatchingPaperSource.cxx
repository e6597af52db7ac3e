// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingPaperSource.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

vtkStandardNewMacro(vtkHatchingPaperSource);

namespace
{
// a small deterministic generator (the same numbers on every platform)
struct Random
{
  std::uint64_t State;
  explicit Random(std::uint64_t seed)
    : State(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull)
  {
  }
  double Next()
  {
    this->State ^= this->State >> 12;
    this->State ^= this->State << 25;
    this->State ^= this->State >> 27;
    return static_cast<double>((this->State * 0x2545F4914F6CDD1Dull) >> 11) / 9007199254740992.0;
  }
};
}

//------------------------------------------------------------------------------
vtkHatchingPaperSource::vtkHatchingPaperSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkHatchingPaperSource::~vtkHatchingPaperSource() = default;

//------------------------------------------------------------------------------
int vtkHatchingPaperSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  int extent[6] = { 0, this->Size - 1, 0, this->Size - 1, 0, 0 };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkHatchingPaperSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int n = this->Size;
  Random random(this->Seed);
  std::vector<double> grain(static_cast<std::size_t>(n) * n, 0.0);

  // value noise over octaves; each lattice divides the tile, so it wraps
  int cells = std::max(1, n / std::max(1, std::min(this->GrainSize, n)));
  double amplitude = 1.0;
  double total = 0.0;
  for (; cells <= n && amplitude > 0.1; cells *= 2, amplitude *= 0.55)
  {
    std::vector<double> lattice(static_cast<std::size_t>(cells) * cells);
    for (double& v : lattice)
    {
      v = random.Next();
    }
    const double step = static_cast<double>(cells) / n;
    for (int y = 0; y < n; ++y)
    {
      const double fy = (y + 0.5) * step;
      const int y0 = static_cast<int>(std::floor(fy));
      double ty = fy - y0;
      ty = ty * ty * (3.0 - 2.0 * ty);
      for (int x = 0; x < n; ++x)
      {
        const double fx = (x + 0.5) * step;
        const int x0 = static_cast<int>(std::floor(fx));
        double tx = fx - x0;
        tx = tx * tx * (3.0 - 2.0 * tx);
        auto at = [&](int i, int j)
        { return lattice[static_cast<std::size_t>(j % cells) * cells + (i % cells)]; };
        const double a = at(x0, y0) + tx * (at(x0 + 1, y0) - at(x0, y0));
        const double b = at(x0, y0 + 1) + tx * (at(x0 + 1, y0 + 1) - at(x0, y0 + 1));
        grain[static_cast<std::size_t>(y) * n + x] += amplitude * (a + ty * (b - a));
      }
    }
    total += amplitude;
  }
  for (double& v : grain)
  {
    v /= total;
  }
  // stretch to [0,1]: valleys 1, high points 0
  const auto range = std::minmax_element(grain.begin(), grain.end());
  const double lo = *range.first;
  const double span = std::max(1e-9, *range.second - lo);
  for (double& v : grain)
  {
    v = (v - lo) / span;
  }
  // fibres: short, faint, slightly darker straight segments, wrapped
  for (int f = 0; f < this->NumberOfFibres; ++f)
  {
    const double x = random.Next() * n;
    const double y = random.Next() * n;
    const double angle = random.Next() * M_PI;
    const double length = (0.1 + 0.2 * random.Next()) * n;
    const double depth = 0.25 + 0.25 * random.Next();
    const int steps = static_cast<int>(length * 2.0);
    for (int s = 0; s < steps; ++s)
    {
      const double t = s * 0.5;
      const int px = ((static_cast<int>(std::floor(x + t * std::cos(angle))) % n) + n) % n;
      const int py = ((static_cast<int>(std::floor(y + t * std::sin(angle))) % n) + n) % n;
      double& v = grain[static_cast<std::size_t>(py) * n + px];
      v = std::min(1.0, std::max(v, depth + 0.5 * v));
    }
  }

  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->SetExtent(0, n - 1, 0, n - 1, 0, 0);
  output->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* texels = static_cast<unsigned char*>(output->GetScalarPointer());
  for (std::size_t i = 0; i < grain.size(); ++i)
  {
    const double lum = 1.0 - this->Contrast * grain[i];
    for (int c = 0; c < 3; ++c)
    {
      const double v = std::min(1.0, std::max(0.0, lum * this->Color[c]));
      texels[3 * i + c] = static_cast<unsigned char>(std::lround(v * 255.0));
    }
  }
  output->GetPointData()->GetScalars()->SetName("Paper");
  return 1;
}

//------------------------------------------------------------------------------
void vtkHatchingPaperSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "GrainSize: " << this->GrainSize << "\n";
  os << indent << "Contrast: " << this->Contrast << "\n";
  os << indent << "NumberOfFibres: " << this->NumberOfFibres << "\n";
  os << indent << "Color: (" << this->Color[0] << ", " << this->Color[1] << ", " << this->Color[2]
     << ")\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
