// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingProjectedCoordinates
 * @brief   Object-space (triplanar) stroke coordinates made once per mesh: each polygon
 *          projected along the axis its normal faces most, the points on the seams
 *          between two projections duplicated.
 *
 * Why: the triplanar placement per pixel (vtkHatchingCoordinatesFS) chooses the axis,
 * projects the position and measures the octave level from the position's screen
 * derivatives at every pixel, which on llvmpipe costs about a third of plain shading.
 * A mesh that holds still can carry the same placement as 2D coordinates per point, which
 * the mapper draws as it draws curvature coordinates (the pattern transform and the
 * octave level from the vertices, vtkHatchingOctaveLevelVS), at the cost of mesh
 * coordinates. The projection then changes on the polygons' edges instead of on the line
 * where two axes face the pixel alike.
 *
 * A polygon's axis is that of the sum of its points' normals (what the per-pixel
 * placement goes by), or of its own normal without point normals. Axis x projects a
 * position to (y, z), y to (z, x) and z to (x, y), as hatchProject does. The output has
 * the input's points (same ids, each in the projection of the first polygon that uses
 * it) followed by a copy of a point for each other projection its polygons use, with
 * every point array copied; the input's polygons in their order (with the copies' ids)
 * and its cell data, so cell ids stay the input's; and the coordinates as a
 * 2-component point array (model units, named by SetOutputArrayName).
 *
 * The input must be polygons only (no vertex, line or strip cells): the filter fails
 * with an error otherwise. Private to the module: not installed, not wrapped.
 *
 * @sa vtkHatchingAutomaticCoordinates vtkHatchingPolyDataMapper
 */
#ifndef vtkHatchingProjectedCoordinates_h
#define vtkHatchingProjectedCoordinates_h

#include "vtkPolyDataAlgorithm.h"

#include <string> // for members

class vtkHatchingProjectedCoordinates : public vtkPolyDataAlgorithm
{
public:
  static vtkHatchingProjectedCoordinates* New();
  vtkTypeMacro(vtkHatchingProjectedCoordinates, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The name of the output's coordinate array (default "ProjectedStrokeCoordinates").
  void SetOutputArrayName(const std::string& name);
  const std::string& GetOutputArrayName() const { return this->OutputArrayName; }
  ///@}

  /// Points added on the seams by the last run.
  vtkGetMacro(NumberOfSeamPoints, vtkIdType);

protected:
  vtkHatchingProjectedCoordinates();
  ~vtkHatchingProjectedCoordinates() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string OutputArrayName = "ProjectedStrokeCoordinates";
  vtkIdType NumberOfSeamPoints = 0;

private:
  vtkHatchingProjectedCoordinates(const vtkHatchingProjectedCoordinates&) = delete;
  void operator=(const vtkHatchingProjectedCoordinates&) = delete;
};

#endif
