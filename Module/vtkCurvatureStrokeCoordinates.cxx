// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvatureStrokeCoordinates.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <queue>
#include <vector>

vtkStandardNewMacro(vtkCurvatureStrokeCoordinates);

namespace
{
struct V3
{
  double x = 0.0, y = 0.0, z = 0.0;
  V3() = default;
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
inline V3 operator*(double s, const V3& a)
{
  return V3(s * a.x, s * a.y, s * a.z);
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
inline V3 Normalized(const V3& a)
{
  const double l = Norm(a);
  return (l > 0.0 && std::isfinite(l)) ? (1.0 / l) * a : V3();
}

/// Union-find over triangle corners.
struct Corners
{
  std::vector<vtkIdType> Parent;
  explicit Corners(vtkIdType n)
    : Parent(static_cast<std::size_t>(n))
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  vtkIdType Find(vtkIdType c)
  {
    while (this->Parent[c] != c)
    {
      this->Parent[c] = this->Parent[this->Parent[c]];
      c = this->Parent[c];
    }
    return c;
  }
  void Join(vtkIdType a, vtkIdType b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

/// Symmetric sparse matrix in compressed rows.
struct Sparse
{
  std::vector<vtkIdType> Start; // n + 1
  std::vector<vtkIdType> Column;
  std::vector<double> Value;
  std::vector<double> Diagonal;

  void Multiply(const std::vector<double>& x, std::vector<double>& y) const
  {
    const std::size_t n = this->Diagonal.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      double s = this->Diagonal[i] * x[i];
      for (vtkIdType k = this->Start[i]; k < this->Start[i + 1]; ++k)
      {
        s += this->Value[k] * x[this->Column[k]];
      }
      y[i] = s;
    }
  }
};

/// Jacobi-preconditioned conjugate gradients from the given x (same size as b);
/// returns the iterations used, `residual` relative to |b|.
int SolveCG(const Sparse& A, const std::vector<double>& b, std::vector<double>& x, int maxIter,
  double tolerance, double& residual)
{
  const std::size_t n = b.size();
  std::vector<double> r(n);
  std::vector<double> z(n), p(n), q(n);
  const double bnorm = std::sqrt(std::inner_product(b.begin(), b.end(), b.begin(), 0.0));
  residual = 0.0;
  if (!(bnorm > 0.0))
  {
    x.assign(n, 0.0);
    return 0;
  }
  A.Multiply(x, q);
  for (std::size_t i = 0; i < n; ++i)
  {
    r[i] = b[i] - q[i];
  }
  residual = std::sqrt(std::inner_product(r.begin(), r.end(), r.begin(), 0.0)) / bnorm;
  if (residual < tolerance)
  {
    return 0;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    z[i] = r[i] / A.Diagonal[i];
  }
  p = z;
  double rz = std::inner_product(r.begin(), r.end(), z.begin(), 0.0);
  int it = 0;
  while (it < maxIter)
  {
    A.Multiply(p, q);
    const double pq = std::inner_product(p.begin(), p.end(), q.begin(), 0.0);
    if (!(pq > 0.0))
    {
      break;
    }
    const double alpha = rz / pq;
    for (std::size_t i = 0; i < n; ++i)
    {
      x[i] += alpha * p[i];
      r[i] -= alpha * q[i];
    }
    ++it;
    residual = std::sqrt(std::inner_product(r.begin(), r.end(), r.begin(), 0.0)) / bnorm;
    if (residual < tolerance)
    {
      break;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      z[i] = r[i] / A.Diagonal[i];
    }
    const double rzNext = std::inner_product(r.begin(), r.end(), z.begin(), 0.0);
    const double beta = rzNext / rz;
    rz = rzNext;
    for (std::size_t i = 0; i < n; ++i)
    {
      p[i] = z[i] + beta * p[i];
    }
  }
  return it;
}

/// Triangles of lower shape quality are fitted on their edges (see RequestData).
const double SliverQuality = 0.1;

struct Entry
{
  vtkIdType Row, Column;
  double Value;
};

/// Compressed rows from unsorted off-diagonal entries (summed) and a diagonal; rows
/// with a zero diagonal (points no triangle uses) get 1, so their value stays 0.
Sparse Assemble(std::vector<Entry>& entries, std::vector<double>& diagonal, vtkIdType n)
{
  std::sort(entries.begin(), entries.end(),
    [](const Entry& a, const Entry& b)
    { return a.Row < b.Row || (a.Row == b.Row && a.Column < b.Column); });
  Sparse A;
  A.Start.assign(static_cast<std::size_t>(n + 1), 0);
  for (std::size_t k = 0; k < entries.size();)
  {
    double sum = 0.0;
    std::size_t end = k;
    while (end < entries.size() && entries[end].Row == entries[k].Row &&
      entries[end].Column == entries[k].Column)
    {
      sum += entries[end].Value;
      ++end;
    }
    A.Column.push_back(entries[k].Column);
    A.Value.push_back(sum);
    ++A.Start[entries[k].Row + 1];
    k = end;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    A.Start[i + 1] += A.Start[i];
    if (!(diagonal[i] > 0.0))
    {
      diagonal[i] = 1.0;
    }
  }
  A.Diagonal.swap(diagonal);
  return A;
}

struct Edge
{
  vtkIdType A, B; // points, A < B
  vtkIdType Face; // triangle
  int Local;      // corner of the triangle at which the edge starts
};

struct InteriorEdge
{
  vtkIdType A, B;
  vtkIdType Face[2];
  bool Tree = false;   // crossed by the spanning tree of triangles
  bool Forced = false; // the field's sign disagrees across it
  bool Cut = true;     // the mesh is cut here
};
}

//------------------------------------------------------------------------------
vtkCurvatureStrokeCoordinates::vtkCurvatureStrokeCoordinates()
{
  this->SetDirectionArrayName("MaxCurvatureDirection");
  this->SetOutputArrayName("CurvatureStrokeCoordinates");
}

//------------------------------------------------------------------------------
vtkCurvatureStrokeCoordinates::~vtkCurvatureStrokeCoordinates()
{
  this->SetDirectionArrayName(nullptr);
  this->SetOutputArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkCurvatureStrokeCoordinates::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output poly data.");
    return 0;
  }
  this->NumberOfTriangles = 0;
  this->NumberOfSeamEdges = 0;
  this->NumberOfSeamPoints = 0;
  this->NumberOfIterations = 0;
  this->Residual = 0.0;

  const vtkIdType nPts = input->GetNumberOfPoints();
  const char* outName = this->OutputArrayName && *this->OutputArrayName
    ? this->OutputArrayName
    : "CurvatureStrokeCoordinates";
  vtkDataArray* dirArray = this->DirectionArrayName
    ? vtkDataArray::SafeDownCast(input->GetPointData()->GetAbstractArray(this->DirectionArrayName))
    : nullptr;
  if (nPts == 0)
  {
    vtkWarningMacro("The input is empty; there is nothing to give stroke coordinates.");
    output->ShallowCopy(input);
    return 1;
  }
  if (!dirArray || dirArray->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro("The input has no 3-component numeric point array '"
      << (this->DirectionArrayName ? this->DirectionArrayName : "(null)")
      << "' of directions (run vtkPrincipalCurvatureDirections first); the output has no '"
      << outName << "' array.");
    output->ShallowCopy(input);
    return 1;
  }

  // points and directions; non-finite ones are unusable
  std::vector<V3> P(static_cast<std::size_t>(nPts));
  std::vector<V3> D(static_cast<std::size_t>(nPts));
  std::vector<char> pointOk(static_cast<std::size_t>(nPts), 1);
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    P[i] = V3(p[0], p[1], p[2]);
    pointOk[i] = std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    double d[3];
    dirArray->GetTuple(i, d);
    D[i] = Normalized(V3(d[0], d[1], d[2])); // zero when undefined
  }

