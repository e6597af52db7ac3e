// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingUniforms.h"

#include "vtkHatchingCellAttributes.h"
#include "vtkHatchingIllustrationTextures.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingWindowToImageFilter.h"

#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkWindow.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// Size of one coordinate unit (see vtkHatchingStyle) per coordinate mode.
constexpr double TCoordUnit = 1.0 / 256.0;
constexpr double ScreenUnit = 1.0;
constexpr int RegionSlots = vtkHatchingRegionTable::MaximumNumberOfRegions;
}

//------------------------------------------------------------------------------
void vtkHatchingUniforms::Set(vtkShaderProgram* program, const Draw& draw)
{
  // (the pattern matrix: the ink colour is unused when the ink comes from the colour)
  // (region patterns use their own matrices: hatchRegionParams)
  if (!program ||
    (!program->IsUniformUsed("hatchPatternMatrix") && !program->IsUniformUsed("hatchRegionParams")))
  {
    return;
  }
  vtkHatchingStyle* style = draw.Style;
  vtkRenderer* ren = draw.Renderer;
  if (program->IsUniformUsed("hatchPattern"))
  {
    // bound only when sampled (the line screen is computed)
    const int unit = draw.Textures->BindPattern();
    if (unit >= 0)
    {
      program->SetUniformi("hatchPattern", unit);
    }
  }
  if (program->IsUniformUsed("hatchOctaveLayers"))
  {
    const int unit = draw.Textures->BindOctaveLayers();
    if (unit >= 0)
    {
      program->SetUniformi("hatchOctaveLayers", unit);
    }
  }

  // pattern matrix: rotate the hatch coordinates, then scale one tile to [0,1]
  double tileUnits[2];
  style->GetPatternTileUnits(tileUnits);
  double unit = ScreenUnit;
  if (draw.Coordinates == vtkHatchingStyle::TextureCoordinates)
  {
    unit = TCoordUnit;
  }
  else if (draw.Coordinates == vtkHatchingStyle::ObjectSpace)
  {
    unit = 1.0; // the shader converts model lengths to units (hatchObjectScale)
    SetObjectSpaceParameters(program, draw);
  }
  else if (draw.Coordinates == vtkHatchingStyle::CurvatureAligned)
  {
    unit = 1.0; // as in object space
    SetObjectUnitParameters(program, draw);
  }
  const double angle = style->GetAngle() * M_PI / 180.0;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double strokeScale = GetStrokeScale(style, ren);
  const double sx = 1.0 / (unit * strokeScale * tileUnits[0]);
  const double sy = 1.0 / (unit * strokeScale * tileUnits[1]);
  float matrix[4] = { static_cast<float>(sx * c), static_cast<float>(sx * s),
    static_cast<float>(-sy * s), static_cast<float>(sy * c) };
  float offset[2] = { 0.0f, 0.0f };
  if (draw.Coordinates == vtkHatchingStyle::ScreenSpace)
  {
    SetTileParameters(ren, matrix, offset);
  }
  program->SetUniform4f("hatchPatternMatrix", matrix);
  program->SetUniform2f("hatchPatternOffset", offset);
  program->SetUniformf("hatchSharpness", static_cast<float>(style->GetSharpness()));
  // (black ink on white paper compiles the colours in: HATCH_BLACK_ON_WHITE)
  if (program->IsUniformUsed("hatchInkColor"))
  {
    program->SetUniform3f("hatchInkColor", style->GetInkColor());
  }
  if (program->IsUniformUsed("hatchPaperColor"))
  {
    program->SetUniform3f("hatchPaperColor", style->GetPaperColor());
  }
  const int cellUnit = draw.Cells->GetCellDataUnit();
  if (cellUnit >= 0 && program->IsUniformUsed("hatchCellData"))
  {
    program->SetUniformi("hatchCellData", cellUnit);
  }
  if (draw.Cells->GetRegions())
  {
    SetRegionParameters(program, draw, unit, strokeScale);
  }
  SetCoherenceParameters(program, draw);
  SetOctaveLevelParameters(program, draw);
  SetIllustrationParameters(program, draw);
}

