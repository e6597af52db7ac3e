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
// coverage c = 1 - I; that is where the union value min(T_k / (1 - f (1 - share)),
// T_k+1 / f) is below g, so a pixel thresholds that one value. For the line screen
// (octave k + 1 holds octave k's lines as half of its own) g = c exactly, and the value
// is computed from the two octaves' triangle waves. For a sampled
// pattern that union is precomputed (vtkHatching::OctaveLayers): a 3D texture whose
// layer j holds, for f = j / 8, min(T_k / (1 - f (1 - share)), T_k+1 / f), equalized
// over the layer so that its threshold at c inks c (bilinear filtering included), so a
// pixel costs one trilinear fetch and one threshold instead of two fetches, two
// thresholds and a table of g (a tonal art map still reads the table's row f = 0,
// the filtered pattern's tone correction).
// The CPU twins are in vtkHatchingMath.h: keep both identical.

#define HATCH_OCTAVE_ROWS 9     // f = 0, 1/8, ..., 1
#define HATCH_OCTAVE_COLUMNS 17 // c = 0, 1/16, ..., 1
#define HATCH_OCTAVE_MAX_EXTRA 6.0 // at most 2^6 more along the less compressed axis
// (flat inputs from the vertex shader's uniforms of the same names: see vtkHatchingToneFS)
#if defined(HATCH_UNIFORM_CONSTANTS)
uniform float hatchOctaveRate;
uniform float hatchOctaveShare;
#define hatchOctaveHalfTile (0.5 / hatchOctaveRate)
#else
flat in float hatchOctaveRateVSOutput;  // wanted pattern tiles per pixel
#define hatchOctaveRate hatchOctaveRateVSOutput
flat in float hatchOctaveShareVSOutput; // share of octave k + 1's strokes that octave k has
#define hatchOctaveShare hatchOctaveShareVSOutput
flat in float hatchOctaveHalfTileVSOutput; // 1 / (2 hatchOctaveRate), the vertex shader's
#define hatchOctaveHalfTile hatchOctaveHalfTileVSOutput
#endif
#if defined(HATCH_OCTAVE_LAYERS)
// the octave layers (vtkHatching::OctaveLayers): layer j, at blend f = j / (rows - 1),
// the union of octaves k and k + 1 as one value whose threshold at c inks c
uniform sampler3D hatchOctaveLayers;
#else
uniform float hatchOctaveTable[HATCH_OCTAVE_ROWS * HATCH_OCTAVE_COLUMNS];
#endif

#if defined(HATCH_OCTAVE_AXES)
// log2(|grad st.y| / |grad st.x|) along the surface, per vertex (vtkHatching::OctaveAxes)
in float hatchOctaveAxesVSOutput;
#endif
#if defined(HATCH_OCTAVE_VERTEX_LEVEL)
// the screen frequencies of st.x and st.y over the wanted one at the vertices, over the
// clip w there (vtkHatchingOctaveLevelVS), interpolated with perspective: the linear
// value over w^2 times the pixel's w
in vec2 hatchOctaveRatesVSOutput;
#endif

