// SPDX-License-Identifier: BSD-3-Clause
//
// The built-in stroke map, computed per pixel: cross-hatching of jittered strokes in two
// directions, nested across octaves, whose tone is exact by construction. It takes the
// place of a sampled stroke map's octave layers (vtkHatchingOctavesFS) where no map is
// set: llvmpipe spends far more time on a trilinear fetch than its instruction count
// says (Documentation/speed.md), and this costs arithmetic alone.
//
// Rows. Each direction has rows of strokes at integer v (v across them, u along them),
// counted at octave k + 1 (twice octave k's rows). A row i = m 2^e (m odd) was born e
// octaves coarser as row m there; its strokes are the ones it had at birth: segments
// 1/HATCH_CROSS_LENGTH of its birth rows long, each shifted across the row by a hash of
// (m, segment). So every octave holds the strokes of the coarser ones (Praun's nesting)
// and the picture at f -> 1 of octave k is that at f = 0 of octave k + 1: no popping
// (older rows have longer strokes: birth lengths double per octave).
//
// Tone. t is the distance from the stroke's centre line, wrapped within the row's cell
// (0 on it, 1 half a row away), so over a row t is uniform whatever the shift. Octave
// k's rows (even i) ink where t < 2 g x, g = 1 - f/2, the new rows where t < f x or
// where their old neighbours reach (2 - t < 2 g x): as the line screen's octaves
// (vtkHatchingOctavesFS), that union inks x of the rows. The two directions cross, so
// their ink is independent over the surface: paper (1 - x_a)(1 - x_b). Direction a alone
// grows to HATCH_CROSS_FIRST, then b to the same, then both together to black, which
// gives x_a and x_b for c = 1 - I; a pixel is ink where either direction is (the
// inkier of the two, each under the octave ramp's shape, hatchOctaveReach), and the
// tone is 1 - I (TestCoherenceMirror checks it against the CPU twin).
//
// The ramp is a pixel wide: t's change across the pixel from the vertices' frame where
// the octave level comes from it (vtkHatchingCrossWidthsVS; on curvature coordinates
// each axis's known rate), else from the screen derivatives of the pattern coordinates
// (continuous; the octave's scale is applied after), so stretched and grazing views stay
// sharp along either direction.
// The CPU twin is vtkHatching::CrossHatchPaper (vtkHatchingMath.h): keep both identical.

#define HATCH_CROSS_ROWS 28.0   // rows per tile and direction at octave k
#define HATCH_CROSS_LENGTH 0.15 // a stroke's length, in rows at its birth, is 1 / this
#define HATCH_CROSS_FIRST 0.2   // coverage of direction a's rows before b's start
#define HATCH_CROSS_JITTER 0.45 // the most a stroke is shifted across its row, in rows

// One direction's ink at its coverage x before the clamp to [0, 1], by its rows' t (0 on
// a stroke's centre line, 1 half a row away) and iw, the inverse of t's change across a
// pixel, for v across and u along the rows of octave k + 1, blend f (g2 = 2 - f);
// `salt` tells the directions' hashes apart, `jitter` is the most a stroke is shifted
// (HATCH_CROSS_JITTER, less towards the seams of curvature coordinates).
float hatchCrossRow(
  float v, float u, float f, float g2, float x, float iw, float salt, float jitter)
{
  float h = v + 0.5;
  float i = floor(h);
  // 2^e, the lowest set bit of i (row 0 taken as born 20 octaves coarser), and 2^-e
  // from its float's exponent
  int lsb = int(i) | 0x100000;
  lsb &= -lsb;
#if __VERSION__ >= 330 || defined(GL_ARB_shader_bit_encoding)
  float inv = intBitsToFloat(0x7f000000 - floatBitsToInt(float(lsb)));
#else
  float inv = 1.0 / float(lsb);
#endif
  float m = i * inv;
  // the stroke: its segment along the row at birth, rows' segments staggered by m
  float j = floor(u * (HATCH_CROSS_LENGTH * inv) + m * 0.618034);
  // its shift across the row: (j, m / 2) on Roberts' R2 lattice (the plastic number's
  // powers), which spreads neighbouring strokes' shifts evenly in one fract; a second,
  // nonlinear round of hashing lengthened the pixel's dependency chain by a tenth of the
  // pattern's time on llvmpipe and drew no visible difference (Documentation/speed.md)
  float n = fract(j * 0.7548776662 + m * 0.2849201455 + salt);
  // t from the wrapped distance d + 1/2 = (h - i) + shift (0 on the centre line, 1 half a
  // row away)
  float t = abs(2.0 * fract((h - i) + (n - 0.5) * jitter) - 1.0);
  // an old row inks t < 2 g x, a new one t < f x, or 2 - t < 2 g x where its old
  // neighbours reach it first: U = min(t / f, (2 - t) / 2g) is the second where
  // (2 - t) f < t (2 - f), that is where t > f
  bool old = lsb != 1;
  bool spill = !old && t > f;
  float a = x * (old || spill ? g2 : f);
  // the ink before its clamp, as the octave ramp's (hatchOctaveRampInverseWidth: a
  // stroke fading in starts from nothing)
  return hatchOctaveReach(a * iw) - (spill ? 2.0 - t : t) * iw;
}

