// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file  vtkHatchingTestUtilities.h
 * @brief Scenes and measurements shared by the hatching tests.
 *
 * Ink is measured from pixels read back from the GPU: the ink amount of a pixel is
 * where its luminance lies between the paper and the ink colour (0 paper, 1 ink).
 */

#ifndef vtkHatchingTestUtilities_h
#define vtkHatchingTestUtilities_h

#include "vtkActor.h"
#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkAlgorithmOutput;
class vtkHatchingPolyDataMapper;
class vtkPolyData;

namespace vtkHatchingTest
{
/// A 300x300 window (or the given size) with multisampling off and white paper.
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkActor> Actor;
  vtkSmartPointer<vtkHatchingPolyDataMapper> Mapper;
};

/// Window + renderer + actor + hatching mapper on `input`, camera reset.
Scene MakeScene(vtkAlgorithmOutput* input, int width = 300, int height = 300);

/// Parallel view down -z on the xy plane, half height `parallelScale` (0.5 frames the
/// unit quad of vtkPlaneSource exactly).
void LookAtQuad(vtkRenderer* renderer, double parallelScale);

/// A sphere with normals and spherical texture coordinates (seam-free at 4 tiles).
vtkSmartPointer<vtkAlgorithm> MakeSphere(int resolution = 96);

/// A torus (parametric) with normals and its own texture coordinates.
vtkSmartPointer<vtkAlgorithm> MakeTorus();

/// The brain of Debian's mricron-data: ch2bet.nii.gz (the Colin 27 brain, skull
/// stripped, 1 mm voxels) in the folder VTKHATCHING_MRICRON_DIR names, else in
/// /usr/share/mricron/templates; empty when it is not there (the variable, when set,
/// is the only place looked at, so that a skip can be tried).
std::string FindBrain();

/// The brain volume (FindBrain) read, or null after printing the test's skip message
/// (the caller returns 125, ctest's skip code for these tests).
vtkSmartPointer<vtkImageData> ReadBrain();

/**
 * The brain's surface as the gallery draws it: `volume` shrunk `shrink` times
 * (averaging), vtkFlyingEdges3D at a quarter of its value range, 30 windowed-sinc
 * passes (pass band 0.02, normalized coordinates, boundary kept, non-manifold points
 * smoothed: a voxel isosurface's steps would otherwise be its curvature) and point
 * normals (no splitting, consistent).
 */
vtkSmartPointer<vtkPolyData> MakeBrainSurface(vtkImageData* volume, int shrink);

/// What SeamJumps measured.
struct SeamMeasure
{
  vtkIdType Edges = 0;     // seam edges (the output's cut edges that have a second side)
  vtkIdType Flips = 0;     // of which the coordinates reflect (u2 = -u1 + c)
  vtkIdType Off = 0;       // seam edges with an end whose jump is off a whole period
  vtkIdType Ambiguous = 0; // seam edges that meet the relation their gradients do not tell
  double WorstOff = 0.0;   // the largest distance of a jump from a whole period, in periods
};

/**
 * The jumps of vtkCurvatureStrokeCoordinates' coordinates (array `name`) across its
 * seams, in `output`, whose first `inputPoints` points are the input's and the rest
 * copies of them (at the same positions). A seam edge is an edge of one triangle whose
 * end points, by position, are those of an edge of another triangle with other point
 * ids; its two sides are related by a translation (u2 = u1 + c, where the gradients of
 * the coordinates on the two triangles agree) or a reflection (u2 = -u1 + c, where they
 * are opposite; where the coordinates meet the other relation better, as near a
 * singularity, the other is taken and the edge counted as Ambiguous), and at each of
 * its two ends the c of u and of v are compared
 * with the nearest multiple of `period`: an edge is Off when one of those four is
 * farther than `tolerance` periods from it, or when its two ends' c differ by more than
 * that.
 */
SeamMeasure SeamJumps(
  vtkPolyData* output, vtkIdType inputPoints, const char* name, double period, double tolerance);

/**
 * A sphere (left) and a torus (right) under the headlight in a 300x150 window, both
 * with `mapperA` / `mapperB` (hatching mappers sharing one style), camera reset.
 */
struct Pair
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkHatchingPolyDataMapper> Sphere;
  vtkSmartPointer<vtkHatchingPolyDataMapper> Torus;
};
Pair MakePair();

/// Read the window's colour buffer.
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window);