// The screen frequency that picks the octave, of pattern coordinates whose screen
// derivatives are dx and dy (dFdx(st), dFdy(st), or what the triplanar mode shares among
// its projections), and the extra octaves of each axis. The line screen goes by the
// change of st.y alone (across its lines; a stretch along them does not show). A 2D
// pattern follows its more compressed axis on screen (no moire); on a mesh's texture
// coordinates (HATCH_OCTAVE_AXES) the axis along which the coordinates change more
// slowly on the surface itself (a sphere's u near the poles) is drawn at 2^n times that
// frequency, n the rounded log2 of the ratio of |grad s| and |grad t| measured on the
// surface (per triangle from its positions, averaged per vertex by the mapper: the
// ratio does not depend on the view), so dots stay round and strokes keep their length
// instead of being stretched n octaves long. n does not change with the zoom or the
// view, so these still only blend octaves; it steps on fixed lines of the surface (where
// the interpolated ratio crosses a half octave), where the finer side holds every stroke
// of the coarser one (integer multiples of a tile tile the same).
// Returned squared (at least 1e-24): its octave is taken from its float's bits
// (hatchOctaveOf), no square root per axis and no division per pixel.
float hatchOctaveSquaredRateOf(vec2 dx, vec2 dy, out vec2 extra)
{
  extra = vec2(0.0);
#if defined(HATCH_LINE_SCREEN)
  return max(dx.y * dx.y + dy.y * dy.y, 1e-24);
#else
#if defined(HATCH_OCTAVE_AXES)
  // the axis whose coordinate changes more slowly along the surface gets the rounded
  // log2 of the ratio as extra octaves (the other none)
  float axes = hatchOctaveAxesVSOutput;
  extra = clamp(floor(vec2(axes, -axes) + 0.5), 0.0, HATCH_OCTAVE_MAX_EXTRA);
  // the screen frequencies of both axes squared, extra octaves included (4^n of an
  // integer n in [0, 6] by a shift: exp2 is a polynomial on llvmpipe): the octave
  // follows the higher
  vec2 squared = (dx * dx + dy * dy) * vec2(ivec2(1) << ivec2(2.0 * extra));
#else
  vec2 squared = dx * dx + dy * dy;
#endif
  return max(max(squared.x, squared.y), 1e-24);
#endif
}

// The octave of level L = log2(q), q > 0 the pattern's scale: 2^k (x) for k = floor(L),
// the blend f = L - k (y), and the extra octaves (zw). L is taken as q's exponent plus
// its mantissa (exact at powers of two and linear in between, continuous and monotonic
// as the exact logarithm; twin vtkHatching::OctaveLog2), so 2^k is q's float with its
// mantissa cleared and f the mantissa: no logarithm, floor or power per pixel (llvmpipe
// evaluates log2 and exp2 as polynomials). The float bits are core in GLSL 3.30,
// ARB_shader_bit_encoding before it (the composer enables the extension).
// Where L is a sum or a difference of such logarithms the caller adds or subtracts the
// floats' bits (2^23 (L + 127) is a positive float's bits) and hands them here: no
// division or square root per pixel either (hatchOctaveOf).
#if __VERSION__ >= 330 || defined(GL_ARB_shader_bit_encoding)
vec4 hatchOctaveSplitBits(int bits, vec2 extra)
{
#if defined(HATCH_LIGHTMAP)
  // coarser where the lightmap asks less detail: L + shift
  bits += int(hatchDetailShift * 8388608.0);
#endif
  // (no snap to whole octaves: the picture at f -> 1 of octave k is octave k + 1's at
  // f = 0, so where L rounds either way the picture is the same; L kept within the
  // floats, 2^-127 <= 2^k <= 2^126, whatever the rates)
  bits = clamp(bits, 0, 0x7effffff);
  return vec4(intBitsToFloat(bits & 0x7f800000),
    intBitsToFloat((bits & 0x007fffff) | 0x3f800000) - 1.0, extra);
}
#endif

vec4 hatchOctaveSplit(float q, vec2 extra)
{
#if __VERSION__ >= 330 || defined(GL_ARB_shader_bit_encoding)
  return hatchOctaveSplitBits(floatBitsToInt(q), extra);
#else
#if defined(HATCH_LIGHTMAP)
  q *= exp2(hatchDetailShift); // coarser where the lightmap asks less detail
#endif
  float s = exp2(floor(log2(max(q, 1e-30)))); // (q may underflow to 0, as the bits allow)
  return vec4(s, q / s - 1.0, extra);
#endif
}

