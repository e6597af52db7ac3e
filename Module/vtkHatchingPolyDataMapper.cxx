// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingPolyDataMapper.h"

#include "vtkHatchingStyle.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h" // also brings in the GL loader (glew in 9.1, glad in 9.4+)
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectCache.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

// shader snippets, embedded at build time from glsl/*.glsl
#include "vtkHatchingCoordinatesFS.h"
#include "vtkHatchingInkFS.h"
#include "vtkHatchingToneFS.h"

#include <cmath>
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
  KeyLineScreen = 1 << 9
};
}

//------------------------------------------------------------------------------
vtkHatchingPolyDataMapper::vtkHatchingPolyDataMapper()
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
  this->ActiveTexture = nullptr;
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
  key |= style->GetMode() == vtkHatchingStyle::Halftone &&
      style->GetScreen() == vtkHatchingStyle::LineScreen
    ? KeyLineScreen
    : 0;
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
    else if (this->CurrentInput->GetCellData()->GetAbstractArray(style->GetToneArrayName()))
    {
      vtkWarningMacro("The tone array '"
        << style->GetToneArrayName()
        << "' is a cell array; tone from data takes point arrays (run vtkCellDataToPointData). "
           "The light sets the tone instead.");
    }
    else
    {
      vtkWarningMacro("The input has no point array '" << style->GetToneArrayName()
                                                       << "' for the tone; the light sets the "
                                                          "tone instead.");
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
  return rebuild ||
    (this->Tone != vtkHatchingStyle::ToneFromLight &&
      this->Style->GetToneMTime() > this->ToneBuildTime.GetMTime());
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* act)
{
  const int key = this->ComputeShaderKey();
  if (key != this->ShaderKey)
  {
    this->ShaderKey = key;
    this->ShaderKeyTime.Modified();
  }

  this->Superclass::RenderPieceStart(ren, act);

  if (this->Hatching)
  {
    this->UpdatePatternTexture(ren);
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
  if (this->ActiveTexture)
  {
    this->ActiveTexture->Activate();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* act)
{
  if (this->ActiveTexture)
  {
    this->ActiveTexture->Deactivate();
    this->ActiveTexture = nullptr;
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
  if (!this->Hatching || this->DrawingVertices)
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
void vtkHatchingPolyDataMapper::ReplaceShaderLight(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  ++this->ShaderBuildCount;
  const bool hatched = this->IsHatchedPrimitive(act);
  if (hatched)
  {
    // Declarations go before VTK's lighting uniforms, which consume the tag.
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    std::ostringstream dec;
    switch (this->Style->GetEffectiveThreshold())
    {
      case vtkHatchingStyle::Seed:
        dec << "#define HATCH_THRESHOLD_SEED\n";
        break;
      case vtkHatchingStyle::Antialiased:
        dec << "#define HATCH_THRESHOLD_ANTIALIASED\n";
        break;
      default:
        break;
    }
    if (this->Coordinates == vtkHatchingStyle::TextureCoordinates)
    {
      dec << "#define HATCH_COORDINATES_TCOORD\n";
    }
    else if (this->Coordinates == vtkHatchingStyle::CurvatureAligned)
    {
      dec << "#define HATCH_COORDINATES_CURVATURE\n";
    }
    else if (this->Coordinates == vtkHatchingStyle::ObjectSpace)
    {
      dec << "#define HATCH_COORDINATES_OBJECT\n";
      // VTK's normal code (it runs before this) declares normalMC only when the
      // normals are used for lighting; otherwise the shader takes facet normals
      this->UseNormalMC = this->HaveNormals &&
        shaders[vtkShader::Vertex]->GetSource().find("in vec3 normalMC;") != std::string::npos;
      if (this->UseNormalMC)
      {
        dec << "#define HATCH_HAVE_NORMALS\n";
      }
    }
    if (this->Style->GetMode() == vtkHatchingStyle::Halftone)
    {
      dec << "#define HATCH_HALFTONE\n";
      if (this->Style->GetScreen() == vtkHatchingStyle::LineScreen)
      {
        dec << "#define HATCH_LINE_SCREEN\n";
      }
    }
    if (this->Tone == vtkHatchingStyle::ToneFromData)
    {
      dec << "#define HATCH_TONE_DATA\n";
    }
    else if (this->Tone == vtkHatchingStyle::ToneFromDataAndLight)
    {
      dec << "#define HATCH_TONE_DATA_LIGHT\n";
    }
    dec << vtkHatchingToneFS << "\n" << vtkHatchingCoordinatesFS << "\n//VTK::Light::Dec\n";
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", dec.str());
    shaders[vtkShader::Fragment]->SetSource(fs);
  }

  this->Superclass::ReplaceShaderLight(shaders, ren, act);

  if (hatched)
  {
    // After VTK's lighting code, which ends by writing gl_FragData[0] and re-appends
    // the tag; keep the tag for later passes.
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkShaderProgram::Substitute(
      fs, "//VTK::Light::Impl", std::string(vtkHatchingInkFS) + "  //VTK::Light::Impl\n", false);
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
  if (this->IsHatchedPrimitive(act))
  {
    std::string vsDec;
    std::string vsImpl;
    std::string gsDec;
    std::string gsImpl;
    if (this->Tone != vtkHatchingStyle::ToneFromLight)
    {
      vsDec += "in float hatchToneMC;\nout float hatchToneVSOutput;\n";
      vsImpl += "hatchToneVSOutput = hatchToneMC;\n";
      gsDec += "in float hatchToneVSOutput[];\nout float hatchToneGSOutput;\n";
      gsImpl += "hatchToneGSOutput = hatchToneVSOutput[i];\n";
    }
    if (this->Coordinates == vtkHatchingStyle::ScreenSpace)
    {
      // gl_FragCoord needs no input
    }
    else if (this->Coordinates == vtkHatchingStyle::TextureCoordinates)
    {
      vsDec += "in vec2 hatchTCoordMC;\nout vec2 hatchTCoordVSOutput;\n";
      vsImpl += "hatchTCoordVSOutput = hatchTCoordMC;\n";
      gsDec += "in vec2 hatchTCoordVSOutput[];\nout vec2 hatchTCoordGSOutput;\n";
      gsImpl += "hatchTCoordGSOutput = hatchTCoordVSOutput[i];\n";
    }
    else if (this->Coordinates == vtkHatchingStyle::CurvatureAligned)
    {
      // vtkCurvatureStrokeCoordinates's (u, v), used like texture coordinates
      vsDec += "in vec2 hatchCurvatureMC;\nout vec2 hatchCurvatureVSOutput;\n";
      vsImpl += "hatchCurvatureVSOutput = hatchCurvatureMC;\n";
      gsDec += "in vec2 hatchCurvatureVSOutput[];\nout vec2 hatchCurvatureGSOutput;\n";
      gsImpl += "hatchCurvatureGSOutput = hatchCurvatureVSOutput[i];\n";
    }
    else
    {
      // vertexMC may be shifted and scaled by the VBO for precision: undo it, so the
      // pattern stays fixed to the model whatever the VBO does
      vsDec += "uniform vec3 hatchVertexShift;\nuniform vec3 hatchVertexScale;\n"
               "out vec3 hatchPositionVSOutput;\n";
      vsImpl += "hatchPositionVSOutput = vertexMC.xyz / hatchVertexScale + hatchVertexShift;\n";
      gsDec += "in vec3 hatchPositionVSOutput[];\nout vec3 hatchPositionGSOutput;\n";
      gsImpl += "hatchPositionGSOutput = hatchPositionVSOutput[i];\n";
      if (this->UseNormalMC)
      {
        // normalMC is declared by VTK's normal code, which runs before this
        vsDec += "out vec3 hatchNormalVSOutput;\n";
        vsImpl += "hatchNormalVSOutput = normalMC;\n";
        gsDec += "in vec3 hatchNormalVSOutput[];\nout vec3 hatchNormalGSOutput;\n";
        gsImpl += "hatchNormalGSOutput = hatchNormalVSOutput[i];\n";
      }
    }
    std::string vs = shaders[vtkShader::Vertex]->GetSource();
    vtkShaderProgram::Substitute(vs, "//VTK::TCoord::Dec", vsDec + "//VTK::TCoord::Dec");
    vtkShaderProgram::Substitute(vs, "//VTK::TCoord::Impl", vsImpl + "//VTK::TCoord::Impl");
    shaders[vtkShader::Vertex]->SetSource(vs);
    // With a geometry shader (edges, wide lines) the varyings pass through it; VTK
    // renames the fragment shader's VSOutput inputs to GSOutput then.
    std::string gs = shaders[vtkShader::Geometry]->GetSource();
    if (!gs.empty())
    {
      vtkShaderProgram::Substitute(gs, "//VTK::TCoord::Dec", gsDec + "//VTK::TCoord::Dec");
      vtkShaderProgram::Substitute(gs, "//VTK::TCoord::Impl", gsImpl + "//VTK::TCoord::Impl");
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

  // curvature-aligned stroke coordinates, whatever the mode (a mode change then needs
  // no rebuild); CurrentInput is the input being built
  this->CurvatureArrayBuilt = this->Style->GetCurvatureCoordinatesArrayName();
  this->VBOs->CacheDataArray(
    "hatchCurvatureMC", this->GetCurvatureCoordinates(), renWin->GetVBOCache(), VTK_FLOAT);

  // tone from data: the array through the tone function, once per change
  vtkDataArray* toneArray =
    this->Tone != vtkHatchingStyle::ToneFromLight ? this->GetToneArray() : nullptr;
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
  this->ToneBuildTime.Modified();
  this->Superclass::BuildBufferObjects(ren, act);
}

//------------------------------------------------------------------------------
void vtkHatchingPolyDataMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);

  vtkShaderProgram* program = cellBO.Program;
  if (!program || !program->IsUniformUsed("hatchInkColor"))
  {
    return;
  }
  vtkHatchingStyle* style = this->Style;
  if (this->ActiveTexture && program->IsUniformUsed("hatchPattern"))
  {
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
    this->SetCurvatureParameters(program);
  }
  const double angle = style->GetAngle() * M_PI / 180.0;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double sx = 1.0 / (unit * style->GetStrokeScale() * tileUnits[0]);
  const double sy = 1.0 / (unit * style->GetStrokeScale() * tileUnits[1]);
  const float matrix[4] = { static_cast<float>(sx * c), static_cast<float>(sx * s),
    static_cast<float>(-sy * s), static_cast<float>(sy * c) };
  program->SetUniform4f("hatchPatternMatrix", matrix);
  const float offset[2] = { 0.0f, 0.0f };
  program->SetUniform2f("hatchPatternOffset", offset);
  program->SetUniformf("hatchSharpness", static_cast<float>(style->GetSharpness()));
  program->SetUniform3f("hatchInkColor", style->GetInkColor());
  program->SetUniform3f("hatchPaperColor", style->GetPaperColor());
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
void vtkHatchingPolyDataMapper::SetCurvatureParameters(vtkShaderProgram* program)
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
  os << indent << "Style:\n";
  this->Style->PrintSelf(os, indent.GetNextIndent());
}
