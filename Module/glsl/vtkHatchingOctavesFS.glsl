// SPDX-License-Identifier: BSD-3-Clause
//
// Scale coherence by octave blending (Freudenberg's GLSL hatching, Praun's nesting).
// The pattern is drawn at a frequency 2^k times its own, k chosen from the screen-space
// derivative of the pattern coordinates so that one tile spans about the wanted number
// of pixels at any zoom, together with octave k + 1, weighted by the fractional part f
// of the octave: strokes keep their width on screen, stay on the surface, and the
// strokes of the next octave fade in between the old ones (no popping: at f = 1 only
// octave k + 1 is left, which is where the next octave starts).
//
// A pixel is ink where octave k is ink at coverage a or octave k + 1 at coverage b:
// a = (1 - f (1 - share)) g and b = f g, with g chosen so that the union inks the wanted
// coverage c = 1 - I. For the line screen (octave k + 1 holds octave k's lines as half
// of its own) g = c exactly; for the other patterns g comes from a table that the style
// measures on the pattern itself (vtkHatching::OctaveCoverageTable), which also takes
// in the bilinear filtering of the texels. Each octave is thresholded on its own, so
// the antialiased threshold sees smooth values and every edge stays about a pixel wide.
// The CPU twins are in vtkHatchingMath.h: keep both identical.

#define HATCH_OCTAVE_ROWS 9     // f = 0, 1/8, ..., 1
#define HATCH_OCTAVE_COLUMNS 17 // c = 0, 1/16, ..., 1
// (flat inputs from the vertex shader's uniforms of the same names: see vtkHatchingToneFS)
flat in float hatchOctaveRateVSOutput;  // wanted pattern tiles per pixel
#define hatchOctaveRate hatchOctaveRateVSOutput
flat in float hatchOctaveShareVSOutput; // share of octave k + 1's strokes that octave k has
#define hatchOctaveShare hatchOctaveShareVSOutput
uniform float hatchOctaveTable[HATCH_OCTAVE_ROWS * HATCH_OCTAVE_COLUMNS];

// octave k (floor) and blend f (fract) of pattern coordinates st, from their derivatives:
// the line screen by the change of st.y alone (across its lines; a stretch along them
// does not show), 2D patterns by their most compressed direction
vec2 hatchOctaveOf(vec2 st)
{
#if !defined(HATCH_OCTAVE_FIXED)
#if defined(HATCH_LINE_SCREEN)
  float rate = length(vec2(dFdx(st.y), dFdy(st.y)));
#else
  float rate = max(length(dFdx(st)), length(dFdy(st)));
#endif
  float L = clamp(log2(hatchOctaveRate / max(rate, 1e-12)), -40.0, 40.0);
#else
  float L = 0.0; // a lightmap without scale coherence: the pattern's own size
#endif
#if defined(HATCH_LIGHTMAP)
  L += hatchDetailShift; // issue illustration: coarser where the lightmap asks less detail
#endif
  // at (about) the wanted size, octave k alone: screen space, exact zooms
  float n = floor(L + 0.5);
  L = abs(L - n) < 1e-3 ? n : L;
  float k = floor(L);
  return vec2(k, L - k);
}

// g of the union at coverage c and blend f (bilinear in the table)
float hatchOctaveCoverage(float c, float f)
{
#if defined(HATCH_LINE_SCREEN)
  return c;
#else
  float x = clamp(f, 0.0, 1.0) * float(HATCH_OCTAVE_ROWS - 1);
  float y = clamp(c, 0.0, 1.0) * float(HATCH_OCTAVE_COLUMNS - 1);
  int j = int(min(floor(x), float(HATCH_OCTAVE_ROWS - 2)));
  int i = int(min(floor(y), float(HATCH_OCTAVE_COLUMNS - 2)));
  float a = x - float(j);
  float b = y - float(i);
  int r0 = j * HATCH_OCTAVE_COLUMNS + i;
  int r1 = r0 + HATCH_OCTAVE_COLUMNS;
  return mix(mix(hatchOctaveTable[r0], hatchOctaveTable[r0 + 1], b),
    mix(hatchOctaveTable[r1], hatchOctaveTable[r1 + 1], b), a);
#endif
}

// Paper amount of one octave's value T at ink coverage a. The ramp is w wide in T: the
// pattern's change across one pixel (antialiased; the length of its gradient, so edges
// are one pixel wide in every direction) or 1/c. Its mean ink is a only while the ramp
// lies inside [0,1]: near both ends it is moved so the ink stays a (none at a = 0, not
// the half-inked centre lines of a plain ramp; all at a = 1).
float hatchOctaveThreshold(float T, float a)
{
#if defined(HATCH_THRESHOLD_SEED)
  return hatchThresholdSeed(T, 1.0 - a, hatchSharpness);
#else
#if defined(HATCH_THRESHOLD_ANTIALIASED)
  float w = max(length(vec2(dFdx(T), dFdy(T))), 1e-4);
#else
  float w = 1.0 / hatchSharpness;
#endif
  float h = 0.5 * min(w, 1.0);
  float e = a;
  if (a < h)
  {
    e = sqrt(2.0 * h * 2.0 * max(a, 0.0)) - h;
  }
  else if (a > 1.0 - h)
  {
    e = 1.0 + h - sqrt(2.0 * h * 2.0 * max(1.0 - a, 0.0));
  }
  float paper = clamp(0.5 + (T - e) / w, 0.0, 1.0);
#if defined(HATCH_HALFTONE) && defined(HATCH_THRESHOLD_ANTIALIASED)
  // a screen finer than a pixel cannot be drawn: its box-filtered tone instead
  paper = mix(paper, 1.0 - a, smoothstep(0.5, 1.0, w));
#endif
  return paper;
#endif
}

// paper amount of the octave-blended pattern at st for intensity I
float hatchOctavePaper(vec2 st, float I)
{
  vec2 o = hatchOctaveOf(st);
  float s = exp2(o.x);
  float f = o.y;
#if defined(HATCH_LINE_SCREEN)
  // every octave has a line at st.y = 0, so octave k + 1 holds octave k's lines
  float tk = abs(2.0 * fract(s * st.y + 0.5) - 1.0);
  float tk1 = abs(2.0 * fract(2.0 * s * st.y + 0.5) - 1.0);
#elif defined(HATCH_HALFTONE)
  // texture screens: dots and crossings at integer points of every octave (texel x of
  // the tile holds u = x / 64, the dot centre is at u = 1/2)
  float tk = texture(hatchPattern, s * st + 0.5 + 0.5 / 64.0).r;
  float tk1 = texture(hatchPattern, 2.0 * s * st + 0.5 + 0.5 / 64.0).r;
#else
  // stroke maps are mipmapped: explicit derivatives, as the octave jumps between pixels
  vec2 dx = dFdx(st) * s;
  vec2 dy = dFdy(st) * s;
  float tk = textureGrad(hatchPattern, s * st, dx, dy).r;
  float tk1 = textureGrad(hatchPattern, 2.0 * s * st, 2.0 * dx, 2.0 * dy).r;
#endif
  float g = hatchOctaveCoverage(1.0 - I, f);
  float pk = hatchOctaveThreshold(tk, (1.0 - f * (1.0 - hatchOctaveShare)) * g);
  float pk1 = hatchOctaveThreshold(tk1, f * g);
  // ink where either octave is ink
  return pk * pk1;
}
