// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingRegionLegendSource
 * @brief   Legend swatches for a region table: one square per region, to hatch.
 *
 * A figure that marks materials by pattern needs a key. This source makes one swatch
 * (a rectangle in the xy plane) per entry of a vtkHatchingRegionTable, in the table's
 * order from the top down, each carrying the entry's value in a cell array named like
 * the table's array. Drawn with a vtkHatchingPolyDataMapper that shares the figure's
 * style and region table, every swatch shows exactly the pattern of its region: the
 * same code draws both. Place the swatches in world coordinates next to a 2D figure
 * (then give the style an explicit ObjectUnit, so the mesh and the legend share the
 * pattern scale), or in a renderer of their own. GetLabelPosition() says where each
 * label goes (for a vtkTextActor in world coordinates); vtkHatchingRegionBorders
 * with BoundaryEdges on frames the swatches.
 *
 * For a table on a string array, turn LabelsAsValues on: the swatches then carry
 * their label as a string array.
 *
 * @sa vtkHatchingRegionTable vtkHatchingRegionBorders
 */

#ifndef vtkHatchingRegionLegendSource_h
#define vtkHatchingRegionLegendSource_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // for the table

class vtkHatchingRegionTable;

class VTKHATCHING_EXPORT vtkHatchingRegionLegendSource : public vtkPolyDataAlgorithm
{
public:
  static vtkHatchingRegionLegendSource* New();
  vtkTypeMacro(vtkHatchingRegionLegendSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The table whose entries get a swatch each.
   */
  void SetRegionTable(vtkHatchingRegionTable* table);
  vtkHatchingRegionTable* GetRegionTable();
  ///@}

  ///@{
  /**
   * Top-left corner of the first swatch (default 0, 0, 0), the size of a swatch
   * (default 1 x 1) and the gap between swatches (default 0.25), in world units.
   */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  vtkSetVector2Macro(SwatchSize, double);
  vtkGetVector2Macro(SwatchSize, double);
  vtkSetClampMacro(Gap, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Gap, double);
  ///@}

  ///@{
  /**
   * Swatches carry the entries' labels (a string array) instead of their values.
   * Default off.
   */
  vtkSetMacro(LabelsAsValues, bool);
  vtkGetMacro(LabelsAsValues, bool);
  vtkBooleanMacro(LabelsAsValues, bool);
  ///@}

  /**
   * Where the label of entry `i` goes: to the right of its swatch, at mid height.
   */
  void GetLabelPosition(int i, double position[3]);

  /// Includes the table's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkHatchingRegionLegendSource();
  ~vtkHatchingRegionLegendSource() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkSmartPointer<vtkHatchingRegionTable> RegionTable;
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double SwatchSize[2] = { 1.0, 1.0 };
  double Gap = 0.25;
  bool LabelsAsValues = false;

private:
  vtkHatchingRegionLegendSource(const vtkHatchingRegionLegendSource&) = delete;
  void operator=(const vtkHatchingRegionLegendSource&) = delete;
};

#endif
