// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkHatchingSparseCholesky.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkPrincipalCurvatureDirections);

namespace
{
const char* const DefaultMaxDirectionName = "MaxCurvatureDirection";
const char* const DefaultMinDirectionName = "MinCurvatureDirection";
const char* const DefaultMaxCurvatureName = "MaxCurvature";
const char* const DefaultMinCurvatureName = "MinCurvature";
const char* const DefaultAnisotropyName = "CurvatureAnisotropy";

/// Weight of a point of zero anisotropy in the direction smoothing (see the header).
const double AnisotropyWeightFloor = 0.02;

const double Pi = 3.14159265358979323846;

/// SmoothingLength 0: this many mean edge lengths.
const double AutomaticLengthEdges = 4.0;

/// Alignment weight every point has (relative to a fully anisotropic one), so that
/// regions without any anisotropy still give a definite system.
const double RegularizationWeight = 1e-6;

/// Share by which each edge weight raises the diagonal above the weights' sum: every row
/// is then strictly dominant by a margin that rounding cannot eat. Without it a patch cut
/// off by points without a curvature estimate, with little anisotropy and small areas
/// (VTK 9.7's vtkWindowedSincPolyDataFilter collapses some triangles of an isosurface to
/// zero area), is singular to rounding and the factorisation fails.
const double RelativeShift = 1e-9;

const char* const SingularitiesName = "DirectionFieldSingularities";
const char* const SymmetryName = "DirectionFieldSymmetry";

struct V3
{
  double x, y, z;
  V3()
    : x(0.0)
    , y(0.0)
    , z(0.0)
  {
  }
  V3(double a, double b, double c)
    : x(a)
    , y(b)
    , z(c)
  {
  }
};

inline V3 operator+(const V3& a, const V3& b)
{
  return V3(a.x + b.x, a.y + b.y, a.z + b.z);
}
inline V3 operator-(const V3& a, const V3& b)
{
  return V3(a.x - b.x, a.y - b.y, a.z - b.z);
}
inline V3 operator-(const V3& a)
{
  return V3(-a.x, -a.y, -a.z);
}
inline V3 operator*(double s, const V3& a)
{
  return V3(s * a.x, s * a.y, s * a.z);
}
inline V3& operator+=(V3& a, const V3& b)
{
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
inline double Dot(const V3& a, const V3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 Cross(const V3& a, const V3& b)
{
  return V3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
inline double Norm(const V3& a)
{
  return std::sqrt(Dot(a, a));
}
inline bool Finite(const V3& a)
{
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}
/// unit vector, or zero for a zero or non-finite vector
inline V3 Normalized(const V3& a)
{
  const double l = Norm(a);
  return (l > 0.0 && std::isfinite(l)) ? (1.0 / l) * a : V3();
}

/// A unit vector perpendicular to the unit vector n.
V3 AnyPerpendicular(const V3& n)
{
  const V3 axis =
    std::fabs(n.x) < 0.6 ? V3(1, 0, 0) : (std::fabs(n.y) < 0.6 ? V3(0, 1, 0) : V3(0, 0, 1));
  return Normalized(Cross(n, axis));
}

/**
 * Rotate the orthonormal frame (u, v) about the axis u x n so that its normal becomes n
 * (Rusinkiewicz's rot_coord_sys); opposite normals flip the frame.
 */
void RotateFrame(const V3& u, const V3& v, const V3& n, V3& ru, V3& rv)
{
  const V3 oldN = Cross(u, v);
  const double d = Dot(oldN, n);
  if (d <= -1.0 + 1e-9)
  {
    ru = -u;
    rv = -v;
    return;
  }
  const V3 perp = n - d * oldN;
  const V3 dperp = (1.0 / (1.0 + d)) * (oldN + n);
  ru = u - Dot(u, perp) * dperp;
  rv = v - Dot(v, perp) * dperp;
}

/// The vector d, tangent where the normal is n, turned by the smallest rotation taking n to m.
V3 TurnToPlane(const V3& d, const V3& n, const V3& m)
{
  const double c = Dot(n, m);
  if (c <= -1.0 + 1e-9)
  {
    return d;
  }
  const V3 perp = m - c * n;
  const V3 dperp = (1.0 / (1.0 + c)) * (n + m);
  return d - Dot(d, perp) * dperp;
}

/**
 * The second fundamental form (ku, kuv, kv) given in the frame (u, v), expressed in the
 * frame (nu, nv) after rotating the latter into the plane of the former (proj_curv).
 */
void ProjectForm(const V3& u, const V3& v, double ku, double kuv, double kv, const V3& nu,
  const V3& nv, double& oku, double& okuv, double& okv)
{
  V3 ru, rv;
  RotateFrame(nu, nv, Cross(u, v), ru, rv);
  const double u1 = Dot(ru, u);
  const double v1 = Dot(ru, v);
  const double u2 = Dot(rv, u);
  const double v2 = Dot(rv, v);
  oku = ku * u1 * u1 + kuv * (2.0 * u1 * v1) + kv * v1 * v1;
  okuv = ku * u1 * u2 + kuv * (u1 * v2 + u2 * v1) + kv * v1 * v2;
  okv = ku * u2 * u2 + kuv * (2.0 * u2 * v2) + kv * v2 * v2;
}

/// Solve the symmetric 3x3 system A x = m by Cramer's rule; false if (nearly) singular.
bool Solve3(const double A[3][3], const double m[3], double x[3])
{
  const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
    A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
    A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  const double scale = A[0][0] + A[1][1] + A[2][2];
  if (!(std::fabs(det) > 1e-14 * scale * scale * scale))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    double B[3][3];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        B[r][c] = (c == k) ? m[r] : A[r][c];
      }
    }
    x[k] = (B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) -
             B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
             B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0])) /
      det;
  }
  return true;
}

