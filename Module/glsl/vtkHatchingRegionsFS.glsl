// SPDX-License-Identifier: BSD-3-Clause
//
// Per-cell attributes and a hatch pattern per region. Inserted after the tone and
// coordinate snippets, before VTK's lighting declarations.
//
// Per-cell attributes come from one RGBA32F buffer texture with a texel per OpenGL
// primitive, read with gl_PrimitiveID + PrimitiveIDOffset as VTK's own mapper reads
// cell scalars: .r the tone of the cell (tone from a cell array), .g the region slot of
// the cell. A cell is one primitive or several (a polygon's triangles) with the same
// texel, so nothing is interpolated between cells and region ids never blend.

uniform samplerBuffer hatchCellData;
vec4 hatchCellAttributes()
{
  return texelFetchBuffer(hatchCellData, gl_PrimitiveID + PrimitiveIDOffset);
}

#if defined(HATCH_CELL_TONE)
// tone from a cell array: the ink code reads hatchToneVSOutput, here a flat value per
// cell instead of an interpolated point attribute (its `in` above stays unused)
#define hatchToneVSOutput (hatchCellAttributes().r)
#endif

#if defined(HATCH_REGIONS)
#define HATCH_MAX_REGIONS 32
// built-in screens, one period per tile: .g dots, .b cross-hatching; .a stipple,
// 8 x 8 irregular dots per tile (sampled at an eighth of the rate)
uniform sampler2D hatchRegionScreens;
// per region slot: hatch coordinates -> pattern coordinates (as hatchPatternMatrix)
uniform vec4 hatchRegionMatrix[HATCH_MAX_REGIONS];
// per region slot: x pattern (vtkHatchingRegionTable::PatternType), y intensity factor
uniform vec4 hatchRegionParams[HATCH_MAX_REGIONS];

// screen value T of pattern `kind` at pattern coordinates st, with st's derivatives
float hatchRegionScreen(int kind, vec2 st, vec2 sx, vec2 sy)
{
  if (kind == 1) // lines: the line screen's triangle wave
  {
    return abs(2.0 * fract(st.y - 0.5 / 64.0) - 1.0);
  }
  if (kind == 2)
  {
    return textureGrad(hatchRegionScreens, st, sx, sy).b;
  }
  if (kind == 3)
  {
    return textureGrad(hatchRegionScreens, st, sx, sy).g;
  }
  if (kind == 4)
  {
    return textureGrad(hatchRegionScreens, st * 0.125, sx * 0.125, sy * 0.125).a;
  }
  return textureGrad(hatchPattern, st, sx, sy).r; // 5: the style's stroke map
}

// Paper amount of this fragment's region pattern at 2D hatch coordinates p. The pattern
// coordinates' derivatives come from p's, which are continuous across cells, and each
// fragment evaluates its own region's pattern only: border pixels are not blurred by
// the neighbouring region's pattern (no fwidth across the border).
float hatchRegionPaperAt(vec2 p, float I)
{
  vec2 dpx = dFdx(p);
  vec2 dpy = dFdy(p);
  int slot = clamp(int(hatchCellAttributes().g + 0.5), 0, HATCH_MAX_REGIONS - 1);
  vec4 m = hatchRegionMatrix[slot];
  vec4 q = hatchRegionParams[slot];
  int kind = int(q.x + 0.5);
  if (kind == 0)
  {
    return 1.0; // blank paper
  }
  if (kind == 6)
  {
    return 0.0; // solid ink
  }
  I = clamp(I * q.y, 0.0, 1.0);
  vec2 st = vec2(dot(m.xy, p), dot(m.zw, p)) + hatchPatternOffset;
  vec2 sx = vec2(dot(m.xy, dpx), dot(m.zw, dpx));
  vec2 sy = vec2(dot(m.xy, dpy), dot(m.zw, dpy));
  float T = hatchRegionScreen(kind, st, sx, sy);
#if defined(HATCH_THRESHOLD_ANTIALIASED)
  // the pattern's change across one pixel, from this region's pattern alone
  float w = abs(hatchRegionScreen(kind, st + sx, sx, sy) - T) +
    abs(hatchRegionScreen(kind, st + sy, sx, sy) - T);
  float edge = clamp(0.5 + (T + I - 1.0) / max(w, 1e-4), 0.0, 1.0);
  // screens finer than a pixel fade to the flat tone (as the halftone threshold does)
  return kind == 5 ? edge : mix(edge, I, smoothstep(0.5, 1.0, w));
#elif defined(HATCH_THRESHOLD_SEED)
  return hatchThresholdSeed(T, I, hatchSharpness);
#else
  return hatchThreshold(T, I, hatchSharpness);
#endif
}
#endif
