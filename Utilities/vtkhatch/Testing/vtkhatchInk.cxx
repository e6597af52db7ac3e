// SPDX-License-Identifier: BSD-3-Clause
// Checks a PNG that vtkhatch wrote: its size, and that it holds ink on paper, i.e.
// that the share of dark pixels (luminance below one half) and of light pixels lie in
// the ranges given. Independent of vtkhatch's own summary line.
//
//   vtkhatchInk <file.png> <width> <height> <min dark share> <max dark share>
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 6)
  {
    std::cerr << "usage: vtkhatchInk <file.png> <width> <height> <min> <max>" << std::endl;
    return 2;
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(argv[1]))
  {
    std::cerr << "vtkhatchInk: " << argv[1] << " is not a PNG file" << std::endl;
    return 1;
  }
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != std::atoi(argv[2]) || dims[1] != std::atoi(argv[3]))
  {
    std::cerr << "vtkhatchInk: " << argv[1] << " is " << dims[0] << "x" << dims[1] << ", expected "
              << argv[2] << "x" << argv[3] << std::endl;
    return 1;
  }
  auto pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int nc = pixels ? pixels->GetNumberOfComponents() : 0;
  if (nc < 3)
  {
    std::cerr << "vtkhatchInk: " << argv[1] << " is not an RGB picture" << std::endl;
    return 1;
  }
  const vtkIdType n = pixels->GetNumberOfTuples();
  vtkIdType dark = 0, light = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const unsigned char* p = pixels->GetPointer(i * nc);
    const double y = (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
    dark += y < 0.5 ? 1 : 0;
    light += y >= 0.5 ? 1 : 0;
  }
  const double share = static_cast<double>(dark) / n;
  const double lo = std::atof(argv[4]), hi = std::atof(argv[5]);
  std::cout << "vtkhatchInk: " << argv[1] << ": " << dims[0] << "x" << dims[1] << ", dark share "
            << share << " (expected " << lo << " to " << hi << ")" << std::endl;
  if (share < lo || share > hi || light == 0)
  {
    std::cerr << "vtkhatchInk: " << argv[1] << ": dark share " << share << " outside [" << lo
              << ", " << hi << "]" << (light == 0 ? " and no paper left" : "") << std::endl;
    return 1;
  }
  return 0;
}
