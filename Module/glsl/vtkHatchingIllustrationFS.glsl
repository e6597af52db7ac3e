// SPDX-License-Identifier: BSD-3-Clause
//
// Lightmap and paper texture. Inserted before the octave and
// coordinate code, only when the style has a lightmap (HATCH_LIGHTMAP_ARRAY: a point
// array; HATCH_LIGHTMAP_IMAGE: an image on the texture coordinates) or a paper image
// (HATCH_PAPER_IMAGE, HATCH_PAPER_SURFACE when it is placed on the surface).
//
// The lightmap's detail d in [0,1] shifts the octave of the pattern (see
// vtkHatchingOctavesFS.glsl; with a tonal art map, its level) by -(1 - d) * hatchLightmapOctaves: d = 1 draws the pattern
// at its own frequency, d = 0 that many octaves coarser, and in between the two octaves
// are blended by the tone-keeping union of the octave code, so detail changes and tone
// does not.

#if defined(HATCH_LIGHTMAP_IMAGE) || defined(HATCH_PAPER_SURFACE)
in vec2 hatchSurfaceTCoordVSOutput; // the mesh's texture coordinates
#endif

#if defined(HATCH_LIGHTMAP_ARRAY) || defined(HATCH_LIGHTMAP_IMAGE)
#define HATCH_LIGHTMAP
uniform float hatchLightmapOctaves; // octaves between d = 1 and d = 0
#if defined(HATCH_LIGHTMAP_ARRAY)
in float hatchLightmapVSOutput; // d per point, interpolated
#else
uniform sampler2D hatchLightmap; // d in .r
#endif
// the octave shift of this fragment, set once by the ink code before the pattern
float hatchDetailShift = 0.0;
float hatchLightmapShift()
{
#if defined(HATCH_LIGHTMAP_ARRAY)
  float d = hatchLightmapVSOutput;
#else
  float d = texture(hatchLightmap, hatchSurfaceTCoordVSOutput).r;
#endif
  return -hatchLightmapOctaves * (1.0 - clamp(d, 0.0, 1.0));
}
#endif

#if defined(HATCH_PAPER_IMAGE)
// rgb: the paper's colour; a: its luminance normalized to the image's range (1 = the
// grain's high points)
uniform sampler2D hatchPaperImage;
// coordinates -> image coordinates: uv = (dot(m.xy, p), dot(m.zw, p)) + offset, p in
// pixels (on screen, tiled renders included) or texture coordinates (on the surface)
uniform vec4 hatchPaperMatrix;
uniform vec2 hatchPaperOffset;
uniform float hatchPaperGrain; // 0: the ink is never broken
// the paper's colour, and in .a how much of the ink the grain breaks here
vec4 hatchPaperTexel()
{
#if defined(HATCH_PAPER_SURFACE)
  vec2 p = hatchSurfaceTCoordVSOutput;
#else
  vec2 p = gl_FragCoord.xy;
#endif
  vec2 uv = vec2(dot(hatchPaperMatrix.xy, p), dot(hatchPaperMatrix.zw, p)) + hatchPaperOffset;
  vec4 paper = texture(hatchPaperImage, uv);
  // the pen skips the brightest hatchPaperGrain share of the grain (soft over 1/8)
  float skip = clamp((paper.a - 1.0 + hatchPaperGrain) * 8.0, 0.0, 1.0);
  return vec4(paper.rgb, skip);
}
#endif
