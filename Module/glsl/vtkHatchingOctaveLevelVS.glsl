// SPDX-License-Identifier: BSD-3-Clause
//
// The octave level of scale coherence at a vertex (vertex shader; the fragment shader's
// hatchOctaveOfVertices takes it interpolated instead of the pattern coordinates' screen
// derivatives, see vtkHatchingOctavesFS). The mesh's coordinates c (texture or
// curvature coordinates) are affine on each triangle, P = P0 + frameS (c.s - c0.s) +
// frameT (c.t - c0.t); frameS and frameT (dP/ds, dP/dt, averaged per vertex from its
// triangles by the mapper, vtkHatching::TriangleCoordinateFrame) map to the screen by the
// derivative of the projection at the vertex, so J = d(pixels)/dc is known there and its
// inverse is the screen's change of c: the same quantity dFdx/dFdy measure on a facet,
// without a facet normal. The pattern coordinates are st = M c scale (M the style's
// pattern matrix), so d(st)/d(pixels) = M J^-1 scale, whose rows' lengths are the screen
// frequencies of st.x and st.y. VTK's MCDCMatrix works on the buffer's shifted and scaled
// positions (vtkOpenGLVertexBufferObject's coordinate shift and scale), so the frame is
// scaled alike.
//
// Returned per axis: the frequency over the wanted one (hatchOctaveRate), over w (w the
// clip coordinate). On a planar facet the screen's change of c is a function of the pixel
// position that is affine but for a factor 1 / w^2, so the frequency over w^2 is the
// length of an affine vector, which interpolated linearly on the screen is close to exact
// even where a triangle spans a wide range of depths. Over w alone and interpolated with
// perspective (as VTK's own outputs are), the fragment shader receives that linear value
// times w at the pixel: A = (sum l_i A_i / w_i) / (sum l_i / w_i), sum l_i / w_i being
// gl_FragCoord.w. So a pixel's level is log2(gl_FragCoord.w / value), without a logarithm
// per vertex or per pixel, and the value shares its interpolation with the pattern
// coordinates: llvmpipe packs outputs of one interpolation into the same 4-component
// slots and sets each slot up per triangle (a noperspective vec2 of its own cost the
// bunny's line screen 0.6% of stock's instructions). Behind the eye or edge-on the ratio
// is held within 2^60 either way (such a vertex's triangle is clipped or a line of
// pixels), and |w| keeps it positive through clipping.
// The screen's change of the pattern coordinates st at a vertex, as the rows of
// d(st)/d(pixels) times det J (ax for st.x, ay for st.y), and |det J| (see above).
float hatchPatternGradientsOf(mat4 mcdc, vec4 vertex, vec3 frameS, vec3 frameT, vec4 M,
  vec2 viewportHalf, out vec2 ax, out vec2 ay, out float iw)
{
  vec4 c = mcdc * vertex;
  vec4 cs = mcdc * vec4(frameS, 0.0);
  vec4 ct = mcdc * vec4(frameT, 0.0);
  iw = 1.0 / (abs(c.w) > 1e-30 ? c.w : 1e-30);
  // the pixels' change per unit of s and of t: d(ndc)/dx = (dclip.xy - ndc dclip.w) / w
  vec2 js = (cs.xy - c.xy * (cs.w * iw)) * iw * viewportHalf;
  vec2 jt = (ct.xy - c.xy * (ct.w * iw)) * iw * viewportHalf;
  float det = js.x * jt.y - js.y * jt.x;
  // rows of J^-1 times det: dc.s / d(pixels) and dc.t / d(pixels)
  vec2 rs = vec2(jt.y, -jt.x);
  vec2 rt = vec2(-js.y, js.x);
  ax = M.x * rs + M.y * rt;
  ay = M.z * rs + M.w * rt;
  return max(abs(det), 1e-30);
}

vec2 hatchOctaveRatesOf(mat4 mcdc, vec4 vertex, vec3 frameS, vec3 frameT, vec4 M,
  float scale, float wanted, vec2 viewportHalf)
{
  vec2 ax, ay;
  float iw;
  float det = hatchPatternGradientsOf(mcdc, vertex, frameS, frameT, M, viewportHalf, ax, ay, iw);
  vec2 rates = vec2(length(ax), length(ay)) * (scale / det);
  vec2 ratio = clamp(rates / wanted, vec2(exp2(-60.0)), vec2(exp2(60.0)));
  return min(ratio * abs(iw), vec2(1e30));
}
