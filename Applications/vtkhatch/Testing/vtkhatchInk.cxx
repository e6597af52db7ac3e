// SPDX-License-Identifier: BSD-3-Clause
// Checks a PNG that vtkhatch wrote: its size, a dark share in the range given, and that
// it is a drawing in strokes (vtkhatchPicture.h): ink and paper with little flat grey,
// and ink/paper edges every few pixels, not a flat tone or a solid blot.
// Independent of vtkhatch's own summary line.
//
//   vtkhatchInk <file.png> <width> <height> <min dark share> <max dark share>
//               [--ink COLOR] [--paper COLOR] [--min-extent F] [--lit-from-upper-left]
//               [--min-radial F]
//
// --min-extent: the dark pixels must span at least that share of the width and height.
// --lit-from-upper-left: the top third lighter than the bottom one, the left third
// lighter than the right one (dark shares, by 0.02 or more).
// --min-radial: at least that share of the windows with strokes running one way have
// them within 15 degrees of radial (vtkhatchPicture.h: Radial), as on a torus seen
// along its axis with strokes around its tube.
// Exit 0 when the picture passes, 1 when it does not, 2 for a bad command line.
#include "vtkhatchPicture.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
// flat grey over the non-paper pixels: hatching has at most 0.01, the same scenes
// smoothly shaded 0.14 (the brain's folds) to 0.57 (a sphere)
constexpr double MaxGrey = 0.05;
// edges per dark pixel: strokes 1 to 6 pixels wide change between ink and paper 0.35
// to 2 times per dark pixel; a smoothly shaded sphere's dark side, or a solid disc of
// radius 120 pixels, 0.02 to 0.05 times
constexpr double MinEdges = 0.15;
}

int main(int argc, char* argv[])
{
  if (argc < 6)
  {
    std::cerr << "usage: vtkhatchInk <file.png> <width> <height> <min> <max> [--ink C] "
                 "[--paper C] [--min-extent F] [--lit-from-upper-left] [--min-radial F]"
              << std::endl;
    return 2;
  }
  double ink[3] = { 0, 0, 0 }, paper[3] = { 1, 1, 1 };
  double minExtent = 0.0;
  double minRadial = 0.0;
  bool upperLeft = false;
  for (int i = 6; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--lit-from-upper-left")
    {
      upperLeft = true;
      continue;
    }
    if (i + 1 >= argc)
    {
      std::cerr << "vtkhatchInk: " << arg << " needs a value" << std::endl;
      return 2;
    }
    const std::string value = argv[++i];
    if ((arg == "--ink" && vtkhatchParseColor(value, ink)) ||
      (arg == "--paper" && vtkhatchParseColor(value, paper)))
    {
      continue;
    }
    if (arg == "--min-extent")
    {
      minExtent = std::atof(value.c_str());
      continue;
    }
    if (arg == "--min-radial")
    {
      minRadial = std::atof(value.c_str());
      continue;
    }
    std::cerr << "vtkhatchInk: bad argument " << arg << " " << value << std::endl;
    return 2;
  }
  vtkhatchPicture picture;
  std::string why;
  if (!vtkhatchReadPicture(argv[1], ink, paper, picture, why))
  {
    std::cerr << "vtkhatchInk: " << why << std::endl;
    return 1;
  }
  if (picture.Width != std::atoi(argv[2]) || picture.Height != std::atoi(argv[3]))
  {
    std::cerr << "vtkhatchInk: " << argv[1] << " is " << picture.Width << "x" << picture.Height
              << ", expected " << argv[2] << "x" << argv[3] << std::endl;
    return 1;
  }
  const vtkhatchPictureMeasures m = vtkhatchMeasure(picture);
  const double lo = std::atof(argv[4]), hi = std::atof(argv[5]);
  std::cout << "vtkhatchInk: " << argv[1] << ": " << picture.Width << "x" << picture.Height << ", "
            << vtkhatchDescribe(m) << std::endl;
  std::string failed;
  if (m.DarkShare < lo || m.DarkShare > hi)
  {
    failed += " dark share outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "];";
  }
  if (m.PaperShare <= 0.0)
  {
    failed += " no paper left;";
  }
  if (m.GreyShare > MaxGrey)
  {
    failed += " more grey than " + std::to_string(MaxGrey) +
      " of the non-paper pixels (a flat tone, not strokes);";
  }
  if (m.Edges < MinEdges)
  {
    failed += " fewer ink/paper edges than " + std::to_string(MinEdges) +
      " per dark pixel (a blot, not strokes);";
  }
  if (m.Extent[1] - m.Extent[0] < minExtent || m.Extent[3] - m.Extent[2] < minExtent)
  {
    failed += " the ink spans less than " + std::to_string(minExtent) + " of the picture;";
  }
  if (upperLeft && !(m.Top + 0.02 <= m.Bottom && m.Left + 0.02 <= m.Right))
  {
    failed += " not lit from the upper left (the top and left thirds are not lighter);";
  }
  if (m.Radial < minRadial)
  {
    failed += " fewer strokes than " + std::to_string(minRadial) +
      " of the one-way windows run radially (within 15 degrees);";
  }
  if (!failed.empty())
  {
    std::cerr << "vtkhatchInk: " << argv[1] << " fails:" << failed << std::endl;
    return 1;
  }
  return 0;
}
