// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingRegionBorders
 * @brief   The edges between cells of different regions, as lines to draw in ink.
 *
 * A figure that marks materials by pattern reads better with a thin ink line along
 * every material border. vtkHatchingRegionBorders takes a surface mesh and the name of
 * its categorical region array (cell or point array, numbers or strings, the same
 * array a vtkHatchingRegionTable names) and outputs the mesh edges shared by polygons
 * of different regions as two-point lines on the input's points. Cells get their
 * region exactly as vtkHatchingPolyDataMapper gives it to them
 * (vtkHatchingRegionTable::ComputeCellRegions), so the lines lie on the pattern
 * borders. BoundaryEdges adds the outline of the mesh (edges used by one polygon only),
 * which frames a cross-section or a legend swatch.
 *
 * Draw the output with a plain vtkPolyDataMapper in the ink colour, with lighting off
 * and a line width of 1.5-3 pixels; a relative coincident-topology line offset keeps the
 * lines in front of the surface.
 *
 * @code
 * vtkNew<vtkHatchingRegionBorders> borders;
 * borders->SetInputConnection(mesh->GetOutputPort());
 * borders->SetArrayName("material");
 * @endcode
 *
 * @sa vtkHatchingRegionTable vtkHatchingPolyDataMapper
 */

#ifndef vtkHatchingRegionBorders_h
#define vtkHatchingRegionBorders_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for ArrayName

class VTKHATCHING_EXPORT vtkHatchingRegionBorders : public vtkPolyDataAlgorithm
{
public:
  static vtkHatchingRegionBorders* New();
  vtkTypeMacro(vtkHatchingRegionBorders, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The region array of the input (cell array first, then point array).
   */
  void SetArrayName(const char* name);
  const char* GetArrayName() const { return this->ArrayName.c_str(); }
  ///@}

  ///@{
  /**
   * Also output the mesh's boundary edges (used by one polygon only). Default off.
   */
  vtkSetMacro(BoundaryEdges, bool);
  vtkGetMacro(BoundaryEdges, bool);
  vtkBooleanMacro(BoundaryEdges, bool);
  ///@}

protected:
  vtkHatchingRegionBorders();
  ~vtkHatchingRegionBorders() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ArrayName;
  bool BoundaryEdges = false;

private:
  vtkHatchingRegionBorders(const vtkHatchingRegionBorders&) = delete;
  void operator=(const vtkHatchingRegionBorders&) = delete;
};

#endif
