// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingLegendActor
 * @brief   A scalar-bar-like strip, hatched with a scene's style, to decode tone from data.
 *
 * Why: with tone from data (vtkHatchingStyle::ToneFromData or ToneFromDataAndLight)
 * ink density stands for a quantity, and a reader needs a key to read it back. A
 * vtkScalarBarActor shows colours, not ink: this legend draws a strip with the same
 * vtkHatchingStyle the surfaces use (same pattern, threshold, scale, ink and paper,
 * and the same tone function), through a vtkHatchingPolyDataMapper, so the strip's
 * ink at each value is the ink a surface gets for that value. Tick marks and labels
 * give the values; a title names the quantity.
 *
 * The strip is unlit (with ToneFromDataAndLight it shows the data's tone, the light's
 * share being 1) and its pattern is fixed to the screen, since a flat strip has no
 * surface to follow; the density of the strokes is the style's screen-space one.
 *
 * Placement: Position and Size in normalized viewport coordinates (lower-left corner,
 * width and height of the strip); labels go to the right of the strip, the title
 * above it. Values run from Range[0] at the bottom to Range[1] at the top. With a
 * Range of equal ends (the default) the style's tone function's range is used; a style
 * without a tone function maps its array's range, which the legend cannot know, so
 * set Range to the data's range then (a warning says so).
 *
 * The strip is drawn in front of the scene (near the camera's near plane) in the
 * opaque pass, the labels in the overlay pass. Moving the camera only changes a
 * matrix: no buffer or shader is rebuilt.
 *
 * @code
 * vtkNew<vtkHatchingLegendActor> legend;
 * legend->SetStyle(mapper->GetStyle());
 * legend->SetTitle("Temperature");
 * renderer->AddViewProp(legend);
 * @endcode
 *
 * @sa vtkHatchingStyle vtkHatchingPolyDataMapper vtkScalarBarActor
 */

#ifndef vtkHatchingLegendActor_h
#define vtkHatchingLegendActor_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkProp.h"
#include "vtkSmartPointer.h" // for members

#include <string> // for members
#include <vector> // for members

class vtkActor;
class vtkHatchingPolyDataMapper;
class vtkHatchingStyle;
class vtkMatrix4x4;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkTextActor;
class vtkTextProperty;
class vtkViewport;
class vtkWindow;

class VTKHATCHING_EXPORT vtkHatchingLegendActor : public vtkProp
{
public:
  static vtkHatchingLegendActor* New();
  vtkTypeMacro(vtkHatchingLegendActor, vtkProp);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The style to draw with: the scene's, shared (not copied). Never null: setting null
   * restores a default style.
   */
  void SetStyle(vtkHatchingStyle* style);
  vtkHatchingStyle* GetStyle();
  ///@}

  ///@{
  /**
   * Lower-left corner and size of the strip, in normalized viewport coordinates.
   * Defaults (0.82, 0.15) and (0.05, 0.7).
   */
  vtkSetVector2Macro(Position, double);
  vtkGetVector2Macro(Position, double);
  vtkSetVector2Macro(Size, double);
  vtkGetVector2Macro(Size, double);
  ///@}

  ///@{
  /**
   * Data values at the bottom and the top of the strip. Default (0, 0): the tone
   * function's range.
   */
  vtkSetVector2Macro(Range, double);
  vtkGetVector2Macro(Range, double);
  ///@}

  ///@{
  /**
   * Number of labelled ticks, ends included (0 for none, at most 50). Default 5.
   */
  vtkSetClampMacro(NumberOfLabels, int, 0, 50);
  vtkGetMacro(NumberOfLabels, int);
  ///@}

  ///@{
  /**
   * printf format of the labels (one double). Default "%g". A format that is not
   * one conversion of a double (%e, %f, %g, with flags) is refused with a warning.
   */
  void SetLabelFormat(const char* format);
  const char* GetLabelFormat() const { return this->LabelFormat.c_str(); }
  ///@}

  ///@{
  /**
   * Title above the strip. Default none.
   */
  void SetTitle(const char* title);
  const char* GetTitle() const { return this->Title.c_str(); }
  ///@}

  /**
   * Text properties of the labels and of the title (font, size, colour); their colour
   * defaults to the style's ink colour when the legend is first drawn.
   */
  vtkTextProperty* GetLabelTextProperty();
  vtkTextProperty* GetTitleTextProperty();

  /**
   * The range the strip shows (Range, or the tone function's range).
   */
  void GetEffectiveRange(double range[2]);

  ///@{
  /**
   * vtkProp rendering: the strip and its frame in the opaque pass, labels in the
   * overlay pass.
   */
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderOverlay(vtkViewport* viewport) override;
  vtkTypeBool HasTranslucentPolygonalGeometry() override { return 0; }
  void ReleaseGraphicsResources(vtkWindow* window) override;
  ///@}

protected:
  vtkHatchingLegendActor();
  ~vtkHatchingLegendActor() override;

  /// Rebuild the strip, frame and labels if needed; place them for this viewport.
  bool Update(vtkRenderer* renderer);
  void BuildGeometry(const double range[2]);

  double Position[2] = { 0.82, 0.15 };
  double Size[2] = { 0.05, 0.7 };
  double Range[2] = { 0.0, 0.0 };
  int NumberOfLabels = 5;
  std::string LabelFormat = "%g";
  std::string Title;

  vtkSmartPointer<vtkHatchingStyle> Style;
  vtkSmartPointer<vtkHatchingPolyDataMapper> StripMapper;
  vtkSmartPointer<vtkActor> Strip;
  vtkSmartPointer<vtkPolyData> StripData;
  vtkSmartPointer<vtkPolyDataMapper> FrameMapper;
  vtkSmartPointer<vtkActor> Frame;
  vtkSmartPointer<vtkPolyData> FrameData;
  vtkSmartPointer<vtkMatrix4x4> Placement;
  std::vector<vtkSmartPointer<vtkTextActor>> Labels;
  vtkSmartPointer<vtkTextActor> TitleActor;
  vtkSmartPointer<vtkTextProperty> LabelProperty;
  vtkSmartPointer<vtkTextProperty> TitleProperty;
  bool ColoursSet = false;

  // what the geometry was built for
  vtkMTimeType BuiltTime = 0;
  double BuiltRange[2] = { 0.0, 0.0 };
  std::string BuiltArrayName;
  vtkMTimeType WarnedTime = 0;
  bool Warned = false; // WarnedTime is set

private:
  vtkHatchingLegendActor(const vtkHatchingLegendActor&) = delete;
  void operator=(const vtkHatchingLegendActor&) = delete;
};

#endif
