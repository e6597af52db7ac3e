// SPDX-License-Identifier: BSD-3-Clause
#include "vtkhatchPicture.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace
{
// a grey pixel whose 3x3 neighbourhood spans less than this (from ink 0 to paper 1) is
// part of a flat tone, not the rim of a stroke
constexpr double FlatSpan = 0.3;
}

bool vtkhatchParseColor(const std::string& text, double rgb[3])
{
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  const struct
  {
    const char* Name;
    double RGB[3];
  } names[] = { { "black", { 0.0, 0.0, 0.0 } }, { "white", { 1.0, 1.0, 1.0 } },
    { "sepia", { 0.44, 0.26, 0.08 } }, { "cream", { 1.0, 0.97, 0.88 } },
    { "navy", { 0.0, 0.0, 0.5 } } };
  for (const auto& n : names)
  {
    if (t == n.Name)
    {
      std::copy(n.RGB, n.RGB + 3, rgb);
      return true;
    }
  }
  if (t.size() == 7 && t[0] == '#')
  {
    for (int i = 0; i < 3; ++i)
    {
      rgb[i] = std::strtol(t.substr(1 + 2 * i, 2).c_str(), nullptr, 16) / 255.0;
    }
    return true;
  }
  return std::sscanf(t.c_str(), "%lf,%lf,%lf", rgb, rgb + 1, rgb + 2) == 3;
}

bool vtkhatchReadPicture(const std::string& file, const double ink[3], const double paper[3],
  vtkhatchPicture& picture, std::string& why)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(file.c_str()))
  {
    why = file + " is not a PNG file";
    return false;
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  auto pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int nc = pixels ? pixels->GetNumberOfComponents() : 0;
  if (nc < 3)
  {
    why = file + " is not an RGB picture";
    return false;
  }
  double axis[3], length2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    axis[c] = paper[c] - ink[c];
    length2 += axis[c] * axis[c];
  }
  if (length2 <= 0.0)
  {
    why = "the ink and paper colours are the same";
    return false;
  }
  picture.Width = dims[0];
  picture.Height = dims[1];
  const vtkIdType n = pixels->GetNumberOfTuples();
  picture.T.resize(n);
  picture.RGB.resize(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const unsigned char* p = pixels->GetPointer(i * nc);
    double t = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double v = p[c] / 255.0;
      picture.RGB[3 * i + c] = v;
      t += (v - ink[c]) * axis[c];
    }
    picture.T[i] = t / length2;
  }
  return true;
}

