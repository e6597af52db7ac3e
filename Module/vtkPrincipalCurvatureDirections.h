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
 * Smoothing: the direction of a line field has no sign, so averaging vectors would let
 * d and -d cancel. Each of SmoothingIterations passes replaces a point's maximum
 * direction by the dominant eigenvector of the tensor sum of d d^T over the point and
 * its edge neighbours, each neighbour's direction turned into the point's tangent plane
 * by the smallest rotation that takes its normal to the point's (a projection would
 * foreshorten it and bias the average on curved surfaces). Each term is weighted by the
 * neighbour's anisotropy (plus a small floor), so well-defined directions carry the
 * nearly umbilic regions, where the estimate is noise, and not the other way round. The
 * minimum direction stays orthogonal, n x max. Curvature values are not smoothed.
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

  ///@{
  /**
   * Passes of direction smoothing (see above); 0 keeps the raw estimate. Default 4.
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

protected:
  vtkPrincipalCurvatureDirections();
  ~vtkPrincipalCurvatureDirections() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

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

private:
  vtkPrincipalCurvatureDirections(const vtkPrincipalCurvatureDirections&) = delete;
  void operator=(const vtkPrincipalCurvatureDirections&) = delete;
};

#endif
