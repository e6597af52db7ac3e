// SPDX-License-Identifier: BSD-3-Clause
#include "vtkhatchIsoValue.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// percentiles that bound the voxels looked at: below and above them lie the outliers
constexpr double LowPercentile = 0.001;
constexpr double HighPercentile = 0.999;
// the fine passes that look for the percentiles, and the bins Otsu's method splits
constexpr int FineBins = 4096;
constexpr int OtsuBins = 256;

// Counts of the voxels in `bins` equal bins over [lo, hi) (over [lo, hi] with
// `includeHi`, for the top of the scalar range); voxels outside are not counted, so the
// counts below and above the range, known from the earlier passes, stay apart. A plain
// pass over the scalars: vtkhatch then needs no imaging-statistics module, which lean
// VTK builds (an OSMesa build for servers) leave out.
std::vector<double> Histogram(vtkImageData* image, double lo, double hi, int bins, bool includeHi)
{
  std::vector<double> h(bins, 0.0);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const double scale = bins / (hi - lo);
  const vtkIdType n = scalars->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = scalars->GetComponent(i, 0);
    if (!(v >= lo && (v < hi || (includeHi && v == hi))))
    {
      continue;
    }
    const int bin = std::min(bins - 1, static_cast<int>((v - lo) * scale));
    h[static_cast<std::size_t>(bin)] += 1.0;
  }
  return h;
}
}

bool vtkhatchOtsuIsoValue(vtkImageData* image, vtkhatchIsoValue& result, std::string& why)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    why = "the image has no point scalars";
    return false;
  }
  double range[2];
  scalars->GetRange(range, 0);
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]))
  {
    why = "the scalar range is not finite";
    return false;
  }
  if (!(range[1] > range[0]))
  {
    why = "the scalars are constant";
    return false;
  }
  const double all = static_cast<double>(image->GetNumberOfPoints());

  // the percentiles: each pass narrows [lo, hi] to the bins that hold them, until they
  // span enough bins to be resolved (a float scan with one voxel at 1e9 takes a few)
  double lo = range[0], hi = range[1];
  double below = 0.0, above = 0.0;
  for (int pass = 0; pass < 6; ++pass)
  {
    const std::vector<double> h = Histogram(image, lo, hi, FineBins, hi == range[1]);
    const double spacing = (hi - lo) / FineBins;
    int first = 0, last = FineBins - 1;
    double cumulative = below;
    for (int i = 0; i < FineBins; ++i)
    {
      if (cumulative + h[i] > LowPercentile * all)
      {
        first = i;
        break;
      }
      cumulative += h[i];
    }
    double newBelow = cumulative;
    cumulative = above;
    for (int i = FineBins - 1; i >= 0; --i)
    {
      if (cumulative + h[i] > (1.0 - HighPercentile) * all)
      {
        last = i;
        break;
      }
      cumulative += h[i];
    }
    const double newAbove = cumulative;
    if (last < first)
    {
      last = first;
    }
    const double newLo = lo + first * spacing, newHi = lo + (last + 1) * spacing;
    const bool resolved = last - first >= OtsuBins;
    below = newBelow;
    above = newAbove;
    lo = newLo;
    hi = newHi;
    if (resolved || !(hi - lo > 1e-12 * std::max(1.0, std::fabs(lo))))
    {
      break;
    }
  }
  // integer scans: whole values on bin edges are counted once
  if (!(hi > lo))
  {
    why = "all but the outliers have one value";
    return false;
  }

  const std::vector<double> h = Histogram(image, lo, hi, OtsuBins, hi == range[1]);
  const double spacing = (hi - lo) / OtsuBins;
  // the background: the lowest bin; Otsu's method looks at the others
  double weight = 0.0, moment = 0.0;
  for (int i = 1; i < OtsuBins; ++i)
  {
    weight += h[i];
    moment += i * h[i];
  }
  if (weight <= 0.0)
  {
    why = "every voxel but the outliers is background";
    return false;
  }
  int best = -1;
  double bestVariance = -1.0;
  double w0 = 0.0, m0 = 0.0;
  for (int k = 1; k < OtsuBins - 1; ++k)
  {
    w0 += h[k];
    m0 += k * h[k];
    const double w1 = weight - w0;
    if (w0 <= 0.0 || w1 <= 0.0)
    {
      continue;
    }
    const double d = m0 / w0 - (moment - m0) / w1;
    const double variance = w0 * w1 * d * d;
    if (variance > bestVariance)
    {
      bestVariance = variance;
      best = k;
    }
  }
  if (best >= 0)
  {
    result.Value = lo + (best + 1) * spacing; // the upper edge of the darker class
  }
  else
  {
    // one bin holds every voxel but the background: the surface between the two
    int only = 1;
    while (only < OtsuBins - 1 && h[only] <= 0.0)
    {
      ++only;
    }
    result.Value = lo + only * spacing;
  }
  result.Low = lo;
  result.High = hi;
  result.BackgroundShare = h[0] / all;
  result.OutlierShare = (below + above) / all;
  return true;
}
