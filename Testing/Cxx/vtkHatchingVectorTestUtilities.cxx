// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingVectorTestUtilities.h"

#include "vtkHatchingTestUtilities.h"
#include "vtkHatchingVectorExporter.h"

#include "vtkImageData.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

namespace vtkHatchingVectorTest
{
namespace
{
double Ink(vtkUnsignedCharArray* rgb, vtkIdType i)
{
  const int n = rgb->GetNumberOfComponents();
  const unsigned char* p = rgb->GetPointer(i * n);
  return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

long FileSize(const std::string& path)
{
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  return file ? static_cast<long>(file.tellg()) : -1;
}
}

//------------------------------------------------------------------------------
bool HaveRasterizers()
{
  return std::string(VTKHATCHING_RSVG_CONVERT).find("NOTFOUND") == std::string::npos &&
    std::string(VTKHATCHING_PDFTOPPM).find("NOTFOUND") == std::string::npos;
}

//------------------------------------------------------------------------------
std::string TempPath(int argc, char* argv[], const std::string& name)
{
  char* dir =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string path = std::string(dir) + "/" + name;
  delete[] dir;
  return path;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> Rasterize(const std::string& path, int width, int height)
{
  const bool pdf = path.size() > 4 && path.substr(path.size() - 4) == ".pdf";
  const std::string png = path + ".png";
  std::remove(png.c_str());
  std::string command;
  if (pdf)
  {
    // pdftoppm appends .png to the prefix it is given
    command = std::string(VTKHATCHING_PDFTOPPM) + " -png -singlefile -scale-to-x " +
      std::to_string(width) + " -scale-to-y " + std::to_string(height) + " '" + path + "' '" +
      path + "'";
  }
  else
  {
    command = std::string(VTKHATCHING_RSVG_CONVERT) + " -w " + std::to_string(width) + " -h " +
      std::to_string(height) + " -o '" + png + "' '" + path + "'";
  }
  if (std::system(command.c_str()) != 0)
  {
    std::cerr << "failed: " << command << std::endl;
    return nullptr;
  }
  auto image = vtkHatchingTest::ReadPNG(png);
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!image || dims[0] != width || dims[1] != height)
  {
    std::cerr << "rasterized " << png << " is not " << width << " x " << height << std::endl;
    return nullptr;
  }
  return image;
}

//------------------------------------------------------------------------------
double InkIoU(vtkImageData* a, vtkImageData* b)
{
  auto* ra = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* rb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!ra || !rb || ra->GetNumberOfTuples() != rb->GetNumberOfTuples())
  {
    return 0.0;
  }
  long both = 0, either = 0;
  for (vtkIdType i = 0; i < ra->GetNumberOfTuples(); ++i)
  {
    const bool ia = Ink(ra, i) > 0.5;
    const bool ib = Ink(rb, i) > 0.5;
    both += ia && ib;
    either += ia || ib;
  }
  return either ? static_cast<double>(both) / either : 1.0;
}

//------------------------------------------------------------------------------
Result ExportAndCompare(vtkHatchingVectorExporter* exporter, vtkRenderWindow* window,
  const std::string& name, int argc, char* argv[])
{
  Result result;
  window->Render();
  auto gpu = vtkHatchingTest::Capture(window);
  const std::string path = TempPath(argc, argv, name);
  std::remove(path.c_str());
  exporter->SetRenderWindow(window);
  exporter->SetFileName(path.c_str());
  const auto start = std::chrono::steady_clock::now();
  exporter->Write();
  result.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.Written = exporter->GetWritten();
  result.Paths = exporter->GetNumberOfPaths();
  result.Bytes = FileSize(path);
  if (!result.Written || result.Bytes <= 0)
  {
    return result;
  }
  const int* size = window->GetSize();
  auto file = Rasterize(path, size[0], size[1]);
  if (!file)
  {
    return result;
  }
  vtkHatchingTest::Save(gpu, argc, argv, name + "-gpu");
  result.IoU = InkIoU(gpu, file);
  result.MeanInkDifference =
    std::abs(vtkHatchingTest::MeanInk(file) - vtkHatchingTest::MeanInk(gpu));
  return result;
}

//------------------------------------------------------------------------------
bool Faithful(vtkHatchingVectorExporter* exporter, vtkRenderWindow* window, const std::string& name,
  int argc, char* argv[], Result* out)
{
  const Result result = ExportAndCompare(exporter, window, name, argc, argv);
  std::cout << name << ": " << result.Paths << " paths, " << result.Bytes << " bytes, "
            << result.Seconds << " s, ink IoU " << result.IoU << ", mean ink difference "
            << result.MeanInkDifference << std::endl;
  if (out)
  {
    *out = result;
  }
  bool ok = vtkHatchingTest::Check(result.Written, name + " is written");
  ok &= vtkHatchingTest::Check(result.IoU >= 0.9,
    name + ": ink intersection over union " + vtkHatchingTest::Num(result.IoU) + " >= 0.9");
  ok &= vtkHatchingTest::Check(result.MeanInkDifference <= 0.02,
    name + ": mean ink difference " + vtkHatchingTest::Num(result.MeanInkDifference) + " <= 0.02");
  return ok;
}
}
