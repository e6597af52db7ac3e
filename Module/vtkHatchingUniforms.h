// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingUniforms
 * @brief   Sets every hatching uniform of a draw from the style and the render state.
 *
 * The shader's text depends on few choices (vtkHatchingShaderComposer); everything
 * else a style holds (angle, stroke scale, sharpness, colours, tone curve, paper
 * scale, region patterns) reaches the shader as uniforms, set on every draw, so
 * changing those settings rebuilds nothing. This is the one place that turns them,
 * together with the render state (the print export's stroke factor, the tile of a
 * magnified picture, the vertex buffer's shift and scale, the input's size, the
 * texture units of the bound textures), into uniform values. A uniform the program
 * does not use is not set.
 *
 * Private to the module: not installed, not wrapped.
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingShaderComposer
 */

#ifndef vtkHatchingUniforms_h
#define vtkHatchingUniforms_h

class vtkHatchingCellAttributes;
class vtkHatchingIllustrationTextures;
class vtkHatchingStyle;
class vtkOpenGLVertexBufferObject;
class vtkPolyData;
class vtkRenderer;
class vtkShaderProgram;

class vtkHatchingUniforms
{
public:
  /// What one draw's uniforms depend on besides the program.
  struct Draw
  {
    vtkHatchingStyle* Style = nullptr;
    vtkRenderer* Renderer = nullptr;
    int Coordinates = 0;          ///< vtkHatchingStyle::CoordinateModeType in effect
    vtkPolyData* Input = nullptr; ///< its bounds give the default object unit
    vtkOpenGLVertexBufferObject* Positions = nullptr; ///< vertexMC, with its shift and scale
    vtkHatchingIllustrationTextures* Textures = nullptr;
    vtkHatchingCellAttributes* Cells = nullptr;
  };

  /// Set the hatching uniforms `program` uses for `draw` (binding the pattern if sampled).
  static void Set(vtkShaderProgram* program, const Draw& draw);

  /// The style's stroke scale times the print export's factor of `renderer`.
  static double GetStrokeScale(vtkHatchingStyle* style, vtkRenderer* renderer);

  /// The pixels one pattern tile spans under scale coherence (the octaves' wanted size,
  /// 1 / hatchOctaveRate): the stroke scale, the print factor and the window's tile scale.
  static double GetOctaveTilePixels(vtkHatchingStyle* style, vtkRenderer* renderer);

private:
  static void SetObjectSpaceParameters(vtkShaderProgram* program, const Draw& draw);
  static void SetObjectUnitParameters(vtkShaderProgram* program, const Draw& draw);
  static void SetOctaveLevelParameters(vtkShaderProgram* program, const Draw& draw);
  static void SetRegionParameters(
    vtkShaderProgram* program, const Draw& draw, double unit, double strokeScale);
  static void SetCoherenceParameters(vtkShaderProgram* program, const Draw& draw);
  static void SetIllustrationParameters(vtkShaderProgram* program, const Draw& draw);
  /// Screen-space pattern matrix and offset for tiled (magnified) rendering.
  static void SetTileParameters(vtkRenderer* renderer, float matrix[4], float offset[2]);
};

#endif
// VTK-HeaderTest-Exclude: vtkHatchingUniforms.h
