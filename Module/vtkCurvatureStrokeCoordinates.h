// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvatureStrokeCoordinates
 * @brief   Stroke coordinates whose level lines follow a direction field (principal
 *          curvature directions), for curvature-aligned hatching.
 *
 * Why: a hatching pattern drawn in coordinates (u, v) lays its strokes along lines of
 * constant v. For strokes that follow a tangent direction field d (the principal
 * directions of vtkPrincipalCurvatureDirections), v must grow across d and stay
 * constant along it, u the other way round. Projecting the position on the local
 * direction in the fragment shader (dot(p, d)) is not such a coordinate: where the
 * field turns, the projection's level lines tilt away from d and bunch up, so strokes
 * cross the field. This filter integrates the field instead, once, on the CPU: the
 * mapper then uses (u, v) like texture coordinates (vtkHatchingStyle's
 * CurvatureAligned mode).
 *
 * Method: per triangle, the direction d_f is the mean of its corners' directions
 * (each corner's member of the field nearest the first corner's: a line field has no
 * sign, a cross field no preferred one of its four directions) in the triangle's
 * plane, and (d_f, n_f x d_f) the target gradients of (u, v). Per coordinate, a least
 * squares over the triangles of its (piecewise linear) gradient G, area-weighted,
 * DirectionWeight (G . a)^2 + (G . g - 1)^2 (g the target, a the direction of its
 * level lines; slivers are fitted on their edges instead, which keeps the system
 * well conditioned), solved by a sparse Cholesky factorisation (Eigen's
 * SimplicialLDLT, one ordering for both coordinates), gives coordinates whose level
 * lines follow the field, with unit spacing (model units) where the field allows it:
 * a field that is not a gradient, such as the parallels of a torus, keeps its
 * direction and varies its spacing. The relative residual of the solution is checked
 * against Tolerance.
 *
 * Seams: a line field cannot always be given a consistent sign (around an umbilic of
 * index 1/2), nor a cross field a consistent choice of its four directions (around a
 * singularity of index 1/4), and a coordinate around a closed loop (the angle around a
 * cylinder) is not single-valued. The filter combs the field along a spanning tree of
 * the triangles, grown across the edges where the field turns least first, and cuts
 * the mesh along a seam: the edges where neighbouring triangles disagree after that
 * (by more than half the angle between the field's directions), and a cut graph (the
 * edges not crossed by the tree, pruned of dangling branches) that opens every handle
 * and every path between boundaries. Points on the seam are duplicated. Across the seam
 * of a line field the two sides' coordinates are related by u2 = +-u1 + c (a reflection
 * where the combed field flips, a translation elsewhere, the same for v); with
 * IntegerJumps (default) every c is a whole multiple of Period, so that the line and
 * dot screens drawn at that period continue across the seam. The built-in stroke map's
 * rows are whole fractions of that period too, but its strokes are jittered across their
 * rows by a hash that no reflection or translation keeps: the mapper straightens them
 * towards the seams (SeamDistanceArrayName), so that there they run across as the line
 * screen's lines do. A sampled stroke map still shows the seams (as do a cross field's,
 * where u and v trade places); the fewer singularities the field has, the shorter the
 * seams.
 *
 * Input: a surface with a 3-component point array of tangent directions
 * (DirectionArrayName, default "MaxCurvatureDirection"). Polygons are split into fans
 * and strips into triangles; vertex and line cells are dropped (with a warning).
 * Degenerate triangles and points that are not finite are skipped.
 *
 * Output: triangles only, the input's points first (same ids) followed by the
 * duplicated seam points, all point arrays copied (cell arrays follow their
 * triangles), plus the float point array OutputArrayName (default
 * "CurvatureStrokeCoordinates", 2 components): u grows along the direction field, v
 * across it (along n x d), so strokes at Angle 0 run along the field, and the second
 * layer of a cross-hatching map (at 90 degrees) across it; and the float point array
 * SeamDistanceArrayName (default "CurvatureStrokeSeamDistance"), each point's distance
 * from the seams. Without a usable direction array the output is the input unchanged,
 * with an error.
 *
 * @code
 * vtkNew<vtkPrincipalCurvatureDirections> curvature;
 * curvature->SetInputConnection(surface->GetOutputPort());
 * vtkNew<vtkCurvatureStrokeCoordinates> strokes;
 * strokes->SetInputConnection(curvature->GetOutputPort());
 * mapper->SetInputConnection(strokes->GetOutputPort());
 * mapper->GetStyle()->SetCoordinateModeToCurvatureAligned();
 * @endcode
 *
 * @sa vtkPrincipalCurvatureDirections vtkHatchingPolyDataMapper vtkHatchingStyle
 */

