// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPrincipalCurvatureDirections
 * @brief   Per-point principal curvatures and directions of a triangle mesh, for hatching.
 *
 * Why: strokes laid along the principal directions of curvature show the shape of a
 * surface better than strokes in any other direction. Interrante (1997, "Illustrating
 * surface shape in volume data via principal direction-driven 3D line integral
 * convolution") found that lines along the directions of greatest and least curvature
 * help a viewer read shape that shading alone leaves ambiguous, and Hertzmann and Zorin
 * (2000, "Illustrating smooth surfaces") hatch along a smoothed principal direction
 * field because it follows the surface's own lines of curvature: on a cylinder the
 * strokes run around, on a torus along its meridians and parallels. A mesh without
 * texture coordinates (an isosurface, a scan) gets such a field from this filter, which
 * vtkHatchingPolyDataMapper can take as a per-vertex attribute.
 *
 * Estimator: Rusinkiewicz (2004, "Estimating Curvatures and Their Derivatives on
 * Triangle Meshes"):
 * 1. vertex normals: the input's point normals when it has valid ones, otherwise the
 *    face normals around the point, weighted by Max's (1999) corner weights (as in
 *    Rusinkiewicz's own code) or by area (NormalWeighting); the winding of the
 *    triangles orients them;
 * 2. per face, the second fundamental form that best explains, by least squares, the
 *    differences of the vertex normals along the three edges;
 * 3. per vertex, the forms of the faces around it, rotated into the vertex's own
 *    tangent frame and weighted by the vertex's Voronoi (mixed) area in each face;
 * 4. the eigen-decomposition of that 2x2 form: principal curvatures k1 >= k2 (signed:
 *    positive where the surface bends away from its normals, so a sphere with outward
 *    normals has k1 = k2 = 1/r) and their orthogonal tangent directions.
 *
 * Smoothing: a raw estimate on a scanned or isosurfaced mesh is full of umbilics
 * (sphere-like and flat spots where the direction is noise), and strokes that follow it
 * swirl. The default (GlobalSmoothing) solves for the globally smoothest direction
 * field that stays aligned with the principal directions where the curvature is
 * strongly anisotropic (Knoppel, Crane, Pinkall and Schroder 2013, "Globally optimal
 * direction fields"), of symmetry n = FieldSymmetry:
 * - n = 2 (LineField, default): a line field (d and -d alike) along the principal
 *   direction of the larger absolute curvature (around a cylinder, across a ridge and
 *   across a valley alike), held where |k1| and |k2| differ;
 * - n = 4 (CrossField): a cross field (the four directions a quarter-turn apart, the
 *   two principal directions and their opposites, alike), held where k1 and k2
 *   differ.
 * Per point a complex number z = e^{i n theta} in the point's tangent frame minimises
 *
 *   sum over edges  w_ij |z_i - r_ij z_j|^2  +  n^2 / L^2  sum over points  A_i s_i |z_i - q_i|^2
 *
 * (w_ij cotangent weights, obtuse corners dropped; r_ij the rotation of j's tangent
 * frame into i's, by the smallest rotation between their normals, to the n-th power;
 * A_i the point's Voronoi area; q_i = e^{i n theta_i} its principal direction;
 * s_i = |dk| L / (1 + |dk| L) with dk = |k1| - |k2| for a line field, k1 - k2 for
 * a cross field): one sparse Hermitian positive definite system, solved by Eigen's
 * SimplicialLDLT. L is SmoothingLength, in model units: where the curvatures differ by
 * more than 1/L the field holds to the principal direction, elsewhere it follows its
 * neighbours; in angle, the field is smooth over about L. Each point then takes the
 * member of its solved field nearest its raw principal direction, so
 * "MaxCurvatureDirection" is the maximum direction where curvature is strong and
 * anisotropic and, for a line field, the minimum one where that bends more (a saddle
 * whose |k2| > k1), or whatever the field carried across an umbilic region.
 *
 * Why a line field by default: it has about half the singular triangles of a cross
 * field on the brain of the gallery (each of its singularities is a half-turn, where a
 * cross field needs two quarter-turns), and stroke coordinates integrated from it
 * (vtkCurvatureStrokeCoordinates) keep u and v from trading places at their seams.
 *
 * LocalSmoothing keeps the earlier estimate, a line field along the maximum direction:
 * each of SmoothingIterations passes replaces a point's maximum direction by the
 * dominant eigenvector of the tensor sum of d d^T over the point and its edge
 * neighbours (turned into the point's tangent plane by the smallest rotation between
 * the normals), weighted by the neighbour's anisotropy (plus a small floor). It is
 * local: umbilics stay, with their singularities. Curvature values are never smoothed.
 *
 * Singularities: triangles around which the field turns (by a 1/n turn, n = 2 for
 * LocalSmoothing) are counted (GetNumberOfSingularities, and the one-value field data
 * array "DirectionFieldSingularities"); the field data array "DirectionFieldSymmetry"
 * holds n, for vtkCurvatureStrokeCoordinates. A closed surface of genus 0 needs some (at
 * least 4 half-turns or 8 quarter-turns); every one more is where strokes swirl and
 * stroke coordinates need a seam.
 *
 * Output: the input (shallow copy) plus five float point arrays (names settable):
 * - "MaxCurvatureDirection", "MinCurvatureDirection": unit tangent vectors (3
 *   components), (max, min, normal) is right-handed;
 * - "MaxCurvature", "MinCurvature": k1 >= k2, in inverse units of the coordinates;
 * - "CurvatureAnisotropy": |k1 - k2| / (|k1| + |k2| + eps), in [0, 1]. Near 0 marks
 *   umbilic points (sphere-like or flat), where the direction is kept but means little.
 *
 * Cells: triangles are used as they are; polygons are split into fans (exact for convex
 * ones, run vtkTriangleFilter first for concave ones) and strips into triangles.
 * Vertices and lines are passed through without contributing (a warning says so).
 *
 * Bad input gets a warning and a safe output, never NaN: points with non-finite
 * coordinates and degenerate (zero-area or repeated-point) triangles are skipped;
 * edges shared by more than two triangles (non-manifold) are reported, the estimate
 * near them is less reliable; a mesh without points or triangles gets arrays of zeros.
 * Points that touch no usable triangle get zero directions, curvatures and
 * anisotropy. The counts of the last update are available (GetNumberOf...).
 *
 * @sa vtkCurvatures vtkHatchingPolyDataMapper
 */

#ifndef vtkPrincipalCurvatureDirections_h
#define vtkPrincipalCurvatureDirections_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class VTKHATCHING_EXPORT vtkPrincipalCurvatureDirections : public vtkPolyDataAlgorithm
{
public:
  static vtkPrincipalCurvatureDirections* New();
  vtkTypeMacro(vtkPrincipalCurvatureDirections, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FieldSmoothingType
  {
    LocalSmoothing = 0,
    GlobalSmoothing = 1
  };

  ///@{
  /**
   * How the directions are smoothed (see above): the global field (default) or the
   * local passes of a line field.
   */
  vtkSetClampMacro(FieldSmoothing, int, LocalSmoothing, GlobalSmoothing);
  vtkGetMacro(FieldSmoothing, int);
  void SetFieldSmoothingToLocal() { this->SetFieldSmoothing(LocalSmoothing); }
  void SetFieldSmoothingToGlobal() { this->SetFieldSmoothing(GlobalSmoothing); }
  ///@}

  enum FieldSymmetryType
  {
    LineField = 2,
    CrossField = 4
  };

  ///@{
  /**
   * The symmetry of the global field (see above): 2, a line field along the larger
   * absolute curvature (default), or 4, a cross field. Other values are refused with
   * an error.
   */
  virtual void SetFieldSymmetry(int symmetry);
  vtkGetMacro(FieldSymmetry, int);
  void SetFieldSymmetryToLineField() { this->SetFieldSymmetry(LineField); }
  void SetFieldSymmetryToCrossField() { this->SetFieldSymmetry(CrossField); }
  ///@}

  ///@{
  /**
   * The global field's smoothing length L, in model units (see above): bends of a
   * smaller radius hold the field, features smaller than it are smoothed over. 0
   * (default) chooses 4 mean edge lengths; GetUsedSmoothingLength tells the length of
   * the last update.
   */
  vtkSetClampMacro(SmoothingLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingLength, double);
  vtkGetMacro(UsedSmoothingLength, double);
  ///@}

  ///@{
  /**
   * Passes of LocalSmoothing (see above); 0 keeps the raw estimate. Default 4. The
   * cross field does not use it.
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  enum NormalWeightingType
  {
    AreaWeights = 0,
    MaxWeights = 1
  };

  ///@{
  /**
   * How vertex normals are made when the input has none: face normals weighted by
   * area, or by Max's weights sin(angle) / (|e1| |e2|) at the corner (Max 1999,
   * "Weights for computing vertex normals from facet normals"), which are exact on a
   * sphere and much less biased on irregular triangulations (on the irregular
   * cylinder of the test, curvature errors are about 6 times smaller). Default Max.
   */
  vtkSetClampMacro(NormalWeighting, int, AreaWeights, MaxWeights);
  vtkGetMacro(NormalWeighting, int);
  void SetNormalWeightingToArea() { this->SetNormalWeighting(AreaWeights); }
  void SetNormalWeightingToMax() { this->SetNormalWeighting(MaxWeights); }
  ///@}

  ///@{
  /**
   * Names of the output point arrays. Defaults "MaxCurvatureDirection",
   * "MinCurvatureDirection", "MaxCurvature", "MinCurvature", "CurvatureAnisotropy". An
   * empty or null name falls back to the default, with a warning.
   */
  vtkSetStringMacro(MaxCurvatureDirectionArrayName);
  vtkGetStringMacro(MaxCurvatureDirectionArrayName);
  vtkSetStringMacro(MinCurvatureDirectionArrayName);
  vtkGetStringMacro(MinCurvatureDirectionArrayName);
  vtkSetStringMacro(MaxCurvatureArrayName);
  vtkGetStringMacro(MaxCurvatureArrayName);
  vtkSetStringMacro(MinCurvatureArrayName);
  vtkGetStringMacro(MinCurvatureArrayName);
  vtkSetStringMacro(AnisotropyArrayName);
  vtkGetStringMacro(AnisotropyArrayName);
  ///@}

  ///@{
  /**
   * What the last update met: triangles used; triangles skipped because they have
   * zero area or a repeated point; triangles skipped because a point is not finite (or
   * an id is out of range); points with non-finite coordinates; edges shared by more
   * than two triangles; points that touch no usable triangle (their arrays are zero).
   */
  vtkGetMacro(NumberOfTriangles, vtkIdType);
  vtkGetMacro(NumberOfDegenerateTriangles, vtkIdType);
  vtkGetMacro(NumberOfInvalidTriangles, vtkIdType);
  vtkGetMacro(NumberOfInvalidPoints, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  vtkGetMacro(NumberOfUndefinedPoints, vtkIdType);
  ///@}

  /**
   * Triangles around which the output field turns, as a field of its symmetry (see
   * above), in the last update; also the field data array "DirectionFieldSingularities".
   */
  vtkGetMacro(NumberOfSingularities, vtkIdType);

protected:
  vtkPrincipalCurvatureDirections();
  ~vtkPrincipalCurvatureDirections() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int FieldSmoothing = GlobalSmoothing;
  int FieldSymmetry = LineField;
  double SmoothingLength = 0.0;
  int SmoothingIterations = 4;
  int NormalWeighting = MaxWeights;
  char* MaxCurvatureDirectionArrayName = nullptr;
  char* MinCurvatureDirectionArrayName = nullptr;
  char* MaxCurvatureArrayName = nullptr;
  char* MinCurvatureArrayName = nullptr;
  char* AnisotropyArrayName = nullptr;

  vtkIdType NumberOfTriangles = 0;
  vtkIdType NumberOfDegenerateTriangles = 0;
  vtkIdType NumberOfInvalidTriangles = 0;
  vtkIdType NumberOfInvalidPoints = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType NumberOfUndefinedPoints = 0;
  vtkIdType NumberOfSingularities = 0;
  double UsedSmoothingLength = 0.0;

private:
  vtkPrincipalCurvatureDirections(const vtkPrincipalCurvatureDirections&) = delete;
  void operator=(const vtkPrincipalCurvatureDirections&) = delete;
};

#endif
