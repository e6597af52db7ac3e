// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingCellAttributes
 * @brief   The per-cell data the hatching shader reads: tone from a cell array, regions.
 *
 * Per-cell attributes reach the fragment shader as one RGBA32F buffer texture with a
 * texel per OpenGL primitive (the tone in red, the region slot in green), indexed by
 * gl_PrimitiveID + PrimitiveIDOffset through the mapper's cell map, as VTK's mapper
 * draws cell scalars (see vtkHatchingRegionsFS.glsl). This class decides what the
 * buffer holds from the input, the tone array and the region table (checking the
 * region array once per change, with an error and the style's pattern when it cannot
 * be used), rebuilds it only when one of them changed, binds it (and the window's
 * region screens) while the mapper draws, and gives each region slot its pattern.
 *
 * Errors and warnings are reported by the owner (the mapper), whose observers see
 * them. Private to the module: not installed, not wrapped.
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingRegionTable
 */

#ifndef vtkHatchingCellAttributes_h
#define vtkHatchingCellAttributes_h

#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <string> // for members
#include <vector> // for members

class vtkAbstractArray;
class vtkDataArray;
class vtkHatchingRegionTable;
class vtkHatchingStyle;
class vtkOpenGLBufferObject;
class vtkOpenGLCellToVTKCellMap;
class vtkOpenGLRenderWindow;
class vtkPolyData;
class vtkTextureObject;
class vtkWindow;

class vtkHatchingCellAttributes : public vtkObject
{
public:
  static vtkHatchingCellAttributes* New();
  vtkTypeMacro(vtkHatchingCellAttributes, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The object whose errors and warnings these are (not referenced).
  void SetOwner(vtkObject* owner) { this->Owner = owner; }

  /**
   * What the buffer holds for this draw: the tone of `toneArray` when it is a cell
   * array of `input` (null: none) and the regions of `table` (null: none). A change of
   * what it holds (arrays, their modification times) makes NeedsRebuild() true.
   */
  void Update(vtkPolyData* input, vtkDataArray* toneArray, vtkHatchingRegionTable* table);

  /// The tone comes from a cell array.
  bool GetCellTone() const { return this->CellTone; }
  /// A usable region array is drawn.
  bool GetRegions() const { return this->Regions; }

  /// The buffer holds something that changed since it was built.
  bool NeedsRebuild() const;

  /**
   * Build the buffer for the `input` (the tone through `style`'s tone function), one
   * texel per primitive of `cellMap` (updated here for `representation`).
   */
  void Build(vtkOpenGLRenderWindow* window, vtkPolyData* input, vtkHatchingStyle* style,
    vtkDataArray* toneArray, vtkOpenGLCellToVTKCellMap* cellMap, int representation);

  /**
   * Bind the buffer and, with regions, the window's region screens for a draw in
   * `window`. Returns true when the patterns the regions use changed (the shader
   * samples only those: it must be rebuilt).
   */
  bool Bind(vtkOpenGLRenderWindow* window);

  /// Unbind what Bind() bound.
  void Unbind();

  /// Texture units of the bound buffer and region screens; -1 when not bound.
  int GetCellDataUnit() const;
  int GetRegionScreensUnit() const;

  /// Number of region slots in use.
  int GetNumberOfSlots() const;

  /// The pattern of a region slot (its value's entry, the default past the last slot).
  void LookUpSlot(int slot, int& pattern, double& angle, double& spacing, double& intensity) const;

  /// Which patterns (bit per vtkHatchingRegionTable::PatternType) the slots use.
  int GetRegionPatterns() const { return this->RegionPatterns; }

  /// Release the buffer in `window`'s context; it is rebuilt on the next draw.
  void ReleaseGraphicsResources(vtkWindow* window);

  /// Number of uploads of the buffer (for tests).
  vtkGetMacro(UploadCount, int);

protected:
  vtkHatchingCellAttributes();
  ~vtkHatchingCellAttributes() override;

  /// The region array (cell array first, then point array), or null with an error once.
  vtkAbstractArray* GetRegionArray(vtkPolyData* input, bool* isCellArray);
  /// Region slot of every VTK cell of the input; fills SlotValues / SlotLabels.
  void ComputeRegionSlots(
    vtkPolyData* input, vtkAbstractArray* array, bool isCellArray, std::vector<float>& slots);
  int ComputeRegionPatterns() const;

  vtkObject* Owner = nullptr;
  vtkSmartPointer<vtkHatchingRegionTable> Table;
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  vtkTextureObject* RegionScreens = nullptr; // the window's, while bound
  bool CellTone = false;
  bool Regions = false;
  bool TextureBound = false;
  bool RegionScreensBound = false;
  std::string State; // what the buffer holds; a change rebuilds it
  vtkTimeStamp StateTime;
  vtkTimeStamp BuildTime;
  int UploadCount = 0;
  std::vector<double> SlotValues;      // value of each slot (numeric arrays)
  std::vector<std::string> SlotLabels; // value of each slot (string arrays)
  bool Overflow = false;               // the last slot holds the extra values
  vtkMTimeType CheckedTime = 0;        // region array validated for this time
  std::string CheckedName;
  bool ArrayUsable = false;
  int RegionPatterns = 0;

private:
  vtkHatchingCellAttributes(const vtkHatchingCellAttributes&) = delete;
  void operator=(const vtkHatchingCellAttributes&) = delete;
};

#endif