/// Mean ink over the pixels of `image` inside [x0,x1) x [y0,y1) (all when x1 <= x0).
double MeanInk(vtkImageData* image, int x0 = 0, int x1 = 0, int y0 = 0, int y1 = 0);

/// Share of pixels whose ink amount is between 0.1 and 0.9 (neither ink nor paper).
double GreyShare(vtkImageData* image);

/// Mean absolute difference (0..1) of the luminance of two images of equal size.
double MeanDifference(vtkImageData* a, vtkImageData* b);

/// Read a PNG file; null if it cannot be read.
vtkSmartPointer<vtkImageData> ReadPNG(const std::string& path);

/// Write `image` to <tempdir>/<name>.png for a person to look at (-T argument).
void Save(vtkImageData* image, int argc, char* argv[], const std::string& name);

/// Check a condition, print what failed; returns the condition.
bool Check(bool condition, const std::string& what);

/**
 * Check that `observer` caught an error (or a warning) whose message contains `part`,
 * then clear it.
 */
bool Says(
  vtkTest::ErrorObserver* observer, bool error, const std::string& part, const std::string& what);

/// Number of bytes that differ between two images' scalars (-1 if not comparable).
long DifferingBytes(vtkImageData* a, vtkImageData* b);

/**
 * Dominant orientation of the luminance gradient inside [x0,x1) x [y0,y1) from the
 * structure tensor (the sum of the gradient's outer products, central differences):
 * `angle` in degrees (0 = horizontal, counter-clockwise, in (-90, 90]), across the
 * strokes; `coherence` in [0, 1] (1: one orientation only, 0: none dominates).
 */
void Orientation(
  vtkImageData* image, int x0, int x1, int y0, int y1, double& angle, double& coherence);

/**
 * The structure tensor of the luminance of `image` at every pixel: Scharr gradients
 * (zero on the picture's border), their products smoothed by a separable Gaussian of
 * `sigma` pixels (truncated at 3 sigma, renormalized at the border). Three values per
 * pixel, (Jxx, Jxy, Jyy), in the image's row order. The stroke of a line drawing runs
 * across the tensor's dominant direction, TensorAngle.
 */
std::vector<double> StructureTensor(vtkImageData* image, double sigma);

/// The dominant gradient orientation of a structure tensor (Jxx, Jxy, Jyy), in degrees
/// (0 = horizontal, counter-clockwise, in (-90, 90]).
double TensorAngle(const double* tensor);

/**
 * The coherence of a structure tensor (Jxx, Jxy, Jyy): (l1 - l2) / (l1 + l2) of its
 * eigenvalues, in [0, 1] (1: one orientation only, 0: none dominates, or no gradient).
 */
double TensorCoherence(const double* tensor);

/// The window's depth buffer (one float per pixel, 1 on the background).
vtkSmartPointer<vtkImageData> CaptureDepth(vtkRenderWindow* window);

/**
 * The pixels of the surface (depth below 1) whose square neighbourhood of half width
 * `margin` is all surface (and inside the picture): 1 there, else 0, in the image's
 * row order. A structure tensor smoothed over about `margin` pixels sees no silhouette
 * there.
 */
std::vector<unsigned char> SurfaceInterior(vtkImageData* depth, int margin);

/**
 * The triangles around which the per-point direction array `name` of `mesh`, as a
 * field of symmetry `symmetry` (2: a line field, 4: a cross field), turns by a multiple
 * of 2 pi / symmetry: the corners' directions projected into the triangle's plane,
 * their angle differences along the edges reduced to the nearest of the `symmetry`
 * equivalent directions, summed. `area` is the total area of the triangles. -1 when
 * there is no such array.
 */
vtkIdType SingularTriangles(vtkPolyData* mesh, const char* name, int symmetry, double& area);

/// Unsigned difference of two line orientations in degrees, in [0, 90].
double LineDifference(double a, double b);

/// A number as text, for messages.
std::string Num(double value);

/// A copy of `source`'s output polydata without texture coordinates (as a scan comes).
vtkSmartPointer<vtkPolyData> WithoutTCoords(vtkAlgorithm* source);

/**
 * Hardware selection over the whole `width` x `height` viewport of `renderer`, of points
 * or cells (vtkDataObject::FIELD_ASSOCIATION_POINTS or _CELLS): the number of ids
 * returned, the largest in `largest` (-1 for none).
 */
vtkIdType SelectAll(
  vtkRenderer* renderer, int association, int width, int height, vtkIdType& largest);
}

#endif