// Each direction's coverage (x_a, x_b) at ink coverage c: a alone up to H, then b up to
// H, then both, each at 1 - sqrt(1 - c) (their ink is independent: paper
// (1 - xa)(1 - xb) = 1 - c). As minima and maxima, no comparisons: `both` is at most c,
// below H until c2 = 1 - (1 - H)^2 and above it after; convex, it lies below b's line
// (c - H) / (1 - H) between c2 and 1, where the two meet, and above it before c2.
vec2 hatchCrossCoverages(float c)
{
  const float H = HATCH_CROSS_FIRST;
  float both = 1.0 - sqrt(max(1.0 - c, 0.0));
  return vec2(min(c, max(H, both)), max(min((c - H) * (1.0 / (1.0 - H)), both), 0.0));
}

#if defined(HATCH_CROSS_VERTEX_WIDTHS)
// the ramps' widths from the vertices' frame (vtkHatchingCrossWidthsVS), to be scaled by
// (1 + f) / C
in vec2 hatchCrossWidthsVSOutput;
#endif

// paper amount of the computed cross-hatching at pattern coordinates st (one unit a
// tile), octave o (hatchOctaveOf), ink coverage c = 1 - I, iw the inverse of each
// direction's t's change across a pixel
float hatchCrossHatchPaperWidths(vec2 st, vec2 iw, vec4 o, float c)
{
  // the rows of octave k + 1 at +-45 degrees
  vec2 p = hatchOctaveScale(o) * (2.0 * HATCH_CROSS_ROWS * 0.70710678) * st;
  float va = p.x + p.y;
  float vb = p.y - p.x;
  float f = o.y;
  vec2 x = hatchCrossCoverages(c);
  float g2 = 2.0 - f;
  // ink where either direction inks
  float ink = max(hatchCrossRow(va, vb, f, g2, x.x, iw.x, 0.0, HATCH_CROSS_JITTER),
    hatchCrossRow(vb, -va, f, g2, x.y, iw.y, 0.5, HATCH_CROSS_JITTER));
  return (1.0 - clamp(ink, 0.0, 1.0)) * hatchOctaveBlack(c);
}

// the same at pattern coordinates whose screen derivatives are gx and gy
float hatchCrossHatchPaperGrad(vec2 st, vec2 gx, vec2 gy, vec4 o, float c)
{
#if defined(HATCH_THRESHOLD_ANTIALIASED)
  // the ramp a pixel wide: t's change across the pixel (2 per row), from the screen
  // derivatives gx, gy of the continuous coordinates (st; the octave's scale S steps
  // where the level does), its inverse from the squared lengths' bits
  // (hatchInverseSqrtBits): no square root, no division
  vec2 S = hatchOctaveScale(o) * (2.0 * HATCH_CROSS_ROWS * 0.70710678);
  vec2 dx = S * gx;
  vec2 dy = S * gy;
  vec2 ga = vec2(dx.x + dx.y, dy.x + dy.y);
  vec2 gb = vec2(dx.y - dx.x, dy.y - dy.x);
  // (a ramp at most t's whole range wide, as the octave ramp's)
  vec2 iw = max(0.5 * hatchInverseSqrtBits(max(vec2(dot(ga, ga), dot(gb, gb)), 2.5e-9)), 1.0);
#else
  vec2 iw = vec2(hatchSharpness); // the calibrated ramp, 1/c wide
#endif
  return hatchCrossHatchPaperWidths(st, iw, o, c);
}

