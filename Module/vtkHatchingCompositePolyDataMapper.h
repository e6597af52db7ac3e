// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingCompositePolyDataMapper
 * @brief   Hatches every polydata block of a composite dataset (multiblock, partitioned).
 *
 * VTK draws composite datasets with vtkCompositePolyDataMapper2 (VTK 9.1-9.4) or
 * vtkCompositePolyDataMapper (9.5+), whose OpenGL helpers are their own
 * vtkOpenGLPolyDataMapper subclasses (vtkCompositeMapperHelper2, later
 * vtkOpenGLBatchedPolyDataMapper): neither a vtkHatchingPolyDataMapper nor the object
 * factory reaches them, and their batching differs between versions. This mapper draws
 * a composite input the same way in every VTK version: one vtkHatchingPolyDataMapper
 * per polydata leaf, all sharing one vtkHatchingStyle (GetStyle()), each given this
 * mapper's colouring settings (scalar visibility, lookup table, colour mode and array,
 * clipping planes). A plain vtkPolyData input is drawn as one block.
 *
 * Texture coordinates: each block's mapper applies the rule of
 * vtkHatchingStyle::AutomaticCoordinates to its block, so a block without texture
 * coordinates gets its own curvature-aligned stroke coordinates, computed once (a block
 * of triangles only, within the point limit, not animated), and the others object
 * space. The limit is per block: a dataset of many small blocks computes each of them
 * at its first render. Object space (asked for, or for such a block) is projected once
 * per block for a block of polygons that holds still, per pixel for the others (the
 * same rule, block by block).
 *
 * Cost: one draw per block (no batching into one buffer as VTK's composite mappers do),
 * so meshes of thousands of tiny blocks draw slower than with VTK's mappers; blocks are
 * rebuilt only when the input changes, and the shared style keeps one pattern texture.
 * Not supported yet: per-block visibility, colour and opacity
 * (vtkCompositeDataDisplayAttributes), and composite ids in hardware selection (a pick
 * returns the actor and the cell id within the block).
 *
 * @code
 * vtkNew<vtkHatchingCompositePolyDataMapper> mapper;
 * mapper->SetInputConnection(multiblockSource->GetOutputPort());
 * mapper->GetStyle()->SetModeToHalftone();
 * actor->SetMapper(mapper);
 * @endcode
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingStyle
 */

#ifndef vtkHatchingCompositePolyDataMapper_h
#define vtkHatchingCompositePolyDataMapper_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkMapper.h"
#include "vtkSmartPointer.h" // for members

#include <vector> // for members

class vtkHatchingPolyDataMapper;
class vtkHatchingStyle;

class VTKHATCHING_EXPORT vtkHatchingCompositePolyDataMapper : public vtkMapper
{
public:
  static vtkHatchingCompositePolyDataMapper* New();
  vtkTypeMacro(vtkHatchingCompositePolyDataMapper, vtkMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The style every block is drawn with. Never null: setting null restores a default.
   */
  void SetStyle(vtkHatchingStyle* style);
  vtkHatchingStyle* GetStyle();
  ///@}

  /**
   * Draw every polydata block with its hatching mapper.
   */
  void Render(vtkRenderer* ren, vtkActor* act) override;

  ///@{
  /**
   * Union of the blocks' bounds.
   */
  double* GetBounds() VTK_SIZEHINT(6) override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window) override;
  bool HasOpaqueGeometry() override;
  bool HasTranslucentPolygonalGeometry() override;

  /**
   * Number of blocks drawn (hatching mappers), after the last Render or GetBounds.
   */
  int GetNumberOfBlocks() const { return static_cast<int>(this->Blocks.size()); }

  /**
   * The hatching mapper of block i (in traversal order), or null.
   */
  vtkHatchingPolyDataMapper* GetBlockMapper(int i) const;

protected:
  vtkHatchingCompositePolyDataMapper();
  ~vtkHatchingCompositePolyDataMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  vtkExecutive* CreateDefaultExecutive() override;

  /// (Re)build the block mappers when the input changed; copy settings when this changed.
  void UpdateBlocks();

  vtkSmartPointer<vtkHatchingStyle> Style;
  std::vector<vtkSmartPointer<vtkHatchingPolyDataMapper>> Blocks;
  vtkTimeStamp BlocksTime;   // blocks built from the input
  vtkTimeStamp SettingsTime; // settings copied to the blocks

private:
  vtkHatchingCompositePolyDataMapper(const vtkHatchingCompositePolyDataMapper&) = delete;
  void operator=(const vtkHatchingCompositePolyDataMapper&) = delete;
};

#endif