#if defined(HATCH_OCTAVE_VERTEX_LEVEL)
// The octave of one of the vertices' frequencies (hatchOctaveRatesOf, interpolated over
// the triangle): the pattern's scale is gl_FragCoord.w over it. (Its level as the
// difference of the two floats' bits, L(w) - L(rate), saves the division but errs by up
// to twice as much and differently with the depth: a plane of two triangles in
// perspective then drew its near strokes 17% sparser than the same plane finely
// tessellated, against 15% with the division; TestCoherencePerspective.)
vec4 hatchOctaveOfVertexRate(float rate, vec2 extra)
{
  return hatchOctaveSplit(gl_FragCoord.w / max(rate, 1e-30), extra);
}

// The octave from the vertices' frequencies of st.x and st.y (hatchOctaveRatesOf,
// interpolated over the triangle): the line screen goes by st.y's, a 2D pattern by the
// finer of the two (the larger), the extra octaves of an axis multiplying its frequency
// as in hatchOctaveSquaredRateOf.
vec4 hatchOctaveOfVertices()
{
  vec2 rates = hatchOctaveRatesVSOutput;
  vec2 extra = vec2(0.0);
#if defined(HATCH_LINE_SCREEN)
  float rate = rates.y;
#else
#if defined(HATCH_OCTAVE_AXES)
  float axes = hatchOctaveAxesVSOutput;
  extra = clamp(floor(vec2(axes, -axes) + 0.5), 0.0, HATCH_OCTAVE_MAX_EXTRA);
  rates *= vec2(ivec2(1) << ivec2(extra));
#endif
  float rate = max(rates.x, rates.y);
#endif
  return hatchOctaveOfVertexRate(rate, extra);
}
#endif

// the octave of pattern coordinates whose screen derivatives are dx and dy
vec4 hatchOctaveOf(vec2 dx, vec2 dy)
{
  vec2 extra;
  float squared = hatchOctaveSquaredRateOf(dx, dy, extra);
#if !defined(HATCH_OCTAVE_FIXED)
  // q = hatchOctaveRate / sqrt(squared): L = L(hatchOctaveRate) - L(squared) / 2, whose
  // bits are the rate's plus 63.5 2^23 minus half the squared rate's (twin
  // vtkHatching::OctaveOf; a huge or zero rate gives an octave far off, never a
  // non-finite one)
#if __VERSION__ >= 330 || defined(GL_ARB_shader_bit_encoding)
  return hatchOctaveSplitBits(
    floatBitsToInt(hatchOctaveRate) + 0x1fc00000 - (floatBitsToInt(squared) >> 1), extra);
#else
  return hatchOctaveSplit(hatchOctaveRate * inversesqrt(squared), extra);
#endif
#else
  return hatchOctaveSplit(1.0, extra); // a lightmap without scale coherence: own size
#endif
}

