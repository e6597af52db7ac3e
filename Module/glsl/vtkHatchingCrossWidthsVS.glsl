// SPDX-License-Identifier: BSD-3-Clause
//
// The built-in cross-hatching's ramp widths (vtkHatchingCrossHatchFS) at a vertex, from
// the coordinates' frame as the octave level's (vtkHatchingOctaveLevelVS, whose
// hatchPatternGradientsOf this takes). Its rows run across st.x + st.y and st.y - st.x,
// at 2^k C rows per unit (C its rows per tile), so a pixel changes their t (2 per row) by
// 2 2^k C |grad(st.x +- st.y)|, and the inverse of that is the ramp's iw. The level's 2^k
// is the pixel's q / (1 + f), q = wanted / max(|grad st.x|, |grad st.y|)
// (hatchOctaveOfVertices), so iw = (1 + f) / C times max(|grad st.x|, |grad st.y|) / (2
// wanted |grad(st.x +- st.y)|): a ratio of screen frequencies, returned per vertex
// (interpolated with perspective, as the rates are) for the fragment shader to scale by
// (1 + f) / C. On a planar facet the ratio is constant (so its interpolation does not
// matter there), and across a mesh it follows the frame: no derivatives per pixel.
vec2 hatchCrossWidthsOf(mat4 mcdc, vec4 vertex, vec3 frameS, vec3 frameT, vec4 M,
  float wanted, vec2 viewportHalf)
{
  vec2 ax, ay;
  float iw;
  hatchPatternGradientsOf(mcdc, vertex, frameS, frameT, M, viewportHalf, ax, ay, iw);
  vec2 diagonal = vec2(length(ax + ay), length(ay - ax));
  float finer = max(length(ax), length(ay));
  return min(finer / max(2.0 * wanted * diagonal, vec2(1e-30)), vec2(1e30));
}
