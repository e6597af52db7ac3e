// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingWindowToImageFilter
 * @brief   Saves a hatched window at a magnification, with stroke sizes stated for print.
 *
 * A vtkWindowToImageFilter that knows about hatching. Saving at a magnification
 * (SetScale) renders the picture in tiles; the hatching mapper places screen-space
 * patterns in the pixels of the whole picture, so the tiles join without seams
 * whatever this filter does. What this filter adds is the choice of what the stroke
 * sizes mean in the saved picture (StrokeUnits):
 *
 * - `Screen` (default): the picture looks like the window, magnified: at Scale 3 every
 *   stroke is 3 times as wide in pixels (as in vtkWindowToImageFilter).
 * - `OutputPixels`: one pixel of the pattern on screen is one pixel of the picture:
 *   strokes keep their width in pixels and get finer on the page as Scale grows.
 * - `Points`: one pixel of the pattern on screen is one point (1/72 inch) on paper at
 *   `DPI` dots per inch: a halftone period of 8 units at StrokeScale 1 is 8 points.
 *
 * While the picture is rendered, every renderer of the window carries the factor this
 * implies (1, 1/Scale, DPI / (72 Scale)) in its information (STROKE_FACTOR()), and
 * the hatching mappers (plain, or the blocks of a vtkHatchingCompositePolyDataMapper)
 * multiply their stroke sizes by it, and the PaperScale of a paper image on screen, so
 * its texels follow the same units; vtkHatchingOutlinePass its width. The styles are
 * not touched, and the numbers are uniforms: this rebuilds no shader and uploads no
 * texture.
 * Other props (text, line widths of stock mappers) are saved as vtkWindowToImageFilter
 * saves them. FixBoundary is on by default (tiles overlap by a few pixels), so
 * vtkHatchingOutlinePass's lines on tile borders are kept; lines wider than about 4
 * output pixels may still lose part of their width where they run along a tile border.
 *
 * @code
 * vtkNew<vtkHatchingWindowToImageFilter> print;   // A5 at 300 dpi from a 583 x 827 window
 * print->SetInput(window);
 * print->SetScale(3);
 * print->SetStrokeUnitsToPoints();
 * print->SetDPI(300);
 * writer->SetInputConnection(print->GetOutputPort());
 * @endcode
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingOutlinePass vtkRenderLargeImage
 */

#ifndef vtkHatchingWindowToImageFilter_h
#define vtkHatchingWindowToImageFilter_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkWindowToImageFilter.h"

class vtkInformationDoubleKey;
class vtkRenderer;

class VTKHATCHING_EXPORT vtkHatchingWindowToImageFilter : public vtkWindowToImageFilter
{
public:
  static vtkHatchingWindowToImageFilter* New();
  vtkTypeMacro(vtkHatchingWindowToImageFilter, vtkWindowToImageFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum StrokeUnitsType
  {
    Screen = 0,
    OutputPixels = 1,
    Points = 2
  };

  ///@{
  /**
   * What stroke sizes mean in the saved picture (see the class description). Default
   * Screen.
   */
  vtkSetClampMacro(StrokeUnits, int, Screen, Points);
  vtkGetMacro(StrokeUnits, int);
  void SetStrokeUnitsToScreen() { this->SetStrokeUnits(Screen); }
  void SetStrokeUnitsToOutputPixels() { this->SetStrokeUnits(OutputPixels); }
  void SetStrokeUnitsToPoints() { this->SetStrokeUnits(Points); }
  ///@}

  ///@{
  /**
   * Resolution of the print in dots per inch, for StrokeUnits Points. Default 300,
   * clamped to [10, 10000].
   */
  vtkSetClampMacro(DPI, double, 10.0, 10000.0);
  vtkGetMacro(DPI, double);
  ///@}

  /**
   * The factor stroke sizes are multiplied by while the picture is rendered.
   */
  double GetStrokeFactor();

  /**
   * Key of a renderer's information: the factor its hatching draws stroke sizes (and
   * outline widths) with, set by this filter while it renders. Absent: 1.
   */
  static vtkInformationDoubleKey* STROKE_FACTOR();

  /// The factor of `renderer` (its STROKE_FACTOR(), 1 without).
  static double GetStrokeFactor(vtkRenderer* renderer);

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out) override;

protected:
  vtkHatchingWindowToImageFilter();
  ~vtkHatchingWindowToImageFilter() override;

  int StrokeUnits = Screen;
  double DPI = 300.0;

private:
  vtkHatchingWindowToImageFilter(const vtkHatchingWindowToImageFilter&) = delete;
  void operator=(const vtkHatchingWindowToImageFilter&) = delete;
};

#endif
