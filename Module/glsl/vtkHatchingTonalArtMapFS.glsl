// SPDX-License-Identifier: BSD-3-Clause
//
// A nested tonal art map's levels as mip levels (Praun et al. 2001): mip level 0 is the
// finest level, each next mip level the next coarser one (half the texels, the same
// stroke width in texels). The level is chosen per pixel from the screen-space
// derivative of the pattern coordinates, one texel of the level per pixel, as GL picks
// a mip level: as the surface grows on screen finer levels take over, whose strokes
// have the same width in pixels, and new strokes appear between the old ones. The two
// nearest levels are each thresholded and their paper amounts blended by the fractional
// level, so strokes fade in and out without popping and the tone stays 1 - I (every
// level is a threshold map inking 1 - I). Beyond the map's levels the finest level is
// magnified or the coarsest minified. The CPU twin is vtkHatching::TonalArtMapLevel in
// vtkHatchingMath.h: keep both identical.

uniform float hatchTamLevels; // mip levels 0 (finest) .. hatchTamLevels - 1 (coarsest)

// fractional level of pattern coordinates st: log2 of the finest level's texels per
// pixel along the more compressed screen direction, within the map's levels
float hatchTamLevelOf(vec2 st)
{
  vec2 size = vec2(textureSize(hatchPattern, 0));
  vec2 dx = dFdx(st) * size;
  vec2 dy = dFdy(st) * size;
  float lod = 0.5 * log2(max(max(dot(dx, dx), dot(dy, dy)), 1e-24));
#if defined(HATCH_LIGHTMAP)
  // a lightmap asks for coarser strokes where its detail is below 1: each octave of the
  // shift (negative, vtkHatchingIllustrationFS.glsl) is one coarser level
  lod -= hatchDetailShift;
#endif
  return clamp(lod, 0.0, hatchTamLevels - 1.0);
}

// paper amount of one level's value T at ink coverage a (hatchOctaveThreshold: a ramp
// a pixel wide, or 1/c)
float hatchTamThreshold(float T, float a)
{
  return hatchOctaveThreshold(T, a);
}

// paper amount of the tonal art map at st for intensity I
float hatchTonalArtMapPaper(vec2 st, float I)
{
  float lod = hatchTamLevelOf(st);
  float l0 = floor(lod);
  float l1 = min(l0 + 1.0, hatchTamLevels - 1.0);
  // bilinear filtering thins strokes a texel or two wide (a stroke texel mixed with
  // paper reads as paper): the threshold that inks 1 - I of the filtered finest level,
  // measured by the style (row f = 0 of its octave table); the levels share the
  // strokes' width in texels, so the same correction suits them all
#if defined(HATCH_THRESHOLD_SEED)
  float a = 1.0 - I;
#else
  float a = hatchOctaveCoverage(1.0 - I, 0.0);
#endif
  float p0 = hatchTamThreshold(textureLod(hatchPattern, st, l0).r, a);
  float p1 = hatchTamThreshold(textureLod(hatchPattern, st, l1).r, a);
  return mix(p0, p1, lod - l0);
}