/**
 * Voronoi (mixed) areas of the three corners of a triangle, Meyer et al. as in
 * Rusinkiewicz's compute_pointareas: the circumcentric split for acute triangles, and
 * for obtuse ones a split that gives the obtuse corner half the area.
 */
void CornerAreas(const V3 e[3], double c[3])
{
  const double area = 0.5 * Norm(Cross(e[0], e[1]));
  const double l2[3] = { Dot(e[0], e[0]), Dot(e[1], e[1]), Dot(e[2], e[2]) };
  const double ew[3] = { l2[0] * (l2[1] + l2[2] - l2[0]), l2[1] * (l2[2] + l2[0] - l2[1]),
    l2[2] * (l2[0] + l2[1] - l2[2]) };
  if (ew[0] <= 0.0)
  {
    c[1] = -0.25 * l2[2] * area / Dot(e[0], e[2]);
    c[2] = -0.25 * l2[1] * area / Dot(e[0], e[1]);
    c[0] = area - c[1] - c[2];
  }
  else if (ew[1] <= 0.0)
  {
    c[2] = -0.25 * l2[0] * area / Dot(e[1], e[0]);
    c[0] = -0.25 * l2[2] * area / Dot(e[1], e[2]);
    c[1] = area - c[2] - c[0];
  }
  else if (ew[2] <= 0.0)
  {
    c[0] = -0.25 * l2[1] * area / Dot(e[2], e[1]);
    c[1] = -0.25 * l2[0] * area / Dot(e[2], e[0]);
    c[2] = area - c[0] - c[1];
  }
  else
  {
    const double s = 0.5 * area / (ew[0] + ew[1] + ew[2]);
    for (int j = 0; j < 3; ++j)
    {
      c[j] = s * (ew[(j + 1) % 3] + ew[(j + 2) % 3]);
    }
  }
  for (int j = 0; j < 3; ++j)
  {
    if (!(c[j] > 0.0) || !std::isfinite(c[j]))
    {
      c[j] = area / 3.0; // right angles and round-off: fall back to the barycentric split
    }
  }
}

/// Angle reduced to [-period/2, period/2).
inline double Reduce(double a, double period)
{
  return a - period * std::floor(a / period + 0.5);
}

/**
 * The edges of a triangle mesh as sorted neighbour lists per point (compressed rows),
 * with the number of triangles on each edge: built by counting, without sorting the
 * whole edge list or allocating per point.
 */
struct VertexGraph
{
  std::vector<vtkIdType> Start;     // neighbours of point i: Start[i] .. Start[i + 1] - 1
  std::vector<vtkIdType> Neighbour; // sorted by id
  std::vector<int> Triangles;       // triangles on each edge (both directions)

  VertexGraph(vtkIdType nPts, const std::vector<std::array<vtkIdType, 3>>& tris)
    : Start(static_cast<std::size_t>(nPts) + 1, 0)
  {
    std::vector<vtkIdType> fill(static_cast<std::size_t>(nPts) + 1, 0);
    for (const auto& t : tris)
    {
      for (int j = 0; j < 3; ++j)
      {
        fill[t[j] + 1] += 2; // each triangle gives a point two edges
      }
    }
    for (vtkIdType i = 0; i < nPts; ++i)
    {
      fill[i + 1] += fill[i];
    }
    std::vector<vtkIdType> all(static_cast<std::size_t>(fill[nPts]));
    std::vector<vtkIdType> at(fill.begin(), fill.end() - 1);
    for (const auto& t : tris)
    {
      for (int j = 0; j < 3; ++j)
      {
        const vtkIdType a = t[j];
        all[at[a]++] = t[(j + 1) % 3];
        all[at[a]++] = t[(j + 2) % 3];
      }
    }
    this->Neighbour.reserve(all.size() / 2 + 16);
    this->Triangles.reserve(all.size() / 2 + 16);
    for (vtkIdType i = 0; i < nPts; ++i)
    {
      auto first = all.begin() + fill[i];
      auto last = all.begin() + fill[i + 1];
      std::sort(first, last);
      for (auto k = first; k != last;)
      {
        auto end = k + 1;
        while (end != last && *end == *k)
        {
          ++end;
        }
        this->Neighbour.push_back(*k);
        this->Triangles.push_back(static_cast<int>(end - k));
        k = end;
      }
      this->Start[i + 1] = static_cast<vtkIdType>(this->Neighbour.size());
    }
  }

