// SPDX-License-Identifier: BSD-3-Clause
//
// Outline edges from the depth buffer (vtkHatchingOutlinePass, first pass): writes 1
// where a pixel lies on a silhouette or a crease, 0 elsewhere. Inserted at
// //VTK::FSQ::Decl of VTK's full-screen quad shader; main() calls hatchOutlineEdge().
//
// Every pixel is turned back into its view-space position P (inverse projection), and
// so are its neighbours O and Q on either side along x and along y. The tangents
// P - O and Q - P are compared:
// - nearly parallel (angle below the crease angle): smooth surface, no edge;
// - one much longer than the other (a depth jump): a silhouette, marked only on the
//   nearer side so the line is one pixel wide before it is widened;
// - otherwise: a crease (when creases are on).
// Pixels next to the background (depth 1) are silhouettes. Positions, not raw depth,
// make the test independent of the projection and of where the surface faces.

uniform sampler2D hatchOutlineDepth;
uniform mat4 hatchOutlineInverseProjection; // normalized device -> view coordinates
uniform vec2 hatchOutlinePixel;             // one pixel in texture coordinates
uniform float hatchOutlineCosCrease;        // cosine of the crease angle
uniform float hatchOutlineCreases;          // 1: creases too, 0: silhouettes only
uniform float hatchOutlineJump;             // tangent length ratio that makes a depth jump

vec3 hatchOutlinePosition(vec2 uv, float depth)
{
  vec4 p = hatchOutlineInverseProjection * vec4(2.0 * uv - 1.0, 2.0 * depth - 1.0, 1.0);
  return p.xyz / p.w;
}

// edge at the pixel (position p, depth dp) looking towards neighbour q (one step
// along `step`), with o the neighbour on the other side
float hatchOutlineToward(vec2 uv, vec2 step, vec3 p, float dp)
{
  float dq = texture(hatchOutlineDepth, uv + step).r;
  float dO = texture(hatchOutlineDepth, uv - step).r;
  if (dq >= 1.0)
  {
    return 1.0; // the background lies beyond: silhouette on this (near) side
  }
  if (dO >= 1.0)
  {
    return 0.0; // seen from the other direction
  }
  vec3 a = p - hatchOutlinePosition(uv - step, dO);
  vec3 b = hatchOutlinePosition(uv + step, dq) - p;
  float la = length(a);
  float lb = length(b);
  if (la <= 0.0 || lb <= 0.0)
  {
    return 0.0; // the window's border (clamped samples)
  }
  if (dot(a, b) > hatchOutlineCosCrease * la * lb)
  {
    return 0.0; // smooth
  }
  if (lb > hatchOutlineJump * la)
  {
    return dq > dp ? 1.0 : 0.0; // a depth jump: mark the nearer side only
  }
  if (la > hatchOutlineJump * lb)
  {
    return 0.0; // the jump lies on the other side: the other direction decides
  }
  return hatchOutlineCreases;
}

float hatchOutlineEdge(vec2 uv)
{
  float dp = texture(hatchOutlineDepth, uv).r;
  if (dp >= 1.0)
  {
    return 0.0; // background
  }
  vec3 p = hatchOutlinePosition(uv, dp);
  vec2 dx = vec2(hatchOutlinePixel.x, 0.0);
  vec2 dy = vec2(0.0, hatchOutlinePixel.y);
  float e = hatchOutlineToward(uv, dx, p, dp);
  e = max(e, hatchOutlineToward(uv, -dx, p, dp));
  e = max(e, hatchOutlineToward(uv, dy, p, dp));
  e = max(e, hatchOutlineToward(uv, -dy, p, dp));
  return e;
}
