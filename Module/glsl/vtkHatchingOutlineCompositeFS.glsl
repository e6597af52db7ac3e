// SPDX-License-Identifier: BSD-3-Clause
//
// Outline composite (vtkHatchingOutlinePass, second pass): the scene's colour with ink
// wherever an edge pixel lies within half the line width. Coverage falls off over one
// pixel, clamp(width / 2 + 0.5 - distance, 0, 1), so a straight edge gets exactly
// `width` pixels of ink summed across it (1 px: the edge pixel; 2 px: the edge pixel
// and half of each neighbour; 3 px: three full pixels). Inserted at //VTK::FSQ::Decl.

uniform sampler2D hatchOutlineColor;
uniform sampler2D hatchOutlineEdges;
uniform sampler2D hatchOutlineSceneDepth;
uniform vec2 hatchOutlineTexel; // one pixel in texture coordinates
uniform float hatchOutlineWidth; // pixels
uniform vec3 hatchOutlineInk;

#ifndef HATCH_OUTLINE_RADIUS
#define HATCH_OUTLINE_RADIUS 1
#endif

float hatchOutlineCoverage(vec2 uv)
{
  float nearest = 1e6;
  for (int j = -HATCH_OUTLINE_RADIUS; j <= HATCH_OUTLINE_RADIUS; ++j)
  {
    for (int i = -HATCH_OUTLINE_RADIUS; i <= HATCH_OUTLINE_RADIUS; ++i)
    {
      vec2 offset = vec2(float(i), float(j));
      if (texture(hatchOutlineEdges, uv + offset * hatchOutlineTexel).r > 0.5)
      {
        nearest = min(nearest, length(offset));
      }
    }
  }
  return clamp(0.5 * hatchOutlineWidth + 0.5 - nearest, 0.0, 1.0);
}
