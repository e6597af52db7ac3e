// SPDX-License-Identifier: BSD-3-Clause
//
// Where the pattern is placed on the surface, chosen at shader build time, and the
// paper amount of this fragment at intensity I. New coordinate modes add a branch
// here and their inputs in vtkHatchingPolyDataMapper.

#if defined(HATCH_REGIONS)
float hatchRegionPaperAt(vec2 p, float I); // vtkHatchingRegionsFS.glsl
#endif

// The style's pattern coordinates of a vector v in coordinate units (a derivative)
vec2 hatchPatternVector(vec2 v)
{
  return vec2(dot(hatchPatternMatrix.xy, v), dot(hatchPatternMatrix.zw, v));
}

// Paper amount of the pattern at pattern coordinates st.
float hatchPaperOfPattern(vec2 st, float I)
{
#if defined(HATCH_TONAL_ART_MAP)
  // a tonal art map: its level chosen by the zoom
  return hatchTonalArtMapPaper(st, I);
#endif
#if defined(HATCH_OCTAVES)
  // scale coherence: octaves blended to keep the strokes' size on screen
  return hatchOctavePaper(st, I);
#endif
#if defined(HATCH_LINE_SCREEN)
  // the line screen computed instead of sampled: the same triangle wave as its
  // 64-texel tile (vtkHatching::MakeScreen), without the texture lookup's cost
  float T = abs(2.0 * fract(st.y - 0.5 / 64.0) - 1.0);
#else
  float T = texture(hatchPattern, st).r;
#endif
#if defined(HATCH_THRESHOLD_ANTIALIASED)
  return hatchThresholdAntialiased(T, I, fwidth(T));
#elif defined(HATCH_THRESHOLD_SEED)
  return hatchThresholdSeed(T, I, hatchSharpness);
#else
  return hatchThreshold(T, I, hatchSharpness);
#endif
}

// Paper amount of the pattern placed at 2D coordinates p (coordinate units).
float hatchPaperAt(vec2 p, float I)
{
#if defined(HATCH_REGIONS)
  return hatchRegionPaperAt(p, I); // a pattern per region instead of the style's
#endif
  return hatchPaperOfPattern(hatchPatternVector(p) + hatchPatternOffset, I);
}

#if defined(HATCH_PATTERN_FROM_VERTICES)
// mesh or curvature coordinates, already in pattern coordinates (the style's transform
// is affine: the vertex shader applies it, vtkHatchingShaderComposer::PatternOf)
#if defined(HATCH_LINE_COORDINATE)
// the line screen's t alone: its lines run along s (vtkHatchingShaderComposer::LineCoordinate)
in float hatchPatternCoordVSOutput;
float hatchPaperAmount(float I)
{
  return hatchPaperOfPattern(vec2(0.0, hatchPatternCoordVSOutput), I);
}
#else
in vec2 hatchPatternCoordVSOutput;
float hatchPaperAmount(float I)
{
  return hatchPaperOfPattern(hatchPatternCoordVSOutput, I);
}
#endif
#elif defined(HATCH_COORDINATES_TCOORD)
// the mesh's own texture coordinates
in vec2 hatchTCoordVSOutput;
float hatchPaperAmount(float I)
{
  return hatchPaperAt(hatchTCoordVSOutput, I);
}
#elif defined(HATCH_COORDINATES_OBJECT)
// Triplanar: three axis-aligned projections of the model coordinates. A fragment draws
// the projection its normal faces most (axis a); without scale coherence (and with
// regions or a tonal art map), in a narrow band where the next axis b faces it almost
// as much, b's is blended in with weight t, half where the two are equal. Each
// projection draws 1 - I ink, so the tone holds across the switch and in the bands.
in vec3 hatchPositionVSOutput;
#if defined(HATCH_HAVE_NORMALS)
in vec3 hatchNormalVSOutput;
#endif
flat in float hatchObjectScaleVSOutput; // model units -> coordinate units (flat: see vtkHatchingToneFS)
#define hatchObjectScale hatchObjectScaleVSOutput
// width of the blend bands: b is blended in where |n_b| > (1 - band) |n_a|
#define HATCH_TRIPLANAR_BAND 0.1

// the 2D coordinates of v in the projection along axis 0 (x), 1 (y) or 2 (z)
vec2 hatchProject(vec3 v, float axis)
{
  return axis < 0.5 ? v.yz : (axis < 1.5 ? v.zx : v.xy);
}

