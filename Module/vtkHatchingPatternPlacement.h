// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingPatternPlacement
 * @brief   Decides how a draw places the pattern on the surface: the mesh drawn, the
 *          coordinate mode in effect, and the octave path that keeps the strokes' size.
 *
 * Why: the style asks for a coordinate mode, but what a draw can use depends on the
 * input (texture coordinates or not, a curvature array or not), on the render (hardware
 * selection draws the input itself, for its point ids) and on the automatic coordinates'
 * rule (vtkHatchingAutomaticCoordinates, owned here). The shader key, the point buffers
 * and the uniforms all follow from that one answer, as do the octave choices (whether
 * the pattern blends octaves, per axis of the mesh's coordinates, with its level taken
 * at the vertices), which depend on the coordinates in effect. This class gives the
 * answer, so that every part of the mapper asks the same place.
 *
 * The drawn mesh is chosen once per render (NewRender, then GetDrawnInput): VTK's
 * mapper sets its current input back to the pipeline input during a render, and each
 * choice is a render of the input's history for the automatic coordinates' rule.
 *
 * Warnings are reported by the owner (the mapper), whose observers see them. Private
 * to the module: not installed, not wrapped.
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingAutomaticCoordinates vtkHatchingPointAttributes
 */

#ifndef vtkHatchingPatternPlacement_h
#define vtkHatchingPatternPlacement_h

#include "vtkNew.h" // for members
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

class vtkDataArray;
class vtkHatchingAutomaticCoordinates;
class vtkHatchingPointAttributes;
class vtkHatchingStyle;
class vtkPolyData;

class vtkHatchingPatternPlacement : public vtkObject
{
public:
  static vtkHatchingPatternPlacement* New();
  vtkTypeMacro(vtkHatchingPatternPlacement, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The object whose warnings these are (not referenced).
  void SetOwner(vtkObject* owner);

  /// A new render: the next GetDrawnInput chooses the drawn mesh again.
  void NewRender() { this->DrawnChosen = false; }

  /**
   * The mesh this render draws in place of `input`, or null to draw the input. At the
   * first call of a render: the input with automatic stroke coordinates when the draw is
   * `hatched` (hatching on and not a hardware selection, whose picture is ids), the
   * `requested` coordinate mode is TextureCoordinates, and the input has surface cells
   * but no usable texture coordinates (and the automatic coordinates' rule allows it);
   * or, the draw `hatched` and `requested` ObjectSpace, the input with its triplanar
   * coordinates projected once per mesh under the same rule (a mesh of polygons that
   * holds still, AutomaticCoordinates on); later calls of the render give the same mesh.
   */
  vtkPolyData* GetDrawnInput(
    vtkPolyData* input, vtkHatchingStyle* style, int requested, bool hatched);

  /// Whether `current` is the mesh with automatic (curvature-aligned or projected)
  /// coordinates this render draws.
  bool IsDrawnInput(const vtkPolyData* current) const;

  /// Whether `input` has texture coordinates the pattern can be placed by (2 or 3
  /// components).
  static bool HasTCoords(vtkPolyData* input);

  /**
   * Decide the coordinate mode of a draw of `current` (the mesh drawn) and keep it for
   * GetCoordinates(): `requested`; CurvatureAligned for texture coordinates or object
   * space on the mesh with automatic coordinates (curvature-aligned or projected: both
   * drawn as stroke coordinates); ObjectSpace where the coordinates asked for are
   * missing (warned once, by the automatic coordinates or by `points`).
   */
  int ResolveCoordinates(vtkPolyData* current, vtkHatchingStyle* style, int requested,
    vtkHatchingPointAttributes* points);

  /// The coordinate mode the last ResolveCoordinates decided, the shader's (a
  /// vtkHatchingStyle::CoordinateModeType).
  vtkGetMacro(Coordinates, int);

  /// Whether the last ResolveCoordinates drew projected (triplanar) coordinates as
  /// stroke coordinates (vtkHatchingAutomaticCoordinates::IsProjected).
  bool IsProjected() const;

  /// The placement the strokes follow: GetCoordinates(), but ObjectSpace for projected
  /// coordinates.
  int GetUsedCoordinateMode() const;

  /**
   * The curvature-aligned stroke coordinates of `current`: the automatic ones on the
   * mesh made with them, else the style's point array found by `points` (null, with a
   * warning once per input or name change when `requested` is CurvatureAligned).
   */
  vtkDataArray* GetCurvatureCoordinates(vtkPolyData* current, vtkHatchingStyle* style,
    int requested, vtkHatchingPointAttributes* points);

  /**
   * The distances from the seams of those coordinates: the automatic ones' on the mesh
   * made with them, else the style's 1-component point array of `current`
   * (vtkHatchingStyle::GetCurvatureSeamDistanceArrayName), or null.
   */
  vtkDataArray* GetCurvatureSeamDistances(vtkPolyData* current, vtkHatchingStyle* style);

  ///@{
  /**
   * The octave path. A tonal art map's levels take the octaves' place (stroke map mode
   * with a map). Octaves blend with scale coherence on, also in screen space, where the
   * pattern has the wanted size already (octave 0 alone) but the octave code corrects
   * the tone of filtered stroke maps.
   */
  static bool UseTonalArtMap(vtkHatchingStyle* style);
  static bool UseOctaves(vtkHatchingStyle* style);
  ///@}

  /// Per-axis octaves of 2D patterns on the mesh's own texture coordinates, whose
  /// parametrization may be anisotropic (for the coordinates GetCoordinates() tells).
  bool UseOctaveAxes(vtkHatchingStyle* style) const;

  /**
   * The coordinates whose frame gives the octave level per vertex
   * (vtkHatchingPointAttributes::FrameSource), or NoFrame where it is taken per pixel:
   * not `hatched`, no octaves, `regions` (they place their own patterns), object space
   * (it chooses its projection per pixel) and screen space.
   */
  int GetOctaveLevelFrame(vtkHatchingStyle* style, bool hatched, bool regions) const;

  /// The automatic stroke coordinates (for their counts and timings).
  vtkHatchingAutomaticCoordinates* GetAutomaticCoordinates() { return this->Automatic; }

protected:
  vtkHatchingPatternPlacement();
  ~vtkHatchingPatternPlacement() override;

  vtkNew<vtkHatchingAutomaticCoordinates> Automatic;
  // the mesh drawn with them this render (null: the input), and whether this render has
  // chosen
  vtkSmartPointer<vtkPolyData> DrawnInput;
  bool DrawnChosen = false;
  int Coordinates = 1; // vtkHatchingStyle::CoordinateModeType in effect

private:
  vtkHatchingPatternPlacement(const vtkHatchingPatternPlacement&) = delete;
  void operator=(const vtkHatchingPatternPlacement&) = delete;
};

#endif
