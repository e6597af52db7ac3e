// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingOutlinePass
 * @brief   Draws silhouette and crease lines in ink over a renderer's picture.
 *
 * A pen-and-ink drawing needs contours: hatching alone leaves a lit surface in front of
 * white paper without an edge. vtkHatchingOutlinePass is an image-space render pass: it
 * renders its delegate (usually a vtkRenderStepsPass) into an offscreen colour and depth
 * buffer, finds the edges in the depth buffer and draws them in ink, `Width` pixels
 * wide, over the colour.
 *
 * Why image space, on depth: it sees what is drawn, whatever draws it, so it works for
 * every actor of the renderer at once, with hatching and stock mappers mixed, with any
 * geometry (no adjacency or feature-edge preprocessing, nothing per mesh to update when
 * data changes), and its cost depends on the pixels, not the triangles. Silhouettes
 * (against the paper or against a surface behind) and creases both show up in depth:
 * every pixel is turned back into its view-space position, and the tangents to its
 * neighbours on either side tell a smooth surface (nearly parallel), a depth jump (one
 * much longer: a silhouette, marked on the nearer side only) and a crease (a turn
 * sharper than `CreaseAngle`). A normal buffer would find creases more reliably on
 * distant, nearly coplanar faces, but needs every mapper's shaders to write normals; a
 * geometric approach (feature edges as lines) gives vector-quality lines but misses
 * silhouettes of smooth surfaces unless recomputed for every view. The width is exact:
 * a straight edge gets `Width` pixels of ink summed across it (antialiased falloff of
 * one pixel).
 *
 * In print export (vtkRenderLargeImage, vtkWindowToImageFilter::SetScale) the window
 * renders tiles at a tile scale; with ScaleWidthWithMagnification on (default) the
 * width is multiplied by it, so the exported picture looks like the screen; off, the
 * width stays in output pixels.
 *
 * @code
 * vtkNew<vtkRenderStepsPass> steps;
 * vtkNew<vtkHatchingOutlinePass> outline;
 * outline->SetDelegatePass(steps);
 * outline->SetWidth(2.0);
 * renderer->SetPass(outline);
 * @endcode
 * or simply `vtkHatchingOutlinePass::Install(renderer)`.
 *
 * Limits: lines are found where depth changes; two surfaces touching at the same depth
 * with a different tone show no line. Translucent geometry is outlined where it writes
 * depth. Near tile borders of a tiled export, edges closer than the width to the border
 * are drawn by the neighbouring tile only.
 *
 * @sa vtkHatchingPolyDataMapper vtkSSAOPass vtkSobelGradientMagnitudePass
 */

#ifndef vtkHatchingOutlinePass_h
#define vtkHatchingOutlinePass_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkImageProcessingPass.h"

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkTextureObject;

class VTKHATCHING_EXPORT vtkHatchingOutlinePass : public vtkImageProcessingPass
{
public:
  static vtkHatchingOutlinePass* New();
  vtkTypeMacro(vtkHatchingOutlinePass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Outline a renderer in one call: sets a vtkHatchingOutlinePass, delegating to a new
   * vtkRenderStepsPass, as the renderer's pass, and returns it (owned by the renderer).
   * A pass the renderer already has becomes the delegate instead.
   */
  static vtkHatchingOutlinePass* Install(vtkRenderer* renderer);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  ///@{
  /**
   * Line width in pixels (of the window; see ScaleWidthWithMagnification). Default 2,
   * clamped to [0.5, 32].
   */
  vtkSetClampMacro(Width, double, 0.5, 32.0);
  vtkGetMacro(Width, double);
  ///@}

  ///@{
  /**
   * Line colour, RGB in [0,1]. Default black (the hatching's default ink).
   */
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  ///@}

  ///@{
  /**
   * Draw creases (turns of the surface sharper than CreaseAngle) as well as
   * silhouettes. Default on.
   */
  vtkSetMacro(Creases, bool);
  vtkGetMacro(Creases, bool);
  vtkBooleanMacro(Creases, bool);
  ///@}

  ///@{
  /**
   * Smallest turn of the surface, in degrees, drawn as a crease. Default 40, clamped
   * to [5, 175].
   */
  vtkSetClampMacro(CreaseAngle, double, 5.0, 175.0);
  vtkGetMacro(CreaseAngle, double);
  ///@}

  ///@{
  /**
   * Multiply the width by the window's tile scale while a magnified picture is
   * rendered in tiles (vtkRenderLargeImage, vtkWindowToImageFilter::SetScale), so the
   * export looks like the screen. Off: the width stays in output pixels. Default on.
   */
  vtkSetMacro(ScaleWidthWithMagnification, bool);
  vtkGetMacro(ScaleWidthWithMagnification, bool);
  vtkBooleanMacro(ScaleWidthWithMagnification, bool);
  ///@}

  /**
   * The width in output pixels the next frame draws with (Width times the tile scale
   * when ScaleWidthWithMagnification is on).
   */
  double GetEffectiveWidth(vtkRenderer* renderer) const;

protected:
  vtkHatchingOutlinePass();
  ~vtkHatchingOutlinePass() override;

  void InitializeGraphicsResources(vtkOpenGLRenderWindow* renWin, int w, int h);
  void RenderDelegate(const vtkRenderState* s, int w, int h);
  bool RenderEdges(vtkOpenGLRenderWindow* renWin, vtkRenderer* renderer, int w, int h);
  bool RenderComposite(vtkOpenGLRenderWindow* renWin, double width, int w, int h);

  double Width = 2.0;
  double Color[3] = { 0.0, 0.0, 0.0 };
  bool Creases = true;
  double CreaseAngle = 40.0;
  bool ScaleWidthWithMagnification = true;

  vtkOpenGLFramebufferObject* FrameBufferObject = nullptr;
  vtkTextureObject* ColorTexture = nullptr;
  vtkTextureObject* DepthTexture = nullptr;
  vtkTextureObject* EdgeTexture = nullptr;
  vtkOpenGLQuadHelper* EdgeQuad = nullptr;
  vtkOpenGLQuadHelper* CompositeQuad = nullptr;
  int CompositeRadius = -1; // the composite shader's sampling radius (pixels)

private:
  vtkHatchingOutlinePass(const vtkHatchingOutlinePass&) = delete;
  void operator=(const vtkHatchingOutlinePass&) = delete;
};

#endif