// the same from st's own screen derivatives; `valid` drops a direction whose neighbour
// in the pixel quad sampled another projection (its difference is no slope)
float hatchCrossHatchPaper(vec2 st, vec4 o, float c, vec2 valid)
{
#if defined(HATCH_CROSS_VERTEX_WIDTHS)
  // the widths the vertices' frame gives (as the octave level): 2 2^k C |grad| per
  // direction is (2 wanted |grad(st.x +- st.y)| / max |grad st|) C / (1 + f), no
  // derivatives per pixel (about a tenth of the pattern's work)
  float scale = (1.0 + o.y) * (0.5 / (HATCH_CROSS_ROWS * 0.70710678));
#if defined(HATCH_LIGHTMAP)
  scale *= exp2(-hatchDetailShift); // coarser strokes: the level moved by the shift
#endif
  return hatchCrossHatchPaperWidths(st, max(hatchCrossWidthsVSOutput * scale, 1.0), o, c);
#else
  return hatchCrossHatchPaperGrad(st, dFdx(st) * valid.x, dFdy(st) * valid.y, o, c);
#endif
}

#if defined(HATCH_CROSS_ALIGNED)
// Rows per tile and direction at octave k along the axes: 32, so that from octave 0 on an
// even number of rows (2^(k + 1), old and new alternating) spans the line screen's
// period, 8 units, which the curvature coordinates' jumps across their seams are whole
// multiples of (vtkCurvatureStrokeCoordinates::Period): the rows are periodic and even
// there. The octave's level is scaled by 28 / 32 to keep the density of the other
// placements' HATCH_CROSS_ROWS on the screen.
#define HATCH_CROSS_AXIS_ROWS 32.0
#if defined(HATCH_CROSS_SEAMS)
// the share of the jitter left at the pixel: none on a seam of the coordinates (the
// jitter's hash of row and segment is neither even nor periodic, the rows are), all of it
// two line-screen periods away
in float hatchCrossJitterVSOutput;
#endif

// Along the coordinates' axes (curvature coordinates: strokes along the field and across
// it, as an illustrator follows the lines of curvature), each direction at the octave of
// the axis its rows cross: direction a's rows lie at constant st.y (strokes along st.x,
// drawn first), b's at constant st.x. At +-45 degrees both directions mix both axes and
// share the finer one's octave; here each is one axis's, so where the coordinates are
// stretched one way (a field that is not a gradient varies its spacing) each direction
// keeps its own spacing on screen, as two line screens would, instead of one drawing
// rows too far apart. Its level and ramp come from the vertices' frequency of its axis
// (hatchOctaveRatesOf) like the line screen's: the rows of octave k + 1 change by
// 4 HATCH_CROSS_ROWS 2^k per unit, their t by twice that, so the ramp's inverse width
// is (1 + f) hatchOctaveHalfTile / (2 HATCH_CROSS_ROWS), no derivatives.
float hatchCrossHatchPaperAligned(vec2 st, float c)
{
  const float density = HATCH_CROSS_AXIS_ROWS / HATCH_CROSS_ROWS;
  vec4 oa = hatchOctaveOfVertexRate(hatchOctaveRatesVSOutput.y * density, vec2(0.0));
  vec4 ob = hatchOctaveOfVertexRate(hatchOctaveRatesVSOutput.x * density, vec2(0.0));
  vec2 pa = (oa.x * (2.0 * HATCH_CROSS_AXIS_ROWS)) * st;
  vec2 pb = (ob.x * (2.0 * HATCH_CROSS_AXIS_ROWS)) * st;
  vec2 x = hatchCrossCoverages(c);
#if defined(HATCH_CROSS_SEAMS)
  float jitter = HATCH_CROSS_JITTER * hatchCrossJitterVSOutput;
#else
  float jitter = HATCH_CROSS_JITTER;
#endif
#if defined(HATCH_THRESHOLD_ANTIALIASED)
  // (the level scaled by 1 / density: the same inverse width as at HATCH_CROSS_ROWS)
  vec2 iw = vec2(1.0 + oa.y, 1.0 + ob.y) * (hatchOctaveHalfTile * (0.5 / HATCH_CROSS_ROWS));
#if defined(HATCH_LIGHTMAP)
  iw *= exp2(-hatchDetailShift); // coarser strokes: the level moved by the shift
#endif
  iw = max(iw, 1.0);
#else
  vec2 iw = vec2(hatchSharpness); // the calibrated ramp, 1/c wide
#endif
  float ink = max(hatchCrossRow(pa.y, pa.x, oa.y, 2.0 - oa.y, x.x, iw.x, 0.0, jitter),
    hatchCrossRow(pb.x, -pb.y, ob.y, 2.0 - ob.y, x.y, iw.y, 0.5, jitter));
  return (1.0 - clamp(ink, 0.0, 1.0)) * hatchOctaveBlack(c);
}
#endif
