// SPDX-License-Identifier: BSD-3-Clause
// Compares a picture vtkhatch drew with an option against the one drawn without it and
// checks the difference the option must make (measures of vtkhatchPicture.h):
//
//   vtkhatchCompare <with.png> <without.png> <expectation> [--ink C] [--paper C]
//
// expectations:
//   pattern       the stroke pattern changes: the coherence differs by 0.1 or more
//   hue           the ink pixels take the --ink colour (within 0.15 in each channel)
//                 where the picture without the option had neutral ink
//   darker-top, darker-bottom, darker-left, darker-right
//                 that third of the picture is darker than the opposite one by 0.05
//                 (dark share) with the option, and not darker without it
//   silhouette    the dark pixels' extent changes its aspect (width over height) by a
//                 factor of 1.5 or more
//   coarser       fewer ink/paper edges per dark pixel: at most 0.75 times those without
//   finer         more ink/paper edges per dark pixel: at least 1.33 times those without
//   more-ink      a larger dark share (by 0.005)
//   adds-ink      pixels turn from paper to ink (0.1% of the picture or more) and
//                 hardly any the other way (at most a quarter as many): lines drawn
//                 over an otherwise unchanged drawing
//   restroked     the same tone drawn with other strokes: 1% of the pixels or more turn
//                 to ink and as many to paper, the dark shares within a fifth
//   same-outline  the dark pixels span the same extent (within 1% of the picture)
// --ink and --paper are the colours of the picture with the option; the one without is
// black on white. Exit 0 when the difference is there, 1 when not, 2 for bad use.
#include "vtkhatchPicture.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: vtkhatchCompare <with.png> <without.png> <expectation> [--ink C] "
                 "[--paper C]"
              << std::endl;
    return 2;
  }
  double ink[3] = { 0, 0, 0 }, paper[3] = { 1, 1, 1 };
  for (int i = 4; i + 1 < argc; i += 2)
  {
    const std::string arg = argv[i];
    if (!((arg == "--ink" && vtkhatchParseColor(argv[i + 1], ink)) ||
          (arg == "--paper" && vtkhatchParseColor(argv[i + 1], paper))))
    {
      std::cerr << "vtkhatchCompare: bad argument " << arg << std::endl;
      return 2;
    }
  }
  const double black[3] = { 0, 0, 0 }, white[3] = { 1, 1, 1 };
  vtkhatchPicture with, without;
  std::string why;
  if (!vtkhatchReadPicture(argv[1], ink, paper, with, why) ||
    !vtkhatchReadPicture(argv[2], black, white, without, why))
  {
    std::cerr << "vtkhatchCompare: " << why << std::endl;
    return 1;
  }
  const vtkhatchPictureMeasures a = vtkhatchMeasure(with), b = vtkhatchMeasure(without);
  std::cout << "vtkhatchCompare: with the option:    " << vtkhatchDescribe(a) << "\n"
            << "vtkhatchCompare: without the option: " << vtkhatchDescribe(b) << std::endl;
  const std::string expect = argv[3];
  bool ok = false;
  std::string what;
  if (expect == "pattern")
  {
    ok = std::fabs(a.Coherence - b.Coherence) >= 0.1;
    what = "coherence " + std::to_string(a.Coherence) + " against " + std::to_string(b.Coherence);
  }
  else if (expect == "hue")
  {
    double off = 0.0, neutral = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      off = std::max(off, std::fabs(a.InkColor[c] - ink[c]));
      neutral = std::max(neutral, std::fabs(b.InkColor[c] - b.InkColor[(c + 1) % 3]));
    }
    ok = off <= 0.15 && neutral <= 0.05 && a.InkShare > 0.0;
    what = "ink colour off the --ink colour by " + std::to_string(off) +
      ", without: channels apart by " + std::to_string(neutral);
  }
  else if (expect.compare(0, 7, "darker-") == 0)
  {
    auto pick = [&](const vtkhatchPictureMeasures& m, bool opposite)
    {
      const std::string side = expect.substr(7);
      if (side == "top")
        return opposite ? m.Bottom : m.Top;
      if (side == "bottom")
        return opposite ? m.Top : m.Bottom;
      if (side == "left")
        return opposite ? m.Right : m.Left;
      return opposite ? m.Left : m.Right;
    };
    const double withGap = pick(a, false) - pick(a, true);
    const double withoutGap = pick(b, false) - pick(b, true);
    ok = withGap >= 0.05 && withoutGap <= 0.0;
    what = expect.substr(7) + " third darker than the opposite by " + std::to_string(withGap) +
      ", without the option by " + std::to_string(withoutGap);
  }
  else if (expect == "silhouette")
  {
    auto aspect = [](const vtkhatchPictureMeasures& m)
    { return (m.Extent[1] - m.Extent[0]) / std::max(1e-6, m.Extent[3] - m.Extent[2]); };
    const double ratio = aspect(a) / std::max(1e-6, aspect(b));
    ok = ratio >= 1.5 || ratio <= 1.0 / 1.5;
    what = "aspect of the dark pixels " + std::to_string(aspect(a)) + " against " +
      std::to_string(aspect(b));
  }
  else if (expect == "coarser")
  {
    ok = b.Edges > 0.0 && a.Edges <= 0.75 * b.Edges;
    what =
      "edges per dark pixel " + std::to_string(a.Edges) + " against " + std::to_string(b.Edges);
  }
  else if (expect == "finer")
  {
    ok = a.Edges >= 1.33 * b.Edges && b.Edges > 0.0;
    what =
      "edges per dark pixel " + std::to_string(a.Edges) + " against " + std::to_string(b.Edges);
  }
  else if (expect == "adds-ink")
  {
    double added = 0.0, removed = 0.0;
    const size_t n = std::min(with.T.size(), without.T.size());
    for (size_t i = 0; i < n; ++i)
    {
      added += with.T[i] < 0.5 && without.T[i] >= 0.5 ? 1 : 0;
      removed += with.T[i] >= 0.5 && without.T[i] < 0.5 ? 1 : 0;
    }
    added /= std::max<size_t>(n, 1);
    removed /= std::max<size_t>(n, 1);
    ok = with.T.size() == without.T.size() && added >= 0.001 && removed <= 0.25 * added;
    what =
      "pixels turned to ink " + std::to_string(added) + ", to paper " + std::to_string(removed);
  }
  else if (expect == "restroked")
  {
    double added = 0.0, removed = 0.0;
    const size_t n = std::min(with.T.size(), without.T.size());
    for (size_t i = 0; i < n; ++i)
    {
      added += with.T[i] < 0.5 && without.T[i] >= 0.5 ? 1 : 0;
      removed += with.T[i] >= 0.5 && without.T[i] < 0.5 ? 1 : 0;
    }
    added /= std::max<size_t>(n, 1);
    removed /= std::max<size_t>(n, 1);
    ok = with.T.size() == without.T.size() && added >= 0.01 && removed >= 0.01 &&
      std::fabs(a.DarkShare - b.DarkShare) <= 0.2 * b.DarkShare;
    what = "pixels turned to ink " + std::to_string(added) + ", to paper " +
      std::to_string(removed) + ", dark share " + std::to_string(a.DarkShare) + " against " +
      std::to_string(b.DarkShare);
  }
  else if (expect == "same-outline")
  {
    double off = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      off = std::max(off, std::fabs(a.Extent[i] - b.Extent[i]));
    }
    ok = off <= 0.01 && a.DarkShare > 0.0;
    what = "extents apart by " + std::to_string(off);
  }
  else if (expect == "more-ink")
  {
    ok = a.DarkShare >= b.DarkShare + 0.005;
    what = "dark share " + std::to_string(a.DarkShare) + " against " + std::to_string(b.DarkShare);
  }
  else
  {
    std::cerr << "vtkhatchCompare: unknown expectation " << expect << std::endl;
    return 2;
  }
  std::cout << "vtkhatchCompare: " << expect << ": " << what << (ok ? ": as expected" : "")
            << std::endl;
  if (!ok)
  {
    std::cerr << "vtkhatchCompare: the option does not make the " << expect
              << " difference: " << what << std::endl;
  }
  return ok ? 0 : 1;
}