// g of the union at coverage c and blend f (bilinear in the table)
float hatchOctaveCoverage(float c, float f)
{
#if defined(HATCH_LINE_SCREEN) || defined(HATCH_OCTAVE_LAYERS)
  return c; // exact, or the layers are equalized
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

// Paper amount of one octave's value T at ink coverage a with a ramp w wide in T
// (hatchRamp), or 1/c wide for the calibrated threshold.
float hatchOctaveThresholdWidth(float T, float a, float w)
{
#if defined(HATCH_THRESHOLD_SEED)
  return hatchThresholdSeed(T, 1.0 - a, hatchSharpness);
#else
#if !defined(HATCH_THRESHOLD_ANTIALIASED)
  w = 1.0 / hatchSharpness;
#endif
  // (the antialiased octave patterns take hatchOctaveRampAntialiased; this serves the
  // calibrated threshold and a tonal art map's levels)
  return hatchRamp(T, a, w);
#endif
}

// The ink at T = 0 of a stroke reaching v pixels from its line's centre: the ramp's
// start below (hatchOctaveRampInverseWidth), also the built-in stroke map's rows'. Its
// square root from the float's bits (hatchSqrtBits: exact at v = 1/2, where the two
// branches meet, and at most 6.1% above below it): a sub-pixel stroke inks at most 12.5%
// more than its coverage, a stroke a pixel wide or more exactly it.
float hatchOctaveReach(float v)
{
  return v < 0.5 ? hatchSqrtBits(2.0 * v) : 0.5 + v;
}

// Paper amount of an octave value T at ink coverage a under the antialiased threshold,
// iw the inverse of the ramp's width in T (1 / w, w being T's change across a pixel, at
// most 1). The stroke (T < a) reaches v = a / w pixels from its line's centre (T = 0).
// At least a pixel wide (v >= 1/2) it is the hard threshold under a ramp a pixel wide
// centred on T = a: ink = clamp(1/2 + v - T iw), whose mean over a uniform T is a.
// Thinner, the ramp keeps its slope and its centre moves towards T = 0 until the mean
// is a again: ink = clamp(sqrt(2 v) - T iw), from sqrt(2 v) at T = 0 down to none at
// T = sqrt(2 v) w, a mean of v w = a (the two meet, slopes too, at v = 1/2). So a
// stroke fading in (a -> 0) starts from nothing, white (a = 0) is paper at every T, and
// a sub-pixel stroke is a line of peak ink sqrt(2 v), visible (above 1/2) once it is a
// quarter of a pixel wide: the new octave's strokes show while they fade in (the zoom
// and perspective tests count them). In units of iw the ramp needs no division, so on
// the line screen, whose slope is known (its inverse a multiplication), it divides
// nothing: llvmpipe's divisions cost far more time than their instruction count. A
// ramp of the same mean whose peak were its width (2 v, a faint pixel-wide line, no
// square root) shows the fading-in strokes too late for those tests; one narrowed to
// 2 a (peak 1) would take a division by a, and alias. A halftone screen whose period is
// under four pixels (iw below 2) fades to its box-filtered tone, all of it at two
// pixels (iw = 1); towards black hatchOctaveBlack inks all.
// Twin: vtkHatching::OctaveRampInverseWidth (its `fade`; hatchOctaveRampSharp without).
float hatchOctaveRampSharp(float T, float a, float iw)
{
  return 1.0 - clamp(hatchOctaveReach(a * iw) - T * iw, 0.0, 1.0);
}

float hatchOctaveRampInverseWidth(float T, float a, float iw)
{
  float paper = hatchOctaveRampSharp(T, a, iw);
#if defined(HATCH_HALFTONE)
  paper = mix(paper, 1.0 - a, clamp(2.0 - iw, 0.0, 1.0));
#endif
  return paper;
}

// The same with the ramp's width w (T's change across a pixel, hatchOctaveSlope), taken
// as at most 1: a value that runs through all of T within a pixel is the box-filtered
// tone, which a ramp T's whole range wide keeps (a wider one would not: it would reach
// past T = 1).
// Twin: vtkHatching::OctaveRampAntialiased.
float hatchOctaveRampAntialiased(float T, float a, float w)
{
  return hatchOctaveRampInverseWidth(T, a, 1.0 / clamp(w, 1e-4, 1.0));
}

// towards black all ink: at coverage c near 1 a ramp a pixel wide leaves paper at the top
// of the octave values (the union's coverage stays below 1 there)
float hatchOctaveBlack(float c)
{
  return clamp(100.0 * (1.0 - c), 0.0, 1.0);
}

// The change of a sampled pattern value T across one pixel: the length of its gradient,
// so edges are one pixel wide in every direction. `valid` zeroes a direction in which
// the neighbour pixel sampled another projection or octave (its difference would be
// the jump between two patterns, not the pattern's slope: a wide ramp, a grey or dark
// seam); with neither left the threshold is a step there, a line of pixels.
float hatchOctaveSlope(float T, vec2 valid)
{
  return length(vec2(dFdx(T), dFdy(T)) * valid);
}

// its inverse as the antialiased ramp takes it (hatchOctaveRampAntialiased's 1 / clamp(w,
// 1e-4, 1)), from the squared length's bits (hatchInverseSqrtBits): no square root or
// division per pixel
float hatchOctaveInverseSlope(float T, vec2 valid)
{
  vec2 g = vec2(dFdx(T), dFdy(T)) * valid;
  return clamp(hatchInverseSqrtBits(dot(g, g)), 1.0, 1e4);
}

// Paper amount of one octave's value T at ink coverage a: the ramp a pixel wide
// (antialiased) or 1/c wide.
float hatchOctaveThreshold(float T, float a)
{
  return hatchOctaveThresholdWidth(T, a, hatchOctaveSlope(T, vec2(1.0)));
}

// the frequency of octave k of each axis, 2^(k + extra)
vec2 hatchOctaveScale(vec4 o)
{
#if defined(HATCH_OCTAVE_AXES)
  return o.x * vec2(ivec2(1) << ivec2(o.zw));
#else
  return vec2(o.x); // (no extra octaves)
#endif
}

#if defined(HATCH_CROSS_HATCH)
float hatchCrossHatchPaper(vec2 st, vec4 o, float c, vec2 valid); // vtkHatchingCrossHatchFS.glsl
float hatchCrossHatchPaperGrad(vec2 st, vec2 gx, vec2 gy, vec4 o, float c);
#if defined(HATCH_CROSS_ALIGNED)
float hatchCrossHatchPaperAligned(vec2 st, float c);
#endif
#endif

// paper amount of the octave-blended pattern at st, with octave o (hatchOctaveOf) and the
// ink coverage c = 1 - I; `valid` as in hatchOctaveSlope
float hatchOctavePaperAtValid(vec2 st, vec4 o, float c, vec2 valid)
{
#if defined(HATCH_LINE_SCREEN)
  float s = o.x;
  float f = o.y;
  // every octave has a line at st.y = 0, so octave k + 1 holds octave k's lines; its
  // triangle wave at twice the frequency is a function of octave k's,
  // |2 fract(2 x + 1/2) - 1| = 1 - |1 - 2 |2 fract(x + 1/2) - 1||
  float tk = abs(2.0 * fract(s * st.y + 0.5) - 1.0);
  // ink where octave k is below g c (g = 1 - f/2, its share) or octave k + 1 below f c:
  // where their union value min(tk / g, tk1 / f), uniform as tk is (the union inks
  // exactly c), is below c. Thresholded in the units of the octave that sets that value
  // here (compared without dividing): its own triangle wave at its own coverage, so the
  // ramp is that octave's, a pixel wide (in the union value's units the fading-in
  // octave's ramp would be 1 / f times wider). With octave k's share 1/2 octave k + 1
  // sets it where tk1 g < tk f, which is where tk > g (for tk <= 1/2 never, as
  // tk1 = 2 tk; above, tk1 = 2 - 2 tk): one comparison, no products
  float g = 1.0 - 0.5 * f;
  bool next = tk > g;
#if defined(HATCH_THRESHOLD_ANTIALIASED) && !defined(HATCH_OCTAVE_FIXED)
  // the octave's change across a pixel, known: its triangle wave changes by 2 per period,
  // 2^k periods per unit of st.y, which changes by hatchOctaveRate 2^-L per pixel, so
  // 2 hatchOctaveRate 2^-f (2^-f is 1 / (1 + f) for the float-bits logarithm; the
  // level's bits, the rate's less half the pixel's, give 2^L within -6% and +9% of the
  // exact ratio, the ramp as much softer or sharper), twice that for octave k + 1; no
  // derivatives, and none across projections. The ramp takes
  // its inverse (twin vtkHatching::LineOctaveInverseSlope). Octave k + 1 is taken at half
  // its units (wave 1 - tk, coverage c f / 2), where its ramp's inverse width is octave
  // k's: the same ramp, fewer operations on each pixel's dependency chain
  float T = next ? 1.0 - tk : tk;
  float a = c * (next ? 0.5 * f : g);
  float iw = (1.0 + f) * hatchOctaveHalfTile;
#if defined(HATCH_LIGHTMAP)
  iw *= exp2(-hatchDetailShift); // coarser lines: the level moved by the shift
#endif
#if defined(HATCH_LINE_FADE)
  return hatchOctaveRampInverseWidth(T, a, iw) * hatchOctaveBlack(c);
#else
  // its period four pixels or more (iw >= 2: the mapper's KeyLineFade), no fade
  return hatchOctaveRampSharp(T, a, iw) * hatchOctaveBlack(c);
#endif
#else
  float tk1 = 1.0 - abs(1.0 - 2.0 * tk);
  float T = next ? tk1 : tk;
  float a = c * (next ? f : g);
#if defined(HATCH_OCTAVE_FIXED)
  float w = hatchOctaveSlope(T, valid);
#else
  float w = hatchOctaveRate * (next ? 4.0 : 2.0) / (1.0 + f); // as above
#if defined(HATCH_LIGHTMAP)
  w *= exp2(hatchDetailShift);
#endif
#endif
#if defined(HATCH_THRESHOLD_ANTIALIASED)
  return hatchOctaveRampAntialiased(T, a, w) * hatchOctaveBlack(c);
#else
  return hatchOctaveThresholdWidth(T, a, w) * hatchOctaveBlack(c);
#endif
#endif
#elif defined(HATCH_OCTAVE_LAYERS)
  // A sampled pattern (stroke map, dot or cross-hatch screen): both octaves and their
  // blend in one trilinear fetch of the octave layers, whose texels run over one tile
  // of octave k (the screens' dot centres and half-texel offset are in the layers);
  // f from the first layer's centre to the last's. One value, one threshold: edges stay
  // about a pixel wide (its slope), and the layers' equalization keeps the tone
  // (textureLod: the layers have no mip levels; it skips the LOD arithmetic).
  vec2 s = hatchOctaveScale(o);
  float u = textureLod(hatchOctaveLayers,
    vec3(s * st, (o.y * float(HATCH_OCTAVE_ROWS - 1) + 0.5) / float(HATCH_OCTAVE_ROWS)), 0.0)
              .r;
#if defined(HATCH_THRESHOLD_ANTIALIASED)
  return hatchOctaveRampInverseWidth(u, c, hatchOctaveInverseSlope(u, valid)) *
    hatchOctaveBlack(c);
#else
  return hatchOctaveThresholdWidth(u, c, hatchOctaveSlope(u, valid));
#endif
#elif defined(HATCH_CROSS_HATCH)
  // the built-in stroke map, computed
  return hatchCrossHatchPaper(st, o, c, valid);
#else
  return 1.0; // a tonal art map: its levels take the octaves' place (not called)
#endif
}

// the same where the caller knows st's screen derivatives gx, gy without its jumps (the
// object-space projection from the position's); the other patterns take `valid`
float hatchOctavePaperAtGrad(vec2 st, vec2 gx, vec2 gy, vec4 o, float c, vec2 valid)
{
#if defined(HATCH_CROSS_HATCH)
  return hatchCrossHatchPaperGrad(st, gx, gy, o, c);
#else
  return hatchOctavePaperAtValid(st, o, c, valid);
#endif
}

float hatchOctavePaperAt(vec2 st, vec4 o, float c)
{
  return hatchOctavePaperAtValid(st, o, c, vec2(1.0));
}

// paper amount of the octave-blended pattern at st for intensity I
float hatchOctavePaper(vec2 st, float I)
{
#if defined(HATCH_CROSS_ALIGNED)
  return hatchCrossHatchPaperAligned(st, 1.0 - I); // each direction at its own octave
#else
#if defined(HATCH_OCTAVE_VERTEX_LEVEL)
  vec4 o = hatchOctaveOfVertices();
#else
  vec4 o = hatchOctaveOf(dFdx(st), dFdy(st));
#endif
  return hatchOctavePaperAt(st, o, 1.0 - I);
#endif
}
