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

// Paper amount of the pattern placed at 2D coordinates p (coordinate units).
float hatchPaperAt(vec2 p, float I)
{
#if defined(HATCH_REGIONS)
  return hatchRegionPaperAt(p, I); // a pattern per region instead of the style's
#endif
  vec2 st = hatchPatternVector(p) + hatchPatternOffset;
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

#if defined(HATCH_COORDINATES_TCOORD)
// the mesh's own texture coordinates
in vec2 hatchTCoordVSOutput;
float hatchPaperAmount(float I)
{
  return hatchPaperAt(hatchTCoordVSOutput, I);
}
#elif defined(HATCH_COORDINATES_OBJECT)
// triplanar: three axis-aligned projections of the model coordinates, blended by the
// normal. Each projection is thresholded on its own and their paper amounts are
// blended, so every blend zone keeps the tone (each projection draws 1 - I ink).
in vec3 hatchPositionVSOutput;
#if defined(HATCH_HAVE_NORMALS)
in vec3 hatchNormalVSOutput;
#endif
flat in float hatchObjectScaleVSOutput; // model units -> coordinate units (flat: see vtkHatchingToneFS)
#define hatchObjectScale hatchObjectScaleVSOutput
float hatchPaperAmount(float I)
{
  vec3 p = hatchPositionVSOutput * hatchObjectScale;
#if defined(HATCH_HAVE_NORMALS)
  vec3 n = abs(normalize(hatchNormalVSOutput));
#else
  vec3 n = abs(normalize(cross(dFdx(hatchPositionVSOutput), dFdy(hatchPositionVSOutput))));
#endif
  // n^8: narrow blend zones (each shows two patterns at partial strength)
  vec3 w = n * n;
  w = w * w;
  w = w * w;
  w /= (w.x + w.y + w.z);
  // all three are evaluated every time, so fwidth stays in uniform control flow
#if defined(HATCH_OCTAVES) && !defined(HATCH_REGIONS) && !defined(HATCH_TONAL_ART_MAP)
  // Scale coherence: one octave and one pair of ink coverages for all three, those of
  // the projection that faces the normal most (exact where it is drawn alone; in the
  // blend zones the other projection follows it). Its derivatives come from the
  // position's, selected per pixel: a selected coordinate would jump where the choice
  // changes within a pixel quad, its derivative does not. This does the octave choice
  // and the coverage table once instead of three times.
  vec3 dpx = dFdx(p);
  vec3 dpy = dFdy(p);
  bool facesX = w.x >= max(w.y, w.z);
  bool facesY = !facesX && w.y >= w.z;
  vec2 dx = facesX ? dpx.yz : (facesY ? dpx.zx : dpx.xy);
  vec2 dy = facesX ? dpy.yz : (facesY ? dpy.zx : dpy.xy);
  vec4 o = hatchOctaveOf(hatchPatternVector(dx), hatchPatternVector(dy));
  vec2 ink = hatchOctaveInk(I, o.y);
  float x = hatchOctavePaperAt(hatchPatternVector(p.yz) + hatchPatternOffset, o, ink);
  float y = hatchOctavePaperAt(hatchPatternVector(p.zx) + hatchPatternOffset, o, ink);
  float z = hatchOctavePaperAt(hatchPatternVector(p.xy) + hatchPatternOffset, o, ink);
#else
  float x = hatchPaperAt(p.yz, I);
  float y = hatchPaperAt(p.zx, I);
  float z = hatchPaperAt(p.xy, I);
#endif
  return w.x * x + w.y * y + w.z * z;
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