  // triangles, with the input cell each comes from
  std::vector<std::array<vtkIdType, 3>> tris;
  std::vector<vtkIdType> source;
  vtkIdType skipped = 0;
  auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType cell)
  {
    if (a < 0 || b < 0 || c < 0 || a >= nPts || b >= nPts || c >= nPts || a == b || b == c ||
      a == c || !pointOk[a] || !pointOk[b] || !pointOk[c])
    {
      ++skipped;
      return;
    }
    const V3 e1 = P[b] - P[a];
    const V3 e2 = P[c] - P[a];
    const double longest =
      std::max(Dot(e1, e1), std::max(Dot(e2, e2), Dot(P[c] - P[b], P[c] - P[b])));
    if (!(longest > 0.0) || !(Norm(Cross(e1, e2)) > 1e-12 * longest))
    {
      ++skipped;
      return;
    }
    tris.push_back({ { a, b, c } });
    source.push_back(cell);
  };
  const vtkIdType polyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType stripOffset = polyOffset + input->GetNumberOfPolys();
  vtkNew<vtkIdList> ids;
  if (vtkCellArray* polys = input->GetPolys())
  {
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      polys->GetCellAtId(c, ids);
      for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
      {
        addTriangle(ids->GetId(0), ids->GetId(k), ids->GetId(k + 1), polyOffset + c);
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
        const vtkIdType a = ids->GetId(k);
        const vtkIdType b = ids->GetId(k + 1);
        const vtkIdType d = ids->GetId(k + 2);
        if (k % 2 == 0)
        {
          addTriangle(a, b, d, stripOffset + c);
        }
        else
        {
          addTriangle(b, a, d, stripOffset + c);
        }
      }
    }
  }
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() > 0)
  {
    vtkWarningMacro("Vertex and line cells are dropped: stroke coordinates are for surfaces.");
  }
  if (skipped > 0)
  {
    vtkWarningMacro(<< skipped
                    << " degenerate or invalid triangles (zero area, repeated, missing or "
                       "non-finite points) are dropped.");
  }
  const vtkIdType nTris = static_cast<vtkIdType>(tris.size());
  this->NumberOfTriangles = nTris;

  // per triangle: unit normal and the mean direction of its corners in its plane
  std::vector<V3> faceN(static_cast<std::size_t>(nTris));
  std::vector<V3> faceD(static_cast<std::size_t>(nTris));
  for (vtkIdType f = 0; f < nTris; ++f)
  {
    const auto& t = tris[f];
    const V3 n = Normalized(Cross(P[t[1]] - P[t[0]], P[t[2]] - P[t[0]]));
    faceN[f] = n;
    V3 ref;
    V3 sum;
    for (int k = 0; k < 3; ++k)
    {
      const V3& d = D[t[k]];
      if (Norm(d) < 0.5)
      {
        continue;
      }
      if (Norm(ref) < 0.5)
      {
        ref = d;
      }
      sum = sum + (Dot(d, ref) < 0.0 ? -1.0 : 1.0) * d;
    }
    faceD[f] = Normalized(sum - Dot(sum, n) * n);
  }

  // edges: interior (two triangles), boundary (one) or non-manifold (more)
  std::vector<Edge> edges;
  edges.reserve(static_cast<std::size_t>(3 * nTris));
  for (vtkIdType f = 0; f < nTris; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = tris[f][k];
      const vtkIdType b = tris[f][(k + 1) % 3];
      edges.push_back({ std::min(a, b), std::max(a, b), f, k });
    }
  }
  std::sort(edges.begin(), edges.end(),
    [](const Edge& l, const Edge& r)
    { return l.A < r.A || (l.A == r.A && (l.B < r.B || (l.B == r.B && l.Face < r.Face))); });
  std::vector<InteriorEdge> interior;
  std::vector<std::vector<vtkIdType>> faceEdges(static_cast<std::size_t>(nTris));
  // edges of the cut graph that are never removed: boundary and non-manifold edges
  std::vector<int> degree(static_cast<std::size_t>(nPts), 0);
  vtkIdType nonManifold = 0;
  for (std::size_t k = 0; k < edges.size();)
  {
    std::size_t end = k + 1;
    while (end < edges.size() && edges[end].A == edges[k].A && edges[end].B == edges[k].B)
    {
      ++end;
    }
    if (end - k == 2)
    {
      InteriorEdge e;
      e.A = edges[k].A;
      e.B = edges[k].B;
      e.Face[0] = edges[k].Face;
      e.Face[1] = edges[k + 1].Face;
      faceEdges[e.Face[0]].push_back(static_cast<vtkIdType>(interior.size()));
      faceEdges[e.Face[1]].push_back(static_cast<vtkIdType>(interior.size()));
      interior.push_back(e);
    }
    else
    {
      nonManifold += end - k > 2 ? 1 : 0;
      ++degree[edges[k].A];
      ++degree[edges[k].B];
    }
    k = end;
  }
  if (nonManifold > 0)
  {
    vtkWarningMacro(<< nonManifold
                    << " non-manifold edges (shared by more than two triangles): the mesh is "
                       "cut along them.");
  }

  // orient the line field along a spanning tree of the triangles (breadth first); a
  // triangle without a direction passes its parent's reference on
  std::vector<char> visited(static_cast<std::size_t>(nTris), 0);
  std::vector<V3> reference(static_cast<std::size_t>(nTris));
  for (vtkIdType start = 0; start < nTris; ++start)
  {
    if (visited[start])
    {
      continue;
    }
    visited[start] = 1;
    reference[start] = faceD[start];
    std::queue<vtkIdType> queue;
    queue.push(start);
    while (!queue.empty())
    {
      const vtkIdType f = queue.front();
      queue.pop();
      for (vtkIdType ei : faceEdges[f])
      {
        InteriorEdge& e = interior[ei];
        const vtkIdType g = e.Face[0] == f ? e.Face[1] : e.Face[0];
        if (visited[g])
        {
          continue;
        }
        visited[g] = 1;
        e.Tree = true;
        if (Dot(faceD[g], reference[f]) < 0.0)
        {
          faceD[g] = -1.0 * faceD[g];
        }
        reference[g] = Norm(faceD[g]) > 0.5 ? faceD[g] : reference[f];
        queue.push(g);
      }
    }
  }

  // the cut graph: edges the tree does not cross, of which those where the oriented
  // field flips sign must stay; the others are pruned where they dangle
  std::vector<std::vector<vtkIdType>> pointEdges(static_cast<std::size_t>(nPts));
  for (std::size_t k = 0; k < interior.size(); ++k)
  {
    InteriorEdge& e = interior[k];
    e.Cut = !e.Tree;
    if (!e.Cut)
    {
      continue;
    }
    const V3& d0 = faceD[e.Face[0]];
    const V3& d1 = faceD[e.Face[1]];
    e.Forced = Norm(d0) > 0.5 && Norm(d1) > 0.5 && Dot(d0, d1) < 0.0;
    ++degree[e.A];
    ++degree[e.B];
    pointEdges[e.A].push_back(static_cast<vtkIdType>(k));
    pointEdges[e.B].push_back(static_cast<vtkIdType>(k));
  }
  std::queue<vtkIdType> tips;
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    if (degree[i] == 1)
    {
      tips.push(i);
    }
  }
  while (!tips.empty())
  {
    const vtkIdType i = tips.front();
    tips.pop();
    if (degree[i] != 1)
    {
      continue;
    }
    for (vtkIdType ei : pointEdges[i])
    {
      InteriorEdge& e = interior[ei];
      if (e.Cut && !e.Forced)
      {
        e.Cut = false;
        --degree[e.A];
        --degree[e.B];
        const vtkIdType other = e.A == i ? e.B : e.A;
        if (degree[other] == 1)
        {
          tips.push(other);
        }
        break;
      }
    }
  }

  // corners joined across every edge that is not cut; each group becomes a point
  Corners corners(3 * nTris);
  auto cornerOf = [&](vtkIdType f, vtkIdType point)
  {
    const auto& t = tris[f];
    return 3 * f + (t[0] == point ? 0 : (t[1] == point ? 1 : 2));
  };
  for (const InteriorEdge& e : interior)
  {
    if (e.Cut)
    {
      ++this->NumberOfSeamEdges;
      continue;
    }
    corners.Join(cornerOf(e.Face[0], e.A), cornerOf(e.Face[1], e.A));
    corners.Join(cornerOf(e.Face[0], e.B), cornerOf(e.Face[1], e.B));
  }
  std::vector<vtkIdType> groupPoint(static_cast<std::size_t>(3 * nTris), -1);
  std::vector<char> pointTaken(static_cast<std::size_t>(nPts), 0);
  std::vector<vtkIdType> origin; // input point of each added point
  std::vector<vtkIdType> cornerPoint(static_cast<std::size_t>(3 * nTris));
  for (vtkIdType c = 0; c < 3 * nTris; ++c)
  {
    const vtkIdType root = corners.Find(c);
    if (groupPoint[root] < 0)
    {
      const vtkIdType i = tris[c / 3][c % 3];
      if (!pointTaken[i])
      {
        pointTaken[i] = 1;
        groupPoint[root] = i;
      }
      else
      {
        groupPoint[root] = nPts + static_cast<vtkIdType>(origin.size());
        origin.push_back(i);
      }
    }
    cornerPoint[c] = groupPoint[root];
  }
  const vtkIdType nOut = nPts + static_cast<vtkIdType>(origin.size());
  this->NumberOfSeamPoints = static_cast<vtkIdType>(origin.size());

  // least squares per triangle on the coordinate's gradient G: for u,
  // area (alpha (G . a)^2 + (G . g - 1)^2) with g = d_f (the direction u grows along)
  // and a = n_f x d_f (along its level lines), alpha = DirectionWeight; for v the same
  // with g and a swapped. A large alpha keeps the level lines on the field where it
  // is not a gradient and lets the spacing give instead. Slivers use the edge form
  // of the same fit instead (bounded weights).
  auto assemble = [&](double alpha, int fam, std::vector<double>& rhs)
  {
    std::vector<double> diag(static_cast<std::size_t>(nOut), 0.0);
    std::vector<Entry> entries;
    entries.reserve(static_cast<std::size_t>(6 * nTris));
    rhs.assign(static_cast<std::size_t>(nOut), 0.0);
    for (vtkIdType f = 0; f < nTris; ++f)
    {
      const auto& t = tris[f];
      const V3 n = faceN[f];
      const V3 d = faceD[f];
      const bool directed = Norm(d) > 0.5;
      const V3 c = Cross(n, d);
      const V3& g = fam == 0 ? d : c;     // grows along
      const V3& along = fam == 0 ? c : d; // constant along
      const V3 e[3] = { P[t[2]] - P[t[1]], P[t[0]] - P[t[2]], P[t[1]] - P[t[0]] };
      const double area = 0.5 * Norm(Cross(e[2], P[t[2]] - P[t[0]]));
      const double lengths = Dot(e[0], e[0]) + Dot(e[1], e[1]) + Dot(e[2], e[2]);
      // shape quality, 1 for an equilateral triangle, 0 for a sliver
      const double quality = 4.0 * std::sqrt(3.0) * area / lengths;
      if (quality > SliverQuality)
      {
        // the gradient G of the linear coordinate: area (alpha (G.a)^2 + (G.g - 1)^2),
        // or area |G|^2 (smooth interpolation) without a direction
        double gg[3], aa[3];
        V3 grad[3];
        for (int k = 0; k < 3; ++k)
        {
          grad[k] = (0.5 / area) * Cross(n, e[k]); // of the barycentric coordinate k
          gg[k] = Dot(grad[k], g);
          aa[k] = Dot(grad[k], along);
        }
        for (int i = 0; i < 3; ++i)
        {
          const vtkIdType I = cornerPoint[3 * f + i];
          rhs[I] += directed ? area * gg[i] : 0.0;
          for (int j = 0; j < 3; ++j)
          {
            const double k = directed ? area * (alpha * aa[i] * aa[j] + gg[i] * gg[j])
                                      : area * Dot(grad[i], grad[j]);
            if (i == j)
            {
              diag[I] += k;
            }
            else
            {
              entries.push_back({ I, cornerPoint[3 * f + j], k });
            }
          }
        }
        continue;
      }
      // slivers: the same on the edges, whose weights stay bounded (a sliver's
      // gradient terms would grow without bound and stall the solver)
      for (int k = 0; k < 3; ++k)
      {
        const int l = (k + 1) % 3;
        const vtkIdType I = cornerPoint[3 * f + k];
        const vtkIdType J = cornerPoint[3 * f + l];
        const V3 edge = P[t[l]] - P[t[k]];
        const double target = Dot(g, edge); // zero without a direction
        const double cosine = Dot(Normalized(edge), along);
        const double w = 1.0 + (alpha - 1.0) * cosine * cosine;
        diag[I] += w;
        diag[J] += w;
        entries.push_back({ I, J, -w });
        entries.push_back({ J, I, -w });
        rhs[I] -= w * target;
        rhs[J] += w * target;
      }
    }
    return Assemble(entries, diag, nOut);
  };
  // continuation: the Poisson fit (weight 1) converges fast and starts the fit at
  // DirectionWeight from a smooth approximation
  std::vector<double> solution[2];
  this->NumberOfIterations = 0;
  this->Residual = 0.0;
  for (int fam = 0; fam < 2; ++fam)
  {
    solution[fam].assign(static_cast<std::size_t>(nOut), 0.0);
    double alpha = 1.0;
    int iterations = 0;
    double residual = 0.0;
    while (true)
    {
      std::vector<double> rhs;
      const Sparse A = assemble(alpha, fam, rhs);
      iterations +=
        SolveCG(A, rhs, solution[fam], this->MaximumIterations, this->Tolerance, residual);
      if (alpha >= this->DirectionWeight)
      {
        break;
      }
      alpha = this->DirectionWeight;
    }
    this->NumberOfIterations = std::max(this->NumberOfIterations, iterations);
    this->Residual = std::max(this->Residual, residual);
  }
  const std::vector<double>& u = solution[0];
  const std::vector<double>& v = solution[1];
  if (this->Residual > this->Tolerance && nTris > 0)
  {
    vtkWarningMacro("The stroke coordinates did not converge in "
      << this->MaximumIterations << " iterations (residual " << this->Residual << ").");
  }

  // output: the input's points, then the seam copies; triangles only
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(nOut);
  for (vtkIdType i = 0; i < nOut; ++i)
  {
    const vtkIdType from = i < nPts ? i : origin[i - nPts];
    points->SetPoint(i, input->GetPoint(from));
  }
  output->SetPoints(points);
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, nOut);
  for (vtkIdType i = 0; i < nOut; ++i)
  {
    outPD->CopyData(inPD, i < nPts ? i : origin[i - nPts], i);
  }
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetName(outName);
  coordinates->SetNumberOfComponents(2);
  coordinates->SetNumberOfTuples(nOut);
  for (vtkIdType i = 0; i < nOut; ++i)
  {
    coordinates->SetTypedComponent(i, 0, static_cast<float>(u[i]));
    coordinates->SetTypedComponent(i, 1, static_cast<float>(v[i]));
  }
  outPD->AddArray(coordinates);

  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(nTris, 3);
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD, nTris);
  for (vtkIdType f = 0; f < nTris; ++f)
  {
    const vtkIdType cell[3] = { cornerPoint[3 * f], cornerPoint[3 * f + 1],
      cornerPoint[3 * f + 2] };
    polys->InsertNextCell(3, cell);
    outCD->CopyData(inCD, source[f], f);
  }
  output->SetPolys(polys);
  return 1;
}

//------------------------------------------------------------------------------
void vtkCurvatureStrokeCoordinates::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "DirectionArrayName: " << (this->DirectionArrayName ? this->DirectionArrayName : "(none)")
     << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
  os << indent << "DirectionWeight: " << this->DirectionWeight << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "NumberOfSeamEdges: " << this->NumberOfSeamEdges << "\n";
  os << indent << "NumberOfSeamPoints: " << this->NumberOfSeamPoints << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "Residual: " << this->Residual << "\n";
}
