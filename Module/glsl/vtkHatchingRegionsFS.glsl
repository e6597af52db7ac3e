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

// the region slot of this fragment's cell, fetched once per fragment
int hatchRegionSlotValue = -1;
int hatchRegionSlot()
{
  if (hatchRegionSlotValue < 0)
  {
    hatchRegionSlotValue = clamp(int(hatchCellAttributes().g + 0.5), 0, HATCH_MAX_REGIONS - 1);
  }
  return hatchRegionSlotValue;
}

// Paper amount of this fragment's region pattern at 2D hatch coordinates p. Each
// fragment evaluates its own region's pattern only. Derivatives are taken within one
// primitive's 2x2 pixel quad (helper pixels run with the same primitive, so the same
// cell and region), never across a region border: border pixels keep their own
// pattern's antialiasing width, and the branches on the pattern below are uniform
// within every quad.
float hatchRegionPaperAt(vec2 p, float I)
{
  int slot = hatchRegionSlot();
  vec4 m = hatchRegionMatrix[slot];
  vec4 q = hatchRegionParams[slot];
  int kind = int(q.x + 0.5);
  vec2 st = vec2(dot(m.xy, p), dot(m.zw, p)) + hatchPatternOffset;
  // At most one lookup of the built-in screens (no mipmaps: a threshold cannot
  // reproduce an averaged screen) and one of the style's map, and only when some region
  // of the input uses them (the mapper defines HATCH_REGION_SCREENS / _MAP): a software
  // rasterizer runs every branch, so fewer lookups beat branches here.
#if defined(HATCH_REGION_SCREENS)
  vec4 screens = textureLod(hatchRegionScreens, kind == 4 ? st * 0.125 : st, 0.0);
#else
  vec4 screens = vec4(1.0);
#endif
  float line = abs(2.0 * fract(st.y - 0.5 / 64.0) - 1.0); // the line screen, computed
  float T = kind == 1 ? line : kind == 2 ? screens.b : kind == 3 ? screens.g : screens.a;
#if defined(HATCH_REGION_MAP)
  if (kind == 5)
  {
    T = textureGrad(hatchPattern, st, dFdx(st), dFdy(st)).r; // mipmapped
  }
#endif
  T = kind == 0 || kind == 6 ? 1.0 : T;
#if defined(HATCH_THRESHOLD_ANTIALIASED)
  float w = fwidth(T);
#endif
  if (kind == 0)
  {
    return 1.0; // blank paper
  }
  if (kind == 6)
  {
    return 0.0; // solid ink
  }
  I = clamp(I * q.y, 0.0, 1.0);
#if defined(HATCH_THRESHOLD_ANTIALIASED)
  float edge = hatchRamp(T, 1.0 - I, w); // the tone snippet's ramp, as hatchThresholdAntialiased
  // screens finer than a pixel fade to the flat tone (as the halftone threshold does)
  return kind == 5 ? edge : mix(edge, I, smoothstep(0.5, 1.0, w));
#elif defined(HATCH_THRESHOLD_SEED)
  return hatchThresholdSeed(T, I, hatchSharpness);
#else
  return hatchThreshold(T, I, hatchSharpness);
#endif
}
#endif
