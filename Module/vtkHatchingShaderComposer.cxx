// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingShaderComposer.h"

#include "vtkHatchingStyle.h"
#include "vtkOpenGLError.h" // the GL headers: GL_ES_VERSION_3_0 where VTK is built for ES

// shader snippets, embedded at build time from glsl/*.glsl
#include "vtkHatchingCoordinatesFS.h"
#include "vtkHatchingCrossHatchFS.h"
#include "vtkHatchingCrossWidthsVS.h"
#include "vtkHatchingIllustrationFS.h"
#include "vtkHatchingInkFS.h"
#include "vtkHatchingOctaveLevelVS.h"
#include "vtkHatchingOctavesFS.h"
#include "vtkHatchingRegionsFS.h"
#include "vtkHatchingTonalArtMapFS.h"
#include "vtkHatchingToneCurveFS.h"
#include "vtkHatchingToneFS.h"

#include <utility>
#include <vector>

//------------------------------------------------------------------------------
bool vtkHatchingShaderState::operator==(const vtkHatchingShaderState& o) const
{
  return this->StrokeMap == o.StrokeMap && this->LineScreen == o.LineScreen &&
    this->Threshold == o.Threshold && this->Coordinates == o.Coordinates &&
    this->NormalMC == o.NormalMC && this->Octaves == o.Octaves &&
    this->OctaveAxes == o.OctaveAxes && this->OctaveVertexLevel == o.OctaveVertexLevel &&
    this->TonalArtMap == o.TonalArtMap && this->CrossHatch == o.CrossHatch &&
    this->CrossAligned == o.CrossAligned && this->CrossSeams == o.CrossSeams &&
    this->Lightmap == o.Lightmap && this->PaperImage == o.PaperImage &&
    this->PaperOnSurface == o.PaperOnSurface && this->Tone == o.Tone &&
    this->CellTone == o.CellTone && this->Regions == o.Regions &&
    this->RegionScreens == o.RegionScreens && this->RegionMap == o.RegionMap &&
    this->InkFromColor == o.InkFromColor && this->BlackOnWhite == o.BlackOnWhite &&
    this->LightOnly == o.LightOnly && this->ToneCurve == o.ToneCurve &&
    this->LineFade == o.LineFade && this->Edges == o.Edges && this->EdgeOpacity == o.EdgeOpacity &&
    this->Lit == o.Lit && this->Coverage == o.Coverage;
}

//------------------------------------------------------------------------------
bool vtkHatchingShaderComposer::UsesOctaveCode(const State& state)
{
  return state.Octaves || state.TonalArtMap || state.Lightmap != 0;
}

//------------------------------------------------------------------------------
bool vtkHatchingShaderComposer::PatternFromVertices(const State& state)
{
  // regions place a pattern of their own per region on the coordinates themselves
  return !state.Regions &&
    (state.Coordinates == vtkHatchingStyle::TextureCoordinates ||
      state.Coordinates == vtkHatchingStyle::CurvatureAligned);
}

//------------------------------------------------------------------------------
bool vtkHatchingShaderComposer::LineCoordinate(const State& state)
{
  return !state.StrokeMap && state.LineScreen && PatternFromVertices(state) &&
    !state.OctaveVertexLevel;
}

//------------------------------------------------------------------------------
bool vtkHatchingShaderComposer::UniformConstants(const State& state)
{
  return LineCoordinate(state) || state.CrossAligned;
}

