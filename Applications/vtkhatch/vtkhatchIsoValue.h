// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkhatchIsoValue.h
 * @brief The default isosurface value of a volume, from its histogram.
 *
 * The middle of the scalar range is a poor default for real scans: a few bright or dark
 * outlier voxels stretch the range, and the middle then lies where almost no voxel is,
 * so the isosurface is a handful of specks around the outliers. vtkhatch instead takes
 * Otsu's threshold (the split of the histogram into two classes with the largest
 * between-class variance) over the voxels that are neither outliers nor background:
 *
 *  - outliers: the histogram is taken over the range between the 0.1st and 99.9th
 *    percentiles, refined until that range spans enough bins;
 *  - background: the voxels in the lowest bin of that range (the zero padding of a
 *    skull-stripped scan, the air of a CT), which would otherwise pull the threshold
 *    to themselves.
 */
#ifndef vtkhatchIsoValue_h
#define vtkhatchIsoValue_h

#include <string>

class vtkImageData;

struct vtkhatchIsoValue
{
  /// the isosurface value
  double Value = 0.0;
  /// the range the threshold was looked for in (the percentiles)
  double Low = 0.0;
  double High = 0.0;
  /// share of the voxels left out as background
  double BackgroundShare = 0.0;
  /// share of the voxels outside [Low, High]
  double OutlierShare = 0.0;
};

/**
 * Otsu's threshold of the first component of the image's point scalars, ignoring the
 * outliers and the background. Returns false (and sets `why`) when the scalars are
 * missing, constant or not finite.
 */
bool vtkhatchOtsuIsoValue(vtkImageData* image, vtkhatchIsoValue& result, std::string& why);

#endif
