// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingVectorExporter
 * @brief   Writes a hatched render window as SVG or PDF, every stroke a filled vector path.
 *
 * Journals want pen-and-ink drawings as vectors, and VTK's vector exporters
 * (vtkGL2PSExporter, vtkSVGExporter, vtkPDFExporter) write what a shader draws as a
 * raster. This exporter writes the strokes the window shows as vector paths, from the
 * same view, for every mode of the hatching (halftone line and dot screens, stroke map,
 * tonal art map, regions) and every coordinate mode.
 *
 * How: the hatching's fragment shader already computes, per pixel, the ink coverage of
 * its analytic pattern (the threshold of the pattern against the tone, antialiased over
 * the pixel's footprint). The exporter renders the window offscreen once more with the
 * hatching mappers writing only that coverage (a shader switch, vtkHatchingShaderComposer's
 * Coverage, set through the renderers' information, COVERAGE()), at the window's size
 * times Magnification. The coverage is a smooth field; occlusion is already right (the
 * depth test ran). The outlines hold each pixel's coverage: on subpixels of every pixel
 * the coverage interpolated between pixel centres says where the pixel's ink lies and a
 * level per pixel how much of it is ink (the 1/2 level line of the coverage alone makes
 * strokes about a pixel wide thinner and broken). The level lines (vtkFlyingEdges2D,
 * padded so that every line closes) are walked into loops, simplified (Douglas-Peucker)
 * and written on a grid of 1/8 pixel within SimplificationTolerance pixels, as filled
 * paths with the even-odd rule, which turns nested level lines into strokes with holes. Outlines of
 * vtkHatchingOutlinePass are drawn into the same field (their colour is switched to full coverage
 * for the render), so they become paths too. The colour of each path is read from an ordinary
 * render of the window at its ink pixels, so uniform ink, ink from colour and outline
 * colours are kept (paths are grouped by colour, quantized to 1/32).
 *
 * Why this design and not strokes traced from the pattern's definition on the CPU: the
 * GPU evaluates exactly the field the screen shows (whatever the mode, the coordinates,
 * the tone curve, the lightmap, the paper grain) with its occlusion, and nothing of the
 * shader maths is written twice; the cost is two renders and a contouring of
 * (width x Magnification) x (height x Magnification) pixels.
 *
 * Everything else is kept as it is seen: each renderer's background is a rectangle of
 * its colour (a gradient or textured background is embedded as a raster); the paper
 * between the strokes of a hatched surface, where the style's paper colour differs
 * from the background, is a filled path of that colour; props that are not hatched
 * (plain actors, whose pixels the coverage render marks) are embedded as one raster
 * image below the strokes, and 2D props (text, legends, scalar bars) as one raster
 * above them, both from the ordinary render at Magnification.
 *
 * Units: SVG in pixels of the window (one user unit per pixel); PDF pages of
 * width x height pixels at DPI dots per inch (72 by default: one pixel is one point).
 * Strokes have the width they have on screen.
 *
 * Bounded output: a view with more than MaximumNumberOfPaths level lines or
 * MaximumNumberOfPoints points (millions of tiny strokes) is written with its strokes
 * as an embedded raster instead, with a warning. The file is written to a temporary
 * file next to FileName and renamed when complete: an error (no window, no hatched
 * prop, an unwritable path, a format that cannot be told) writes nothing.
 *
 * Limits: translucent hatched surfaces are written opaque (with a warning); a stroke's colour is
 * one colour per path (ink that changes colour along one stroke takes its mean); nested level lines
 * of different colours that cross quantization steps may fill a hole; 3D props that are neither
 * hatched nor vtkActor (volumes) are written in the raster above the strokes.
 *
 * Shape: the interface of VTK's vtkExporter (SetRenderWindow, SetFileName, Write,
 * Update), but a vtkObject: vtkExporter lives in VTK::IOExport, a module that brings
 * in the PDF, GL2PS, X3D, OBJ, VRML and web exporters' dependencies and that VTK
 * builds with few modules (as this project's VTK 9.7 build) do not have. Nothing
 * that takes a vtkExporter* is lost: VTK has no API that does.
 *
 * @code
 * vtkNew<vtkHatchingVectorExporter> exporter;
 * exporter->SetRenderWindow(window);
 * exporter->SetFileName("figure.svg"); // or .pdf
 * exporter->Write();
 * @endcode
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingOutlinePass vtkHatchingWindowToImageFilter
 */

#ifndef vtkHatchingVectorExporter_h
#define vtkHatchingVectorExporter_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for the window

#include <string> // for std::string

class vtkInformationIntegerKey;
class vtkRenderWindow;
class vtkRenderer;

class VTKHATCHING_EXPORT vtkHatchingVectorExporter : public vtkObject
{
public:
  static vtkHatchingVectorExporter* New();
  vtkTypeMacro(vtkHatchingVectorExporter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FormatType
  {
    FromExtension = 0, ///< .svg or .pdf (any case) of FileName
    SVG = 1,
    PDF = 2
  };

  ///@{
  /**
   * The window to write (held by a reference).
   */
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  ///@{
  /**
   * Write the window's drawing to FileName (Update() is the same). An error writes
   * nothing; GetWritten() says whether a file was written.
   */
  void Write();
  void Update() { this->Write(); }
  ///@}

  ///@{
  /**
   * The file to write.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The file format. Default FromExtension.
   */
  vtkSetClampMacro(Format, int, FromExtension, PDF);
  vtkGetMacro(Format, int);
  void SetFormatToFromExtension() { this->SetFormat(FromExtension); }
  void SetFormatToSVG() { this->SetFormat(SVG); }
  void SetFormatToPDF() { this->SetFormat(PDF); }
  ///@}

  ///@{
  /**
   * The coverage is rendered at the window's size times this (in tiles, as
   * vtkHatchingWindowToImageFilter does, strokes as wide as on screen). 1 (default):
   * the outlines hold the coverage of each of the window's pixels (on 4 x 4 subpixels).
   * More, for print: finer detail than the window's pixels (2: 2 x 2 subpixels of the
   * magnified pixels; 4 and more: their coverage's level line), at the cost of
   * Magnification^2 more pixels to render. Clamped to [1, 8].
   */
  vtkSetClampMacro(Magnification, int, 1, 8);
  vtkGetMacro(Magnification, int);
  ///@}

  ///@{
  /**
   * Largest distance, in window pixels, a written outline may move from the level
   * line: its simplification (Douglas-Peucker) and the grid of 1/8 pixel its points are
   * written on (from 1/16). Default 0.2, clamped to [0, 4] (0: the level line's points
   * as they are).
   */
  vtkSetClampMacro(SimplificationTolerance, double, 0.0, 4.0);
  vtkGetMacro(SimplificationTolerance, double);
  ///@}

  ///@{
  /**
   * Resolution of the PDF page: its size is the window's in pixels at this many dots
   * per inch. Default 72 (a pixel is a point). Clamped to [10, 10000]. SVG is in pixels.
   */
  vtkSetClampMacro(DPI, double, 10.0, 10000.0);
  vtkGetMacro(DPI, double);
  ///@}

  ///@{
  /**
   * Caps on the vector output: with more level lines or points than these, the strokes
   * are embedded as a raster and a warning says so. Defaults 500000 and 5000000 (about
   * 100 MB of SVG).
   */
  vtkSetClampMacro(MaximumNumberOfPaths, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfPaths, vtkIdType);
  vtkSetClampMacro(MaximumNumberOfPoints, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * What the last Write() wrote: the number of closed outlines and their points, and
   * whether the strokes went in as a raster (a cap was exceeded). Written() is true
   * when a file was written.
   */
  vtkGetMacro(NumberOfPaths, vtkIdType);
  vtkGetMacro(NumberOfPoints, vtkIdType);
  vtkGetMacro(StrokesAsRaster, bool);
  vtkGetMacro(Written, bool);
  ///@}

  /**
   * Key of a renderer's information: while set (to 1), the hatching mappers of the
   * renderer write their ink coverage instead of colours (red: coverage; green: 1, a
   * hatched pixel). Set by this exporter for its coverage render.
   */
  static vtkInformationIntegerKey* COVERAGE();

  /// Whether `renderer` is in a coverage render (its COVERAGE() is set to 1).
  static bool IsCoverageRender(vtkRenderer* renderer);

protected:
  vtkHatchingVectorExporter();
  ~vtkHatchingVectorExporter() override;

  void WriteData();

  /// The format Write() uses: Format, or the extension's; 0 if neither tells.
  int ResolveFormat() const;

  vtkSmartPointer<vtkRenderWindow> RenderWindow;
  char* FileName = nullptr;
  int Format = FromExtension;
  int Magnification = 1;
  double SimplificationTolerance = 0.2;
  double DPI = 72.0;
  vtkIdType MaximumNumberOfPaths = 500000;
  vtkIdType MaximumNumberOfPoints = 5000000;

  vtkIdType NumberOfPaths = 0;
  vtkIdType NumberOfPoints = 0;
  bool StrokesAsRaster = false;
  bool Written = false;

private:
  vtkHatchingVectorExporter(const vtkHatchingVectorExporter&) = delete;
  void operator=(const vtkHatchingVectorExporter&) = delete;
};

#endif
