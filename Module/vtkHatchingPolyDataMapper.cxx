// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingPolyDataMapper.h"

#include "vtkHatchingAutomaticCoordinates.h"
#include "vtkHatchingCellAttributes.h"
#include "vtkHatchingIllustrationTextures.h"
#include "vtkHatchingPatternPlacement.h"
#include "vtkHatchingPointAttributes.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingShaderComposer.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTextureCache.h"
#include "vtkHatchingUniforms.h"
#include "vtkHatchingVectorExporter.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkHardwareSelector.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkShadowMapPass.h"
#include "vtkVersion.h"
#include "vtkWindow.h"

#include <map>
#include <vector>

vtkStandardNewMacro(vtkHatchingPolyDataMapper);

namespace
{
enum ShaderKeyBits
{
  KeyHatching = 1 << 0,
  KeyStrokeMap = 1 << 1,
  KeyNormals = 1 << 2,
  KeyThresholdShift = 3,   // two bits
  KeyCoordinatesShift = 5, // two bits
  KeyToneShift = 7,        // two bits
  KeyLineScreen = 1 << 9,
  KeyInkFromColor = 1 << 10,
  // per-cell attributes (vtkHatchingRegionsFS.glsl), kept apart from the bits above
  KeyRegions = 1 << 20,
  KeyCellTone = 1 << 21
};
// octave blending, tonal art map levels (kept apart from the bits above)
constexpr int KeyOctaves = 1 << 22;
constexpr int KeyTonalArtMap = 1 << 23;
// the tone curve's code (gamma and curve)
constexpr int KeyToneCurve = 1 << 29;
// lightmap (point array or image), paper image
constexpr int KeyLightmapArray = 1 << 26;
constexpr int KeyLightmapImage = 1 << 27;
constexpr int KeyPaperImage = 1 << 28;
// the stroke coverage alone, for vtkHatchingVectorExporter's render
constexpr int KeyCoverage = 1 << 30;
// black ink on white paper: the colours' mix folded away
constexpr int KeyBlackOnWhite = 1 << 24;
// the built-in stroke map (no map set) with scale coherence: computed, not sampled
constexpr int KeyBuiltInStrokeMap = 1 << 25;
// the line screen's fade to its flat tone under scale coherence (periods under 4 pixels)
constexpr int KeyLineFade = 1 << 13;
// ... drawn along the axes of curvature coordinates (not projected object space)
constexpr int KeyCrossAligned = 1 << 11;
// ... straightened towards the seams of those coordinates (their seam distances given)
constexpr int KeyCrossSeams = 1 << 12;

// The style draws black ink on white paper (its default colours): the shader may write
// the paper amount as the colour.
bool UsesBlackOnWhite(vtkHatchingStyle* style)
{
  const double* ink = style->GetInkColor();
  const double* paper = style->GetPaperColor();
  return !style->GetInkFromColor() && ink[0] == 0.0 && ink[1] == 0.0 && ink[2] == 0.0 &&
    paper[0] == 1.0 && paper[1] == 1.0 && paper[2] == 1.0;
}

}

namespace
{
// Compile (through the render window's cache) copies of `shaders`: the cache keeps the
// program under the text VTK's own call will produce, which then finds it compiled.
bool Compiles(vtkOpenGLRenderWindow* renWin, std::map<vtkShader::Type, vtkShader*>& shaders)
{
  std::map<vtkShader::Type, vtkShader*> copies;
  vtkNew<vtkShader> vertex;
  vtkNew<vtkShader> fragment;
  vtkNew<vtkShader> geometry;
  vertex->SetType(vtkShader::Vertex);
  fragment->SetType(vtkShader::Fragment);
  geometry->SetType(vtkShader::Geometry);
  vertex->SetSource(shaders[vtkShader::Vertex]->GetSource());
  fragment->SetSource(shaders[vtkShader::Fragment]->GetSource());
  geometry->SetSource(shaders[vtkShader::Geometry]->GetSource());
  copies[vtkShader::Vertex] = vertex;
  copies[vtkShader::Fragment] = fragment;
  copies[vtkShader::Geometry] = geometry;
  return renWin->GetShaderCache()->ReadyShaderProgram(copies) != nullptr;
}

// A program that compiles and draws nothing (the superclass needs one).
void SetEmptyProgram(std::map<vtkShader::Type, vtkShader*>& shaders)
{
  shaders[vtkShader::Vertex]->SetSource("//VTK::System::Dec\n"
                                        "in vec4 vertexMC;\n"
                                        "void main() { gl_Position = vertexMC; }\n");
  shaders[vtkShader::Fragment]->SetSource("//VTK::System::Dec\n"
                                          "//VTK::Output::Dec\n"
                                          "void main() { discard; }\n");
  shaders[vtkShader::Geometry]->SetSource("");
}
}