//------------------------------------------------------------------------------
double vtkHatchingUniforms::GetStrokeScale(vtkHatchingStyle* style, vtkRenderer* renderer)
{
  // the style's, times the factor of a print export in progress (read here, at render
  // time: the style is the user's and stays as it is)
  return style->GetStrokeScale() * vtkHatchingWindowToImageFilter::GetStrokeFactor(renderer);
}

//------------------------------------------------------------------------------
double vtkHatchingUniforms::GetOctaveTilePixels(vtkHatchingStyle* style, vtkRenderer* renderer)
{
  // octaves: one tile spans StrokeScale * tileUnits pixels, as in screen space; in a
  // magnified picture drawn in tiles (SetTileParameters) that many window pixels times
  // the tile scale, so the picture is the window's, magnified
  double tileUnits[2];
  style->GetPatternTileUnits(tileUnits);
  const double tile = 0.5 * (tileUnits[0] + tileUnits[1]);
  int scale[2] = { 1, 1 };
  vtkWindow* window = renderer ? renderer->GetVTKWindow() : nullptr;
  if (window)
  {
    window->GetTileScale(scale);
  }
  const double magnification = 0.5 * (std::max(scale[0], 1) + std::max(scale[1], 1));
  return GetStrokeScale(style, renderer) * tile * magnification;
}

//------------------------------------------------------------------------------
void vtkHatchingUniforms::SetCoherenceParameters(vtkShaderProgram* program, const Draw& draw)
{
  vtkHatchingStyle* style = draw.Style;
  if (program->IsUniformUsed("hatchOctaveRate"))
  {
    program->SetUniformf(
      "hatchOctaveRate", static_cast<float>(1.0 / GetOctaveTilePixels(style, draw.Renderer)));
  }
  // (a tonal art map uses the table alone: its tone correction)
  if (program->IsUniformUsed("hatchOctaveShare") || program->IsUniformUsed("hatchOctaveTable"))
  {
    float share = 0.5f;
    const std::vector<float>* table = style->GetOctaveTable(share);
    if (table && program->IsUniformUsed("hatchOctaveTable"))
    {
      program->SetUniform1fv("hatchOctaveTable", static_cast<int>(table->size()), table->data());
    }
    if (program->IsUniformUsed("hatchOctaveShare"))
    {
      program->SetUniformf("hatchOctaveShare", share);
    }
  }
  if (program->IsUniformUsed("hatchTamLevels"))
  {
    // the levels of the last upload (none if the map could not be used: the finest alone)
    program->SetUniformf(
      "hatchTamLevels", static_cast<float>(std::max(1, draw.Textures->GetPatternLevels())));
  }
  // tone curve: uniforms only (the style resamples the curve when it changes); none
  // until it is first used (the mapper compiles its code in then)
  if (!program->IsUniformUsed("hatchToneGamma") && !program->IsUniformUsed("hatchToneCurveOn"))
  {
    return;
  }
  program->SetUniformf("hatchToneGamma", static_cast<float>(style->GetToneGamma()));
  const std::vector<float>* curve = style->GetToneCurveSamples();
  program->SetUniformi("hatchToneCurveOn", curve ? 1 : 0);
  if (curve && program->IsUniformUsed("hatchToneCurve"))
  {
    program->SetUniform1fv("hatchToneCurve", static_cast<int>(curve->size()), curve->data());
  }
}

//------------------------------------------------------------------------------
void vtkHatchingUniforms::SetOctaveLevelParameters(vtkShaderProgram* program, const Draw& draw)
{
  if (!program->IsUniformUsed("hatchViewportHalf") || !draw.Renderer)
  {
    return;
  }
  // the octave level per vertex: the viewport's pixels per unit of normalized device
  // coordinates (a tile's, while a magnified picture is drawn in tiles: VTK's camera
  // then projects the tile onto the whole viewport), and the buffer's coordinate scale
  int size[2] = { 1, 1 };
  int origin[2] = { 0, 0 };
  draw.Renderer->GetTiledSizeAndOrigin(size, size + 1, origin, origin + 1);
  const float half[2] = { 0.5f * static_cast<float>(std::max(size[0], 1)),
    0.5f * static_cast<float>(std::max(size[1], 1)) };
  program->SetUniform2f("hatchViewportHalf", half);
  float scale[3] = { 1.0f, 1.0f, 1.0f };
  vtkOpenGLVertexBufferObject* positions = draw.Positions;
  if (positions && positions->GetCoordShiftAndScaleEnabled())
  {
    const std::vector<double>& k = positions->GetScale();
    for (std::size_t i = 0; i < 3 && i < k.size(); ++i)
    {
      scale[i] = static_cast<float>(k[i] != 0.0 ? k[i] : 1.0);
    }
  }
  program->SetUniform3f("hatchFrameScale", scale);
}

