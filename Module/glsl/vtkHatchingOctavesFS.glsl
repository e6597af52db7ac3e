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
#define HATCH_OCTAVE_MAX_EXTRA 6.0 // at most 2^6 more along the less compressed axis
// (flat inputs from the vertex shader's uniforms of the same names: see vtkHatchingToneFS)
flat in float hatchOctaveRateVSOutput;  // wanted pattern tiles per pixel
#define hatchOctaveRate hatchOctaveRateVSOutput
flat in float hatchOctaveShareVSOutput; // share of octave k + 1's strokes that octave k has
#define hatchOctaveShare hatchOctaveShareVSOutput
uniform float hatchOctaveTable[HATCH_OCTAVE_ROWS * HATCH_OCTAVE_COLUMNS];

#if defined(HATCH_OCTAVE_AXES)
in vec3 hatchPositionVSOutput; // model position (texture coordinates: the surface's metric)
#endif

// Octave k (x), blend f (y) and the extra octaves of each axis (zw) of pattern
// coordinates st, from their derivatives. The line screen goes by the change of st.y
// alone (across its lines; a stretch along them does not show). A 2D pattern follows
// its more compressed axis on screen (no moire); on a mesh's texture coordinates
// (HATCH_OCTAVE_AXES) the axis along which the coordinates change more slowly on the
// surface itself (a sphere's u near the poles) is drawn at 2^n times that frequency, n
// the rounded log2 of the ratio of |grad s| and |grad t| measured on the surface (with
// the model position's derivatives: the ratio does not depend on the view), so dots
// stay round and strokes keep their length instead of being stretched n octaves long.
// n does not change with the zoom or the view, so these still only blend octaves; it
// steps on fixed lines of the surface, where the finer side holds every stroke of the
// coarser one (integer multiples of a tile tile the same).
vec4 hatchOctaveOf(vec2 st)
{
  vec2 extra = vec2(0.0);
#if !defined(HATCH_OCTAVE_FIXED)
  vec2 dx = dFdx(st);
  vec2 dy = dFdy(st);
#if defined(HATCH_LINE_SCREEN)
  float rate = length(vec2(dx.y, dy.y));
#else
#if defined(HATCH_OCTAVE_AXES)
  // |grad s|^2 and |grad t|^2 on the surface, up to a common factor: a^T adj(G) a with
  // G the metric of the model position over the pixel grid and a = (da/dx, da/dy)
  vec3 px = dFdx(hatchPositionVSOutput);
  vec3 py = dFdy(hatchPositionVSOutput);
  vec3 G = vec3(dot(px, px), dot(px, py), dot(py, py));
  vec2 q = G.z * vec2(dx.x * dx.x, dx.y * dx.y) - 2.0 * G.y * vec2(dx.x * dy.x, dx.y * dy.y) +
    G.x * vec2(dy.x * dy.x, dy.y * dy.y);
  q = max(q, vec2(1e-30));
  extra = clamp(floor(0.5 * log2(vec2(q.y / q.x, q.x / q.y)) + 0.5), 0.0, HATCH_OCTAVE_MAX_EXTRA);
#endif
  // the screen frequencies of both axes, extra octaves included: the octave follows
  // the higher one
  vec2 rates = sqrt(dx * dx + dy * dy) * exp2(extra);
  float rate = max(rates.x, rates.y);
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
  return vec4(k, L - k, extra);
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

// Paper amount of one octave's value T at ink coverage a: hatchRamp, w wide in T: the
// pattern's change across one pixel (antialiased; the length of its gradient, so edges
// are one pixel wide in every direction) or 1/c.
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
  float paper = hatchRamp(T, a, w);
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
  vec4 o = hatchOctaveOf(st);
  float f = o.y;
#if defined(HATCH_LINE_SCREEN)
  float s = exp2(o.x);
  // every octave has a line at st.y = 0, so octave k + 1 holds octave k's lines
  float tk = abs(2.0 * fract(s * st.y + 0.5) - 1.0);
  float tk1 = abs(2.0 * fract(2.0 * s * st.y + 0.5) - 1.0);
#elif defined(HATCH_HALFTONE)
  vec2 s = exp2(o.x + o.zw);
  // texture screens: dots and crossings at integer points of every octave (texel x of
  // the tile holds u = x / 64, the dot centre is at u = 1/2)
  float tk = texture(hatchPattern, s * st + 0.5 + 0.5 / 64.0).r;
  float tk1 = texture(hatchPattern, 2.0 * s * st + 0.5 + 0.5 / 64.0).r;
#else
  vec2 s = exp2(o.x + o.zw);
  // level 0 of the stroke map, bilinear: its texture has MaxLevel 0 (vtkHatchingStyle),
  // so a derivative-based LOD could only pick level 0 with the same bilinear filter;
  // textureLod skips computing it (the same texels, fewer instructions on llvmpipe)
  float tk = textureLod(hatchPattern, s * st, 0.0).r;
  float tk1 = textureLod(hatchPattern, 2.0 * s * st, 0.0).r;
#endif
  float g = hatchOctaveCoverage(1.0 - I, f);
  // towards black octave k alone inks everything (the union of two antialiased octaves
  // leaves paper where both ramps overlap: 3% at I = 0), so I = 0 is solid ink
  float a0 = mix((1.0 - f * (1.0 - hatchOctaveShare)) * g, 1.0, smoothstep(0.99, 1.0, 1.0 - I));
  float pk = hatchOctaveThreshold(tk, a0);
  float pk1 = hatchOctaveThreshold(tk1, f * g);
  // ink where either octave is ink
  return pk * pk1;
}