float hatchPaperAmount(float I)
{
  vec3 p = hatchPositionVSOutput * hatchObjectScale;
#if defined(HATCH_HAVE_NORMALS)
  vec3 n = abs(hatchNormalVSOutput); // only ratios of its components are used
#else
  vec3 n = abs(cross(dFdx(hatchPositionVSOutput), dFdy(hatchPositionVSOutput)));
#endif
#if defined(HATCH_OCTAVES) && !defined(HATCH_REGIONS) && !defined(HATCH_TONAL_ART_MAP)
  // One projection per pixel: the axis the normal faces most, switched where two axes
  // face it alike, a line fixed on the surface (not a band: a band dithered between the
  // two projections drew the other projection's strokes as speckles and short ticks
  // along the seam, and cost its dither and second axis on every pixel, as llvmpipe runs
  // both sides of a branch). The pattern switches by coverage, each pixel keeps a whole
  // black or white stroke of one projection, and a pixel costs one projection's fetch
  // and threshold; the axis is the component found again by value (no index arithmetic).
  float drawn = max(n.x, max(n.y, n.z));
  float axis = n.x == drawn ? 0.0 : (n.y == drawn ? 1.0 : 2.0);
  // Scale coherence: the octave of the projection drawn, from the position's screen
  // derivatives projected along its axis (a projected coordinate jumps where the
  // projection changes within a pixel quad, the position's derivative does not)
  vec2 gx = hatchPatternVector(hatchProject(dFdx(p), axis));
  vec2 gy = hatchPatternVector(hatchProject(dFdy(p), axis));
  vec4 o = hatchOctaveOf(gx, gy);
  // a neighbour in the pixel quad that draws another projection gives no slope of a
  // sampled value (hatchOctaveSlope; another octave is continuous with this one: f -> 1
  // of octave k is octave k + 1 at f = 0); a computed pattern takes gx and gy
  vec2 valid = vec2(equal(vec2(dFdx(axis), dFdy(axis)), vec2(0.0)));
  return hatchOctavePaperAtGrad(
    hatchPatternVector(hatchProject(p, axis)) + hatchPatternOffset, gx, gy, o, 1.0 - I, valid);
#else
  // na: the largest component, nb: the middle one
  float na = max(n.x, max(n.y, n.z));
  float nb = max(min(n.x, n.y), min(max(n.x, n.y), n.z));
  // each projection on its own (its own fwidth), all three in uniform control flow so
  // that their derivatives are continuous, weighted 1 - t and t for a and b (b's weight
  // rising from 0 at nb = (1 - band) na to one half at nb = na)
  float a = n.x >= na ? 0.0 : (n.y >= na ? 1.0 : 2.0);
  float b = a == 0.0 ? (n.y >= n.z ? 1.0 : 2.0)
                     : (a == 1.0 ? (n.x >= n.z ? 0.0 : 2.0) : (n.x >= n.y ? 0.0 : 1.0));
  float t = 0.5 * smoothstep(1.0 - HATCH_TRIPLANAR_BAND, 1.0, nb / max(na, 1e-30));
  vec3 w = vec3(a == 0.0 ? 1.0 - t : (b == 0.0 ? t : 0.0),
    a == 1.0 ? 1.0 - t : (b == 1.0 ? t : 0.0), a == 2.0 ? 1.0 - t : (b == 2.0 ? t : 0.0));
  float x = hatchPaperAt(p.yz, I);
  float y = hatchPaperAt(p.zx, I);
  float z = hatchPaperAt(p.xy, I);
  return w.x * x + w.y * y + w.z * z;
#endif
}
#elif defined(HATCH_COORDINATES_CURVATURE)
// curvature-aligned: the stroke coordinates (u, v) of vtkCurvatureStrokeCoordinates, in
// model units; their level lines follow the principal directions
in vec2 hatchCurvatureVSOutput;
flat in float hatchObjectScaleVSOutput; // model units -> coordinate units (flat: see vtkHatchingToneFS)
#define hatchObjectScale hatchObjectScaleVSOutput
float hatchPaperAmount(float I)
{
  return hatchPaperAt(hatchCurvatureVSOutput * hatchObjectScale, I);
}
#else
// screen space: the pattern is fixed to the paper, in pixels
float hatchPaperAmount(float I)
{
  return hatchPaperAt(gl_FragCoord.xy, I);
}
#endif