//------------------------------------------------------------------------------
void vtkHatchingUniforms::SetTileParameters(vtkRenderer* ren, float matrix[4], float offset[2])
{
  // A magnified picture (vtkRenderLargeImage, vtkWindowToImageFilter::SetScale) is drawn
  // in tiles: the window shows the tile whose lower left corner is at TileViewport times
  // the picture's size (the window's size times the tile scale). Screen-space patterns
  // are placed in the picture's pixels divided by the tile scale, so tiles join without
  // seams and the picture looks like the window, magnified. On screen: no change.
  vtkWindow* window = ren ? ren->GetVTKWindow() : nullptr;
  if (!window)
  {
    return;
  }
  int scale[2];
  window->GetTileScale(scale);
  double tile[4];
  window->GetTileViewport(tile);
  const int* size = window->GetSize();
  if (scale[0] < 1 || scale[1] < 1 ||
    (scale[0] == 1 && scale[1] == 1 && tile[0] == 0.0 && tile[1] == 0.0))
  {
    return;
  }
  // GetSize() is the whole picture's size while tiling (window size times tile scale)
  const double origin[2] = { std::round(tile[0] * size[0]), std::round(tile[1] * size[1]) };
  for (int row = 0; row < 2; ++row)
  {
    matrix[2 * row] /= scale[0];
    matrix[2 * row + 1] /= scale[1];
    // the pattern repeats with period 1 in its coordinates: keep the offset small
    const double st = matrix[2 * row] * origin[0] + matrix[2 * row + 1] * origin[1];
    offset[row] = static_cast<float>(st - std::floor(st));
  }
}

//------------------------------------------------------------------------------
void vtkHatchingUniforms::SetObjectSpaceParameters(vtkShaderProgram* program, const Draw& draw)
{
  float shift[3] = { 0.0f, 0.0f, 0.0f };
  float scale[3] = { 1.0f, 1.0f, 1.0f };
  vtkOpenGLVertexBufferObject* positions = draw.Positions;
  if (positions && positions->GetCoordShiftAndScaleEnabled())
  {
    const std::vector<double>& s = positions->GetShift();
    const std::vector<double>& k = positions->GetScale();
    for (std::size_t i = 0; i < 3 && i < s.size() && i < k.size(); ++i)
    {
      shift[i] = static_cast<float>(s[i]);
      scale[i] = static_cast<float>(k[i] != 0.0 ? k[i] : 1.0);
    }
  }
  program->SetUniform3f("hatchVertexShift", shift);
  program->SetUniform3f("hatchVertexScale", scale);
  SetObjectUnitParameters(program, draw);
}

//------------------------------------------------------------------------------
void vtkHatchingUniforms::SetObjectUnitParameters(vtkShaderProgram* program, const Draw& draw)
{
  // the stroke coordinates are model lengths: one unit is ObjectUnit, as in object
  // space (0: 1/512 of the bounds' diagonal)
  double length = draw.Style->GetObjectUnit();
  if (length <= 0.0)
  {
    double bounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    if (draw.Input)
    {
      draw.Input->GetBounds(bounds);
    }
    const double dx = bounds[1] - bounds[0];
    const double dy = bounds[3] - bounds[2];
    const double dz = bounds[5] - bounds[4];
    const double diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
    length = (std::isfinite(diagonal) && diagonal > 0.0 ? diagonal : 1.0) / 512.0;
  }
  program->SetUniformf("hatchObjectScale", static_cast<float>(1.0 / length));
}

