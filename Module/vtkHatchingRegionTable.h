// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingRegionTable
 * @brief   Which hatch pattern each region of a categorical array is drawn with.
 *
 * Simulation and geology figures mark materials by pattern rather than colour, so that
 * a black-and-white print still tells them apart. A region table names a categorical
 * array of the mapper's input (integer ids in a cell or point array, or strings) and
 * maps each of its values to a pattern: parallel lines at an angle and spacing,
 * cross-hatching, dots, stipple, the style's stroke map, blank paper or solid ink,
 * with an intensity factor (how light the region is under full light).
 *
 * Set it on vtkHatchingPolyDataMapper (SetRegionTable). The mapper gives every cell its
 * region through a per-cell buffer texture read with gl_PrimitiveID, the way VTK's
 * own mapper draws cell scalars, so each cell is drawn with exactly one pattern:
 * borders between regions are cut along the cell edges, with no blending of ids. A
 * point array is turned into a cell one first (a cell takes the value most of its
 * points have; ties go to the smallest value). The pattern itself is placed with the
 * style's coordinates (object space or screen space keep it continuous across the
 * cells of one region), and the light still sets the stroke width inside each region.
 *
 * Values nobody listed get an automatic pattern (AutomaticDefaults, on by default),
 * chosen from a fixed cycle of eight distinct patterns by the value itself, so that
 * the same id always gets the same look; with AutomaticDefaults off they get the one
 * DefaultRegion pattern. For a string array, a value matches the entry whose Label is
 * that string.
 *
 * Changing an entry's parameters between frames only changes uniforms; changing the
 * array name rebuilds the per-cell buffer once.
 *
 * @code
 * vtkNew<vtkHatchingRegionTable> regions;
 * regions->SetArrayName("material");
 * regions->SetRegion(1, vtkHatchingRegionTable::Lines, 45.0, 1.0, 0.6, "sand");
 * regions->SetRegion(2, vtkHatchingRegionTable::CrossHatch, 0.0, 1.0, 0.4, "clay");
 * regions->SetRegion(3, vtkHatchingRegionTable::Blank, 0.0, 1.0, 1.0, "water");
 * mapper->SetRegionTable(regions);
 * @endcode
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingRegionBorders vtkHatchingRegionLegendSource
 */

#ifndef vtkHatchingRegionTable_h
#define vtkHatchingRegionTable_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for labels
#include <vector> // for entries

class vtkAbstractArray;
class vtkPolyData;

class VTKHATCHING_EXPORT vtkHatchingRegionTable : public vtkObject
{
public:
  static vtkHatchingRegionTable* New();
  vtkTypeMacro(vtkHatchingRegionTable, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum PatternType
  {
    /// paper: nothing is drawn
    Blank = 0,
    /// parallel lines (the line screen) at Angle
    Lines = 1,
    /// lines at Angle, a second direction at right angles from mid tones on
    CrossHatch = 2,
    /// round dots on a square grid at Angle
    Dots = 3,
    /// irregular dots (jittered grid), growing as the tone darkens
    Stipple = 4,
    /// the style's own pattern (its stroke map, or its screen in Halftone mode)
    StrokeMap = 5,
    /// solid ink
    Solid = 6
  };

  /// Most distinct values one input may have; further values get the default pattern.
  static constexpr int MaximumNumberOfRegions = 32;

  ///@{
  /**
   * The categorical array of the input (cell array first, then point array).
   */
  void SetArrayName(const char* name);
  const char* GetArrayName() const { return this->ArrayName.c_str(); }
  ///@}

  /**
   * Add or replace the entry for `value`: its pattern (PatternType), angle in degrees
   * (added to the style's), spacing (multiplies the style's StrokeScale, > 0),
   * intensity factor in [0,1] (multiplies the light's intensity: 1 draws the lit tone,
   * lower is darker) and the label the legend shows. Bad numbers are clamped with a
   * warning. Entries keep the order they were first added in (the legend's order).
   */
  void SetRegion(double value, int pattern, double angle = 0.0, double spacing = 1.0,
    double intensity = 0.5, const char* label = nullptr);

  /// Remove the entry for `value`, if any.
  void RemoveRegion(double value);
  void RemoveAllRegions();

  ///@{
  /**
   * The entries, in the order they were added.
   */
  int GetNumberOfRegions() const { return static_cast<int>(this->Entries.size()); }
  double GetRegionValue(int i) const;
  int GetRegionPattern(int i) const;
  double GetRegionAngle(int i) const;
  double GetRegionSpacing(int i) const;
  double GetRegionIntensity(int i) const;
  const char* GetRegionLabel(int i) const;
  /// Index of the entry for `value` (or whose label is `label`), -1 if none.
  int FindRegion(double value) const;
  int FindRegionByLabel(const char* label) const;
  ///@}

  ///@{
  /**
   * Values nobody listed: an automatic pattern chosen by the value from a cycle of
   * eight (on, default), or the DefaultRegion pattern (off).
   */
  vtkSetMacro(AutomaticDefaults, bool);
  vtkGetMacro(AutomaticDefaults, bool);
  vtkBooleanMacro(AutomaticDefaults, bool);
  ///@}

  /**
   * The pattern of unlisted values when AutomaticDefaults is off. Default: lines at
   * 0 degrees, spacing 1, intensity 0.5.
   */
  void SetDefaultRegion(int pattern, double angle, double spacing, double intensity);
  void GetDefaultRegion(int& pattern, double& angle, double& spacing, double& intensity) const
  {
    this->Fill(this->Default, pattern, angle, spacing, intensity);
  }

  /**
   * The pattern a value is drawn with: its entry, or the default. Returns true when the
   * value has an entry.
   */
  bool LookUp(double value, int& pattern, double& angle, double& spacing, double& intensity) const;

  /// The same for a string value (matched against the labels); unlisted strings get the
  /// automatic pattern of their index in `order` (their rank among the input's strings).
  bool LookUpLabel(const std::string& label, int order, int& pattern, double& angle,
    double& spacing, double& intensity) const;

  /// The automatic pattern for a value (the cycle of eight, by value modulo 8).
  static void GetAutomaticRegion(
    double value, int& pattern, double& angle, double& spacing, double& intensity);

  /**
   * The region of every cell of `input` from a categorical `array` (a cell array, or a
   * point array when `isCellArray` is false: a cell takes the value most of its points
   * have, ties the smallest). Numeric arrays give their values; string arrays the rank
   * of the string among the sorted distinct strings, returned in `names`. Used by the
   * mapper and by vtkHatchingRegionBorders, so both agree on every cell.
   */
  static void ComputeCellRegions(vtkPolyData* input, vtkAbstractArray* array, bool isCellArray,
    std::vector<double>& cellRegions, std::vector<std::string>& names);

protected:
  vtkHatchingRegionTable();
  ~vtkHatchingRegionTable() override;

  struct Entry
  {
    double Value = 0.0;
    int Pattern = Lines;
    double Angle = 0.0;
    double Spacing = 1.0;
    double Intensity = 0.5;
    std::string Label;
  };
  bool CheckEntry(Entry& entry);
  void Fill(const Entry& e, int& pattern, double& angle, double& spacing, double& intensity) const;

  std::string ArrayName;
  std::vector<Entry> Entries;
  bool AutomaticDefaults = true;
  Entry Default;

private:
  vtkHatchingRegionTable(const vtkHatchingRegionTable&) = delete;
  void operator=(const vtkHatchingRegionTable&) = delete;
};

#endif
