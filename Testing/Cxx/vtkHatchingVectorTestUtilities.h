// SPDX-License-Identifier: BSD-3-Clause
// Helpers of the vector export tests: export a window as SVG or PDF, rasterize the file
// with rsvg-convert or pdftoppm at the window's size, compare with the GPU picture.
#ifndef vtkHatchingVectorTestUtilities_h
#define vtkHatchingVectorTestUtilities_h

#include "vtkSmartPointer.h"

#include <string>

class vtkHatchingVectorExporter;
class vtkImageData;
class vtkRenderWindow;

namespace vtkHatchingVectorTest
{
/// What one export measured.
struct Result
{
  double IoU = 0.0;               ///< ink (ink > 0.5) intersection over union
  double MeanInkDifference = 1.0; ///< |mean ink of the file - mean ink of the GPU picture|
  double Seconds = 0.0;           ///< the exporter's Write()
  long Bytes = 0;                 ///< the file's size
  vtkIdType Paths = 0;
  bool Written = false;
};

/// Whether rsvg-convert and pdftoppm were found at configure time.
bool HaveRasterizers();

/// <temporary folder of the test (-T)>/<name>
std::string TempPath(int argc, char* argv[], const std::string& name);

/// Rasterize an SVG or PDF (by its extension) at width x height; null if it fails.
vtkSmartPointer<vtkImageData> Rasterize(const std::string& path, int width, int height);

/// Ink intersection over union of two pictures of equal size (ink = 1 - luminance > 0.5).
double InkIoU(vtkImageData* a, vtkImageData* b);

/**
 * Render `window`, export it with `exporter` (its settings kept, its file name set to
 * <temp>/<name>) and compare the rasterized file with the window's picture. The
 * rasterized file is saved as <temp>/<name>.png for a person to look at.
 */
Result ExportAndCompare(vtkHatchingVectorExporter* exporter, vtkRenderWindow* window,
  const std::string& name, int argc, char* argv[]);

/// ExportAndCompare(), then Check() IoU >= 0.9 and mean ink within 0.02; prints all.
bool Faithful(vtkHatchingVectorExporter* exporter, vtkRenderWindow* window, const std::string& name,
  int argc, char* argv[], Result* result = nullptr);
}

#endif
