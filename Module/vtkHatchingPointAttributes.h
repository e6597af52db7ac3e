// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingPointAttributes
 * @brief   The per-point data the hatching shader reads, as vertex buffers.
 *
 * VTK's mapper passes texture coordinates only to textured actors, so the hatching
 * shader takes its per-point inputs under its own attribute names, added to the
 * mapper's vertex buffer group before the superclass builds it: a copy of the texture
 * coordinates (hatchTCoordMC), their metric for per-axis octaves (hatchMetricMC,
 * computed here, so the fragment shader needs no derivatives of it), the frame of the
 * coordinates the pattern is placed by (hatchFrameSMC, hatchFrameTMC: dP/ds and dP/dt,
 * from which the vertex shader takes the octave level), the
 * curvature-aligned stroke coordinates (hatchStrokeUVMC), the tone array through the
 * style's tone function (hatchToneMC) and the lightmap's point array
 * (hatchLightmapMC), and the curvature coordinates' seam distances (hatchSeamMC). The
 * names are at most 15 characters: VTK 9.1 copies each attribute's name into a
 * std::string when it binds the vertex array (vtkOpenGLVertexBufferObjectGroup::
 * AddAllAttributesToVAO) every frame, and libstdc++ allocates for longer ones. It finds the tone
 * and curvature arrays in the input (a warning once per change when they cannot be used) and says
 * when the buffers hold other arrays than a draw needs, so they are rebuilt only then.
 *
 * Errors and warnings are reported by the owner (the mapper), whose observers see
 * them. Private to the module: not installed, not wrapped.
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingCellAttributes
 */

#ifndef vtkHatchingPointAttributes_h
#define vtkHatchingPointAttributes_h

#include "vtkObject.h"

#include <string> // for members

class vtkDataArray;
class vtkHatchingStyle;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexBufferObjectGroup;
class vtkPolyData;

class vtkHatchingPointAttributes : public vtkObject
{
public:
  static vtkHatchingPointAttributes* New();
  vtkTypeMacro(vtkHatchingPointAttributes, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The object whose errors and warnings these are (not referenced).
  void SetOwner(vtkObject* owner) { this->Owner = owner; }

  /**
   * The numeric point array (else cell array) of `input` that sets the tone, or null:
   * with the tone from the light, or with a warning once per change when the array is
   * missing or not numeric.
   */
  vtkDataArray* GetToneArray(vtkPolyData* input, vtkHatchingStyle* style);

  /**
   * The style's 2-component numeric point array of curvature-aligned stroke
   * coordinates, or null (with a warning once per input or name change when `warn`).
   */
  vtkDataArray* GetCurvatureCoordinates(vtkPolyData* input, vtkHatchingStyle* style, bool warn);

  /// Which coordinates the frame attribute (hatchFrameSMC, hatchFrameTMC) is made of.
  enum FrameSource
  {
    NoFrame = 0,
    TCoordFrame = 1,   ///< the texture coordinates
    CurvatureFrame = 2 ///< the curvature-aligned stroke coordinates
  };

  /**
   * The buffers hold other arrays than a draw with `style` needs: `octaveAxes` (the
   * texture coordinates' metric), `frame` (FrameSource), `lightmapArray` (the
   * lightmap's point array), `toneFromData` (the tone through the tone function).
   */
  bool NeedsRebuild(vtkHatchingStyle* style, bool octaveAxes, int frame, bool lightmapArray,
    bool toneFromData) const;

  /**
   * Put the arrays of `input` into `vbos` (through `window`'s buffer cache): the
   * texture coordinates and, with `octaveAxes`, their metric; `curvature`; the frame of
   * the coordinates `frame` names (FrameSource); `seams`, their seams' distances;
   * `pointTone` through the style's tone function; `lightmap`. Null arrays are left out.
   */
  void Build(vtkOpenGLVertexBufferObjectGroup* vbos, vtkOpenGLRenderWindow* window,
    vtkPolyData* input, vtkHatchingStyle* style, bool octaveAxes, int frame,
    vtkDataArray* curvature, vtkDataArray* seams, vtkDataArray* pointTone, vtkDataArray* lightmap);

protected:
  vtkHatchingPointAttributes();
  ~vtkHatchingPointAttributes() override;

  vtkObject* Owner = nullptr;
  std::string CurvatureArrayBuilt; // the arrays in the buffers
  std::string SeamArrayBuilt;
  std::string LightmapArrayBuilt;
  bool OctaveAxesBuilt = false;
  int FrameBuilt = NoFrame;
  vtkTimeStamp ToneBuildTime;
  vtkMTimeType WarnedToneTime = 0;
  vtkMTimeType WarnedCurvatureTime = 0;
  std::string WarnedCurvatureName;

private:
  vtkHatchingPointAttributes(const vtkHatchingPointAttributes&) = delete;
  void operator=(const vtkHatchingPointAttributes&) = delete;
};

#endif
