// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingShaderComposer
 * @brief   The one place that decides which hatching GLSL goes into a draw's shaders.
 *
 * vtkHatchingPolyDataMapper fills a vtkHatchingShaderComposer::State from the style, the
 * input and VTK's own state for the primitive being built (its light complexity, the
 * components of its vertex buffers, whether it draws edges), and the composer turns that
 * state into shader text: the preprocessor switches, the snippets of Module/glsl (each
 * at most once, in one fixed order), the vertex and geometry shader outputs and the
 * per-draw constants. Nothing here reads the text VTK generated, so a snippet can not
 * go in twice because two places each thought it needed it, and a new feature is one
 * more function and one more field of the state.
 *
 * Modelled on VTK's vtkVolumeShaderComposer.h (a function per feature). Private to the
 * module: not installed, not wrapped.
 *
 * @sa vtkHatchingPolyDataMapper
 */

#ifndef vtkHatchingShaderComposer_h
#define vtkHatchingShaderComposer_h

#include <string>

/// Everything the hatching shader's text depends on.
struct vtkHatchingShaderState
{
  bool StrokeMap = false;         ///< stroke map mode (else halftone)
  bool LineScreen = false;        ///< halftone with the computed line screen
  int Threshold = 0;              ///< vtkHatchingStyle::ThresholdType in effect
  int Coordinates = 0;            ///< vtkHatchingStyle::CoordinateModeType in effect
  bool NormalMC = false;          ///< VTK's vertex shader declares normalMC (object space)
  bool Octaves = false;           ///< scale coherence by octave blending
  bool OctaveAxes = false;        ///< per-axis octaves on the mesh's texture coordinates
  bool OctaveVertexLevel = false; ///< the octave level from the coordinates' frame per vertex
  bool TonalArtMap = false;
  bool CrossHatch = false;     ///< the built-in stroke map computed (no map set, octaves)
  bool CrossAligned = false;   ///< ... along the curvature coordinates' axes (not projected)
  bool CrossSeams = false;     ///< ... straightened towards their seams (seam distances)
  int Lightmap = 0;            ///< 0 none, 1 point array, 2 image on the texture coordinates
  bool PaperImage = false;     ///< a paper image
  bool PaperOnSurface = false; ///< placed by the texture coordinates
  int Tone = 0;                ///< vtkHatchingStyle::ToneSourceType in use
  bool CellTone = false;       ///< the tone comes from a cell array
  bool Regions = false;        ///< a pattern per region
  bool RegionScreens = false;  ///< regions use the built-in screens
  bool RegionMap = false;      ///< regions use the style's pattern
  bool InkFromColor = false;
  bool BlackOnWhite = false; ///< black ink, white paper, no paper image
  bool LightOnly = false;    ///< VTK's lights on a white material set the tone
  bool ToneCurve = false;    ///< gamma and curve code compiled in
  bool LineFade = false;     ///< the line screen's fade to its flat tone (octaves)
  bool Edges = false;        ///< VTK draws the edges of this surface (its emix)
  bool EdgeOpacity = false;  ///< VTK's edge code fades the edges by edgeOpacity
  bool Lit = false;          ///< VTK's lighting code ran (else the unlit colour)
  bool Coverage = false;     ///< write the ink coverage, not colours (vector export)

  bool operator==(const vtkHatchingShaderState& o) const;
  bool operator!=(const vtkHatchingShaderState& o) const { return !(*this == o); }
};

class vtkHatchingShaderComposer
{
public:
  using State = vtkHatchingShaderState;

  ///@{
  /**
   * Shader text for `state`. FragmentDeclarations() goes before VTK's lighting
   * declarations, MaterialImplementation() before VTK's lighting code (after its colour
   * code), FragmentImplementation() after VTK's lighting code (it reads
   * gl_FragData[0]). The vertex outputs are declarations and statements for the vertex
   * shader's and (when VTK uses one) the geometry shader's texture-coordinate tags.
   */
  static std::string FragmentDeclarations(const State& state);
  /**
   * Extension directives, which GLSL wants before any declaration: they go right after
   * VTK's version line (the //VTK::System::Dec tag, kept).
   */
  static std::string FragmentExtensions(const State& state);
  static std::string FragmentImplementation(const State& state);
  /// Statements that go before VTK's lighting code (they set its material).
  static std::string MaterialImplementation(const State& state);
  struct Outputs
  {
    std::string VertexDeclarations;
    std::string VertexImplementation;
    std::string GeometryDeclarations;
    std::string GeometryImplementation;
  };
  static Outputs VertexOutputs(const State& state);
  ///@}

  /// The snippets use the octave code (scale coherence, a tonal art map's tone
  /// correction, a lightmap's octave shift).
  static bool UsesOctaveCode(const State& state);

  /// The vertex shader gives the pattern coordinates (mesh and curvature coordinates
  /// without regions): HATCH_PATTERN_FROM_VERTICES.
  static bool PatternFromVertices(const State& state);

  /**
   * The line screen on the mesh's own coordinates (PatternFromVertices): its lines run
   * along the pattern's s axis, so the vertex shader passes t alone, the octave level
   * comes from the pixel's derivatives of t and the fragment shader reads the per-draw
   * constants as uniforms: HATCH_LINE_COORDINATE and HATCH_UNIFORM_CONSTANTS.
   * Why: on llvmpipe a triangle's setup and its fragments' interpolation cost per
   * input slot, with a step above VTK's own two slots (normal, view position) and the
   * position; a third slot (the level's rate, a second coordinate, a flat constant)
   * costs the bunny at 1080p about 0.1 of stock's frame, more than the derivatives and
   * the uniform reads cost per pixel (Documentation/speed.md).
   */
  static bool LineCoordinate(const State& state);

  /**
   * Whether the fragment shader reads the per-draw constants as uniforms instead of flat
   * inputs from the vertex shader: where its inputs would otherwise take a slot more
   * than VTK's two and the pattern's (the line screen on mesh coordinates, the
   * cross-hatching along curvature coordinates).
   */
  static bool UniformConstants(const State& state);

  /// The vertex shader gives the built-in cross-hatching's ramp widths (the octave level
  /// from the vertices, one scale for both axes, the antialiased ramp):
  /// HATCH_CROSS_VERTEX_WIDTHS.
  static bool CrossWidthsFromVertices(const State& state);

private:
  // one function per feature: its preprocessor switches
  static std::string ThresholdDefines(const State& state);
  static std::string CoordinateDefines(const State& state);
  static std::string MeshCoordinateDefines(const State& state);
  static std::string PatternDefines(const State& state);
  static std::string ToneDefines(const State& state);
  static std::string CellAttributeDefines(const State& state);
  static std::string IllustrationDefines(const State& state);
  static std::string OctaveDefines(const State& state);
  static std::string EdgeDefines(const State& state);
  // one function per feature: what the vertex shader passes on
  static void AddVarying(Outputs& out, const std::string& type, const std::string& attribute,
    const std::string& name, const std::string& value);
  static std::string PatternOf(const std::string& coordinates);
  static std::string LineOf(const std::string& coordinates);
  static void AddToneOutputs(const State& state, Outputs& out);
  static void AddIllustrationOutputs(const State& state, Outputs& out);
  static void AddCoordinateOutputs(const State& state, Outputs& out);
  static void AddOctaveLevelOutputs(const State& state, Outputs& out);
  static void AddConstants(const State& state, Outputs& out);
};

#endif
// VTK-HeaderTest-Exclude: vtkHatchingShaderComposer.h