//------------------------------------------------------------------------------
bool vtkHatchingShaderComposer::CrossWidthsFromVertices(const State& state)
{
  // the vertex frame knows the screen's change of both row directions where the octave
  // level comes from it and one scale holds for both axes (no per-axis octaves)
  return state.CrossHatch && !state.CrossAligned && state.OctaveVertexLevel && !state.OctaveAxes &&
    state.Threshold == vtkHatchingStyle::Antialiased;
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::PatternOf(const std::string& coordinates)
{
  // the style's pattern transform (vtkHatchingToneFS's hatchPatternVector) in the vertex
  // shader: affine, so interpolating its result gives what a fragment computes from the
  // interpolated coordinates, without the per-pixel reads of the flat matrix and offset
  // and their multiplications (llvmpipe runs them for every pixel)
  return "vec2(dot(hatchPatternMatrix.xy, " + coordinates + "), dot(hatchPatternMatrix.zw, " +
    coordinates + ")) + hatchPatternOffset";
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::LineOf(const std::string& coordinates)
{
  // the t of PatternOf: all the line screen reads
  return "dot(hatchPatternMatrix.zw, " + coordinates + ") + hatchPatternOffset.y";
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::ThresholdDefines(const State& state)
{
  switch (state.Threshold)
  {
    case vtkHatchingStyle::Seed:
      return "#define HATCH_THRESHOLD_SEED\n";
    case vtkHatchingStyle::Antialiased:
      return "#define HATCH_THRESHOLD_ANTIALIASED\n";
    default:
      return "";
  }
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::MeshCoordinateDefines(const State& state)
{
  // texture and curvature coordinates alike
  std::string defines = PatternFromVertices(state) ? "#define HATCH_PATTERN_FROM_VERTICES\n" : "";
  defines += LineCoordinate(state) ? "#define HATCH_LINE_COORDINATE\n" : "";
  defines += UniformConstants(state) ? "#define HATCH_UNIFORM_CONSTANTS\n" : "";
  return defines;
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::CoordinateDefines(const State& state)
{
  switch (state.Coordinates)
  {
    case vtkHatchingStyle::TextureCoordinates:
      return "#define HATCH_COORDINATES_TCOORD\n" + MeshCoordinateDefines(state);
    case vtkHatchingStyle::CurvatureAligned:
      return "#define HATCH_COORDINATES_CURVATURE\n" + MeshCoordinateDefines(state);
    case vtkHatchingStyle::ObjectSpace:
      // without VTK's normalMC the shader takes facet normals
      return std::string("#define HATCH_COORDINATES_OBJECT\n") +
        (state.NormalMC ? "#define HATCH_HAVE_NORMALS\n" : "");
    default:
      return ""; // screen space
  }
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::PatternDefines(const State& state)
{
  std::string defines;
  if (!state.StrokeMap)
  {
    defines += "#define HATCH_HALFTONE\n";
    defines += state.LineScreen ? "#define HATCH_LINE_SCREEN\n" : "";
  }
  defines += state.InkFromColor ? "#define HATCH_INK_FROM_COLOR\n" : "";
  defines += state.BlackOnWhite ? "#define HATCH_BLACK_ON_WHITE\n" : "";
  return defines;
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::ToneDefines(const State& state)
{
  std::string defines;
  if (state.Tone == vtkHatchingStyle::ToneFromData)
  {
    defines += "#define HATCH_TONE_DATA\n";
  }
  else if (state.Tone == vtkHatchingStyle::ToneFromDataAndLight)
  {
    defines += "#define HATCH_TONE_DATA_LIGHT\n";
  }
  defines += state.LightOnly ? "#define HATCH_LIGHT_ONLY\n" : "";
  defines += state.ToneCurve ? "#define HATCH_TONE_CURVE\n" : "";
  defines += state.LineFade ? "#define HATCH_LINE_FADE\n" : "";
  return defines;
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::CellAttributeDefines(const State& state)
{
  std::string defines;
  if (state.Regions)
  {
    defines += "#define HATCH_REGIONS\n";
    defines += state.RegionScreens ? "#define HATCH_REGION_SCREENS\n" : "";
    defines += state.RegionMap ? "#define HATCH_REGION_MAP\n" : "";
  }
  defines += state.CellTone ? "#define HATCH_CELL_TONE\n" : "";
  return defines;
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::IllustrationDefines(const State& state)
{
  std::string defines;
  defines += state.Lightmap == 1 ? "#define HATCH_LIGHTMAP_ARRAY\n" : "";
  defines += state.Lightmap == 2 ? "#define HATCH_LIGHTMAP_IMAGE\n" : "";
  defines += state.PaperImage ? "#define HATCH_PAPER_IMAGE\n" : "";
  defines += state.PaperImage && state.PaperOnSurface ? "#define HATCH_PAPER_SURFACE\n" : "";
  return defines;
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::OctaveDefines(const State& state)
{
  std::string defines;
  defines += state.OctaveAxes ? "#define HATCH_OCTAVE_AXES\n" : "";
  defines += state.OctaveVertexLevel ? "#define HATCH_OCTAVE_VERTEX_LEVEL\n" : "";
  if (state.TonalArtMap)
  {
    // the map's levels take the octaves' place; the octave code serves its tone table
    // (and a lightmap's shift moves the level)
    defines += "#define HATCH_TONAL_ART_MAP\n";
  }
  else if (state.Octaves)
  {
    defines += "#define HATCH_OCTAVES\n";
  }
  else if (state.Lightmap != 0)
  {
    // the detail is an octave shift: the octave code at the pattern's own size
    defines += "#define HATCH_OCTAVES\n#define HATCH_OCTAVE_FIXED\n";
  }
  if (state.CrossHatch)
  {
    // the built-in stroke map computed: no texture fetch (on llvmpipe a trilinear fetch
    // costs far more time than its instructions say)
    defines += "#define HATCH_CROSS_HATCH\n";
    defines += CrossWidthsFromVertices(state) ? "#define HATCH_CROSS_VERTEX_WIDTHS\n" : "";
    // on curvature coordinates the rows follow their axes, each at its axis's octave
    // (the vertices' rates): strokes along the lines of curvature and across them
    defines += state.CrossAligned ? "#define HATCH_CROSS_ALIGNED\n" : "";
    // ... straightened towards the coordinates' seams
    defines += state.CrossSeams ? "#define HATCH_CROSS_SEAMS\n" : "";
  }
  else if (!state.TonalArtMap && (state.Octaves || state.Lightmap != 0) &&
    (state.StrokeMap || !state.LineScreen))
  {
    // a sampled pattern: both octaves and their union's tone in one trilinear fetch of
    // the octave layers (the line screen computes its octaves exactly)
    defines += "#define HATCH_OCTAVE_LAYERS\n";
  }
  return defines;
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::EdgeDefines(const State& state)
{
  if (!state.Edges)
  {
    return "";
  }
  // VTK's edge code (run before the lighting) mixes the edge colour in by emix; the
  // hatching keeps the edges over the ink the same way
  return state.EdgeOpacity ? "#define HATCH_EDGE_MIX (emix * edgeOpacity)\n"
                           : "#define HATCH_EDGE_MIX emix\n";
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::FragmentExtensions(const State& state)
{
  // The octave level, ramp widths and a stroke's reach come from floats' bits
  // (hatchOctaveSplit, hatchSqrtBits; every hatched shader has the latter two): core in
  // GLSL 3.30, an extension of the GLSL 1.50 VTK asks for on desktop GL. Mesa defines the
  // extension's macro whether or not it is enabled, so it is enabled in every hatched
  // shader; a driver without it defines no GL_ARB_shader_bit_encoding and the shader
  // falls back to sqrt and log2/exp2 ("enable" only warns about an unknown extension)
  (void)state;
#ifdef GL_ES_VERSION_3_0
  return ""; // GLSL ES wants extensions before VTK's precision statements; sqrt there
#else
  return "#extension GL_ARB_shader_bit_encoding : enable\n";
#endif
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::FragmentDeclarations(const State& state)
{
  std::string dec;
  // every switch first, then every snippet once, in the order they depend on each other
  dec += CellAttributeDefines(state);
  dec += ThresholdDefines(state);
  dec += CoordinateDefines(state);
  dec += PatternDefines(state);
  dec += EdgeDefines(state);
  dec += ToneDefines(state);
  dec += IllustrationDefines(state);
  dec += OctaveDefines(state);
  dec += std::string(vtkHatchingToneFS) + "\n";
  if (state.Lightmap != 0 || state.PaperImage)
  {
    dec += std::string(vtkHatchingIllustrationFS) + "\n";
  }
  if (UsesOctaveCode(state))
  {
    dec += std::string(vtkHatchingOctavesFS) + "\n";
  }
  if (state.TonalArtMap)
  {
    dec += std::string(vtkHatchingTonalArtMapFS) + "\n";
  }
  if (state.CrossHatch)
  {
    dec += std::string(vtkHatchingCrossHatchFS) + "\n";
  }
  dec += std::string(vtkHatchingToneCurveFS) + "\n";
  dec += std::string(vtkHatchingCoordinatesFS) + "\n";
  if (state.Regions || state.CellTone)
  {
    dec += std::string(vtkHatchingRegionsFS) + "\n";
  }
  return dec;
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::FragmentImplementation(const State& state)
{
  // HATCH_LIT: the tone is VTK's lit colour (colour ink divides by the colour's own)
  // HATCH_COVERAGE: the ink coverage and a mark of hatched pixels, for the vector export
  return std::string(state.Lit ? "\n#define HATCH_LIT\n" : "") +
    (state.Coverage ? "#define HATCH_COVERAGE\n" : "") + vtkHatchingInkFS;
}

//------------------------------------------------------------------------------
std::string vtkHatchingShaderComposer::MaterialImplementation(const State& state)
{
  // the tone from the light alone: VTK's lighting code (any light complexity, PBR too)
  // lights a white material of the surface's intensities; the colour is kept for the ink
  return state.LightOnly ? "  vec3 hatchSurfaceColor = hatchWhiteMaterial(ambientColor, "
                           "diffuseColor, ambientIntensity, diffuseIntensity);\n"
                         : "";
}

//------------------------------------------------------------------------------
void vtkHatchingShaderComposer::AddVarying(Outputs& out, const std::string& type,
  const std::string& attribute, const std::string& name, const std::string& value)
{
  // a vertex attribute (or a value computed from one) passed on, through the geometry
  // shader when VTK uses one (its fragment shader then reads GSOutput)
  out.VertexDeclarations += (attribute.empty() ? "" : "in " + type + " " + attribute + ";\n") +
    "out " + type + " " + name + "VSOutput;\n";
  out.VertexImplementation += name + "VSOutput = " + value + ";\n";
  out.GeometryDeclarations +=
    "in " + type + " " + name + "VSOutput[];\nout " + type + " " + name + "GSOutput;\n";
  out.GeometryImplementation += name + "GSOutput = " + name + "VSOutput[i];\n";
}

//------------------------------------------------------------------------------
void vtkHatchingShaderComposer::AddToneOutputs(const State& state, Outputs& out)
{
  // tone from a point array (a cell array is read per primitive instead)
  if (state.Tone != vtkHatchingStyle::ToneFromLight && !state.CellTone)
  {
    AddVarying(out, "float", "hatchToneMC", "hatchTone", "hatchToneMC");
  }
}

//------------------------------------------------------------------------------
void vtkHatchingShaderComposer::AddIllustrationOutputs(const State& state, Outputs& out)
{
  if (state.Lightmap == 1)
  {
    AddVarying(out, "float", "hatchLightmapMC", "hatchLightmap", "hatchLightmapMC");
  }
  if (state.Lightmap == 2 || (state.PaperImage && state.PaperOnSurface))
  {
    // the mesh's texture coordinates; declared by the coordinates when they use them
    const bool declared = state.Coordinates == vtkHatchingStyle::TextureCoordinates;
    AddVarying(out, "vec2", declared ? "" : "hatchTCoordMC", "hatchSurfaceTCoord", "hatchTCoordMC");
  }
}

//------------------------------------------------------------------------------
void vtkHatchingShaderComposer::AddCoordinateOutputs(const State& state, Outputs& out)
{
  switch (state.Coordinates)
  {
    case vtkHatchingStyle::TextureCoordinates:
      if (LineCoordinate(state))
      {
        out.VertexDeclarations += "in vec2 hatchTCoordMC;\n";
        AddVarying(out, "float", "", "hatchPatternCoord", LineOf("hatchTCoordMC"));
      }
      else if (PatternFromVertices(state))
      {
        AddVarying(out, "vec2", "hatchTCoordMC", "hatchPatternCoord", PatternOf("hatchTCoordMC"));
      }
      else
      {
        AddVarying(out, "vec2", "hatchTCoordMC", "hatchTCoord", "hatchTCoordMC");
      }
      if (state.OctaveAxes)
      {
        // the octaves of each axis follow the coordinates' rates on the surface
        // (vtkHatching::OctaveAxes of the pattern axes, per vertex)
        out.VertexDeclarations += "in vec2 hatchMetricMC;\n";
        out.VertexImplementation +=
          "vec3 hatchH = vec3(hatchMetricMC, 1.0 - hatchMetricMC.x);\n"
          "vec2 hatchMx = hatchPatternMatrix.xy;\n"
          "vec2 hatchMy = hatchPatternMatrix.zw;\n"
          "float hatchQx = dot(hatchMx, vec2(hatchH.x * hatchMx.x + hatchH.y * hatchMx.y, "
          "hatchH.y * hatchMx.x + hatchH.z * hatchMx.y));\n"
          "float hatchQy = dot(hatchMy, vec2(hatchH.x * hatchMy.x + hatchH.y * hatchMy.y, "
          "hatchH.y * hatchMy.x + hatchH.z * hatchMy.y));\n";
        AddVarying(out, "float", "", "hatchOctaveAxes",
          "0.5 * log2(max(hatchQy, 1e-30) / max(hatchQx, 1e-30))");
      }
      break;
    case vtkHatchingStyle::CurvatureAligned:
      // vtkCurvatureStrokeCoordinates's (u, v), used like texture coordinates
      if (LineCoordinate(state))
      {
        out.VertexDeclarations += "in vec2 hatchStrokeUVMC;\n";
        AddVarying(
          out, "float", "", "hatchPatternCoord", LineOf("(hatchStrokeUVMC * hatchObjectScale)"));
      }
      else if (PatternFromVertices(state))
      {
        AddVarying(out, "vec2", "hatchStrokeUVMC", "hatchPatternCoord",
          PatternOf("(hatchStrokeUVMC * hatchObjectScale)"));
      }
      else
      {
        AddVarying(out, "vec2", "hatchStrokeUVMC", "hatchCurvature", "hatchStrokeUVMC");
      }
      if (state.CrossSeams)
      {
        // the built-in map's jitter, none on the coordinates' seams and all two line-screen
        // periods (16 units of the 256 of its tile) from them (vtkHatchingCrossHatchFS): a
        // surface quantity, interpolated with perspective as the rates are
        AddVarying(out, "float", "hatchSeamMC", "hatchCrossJitter",
          "min(hatchSeamMC * hatchObjectScale * length(hatchPatternMatrix.xy) * (256.0 / 16.0), "
          "1.0)");
      }
      break;
    case vtkHatchingStyle::ObjectSpace:
      // vertexMC may be shifted and scaled by the VBO for precision: undo it, so the
      // pattern stays fixed to the model whatever the VBO does
      out.VertexDeclarations += "uniform vec3 hatchVertexShift;\nuniform vec3 hatchVertexScale;\n";
      AddVarying(
        out, "vec3", "", "hatchPosition", "vertexMC.xyz / hatchVertexScale + hatchVertexShift");
      if (state.NormalMC)
      {
        // normalMC is declared by VTK's normal code
        AddVarying(out, "vec3", "", "hatchNormal", "normalMC");
      }
      break;
    default:
      break; // screen space: gl_FragCoord needs no input
  }
}

//------------------------------------------------------------------------------
void vtkHatchingShaderComposer::AddOctaveLevelOutputs(const State& state, Outputs& out)
{
  if (!state.OctaveVertexLevel)
  {
    return;
  }
  // the octave level of each pattern axis from the frame of the coordinates
  // (vtkHatchingOctaveLevelVS.glsl); VTK declares MCDCMatrix after the texture-coordinate
  // tag, so the function takes it (and the pattern's uniforms) as arguments in main()
  const bool curvature = state.Coordinates == vtkHatchingStyle::CurvatureAligned;
  out.VertexDeclarations += "in vec3 hatchFrameSMC;\nin vec3 hatchFrameTMC;\n"
                            "uniform vec3 hatchFrameScale;\nuniform vec2 hatchViewportHalf;\n" +
    std::string(vtkHatchingOctaveLevelVS) + "\n";
  // over the clip w, interpolated with perspective like the pattern coordinates: see the
  // snippet
  const std::string value =
    std::string("hatchOctaveRatesOf(MCDCMatrix, vertexMC, hatchFrameSMC * hatchFrameScale, "
                "hatchFrameTMC * hatchFrameScale, hatchPatternMatrix, ") +
    (curvature ? "hatchObjectScale" : "1.0") + ", hatchOctaveRate, hatchViewportHalf)";
  AddVarying(out, "vec2", "", "hatchOctaveRates", value);
  if (CrossWidthsFromVertices(state))
  {
    // the cross-hatching's ramp widths from the same frame (vtkHatchingCrossWidthsVS.glsl),
    // interpolated as the rates are
    out.VertexDeclarations += std::string(vtkHatchingCrossWidthsVS) + "\n";
    AddVarying(out, "vec2", "", "hatchCrossWidths",
      "hatchCrossWidthsOf(MCDCMatrix, vertexMC, hatchFrameSMC * hatchFrameScale, "
      "hatchFrameTMC * hatchFrameScale, hatchPatternMatrix, hatchOctaveRate, "
      "hatchViewportHalf)");
  }
}

//------------------------------------------------------------------------------
void vtkHatchingShaderComposer::AddConstants(const State& state, Outputs& out)
{
  // per-draw constants: the vertex shader passes its uniforms on as flat inputs of the
  // fragment shader (vtkHatchingToneFS.glsl), cheaper there on llvmpipe
  std::vector<std::pair<const char*, const char*>> constants{ { "vec4", "hatchPatternMatrix" },
    { "vec2", "hatchPatternOffset" }, { "float", "hatchSharpness" }, { "vec3", "hatchInkColor" },
    { "vec3", "hatchPaperColor" } };
  if (state.Coordinates == vtkHatchingStyle::ObjectSpace ||
    state.Coordinates == vtkHatchingStyle::CurvatureAligned)
  {
    constants.emplace_back("float", "hatchObjectScale");
  }
  if (UsesOctaveCode(state))
  {
    constants.emplace_back("float", "hatchOctaveRate");
    constants.emplace_back("float", "hatchOctaveShare");
  }
  auto passOn = [&out](const std::string& type, const std::string& name, const std::string& value)
  {
    out.VertexDeclarations += "flat out " + type + " " + name + "VSOutput;\n";
    out.VertexImplementation += name + "VSOutput = " + value + ";\n";
    out.GeometryDeclarations +=
      "flat in " + type + " " + name + "VSOutput[];\nflat out " + type + " " + name + "GSOutput;\n";
    out.GeometryImplementation += name + "GSOutput = " + name + "VSOutput[i];\n";
  };
  // (the line screen on mesh coordinates reads them as uniforms: see LineCoordinate)
  const bool flat = !UniformConstants(state);
  for (const auto& constant : constants)
  {
    const std::string type = constant.first;
    const std::string name = constant.second;
    out.VertexDeclarations += "uniform " + type + " " + name + ";\n";
    if (flat)
    {
      passOn(type, name, name);
    }
  }
  if (flat && UsesOctaveCode(state))
  {
    // the line screen's ramp takes the inverse of its slope: computed once per vertex,
    // not divided per pixel (a division costs llvmpipe far more time than its count)
    passOn("float", "hatchOctaveHalfTile", "0.5 / hatchOctaveRate");
  }
}

//------------------------------------------------------------------------------
vtkHatchingShaderComposer::Outputs vtkHatchingShaderComposer::VertexOutputs(const State& state)
{
  Outputs out;
  AddToneOutputs(state, out);
  AddIllustrationOutputs(state, out);
  AddCoordinateOutputs(state, out);
  AddConstants(state, out);
  AddOctaveLevelOutputs(state, out);
  return out;
}
