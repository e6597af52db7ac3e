// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingAutomaticCoordinates
 * @brief   Curvature-aligned stroke coordinates for a mesh that has no texture
 *          coordinates, computed once per mesh, with the rule of when not to.
 *
 * Why: strokes along the lines of curvature show a shape as an illustrator draws it,
 * where object-space (triplanar) strokes lay the same 45-degree grid over every form.
 * Most scientific meshes (isosurfaces, scans) have no texture coordinates, so a
 * vtkHatchingPolyDataMapper asked for the mesh's coordinates (the default) draws such a
 * mesh with stroke coordinates made here, on the CPU, by vtkPrincipalCurvatureDirections
 * (a line field, smoothing length 0.15 of the bounds' diagonal) and
 * vtkCurvatureStrokeCoordinates, and keeps them until the mesh changes.
 *
 * The rule (GetDrawnInput): coordinates are made for an input that
 * - the style allows (vtkHatchingStyle::AutomaticCoordinates on),
 * - is made of triangles only (no vertex, line or strip cells, no polygon of more than
 *   three points): the drawn mesh then has the input's cells in their order, so that
 *   picking and cell data keep their ids,
 * - has at most vtkHatchingStyle::AutomaticCoordinatesMaximumPoints points, and
 * - is not animated: an input that changed (a new modification time or another object
 *   than at the render before) at two or more of the last four renders, this one
 *   included, is drawn in object space without computing anything. So the first render
 *   of a mesh computes, as does the first render after a single change; a mesh that
 *   changes at every render, or at every other one (an animation saved frame by frame
 *   through vtkWindowToImageFilter, which renders again to capture), costs one
 *   computation, at its first render, and none after, until the renders since its last
 *   change leave one change in the last four (the third render without a change, or the
 *   second after a change at every other render), which computes.
 * Otherwise the strokes are placed in object space, with one warning saying why; so they
 * are too, after computing, when a filter fails or warns of an inaccurate solve, and when
 * the absolute principal curvatures differ by more than 2 / (bounds' diagonal) (a bend of
 * radius half the diagonal) on less than a tenth of the points (a sphere, a plane: nearly
 * umbilic everywhere, the field is arbitrary and its coordinates draw rings of uneven
 * spacing around its singularities). Object space for a mesh that holds still (too large,
 * umbilic, failed, or of polygons other than triangles) is itself precomputed, once per
 * mesh: vtkHatchingProjectedCoordinates's triplanar coordinates per point, drawn at the
 * cost of mesh coordinates (IsProjected). The same projection, under the same rule,
 * draws the object space a style asks for (GetProjectedInput). The mapper's per-pixel
 * triplanar placement is left for what changes at every render, what
 * AutomaticCoordinates off leaves alone, and meshes with vertex, line or strip cells.
 *
 * The drawn mesh is the stroke-coordinate filter's output: the input's points (same ids)
 * followed by duplicates on the seams, all point arrays copied, the input's cells and
 * cell data. Triangles the filters skip (degenerate ones) are put back with the input's
 * points, so the cells stay those of the input.
 *
 * Errors and warnings are reported by the owner (the mapper), whose observers see
 * them. Private to the module: not installed, not wrapped.
 *
 * @sa vtkHatchingPolyDataMapper vtkHatchingStyle vtkPrincipalCurvatureDirections
 * vtkCurvatureStrokeCoordinates
 */

#ifndef vtkHatchingAutomaticCoordinates_h
#define vtkHatchingAutomaticCoordinates_h

#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <string> // for members

class vtkDataArray;
class vtkHatchingStyle;
class vtkPolyData;

class vtkHatchingAutomaticCoordinates : public vtkObject
{
public:
  static vtkHatchingAutomaticCoordinates* New();
  vtkTypeMacro(vtkHatchingAutomaticCoordinates, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The object whose errors and warnings these are (not referenced).
  void SetOwner(vtkObject* owner) { this->Owner = owner; }

  /// Why the last GetDrawnInput gave what it gave.
  enum ResultType
  {
    /// the drawn mesh has the computed coordinates
    Computed = 0,
    /// vtkHatchingStyle::AutomaticCoordinates is off
    Disabled = 1,
    /// the input has cells other than triangles (or none)
    NotTriangles = 2,
    /// the input has more points than vtkHatchingStyle::AutomaticCoordinatesMaximumPoints
    TooLarge = 3,
    /// the input changed at this render and the one before
    Animated = 4,
    /// a filter failed or warned of an inaccurate solve on this input
    Failed = 5,
    /// the principal curvatures are nearly equal almost everywhere (a sphere, a plane):
    /// no lines of curvature to follow
    Umbilic = 6,
    /// object space was asked for (GetProjectedInput): projected, nothing computed
    ObjectSpaceAsked = 7
  };

  /// The share of points whose principal curvatures' absolute values must differ by more
  /// than 2 / (bounds' diagonal) for the coordinates to be drawn.
  static constexpr double AnisotropicShare = 0.1;

  /**
   * The mesh to draw in place of `input` (which needs coordinates: it has no usable
   * texture coordinates), with the stroke coordinates in GetCoordinates(), or null (with
   * the reason in GetResult(), and a warning once per input object and reason). Called
   * once per render: each call is a render of the input's history.
   */
  vtkPolyData* GetDrawnInput(vtkPolyData* input, vtkHatchingStyle* style);

  /**
   * The mesh to draw in place of `input` when the style asks for object space
   * (vtkHatchingStyle::ObjectSpace): `input` with triplanar coordinates projected once
   * per mesh (in GetCoordinates(), IsProjected() true), under the rule of GetDrawnInput's
   * fallback, or null to place the strokes per pixel: AutomaticCoordinates off
   * (Disabled), an animated input (Animated: the same history as GetDrawnInput, which
   * this call extends by a render), an input with vertex, line or strip cells or without
   * polygons (NotTriangles). No warning: the placement is the one asked for. Called once
   * per render instead of GetDrawnInput.
   */
  vtkPolyData* GetProjectedInput(vtkPolyData* input, vtkHatchingStyle* style);

  /// The stroke coordinates of the mesh GetDrawnInput returned (2 components, model units).
  vtkDataArray* GetCoordinates();
  /// Their seams' distances (vtkCurvatureStrokeCoordinates), null when projected.
  vtkDataArray* GetSeamDistances();

  /// Whether the mesh GetDrawnInput returned has object-space (projected) coordinates
  /// rather than curvature-aligned ones (GetResult then says why).
  bool IsProjected() const { return this->Drawn && this->Drawn == this->Projected; }

  /// The ResultType of the last GetDrawnInput.
  vtkGetMacro(Result, int);

  ///@{
  /// Computations so far (for tests: a second frame computes nothing), and the processor
  /// time (user and system, all threads) of the last one, in seconds.
  vtkGetMacro(ComputeCount, int);
  vtkGetMacro(ComputeSeconds, double);
  ///@}

  /// The smoothing length of the stroke field, as a share of the bounds' diagonal.
  static constexpr double SmoothingShare = 0.15;

protected:
  vtkHatchingAutomaticCoordinates();
  ~vtkHatchingAutomaticCoordinates() override;

  /// The reason `input` gets no coordinates, or Computed when it can have them.
  int Eligibility(vtkPolyData* input, vtkHatchingStyle* style);

  /// Runs the filters on `input`; the ResultType (Computed, Failed with `problem` said,
  /// or Umbilic).
  int Compute(vtkPolyData* input, std::string& problem);

  /// Extends the input's history by this render; whether the input is animated (it
  /// changed at two or more of the last four renders, this one included).
  bool RecordRender(vtkPolyData* input);

  /// The start of GetDrawnInput and GetProjectedInput: forgets the mesh drawn last and
  /// records this render (RecordRender, `animated`); false (NotTriangles) without an
  /// input or a style.
  bool StartRender(vtkPolyData* input, vtkHatchingStyle* style, bool& animated);

  /// Warns once per input object and reason.
  void Report(vtkPolyData* input);

  /// The projected mesh of `input` (kept until the input changes), or null where the
  /// strokes are placed per pixel (Disabled, Animated, cells other than polygons). The
  /// curvature coordinates are freed unless object space was asked for (the style may
  /// switch back to them).
  vtkPolyData* Project(vtkPolyData* input);

  vtkObject* Owner = nullptr;
  int Result = Disabled;
  vtkPolyData* Drawn = nullptr; // what the last GetDrawnInput returned

  // the input's history: the last input seen (compared only, never dereferenced), its
  // time, and whether it had changed at each of the last four renders (bit 0: this one)
  const vtkPolyData* SeenInput = nullptr;
  vtkMTimeType SeenTime = 0;
  unsigned int ChangeHistory = 0;

  // whether the polygons of the input scanned last (compared only) are all triangles
  const vtkPolyData* ScannedInput = nullptr;
  vtkMTimeType ScannedTime = 0;
  bool ScannedTriangles = false;

  // the computed mesh and the input it is for (compared only)
  vtkSmartPointer<vtkPolyData> Output;
  const vtkPolyData* OutputInput = nullptr;
  vtkMTimeType OutputTime = 0;
  // the projected mesh and the input it is for (compared only)
  vtkSmartPointer<vtkPolyData> Projected;
  const vtkPolyData* ProjectedInput = nullptr;
  vtkMTimeType ProjectedTime = 0;
  // the input the filters failed on, and why
  const vtkPolyData* FailedInput = nullptr;
  vtkMTimeType FailedTime = 0;
  int FailedResult = Failed;

  // the last warning: input object and reason
  const vtkPolyData* WarnedInput = nullptr;
  int WarnedResult = -1;

  int ComputeCount = 0;
  double ComputeSeconds = 0.0;

private:
  vtkHatchingAutomaticCoordinates(const vtkHatchingAutomaticCoordinates&) = delete;
  void operator=(const vtkHatchingAutomaticCoordinates&) = delete;
};

#endif
