// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingPolyDataMapper
 * @brief   Draws lit surfaces as pen-and-ink hatching, in one pass on the GPU.
 *
 * vtkHatchingPolyDataMapper is a vtkOpenGLPolyDataMapper that keeps all of VTK's
 * lighting (no light, headlight, light kits, positional and spot lights, materials,
 * scalar colouring) and turns its result into ink on paper, following Freudenberg's
 * real-time stroke-based halftoning: the luminance of the lit colour is the target
 * intensity I, a halftone screen or prioritized stroke map gives T at every pixel, and
 * a threshold of T + I decides between ink and paper, so strokes thicken (halftone) or
 * more stroke layers appear (stroke map) where the light falls off. Specular
 * highlights raise I and so turn to paper.
 *
 * What is drawn is described by a vtkHatchingStyle (GetStyle()), which may be shared
 * by many mappers. Changing its numbers between frames only updates uniforms; the
 * shader is rebuilt only when its mode, threshold kind or coordinate mode change, and
 * the pattern texture is uploaded only when the pattern itself changes.
 *
 * The ink code is inserted at `//VTK::Light::Impl`, after VTK's own lighting code and
 * keeping the tag, so render passes that edit lighting (vtkShadowMapPass) or read the
 * result later (depth peeling, hardware picking) keep working. Points and lines, and
 * surfaces drawn as wireframe or points, are drawn as the stock mapper draws them.
 *
 * Texture coordinates: in TextureCoordinates mode (the default) the mesh's own
 * coordinates place the pattern on the surface. A mesh without them (an isosurface, a
 * scan) is drawn with curvature-aligned stroke coordinates that the mapper computes
 * once and keeps until the mesh changes (vtkHatchingStyle::AutomaticCoordinates; the
 * CurvatureAligned mode's drawing): strokes that run along the lines of curvature, as
 * an illustrator's do. The rule: the mesh is made of triangles only (the drawn mesh
 * then keeps the input's cell ids, for picking and cell data), has at most
 * vtkHatchingStyle::AutomaticCoordinatesMaximumPoints points (default 50,000, about a
 * second of processor time), is not animated (a mesh that changed at two or more of the
 * last four renders is drawn in object space without computing) and has curvature that
 * sets a direction (not a sphere or a plane). Otherwise, or when the computation fails, the strokes
 * are placed in object space (triplanar), with one warning per mesh and reason: they stay on the
 * surface, with an even density, and need no preprocessing. GetUsedCoordinateMode tells what the
 * last draw used. Object space, asked for or as the fallback, is projected once per mesh for
 * a mesh of polygons that holds still (GetUsedProjectedCoordinates), per pixel otherwise or
 * with AutomaticCoordinates off. Hardware selection draws the input itself (its point ids).
 *
 * @code
 * vtkNew<vtkHatchingPolyDataMapper> mapper;
 * mapper->SetInputConnection(source->GetOutputPort());
 * mapper->GetStyle()->SetModeToHalftone();
 * actor->SetMapper(mapper);
 * @endcode
 *
 * To hatch every vtkPolyDataMapper an existing application creates, register
 * vtkHatchingObjectFactory (opt-in).
 *
 * @sa vtkHatchingStyle vtkStrokeMapSource vtkHatchingObjectFactory
 */

#ifndef vtkHatchingPolyDataMapper_h
#define vtkHatchingPolyDataMapper_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkNew.h"            // for members
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkSmartPointer.h" // for members
#include "vtkWeakPointer.h"  // for the last window

#include <memory> // for the shader state
#include <string> // for members
#include <vector> // for region slots

class vtkAbstractArray;
class vtkDataArray;
class vtkDataSet;
class vtkHatchingCellAttributes;
class vtkHatchingIllustrationTextures;
class vtkHatchingPatternPlacement;
class vtkHatchingPointAttributes;
class vtkHatchingRegionTable;
class vtkHatchingStyle;
class vtkImageData;
class vtkOpenGLBufferObject;
class vtkPolyData;
class vtkRenderWindow;
class vtkTextureObject;
class vtkUnsignedCharArray;
struct vtkHatchingShaderState;

class VTKHATCHING_EXPORT vtkHatchingPolyDataMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkHatchingPolyDataMapper* New();
  vtkTypeMacro(vtkHatchingPolyDataMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The style this mapper draws with. Never null: a mapper starts with its own
   * default style, and setting null restores a default one.
   */
  void SetStyle(vtkHatchingStyle* style);
  vtkHatchingStyle* GetStyle();
  ///@}

  ///@{
  /**
   * A pattern per region: the table names a categorical cell or point array of the
   * input and the pattern of each of its values (see vtkHatchingRegionTable). Null
   * (default): the style's pattern everywhere. A missing array, or one that is not
   * integer valued (nor strings), gives an error once and the style's pattern.
   * Like the style, the table is not part of the mapper's modification time: editing
   * its entries changes uniforms only.
   */
  void SetRegionTable(vtkHatchingRegionTable* table);
  vtkHatchingRegionTable* GetRegionTable();
  ///@}

  /**
   * Number of uploads of the per-cell attribute buffer (cell tone and region slots),
   * for tests: it is rebuilt when the input, the arrays or the tone function change,
   * never for an unchanged frame.
   */
  int GetCellBufferUploadCount();

  ///@{
  /**
   * Switch hatching off to draw exactly as vtkOpenGLPolyDataMapper does (for
   * comparisons). Default on.
   */
  void SetHatching(bool on);
  vtkGetMacro(Hatching, bool);
  vtkBooleanMacro(Hatching, bool);
  ///@}

  ///@{
  /**
   * Coordinate mode that takes precedence over the style's (a
   * vtkHatchingStyle::CoordinateModeType), or -1 (default) for the style's. Lets one
   * style serve geometry that needs other coordinates: vtkHatchingLegendActor draws
   * its flat strip in screen space with the scene's style.
   */
  vtkSetClampMacro(CoordinateModeOverride, int, -1, 3);
  vtkGetMacro(CoordinateModeOverride, int);
  ///@}

  ///@{
  /**
   * The colours of the mesh drawn: the input, or the one with automatic coordinates,
   * which has more points (vtkMapper maps the pipeline input's scalars).
   */
  using vtkOpenGLPolyDataMapper::MapScalars;
  vtkUnsignedCharArray* MapScalars(double alpha) override;
  vtkUnsignedCharArray* MapScalars(double alpha, int& cellFlag) override;
  ///@}

  /**
   * Release the pattern texture together with the superclass's resources.
   */
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /**
   * Check the input (empty data, missing normals) before drawing, warning once per
   * input change, and choose the mesh this render draws (the input, or the input with
   * automatic coordinates when it has no texture coordinates; see above).
   */
  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;

  ///@{
  /**
   * Number of pattern texture uploads this mapper caused (mappers sharing a style share
   * its texture: the first to draw a changed pattern uploads it), and of shader
   * programs built (for tests and benchmarks: unchanged frames must leave both alone).
   */
  int GetPatternUploadCount();
  vtkGetMacro(ShaderBuildCount, int);
  ///@}

  /**
   * Number of uploads of the lightmap and paper images: once per
   * image change and context, never for an unchanged frame.
   */
  int GetImageUploadCount();

  /**
   * The coordinate mode the last draw used (a vtkHatchingStyle::CoordinateModeType):
   * the requested one, CurvatureAligned for a mesh without texture coordinates drawn
   * with automatic coordinates, or ObjectSpace where the coordinates asked for are
   * missing. ObjectSpace whether projected once per mesh or per pixel
   * (GetUsedProjectedCoordinates tells which).
   */
  int GetUsedCoordinateMode();

  /**
   * Whether the last draw's object-space (triplanar) placement came from coordinates
   * projected once per mesh (a mesh of polygons that holds still, with
   * vtkHatchingStyle::AutomaticCoordinates on: ObjectSpace asked for, or the fallback of
   * a mesh without texture coordinates) rather than chosen per pixel.
   * GetUsedCoordinateMode says ObjectSpace for both.
   */
  bool GetUsedProjectedCoordinates();

  ///@{
  /**
   * Computations of automatic stroke coordinates so far (for tests and benchmarks: an
   * unchanged mesh is computed once), and the processor time of the last one, seconds.
   */
  int GetAutomaticCoordinatesComputeCount();
  double GetAutomaticCoordinatesSeconds();
  ///@}

protected:
  vtkHatchingPolyDataMapper();
  ~vtkHatchingPolyDataMapper() override;

  void ComputeBounds() override;
  /// Draws the mesh with automatic coordinates in place of the input (see above): from
  /// here on, before the camera's shift and scale upload the points.
  void UpdateCameraShiftScale(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceStart(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  /// Leaves vtkShadowMapPass out of unlit draws (it needs the lighting code).
  void ReplaceShaderRenderPass(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
    vtkActor* act, bool prePass) override;
  void ReplaceShaderLight(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderTCoord(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  /// Compiles the hatching program before the superclass does; on failure, an error
  /// and the stock program (see FailedShaderKeyTime).
  void BuildShaders(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;

  /// Warn about empty data or missing normals, once per input.
  void CheckInput();

  /// Makes CurrentInput the mesh this render draws: the input, or the input with
  /// automatic stroke coordinates (chosen once per render by the pattern placement).
  void UseDrawnInput(vtkRenderer* ren);

  /// True when the primitive being built is a surface that gets hatched.
  bool IsHatchedPrimitive(vtkActor* act) const;

  /// The point array that sets the tone, or null (with a warning once) when unusable.
  vtkDataArray* GetToneArray();

  /// Shader-affecting choices, packed; a change rebuilds the shaders.
  int ComputeShaderKey(vtkRenderer* ren);

  /// The coordinates whose frame gives the octave level per vertex
  /// (vtkHatchingPointAttributes::FrameSource), NoFrame where it is taken per pixel.
  int GetOctaveLevelFrame();

  bool PaperOnSurfaceBuilt = false; // the shader places the paper by the coordinates
  // the pattern, lightmap and paper textures of the draw
  vtkNew<vtkHatchingIllustrationTextures> Textures;

  vtkSmartPointer<vtkHatchingStyle> Style;
  bool Hatching = true;

  int ShaderBuildCount = 0;

  int ShaderKey = -1;
  vtkTimeStamp ShaderKeyTime;
  // the shader key time whose hatching program failed to compile (0: none): drawn
  // without hatching until the key changes
  bool ColorsCompiled = false; // the ink and paper colours' mix is in the shader
  vtkMTimeType FailedShaderKeyTime = 0;
  bool HatchedShaderBuilt = false;                     // the program being built hatches
  std::unique_ptr<vtkHatchingShaderState> ShaderState; // what it is built for
  /// The composer's state for the primitive being built, from the style, the input and
  /// VTK's state (light complexity, vertex buffer components, edges).
  void ComputeShaderState(vtkRenderer* ren, vtkActor* act);
  bool ShaderFailed() const;
  // the tone curve's code is in the shader from the first frame with a gamma or a curve
  // on, and stays (see ComputeShaderKey)
  bool ToneCurveCompiled = false;
  // the line screen's fade to its flat tone under scale coherence, from the first frame
  // whose tile is under four pixels (or with a lightmap), and it stays
  bool LineFadeCompiled = false;
  bool HaveNormals = false;
  int Tone = 0;               // vtkHatchingStyle::ToneSourceType in use
  bool LightOnlyTone = false; // the lights on a white material set the tone (LightTone)

  // input checks, once per input change
  vtkMTimeType CheckedInputTime = 0;

  int CoordinateModeOverride = -1;

  /// The coordinate mode asked for: the override, else the style's.
  int GetRequestedCoordinateMode();

  // the mesh drawn (the input, or with automatic stroke coordinates), the coordinates
  // the pattern is placed by and its octave path
  vtkNew<vtkHatchingPatternPlacement> Placement;
  const vtkDataSet* ColoredInput = nullptr; // the input whose scalars were mapped (compared)

  // the per-point buffers (texture coordinates and their metric, curvature, tone,
  // lightmap)
  vtkNew<vtkHatchingPointAttributes> Points;
  // per-cell attributes and regions
  vtkSmartPointer<vtkHatchingRegionTable> RegionTable;
  vtkNew<vtkHatchingCellAttributes> Cells; // the per-cell buffer and the region slots

  // the window the last draw went to: the mapper's own GPU objects belong to its context
  vtkWeakPointer<vtkRenderWindow> LastWindow;

private:
  /// Releases the GPU objects this mapper owns (not the style's) in `window`'s context.
  void ReleaseContextResources(vtkWindow* window);

  vtkHatchingPolyDataMapper(const vtkHatchingPolyDataMapper&) = delete;
  void operator=(const vtkHatchingPolyDataMapper&) = delete;
};

#endif