vtkhatchPictureMeasures vtkhatchMeasure(const vtkhatchPicture& picture)
{
  vtkhatchPictureMeasures m;
  const int w = picture.Width, h = picture.Height;
  const double n = static_cast<double>(w) * h;
  if (n <= 0)
  {
    return m;
  }
  auto at = [&](int x, int y) { return picture.T[static_cast<size_t>(y) * w + x]; };
  double dark = 0, ink = 0, paper = 0, grey = 0, rim = 0, edges = 0;
  double third[4] = { 0, 0, 0, 0 }; // top, bottom, left, right
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const double t = at(x, y);
      const bool isDark = t < 0.5;
      if (isDark)
      {
        ++dark;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
        third[0] += y >= 2 * h / 3 ? 1 : 0; // rows count from the bottom
        third[1] += y < h / 3 ? 1 : 0;
        third[2] += x < w / 3 ? 1 : 0;
        third[3] += x >= 2 * w / 3 ? 1 : 0;
      }
      if (t < 0.25)
      {
        ++ink;
        for (int c = 0; c < 3; ++c)
        {
          m.InkColor[c] += picture.RGB[3 * (static_cast<size_t>(y) * w + x) + c];
        }
      }
      else if (t > 0.75)
      {
        ++paper;
      }
      else
      {
        // grey on a stroke's rim lies between ink and paper pixels; grey of a flat
        // tone among pixels of nearly its own tone
        double lo = t, hi = t;
        for (int dy = -1; dy <= 1; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int nx = std::min(w - 1, std::max(0, x + dx));
            const int ny = std::min(h - 1, std::max(0, y + dy));
            lo = std::min(lo, at(nx, ny));
            hi = std::max(hi, at(nx, ny));
          }
        }
        grey += hi - lo < FlatSpan ? 1 : 0;
        rim += hi - lo < FlatSpan ? 0 : 1;
      }
      if (x + 1 < w && isDark != (at(x + 1, y) < 0.5))
      {
        ++edges;
      }
      if (y + 1 < h && isDark != (at(x, y + 1) < 0.5))
      {
        ++edges;
      }
    }
  }
  m.DarkShare = dark / n;
  m.InkShare = ink / n;
  m.PaperShare = paper / n;
  m.GreyShare = ink + grey + rim > 0 ? grey / (ink + grey + rim) : 0.0;
  m.Edges = dark > 0 ? edges / dark : 0.0;
  if (dark > 0)
  {
    m.Extent[0] = static_cast<double>(x0) / w;
    m.Extent[1] = static_cast<double>(x1 + 1) / w;
    m.Extent[2] = static_cast<double>(y0) / h;
    m.Extent[3] = static_cast<double>(y1 + 1) / h;
  }
  const double thirdArea = n / 3.0;
  m.Top = third[0] / thirdArea;
  m.Bottom = third[1] / thirdArea;
  m.Left = third[2] / thirdArea;
  m.Right = third[3] / thirdArea;
  for (int c = 0; c < 3; ++c)
  {
    m.InkColor[c] = ink > 0 ? m.InkColor[c] / ink : 0.0;
  }

  // structure tensor of the ink/paper image in 9x9 windows (central differences)
  double coherent = 0.0, energy = 0.0;
  double oneWay = 0.0, radial = 0.0;
  const double centre[2] = { 0.5 * (x0 + x1), 0.5 * (y0 + y1) };
  const double pi = 3.14159265358979323846;
  const int r = 4;
  for (int cy = r + 1; cy + r + 1 < h; cy += 2 * r + 1)
  {
    for (int cx = r + 1; cx + r + 1 < w; cx += 2 * r + 1)
    {
      double jxx = 0, jyy = 0, jxy = 0;
      for (int y = cy - r; y <= cy + r; ++y)
      {
        for (int x = cx - r; x <= cx + r; ++x)
        {
          const double gx = 0.5 * (at(x + 1, y) - at(x - 1, y));
          const double gy = 0.5 * (at(x, y + 1) - at(x, y - 1));
          jxx += gx * gx;
          jyy += gy * gy;
          jxy += gx * gy;
        }
      }
      const double spread = std::sqrt((jxx - jyy) * (jxx - jyy) + 4.0 * jxy * jxy);
      coherent += spread;
      energy += jxx + jyy;
      if (jxx + jyy > 1.0 && spread > 0.5 * (jxx + jyy))
      {
        // the dominant gradient's angle; the stroke runs across it
        const double gradient = 0.5 * std::atan2(2.0 * jxy, jxx - jyy);
        const double stroke = gradient + 0.5 * pi;
        const double out = std::atan2(cy - centre[1], cx - centre[0]);
        double off = std::fmod(std::fabs(stroke - out), pi); // lines: modulo a half-turn
        off = std::min(off, pi - off);
        oneWay += 1.0;
        radial += off <= 15.0 * pi / 180.0 ? 1.0 : 0.0;
      }
    }
  }
  m.Coherence = energy > 0 ? coherent / energy : 0.0;
  m.Radial = oneWay > 0 ? radial / oneWay : 0.0;
  return m;
}

std::string vtkhatchDescribe(const vtkhatchPictureMeasures& m)
{
  std::ostringstream s;
  s << "dark share " << m.DarkShare << ", ink " << m.InkShare << ", paper " << m.PaperShare
    << ", grey " << m.GreyShare << " of the non-paper, edges " << m.Edges
    << " per dark pixel, coherence " << m.Coherence << ", radial " << m.Radial << ", extent "
    << m.Extent[0] << ".." << m.Extent[1] << " x " << m.Extent[2] << ".." << m.Extent[3]
    << ", thirds top " << m.Top << " bottom " << m.Bottom << " left " << m.Left << " right "
    << m.Right << ", ink colour " << m.InkColor[0] << "," << m.InkColor[1] << "," << m.InkColor[2];
  return s.str();
}