//------------------------------------------------------------------------------
void vtkHatchingUniforms::SetRegionParameters(
  vtkShaderProgram* program, const Draw& draw, double unit, double strokeScale)
{
  if (!program->IsUniformUsed("hatchRegionParams"))
  {
    return;
  }
  vtkHatchingCellAttributes* cells = draw.Cells;
  if (cells->GetRegionScreensUnit() >= 0)
  {
    program->SetUniformi("hatchRegionScreens", cells->GetRegionScreensUnit());
  }
  vtkHatchingStyle* style = draw.Style;
  double mapUnits[2];
  style->GetPatternTileUnits(mapUnits);
  float matrices[RegionSlots][4] = {};
  float params[RegionSlots][4] = {};
  const int used = cells->GetNumberOfSlots();
  for (int slot = 0; slot < used; ++slot)
  {
    int pattern = vtkHatchingRegionTable::Lines;
    double angle = 0.0;
    double spacing = 1.0;
    double intensity = 0.5;
    cells->LookUpSlot(slot, pattern, angle, spacing, intensity);
    // screens span 8 units per period, the style's map its own tile
    const bool map = pattern == vtkHatchingRegionTable::StrokeMap;
    const double a = (style->GetAngle() + angle) * M_PI / 180.0;
    const double base = unit * strokeScale * spacing;
    const double sx = 1.0 / (base * (map ? mapUnits[0] : 8.0));
    const double sy = 1.0 / (base * (map ? mapUnits[1] : 8.0));
    matrices[slot][0] = static_cast<float>(sx * std::cos(a));
    matrices[slot][1] = static_cast<float>(sx * std::sin(a));
    matrices[slot][2] = static_cast<float>(-sy * std::sin(a));
    matrices[slot][3] = static_cast<float>(sy * std::cos(a));
    params[slot][0] = static_cast<float>(pattern);
    params[slot][1] = static_cast<float>(intensity);
  }
  program->SetUniform4fv("hatchRegionMatrix", RegionSlots, matrices);
  program->SetUniform4fv("hatchRegionParams", RegionSlots, params);
}

//------------------------------------------------------------------------------
void vtkHatchingUniforms::SetIllustrationParameters(vtkShaderProgram* program, const Draw& draw)
{
  vtkHatchingStyle* style = draw.Style;
  vtkHatchingIllustrationTextures* textures = draw.Textures;
  if (program->IsUniformUsed("hatchLightmapOctaves"))
  {
    program->SetUniformf("hatchLightmapOctaves", static_cast<float>(style->GetLightmapOctaves()));
  }
  if (textures->GetLightmapUnit() >= 0 && program->IsUniformUsed("hatchLightmap"))
  {
    program->SetUniformi("hatchLightmap", textures->GetLightmapUnit());
  }
  if (!program->IsUniformUsed("hatchPaperImage"))
  {
    return;
  }
  if (textures->GetPaperUnit() >= 0)
  {
    program->SetUniformi("hatchPaperImage", textures->GetPaperUnit());
  }
  // on screen the paper's texels follow the strokes' units in print export
  const bool onSurface = textures->GetPaperOnSurface();
  const double scale = style->GetPaperScale() *
    (onSurface ? 1.0 : vtkHatchingWindowToImageFilter::GetStrokeFactor(draw.Renderer));
  float matrix[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  float offset[2] = { 0.0f, 0.0f };
  if (onSurface)
  {
    // one image spans PaperScale texture-coordinate units
    matrix[0] = matrix[3] = static_cast<float>(1.0 / scale);
  }
  else
  {
    // one texel spans PaperScale pixels, in the whole picture's pixels when tiled
    const int* size = textures->GetPaperSize();
    matrix[0] = static_cast<float>(1.0 / (scale * size[0]));
    matrix[3] = static_cast<float>(1.0 / (scale * size[1]));
    SetTileParameters(draw.Renderer, matrix, offset);
  }
  program->SetUniform4f("hatchPaperMatrix", matrix);
  program->SetUniform2f("hatchPaperOffset", offset);
  program->SetUniformf("hatchPaperGrain", static_cast<float>(style->GetPaperGrain()));
}