  /// the position of the edge (a, b) in a's list
  vtkIdType Find(vtkIdType a, vtkIdType b) const
  {
    for (vtkIdType k = this->Start[a]; k < this->Start[a + 1]; ++k)
    {
      if (this->Neighbour[k] == b)
      {
        return k;
      }
    }
    return -1;
  }
};

/// (c + i s)^n / |c + i s|^n: e^{i n phi} for the angle phi of (c, s), without trigonometry
inline std::complex<double> UnitPower(double c, double s, int n)
{
  const double l = std::sqrt(c * c + s * s);
  if (!(l > 0.0))
  {
    return std::complex<double>(1.0, 0.0);
  }
  const std::complex<double> z(c / l, s / l);
  const std::complex<double> z2 = z * z;
  return n == 4 ? z2 * z2 : z2;
}

/**
 * The global field of the header, of symmetry n: per defined point a complex
 * z = e^{i n theta} (theta in the point's frame (U, V)) from one Hermitian system;
 * each direction becomes the member of the solved field nearest to the point's
 * principal direction (the maximum one, or for a line field the one of larger |k|).
 * False when the factorisation fails; `residual` is |A z - b| / |b|.
 */
bool SolveField(const std::vector<V3>& P, const std::vector<V3>& N, const std::vector<V3>& U,
  const std::vector<V3>& V, const std::vector<double>& area, const std::vector<double>& k1,
  const std::vector<double>& k2, const std::vector<char>& defined,
  const std::vector<std::array<vtkIdType, 3>>& tris, const VertexGraph& graph, int symmetry,
  double length, std::vector<V3>& D, double& residual)
{
  using Complex = std::complex<double>;
  const double order = symmetry;
  const vtkIdType nPts = static_cast<vtkIdType>(P.size());
  std::vector<vtkIdType> index(static_cast<std::size_t>(nPts), -1);
  vtkIdType n = 0;
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    if (defined[i])
    {
      index[i] = n++;
    }
  }
  if (n == 0)
  {
    return true;
  }
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
  std::vector<double> theta(static_cast<std::size_t>(nPts), 0.0);
  std::vector<double> diagonal(static_cast<std::size_t>(n), 0.0);
  const double scale = order * order / (length * length);
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    if (!defined[i])
    {
      continue;
    }
    theta[i] = std::atan2(Dot(D[i], V[i]), Dot(D[i], U[i]));
    // a cross field needs k1 != k2, a line field along the larger |k| needs |k1| != |k2|
    double dk = (k1[i] - k2[i]) * length;
    if (symmetry == 2)
    {
      dk = (std::fabs(k1[i]) - std::fabs(k2[i])) * length;
      if (dk < 0.0)
      {
        theta[i] += 0.5 * Pi; // the minimum direction bends more
      }
    }
    const double strength = std::fabs(dk) / (1.0 + std::fabs(dk));
    const double a = scale * area[i];
    const vtkIdType r = index[i];
    diagonal[r] = a * (strength + RegularizationWeight);
    rhs[r] = a * strength * std::polar(1.0, order * theta[i]);
  }
  // cotangent weights per edge (half of each positive cotangent of the triangles on it)
  std::vector<double> weight(graph.Neighbour.size(), 0.0);
  for (const auto& f : tris)
  {
    if (!defined[f[0]] || !defined[f[1]] || !defined[f[2]])
    {
      continue;
    }
    for (int j = 0; j < 3; ++j)
    {
      const vtkIdType a = f[(j + 1) % 3];
      const vtkIdType b = f[(j + 2) % 3];
      const V3 ea = P[a] - P[f[j]];
      const V3 eb = P[b] - P[f[j]];
      const double cotangent = Dot(ea, eb) / Norm(Cross(ea, eb));
      // obtuse corners would give negative weights: dropped, the system stays definite
      const double w = 0.5 * std::max(0.0, cotangent);
      if (!(w > 0.0) || !std::isfinite(w))
      {
        continue;
      }
      weight[graph.Find(a, b)] += w;
      weight[graph.Find(b, a)] += w;
    }
  }
  // the matrix column by column (rows in increasing order: the index follows the point
  // ids): -w e^{i n phi} in row a, column b, phi the angle of b's frame turned into a's
  // tangent plane, measured in a's frame (its conjugate in row b, column a, is the same
  // rotation seen from b); each edge's weight on the diagonals of both ends
  // (written into the matrix's own arrays, sized for every edge and diagonal, instead of
  // staged and copied: 28 MB less memory on the brain at 1 mm)
  Eigen::SparseMatrix<Complex> A(n, n);
  A.resizeNonZeros(static_cast<Eigen::Index>(graph.Neighbour.size()) + n);
  int* outer = A.outerIndexPtr();
  int* inner = A.innerIndexPtr();
  Complex* values = A.valuePtr();
  int size = 0;
  outer[0] = 0;
  for (vtkIdType b = 0; b < nPts; ++b)
  {
    if (!defined[b])
    {
      continue;
    }
    const vtkIdType column = index[b];
    int diagonalAt = -1;
    double sum = diagonal[column];
    for (vtkIdType k = graph.Start[b]; k < graph.Start[b + 1]; ++k)
    {
      const vtkIdType a = graph.Neighbour[k];
      if (diagonalAt < 0 && a > b)
      {
        diagonalAt = size;
        inner[size++] = static_cast<int>(column);
      }
      const double w = weight[k];
      if (!defined[a] || !(w > 0.0))
      {
        continue;
      }
      sum += (1.0 + RelativeShift) * w;
      const V3 t = TurnToPlane(U[b], N[b], N[a]);
      inner[size] = static_cast<int>(index[a]);
      values[size++] = -w * UnitPower(Dot(t, U[a]), Dot(t, V[a]), symmetry);
    }
    if (diagonalAt < 0)
    {
      diagonalAt = size;
      inner[size++] = static_cast<int>(column);
    }
    values[diagonalAt] = Complex(sum, 0.0);
    outer[column + 1] = size;
  }
  A.resizeNonZeros(size);
  const vtkHatchingSparse::CallingThreadOnly threads;
  const vtkHatchingSparse::LargeBlocksOnHugePages pages;
  vtkHatchingSparse::Cholesky<Complex> solver;
  vtkHatchingSparse::Quiet(solver);
  solver.analyzePattern(A);
  solver.factorize(A);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  const Eigen::VectorXcd z = solver.solve(rhs);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  residual = (A * z - rhs).norm() / std::max(1e-300, rhs.norm());
  const double step = 2.0 * Pi / order;
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    if (!defined[i])
    {
      continue;
    }
    const Complex zi = z[index[i]];
    if (!(std::abs(zi) > 0.0) || !std::isfinite(zi.real()) || !std::isfinite(zi.imag()))
    {
      continue; // no information reached this point: the raw direction stays
    }
    double a = std::arg(zi) / order;
    a += step * std::floor((theta[i] - a) / step + 0.5); // the member nearest the maximum
    const V3 d = Normalized(std::cos(a) * U[i] + std::sin(a) * V[i]);
    if (Norm(d) > 0.5)
    {
      D[i] = d;
    }
  }
  return true;
}

