// SPDX-License-Identifier: BSD-3-Clause
//
// The octave level of scale coherence at a vertex (vertex shader; the fragment shader's
// hatchOctaveLevel takes it interpolated instead of the pattern coordinates' screen
// derivatives, see vtkHatchingOctavesFS). The mesh's coordinates c (texture or
// curvature coordinates) are affine on each triangle, P = P0 + frameS (c.s - c0.s) +
// frameT (c.t - c0.t); frameS and frameT (dP/ds, dP/dt, averaged per vertex from its
// triangles by the mapper, vtkHatching::TriangleCoordinateFrame) map to the screen by the
// derivative of the projection at the vertex, so J = d(pixels)/dc is known there and its
// inverse is the screen's change of c: the same quantity dFdx/dFdy measure on a facet,
// without a facet normal. The pattern coordinates are st = M c scale (M the style's
// pattern matrix), so d(st)/d(pixels) = M J^-1 scale, whose rows' lengths are the screen
// frequencies of st.x and st.y. The level of each axis is log2(wanted / seen), as the
// fragment shader's (hatchOctaveLog2: the same float-bits logarithm, so the blend is the
// one per pixel paths draw), but for the depth (below); VTK's MCDCMatrix works on the buffer's shifted and scaled
// positions (vtkOpenGLVertexBufferObject's coordinate shift and scale), so the frame is
// scaled alike. Behind the eye or edge-on the level is held within 60 octaves either way
// (such a vertex's triangle is clipped or a line of pixels).
vec2 hatchOctaveLevelsOf(mat4 mcdc, vec4 vertex, vec3 frameS, vec3 frameT, vec4 M,
  float scale, float wanted, vec2 viewportHalf)
{
  vec4 c = mcdc * vertex;
  vec4 cs = mcdc * vec4(frameS, 0.0);
  vec4 ct = mcdc * vec4(frameT, 0.0);
  float iw = 1.0 / (abs(c.w) > 1e-30 ? c.w : 1e-30);
  // the pixels' change per unit of s and of t: d(ndc)/dx = (dclip.xy - ndc dclip.w) / w
  vec2 js = (cs.xy - c.xy * (cs.w * iw)) * iw * viewportHalf;
  vec2 jt = (ct.xy - c.xy * (ct.w * iw)) * iw * viewportHalf;
  float det = js.x * jt.y - js.y * jt.x;
  // rows of J^-1 times det: dc.s / d(pixels) and dc.t / d(pixels)
  vec2 rs = vec2(jt.y, -jt.x);
  vec2 rt = vec2(-js.y, js.x);
  vec2 ax = M.x * rs + M.y * rt;
  vec2 ay = M.z * rs + M.w * rt;
  vec2 rates = vec2(length(ax), length(ay)) * (scale / max(abs(det), 1e-30));
  vec2 q = wanted / max(rates, vec2(1e-30));
  vec2 levels = vec2(hatchOctaveLog2(q.x), hatchOctaveLog2(q.y));
  // minus 2 log2 (1 / w), which the fragment shader adds again at its own 1 / w
  // (gl_FragCoord.w, the same logarithm): on a planar facet the screen's change of c is
  // an affine function of the pixel position times w^2, so what is left is smooth on the
  // screen and interpolated linearly there, and a triangle spanning a wide range of
  // depths keeps its strokes' spacing
  return clamp(levels, -60.0, 60.0) - 2.0 * hatchOctaveLog2(1.0 / max(abs(c.w), 1e-30));
}
