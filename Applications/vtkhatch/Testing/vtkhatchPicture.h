// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkhatchPicture.h
 * @brief Measures of a hatched picture that the vtkhatch tests check.
 *
 * A pen-and-ink drawing is ink and paper: each pixel is placed on the line from the ink
 * colour (0) to the paper colour (1). Pixels below 1/4 are ink, above 3/4 paper, the
 * rest grey (antialiased stroke edges, or a flat tone where hatching failed). The
 * measures tell strokes from a flat tone or a solid blot:
 *
 *  - GreyShare: flat grey pixels (grey among neighbours of nearly their own tone, not
 *    the rim of a stroke between ink and paper) over all pixels that are not paper: a
 *    smoothly shaded surface is mostly flat grey, hatching has next to none;
 *  - Edges: the ink/paper changes between neighbouring pixels, per dark pixel (strokes a
 *    few pixels wide change every few pixels; a solid blot only at its rim);
 *  - Coherence: how much the strokes in a neighbourhood run one way (the structure
 *    tensor of 9x9 windows, weighted by their contrast): 1 for parallel lines, low for
 *    dots or crossing strokes;
 *  - Radial: of the 9x9 windows whose strokes run one way (window coherence above 0.5),
 *    the share whose stroke direction (across the dominant gradient) lies within 15
 *    degrees of the line from the centre of the dark pixels' extent: near 1 for strokes
 *    drawn around the tube of a torus seen along its axis, about 1/6 for parallel
 *    strokes;
 *  - the extent of the dark pixels, the dark share of each third of the picture, and the
 *    mean colour of the ink pixels.
 */
#ifndef vtkhatchPicture_h
#define vtkhatchPicture_h

#include <string>
#include <vector>

struct vtkhatchPicture
{
  int Width = 0;
  int Height = 0;
  /// the pixels' position from ink (0) to paper (1), row by row from the bottom
  std::vector<double> T;
  /// RGB in [0, 1], row by row from the bottom
  std::vector<double> RGB;
};

struct vtkhatchPictureMeasures
{
  double DarkShare = 0.0;  // t < 1/2, of all pixels
  double InkShare = 0.0;   // t < 1/4
  double PaperShare = 0.0; // t > 3/4
  double GreyShare = 0.0;  // flat grey, of the pixels that are not paper
  double Edges = 0.0;      // ink/paper changes per dark pixel
  double Coherence = 0.0;
  double Radial = 0.0;
  double Extent[4] = { 0, 0, 0, 0 }; // dark pixels: x from, x to, y from, y to, in [0, 1]
  double Top = 0.0, Bottom = 0.0, Left = 0.0, Right = 0.0; // dark shares of the thirds
  double InkColor[3] = { 0, 0, 0 };                        // mean colour of the ink pixels
};

/// Reads a PNG; false (and `why`) when it cannot.
bool vtkhatchReadPicture(const std::string& file, const double ink[3], const double paper[3],
  vtkhatchPicture& picture, std::string& why);

vtkhatchPictureMeasures vtkhatchMeasure(const vtkhatchPicture& picture);

/// Parses black, white, navy, cream, sepia, #rrggbb or r,g,b in [0, 1].
bool vtkhatchParseColor(const std::string& text, double rgb[3]);

/// The measures as one line of name=value pairs.
std::string vtkhatchDescribe(const vtkhatchPictureMeasures& m);

#endif
