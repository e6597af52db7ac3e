// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingPolyDataMapper.h"

#include "vtkHatchingMath.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingShaderComposer.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingVectorExporter.h"
#include "vtkHatchingWindowToImageFilter.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCellToVTKCellMap.h"
#include "vtkOpenGLError.h" // also brings in the GL loader (glew in 9.1, glad in 9.4+)
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectCache.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkShadowMapPass.h"
#include "vtkStringArray.h"
#include "vtkTextureObject.h"
#include "vtkVersion.h"
#include "vtkWindow.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkHatchingPolyDataMapper);

namespace
{
// Size of one coordinate unit (see vtkHatchingStyle) per coordinate mode.
constexpr double TCoordUnit = 1.0 / 256.0;
constexpr double ScreenUnit = 1.0;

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

// Adds every triangle's metric (times its area) into the sums of its corners, metric
// as (H_ss, H_st), H_tt being 1 - H_ss, and the areas into weight. Points xyz and
// coordinates st of the types that the arrays hold, `pc` and `sc` components each.
template <typename PointType, typename CoordType>
void AddTriangleMetrics(vtkPolyData* poly, const PointType* xyz, int pc, const CoordType* st,
  int sc, float* sum, float* weight)
{
  const vtkIdType n = poly->GetNumberOfPoints();
  auto addTriangle = [&](vtkIdType i0, vtkIdType i1, vtkIdType i2)
  {
    const vtkIdType ids[3] = { i0, i1, i2 };
    for (const vtkIdType id : ids)
    {
      if (id < 0 || id >= n)
      {
        return; // a malformed cell: no metric from it (and no read past the arrays)
      }
    }
    glm::dvec3 p[3];
    glm::dvec2 c[3];
    for (int k = 0; k < 3; ++k)
    {
      const PointType* x = xyz + ids[k] * pc;
      const CoordType* t = st + ids[k] * sc;
      p[k] = glm::dvec3(x[0], x[1], x[2]);
      c[k] = glm::dvec2(t[0], t[1]);
    }
    glm::dvec3 H;
    if (vtkHatching::TriangleTCoordMetric(p, c, H))
    {
      const double area = glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
      for (const vtkIdType id : ids)
      {
        sum[2 * id] += static_cast<float>(area * H.x);
        sum[2 * id + 1] += static_cast<float>(area * H.y);
        weight[id] += static_cast<float>(area);
      }
    }
  };
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  // polygons as fans, strips as their triangles
  auto polys = vtk::TakeSmartPointer(poly->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(npts, pts);
    for (vtkIdType k = 2; k < npts; ++k)
    {
      addTriangle(pts[0], pts[k - 1], pts[k]);
    }
  }
  auto strips = vtk::TakeSmartPointer(poly->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    strips->GetCurrentCell(npts, pts);
    for (vtkIdType k = 2; k < npts; ++k)
    {
      addTriangle(pts[k - 2], pts[k - 1], pts[k]);
    }
  }
}

// The values of an array of T in place, or a copy as T of an array of another type.
template <typename T>
const T* ValuesOf(vtkDataArray* array, std::vector<T>& copy)
{
  if (auto* typed = vtkAOSDataArrayTemplate<T>::FastDownCast(array))
  {
    return typed->GetPointer(0);
  }
  copy.resize(static_cast<std::size_t>(array->GetNumberOfValues()));
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
  {
    copy[static_cast<std::size_t>(i)] = static_cast<T>(array->GetVariantValue(i).ToDouble());
  }
  return copy.data();
}

// The metric of the texture coordinates at every point (vtkHatching::TriangleTCoordMetric
// of the triangles around it, weighted by their areas; isotropic where none has area)
// as (H_ss, H_st) (the trace is 1), from which the vertex shader takes the per-axis
// octaves of the style's pattern axes (vtkHatching::OctaveAxes). Computed when the
// buffers are built, so the fragment shader takes one input instead of the position's
// derivatives and a log2 per pixel. The sums go straight into the output (fresh memory
// is paid for by the page on millions of points: as little of it as possible).
void ComputeTCoordMetric(vtkPolyData* poly, vtkDataArray* tcoords, vtkFloatArray* out)
{
  const vtkIdType n = poly->GetNumberOfPoints();
  out->SetNumberOfComponents(2);
  out->SetNumberOfTuples(n);
  float* sum = out->GetPointer(0);
  std::fill(sum, sum + 2 * n, 0.0f);
  std::vector<float> weight(static_cast<std::size_t>(n), 0.0f);
  vtkDataArray* points = poly->GetPoints()->GetData();
  const int pc = points->GetNumberOfComponents();
  const int sc = tcoords->GetNumberOfComponents();
  std::vector<float> floatPoints;
  std::vector<double> doublePoints;
  std::vector<float> floatCoords;
  std::vector<double> doubleCoords;
  const bool doubleP = points->GetDataType() == VTK_DOUBLE;
  const bool doubleC = tcoords->GetDataType() == VTK_DOUBLE;
  if (doubleP && doubleC)
  {
    AddTriangleMetrics(poly, ValuesOf(points, doublePoints), pc, ValuesOf(tcoords, doubleCoords),
      sc, sum, weight.data());
  }
  else if (doubleP)
  {
    AddTriangleMetrics(poly, ValuesOf(points, doublePoints), pc, ValuesOf(tcoords, floatCoords), sc,
      sum, weight.data());
  }
  else if (doubleC)
  {
    AddTriangleMetrics(poly, ValuesOf(points, floatPoints), pc, ValuesOf(tcoords, doubleCoords), sc,
      sum, weight.data());
  }
  else
  {
    AddTriangleMetrics(poly, ValuesOf(points, floatPoints), pc, ValuesOf(tcoords, floatCoords), sc,
      sum, weight.data());
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float w = weight[static_cast<std::size_t>(i)];
    sum[2 * i] = w > 0.0f ? sum[2 * i] / w : 0.5f; // none with area: isotropic
    sum[2 * i + 1] = w > 0.0f ? sum[2 * i + 1] / w : 0.0f;
  }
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

// A vtkShadowMapPass is among the render passes drawing `act` (they list themselves
// in its property keys while they render).
bool UnderShadowMapPass(vtkActor* act)
{
  vtkInformation* keys = act->GetPropertyKeys();
  vtkInformationObjectBaseVectorKey* passes = vtkOpenGLRenderPass::RenderPasses();
  if (!keys || !keys->Has(passes))
  {
    return false;
  }
  for (int i = 0; i < keys->Length(passes); ++i)
  {
    if (vtkShadowMapPass::SafeDownCast(keys->Get(passes, i)))
    {
      return true;
    }
  }
  return false;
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
  this->Style->ReleaseGraphicsResources(window);
  this->ReleaseContextResources(window);
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ReleaseContextResources(vtkWindow* window)
{
  this->ActiveTexture = nullptr;
  this->PatternTextureBound = false;
  if (this->CellTexture)
  {
    this->CellTexture->ReleaseGraphicsResources(window);
  }
  if (this->CellBuffer)
  {
    this->CellBuffer->ReleaseGraphicsResources();
  }
  if (this->RegionScreens)
  {
    this->RegionScreens->ReleaseGraphicsResources(window);
  }
  for (vtkTextureObject* texture : { this->LightmapTexture.Get(), this->PaperTexture.Get() })
  {
    if (texture)
    {
      texture->ReleaseGraphicsResources(window);
    }
  }
  this->LightmapUploaded = nullptr;
  this->PaperUploaded = nullptr;
  this->CellAttributeTime.Modified(); // rebuild the cell buffer on the next render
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
  if (this->GetRequestedCoordinateMode() == vtkHatchingStyle::TextureCoordinates &&
    !input->GetPointData()->GetTCoords())
  {
    vtkWarningMacro("The input has no texture coordinates: the strokes are placed in "
                    "object space (triplanar) instead. Choose that mode "
                    "(SetCoordinateModeToObjectSpace) to silence this, or generate "
                    "coordinates (e.g. vtkTextureMapToSphere).");
  }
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
  this->Superclass::RenderPiece(ren, act);
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::ComputeShaderKey()
{
  if (!this->Hatching)
  {
    return 0;
  }
  vtkHatchingStyle* style = this->Style;
  vtkDataArray* tcoords =
    this->CurrentInput ? this->CurrentInput->GetPointData()->GetTCoords() : nullptr;
  const bool haveTCoords =
    tcoords && (tcoords->GetNumberOfComponents() == 2 || tcoords->GetNumberOfComponents() == 3);
  this->Coordinates = this->GetRequestedCoordinateMode();
  if (this->Coordinates == vtkHatchingStyle::TextureCoordinates && !haveTCoords)
  {
    this->Coordinates = vtkHatchingStyle::ObjectSpace; // what suits isosurfaces best
  }
  if (this->Coordinates == vtkHatchingStyle::CurvatureAligned && !this->GetCurvatureCoordinates())
  {
    this->Coordinates = vtkHatchingStyle::ObjectSpace; // warned: triplanar instead
  }
  this->HaveNormals = this->CurrentInput && this->CurrentInput->GetPointData()->GetNormals();
  int key = KeyHatching;
  key |= style->GetMode() == vtkHatchingStyle::StrokeMap ? KeyStrokeMap : 0;
  key |= this->HaveNormals ? KeyNormals : 0;
  key |= style->GetEffectiveThreshold() << KeyThresholdShift;
  key |= this->Coordinates << KeyCoordinatesShift;
  this->Tone = this->GetToneArray() ? style->GetToneSource() : vtkHatchingStyle::ToneFromLight;
  key |= this->Tone << KeyToneShift;
  // per-cell attributes: tone from a cell array, regions
  vtkDataArray* toneArray =
    this->Tone != vtkHatchingStyle::ToneFromLight ? this->GetToneArray() : nullptr;
  this->CellTone = toneArray &&
    this->CurrentInput->GetPointData()->GetAbstractArray(style->GetToneArrayName()) != toneArray;
  bool regionIsCell = false;
  vtkAbstractArray* regionArray = this->GetRegionArray(&regionIsCell);
  this->Regions = regionArray != nullptr;
  key |= this->Regions ? KeyRegions : 0;
  key |= this->CellTone ? KeyCellTone : 0;
  std::ostringstream state;
  if (this->CellTone)
  {
    state << "tone " << toneArray << " " << toneArray->GetMTime() << ";";
  }
  if (this->Regions)
  {
    state << "regions " << regionArray << " " << regionArray->GetMTime() << " " << regionIsCell
          << ";";
  }
  if (state.str() != this->CellAttributeState)
  {
    this->CellAttributeState = state.str();
    this->CellAttributeTime.Modified();
  }
  key |= style->GetMode() == vtkHatchingStyle::Halftone &&
      style->GetScreen() == vtkHatchingStyle::LineScreen
    ? KeyLineScreen
    : 0;
  key |= this->UseOctaves() ? KeyOctaves : 0;
  key |= this->UseTonalArtMap() ? KeyTonalArtMap : 0;
  key |= style->GetInkFromColor() ? KeyInkFromColor : 0;
  // The tone curve is uniforms, but llvmpipe runs both sides of every branch: its pow and
  // table lookups cost about half of the halftone's per-pixel work even when off. So the
  // code is compiled in from the first frame with a gamma or a curve, and then kept:
  // one build at first use, none for later changes (turning them off included).
  this->ToneCurveCompiled = this->ToneCurveCompiled || style->GetToneGamma() != 1.0 ||
    style->GetToneCurveSamples() != nullptr;
  key |= this->ToneCurveCompiled ? KeyToneCurve : 0;
  this->ResolveIllustration(haveTCoords);
  key |= this->Lightmap == 1 ? KeyLightmapArray : 0;
  key |= this->Lightmap == 2 ? KeyLightmapImage : 0;
  key |= this->PaperImage ? KeyPaperImage : 0;
  return key;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingPolyDataMapper::GetToneArray()
{
  vtkHatchingStyle* style = this->Style;
  if (style->GetToneSource() == vtkHatchingStyle::ToneFromLight || !this->CurrentInput)
  {
    return nullptr;
  }
  vtkAbstractArray* array =
    this->CurrentInput->GetPointData()->GetAbstractArray(style->GetToneArrayName());
  if (!array)
  {
    // a cell array: one flat tone per cell, through the per-cell buffer
    array = this->CurrentInput->GetCellData()->GetAbstractArray(style->GetToneArrayName());
  }
  vtkDataArray* data = vtkDataArray::SafeDownCast(array);
  const vtkMTimeType checked = std::max(this->CurrentInput->GetMTime(), style->GetToneMTime());
  if (!data && checked != this->WarnedToneTime)
  {
    this->WarnedToneTime = checked;
    if (array)
    {
      vtkWarningMacro("The tone array '" << style->GetToneArrayName() << "' is not numeric ("
                                         << array->GetClassName()
                                         << "); the light sets the tone instead.");
    }
    else
    {
      vtkWarningMacro("The input has no point array '" << style->GetToneArrayName()
                                                       << "' (nor cell array) for the tone; the "
                                                          "light sets the tone instead.");
    }
  }
  return data;
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::GetRequestedCoordinateMode()
{
  return this->CoordinateModeOverride >= 0 ? this->CoordinateModeOverride
                                           : this->Style->GetCoordinateMode();
}

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingPolyDataMapper::GetCurvatureCoordinates()
{
  if (!this->CurrentInput)
  {
    return nullptr;
  }
  const char* name = this->Style->GetCurvatureCoordinatesArrayName();
  vtkAbstractArray* array = this->CurrentInput->GetPointData()->GetAbstractArray(name);
  vtkDataArray* data = vtkDataArray::SafeDownCast(array);
  if (data && data->GetNumberOfComponents() == 2)
  {
    return data;
  }
  if (this->GetRequestedCoordinateMode() == vtkHatchingStyle::CurvatureAligned &&
    (this->CurrentInput->GetMTime() != this->WarnedCurvatureTime ||
      this->WarnedCurvatureName != name))
  {
    this->WarnedCurvatureTime = this->CurrentInput->GetMTime();
    this->WarnedCurvatureName = name;
    vtkWarningMacro("Curvature-aligned strokes need the 2-component numeric point array '"
      << name << "'" << (array ? " (the input's has the wrong type or size)" : "")
      << " made by vtkCurvatureStrokeCoordinates (after vtkPrincipalCurvatureDirections); "
         "the strokes are placed in object space (triplanar) instead.");
  }
  return nullptr;
}

//------------------------------------------------------------------------------
bool vtkHatchingPolyDataMapper::GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  // the tone attribute depends on the style's tone settings, not on the mapper's time
  const bool rebuild = this->Superclass::GetNeedToRebuildBufferObjects(ren, act);
  // the curvature attribute is taken from the array the style names
  if (this->CurvatureArrayBuilt != this->Style->GetCurvatureCoordinatesArrayName())
  {
    return true;
  }
  // the per-axis octave attribute, built once the shader needs it (and then kept)
  if (this->UseOctaveAxes() && !this->OctaveAxesBuilt)
  {
    return true;
  }
  // the lightmap attribute is taken from the array the style names
  if (this->LightmapArrayBuilt != (this->Lightmap == 1 ? this->Style->GetLightmapArrayName() : ""))
  {
    return true;
  }
  return rebuild ||
    (this->Tone != vtkHatchingStyle::ToneFromLight &&
      this->Style->GetToneMTime() > this->ToneBuildTime.GetMTime()) ||
    ((this->Regions || this->CellTone) && this->CellAttributeTime > this->CellBuildTime);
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

  const int key = this->ComputeShaderKey() |
    (this->Hatching && vtkHatchingVectorExporter::IsCoverageRender(ren) ? KeyCoverage : 0);
  if (key != this->ShaderKey || this->PaperOnSurface != this->PaperOnSurfaceBuilt)
  {
    this->ShaderKey = key;
    this->PaperOnSurfaceBuilt = this->PaperOnSurface;
    this->ShaderKeyTime.Modified();
  }

  this->Superclass::RenderPieceStart(ren, act);

  if (this->Hatching)
  {
    this->UpdatePatternTexture(ren);
    this->UpdateIllustrationTextures(ren);
  }
  // per-cell attributes, built with the buffer objects above
  this->CellTextureBound = false;
  this->RegionScreensBound = false;
  if (this->Hatching && (this->Regions || this->CellTone) && this->CellTexture)
  {
    this->CellTexture->Activate();
    this->CellTextureBound = true;
  }
  if (this->Hatching && this->Regions)
  {
    this->UpdateRegionScreens(ren);
    // the shader samples only the patterns the regions use: a table edit that brings
    // in another kind of pattern rebuilds it once (the buffers are built by now)
    const int patterns = this->ComputeRegionPatterns();
    if (patterns != this->RegionPatterns)
    {
      this->RegionPatterns = patterns;
      this->ShaderKeyTime.Modified();
    }
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::UpdatePatternTexture(vtkRenderer* ren)
{
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  this->ActiveTexture = nullptr;
  if (!renWin)
  {
    return;
  }
  // the style keeps one texture per context for all the mappers that share it
  bool uploaded = false;
  this->ActiveTexture = this->Style->GetPatternTexture(renWin, &uploaded);
  if (uploaded)
  {
    ++this->PatternUploadCount;
  }
  // activated in SetMapperShaderParameters, only for shaders that sample it
  this->PatternTextureBound = false;
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* act)
{
  if (this->ActiveTexture && this->PatternTextureBound)
  {
    this->ActiveTexture->Deactivate();
  }
  this->ActiveTexture = nullptr;
  this->PatternTextureBound = false;
  if (this->CellTextureBound)
  {
    this->CellTexture->Deactivate();
    this->CellTextureBound = false;
  }
  if (this->RegionScreensBound)
  {
    this->RegionScreens->Deactivate();
    this->RegionScreensBound = false;
  }
  if (this->LightmapBound)
  {
    this->LightmapTexture->Deactivate();
    this->LightmapBound = false;
  }
  if (this->PaperBound)
  {
    this->PaperTexture->Deactivate();
    this->PaperBound = false;
  }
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
  state.Coordinates = this->Coordinates;
  // VTK's state for this primitive, as its own shader code reads it: lighting code runs
  // for a light complexity above 0 (VTK takes 0 for no lights unless PBR), and the
  // vertex shader declares normalMC when it lights with 3-component point normals
  const auto info = this->PrimitiveInfo.find(this->LastBoundBO);
  const int complexity = info != this->PrimitiveInfo.end() ? info->second.LastLightComplexity : 0;
  const int lights = info != this->PrimitiveInfo.end() ? info->second.LastLightCount : 0;
  const bool pbr = act->GetProperty()->GetInterpolation() == VTK_PBR;
  state.Lit = complexity > 0 && (pbr || lights > 0);
  state.Coverage = (this->ShaderKey & KeyCoverage) != 0;
  state.NormalMC = this->Coordinates == vtkHatchingStyle::ObjectSpace && this->HaveNormals &&
    complexity > 0 && this->VBOs->GetNumberOfComponents("normalMC") == 3;
  state.Octaves = this->UseOctaves();
  state.OctaveAxes = this->UseOctaveAxes();
  state.TonalArtMap = this->UseTonalArtMap();
  state.Lightmap = this->Lightmap;
  state.PaperImage = this->PaperImage;
  state.PaperOnSurface = this->PaperOnSurface;
  state.Tone = this->Tone;
  state.CellTone = this->CellTone;
  state.Regions = this->Regions;
  const int screens = (1 << vtkHatchingRegionTable::CrossHatch) |
    (1 << vtkHatchingRegionTable::Dots) | (1 << vtkHatchingRegionTable::Stipple);
  state.RegionScreens = this->Regions && (this->RegionPatterns & screens) != 0;
  state.RegionMap =
    this->Regions && (this->RegionPatterns & (1 << vtkHatchingRegionTable::StrokeMap)) != 0;
  state.InkFromColor = style->GetInkFromColor();
  state.ToneCurve = this->ToneCurveCompiled;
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
  // vtkShadowMapPass adds code reading vertexVC to the lighting code, and VTK declares
  // vertexVC only for lit surfaces: an unlit surface under it does not compile, with
  // VTK's own mapper either (VTK 9.1)
  if (this->IsHatchedPrimitive(act) && !act->GetProperty()->GetLighting() &&
    UnderShadowMapPass(act))
  {
    if (!this->WarnedUnlitShadows)
    {
      this->WarnedUnlitShadows = true;
      vtkWarningMacro("An unlit surface under vtkShadowMapPass cannot be drawn (VTK's "
                      "shadow code needs its lighting code): the surface is left out. "
                      "Turn lighting on to draw it with shadows.");
    }
    SetEmptyProgram(shaders);
    return;
  }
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
      << ", coordinates " << this->Coordinates << ", shader key " << this->ShaderKey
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
void vtkHatchingPolyDataMapper::ReplaceShaderLight(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  ++this->ShaderBuildCount;
  const bool hatched = this->HatchedShaderBuilt;
  if (hatched)
  {
    // Declarations go before VTK's lighting uniforms, which consume the tag.
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec",
      vtkHatchingShaderComposer::FragmentDeclarations(*this->ShaderState) + "//VTK::Light::Dec");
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
  vtkDataArray* tcoords = poly ? poly->GetPointData()->GetTCoords() : nullptr;
  if (tcoords && tcoords->GetNumberOfComponents() != 2 && tcoords->GetNumberOfComponents() != 3)
  {
    tcoords = nullptr;
  }
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  this->VBOs->CacheDataArray("hatchTCoordMC", tcoords, renWin->GetVBOCache(), VTK_FLOAT);
  // the per-axis octave measure of 2D patterns on those coordinates, when drawn so
  vtkNew<vtkFloatArray> metric;
  this->OctaveAxesBuilt = tcoords && poly && this->UseOctaveAxes();
  if (this->OctaveAxesBuilt)
  {
    ComputeTCoordMetric(poly, tcoords, metric);
  }
  this->VBOs->CacheDataArray("hatchTCoordMetricMC",
    this->OctaveAxesBuilt ? metric.GetPointer() : nullptr, renWin->GetVBOCache(), VTK_FLOAT);

  // curvature-aligned stroke coordinates, whatever the mode (a mode change then needs
  // no rebuild); CurrentInput is the input being built
  this->CurvatureArrayBuilt = this->Style->GetCurvatureCoordinatesArrayName();
  this->VBOs->CacheDataArray(
    "hatchCurvatureMC", this->GetCurvatureCoordinates(), renWin->GetVBOCache(), VTK_FLOAT);

  // tone from data: the array through the tone function, once per change
  vtkDataArray* toneArray = this->Tone != vtkHatchingStyle::ToneFromLight && !this->CellTone
    ? this->GetToneArray()
    : nullptr;
  vtkNew<vtkFloatArray> tone;
  if (toneArray)
  {
    std::vector<float> values;
    const vtkIdType nans = this->Style->MapTone(toneArray, values);
    if (nans > 0)
    {
      vtkWarningMacro("The tone array '" << toneArray->GetName() << "' has " << nans
                                         << " NaN or infinite values; they are drawn as paper.");
    }
    tone->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    std::copy(values.begin(), values.end(), tone->GetPointer(0));
  }
  this->VBOs->CacheDataArray(
    "hatchToneMC", toneArray ? tone.GetPointer() : nullptr, renWin->GetVBOCache(), VTK_FLOAT);
  // the lightmap's point array
  vtkDataArray* lightmap = this->Lightmap == 1 ? this->GetLightmapArray() : nullptr;
  this->LightmapArrayBuilt = lightmap ? this->Style->GetLightmapArrayName() : "";
  this->VBOs->CacheDataArray("hatchLightmapMC", lightmap, renWin->GetVBOCache(), VTK_FLOAT);
  this->ToneBuildTime.Modified();
  this->Superclass::BuildBufferObjects(ren, act);
  if (this->Regions || this->CellTone)
  {
    this->BuildCellAttributes(ren, act);
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);

  vtkShaderProgram* program = cellBO.Program;
  // (the pattern matrix: the ink colour is unused when the ink comes from the colour)
  // (region patterns use their own matrices: hatchRegionParams)
  if (!program ||
    (!program->IsUniformUsed("hatchPatternMatrix") && !program->IsUniformUsed("hatchRegionParams")))
  {
    return;
  }
  vtkHatchingStyle* style = this->Style;
  if (this->ActiveTexture && program->IsUniformUsed("hatchPattern"))
  {
    // bound only when sampled (the line screen is computed): every activation costs an
    // allocation in VTK's texture-unit bookkeeping (vtkOpenGLState::ActivateTexture)
    if (!this->PatternTextureBound)
    {
      this->ActiveTexture->Activate();
      this->PatternTextureBound = true;
    }
    program->SetUniformi("hatchPattern", this->ActiveTexture->GetTextureUnit());
  }

  // pattern matrix: rotate the hatch coordinates, then scale one tile to [0,1]
  double tileUnits[2];
  style->GetPatternTileUnits(tileUnits);
  double unit = ScreenUnit;
  if (this->Coordinates == vtkHatchingStyle::TextureCoordinates)
  {
    unit = TCoordUnit;
  }
  else if (this->Coordinates == vtkHatchingStyle::ObjectSpace)
  {
    unit = 1.0; // the shader converts model lengths to units (hatchObjectScale)
    this->SetObjectSpaceParameters(program);
  }
  else if (this->Coordinates == vtkHatchingStyle::CurvatureAligned)
  {
    unit = 1.0; // as in object space
    this->SetObjectUnitParameters(program);
  }
  const double angle = style->GetAngle() * M_PI / 180.0;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double strokeScale = this->GetStrokeScale(ren);
  const double sx = 1.0 / (unit * strokeScale * tileUnits[0]);
  const double sy = 1.0 / (unit * strokeScale * tileUnits[1]);
  float matrix[4] = { static_cast<float>(sx * c), static_cast<float>(sx * s),
    static_cast<float>(-sy * s), static_cast<float>(sy * c) };
  float offset[2] = { 0.0f, 0.0f };
  if (this->Coordinates == vtkHatchingStyle::ScreenSpace)
  {
    this->SetTileParameters(ren, matrix, offset);
  }
  program->SetUniform4f("hatchPatternMatrix", matrix);
  program->SetUniform2f("hatchPatternOffset", offset);
  program->SetUniformf("hatchSharpness", static_cast<float>(style->GetSharpness()));
  program->SetUniform3f("hatchInkColor", style->GetInkColor());
  program->SetUniform3f("hatchPaperColor", style->GetPaperColor());
  if (this->CellTextureBound && program->IsUniformUsed("hatchCellData"))
  {
    program->SetUniformi("hatchCellData", this->CellTexture->GetTextureUnit());
  }
  if (this->Regions)
  {
    this->SetRegionParameters(program, unit, strokeScale);
  }
  this->SetCoherenceParameters(program, ren, tileUnits);
  this->SetIllustrationParameters(program, ren);
}

//------------------------------------------------------------------------------
double vtkHatchingPolyDataMapper::GetStrokeScale(vtkRenderer* ren) const
{
  // the style's, times the factor of a print export in progress (read here, at render
  // time: the style is the user's and stays as it is)
  return this->Style->GetStrokeScale() * vtkHatchingWindowToImageFilter::GetStrokeFactor(ren);
}

//------------------------------------------------------------------------------
bool vtkHatchingPolyDataMapper::UseOctaves() const
{
  // in screen space the pattern has the wanted size already (octave 0 alone), but the
  // octave code also corrects the tone of filtered stroke maps; a tonal art map's levels
  // take the octaves' place
  return this->Style->GetScaleCoherence() && !this->UseTonalArtMap();
}

//------------------------------------------------------------------------------
bool vtkHatchingPolyDataMapper::UseTonalArtMap() const
{
  return this->Style->GetMode() == vtkHatchingStyle::StrokeMap && this->Style->GetTonalArtMap();
}

//------------------------------------------------------------------------------
bool vtkHatchingPolyDataMapper::UseOctaveAxes() const
{
  // per-axis octaves of 2D patterns on the mesh's own texture coordinates, whose
  // parametrization may be anisotropic; object-space and curvature coordinates are
  // model lengths along both axes already
  return this->UseOctaves() && this->Coordinates == vtkHatchingStyle::TextureCoordinates &&
    !(this->Style->GetMode() == vtkHatchingStyle::Halftone &&
      this->Style->GetScreen() == vtkHatchingStyle::LineScreen);
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetCoherenceParameters(
  vtkShaderProgram* program, vtkRenderer* ren, const double tileUnits[2])
{
  vtkHatchingStyle* style = this->Style;
  if (program->IsUniformUsed("hatchOctaveRate"))
  {
    // octaves: one tile spans StrokeScale * tileUnits pixels, as in screen space; in a
    // magnified picture drawn in tiles (SetTileParameters) that many window pixels
    // times the tile scale, so the picture is the window's, magnified
    const double tile = 0.5 * (tileUnits[0] + tileUnits[1]);
    int scale[2] = { 1, 1 };
    vtkWindow* window = ren ? ren->GetVTKWindow() : nullptr;
    if (window)
    {
      window->GetTileScale(scale);
    }
    const double magnification = 0.5 * (std::max(scale[0], 1) + std::max(scale[1], 1));
    program->SetUniformf("hatchOctaveRate",
      static_cast<float>(1.0 / (this->GetStrokeScale(ren) * tile * magnification)));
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
      "hatchTamLevels", static_cast<float>(std::max(1, style->GetPatternLevels())));
  }
  // tone curve: uniforms only (the style resamples the curve when it changes); none
  // until it is first used (ComputeShaderKey)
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
void vtkHatchingPolyDataMapper::SetTileParameters(
  vtkRenderer* ren, float matrix[4], float offset[2])
{
  // A magnified picture (vtkRenderLargeImage, vtkWindowToImageFilter::SetScale) is drawn
  // in tiles: the window shows the tile whose lower left corner is at TileViewport times
  // the picture's size (the window's size times the tile scale). Screen-space patterns are placed
  // in the picture's pixels divided by the tile scale, so tiles join without seams and
  // the picture looks like the window, magnified. On screen: no change.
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
void vtkHatchingPolyDataMapper::SetObjectSpaceParameters(vtkShaderProgram* program)
{
  float shift[3] = { 0.0f, 0.0f, 0.0f };
  float scale[3] = { 1.0f, 1.0f, 1.0f };
  vtkOpenGLVertexBufferObject* positions = this->VBOs->GetVBO("vertexMC");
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
  this->SetObjectUnitParameters(program);
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetObjectUnitParameters(vtkShaderProgram* program)
{
  // the stroke coordinates are model lengths: one unit is ObjectUnit, as in object
  // space (0: 1/512 of the bounds' diagonal)
  double length = this->Style->GetObjectUnit();
  if (length <= 0.0)
  {
    double bounds[6];
    this->CurrentInput->GetBounds(bounds);
    const double dx = bounds[1] - bounds[0];
    const double dy = bounds[3] - bounds[2];
    const double dz = bounds[5] - bounds[4];
    const double diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
    length = (std::isfinite(diagonal) && diagonal > 0.0 ? diagonal : 1.0) / 512.0;
  }
  program->SetUniformf("hatchObjectScale", static_cast<float>(1.0 / length));
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Hatching: " << (this->Hatching ? "On" : "Off") << "\n";
  os << indent << "CoordinateModeOverride: " << this->CoordinateModeOverride << "\n";
  os << indent << "PatternUploadCount: " << this->PatternUploadCount << "\n";
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
  os << indent << "CellBufferUploadCount: " << this->CellBufferUploadCount << "\n";
  os << indent << "ImageUploadCount: " << this->ImageUploadCount << "\n";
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
namespace
{
constexpr int RegionSlots = vtkHatchingRegionTable::MaximumNumberOfRegions;
constexpr int RegionScreenSize = 64;

// Stipple: 8 x 8 dots on a jittered grid per tile, the distance to the nearest dot
// centre (wrapped), histogram-equalized so a threshold inks exactly 1 - I.
std::vector<float> MakeStipple(int size)
{
  const int cells = 8;
  const float cell = static_cast<float>(size) / cells;
  std::vector<float> cx(cells * cells);
  std::vector<float> cy(cells * cells);
  unsigned int seed = 12345u;
  auto random = [&seed]()
  {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<float>((seed >> 8) & 0xffffu) / 65535.0f;
  };
  for (int j = 0; j < cells; ++j)
  {
    for (int i = 0; i < cells; ++i)
    {
      cx[j * cells + i] = (i + 0.2f + 0.6f * random()) * cell;
      cy[j * cells + i] = (j + 0.2f + 0.6f * random()) * cell;
    }
  }
  std::vector<float> tile(static_cast<std::size_t>(size) * size);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const float px = x + 0.5f;
      const float py = y + 0.5f;
      const int ci = static_cast<int>(px / cell);
      const int cj = static_cast<int>(py / cell);
      float best = 1e30f;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          const int i = ((ci + di) % cells + cells) % cells;
          const int j = ((cj + dj) % cells + cells) % cells;
          // the neighbour's centre, moved by whole tiles to the nearest copy
          float dx = cx[j * cells + i] - px;
          float dy = cy[j * cells + i] - py;
          dx -= size * std::round(dx / size);
          dy -= size * std::round(dy / size);
          best = std::min(best, dx * dx + dy * dy);
        }
      }
      tile[static_cast<std::size_t>(y) * size + x] = std::sqrt(best);
    }
  }
  vtkHatching::EqualizeHistogram(tile);
  return tile;
}

bool IsInteger(double v)
{
  return std::isfinite(v) && v == std::floor(v);
}
}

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
vtkAbstractArray* vtkHatchingPolyDataMapper::GetRegionArray(bool* isCellArray)
{
  vtkHatchingRegionTable* table = this->RegionTable;
  vtkPolyData* input = this->CurrentInput;
  if (!table || !input || !this->Hatching)
  {
    return nullptr;
  }
  const std::string name = table->GetArrayName();
  vtkAbstractArray* cell = input->GetCellData()->GetAbstractArray(name.c_str());
  vtkAbstractArray* array = cell ? cell : input->GetPointData()->GetAbstractArray(name.c_str());
  if (isCellArray)
  {
    *isCellArray = cell != nullptr;
  }
  const vtkMTimeType checked = std::max(input->GetMTime(), array ? array->GetMTime() : 0);
  if (checked == this->RegionCheckedTime && name == this->RegionCheckedName)
  {
    return this->RegionArrayUsable ? array : nullptr;
  }
  this->RegionCheckedTime = checked;
  this->RegionCheckedName = name;
  this->RegionArrayUsable = false;
  const char* fallback = "; the style's pattern is drawn everywhere instead.";
  vtkDataArray* data = vtkDataArray::SafeDownCast(array);
  if (!array)
  {
    vtkErrorMacro(
      "The input has no cell or point array '" << name << "' for the regions" << fallback);
  }
  else if (vtkStringArray::SafeDownCast(array))
  {
    this->RegionArrayUsable = array->GetNumberOfComponents() == 1;
    if (!this->RegionArrayUsable)
    {
      vtkErrorMacro("The region array '" << name << "' has " << array->GetNumberOfComponents()
                                         << " components; region labels have one" << fallback);
    }
  }
  else if (!data)
  {
    vtkErrorMacro("The region array '" << name << "' is neither numeric nor strings ("
                                       << array->GetClassName() << ")" << fallback);
  }
  else if (data->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The region array '" << name << "' has " << data->GetNumberOfComponents()
                                       << " components; region ids have one" << fallback);
  }
  else
  {
    const vtkIdType n = data->GetNumberOfTuples();
    vtkIdType bad = -1;
    for (vtkIdType i = 0; i < n && bad < 0; ++i)
    {
      if (!IsInteger(data->GetComponent(i, 0)))
      {
        bad = i;
      }
    }
    if (bad >= 0)
    {
      vtkErrorMacro("The region array '" << name << "' is not integer valued (value "
                                         << data->GetComponent(bad, 0) << " at tuple " << bad
                                         << "): regions take integer ids or strings" << fallback);
    }
    else
    {
      this->RegionArrayUsable = true;
    }
  }
  return this->RegionArrayUsable ? array : nullptr;
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ComputeRegionSlots(
  vtkAbstractArray* array, bool isCellArray, std::vector<float>& slots)
{
  vtkPolyData* input = this->CurrentInput;
  const vtkIdType numCells = input->GetNumberOfCells();
  slots.assign(static_cast<std::size_t>(numCells), 0.0f);
  this->RegionSlotValues.clear();
  this->RegionSlotLabels.clear();

  // the region of every cell: a value, or a string's rank among the strings
  vtkStringArray* strings = vtkStringArray::SafeDownCast(array);
  std::vector<double> cellCategory;
  std::vector<std::string> names;
  vtkHatchingRegionTable::ComputeCellRegions(input, array, isCellArray, cellCategory, names);

  // a slot per distinct category, in increasing order; the last slot takes the values
  // past the maximum
  std::map<double, int> slotOf;
  for (double v : cellCategory)
  {
    slotOf.emplace(v, 0);
  }
  this->RegionOverflow = static_cast<int>(slotOf.size()) > RegionSlots;
  if (this->RegionOverflow)
  {
    vtkWarningMacro("The region array '" << array->GetName() << "' has " << slotOf.size()
                                         << " distinct values; the values past the first "
                                         << RegionSlots - 1 << " are drawn with the default "
                                         << "region pattern.");
  }
  int next = 0;
  for (auto& item : slotOf)
  {
    item.second = std::min(next, RegionSlots - 1);
    if (next < RegionSlots)
    {
      this->RegionSlotValues.push_back(item.first);
      this->RegionSlotLabels.push_back(
        strings && item.first < names.size() ? names[static_cast<std::size_t>(item.first)] : "");
    }
    ++next;
  }
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    slots[static_cast<std::size_t>(c)] =
      static_cast<float>(slotOf[cellCategory[static_cast<std::size_t>(c)]]);
  }
  if (!strings)
  {
    this->RegionSlotLabels.clear();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::BuildCellAttributes(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* poly = this->CurrentInput;
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!poly || !renWin)
  {
    return;
  }
  const vtkIdType numCells = poly->GetNumberOfCells();
  std::vector<float> tone(static_cast<std::size_t>(numCells), 1.0f);
  std::vector<float> slots(static_cast<std::size_t>(numCells), 0.0f);
  if (this->CellTone)
  {
    vtkDataArray* toneArray = this->GetToneArray();
    if (toneArray)
    {
      std::vector<float> values;
      const vtkIdType nans = this->Style->MapTone(toneArray, values);
      if (nans > 0)
      {
        vtkWarningMacro("The tone array '" << toneArray->GetName() << "' has " << nans
                                           << " NaN or infinite values; they are drawn as paper.");
      }
      std::copy_n(values.begin(), std::min(values.size(), tone.size()), tone.begin());
    }
  }
  if (this->Regions)
  {
    bool isCell = false;
    vtkAbstractArray* regions = this->GetRegionArray(&isCell);
    if (regions)
    {
      this->ComputeRegionSlots(regions, isCell, slots);
    }
  }

  // one texel per OpenGL primitive, through the superclass's cell map
  vtkCellArray* prims[4] = { poly->GetVerts(), poly->GetLines(), poly->GetPolys(),
    poly->GetStrips() };
  this->CellCellMap->Update(prims, act->GetProperty()->GetRepresentation(), poly->GetPoints());
  const std::size_t numPrimitives = this->CellCellMap->GetSize();
  std::vector<float> texels(4 * std::max<std::size_t>(numPrimitives, 1), 0.0f);
  for (std::size_t i = 0; i < numPrimitives; ++i)
  {
    const vtkIdType cell = this->CellCellMap->GetValue(i);
    if (cell >= 0 && cell < numCells)
    {
      texels[4 * i + 0] = tone[static_cast<std::size_t>(cell)];
      texels[4 * i + 1] = slots[static_cast<std::size_t>(cell)];
    }
  }
  if (!this->CellTexture)
  {
    this->CellTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->CellBuffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->CellBuffer->SetType(vtkOpenGLBufferObject::TextureBuffer);
  }
  this->CellTexture->SetContext(renWin);
  this->CellBuffer->Upload(texels, vtkOpenGLBufferObject::TextureBuffer);
  this->CellTexture->CreateTextureBuffer(
    static_cast<unsigned int>(texels.size() / 4), 4, VTK_FLOAT, this->CellBuffer);
  vtkOpenGLCheckErrorMacro("failed after uploading the per-cell hatching attributes");
  ++this->CellBufferUploadCount;
  this->CellBuildTime.Modified();
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::UpdateRegionScreens(vtkRenderer* ren)
{
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    return;
  }
  if (!this->RegionScreens || !this->RegionScreens->GetHandle() ||
    this->RegionScreens->GetContext() != renWin)
  {
    // the built-in screens as one RGBA texture, uploaded once per context
    const int n = RegionScreenSize;
    const std::vector<float> line = vtkHatching::MakeScreen(vtkHatching::Screen::Line, n);
    const std::vector<float> dot = vtkHatching::MakeScreen(vtkHatching::Screen::Dot, n);
    const std::vector<float> cross = vtkHatching::MakeScreen(vtkHatching::Screen::CrossHatch, n);
    const std::vector<float> stipple = MakeStipple(n);
    std::vector<float> texels(4 * static_cast<std::size_t>(n) * n);
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      texels[4 * i + 0] = line[i];
      texels[4 * i + 1] = dot[i];
      texels[4 * i + 2] = cross[i];
      texels[4 * i + 3] = stipple[i];
    }
    this->RegionScreens = vtkSmartPointer<vtkTextureObject>::New();
    this->RegionScreens->SetContext(renWin);
    this->RegionScreens->SetWrapS(vtkTextureObject::Repeat);
    this->RegionScreens->SetWrapT(vtkTextureObject::Repeat);
    this->RegionScreens->SetMagnificationFilter(vtkTextureObject::Linear);
    this->RegionScreens->SetMinificationFilter(vtkTextureObject::Linear);
    this->RegionScreens->Create2DFromRaw(
      static_cast<unsigned int>(n), static_cast<unsigned int>(n), 4, VTK_FLOAT, texels.data());
    vtkOpenGLCheckErrorMacro("failed after uploading the region screens");
  }
  this->RegionScreens->Activate();
  this->RegionScreensBound = true;
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetRegionParameters(
  vtkShaderProgram* program, double unit, double strokeScale)
{
  if (!program->IsUniformUsed("hatchRegionParams"))
  {
    return;
  }
  if (this->RegionScreensBound)
  {
    program->SetUniformi("hatchRegionScreens", this->RegionScreens->GetTextureUnit());
  }
  vtkHatchingStyle* style = this->Style;
  double mapUnits[2];
  style->GetPatternTileUnits(mapUnits);
  float matrices[RegionSlots][4] = {};
  float params[RegionSlots][4] = {};
  const int used = std::min<int>(RegionSlots, static_cast<int>(this->RegionSlotValues.size()));
  for (int slot = 0; slot < used; ++slot)
  {
    int pattern = vtkHatchingRegionTable::Lines;
    double angle = 0.0;
    double spacing = 1.0;
    double intensity = 0.5;
    this->LookUpRegionSlot(slot, pattern, angle, spacing, intensity);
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
void vtkHatchingPolyDataMapper::LookUpRegionSlot(
  int slot, int& pattern, double& angle, double& spacing, double& intensity)
{
  vtkHatchingRegionTable* table = this->RegionTable;
  if (this->RegionOverflow && slot == RegionSlots - 1)
  {
    table->GetDefaultRegion(pattern, angle, spacing, intensity);
  }
  else if (!this->RegionSlotLabels.empty())
  {
    table->LookUpLabel(this->RegionSlotLabels[static_cast<std::size_t>(slot)], slot, pattern, angle,
      spacing, intensity);
  }
  else
  {
    table->LookUp(
      this->RegionSlotValues[static_cast<std::size_t>(slot)], pattern, angle, spacing, intensity);
  }
}

//------------------------------------------------------------------------------
int vtkHatchingPolyDataMapper::ComputeRegionPatterns()
{
  int patterns = 0;
  const int used = std::min<int>(RegionSlots, static_cast<int>(this->RegionSlotValues.size()));
  for (int slot = 0; slot < used; ++slot)
  {
    int pattern = vtkHatchingRegionTable::Lines;
    double angle, spacing, intensity;
    this->LookUpRegionSlot(slot, pattern, angle, spacing, intensity);
    patterns |= 1 << pattern;
  }
  return patterns;
}

//------------------------------------------------------------------------------
// Lightmap and paper texture (vtkHatchingIllustrationFS.glsl)
//------------------------------------------------------------------------------
namespace
{
// The texels of an image's first slice, in [0,1]: unsigned char and unsigned short
// scaled to [0,1], other types taken as they are (clamped). `rgba`: colour (grey
// repeated) and in alpha the luminance normalized to the image's own range; else one
// channel, the luminance (the first component of grey images).
bool ImageTexels(vtkImageData* image, bool rgba, std::vector<float>& texels, int size[2])
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() < 1 || scalars->GetNumberOfComponents() > 4)
  {
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || scalars->GetNumberOfTuples() < vtkIdType(dims[0]) * dims[1])
  {
    return false;
  }
  size[0] = dims[0];
  size[1] = dims[1];
  const int type = scalars->GetDataType();
  const double scale = type == VTK_UNSIGNED_CHAR ? 1.0 / 255.0
    : type == VTK_UNSIGNED_SHORT                 ? 1.0 / 65535.0
                                                 : 1.0;
  const int comps = scalars->GetNumberOfComponents();
  const std::size_t n = static_cast<std::size_t>(dims[0]) * dims[1];
  texels.assign(n * (rgba ? 4 : 1), 0.0f);
  float lo = 1.0f;
  float hi = 0.0f;
  for (std::size_t i = 0; i < n; ++i)
  {
    double rgb[3];
    for (int c = 0; c < 3; ++c)
    {
      const double v = scalars->GetComponent(static_cast<vtkIdType>(i), comps >= 3 ? c : 0);
      rgb[c] = std::isfinite(v) ? std::min(1.0, std::max(0.0, v * scale)) : 0.0;
    }
    const float lum = static_cast<float>(0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]);
    if (rgba)
    {
      for (int c = 0; c < 3; ++c)
      {
        texels[4 * i + c] = static_cast<float>(rgb[c]);
      }
      texels[4 * i + 3] = lum;
      lo = std::min(lo, lum);
      hi = std::max(hi, lum);
    }
    else
    {
      texels[i] = lum;
    }
  }
  if (rgba)
  {
    const float span = hi - lo;
    for (std::size_t i = 0; i < n; ++i)
    {
      texels[4 * i + 3] = span > 0.0f ? (texels[4 * i + 3] - lo) / span : 0.0f;
    }
  }
  return true;
}

// Upload (again) when the image, its contents or the context changed.
bool UpdateImageTexture(vtkSmartPointer<vtkTextureObject>& texture, vtkOpenGLRenderWindow* renWin,
  vtkImageData* image, bool rgba, vtkImageData*& uploaded, vtkMTimeType& time, int size[2])
{
  if (texture && texture->GetHandle() && texture->GetContext() == renWin && uploaded == image &&
    time == image->GetMTime())
  {
    return false;
  }
  std::vector<float> texels;
  if (!ImageTexels(image, rgba, texels, size))
  {
    return false;
  }
  if (!texture)
  {
    texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  texture->SetContext(renWin);
  texture->SetWrapS(vtkTextureObject::Repeat);
  texture->SetWrapT(vtkTextureObject::Repeat);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  if (rgba)
  {
    // paper: 8 bits per channel are enough, and much cheaper to filter than floats
    std::vector<unsigned char> bytes(texels.size());
    std::transform(texels.begin(), texels.end(), bytes.begin(),
      [](float v) { return static_cast<unsigned char>(std::lround(v * 255.0f)); });
    texture->Create2DFromRaw(static_cast<unsigned int>(size[0]), static_cast<unsigned int>(size[1]),
      4, VTK_UNSIGNED_CHAR, bytes.data());
  }
  else
  {
    texture->Create2DFromRaw(static_cast<unsigned int>(size[0]), static_cast<unsigned int>(size[1]),
      1, VTK_FLOAT, texels.data());
  }
  vtkOpenGLStaticCheckErrorMacro("failed after uploading a lightmap or paper image");
  uploaded = image;
  time = image->GetMTime();
  return true;
}

bool IsUsableImage(vtkImageData* image)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  return scalars && image->GetNumberOfPoints() > 0 && scalars->GetNumberOfComponents() >= 1 &&
    scalars->GetNumberOfComponents() <= 4;
}
}

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingPolyDataMapper::GetLightmapArray()
{
  const char* name = this->Style->GetLightmapArrayName();
  if (*name == '\0' || !this->CurrentInput)
  {
    return nullptr;
  }
  vtkDataArray* data =
    vtkDataArray::SafeDownCast(this->CurrentInput->GetPointData()->GetAbstractArray(name));
  return data && data->GetNumberOfComponents() == 1 ? data : nullptr;
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::ResolveIllustration(bool haveTCoords)
{
  vtkHatchingStyle* style = this->Style;
  vtkPolyData* input = this->CurrentInput;
  vtkImageData* lightmapImage = style->GetEffectiveLightmapImage();
  vtkImageData* paperImage = style->GetEffectivePaperImage();
  const char* name = style->GetLightmapArrayName(); // never null
  const bool named = *name != '\0';
  vtkAbstractArray* array =
    input && named ? input->GetPointData()->GetAbstractArray(name) : nullptr;

  // errors once per change of what is checked (compared field by field: nothing is
  // allocated on unchanged frames, which this runs on)
  IllustrationInputs seen;
  seen.Input = input;
  seen.InputTime = input ? input->GetMTime() : 0;
  seen.HaveTCoords = haveTCoords;
  seen.Lightmap = lightmapImage;
  seen.LightmapTime = lightmapImage ? lightmapImage->GetMTime() : 0;
  seen.Paper = paperImage;
  seen.PaperTime = paperImage ? paperImage->GetMTime() : 0;
  seen.PaperPlacement = style->GetPaperPlacement();
  const bool report =
    !(seen == this->IllustrationChecked) || name != this->IllustrationCheckedArray;
  if (report)
  {
    this->IllustrationChecked = seen;
    this->IllustrationCheckedArray = name;
  }

  this->Lightmap = 0;
  const char* fallback = "; drawing without a lightmap (full detail) instead.";
  if (lightmapImage)
  {
    if (!IsUsableImage(lightmapImage))
    {
      if (report)
      {
        vtkErrorMacro(
          "The lightmap image is empty or has no scalars of 1 to 4 components" << fallback);
      }
    }
    else if (!haveTCoords)
    {
      if (report)
      {
        vtkErrorMacro("A lightmap image is placed by the texture coordinates, and the input has "
                      "none (use a point array for the lightmap, or generate coordinates)"
          << fallback);
      }
    }
    else
    {
      this->Lightmap = 2;
    }
  }
  else if (named && input)
  {
    vtkDataArray* data = vtkDataArray::SafeDownCast(array);
    if (!array)
    {
      if (report)
      {
        vtkErrorMacro("The input has no point array '" << name << "' for the lightmap" << fallback);
      }
    }
    else if (!data)
    {
      if (report)
      {
        vtkErrorMacro("The lightmap array '" << name << "' is not numeric ("
                                             << array->GetClassName() << ")" << fallback);
      }
    }
    else if (data->GetNumberOfComponents() != 1)
    {
      if (report)
      {
        vtkErrorMacro("The lightmap array '" << name << "' has " << data->GetNumberOfComponents()
                                             << " components; the detail has one" << fallback);
      }
    }
    else
    {
      this->Lightmap = 1;
    }
  }

  this->PaperImage = false;
  this->PaperOnSurface = false;
  if (paperImage)
  {
    if (!IsUsableImage(paperImage))
    {
      if (report)
      {
        vtkErrorMacro("The paper image is empty or has no scalars of 1 to 4 components; drawing "
                      "the flat paper colour instead.");
      }
    }
    else
    {
      this->PaperImage = true;
      this->PaperOnSurface = style->GetPaperPlacement() == vtkHatchingStyle::PaperOnSurface;
      if (this->PaperOnSurface && !haveTCoords)
      {
        this->PaperOnSurface = false;
        if (report)
        {
          vtkWarningMacro("Paper on the surface is placed by the texture coordinates, and the "
                          "input has none; the paper is placed on screen instead.");
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::UpdateIllustrationTextures(vtkRenderer* ren)
{
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  this->LightmapBound = false;
  this->PaperBound = false;
  if (!renWin)
  {
    return;
  }
  int size[2] = { 1, 1 };
  if (this->Lightmap == 2)
  {
    if (UpdateImageTexture(this->LightmapTexture, renWin, this->Style->GetEffectiveLightmapImage(),
          false, this->LightmapUploaded, this->LightmapUploadTime, size))
    {
      ++this->ImageUploadCount;
    }
    if (this->LightmapTexture && this->LightmapTexture->GetHandle())
    {
      this->LightmapTexture->Activate();
      this->LightmapBound = true;
    }
  }
  if (this->PaperImage)
  {
    if (UpdateImageTexture(this->PaperTexture, renWin, this->Style->GetEffectivePaperImage(), true,
          this->PaperUploaded, this->PaperUploadTime, size))
    {
      ++this->ImageUploadCount;
      this->PaperSize[0] = size[0];
      this->PaperSize[1] = size[1];
    }
    if (this->PaperTexture && this->PaperTexture->GetHandle())
    {
      this->PaperTexture->Activate();
      this->PaperBound = true;
    }
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetIllustrationParameters(
  vtkShaderProgram* program, vtkRenderer* ren)
{
  vtkHatchingStyle* style = this->Style;
  if (program->IsUniformUsed("hatchLightmapOctaves"))
  {
    program->SetUniformf("hatchLightmapOctaves", static_cast<float>(style->GetLightmapOctaves()));
  }
  if (this->LightmapBound && program->IsUniformUsed("hatchLightmap"))
  {
    program->SetUniformi("hatchLightmap", this->LightmapTexture->GetTextureUnit());
  }
  if (!program->IsUniformUsed("hatchPaperImage"))
  {
    return;
  }
  if (this->PaperBound)
  {
    program->SetUniformi("hatchPaperImage", this->PaperTexture->GetTextureUnit());
  }
  // on screen the paper's texels follow the strokes' units in print export
  const double scale = style->GetPaperScale() *
    (this->PaperOnSurface ? 1.0 : vtkHatchingWindowToImageFilter::GetStrokeFactor(ren));
  float matrix[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  float offset[2] = { 0.0f, 0.0f };
  if (this->PaperOnSurface)
  {
    // one image spans PaperScale texture-coordinate units
    matrix[0] = matrix[3] = static_cast<float>(1.0 / scale);
  }
  else
  {
    // one texel spans PaperScale pixels, in the whole picture's pixels when tiled
    matrix[0] = static_cast<float>(1.0 / (scale * this->PaperSize[0]));
    matrix[3] = static_cast<float>(1.0 / (scale * this->PaperSize[1]));
    this->SetTileParameters(ren, matrix, offset);
  }
  program->SetUniform4f("hatchPaperMatrix", matrix);
  program->SetUniform2f("hatchPaperOffset", offset);
  program->SetUniformf("hatchPaperGrain", static_cast<float>(style->GetPaperGrain()));
}