const char* ChooseName(vtkPrincipalCurvatureDirections* self, const char* name, const char* def)
{
  if (name && *name)
  {
    return name;
  }
  vtkWarningWithObjectMacro(
    self, "An output array name is empty or null; the default \"" << def << "\" is used.");
  return def;
}

vtkSmartPointer<vtkFloatArray> MakeArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  array->Fill(0.0);
  return array;
}
}

//------------------------------------------------------------------------------
vtkPrincipalCurvatureDirections::vtkPrincipalCurvatureDirections()
{
  this->SetMaxCurvatureDirectionArrayName(DefaultMaxDirectionName);
  this->SetMinCurvatureDirectionArrayName(DefaultMinDirectionName);
  this->SetMaxCurvatureArrayName(DefaultMaxCurvatureName);
  this->SetMinCurvatureArrayName(DefaultMinCurvatureName);
  this->SetAnisotropyArrayName(DefaultAnisotropyName);
}

//------------------------------------------------------------------------------
vtkPrincipalCurvatureDirections::~vtkPrincipalCurvatureDirections()
{
  this->SetMaxCurvatureDirectionArrayName(nullptr);
  this->SetMinCurvatureDirectionArrayName(nullptr);
  this->SetMaxCurvatureArrayName(nullptr);
  this->SetMinCurvatureArrayName(nullptr);
  this->SetAnisotropyArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkPrincipalCurvatureDirections::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output poly data.");
    return 0;
  }
  output->ShallowCopy(input);

  this->NumberOfTriangles = 0;
  this->NumberOfDegenerateTriangles = 0;
  this->NumberOfInvalidTriangles = 0;
  this->NumberOfInvalidPoints = 0;
  this->NumberOfNonManifoldEdges = 0;
  this->NumberOfUndefinedPoints = 0;
  this->NumberOfSingularities = 0;
  this->UsedSmoothingLength = 0.0;

  const vtkIdType nPts = input->GetNumberOfPoints();
  auto maxDir = MakeArray(
    ChooseName(this, this->MaxCurvatureDirectionArrayName, DefaultMaxDirectionName), 3, nPts);
  auto minDir = MakeArray(
    ChooseName(this, this->MinCurvatureDirectionArrayName, DefaultMinDirectionName), 3, nPts);
  auto maxK =
    MakeArray(ChooseName(this, this->MaxCurvatureArrayName, DefaultMaxCurvatureName), 1, nPts);
  auto minK =
    MakeArray(ChooseName(this, this->MinCurvatureArrayName, DefaultMinCurvatureName), 1, nPts);
  auto aniso =
    MakeArray(ChooseName(this, this->AnisotropyArrayName, DefaultAnisotropyName), 1, nPts);
  vtkPointData* outPD = output->GetPointData();
  outPD->AddArray(maxDir);
  outPD->AddArray(minDir);
  outPD->AddArray(maxK);
  outPD->AddArray(minK);
  outPD->AddArray(aniso);

  if (nPts == 0)
  {
    vtkWarningMacro("The input is empty (no points); the curvature arrays are empty.");
    return 1;
  }

  // points; non-finite ones are marked and the triangles using them skipped
  std::vector<V3> P(static_cast<std::size_t>(nPts));
  std::vector<char> pointOk(static_cast<std::size_t>(nPts), 1);
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    P[i] = V3(p[0], p[1], p[2]);
    if (!Finite(P[i]))
    {
      pointOk[i] = 0;
      ++this->NumberOfInvalidPoints;
    }
  }
  if (this->NumberOfInvalidPoints > 0)
  {
    vtkWarningMacro(<< this->NumberOfInvalidPoints
                    << " points have non-finite (NaN or infinite) coordinates; the triangles "
                       "using them are skipped and their curvature arrays are zero.");
  }

  // triangles: polygons as fans, strips split
  std::vector<std::array<vtkIdType, 3>> tris;
  tris.reserve(static_cast<std::size_t>(input->GetNumberOfPolys()));
  vtkIdType smallPolys = 0;
  vtkIdType badIds = 0;
  auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c)
  {
    if (a < 0 || b < 0 || c < 0 || a >= nPts || b >= nPts || c >= nPts)
    {
      ++badIds;
      ++this->NumberOfInvalidTriangles;
      return;
    }
    if (!pointOk[a] || !pointOk[b] || !pointOk[c])
    {
      ++this->NumberOfInvalidTriangles;
      return;
    }
    const V3 e1 = P[b] - P[a];
    const V3 e2 = P[c] - P[a];
    const V3 e3 = P[c] - P[b];
    const double longest = std::max(Dot(e1, e1), std::max(Dot(e2, e2), Dot(e3, e3)));
    const double area2 = Norm(Cross(e1, e2));
    if (a == b || b == c || a == c || !(longest > 0.0) || !(area2 > 1e-12 * longest))
    {
      ++this->NumberOfDegenerateTriangles;
      return;
    }
    std::array<vtkIdType, 3> t = { { a, b, c } };
    tris.push_back(t);
  };
  vtkNew<vtkIdList> ids;
  if (vtkCellArray* polys = input->GetPolys())
  {
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      polys->GetCellAtId(c, ids);
      const vtkIdType n = ids->GetNumberOfIds();
      if (n < 3)
      {
        ++smallPolys;
        continue;
      }
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        addTriangle(ids->GetId(0), ids->GetId(k), ids->GetId(k + 1));
      }
    }
  }
  if (vtkCellArray* strips = input->GetStrips())
  {
    for (vtkIdType c = 0; c < strips->GetNumberOfCells(); ++c)
    {
      strips->GetCellAtId(c, ids);
      for (vtkIdType k = 0; k + 2 < ids->GetNumberOfIds(); ++k)
      {
        if (k % 2 == 0)
        {
          addTriangle(ids->GetId(k), ids->GetId(k + 1), ids->GetId(k + 2));
        }
        else
        {
          addTriangle(ids->GetId(k + 1), ids->GetId(k), ids->GetId(k + 2));
        }
      }
    }
  }
  const vtkIdType others = input->GetNumberOfVerts() + input->GetNumberOfLines() + smallPolys;
  if (others > 0)
  {
    vtkWarningMacro(<< others
                    << " vertex, line or polygon cells with fewer than three points are passed "
                       "through without curvature.");
  }
  if (this->NumberOfDegenerateTriangles > 0)
  {
    vtkWarningMacro(<< this->NumberOfDegenerateTriangles
                    << " degenerate triangles (zero area or a repeated point) are skipped.");
  }
  if (badIds > 0)
  {
    vtkWarningMacro(<< badIds << " triangles refer to points that do not exist and are skipped.");
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(tris.size());
  if (tris.empty())
  {
    this->NumberOfUndefinedPoints = nPts;
    vtkWarningMacro("The input has no usable triangles; principal directions and curvatures are "
                    "undefined and set to zero.");
    return 1;
  }

  // edges: manifoldness, neighbours, mean length
  const VertexGraph graph(nPts, tris);
  double edgeLengthSum = 0.0;
  vtkIdType edgeCount = 0;
  for (vtkIdType a = 0; a < nPts; ++a)
  {
    for (vtkIdType k = graph.Start[a]; k < graph.Start[a + 1]; ++k)
    {
      const vtkIdType b = graph.Neighbour[k];
      if (b < a)
      {
        continue; // each edge once
      }
      if (graph.Triangles[k] > 2)
      {
        ++this->NumberOfNonManifoldEdges;
      }
      edgeLengthSum += Norm(P[b] - P[a]);
      ++edgeCount;
    }
  }
  if (this->NumberOfNonManifoldEdges > 0)
  {
    vtkWarningMacro(<< this->NumberOfNonManifoldEdges
                    << " non-manifold edges (shared by more than two triangles); curvature near "
                       "them is unreliable.");
  }
  const double meanEdge = edgeLengthSum / static_cast<double>(edgeCount);
  // curvature below this is flat: 1e-6 of a bend of one radian per edge
  const double eps = 1e-6 / meanEdge;

  // vertex normals: the input's where valid, else weighted face normals
  std::vector<V3> N(static_cast<std::size_t>(nPts));
  const bool maxWeights = this->NormalWeighting == MaxWeights;
  for (const auto& t : tris)
  {
    const V3 fn = Cross(P[t[1]] - P[t[0]], P[t[2]] - P[t[0]]); // length: twice the area
    for (int j = 0; j < 3; ++j)
    {
      if (maxWeights)
      {
        // Max 1999: |e1 x e2| / (|e1|^2 |e2|^2) at the corner, exact on a sphere
        const V3 e1 = P[t[(j + 1) % 3]] - P[t[j]];
        const V3 e2 = P[t[(j + 2) % 3]] - P[t[j]];
        N[t[j]] += (1.0 / (Dot(e1, e1) * Dot(e2, e2))) * fn;
      }
      else
      {
        N[t[j]] += fn;
      }
    }
  }
  vtkDataArray* inNormals = input->GetPointData()->GetNormals();
  const bool useInputNormals =
    inNormals && inNormals->GetNumberOfComponents() == 3 && inNormals->GetNumberOfTuples() == nPts;
  vtkIdType badInputNormals = 0;
  std::vector<char> used(static_cast<std::size_t>(nPts), 0);
  for (const auto& t : tris)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    V3 n = Normalized(N[i]);
    if (useInputNormals && used[i])
    {
      double in[3];
      inNormals->GetTuple(i, in);
      const V3 given = Normalized(V3(in[0], in[1], in[2]));
      if (Norm(given) > 0.5)
      {
        n = given;
      }
      else
      {
        ++badInputNormals;
      }
    }
    N[i] = n;
  }
  if (badInputNormals > 0)
  {
    vtkWarningMacro(<< badInputNormals
                    << " input normals are zero or not finite; computed normals are used there.");
  }
  std::vector<char> normalOk(static_cast<std::size_t>(nPts), 0);
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    normalOk[i] = used[i] && Norm(N[i]) > 0.5;
  }

  // per-vertex tangent frames (U, V, N), U from an edge
  std::vector<V3> U(static_cast<std::size_t>(nPts));
  std::vector<V3> V(static_cast<std::size_t>(nPts));
  for (const auto& t : tris)
  {
    for (int j = 0; j < 3; ++j)
    {
      U[t[j]] = P[t[(j + 1) % 3]] - P[t[j]];
    }
  }
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    if (!normalOk[i])
    {
      continue;
    }
    U[i] = Normalized(Cross(U[i], N[i]));
    if (Norm(U[i]) < 0.5)
    {
      U[i] = AnyPerpendicular(N[i]);
    }
    V[i] = Cross(N[i], U[i]);
  }

  // per face: second fundamental form by least squares on the normal differences along
  // the edges, accumulated to the corners in their frames with Voronoi-area weights
  std::vector<double> K11(static_cast<std::size_t>(nPts), 0.0);
  std::vector<double> K12(static_cast<std::size_t>(nPts), 0.0);
  std::vector<double> K22(static_cast<std::size_t>(nPts), 0.0);
  std::vector<double> W(static_cast<std::size_t>(nPts), 0.0);
  for (const auto& f : tris)
  {
    if (!normalOk[f[0]] || !normalOk[f[1]] || !normalOk[f[2]])
    {
      continue;
    }
    const V3 e[3] = { P[f[2]] - P[f[1]], P[f[0]] - P[f[2]], P[f[1]] - P[f[0]] };
    const V3 t = Normalized(e[0]);
    V3 fn = Normalized(Cross(e[0], e[1]));
    if (Dot(fn, N[f[0]] + N[f[1]] + N[f[2]]) < 0.0)
    {
      fn = -fn; // winding against the normals: use the normals' side
    }
    const V3 b = Cross(fn, t);
    double A[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
    double m[3] = { 0, 0, 0 };
    for (int j = 0; j < 3; ++j)
    {
      const double u = Dot(e[j], t);
      const double v = Dot(e[j], b);
      A[0][0] += u * u;
      A[0][1] += u * v;
      A[2][2] += v * v;
      const V3 dn = N[f[(j + 2) % 3]] - N[f[(j + 1) % 3]];
      const double dnu = Dot(dn, t);
      const double dnv = Dot(dn, b);
      m[0] += dnu * u;
      m[1] += dnu * v + dnv * u;
      m[2] += dnv * v;
    }
    A[1][1] = A[0][0] + A[2][2];
    A[1][2] = A[2][1] = A[1][0] = A[0][1];
    double x[3];
    if (!Solve3(A, m, x))
    {
      continue;
    }
    double corner[3];
    CornerAreas(e, corner);
    for (int j = 0; j < 3; ++j)
    {
      const vtkIdType i = f[j];
      double ku, kuv, kv;
      ProjectForm(t, b, x[0], x[1], x[2], U[i], V[i], ku, kuv, kv);
      K11[i] += corner[j] * ku;
      K12[i] += corner[j] * kuv;
      K22[i] += corner[j] * kv;
      W[i] += corner[j];
    }
  }

  // per vertex: eigen-decomposition of the 2x2 form (Jacobi rotation), k1 >= k2
  std::vector<V3> D(static_cast<std::size_t>(nPts)); // max direction
  std::vector<double> k1(static_cast<std::size_t>(nPts), 0.0);
  std::vector<double> k2(static_cast<std::size_t>(nPts), 0.0);
  std::vector<double> A(static_cast<std::size_t>(nPts), 0.0);
  std::vector<char> defined(static_cast<std::size_t>(nPts), 0);
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    if (!normalOk[i] || !(W[i] > 0.0))
    {
      continue;
    }
    const double ku = K11[i] / W[i];
    const double kuv = K12[i] / W[i];
    const double kv = K22[i] / W[i];
    double c = 1.0, s = 0.0, tt = 0.0;
    if (kuv != 0.0)
    {
      const double h = 0.5 * (kv - ku) / kuv;
      tt = (h < 0.0) ? 1.0 / (h - std::sqrt(1.0 + h * h)) : 1.0 / (h + std::sqrt(1.0 + h * h));
      c = 1.0 / std::sqrt(1.0 + tt * tt);
      s = tt * c;
    }
    double a = ku - tt * kuv;
    double bb = kv + tt * kuv;
    V3 d = c * U[i] - s * V[i];
    if (a < bb)
    {
      std::swap(a, bb);
      d = s * U[i] + c * V[i];
    }
    d = Normalized(d);
    if (!std::isfinite(a) || !std::isfinite(bb) || Norm(d) < 0.5)
    {
      continue;
    }
    k1[i] = a;
    k2[i] = bb;
    A[i] = std::fabs(a - bb) / (std::fabs(a) + std::fabs(bb) + eps);
    D[i] = d;
    defined[i] = 1;
  }

  // smoothing of the line field: tensor average of d d^T in each tangent plane
  if (this->FieldSmoothing == LocalSmoothing)
  {
    std::vector<V3> next(D);
    for (int it = 0; it < this->SmoothingIterations; ++it)
    {
      for (vtkIdType i = 0; i < nPts; ++i)
      {
        if (!defined[i])
        {
          continue;
        }
        const V3 e1 = D[i];
        const V3 e2 = Cross(N[i], e1);
        double sxx = 0.0, sxy = 0.0, syy = 0.0;
        auto add = [&](vtkIdType j)
        {
          const double w = A[j] + AnisotropyWeightFloor;
          // the neighbour's direction turned into this tangent plane by the smallest
          // rotation that takes its normal to this one (no foreshortening, as a projection
          // would give)
          const V3 d = TurnToPlane(D[j], N[j], N[i]);
          const double a = Dot(d, e1);
          const double b = Dot(d, e2);
          sxx += w * a * a;
          sxy += w * a * b;
          syy += w * b * b;
        };
        add(i);
        for (vtkIdType k = graph.Start[i]; k < graph.Start[i + 1]; ++k)
        {
          const vtkIdType j = graph.Neighbour[k];
          if (defined[j])
          {
            add(j);
          }
        }
        if (!(sxx + syy > 0.0))
        {
          continue;
        }
        const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
        const V3 d = Normalized(std::cos(theta) * e1 + std::sin(theta) * e2);
        if (Norm(d) > 0.5)
        {
          next[i] = d;
        }
      }
      D.swap(next);
      next = D;
    }
  }

  // the global field: one sparse Hermitian system (see the header)
  if (this->FieldSmoothing == GlobalSmoothing)
  {
    const double length =
      this->SmoothingLength > 0.0 ? this->SmoothingLength : AutomaticLengthEdges * meanEdge;
    this->UsedSmoothingLength = length;
    double residual = 0.0;
    if (!SolveField(
          P, N, U, V, W, k1, k2, defined, tris, graph, this->FieldSymmetry, length, D, residual))
    {
      vtkWarningMacro("The cross field could not be solved (the system is not positive "
                      "definite); the unsmoothed principal directions are kept.");
    }
    else if (!(residual < 1e-6))
    {
      vtkWarningMacro("The direction field is inaccurate (relative residual " << residual << ").");
    }
  }

  // singular triangles: where the field, as a field of its symmetry, turns around
  const int symmetry = this->FieldSmoothing == GlobalSmoothing ? this->FieldSymmetry : 2;
  const double period = 2.0 * Pi / symmetry;
  for (const auto& f : tris)
  {
    if (!defined[f[0]] || !defined[f[1]] || !defined[f[2]])
    {
      continue;
    }
    const V3 fn = Normalized(Cross(P[f[1]] - P[f[0]], P[f[2]] - P[f[0]]));
    const V3 x = Normalized(P[f[1]] - P[f[0]]);
    const V3 y = Cross(fn, x);
    double angle[3];
    for (int j = 0; j < 3; ++j)
    {
      angle[j] = std::atan2(Dot(D[f[j]], y), Dot(D[f[j]], x));
    }
    const double turn = Reduce(angle[1] - angle[0], period) + Reduce(angle[2] - angle[1], period) +
      Reduce(angle[0] - angle[2], period);
    if (std::fabs(turn) > 0.5 * period)
    {
      ++this->NumberOfSingularities;
    }
  }
  vtkNew<vtkIdTypeArray> singularities;
  singularities->SetName(SingularitiesName);
  singularities->SetNumberOfTuples(1);
  singularities->SetValue(0, this->NumberOfSingularities);
  output->GetFieldData()->AddArray(singularities);
  vtkNew<vtkIntArray> symmetryArray;
  symmetryArray->SetName(SymmetryName);
  symmetryArray->SetNumberOfTuples(1);
  symmetryArray->SetValue(0, symmetry);
  output->GetFieldData()->AddArray(symmetryArray);

  // output
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    if (!defined[i])
    {
      ++this->NumberOfUndefinedPoints;
      continue;
    }
    const V3 d1 = D[i];
    const V3 d2 = Normalized(Cross(N[i], d1));
    const float t1[3] = { static_cast<float>(d1.x), static_cast<float>(d1.y),
      static_cast<float>(d1.z) };
    const float t2[3] = { static_cast<float>(d2.x), static_cast<float>(d2.y),
      static_cast<float>(d2.z) };
    maxDir->SetTypedTuple(i, t1);
    minDir->SetTypedTuple(i, t2);
    maxK->SetValue(i, static_cast<float>(k1[i]));
    minK->SetValue(i, static_cast<float>(k2[i]));
    aniso->SetValue(i, static_cast<float>(A[i]));
  }
  const vtkIdType isolated = this->NumberOfUndefinedPoints - this->NumberOfInvalidPoints;
  if (isolated > 0 &&
    (this->NumberOfDegenerateTriangles > 0 || this->NumberOfInvalidPoints > 0 ||
      this->NumberOfNonManifoldEdges > 0 || others > 0))
  {
    vtkWarningMacro(<< this->NumberOfUndefinedPoints
                    << " points have no curvature estimate; their arrays are zero.");
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPrincipalCurvatureDirections::SetFieldSymmetry(int symmetry)
{
  if (symmetry != LineField && symmetry != CrossField)
  {
    vtkErrorMacro("FieldSymmetry " << symmetry
                                   << " is neither 2 (a line field) nor 4 (a cross "
                                      "field); it stays "
                                   << this->FieldSymmetry << ".");
    return;
  }
  if (this->FieldSymmetry != symmetry)
  {
    this->FieldSymmetry = symmetry;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPrincipalCurvatureDirections::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto name = [](const char* s) { return s ? s : "(none)"; };
  os << indent << "Sparse factorisation: " << vtkHatchingSparse::CholeskyName() << "\n";
  os << indent
     << "FieldSmoothing: " << (this->FieldSmoothing == GlobalSmoothing ? "Global" : "Local")
     << "\n";
  os << indent << "FieldSymmetry: " << this->FieldSymmetry << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "UsedSmoothingLength: " << this->UsedSmoothingLength << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "NormalWeighting: " << (this->NormalWeighting == MaxWeights ? "Max" : "Area")
     << "\n";
  os << indent << "MaxCurvatureDirectionArrayName: " << name(this->MaxCurvatureDirectionArrayName)
     << "\n";
  os << indent << "MinCurvatureDirectionArrayName: " << name(this->MinCurvatureDirectionArrayName)
     << "\n";
  os << indent << "MaxCurvatureArrayName: " << name(this->MaxCurvatureArrayName) << "\n";
  os << indent << "MinCurvatureArrayName: " << name(this->MinCurvatureArrayName) << "\n";
  os << indent << "AnisotropyArrayName: " << name(this->AnisotropyArrayName) << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "NumberOfDegenerateTriangles: " << this->NumberOfDegenerateTriangles << "\n";
  os << indent << "NumberOfInvalidTriangles: " << this->NumberOfInvalidTriangles << "\n";
  os << indent << "NumberOfInvalidPoints: " << this->NumberOfInvalidPoints << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "NumberOfUndefinedPoints: " << this->NumberOfUndefinedPoints << "\n";
  os << indent << "NumberOfSingularities: " << this->NumberOfSingularities << "\n";
}