//------------------------------------------------------------------------------
vtkHatchingPolyDataMapper::vtkHatchingPolyDataMapper()
  : ShaderState(new vtkHatchingShaderState)
{
  this->Style = vtkSmartPointer<vtkHatchingStyle>::New();
  this->Cells->SetOwner(this);
  this->Textures->SetOwner(this);
  this->Points->SetOwner(this);
  this->Placement->SetOwner(this);
}

//------------------------------------------------------------------------------
vtkHatchingPolyDataMapper::~vtkHatchingPolyDataMapper() = default;

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetStyle(vtkHatchingStyle* style)
{
  if (style == this->Style && style)
  {
    return;
  }
  // The style is not part of the mapper's modification time on purpose: a Modified()
  // here would rebuild buffers and shaders. Shader-relevant changes are detected
  // through the shader key, pattern changes through the pattern time.
  this->Style = style ? style : vtkSmartPointer<vtkHatchingStyle>::New().GetPointer();
}

//------------------------------------------------------------------------------
vtkHatchingStyle* vtkHatchingPolyDataMapper::GetStyle()
{
  return this->Style;
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetHatching(bool on)
{
  // only the shader key changes; no Modified(), so buffers are kept
  this->Hatching = on;
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  // the style's pattern texture in this window (the window's cache keeps it for all its
  // mappers); VTK also calls this with no window (a renderer joining its first window),
  // which must not release the textures of every window
  if (window)
  {
    vtkHatchingTextureCache::Release(window, this->Style);
  }
  this->ReleaseContextResources(window);
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ReleaseContextResources(vtkWindow* window)
{
  this->Textures->ReleaseGraphicsResources(window);
  this->Cells->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::CheckInput()
{
  vtkPolyData* input = this->GetInput();
  if (!input || input->GetMTime() == this->CheckedInputTime)
  {
    return;
  }
  this->CheckedInputTime = input->GetMTime();
  if (input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    vtkWarningMacro("The input has no " << (input->GetNumberOfPoints() ? "cells" : "points")
                                        << ": nothing to hatch.");
    return;
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    return; // points and lines are drawn as the stock mapper draws them
  }
  if (!input->GetPointData()->GetNormals() && !input->GetCellData()->GetNormals())
  {
    vtkWarningMacro("The input has no normals: the light, and so the hatching, is "
                    "computed per facet. Run vtkPolyDataNormals for smooth tone.");
  }
  // a mesh without texture coordinates: automatic coordinates, or object space with a
  // warning saying why (vtkHatchingAutomaticCoordinates, once the pipeline has run)
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ComputeBounds()
{
  // Empty data is culled before it reaches RenderPiece: check it here too.
  this->CheckInput();
  this->Superclass::ComputeBounds();
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  this->CheckInput();
  this->Placement->NewRender(); // the drawn mesh is chosen again
  this->Superclass::RenderPiece(ren, act);
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::UseDrawnInput(vtkRenderer* ren)
{
  // Hardware selection draws the input itself, so that point ids are the input's (the
  // drawn mesh has more points, on its seams); its picture is ids, not strokes.
  vtkPolyData* drawn = this->Placement->GetDrawnInput(this->GetInput(), this->Style,
    this->GetRequestedCoordinateMode(), this->Hatching && !ren->GetSelector());
  if (drawn)
  {
    this->CurrentInput = drawn;
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::UpdateCameraShiftScale(vtkRenderer* ren, vtkActor* act)
{
  // VTK's RenderPiece sets CurrentInput to the input and updates the pipeline (VTK 9.1
  // to 9.7), then uploads the points here when the camera's shift and scale changed:
  // they must be those of the drawn mesh
  this->UseDrawnInput(ren);
  this->Superclass::UpdateCameraShiftScale(ren, act);
}

//------------------------------------------------------------------------------
vtkUnsignedCharArray* vtkHatchingPolyDataMapper::MapScalars(double alpha)
{
  int cellFlag = 0;
  return this->MapScalars(alpha, cellFlag);
}

//------------------------------------------------------------------------------
vtkUnsignedCharArray* vtkHatchingPolyDataMapper::MapScalars(double alpha, int& cellFlag)
{
  // vtkMapper maps the pipeline input's scalars; the drawn mesh may have more points
  vtkDataSet* input = this->Placement->IsDrawnInput(this->CurrentInput)
    ? static_cast<vtkDataSet*>(this->CurrentInput)
    : this->GetInput();
  if (input != this->ColoredInput)
  {
    // vtkMapper reuses its colours while they are newer than the input: not for another
    // mesh with another number of points
    this->ColoredInput = input;
    this->ClearColorArrays();
  }
  return this->Superclass::MapScalars(input, alpha, cellFlag);
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::ComputeShaderKey(vtkRenderer* ren)
{
  if (!this->Hatching)
  {
    return 0;
  }
  vtkHatchingStyle* style = this->Style;
  const int coordinates = this->Placement->ResolveCoordinates(
    this->CurrentInput, style, this->GetRequestedCoordinateMode(), this->Points);
  this->HaveNormals = this->CurrentInput && this->CurrentInput->GetPointData()->GetNormals();
  int key = KeyHatching;
  key |= style->GetMode() == vtkHatchingStyle::StrokeMap ? KeyStrokeMap : 0;
  key |= this->HaveNormals ? KeyNormals : 0;
  key |= style->GetEffectiveThreshold() << KeyThresholdShift;
  key |= coordinates << KeyCoordinatesShift;
  this->Tone = this->GetToneArray() ? style->GetToneSource() : vtkHatchingStyle::ToneFromLight;
  key |= this->Tone << KeyToneShift;
  // per-cell attributes: tone from a cell array, regions
  vtkDataArray* toneArray =
    this->Tone != vtkHatchingStyle::ToneFromLight ? this->GetToneArray() : nullptr;
  this->Cells->Update(this->CurrentInput, toneArray, this->RegionTable);
  key |= this->Cells->GetRegions() ? KeyRegions : 0;
  key |= this->Cells->GetCellTone() ? KeyCellTone : 0;
  key |= style->GetMode() == vtkHatchingStyle::Halftone &&
      style->GetScreen() == vtkHatchingStyle::LineScreen
    ? KeyLineScreen
    : 0;
  key |= vtkHatchingPatternPlacement::UseOctaves(style) ? KeyOctaves : 0;
  key |= vtkHatchingPatternPlacement::UseTonalArtMap(style) ? KeyTonalArtMap : 0;
  // the built-in stroke map is computed where the octave code draws it (scale coherence)
  key |= style->GetMode() == vtkHatchingStyle::StrokeMap &&
      vtkHatchingPatternPlacement::UseOctaves(style) && style->UsesBuiltInStrokeMap()
    ? KeyBuiltInStrokeMap
    : 0;
  // on the curvature coordinates (given or automatic) its rows follow the field and
  // cross it; projected object space keeps the diagonal rows of the other placements
  key |= (key & KeyBuiltInStrokeMap) != 0 && coordinates == vtkHatchingStyle::CurvatureAligned &&
      !this->Placement->IsProjected()
    ? KeyCrossAligned
    : 0;
  key |= (key & KeyCrossAligned) != 0 &&
      this->Placement->GetCurvatureSeamDistances(this->CurrentInput, style)
    ? KeyCrossSeams
    : 0;
  key |= style->GetInkFromColor() ? KeyInkFromColor : 0;
  // The colours are uniforms, but for black ink on white paper (the default) the shader
  // writes the paper amount itself (llvmpipe reads two flat colours per pixel quad for
  // the mix). Like the tone curve's code, the mix is compiled in when the colours first
  // leave black on white, and then kept: one build, none for later colour changes.
  this->ColorsCompiled = this->ColorsCompiled || !UsesBlackOnWhite(style);
  key |= this->ColorsCompiled ? 0 : KeyBlackOnWhite;
  // The tone curve is uniforms, but llvmpipe runs both sides of every branch: its pow and
  // table lookups cost about half of the halftone's per-pixel work even when off. So the
  // code is compiled in from the first frame with a gamma or a curve, and then kept:
  // one build at first use, none for later changes (turning them off included).
  this->ToneCurveCompiled = this->ToneCurveCompiled || style->GetToneGamma() != 1.0 ||
    style->GetToneCurveSamples() != nullptr;
  key |= this->ToneCurveCompiled ? KeyToneCurve : 0;
  this->Textures->Resolve(
    this->CurrentInput, style, vtkHatchingPatternPlacement::HasTCoords(this->CurrentInput));
  key |= this->Textures->GetLightmap() == 1 ? KeyLightmapArray : 0;
  key |= this->Textures->GetLightmap() == 2 ? KeyLightmapImage : 0;
  key |= this->Textures->GetPaperImage() ? KeyPaperImage : 0;
  // The line screen fades to its flat tone where its period is under four pixels (its
  // ramp's inverse width below 2). Under scale coherence that width is (1 + f) times half
  // the wanted tile, so with a tile of four pixels or more (the default line screen: 8)
  // the fade is nothing on every pixel, yet its mix costs a frame about 0.015 of stock's
  // on llvmpipe (Documentation/speed.md): it is compiled in when the tile first falls
  // under four pixels (or a lightmap may coarsen it), and then kept, as the tone curve's
  // code.
  const bool lineOctaves = (key & KeyLineScreen) && (key & KeyOctaves);
  this->LineFadeCompiled = this->LineFadeCompiled ||
    (lineOctaves &&
      (this->Textures->GetLightmap() != 0 ||
        vtkHatchingUniforms::GetOctaveTilePixels(style, ren) < 4.0));
  key |= lineOctaves && this->LineFadeCompiled ? KeyLineFade : 0;
  return key;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingPolyDataMapper::GetToneArray()
{
  return this->Points->GetToneArray(this->CurrentInput, this->Style);
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::GetRequestedCoordinateMode()
{
  return this->CoordinateModeOverride >= 0 ? this->CoordinateModeOverride
                                           : this->Style->GetCoordinateMode();
}

//------------------------------------------------------------------------------
bool vtkHatchingPolyDataMapper::GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  const bool rebuild = this->Superclass::GetNeedToRebuildBufferObjects(ren, act);
  return rebuild ||
    this->Points->NeedsRebuild(this->Style, this->Placement->UseOctaveAxes(this->Style),
      this->GetOctaveLevelFrame(), this->Textures->GetLightmap() == 1,
      this->Tone != vtkHatchingStyle::ToneFromLight) ||
    this->Cells->NeedsRebuild();
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* act)
{
  // The buffers, arrays and textures this mapper owns belong to the context they were
  // made in: VTK's contexts share no objects (OSMesa's each have their own), so a draw
  // in another window with objects of the last one reads buffers that context does not
  // have (a segmentation fault inside OSMesa, on the next draw in the first window).
  // Released in their own context before the draw in the new one; the style keeps its
  // pattern textures per context and is left alone.
  vtkRenderWindow* window = ren->GetRenderWindow();
  if (this->LastWindow && this->LastWindow != window)
  {
    this->LastWindow->MakeCurrent();
    this->ReleaseContextResources(this->LastWindow);
    window->MakeCurrent();
  }
  this->LastWindow = window;
  this->UseDrawnInput(ren); // done before the camera's shift and scale; the same mesh

  const int key = this->ComputeShaderKey(ren) |
    (this->Hatching && vtkHatchingVectorExporter::IsCoverageRender(ren) ? KeyCoverage : 0);
  const bool paperOnSurface = this->Textures->GetPaperOnSurface();
  if (key != this->ShaderKey || paperOnSurface != this->PaperOnSurfaceBuilt)
  {
    this->ShaderKey = key;
    this->PaperOnSurfaceBuilt = paperOnSurface;
    this->ShaderKeyTime.Modified();
  }

  this->Superclass::RenderPieceStart(ren, act);

  if (this->Hatching)
  {
    // the light's tone, from VTK's colour state once the buffers are built: scalar
    // colours (point, cell, or through the colour texture), textures, or the colour
    const bool scalarColors = this->VBOs->GetNumberOfComponents("scalarColor") != 0 ||
      this->HaveCellScalars || this->HaveTextures(act);
    const bool lightOnly =
      this->Style->UsesLightOnlyTone(scalarColors, act->GetProperty()->GetDiffuseColor());
    if (lightOnly != this->LightOnlyTone)
    {
      this->LightOnlyTone = lightOnly;
      this->ShaderKeyTime.Modified();
    }
    this->Textures->Bind(vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()), this->Style);
  }
  // per-cell attributes, built with the buffer objects above
  if (this->Hatching &&
    this->Cells->Bind(vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow())))
  {
    this->ShaderKeyTime.Modified(); // the regions use other kinds of pattern
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* act)
{
  this->Textures->Unbind();
  this->Cells->Unbind();
  this->Superclass::RenderPieceFinish(ren, act);
}

//------------------------------------------------------------------------------
bool vtkHatchingPolyDataMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  // the superclass updates its light and pass state as a side effect: call it first
  const bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
  return rebuild || cellBO.ShaderSourceTime < this->ShaderKeyTime;
}

//------------------------------------------------------------------------------
bool vtkHatchingPolyDataMapper::IsHatchedPrimitive(vtkActor* act) const
{
  if (!this->Hatching || this->DrawingVertices || this->ShaderFailed())
  {
    return false;
  }
  if (act->GetProperty()->GetRepresentation() != VTK_SURFACE)
  {
    return false;
  }
  return this->LastBoundBO == &this->Primitives[PrimitiveTris] ||
    this->LastBoundBO == &this->Primitives[PrimitiveTriStrips];
}

//------------------------------------------------------------------------------
bool vtkHatchingPolyDataMapper::ShaderFailed() const
{
  return this->FailedShaderKeyTime != 0 &&
    this->FailedShaderKeyTime == this->ShaderKeyTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ComputeShaderState(vtkRenderer* ren, vtkActor* act)
{
  vtkHatchingStyle* style = this->Style;
  vtkHatchingShaderState& state = *this->ShaderState;
  state = vtkHatchingShaderState();
  state.StrokeMap = style->GetMode() == vtkHatchingStyle::StrokeMap;
  state.LineScreen = !state.StrokeMap && style->GetScreen() == vtkHatchingStyle::LineScreen;
  state.Threshold = style->GetEffectiveThreshold();
  state.Coordinates = this->Placement->GetCoordinates();
  // VTK's state for this primitive, as its own shader code reads it: lighting code runs
  // for a light complexity above 0 (VTK takes 0 for no lights unless PBR), and the
  // vertex shader declares normalMC when it lights with 3-component point normals
  const auto info = this->PrimitiveInfo.find(this->LastBoundBO);
  const int complexity = info != this->PrimitiveInfo.end() ? info->second.LastLightComplexity : 0;
  const int lights = info != this->PrimitiveInfo.end() ? info->second.LastLightCount : 0;
  const bool pbr = act->GetProperty()->GetInterpolation() == VTK_PBR;
  state.Lit = complexity > 0 && (pbr || lights > 0);
  state.Coverage = (this->ShaderKey & KeyCoverage) != 0;
  state.NormalMC = state.Coordinates == vtkHatchingStyle::ObjectSpace && this->HaveNormals &&
    complexity > 0 && this->VBOs->GetNumberOfComponents("normalMC") == 3;
  state.Octaves = vtkHatchingPatternPlacement::UseOctaves(style);
  state.OctaveAxes = this->Placement->UseOctaveAxes(style);
  state.OctaveVertexLevel = this->GetOctaveLevelFrame() != vtkHatchingPointAttributes::NoFrame;
  state.TonalArtMap = vtkHatchingPatternPlacement::UseTonalArtMap(style);
  state.CrossHatch = (this->ShaderKey & KeyBuiltInStrokeMap) != 0;
  state.CrossAligned = (this->ShaderKey & KeyCrossAligned) != 0 && state.OctaveVertexLevel;
  state.CrossSeams = (this->ShaderKey & KeyCrossSeams) != 0 && state.CrossAligned;
  state.Lightmap = this->Textures->GetLightmap();
  state.PaperImage = this->Textures->GetPaperImage();
  state.PaperOnSurface = this->Textures->GetPaperOnSurface();
  state.Tone = this->Tone;
  state.CellTone = this->Cells->GetCellTone();
  state.Regions = this->Cells->GetRegions();
  const int regionPatterns = this->Cells->GetRegionPatterns();
  const int screens = (1 << vtkHatchingRegionTable::CrossHatch) |
    (1 << vtkHatchingRegionTable::Dots) | (1 << vtkHatchingRegionTable::Stipple);
  state.RegionScreens = state.Regions && (regionPatterns & screens) != 0;
  state.RegionMap =
    state.Regions && (regionPatterns & (1 << vtkHatchingRegionTable::StrokeMap)) != 0;
  state.InkFromColor = style->GetInkFromColor();
  state.BlackOnWhite = (this->ShaderKey & KeyBlackOnWhite) != 0 && !state.PaperImage;
  // an unlit surface has no light to take the tone from: it keeps its colour's
  state.LightOnly = this->LightOnlyTone && state.Lit;
  state.ToneCurve = this->ToneCurveCompiled;
  state.LineFade = (this->ShaderKey & KeyLineFade) != 0;
  // VTK's edge code (a geometry shader computing emix) runs for the triangles of a
  // surface with visible edges
  state.Edges =
    this->DrawingEdges(ren, act) && this->LastBoundBO == &this->Primitives[PrimitiveTris];
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  // vtkProperty::EdgeOpacity (VTK 9.4): VTK's edge code fades the edges by it
  state.EdgeOpacity = state.Edges;
#endif
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::BuildShaders(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  this->HatchedShaderBuilt = false;
  // the primitive being built is bound (LastBoundBO), its light complexity known
  this->HatchedShaderBuilt = this->IsHatchedPrimitive(act);
  if (this->HatchedShaderBuilt)
  {
    this->ComputeShaderState(ren, act);
  }
  this->Superclass::BuildShaders(shaders, ren, act);
  // vtkOpenGLPolyDataMapper::UpdateShaders reads the modification time of the program
  // the shader cache returns without checking it (VTK 9.1): a program that does not
  // compile is a null dereference there, on this frame or the next. So the program is
  // compiled here first (the cache then returns it to the superclass without compiling
  // again). A hatching program that fails gives the stock one until the settings change;
  // if that fails too, a program that draws nothing.
  if (!renWin || Compiles(renWin, shaders))
  {
    return;
  }
  if (this->HatchedShaderBuilt)
  {
    vtkErrorMacro("The hatching shader failed to compile for these settings (mode "
      << this->Style->GetMode() << ", threshold " << this->Style->GetEffectiveThreshold()
      << ", coordinates " << this->Placement->GetCoordinates() << ", shader key " << this->ShaderKey
      << "); the surface is drawn with VTK's own shading until the settings change.");
    this->FailedShaderKeyTime = this->ShaderKeyTime.GetMTime();
    this->HatchedShaderBuilt = false;
    for (auto& shader : shaders)
    {
      shader.second->SetSource("");
    }
    this->Superclass::BuildShaders(shaders, ren, act);
    if (Compiles(renWin, shaders))
    {
      return;
    }
  }
  vtkErrorMacro("VTK's own shader for this draw failed to compile as well; it is left out.");
  SetEmptyProgram(shaders);
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ReplaceShaderRenderPass(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act, bool prePass)
{
  // vtkShadowMapPass dims the lights in VTK's lighting code, and its code reads
  // vertexVC, which VTK declares only for lit draws: an unlit draw under it does not
  // compile (VTK 9.1's own mapper then crashes). Unlit, there is no light to dim, so the
  // shadow pass is left out of this draw's shader (its uniforms then go unused) and the
  // other passes edit it as usual.
  vtkInformation* keys = act->GetPropertyKeys();
  vtkInformationObjectBaseVectorKey* passes = vtkOpenGLRenderPass::RenderPasses();
  std::vector<vtkObjectBase*> shadowPasses;
  if (!act->GetProperty()->GetLighting() && keys && keys->Has(passes))
  {
    for (int i = 0; i < keys->Length(passes); ++i)
    {
      if (vtkShadowMapPass::SafeDownCast(keys->Get(passes, i)))
      {
        shadowPasses.push_back(keys->Get(passes, i));
      }
    }
  }
  for (vtkObjectBase* pass : shadowPasses)
  {
    passes->Remove(keys, pass);
  }
  this->Superclass::ReplaceShaderRenderPass(shaders, ren, act, prePass);
  for (vtkObjectBase* pass : shadowPasses)
  {
    passes->Append(keys, pass); // the pass removes itself when it is done
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ReplaceShaderLight(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  ++this->ShaderBuildCount;
  const bool hatched = this->HatchedShaderBuilt;
  if (hatched)
  {
    // Declarations go before VTK's lighting uniforms, which consume the tag; the
    // material statements before VTK's lighting code (which replaces the first tag and
    // re-appends it), after its colour code.
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkShaderProgram::Substitute(fs, "//VTK::System::Dec",
      "//VTK::System::Dec\n" + vtkHatchingShaderComposer::FragmentExtensions(*this->ShaderState),
      false);
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec",
      vtkHatchingShaderComposer::FragmentDeclarations(*this->ShaderState) + "//VTK::Light::Dec");
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl",
      vtkHatchingShaderComposer::MaterialImplementation(*this->ShaderState) + "//VTK::Light::Impl",
      false);
    shaders[vtkShader::Fragment]->SetSource(fs);
  }

  this->Superclass::ReplaceShaderLight(shaders, ren, act);

  if (hatched)
  {
    // After VTK's lighting code, which ends by writing gl_FragData[0] and re-appends
    // the tag; keep the tag for later passes.
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl",
      vtkHatchingShaderComposer::FragmentImplementation(*this->ShaderState) +
        "  //VTK::Light::Impl\n",
      false);
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ReplaceShaderTCoord(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  // The stock path passes texture coordinates only when the actor has a texture, so
  // the mapper passes its own inputs under its own names: a copy of the texture
  // coordinates (attribute hatchTCoordMC), or the model position and normal.
  if (this->HatchedShaderBuilt)
  {
    const vtkHatchingShaderComposer::Outputs out =
      vtkHatchingShaderComposer::VertexOutputs(*this->ShaderState);
    std::string vs = shaders[vtkShader::Vertex]->GetSource();
    vtkShaderProgram::Substitute(
      vs, "//VTK::TCoord::Dec", out.VertexDeclarations + "//VTK::TCoord::Dec");
    vtkShaderProgram::Substitute(
      vs, "//VTK::TCoord::Impl", out.VertexImplementation + "//VTK::TCoord::Impl");
    shaders[vtkShader::Vertex]->SetSource(vs);
    // With a geometry shader (edges, wide lines) the varyings pass through it; VTK
    // renames the fragment shader's VSOutput inputs to GSOutput then.
    std::string gs = shaders[vtkShader::Geometry]->GetSource();
    if (!gs.empty())
    {
      vtkShaderProgram::Substitute(
        gs, "//VTK::TCoord::Dec", out.GeometryDeclarations + "//VTK::TCoord::Dec");
      vtkShaderProgram::Substitute(
        gs, "//VTK::TCoord::Impl", out.GeometryImplementation + "//VTK::TCoord::Impl");
      shaders[vtkShader::Geometry]->SetSource(gs);
    }
  }
  this->Superclass::ReplaceShaderTCoord(shaders, ren, act);
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* poly = this->CurrentInput;
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  // tone from data through the per-point buffer, unless it is a cell array
  vtkDataArray* pointTone =
    this->Tone != vtkHatchingStyle::ToneFromLight && !this->Cells->GetCellTone()
    ? this->GetToneArray()
    : nullptr;
  vtkDataArray* lightmap = this->Textures->GetLightmap() == 1
    ? vtkHatchingIllustrationTextures::GetLightmapArray(poly, this->Style)
    : nullptr;
  // curvature-aligned stroke coordinates whatever the mode (a mode change then needs no
  // rebuild); CurrentInput is the input being built
  this->Points->Build(this->VBOs, renWin, poly, this->Style,
    this->Placement->UseOctaveAxes(this->Style), this->GetOctaveLevelFrame(),
    this->Placement->GetCurvatureCoordinates(
      poly, this->Style, this->GetRequestedCoordinateMode(), this->Points),
    this->Placement->GetCurvatureSeamDistances(poly, this->Style), pointTone, lightmap);
  this->Superclass::BuildBufferObjects(ren, act);
  this->Cells->Build(renWin, this->CurrentInput, this->Style,
    this->Cells->GetCellTone() ? this->GetToneArray() : nullptr, this->CellCellMap,
    act->GetProperty()->GetRepresentation());
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);

  vtkHatchingUniforms::Draw draw;
  draw.Style = this->Style;
  draw.Renderer = ren;
  draw.Coordinates = this->Placement->GetCoordinates();
  draw.Input = this->CurrentInput;
  draw.Positions = this->VBOs->GetVBO("vertexMC");
  draw.Textures = this->Textures;
  draw.Cells = this->Cells;
  vtkHatchingUniforms::Set(cellBO.Program, draw);
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::GetOctaveLevelFrame()
{
  return this->Placement->GetOctaveLevelFrame(
    this->Style, this->Hatching, this->Cells->GetRegions());
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Hatching: " << (this->Hatching ? "On" : "Off") << "\n";
  os << indent << "CoordinateModeOverride: " << this->CoordinateModeOverride << "\n";
  os << indent << "PatternUploadCount: " << this->GetPatternUploadCount() << "\n";
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
  os << indent << "CellBufferUploadCount: " << this->GetCellBufferUploadCount() << "\n";
  os << indent << "ImageUploadCount: " << this->GetImageUploadCount() << "\n";
  os << indent << "PatternPlacement:\n";
  this->Placement->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Style:\n";
  this->Style->PrintSelf(os, indent.GetNextIndent());
  os << indent << "RegionTable: " << this->RegionTable.GetPointer() << "\n";
  if (this->RegionTable)
  {
    this->RegionTable->PrintSelf(os, indent.GetNextIndent());
  }
}

//------------------------------------------------------------------------------
// Per-cell attributes and regions (vtkHatchingRegionsFS.glsl)
//------------------------------------------------------------------------------

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetRegionTable(vtkHatchingRegionTable* table)
{
  // not part of the mapper's time (as the style): the shader key and the cell
  // attribute state pick the change up
  this->RegionTable = table;
}

//------------------------------------------------------------------------------
vtkHatchingRegionTable* vtkHatchingPolyDataMapper::GetRegionTable()
{
  return this->RegionTable;
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::GetPatternUploadCount()
{
  return this->Textures->GetPatternUploadCount();
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::GetImageUploadCount()
{
  return this->Textures->GetImageUploadCount();
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::GetCellBufferUploadCount()
{
  return this->Cells->GetUploadCount();
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::GetAutomaticCoordinatesComputeCount()
{
  return this->Placement->GetAutomaticCoordinates()->GetComputeCount();
}

//------------------------------------------------------------------------------
double vtkHatchingPolyDataMapper::GetAutomaticCoordinatesSeconds()
{
  return this->Placement->GetAutomaticCoordinates()->GetComputeSeconds();
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::GetUsedCoordinateMode()
{
  return this->Placement->GetUsedCoordinateMode();
}

//------------------------------------------------------------------------------
bool vtkHatchingPolyDataMapper::GetUsedProjectedCoordinates()
{
  return this->Placement->IsProjected();
}
