// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchedSurfaceRepresentation
 * @brief   ParaView's "Hatched Surface": the Surface representation drawn as pen and ink.
 *
 * vtkHatchedSurfaceRepresentation is ParaView's surface representation (geometry
 * extraction, delivery to the rendering ranks, LOD, colouring, compositing by IceT)
 * with the actor drawn by vtkHatchingPolyDataMapper instead of ParaView's composite
 * mapper. The representation's own composite mapper stays in place for what ParaView
 * asks of it (block attributes, selection id arrays); what it would draw is merged
 * into one vtkPolyData per rank and hatched.
 *
 * Why the representation does more than swap the mapper: in a distributed run every
 * rank hatches only its piece, and the module's data-relative defaults would be
 * computed per piece. Object-space strokes would change size at the piece borders,
 * and a tone array would be stretched over each piece's own range. So on every data
 * update this class reduces the bounds and the tone array's range over all ranks
 * (collectively, as vtkPVGeometryFilter does) and gives the style an explicit object
 * unit (the global diagonal / 512 unless HatchingObjectUnit is set) and a tone
 * function over the global range: N ranks draw the same strokes one rank draws.
 *
 * The panel properties forward to the vtkHatchingStyle (GetHatchingStyle()).
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingStyle vtkGeometryRepresentationWithFaces
 */

#ifndef vtkHatchedSurfaceRepresentation_h
#define vtkHatchedSurfaceRepresentation_h

#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkHatchingParaViewRepresentationModule.h" // for export macro
#include "vtkNew.h"                                  // for members

#include <string> // for ToneArray

class vtkCompositeDataGeometryFilter;
class vtkHatchingPolyDataMapper;
class vtkHatchingStyle;
class vtkPiecewiseFunction;

class VTKHATCHINGPARAVIEWREPRESENTATION_EXPORT vtkHatchedSurfaceRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkHatchedSurfaceRepresentation* New();
  vtkTypeMacro(vtkHatchedSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Hands the merged piece to the hatching mappers before each render.
   */
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /**
   * The style both hatching mappers (full and LOD) draw with.
   */
  vtkHatchingStyle* GetHatchingStyle();

  ///@{
  /**
   * Panel properties, forwarded to the style (see vtkHatchingStyle for each).
   */
  void SetHatchingMode(int mode);
  void SetHatchingScreen(int screen);
  void SetHatchingThreshold(int threshold);
  void SetHatchingCoordinateMode(int mode);
  void SetHatchingStrokeScale(double scale);
  void SetHatchingSharpness(double sharpness);
  void SetHatchingAngle(double degrees);
  void SetHatchingInkColor(double r, double g, double b);
  void SetHatchingPaperColor(double r, double g, double b);
  void SetHatchingToneSource(int source);
  void SetHatchingLightTone(int lightTone);
  ///@}

  ///@{
  /**
   * Object-space unit in model coordinates; 0 (default): the diagonal of the bounds of
   * the whole data set (all ranks) / 512. Negative values are refused with an error.
   */
  void SetHatchingObjectUnit(double length);
  vtkGetMacro(HatchingObjectUnit, double);
  ///@}

  ///@{
  /**
   * Reduce bounds and tone range over all ranks (default on). Off, each rank hatches
   * its piece as if it were alone, so strokes and tones break at the piece borders:
   * for comparisons (the test that shows the reduction is needed).
   */
  void SetHatchingReduceOverRanks(bool reduce);
  vtkGetMacro(HatchingReduceOverRanks, bool);
  ///@}

  /**
   * The point array that sets the tone when the tone source is data. ParaView's array
   * selection property: (idx, port, connection, field association, name).
   */
  void SetHatchingToneArray(int idx, int port, int connection, int association, const char* name);
  const char* GetHatchingToneArray() const { return this->ToneArray.c_str(); }

  ///@{
  /**
   * What the last data update reduced over all ranks (for tests): the diagonal of the
   * global bounds (0 when there is no data) and the global range of the tone array
   * (min > max when it has no values).
   */
  vtkGetMacro(GlobalDiagonal, double);
  vtkGetVector2Macro(GlobalToneRange, double);
  ///@}

  /**
   * The object unit the style uses now (HatchingObjectUnit or the global default).
   */
  double GetEffectiveObjectUnit();

protected:
  vtkHatchedSurfaceRepresentation();
  ~vtkHatchedSurfaceRepresentation() override;

  /**
   * After the superclass extracted this rank's geometry: reduce bounds and tone range
   * over all ranks. Runs on every rank, like the superclass's geometry filter.
   */
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Reduce this rank's geometry's bounds and tone range over all ranks.
  void ReduceGlobalRanges(vtkDataObject* geometry);

  /// Style settings that depend on the reduced ranges.
  void UpdateGlobalStyle();

  /// Merge `data` into one polydata for `hatching`, copying colouring from `source`;
  /// returns false when there is nothing to draw on this rank.
  bool UpdateHatchingMapper(vtkHatchingPolyDataMapper* hatching, vtkMapper* source,
    vtkCompositeDataGeometryFilter* merge, vtkDataObject* data);

  vtkNew<vtkHatchingStyle> Style;
  vtkNew<vtkHatchingPolyDataMapper> HatchingMapper;
  vtkNew<vtkHatchingPolyDataMapper> HatchingLODMapper;
  vtkNew<vtkCompositeDataGeometryFilter> Merge;
  vtkNew<vtkCompositeDataGeometryFilter> MergeLOD;
  vtkNew<vtkPiecewiseFunction> ToneFunction;

  double HatchingObjectUnit = 0.0;
  bool HatchingReduceOverRanks = true;
  std::string ToneArray;
  double GlobalDiagonal = 0.0;
  double GlobalToneRange[2] = { 1.0, 0.0 };

private:
  vtkHatchedSurfaceRepresentation(const vtkHatchedSurfaceRepresentation&) = delete;
  void operator=(const vtkHatchedSurfaceRepresentation&) = delete;
};

#endif