#ifndef vtkCurvatureStrokeCoordinates_h
#define vtkCurvatureStrokeCoordinates_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class VTKHATCHING_EXPORT vtkCurvatureStrokeCoordinates : public vtkPolyDataAlgorithm
{
public:
  static vtkCurvatureStrokeCoordinates* New();
  vtkTypeMacro(vtkCurvatureStrokeCoordinates, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The point array of directions the strokes follow. Default "MaxCurvatureDirection"
   * (vtkPrincipalCurvatureDirections's maximum direction: strokes around a cylinder).
   */
  vtkSetStringMacro(DirectionArrayName);
  vtkGetStringMacro(DirectionArrayName);
  ///@}

  ///@{
  /**
   * Name of the output coordinate array. Default "CurvatureStrokeCoordinates", the
   * name vtkHatchingStyle looks for.
   */
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  ///@{
  /**
   * Name of the output's float point array of each point's distance from the nearest
   * seam (model units, along the mesh's edges; 0 on a seam, at most 4 periods, see
   * Period). Default "CurvatureStrokeSeamDistance", the name vtkHatchingStyle looks
   * for: the built-in stroke map straightens its strokes towards the seams with it, so
   * that they run across them as the line screen's lines do.
   */
  vtkSetStringMacro(SeamDistanceArrayName);
  vtkGetStringMacro(SeamDistanceArrayName);
  ///@}

  ///@{
  /**
   * How much more a coordinate's change along its level lines (strokes leaving the
   * field) costs than an error in its spacing, in the least squares (>= 1). Where the
   * field is not a gradient (the parallels of a torus), a large weight keeps the
   * strokes on the field and lets their spacing vary instead; 1 is the plain Poisson
   * fit of the gradient. Default 100.
   */
  vtkSetClampMacro(DirectionWeight, double, 1.0, 1e6);
  vtkGetMacro(DirectionWeight, double);
  ///@}

  enum FieldSymmetryType
  {
    SymmetryFromInput = 0,
    LineField = 2,
    CrossField = 4
  };

  ///@{
  /**
   * The symmetry of the direction field: 2, a line field, whose d and -d are alike; 4,
   * a cross field, whose four directions d, n x d, -d, -(n x d) are alike; or 0
   * (default), the value of the input's one-value field data array
   * "DirectionFieldSymmetry" (written by vtkPrincipalCurvatureDirections), 2 without
   * it. Other values are refused with an error.
   */
  virtual void SetFieldSymmetry(int symmetry);
  vtkGetMacro(FieldSymmetry, int);
  void SetFieldSymmetryToLineField() { this->SetFieldSymmetry(LineField); }
  void SetFieldSymmetryToCrossField() { this->SetFieldSymmetry(CrossField); }
  ///@}

  ///@{
  /**
   * Largest relative residual |A x - b| / |b| of the solved coordinates accepted
   * without a warning. Default 1e-6 (a direct solve reaches about 1e-12).
   */
  vtkSetClampMacro(Tolerance, double, 1e-15, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Whole periods across the seams (default on): the jump of u and of v across every
   * seam curve is made a multiple of Period, so that an even periodic pattern drawn on
   * the coordinates (the line and dot screens) continues across the seam without a
   * break. The least squares is solved with the two sides of every seam curve tied by
   * one unknown jump (a singular point then lies where its seam's reflection puts it,
   * and the curves that meet at a branch point close the loop around it), the jumps are
   * rounded to multiples of Period, and the least squares is solved again with them
   * held: the seams cost the spacing some evenness instead (the field is not a
   * gradient), most near singularities closer together than a period. This takes about
   * 2.5 times the processor time of the free solve (two factorisations per coordinate
   * instead of one, both of the uncut mesh's system, which fills about three times more
   * than the cut mesh's: the brain at 404k triangles, 3.1 s against 1.3 s). Line
   * fields only: across a cross field's seam u and v trade places, and the seams stay
   * free there. Off: each side of a seam has its own coordinates (the seams show in
   * every pattern).
   */
  vtkSetMacro(IntegerJumps, bool);
  vtkGetMacro(IntegerJumps, bool);
  vtkBooleanMacro(IntegerJumps, bool);
  ///@}

  ///@{
  /**
   * The period, in model units, that every jump across a seam is a multiple of (with
   * IntegerJumps). For vtkHatchingPolyDataMapper's CurvatureAligned mode it is the
   * period of the coarsest octave drawn along each coordinate: at the pattern Angle 0
   * (or a multiple of 90 degrees) one tile, ObjectUnit * StrokeScale * tile units (8
   * for the halftone screens, vtkHatchingStyle::GetPatternTileUnits), and sqrt(2)
   * times that at 45 degrees (the rotated tile's lattice then holds whole multiples of
   * it along u and v); the finer octaves, each half the period of the one before,
   * follow. The octaves coarser than one tile (a surface seen small) still break.
   * 0 (default): 1/64 of the input's bounds' diagonal, the halftone screen's tile at
   * the mapper's default ObjectUnit (1/512 of the diagonal) and StrokeScale 1.
   */
  vtkSetClampMacro(Period, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Period, double);
  ///@}

  ///@{
  /**
   * What the last update did: triangles used, seam edges (mesh cut there), points
   * added on seams, and the relative residual (the larger of the two coordinates).
   */
  vtkGetMacro(NumberOfTriangles, vtkIdType);
  vtkGetMacro(NumberOfSeamEdges, vtkIdType);
  vtkGetMacro(NumberOfSeamPoints, vtkIdType);
  vtkGetMacro(Residual, double);
  ///@}

  ///@{
  /**
   * With IntegerJumps, what the last update did: the period used (0 when the jumps were
   * left free: IntegerJumps off, a cross field, no seam or a failed solve), the seam
   * curves (paths of seam edges between branch points, singularities and boundaries,
   * each with one jump), and the seam points whose jump could not be made to agree with
   * the curves around them (0 when every seam point is tied).
   */
  vtkGetMacro(UsedPeriod, double);
  vtkGetMacro(NumberOfSeamCurves, vtkIdType);
  vtkGetMacro(NumberOfSeamConflicts, vtkIdType);
  ///@}

  /**
   * The symmetry the last update used (2 or 4; see FieldSymmetry).
   */
  vtkGetMacro(UsedFieldSymmetry, int);

protected:
  vtkCurvatureStrokeCoordinates();
  ~vtkCurvatureStrokeCoordinates() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* DirectionArrayName = nullptr;
  char* OutputArrayName = nullptr;
  char* SeamDistanceArrayName = nullptr;
  double DirectionWeight = 100.0;
  int FieldSymmetry = SymmetryFromInput;
  double Tolerance = 1e-6;
  bool IntegerJumps = true;
  double Period = 0.0;

  vtkIdType NumberOfTriangles = 0;
  vtkIdType NumberOfSeamEdges = 0;
  vtkIdType NumberOfSeamPoints = 0;
  double Residual = 0.0;
  int UsedFieldSymmetry = 2;
  double UsedPeriod = 0.0;
  vtkIdType NumberOfSeamCurves = 0;
  vtkIdType NumberOfSeamConflicts = 0;

private:
  vtkCurvatureStrokeCoordinates(const vtkCurvatureStrokeCoordinates&) = delete;
  void operator=(const vtkCurvatureStrokeCoordinates&) = delete;
};

#endif
