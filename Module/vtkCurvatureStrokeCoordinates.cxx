// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvatureStrokeCoordinates.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkHatchingSparseCholesky.h"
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
#include <functional>
#include <numeric>
#include <queue>
#include <utility>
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

/// A linear combination of the seam curves' unknown jumps: (jump, coefficient), sorted.
using Combination = std::vector<std::pair<vtkIdType, double>>;

/// a + s b
Combination Add(const Combination& a, double s, const Combination& b)
{
  Combination sum;
  sum.reserve(a.size() + b.size());
  auto i = a.begin();
  auto k = b.begin();
  while (i != a.end() || k != b.end())
  {
    if (k == b.end() || (i != a.end() && i->first < k->first))
    {
      sum.push_back(*i++);
    }
    else if (i == a.end() || k->first < i->first)
    {
      sum.emplace_back(k->first, s * k->second);
      ++k;
    }
    else
    {
      const double c = i->second + s * k->second;
      if (c != 0.0)
      {
        sum.emplace_back(i->first, c);
      }
      ++i;
      ++k;
    }
  }
  return sum;
}

/// s a
Combination Scale(double s, Combination a)
{
  for (auto& term : a)
  {
    term.second *= s;
  }
  return a;
}

/// whether every coefficient is (numerically) zero
bool IsZero(const Combination& a)
{
  return std::all_of(a.begin(), a.end(),
    [](const std::pair<vtkIdType, double>& term) { return std::fabs(term.second) < 1e-9; });
}

/**
 * Union-find over the output points with an affine map to each group's root: a
 * coordinate of point c is Sign[c] * x + Shift[c], x that of its root (Sign +-1: a line
 * field's seam reflects both coordinates, u -> -u + j, or translates them) and Shift[c]
 * a combination of the seam curves' jumps j (the same for u and v). A root whose group
 * a reflection maps onto itself (a point at a singularity, where the two sides of its
 * seam meet) is fixed (Pinned) to a combination of the jumps (Value). Relations that
 * would constrain the jumps themselves are refused and counted (Conflicts).
 */
struct AffineGroups
{
  std::vector<vtkIdType> Parent;
  std::vector<signed char> Sign;
  std::vector<Combination> Shift;
  std::vector<char> Pinned;
  std::vector<Combination> Value;
  vtkIdType Conflicts = 0;
  std::vector<vtkIdType> Path;

  explicit AffineGroups(vtkIdType n)
    : Parent(static_cast<std::size_t>(n))
    , Sign(static_cast<std::size_t>(n), 1)
    , Shift(static_cast<std::size_t>(n))
    , Pinned(static_cast<std::size_t>(n), 0)
    , Value(static_cast<std::size_t>(n))
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }

  /// The root of c; Sign[c] and Shift[c] are then relative to it.
  vtkIdType Find(vtkIdType c)
  {
    this->Path.clear();
    vtkIdType r = c;
    while (this->Parent[r] != r)
    {
      this->Path.push_back(r);
      r = this->Parent[r];
    }
    // from the root down: x's parent y is already relative to r
    for (auto it = this->Path.rbegin(); it != this->Path.rend(); ++it)
    {
      const vtkIdType x = *it;
      const vtkIdType y = this->Parent[x];
      if (y != r)
      {
        this->Shift[x] = Add(this->Shift[x], this->Sign[x], this->Shift[y]);
        this->Sign[x] = static_cast<signed char>(this->Sign[x] * this->Sign[y]);
        this->Parent[x] = r;
      }
    }
    return r;
  }

  /// The coordinate of c when its group is pinned.
  Combination At(vtkIdType c)
  {
    const vtkIdType r = this->Find(c);
    return Add(this->Shift[c], this->Sign[c], this->Value[r]);
  }

  void Pin(vtkIdType r, const Combination& value)
  {
    if (this->Pinned[r])
    {
      this->Conflicts += IsZero(Add(this->Value[r], -1.0, value)) ? 0 : 1;
      return;
    }
    this->Pinned[r] = 1;
    this->Value[r] = value;
  }

  /// Makes coordinate(b) = sigma coordinate(a) + j.
  void Relate(vtkIdType a, vtkIdType b, int sigma, const Combination& j)
  {
    const vtkIdType ra = this->Find(a);
    const vtkIdType rb = this->Find(b);
    const int sa = this->Sign[a];
    const int sb = this->Sign[b];
    // sb x_rb + tb = sigma (sa x_ra + ta) + j; rest = sigma ta + j - tb
    const Combination rest = Add(Add(j, sigma, this->Shift[a]), -1.0, this->Shift[b]);
    if (ra != rb)
    {
      // x_rb = sb sigma sa x_ra + sb rest
      this->Parent[rb] = ra;
      this->Sign[rb] = static_cast<signed char>(sb * sigma * sa);
      this->Shift[rb] = Scale(sb, rest);
      if (this->Pinned[rb])
      {
        // x_ra = Sign[rb] (Value[rb] - Shift[rb])
        this->Pin(ra, Scale(this->Sign[rb], Add(this->Value[rb], -1.0, this->Shift[rb])));
      }
      return;
    }
    if (sb == sigma * sa)
    {
      // a translation around a loop: it must close
      this->Conflicts += IsZero(rest) ? 0 : 1;
      return;
    }
    // a reflection that maps the group onto itself: 2 sb x = rest
    this->Pin(ra, Scale(0.5 * sb, rest));
  }

  /// The j of coordinate(b) = sigma coordinate(a) + j that the relations made so far
  /// imply, if they do.
  bool Implied(vtkIdType a, vtkIdType b, int sigma, Combination& j)
  {
    const vtkIdType ra = this->Find(a);
    const vtkIdType rb = this->Find(b);
    if (this->Pinned[ra] && this->Pinned[rb])
    {
      j = Add(this->At(b), -sigma, this->At(a));
      return true;
    }
    if (ra != rb || this->Sign[b] != sigma * this->Sign[a])
    {
      return false;
    }
    j = Add(this->Shift[b], -sigma, this->Shift[a]);
    return true;
  }
};

const double Pi = 3.14159265358979323846;

/**
 * The member of the field of `symmetry` directions (2: d and -d; 4: also n x d and
 * -(n x d)) at a point of normal n nearest to the direction `ref`.
 */
V3 Nearest(const V3& d, const V3& n, const V3& ref, int symmetry)
{
  const V3 q = Cross(n, d);
  const double a = Dot(d, ref);
  const double b = Dot(q, ref);
  if (symmetry == 4 && std::fabs(b) > std::fabs(a))
  {
    return b < 0.0 ? -1.0 * q : q;
  }
  return a < 0.0 ? -1.0 * d : d;
}

/// Triangles of lower shape quality are fitted on their edges (see RequestData).
const double SliverQuality = 0.1;

/// Cost of crossing an edge in the combing tree per unit of 1 - cos(turn) (see RequestData).
const double TurnCost = 20.0;

/// Pull of every coordinate towards 0, relative to the mean diagonal (see RequestData).
const double RegularizationWeight = 1e-9;

/// The seam distance is given up to this many periods (SeamDistanceArrayName).
const double SeamDistanceLimit = 4.0;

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

/**
 * The distance of every output point from the nearest point on a seam, along the edges
 * of the output's triangles (Dijkstra from all seam points at once), at most `cap`
 * (points farther, or in a part without seams, get `cap`). The mapper fades a stroke
 * map's jitter out towards the seams with it (vtkHatchingCrossHatchFS).
 */
std::vector<float> SeamDistances(vtkPoints* points, vtkIdType nOut,
  const std::vector<vtkIdType>& cornerPoint, const std::vector<char>& onSeam, double cap)
{
  const std::size_t n = static_cast<std::size_t>(nOut);
  // the triangles' edges of each point (compressed rows; an edge shared by two
  // triangles is listed twice, which Dijkstra does not mind)
  std::vector<vtkIdType> start(n + 1, 0);
  for (const vtkIdType p : cornerPoint)
  {
    start[p + 1] += 2;
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<vtkIdType> neighbours(static_cast<std::size_t>(start[n]));
  {
    std::vector<vtkIdType> at(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < cornerPoint.size(); c += 3)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = cornerPoint[c + k];
        neighbours[at[a]++] = cornerPoint[c + (k + 1) % 3];
        neighbours[at[a]++] = cornerPoint[c + (k + 2) % 3];
      }
    }
  }
  std::vector<V3> position(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(static_cast<vtkIdType>(i), p);
    position[i] = V3(p[0], p[1], p[2]);
  }
  using Item = std::pair<double, vtkIdType>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<double> best(n, cap);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (onSeam[i])
    {
      best[i] = 0.0;
      queue.emplace(0.0, static_cast<vtkIdType>(i));
    }
  }
  while (!queue.empty())
  {
    const Item top = queue.top();
    queue.pop();
    const vtkIdType i = top.second;
    if (top.first > best[i])
    {
      continue;
    }
    for (vtkIdType slot = start[i]; slot < start[i + 1]; ++slot)
    {
      const vtkIdType j = neighbours[slot];
      const double d = top.first + Norm(position[i] - position[j]);
      if (d < best[j])
      {
        best[j] = d;
        queue.emplace(d, j);
      }
    }
  }
  return std::vector<float>(best.begin(), best.end());
}

/// What SolveWithIntegerJumps did.
struct JumpResult
{
  bool Solved = false;
  double Residual = 0.0;
  vtkIdType Curves = 0;
  vtkIdType Jumps = 0; // unknown jumps (the curves' that no node fixes)
  vtkIdType Conflicts = 0;
};

/**
 * M = Qt A Qt^T for a symmetric A, with both halves stored and rows sorted in each
 * column. Q = Qt^T is given as well (its columns are Qt's rows). With `patterned`, M
 * already has the pattern of that product (computed for another A of the same pattern)
 * and only its values are computed.
 * Why not Eigen's two products: the product in one pass (each column of M gathered from
 * the columns of A that Q sends to it, Gustavson's way), with the pattern kept for the
 * second coordinate, takes the brain at 1 mm 0.085 s for both coordinates instead of
 * 0.23 s, with the same values.
 */
void TripleProduct(const Eigen::SparseMatrix<double>& Qt, const Eigen::SparseMatrix<double>& Q,
  const Eigen::SparseMatrix<double>& A, bool patterned, Eigen::SparseMatrix<double>& M)
{
  const int n = static_cast<int>(Qt.rows());
  std::vector<double> work(static_cast<std::size_t>(n), 0.0);
  std::vector<char> touched(static_cast<std::size_t>(n), 0);
  std::vector<int> rows;
  std::vector<int> outer;
  std::vector<int> inner;
  std::vector<double> values;
  if (!patterned)
  {
    outer.assign(static_cast<std::size_t>(n) + 1, 0);
    inner.reserve(static_cast<std::size_t>(A.nonZeros()) + 8 * static_cast<std::size_t>(n));
    values.reserve(inner.capacity());
  }
  const int* qOuter = Q.outerIndexPtr();
  const int* qInner = Q.innerIndexPtr();
  const double* qValues = Q.valuePtr();
  const int* aOuter = A.outerIndexPtr();
  const int* aInner = A.innerIndexPtr();
  const double* aValues = A.valuePtr();
  const int* tOuter = Qt.outerIndexPtr();
  const int* tInner = Qt.innerIndexPtr();
  const double* tValues = Qt.valuePtr();
  for (int s = 0; s < n; ++s)
  {
    // column s of M: sum over the points j that Q sends to s (weight beta), over the
    // entries a of A's column j, of a beta times Qt's column of the entry's row
    for (int p = qOuter[s]; p < qOuter[s + 1]; ++p)
    {
      const int j = qInner[p];
      const double beta = qValues[p];
      for (int k = aOuter[j]; k < aOuter[j + 1]; ++k)
      {
        const int i = aInner[k];
        const double ab = aValues[k] * beta;
        for (int t = tOuter[i]; t < tOuter[i + 1]; ++t)
        {
          const int r = tInner[t];
          if (!patterned && !touched[r])
          {
            touched[r] = 1;
            rows.push_back(r);
          }
          work[r] += ab * tValues[t];
        }
      }
    }
    if (patterned)
    {
      double* mValues = M.valuePtr();
      const int* mInner = M.innerIndexPtr();
      for (int k = M.outerIndexPtr()[s]; k < M.outerIndexPtr()[s + 1]; ++k)
      {
        mValues[k] = work[mInner[k]];
        work[mInner[k]] = 0.0;
      }
      continue;
    }
    std::sort(rows.begin(), rows.end());
    for (int r : rows)
    {
      inner.push_back(r);
      values.push_back(work[r]);
      work[r] = 0.0;
      touched[r] = 0;
    }
    rows.clear();
    outer[s + 1] = static_cast<int>(inner.size());
  }
  if (!patterned)
  {
    M.resize(n, n);
    M.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
    std::copy(outer.begin(), outer.end(), M.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), M.innerIndexPtr());
    std::copy(values.begin(), values.end(), M.valuePtr());
  }
}

/**
 * The coordinates with every seam curve's jump a multiple of `period` (see
 * RequestData), into `solution`; left as they are when a factorisation fails.
 */
JumpResult SolveWithIntegerJumps(double period, vtkIdType nPts, vtkIdType nOut,
  const std::vector<InteriorEdge>& interior, const std::vector<std::array<vtkIdType, 3>>& tris,
  const std::vector<V3>& reference, const std::vector<int>& degree,
  const std::vector<vtkIdType>& cornerPoint, const Eigen::SparseMatrix<double> A[2],
  const Eigen::VectorXd rhs[2], std::vector<double> solution[2])
{
  JumpResult result;
  // the seam's edges: per end, the point on the side of Face[0] and on that of Face[1]
  struct SeamEdge
  {
    vtkIdType End[2];     // input points
    vtkIdType Copy[2][2]; // [end][side]
    int Sigma;            // -1 where the combed field flips
    int Orient = 1;       // of the curve's jump: x1 = sigma x0 + Orient j
    vtkIdType Curve = -1;
  };
  std::vector<SeamEdge> seam;
  auto copyOf = [&](vtkIdType f, vtkIdType point)
  {
    const auto& t = tris[f];
    return cornerPoint[3 * f + (t[0] == point ? 0 : (t[1] == point ? 1 : 2))];
  };
  for (const InteriorEdge& e : interior)
  {
    if (!e.Cut)
    {
      continue;
    }
    SeamEdge s;
    s.End[0] = e.A;
    s.End[1] = e.B;
    for (int end = 0; end < 2; ++end)
    {
      for (int side = 0; side < 2; ++side)
      {
        s.Copy[end][side] = copyOf(e.Face[side], s.End[end]);
      }
    }
    s.Sigma = Dot(reference[e.Face[0]], reference[e.Face[1]]) < 0.0 ? -1 : 1;
    seam.push_back(s);
  }
  const vtkIdType nSeam = static_cast<vtkIdType>(seam.size());
  // the seam edges of each point
  std::vector<vtkIdType> start(static_cast<std::size_t>(nPts) + 1, 0);
  for (const SeamEdge& s : seam)
  {
    ++start[s.End[0] + 1];
    ++start[s.End[1] + 1];
  }
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    start[i + 1] += start[i];
  }
  std::vector<vtkIdType> incident(static_cast<std::size_t>(start[nPts]));
  {
    std::vector<vtkIdType> at(start.begin(), start.end() - 1);
    for (vtkIdType k = 0; k < nSeam; ++k)
    {
      incident[at[seam[k].End[0]]++] = k;
      incident[at[seam[k].End[1]]++] = k;
    }
  }
  // a curve runs through the points with two seam edges of the same sigma and no
  // boundary; the others (branch points, singularities, ends on a boundary) are nodes
  auto through = [&](vtkIdType i)
  {
    return start[i + 1] - start[i] == 2 && degree[i] == 2 &&
      seam[incident[start[i]]].Sigma == seam[incident[start[i] + 1]].Sigma;
  };
  auto sideAt = [&](const SeamEdge& s, vtkIdType point, int side)
  { return s.Copy[s.End[0] == point ? 0 : 1][side]; };
  std::vector<vtkIdType> stack;
  for (vtkIdType k0 = 0; k0 < nSeam; ++k0)
  {
    if (seam[k0].Curve >= 0)
    {
      continue;
    }
    const vtkIdType curve = result.Curves++;
    seam[k0].Curve = curve;
    stack.assign(1, k0);
    while (!stack.empty())
    {
      const SeamEdge& s = seam[stack.back()];
      stack.pop_back();
      for (vtkIdType i : s.End)
      {
        if (!through(i))
        {
          continue;
        }
        const vtkIdType k1 =
          incident[start[i]] == &s - seam.data() ? incident[start[i] + 1] : incident[start[i]];
        SeamEdge& t = seam[k1];
        if (t.Curve >= 0)
        {
          continue;
        }
        t.Curve = curve;
        // the same side at i keeps the orientation of the jump
        t.Orient = s.Sigma < 0 || sideAt(s, i, 0) == sideAt(t, i, 0) ? s.Orient : -s.Orient;
        stack.push_back(k1);
      }
    }
  }
  // nodes and the curves that end at them; a regular node (no boundary, the field
  // combed consistently around it) fixes one of its curves' jumps from the others
  std::vector<vtkIdType> nodeOf(static_cast<std::size_t>(nPts), -1);
  std::vector<vtkIdType> nodePoint;
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    if (start[i + 1] > start[i] && !through(i))
    {
      nodeOf[i] = static_cast<vtkIdType>(nodePoint.size());
      nodePoint.push_back(i);
    }
  }
  const vtkIdType nNodes = static_cast<vtkIdType>(nodePoint.size());
  std::vector<std::vector<std::pair<vtkIdType, vtkIdType>>> curveEnds(
    static_cast<std::size_t>(result.Curves)); // (node, seam edge)
  std::vector<char> regular(static_cast<std::size_t>(nNodes), 0);
  for (vtkIdType n = 0; n < nNodes; ++n)
  {
    const vtkIdType i = nodePoint[n];
    int holonomy = 1;
    for (vtkIdType slot = start[i]; slot < start[i + 1]; ++slot)
    {
      const SeamEdge& s = seam[incident[slot]];
      holonomy *= s.Sigma;
      curveEnds[s.Curve].push_back({ n, incident[slot] });
    }
    regular[n] = holonomy > 0 && degree[i] == start[i + 1] - start[i];
  }
  // a forest over the nodes along the curves, grown from every node that fixes nothing
  // (singularities, boundaries); a curve of the forest takes its jump from the node it
  // leads to, the others are rounded
  std::vector<vtkIdType> parentCurve(static_cast<std::size_t>(nNodes), -1);
  std::vector<char> reached(static_cast<std::size_t>(nNodes), 0);
  std::vector<char> inForest(static_cast<std::size_t>(result.Curves), 0);
  std::vector<vtkIdType> order;
  order.reserve(static_cast<std::size_t>(nNodes));
  std::queue<vtkIdType> front;
  auto growFrom = [&]()
  {
    while (!front.empty())
    {
      const vtkIdType n = front.front();
      front.pop();
      order.push_back(n);
      const vtkIdType i = nodePoint[n];
      for (vtkIdType slot = start[i]; slot < start[i + 1]; ++slot)
      {
        const vtkIdType c = seam[incident[slot]].Curve;
        const auto& ends = curveEnds[c];
        if (ends.size() != 2 || inForest[c])
        {
          continue;
        }
        const vtkIdType other = ends[0].first == n ? ends[1].first : ends[0].first;
        if (!reached[other])
        {
          reached[other] = 1;
          parentCurve[other] = c;
          inForest[c] = 1;
          front.push(other);
        }
      }
    }
  };
  for (vtkIdType n = 0; n < nNodes; ++n)
  {
    if (!regular[n])
    {
      reached[n] = 1;
      front.push(n);
    }
  }
  growFrom();
  for (vtkIdType n = 0; n < nNodes; ++n)
  {
    if (!reached[n])
    {
      reached[n] = 1;
      front.push(n);
      growFrom();
    }
  }
  // each curve whose jump is not fixed by a node gets an unknown of its own; the others
  // take the combination their node implies
  std::vector<Combination> jump(static_cast<std::size_t>(result.Curves));
  vtkIdType nJumps = 0;
  AffineGroups groups(nOut);
  std::vector<std::vector<vtkIdType>> curveEdges(static_cast<std::size_t>(result.Curves));
  for (vtkIdType k = 0; k < nSeam; ++k)
  {
    curveEdges[seam[k].Curve].push_back(k);
  }
  auto tie = [&](vtkIdType c)
  {
    for (vtkIdType k : curveEdges[c])
    {
      const SeamEdge& s = seam[k];
      const Combination j = Scale(s.Orient, jump[c]);
      for (int end = 0; end < 2; ++end)
      {
        groups.Relate(s.Copy[end][0], s.Copy[end][1], s.Sigma, j);
      }
    }
  };
  for (vtkIdType c = 0; c < result.Curves; ++c)
  {
    if (!inForest[c])
    {
      jump[c].assign(1, { nJumps++, 1.0 });
      tie(c);
    }
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it)
  {
    const vtkIdType n = *it;
    const vtkIdType c = parentCurve[n];
    if (c < 0)
    {
      continue;
    }
    const auto& ends = curveEnds[c];
    const SeamEdge& s = seam[ends[0].first == n ? ends[0].second : ends[1].second];
    const vtkIdType i = nodePoint[n];
    Combination j;
    if (groups.Implied(sideAt(s, i, 0), sideAt(s, i, 1), s.Sigma, j))
    {
      jump[c] = Scale(s.Orient, j);
    }
    else
    {
      jump[c].assign(1, { nJumps++, 1.0 }); // (not reached: a regular node closes)
    }
    tie(c);
  }
  result.Conflicts = groups.Conflicts;
  result.Jumps = nJumps;

  // unknowns: one per group that is not pinned (x), then the jumps (j); every output
  // coordinate is Q (x, j), Q^T built column by column
  std::vector<vtkIdType> unknown(static_cast<std::size_t>(nOut), -1);
  vtkIdType nFree = 0;
  for (vtkIdType c = 0; c < nOut; ++c)
  {
    if (groups.Find(c) == c && !groups.Pinned[c])
    {
      unknown[c] = nFree++;
    }
  }
  const vtkIdType nAll = nFree + nJumps;
  Eigen::SparseMatrix<double> Qt(nAll, nOut);
  {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(nOut) + 4 * static_cast<std::size_t>(nSeam));
    for (vtkIdType c = 0; c < nOut; ++c)
    {
      const vtkIdType r = groups.Find(c);
      Combination shift;
      if (groups.Pinned[r])
      {
        shift = groups.At(c);
      }
      else
      {
        entries.emplace_back(static_cast<int>(unknown[r]), static_cast<int>(c), groups.Sign[c]);
        shift = groups.Shift[c];
      }
      for (const auto& term : shift)
      {
        if (term.second != 0.0)
        {
          entries.emplace_back(
            static_cast<int>(nFree + term.first), static_cast<int>(c), term.second);
        }
      }
    }
    Qt.setFromTriplets(entries.begin(), entries.end());
  }
  // per coordinate: the least squares in (x, j) with the jumps free, then the jumps
  // rounded to whole periods, then the least squares in x alone with them held. All four
  // systems have one pattern, that of the relaxed ones, and one analysis: the held system
  // is the relaxed one with the jumps' rows and columns those of the identity (zeros kept
  // as entries) and the held jumps on the right-hand side: its factor is that of the
  // uncut mesh's system in the same order with unit jumps interleaved (the zeros stay
  // zeros). That saves the second analysis and a copy of the matrices.
  const vtkHatchingSparse::CallingThreadOnly threads;
  const vtkHatchingSparse::LargeBlocksOnHugePages pages;
  vtkHatchingSparse::Cholesky<double> solver;
  vtkHatchingSparse::Quiet(solver);
  vtkHatchingSparse::Amalgamate(solver);
  Eigen::VectorXd held[2];
  Eigen::SparseMatrix<double> relaxed[2];
  Eigen::VectorXd relaxedRhs[2];
  const Eigen::SparseMatrix<double> Q = Qt.transpose();
  for (int fam = 0; fam < 2; ++fam)
  {
    if (fam == 1)
    {
      relaxed[1] = relaxed[0]; // the pattern
    }
    TripleProduct(Qt, Q, A[fam], fam == 1, relaxed[fam]);
    relaxedRhs[fam] = Qt * rhs[fam];
    const Eigen::SparseMatrix<double>& M = relaxed[fam];
    if (fam == 0)
    {
      solver.analyzePattern(M);
    }
    solver.factorize(M);
    if (solver.info() != Eigen::Success)
    {
      return result;
    }
    const Eigen::VectorXd y = solver.solve(relaxedRhs[fam]);
    if (solver.info() != Eigen::Success || !y.allFinite())
    {
      return result;
    }
    held[fam].resize(nJumps);
    for (vtkIdType k = 0; k < nJumps; ++k)
    {
      held[fam][k] = period * std::floor(y[nFree + k] / period + 0.5);
    }
  }
  const Eigen::SparseMatrix<double> St = Qt.topRows(nFree);
  const Eigen::SparseMatrix<double> Jt = Qt.bottomRows(nJumps);
  Qt.resize(0, 0);
  std::vector<double> tied[2];
  for (int fam = 0; fam < 2; ++fam)
  {
    // the uncut mesh's system H x = b_x - B held (B: the x rows of the jumps' columns),
    // its jumps' rows j = held
    Eigen::SparseMatrix<double>& M = relaxed[fam];
    Eigen::VectorXd b = relaxedRhs[fam];
    const int* outer = M.outerIndexPtr();
    const int* inner = M.innerIndexPtr();
    double* values = M.valuePtr();
    for (Eigen::Index c = nFree; c < nAll; ++c)
    {
      for (int k = outer[c]; k < outer[c + 1]; ++k)
      {
        if (inner[k] < nFree)
        {
          b[inner[k]] -= values[k] * held[fam][c - nFree];
        }
      }
    }
    for (Eigen::Index c = 0; c < nAll; ++c)
    {
      for (int k = outer[c]; k < outer[c + 1]; ++k)
      {
        if (c >= nFree || inner[k] >= nFree)
        {
          values[k] = inner[k] == c ? 1.0 : 0.0;
        }
      }
    }
    b.tail(nJumps) = held[fam];
    solver.factorize(M);
    if (solver.info() != Eigen::Success)
    {
      return result;
    }
    const Eigen::VectorXd y = solver.solve(b);
    const double bnorm = b.head(nFree).norm();
    const double residual = bnorm > 0.0 ? (M * y - b).norm() / bnorm : 0.0;
    if (solver.info() != Eigen::Success || !std::isfinite(residual))
    {
      return result;
    }
    result.Residual = std::max(result.Residual, residual);
    const Eigen::VectorXd all = St.transpose() * y.head(nFree) + Jt.transpose() * held[fam];
    tied[fam].assign(all.data(), all.data() + nOut);
    M.resize(0, 0);
  }
  solution[0].swap(tied[0]);
  solution[1].swap(tied[1]);
  result.Solved = true;
  return result;
}
}

//------------------------------------------------------------------------------
vtkCurvatureStrokeCoordinates::vtkCurvatureStrokeCoordinates()
{
  this->SetDirectionArrayName("MaxCurvatureDirection");
  this->SetOutputArrayName("CurvatureStrokeCoordinates");
  this->SetSeamDistanceArrayName("CurvatureStrokeSeamDistance");
}

//------------------------------------------------------------------------------
vtkCurvatureStrokeCoordinates::~vtkCurvatureStrokeCoordinates()
{
  this->SetDirectionArrayName(nullptr);
  this->SetOutputArrayName(nullptr);
  this->SetSeamDistanceArrayName(nullptr);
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
  this->Residual = 0.0;
  this->UsedPeriod = 0.0;
  this->NumberOfSeamCurves = 0;
  this->NumberOfSeamConflicts = 0;

  int symmetry = this->FieldSymmetry;
  if (symmetry == SymmetryFromInput)
  {
    vtkDataArray* given = vtkArrayDownCast<vtkDataArray>(
      input->GetFieldData()->GetAbstractArray("DirectionFieldSymmetry"));
    symmetry = given && given->GetNumberOfTuples() > 0 ? static_cast<int>(given->GetTuple1(0)) : 2;
    if (symmetry != LineField && symmetry != CrossField)
    {
      vtkWarningMacro("The input's DirectionFieldSymmetry is " << symmetry
                                                               << "; the field is taken as a "
                                                                  "line field (2).");
      symmetry = LineField;
    }
  }
  this->UsedFieldSymmetry = symmetry;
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
  tris.reserve(static_cast<std::size_t>(input->GetNumberOfPolys()));
  source.reserve(tris.capacity());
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
      sum = sum + Nearest(d, n, ref, symmetry);
    }
    faceD[f] = Normalized(sum - Dot(sum, n) * n);
  }

  // edges: interior (two triangles), boundary (one) or non-manifold (more)
  // grouped by their smaller point (counted, then each small group sorted): the order
  // of one sort of all of them by (A, B, Face), without sorting them all at once
  std::vector<Edge> edges(static_cast<std::size_t>(3 * nTris));
  {
    std::vector<vtkIdType> start(static_cast<std::size_t>(nPts) + 1, 0);
    for (vtkIdType f = 0; f < nTris; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        ++start[std::min(tris[f][k], tris[f][(k + 1) % 3]) + 1];
      }
    }
    for (vtkIdType i = 0; i < nPts; ++i)
    {
      start[i + 1] += start[i];
    }
    std::vector<vtkIdType> at(start.begin(), start.end() - 1);
    for (vtkIdType f = 0; f < nTris; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = tris[f][k];
        const vtkIdType b = tris[f][(k + 1) % 3];
        const vtkIdType lo = std::min(a, b);
        edges[at[lo]++] = { lo, std::max(a, b), f, k };
      }
    }
    for (vtkIdType i = 0; i < nPts; ++i)
    {
      std::sort(edges.begin() + start[i], edges.begin() + start[i + 1],
        [](const Edge& l, const Edge& r) { return l.B < r.B || (l.B == r.B && l.Face < r.Face); });
    }
  }
  std::vector<InteriorEdge> interior;
  interior.reserve(edges.size() / 2 + 1);
  // the interior edges of each triangle, -1 for the others
  std::vector<vtkIdType> faceEdges(static_cast<std::size_t>(3 * nTris), -1);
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
      faceEdges[3 * e.Face[0] + edges[k].Local] = static_cast<vtkIdType>(interior.size());
      faceEdges[3 * e.Face[1] + edges[k + 1].Local] = static_cast<vtkIdType>(interior.size());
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

  // comb the field along a spanning tree of the triangles: each triangle takes the
  // member of its field nearest its parent's. The tree is a shortest-path tree from its
  // root (Dijkstra) where crossing an edge costs 1 plus TurnCost times how much the
  // field turns across it: compact like a breadth-first tree, so the cut graph stays
  // short, but reaching around the places where the field turns fast, so that what it
  // cannot comb (around singularities) is left there. A triangle without a direction
  // passes its parent's reference on.
  std::vector<char> visited(static_cast<std::size_t>(nTris), 0);
  std::vector<V3> reference(static_cast<std::size_t>(nTris));
  std::vector<double> distance(static_cast<std::size_t>(nTris), 0.0);
  std::vector<double> cost(interior.size(), 1.0);
  for (std::size_t k = 0; k < interior.size(); ++k)
  {
    const V3& d0 = faceD[interior[k].Face[0]];
    const V3& d1 = faceD[interior[k].Face[1]];
    if (Norm(d0) > 0.5 && Norm(d1) > 0.5)
    {
      cost[k] += TurnCost * (1.0 - Dot(Nearest(d1, faceN[interior[k].Face[1]], d0, symmetry), d0));
    }
  }
  using Candidate = std::pair<double, vtkIdType>; // distance, interior edge
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue;
  auto grow = [&](vtkIdType f)
  {
    for (int slot = 0; slot < 3; ++slot)
    {
      const vtkIdType ei = faceEdges[3 * f + slot];
      if (ei < 0)
      {
        continue;
      }
      const InteriorEdge& e = interior[ei];
      if (!visited[e.Face[0] == f ? e.Face[1] : e.Face[0]])
      {
        queue.push(Candidate(distance[f] + cost[ei], ei));
      }
    }
  };
  for (vtkIdType start = 0; start < nTris; ++start)
  {
    if (visited[start])
    {
      continue;
    }
    visited[start] = 1;
    reference[start] = faceD[start];
    grow(start);
    while (!queue.empty())
    {
      const Candidate next = queue.top();
      queue.pop();
      InteriorEdge& e = interior[next.second];
      const bool first = visited[e.Face[0]] != 0;
      if (first == (visited[e.Face[1]] != 0))
      {
        continue; // both reached already
      }
      const vtkIdType f = first ? e.Face[0] : e.Face[1];
      const vtkIdType g = first ? e.Face[1] : e.Face[0];
      visited[g] = 1;
      distance[g] = next.first;
      e.Tree = true;
      if (Norm(faceD[g]) > 0.5)
      {
        faceD[g] = Nearest(faceD[g], faceN[g], reference[f], symmetry);
      }
      reference[g] = Norm(faceD[g]) > 0.5 ? faceD[g] : reference[f];
      grow(g);
    }
  }

  // combed directions that differ by more than half the angle between the members
  const double agree = std::cos(Pi / symmetry);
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
    e.Forced = Norm(d0) > 0.5 && Norm(d1) > 0.5 && Dot(d0, d1) < agree;
    ++degree[e.A];
    ++degree[e.B];
  }
  // the cut edges of each point (compressed rows, in the order of the edges)
  std::vector<vtkIdType> pointStart(static_cast<std::size_t>(nPts) + 1, 0);
  for (const InteriorEdge& e : interior)
  {
    if (e.Cut)
    {
      ++pointStart[e.A + 1];
      ++pointStart[e.B + 1];
    }
  }
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    pointStart[i + 1] += pointStart[i];
  }
  std::vector<vtkIdType> pointEdges(static_cast<std::size_t>(pointStart[nPts]));
  {
    std::vector<vtkIdType> at(pointStart.begin(), pointStart.end() - 1);
    for (std::size_t k = 0; k < interior.size(); ++k)
    {
      if (interior[k].Cut)
      {
        pointEdges[at[interior[k].A]++] = static_cast<vtkIdType>(k);
        pointEdges[at[interior[k].B]++] = static_cast<vtkIdType>(k);
      }
    }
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
    for (vtkIdType slot = pointStart[i]; slot < pointStart[i + 1]; ++slot)
    {
      InteriorEdge& e = interior[pointEdges[slot]];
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
  // both systems have the pattern of the cut mesh's edges (and the diagonal): built
  // once, column by column with rows in increasing order, then filled per coordinate
  std::vector<int> outer(static_cast<std::size_t>(nOut) + 1, 0);
  std::vector<int> inner;
  {
    std::vector<vtkIdType> start(static_cast<std::size_t>(nOut) + 1, 0);
    for (vtkIdType c = 0; c < 3 * nTris; ++c)
    {
      start[cornerPoint[c] + 1] += 2;
    }
    for (vtkIdType i = 0; i < nOut; ++i)
    {
      start[i + 1] += start[i];
    }
    std::vector<vtkIdType> all(static_cast<std::size_t>(start[nOut]));
    std::vector<vtkIdType> at(start.begin(), start.end() - 1);
    for (vtkIdType f = 0; f < nTris; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType I = cornerPoint[3 * f + k];
        all[at[I]++] = cornerPoint[3 * f + (k + 1) % 3];
        all[at[I]++] = cornerPoint[3 * f + (k + 2) % 3];
      }
    }
    inner.reserve(all.size() / 2 + static_cast<std::size_t>(nOut));
    for (vtkIdType i = 0; i < nOut; ++i)
    {
      auto first = all.begin() + start[i];
      auto last = all.begin() + start[i + 1];
      std::sort(first, last);
      bool self = false;
      for (auto k = first; k != last; ++k)
      {
        if (k != first && *k == *(k - 1))
        {
          continue;
        }
        if (!self && *k > i)
        {
          inner.push_back(static_cast<int>(i));
          self = true;
        }
        inner.push_back(static_cast<int>(*k));
      }
      if (!self)
      {
        inner.push_back(static_cast<int>(i));
      }
      outer[i + 1] = static_cast<int>(inner.size());
    }
  }
  // the position of the entry in row `row`, column `column`
  auto slot = [&](vtkIdType row, vtkIdType column)
  {
    int k = outer[column];
    while (inner[k] != row)
    {
      ++k;
    }
    return k;
  };

  // least squares per triangle on the coordinate's gradient G: for u,
  // area (alpha (G . a)^2 + (G . g - 1)^2) with g = d_f (the direction u grows along)
  // and a = n_f x d_f (along its level lines), alpha = DirectionWeight; for v the same
  // with g and a swapped. A large alpha keeps the level lines on the field where it
  // is not a gradient and lets the spacing give instead. Slivers use the edge form
  // of the same fit instead (bounded weights).
  // Both coordinates in one pass (their systems share the pattern and each entry's slot):
  // the same sums in the same order as one pass per coordinate.
  auto assemble = [&](double alpha, Eigen::SparseMatrix<double>* A, Eigen::VectorXd* rhs)
  {
    std::vector<double> diag[2];
    double* values[2];
    for (int fam = 0; fam < 2; ++fam)
    {
      diag[fam].assign(static_cast<std::size_t>(nOut), 0.0);
      values[fam] = A[fam].valuePtr();
      std::fill(values[fam], values[fam] + A[fam].nonZeros(), 0.0);
      rhs[fam].setZero(nOut);
    }
    for (vtkIdType f = 0; f < nTris; ++f)
    {
      const auto& t = tris[f];
      const V3 n = faceN[f];
      const V3 d = faceD[f];
      const bool directed = Norm(d) > 0.5;
      const V3 c = Cross(n, d);
      // per coordinate: the direction it grows along, the one it is constant along
      const V3* g[2] = { &d, &c };
      const V3* along[2] = { &c, &d };
      const V3 e[3] = { P[t[2]] - P[t[1]], P[t[0]] - P[t[2]], P[t[1]] - P[t[0]] };
      const double area = 0.5 * Norm(Cross(e[2], P[t[2]] - P[t[0]]));
      const double lengths = Dot(e[0], e[0]) + Dot(e[1], e[1]) + Dot(e[2], e[2]);
      // shape quality, 1 for an equilateral triangle, 0 for a sliver
      const double quality = 4.0 * std::sqrt(3.0) * area / lengths;
      if (quality > SliverQuality)
      {
        // the gradient G of the linear coordinate: area (alpha (G.a)^2 + (G.g - 1)^2),
        // or area |G|^2 (smooth interpolation) without a direction
        double gg[2][3], aa[2][3];
        V3 grad[3];
        for (int k = 0; k < 3; ++k)
        {
          grad[k] = (0.5 / area) * Cross(n, e[k]); // of the barycentric coordinate k
          for (int fam = 0; fam < 2; ++fam)
          {
            gg[fam][k] = Dot(grad[k], *g[fam]);
            aa[fam][k] = Dot(grad[k], *along[fam]);
          }
        }
        for (int i = 0; i < 3; ++i)
        {
          const vtkIdType I = cornerPoint[3 * f + i];
          for (int fam = 0; fam < 2; ++fam)
          {
            rhs[fam][I] += directed ? area * gg[fam][i] : 0.0;
          }
          for (int j = 0; j < 3; ++j)
          {
            const int at = i == j ? -1 : slot(I, cornerPoint[3 * f + j]);
            for (int fam = 0; fam < 2; ++fam)
            {
              const double k = directed
                ? area * (alpha * aa[fam][i] * aa[fam][j] + gg[fam][i] * gg[fam][j])
                : area * Dot(grad[i], grad[j]);
              if (i == j)
              {
                diag[fam][I] += k;
              }
              else
              {
                values[fam][at] += k;
              }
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
        const int ij = slot(I, J);
        const int ji = slot(J, I);
        const V3 edge = P[t[l]] - P[t[k]];
        for (int fam = 0; fam < 2; ++fam)
        {
          const double target = Dot(*g[fam], edge); // zero without a direction
          const double cosine = Dot(Normalized(edge), *along[fam]);
          const double w = 1.0 + (alpha - 1.0) * cosine * cosine;
          diag[fam][I] += w;
          diag[fam][J] += w;
          values[fam][ij] -= w;
          values[fam][ji] -= w;
          rhs[fam][I] -= w * target;
          rhs[fam][J] += w * target;
        }
      }
    }
    // each piece of the cut mesh leaves its coordinate free up to a constant: a tiny
    // pull towards 0 (relative to the mean diagonal) makes the system definite; points
    // no triangle uses get 1 on the diagonal (their value stays 0)
    double mean[2] = { 0.0, 0.0 };
    for (int fam = 0; fam < 2; ++fam)
    {
      for (double value : diag[fam])
      {
        mean[fam] += value;
      }
      mean[fam] /= static_cast<double>(std::max<vtkIdType>(1, nOut));
    }
    for (vtkIdType i = 0; i < nOut; ++i)
    {
      const int at = slot(i, i);
      for (int fam = 0; fam < 2; ++fam)
      {
        values[fam][at] +=
          diag[fam][i] > 0.0 ? diag[fam][i] + RegularizationWeight * mean[fam] : 1.0;
      }
    }
  };
  // the two least-squares systems, on the pattern of the cut mesh
  Eigen::SparseMatrix<double> A[2];
  Eigen::VectorXd rhs[2];
  std::vector<double> solution[2];
  for (int fam = 0; fam < 2; ++fam)
  {
    A[fam].resize(nOut, nOut);
    A[fam].resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
    std::copy(outer.begin(), outer.end(), A[fam].outerIndexPtr());
    std::copy(inner.begin(), inner.end(), A[fam].innerIndexPtr());
    solution[fam].assign(static_cast<std::size_t>(nOut), 0.0);
  }
  assemble(this->DirectionWeight, A, rhs);

  // Whole periods across the seams (as in mixed-integer quadrangulation, Bommes et al.
  // 2009): across a seam the two sides' coordinates satisfy x1 = sigma x0 + j (sigma -1
  // where the combed line field flips, +1 elsewhere), one j per seam curve. An even
  // periodic pattern (the line and dot screens) is continuous across the seam where j is
  // a multiple of its period. The seam's points are tied to their other side by unknown
  // jumps (those the curves meeting at a regular point imply taken as combinations of
  // the others), the least squares solved with the jumps free, the jumps rounded to
  // whole periods and the least squares solved again with them held
  // (SolveWithIntegerJumps).
  bool solved = false;
  bool failed = false;
  double period = this->Period;
  if (!(period > 0.0))
  {
    double bounds[6];
    input->GetBounds(bounds);
    const double dx = bounds[1] - bounds[0];
    const double dy = bounds[3] - bounds[2];
    const double dz = bounds[5] - bounds[4];
    period = std::sqrt(dx * dx + dy * dy + dz * dz) / 64.0;
  }
  if (this->IntegerJumps && symmetry == LineField && this->NumberOfSeamEdges > 0)
  {
    if (std::isfinite(period) && period > 0.0)
    {
      const JumpResult jumps = SolveWithIntegerJumps(
        period, nPts, nOut, interior, tris, reference, degree, cornerPoint, A, rhs, solution);
      this->NumberOfSeamCurves = jumps.Curves;
      this->NumberOfSeamConflicts = jumps.Conflicts;
      if (!jumps.Solved)
      {
        vtkWarningMacro("The stroke coordinates with whole periods across the seams could "
                        "not be solved; their jumps there are left free.");
      }
      else
      {
        solved = true;
        this->UsedPeriod = period;
        this->Residual = jumps.Residual;
        if (jumps.Conflicts > 0)
        {
          vtkWarningMacro(<< jumps.Conflicts
                          << " seam points could not be given jumps of whole periods that "
                             "agree with those of the seam curves around them: the pattern "
                             "may break there.");
        }
      }
    }
  }
  if (!solved)
  {
    // free jumps: one sparse Cholesky factorisation per coordinate, on one shared
    // analysis (of the cut mesh, which fills little)
    const vtkHatchingSparse::CallingThreadOnly threads;
    const vtkHatchingSparse::LargeBlocksOnHugePages pages;
    vtkHatchingSparse::LowFillCholesky<double> solver;
    vtkHatchingSparse::Quiet(solver);
    for (int fam = 0; fam < 2; ++fam)
    {
      if (fam == 0)
      {
        solver.analyzePattern(A[fam]);
      }
      solver.factorize(A[fam]);
      if (solver.info() != Eigen::Success)
      {
        failed = true;
        continue;
      }
      const Eigen::VectorXd x = solver.solve(rhs[fam]);
      const double bnorm = rhs[fam].norm();
      const double residual = bnorm > 0.0 ? (A[fam] * x - rhs[fam]).norm() / bnorm : 0.0;
      if (solver.info() != Eigen::Success || !std::isfinite(residual))
      {
        failed = true;
        continue;
      }
      this->Residual = std::max(this->Residual, residual);
      std::copy(x.data(), x.data() + nOut, solution[fam].begin());
    }
  }
  const std::vector<double>& u = solution[0];
  const std::vector<double>& v = solution[1];
  if (failed)
  {
    vtkErrorMacro("The stroke coordinates could not be solved (the system is not positive "
                  "definite); they are zero.");
  }
  else if (this->Residual > this->Tolerance && nTris > 0)
  {
    vtkWarningMacro("The stroke coordinates are inaccurate (relative residual "
      << this->Residual << ", above the tolerance " << this->Tolerance << ").");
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

  // each point's distance from the seams, up to SeamDistanceLimit periods
  std::vector<char> onSeam(static_cast<std::size_t>(nOut), 0);
  {
    std::vector<char> seamInput(static_cast<std::size_t>(nPts), 0);
    for (const InteriorEdge& e : interior)
    {
      if (e.Cut)
      {
        seamInput[e.A] = seamInput[e.B] = 1;
      }
    }
    for (std::size_t c = 0; c < cornerPoint.size(); ++c)
    {
      onSeam[cornerPoint[c]] = seamInput[tris[c / 3][c % 3]];
    }
  }
  const double limit = std::isfinite(period) && period > 0.0 ? SeamDistanceLimit * period : 0.0;
  const std::vector<float> seamDistance = SeamDistances(points, nOut, cornerPoint, onSeam, limit);
  vtkNew<vtkFloatArray> seams;
  seams->SetName(this->SeamDistanceArrayName && *this->SeamDistanceArrayName
      ? this->SeamDistanceArrayName
      : "CurvatureStrokeSeamDistance");
  seams->SetNumberOfTuples(nOut);
  std::copy(seamDistance.begin(), seamDistance.end(), seams->GetPointer(0));
  outPD->AddArray(seams);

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
  output->GetFieldData()->PassData(input->GetFieldData());
  return 1;
}

//------------------------------------------------------------------------------
void vtkCurvatureStrokeCoordinates::SetFieldSymmetry(int symmetry)
{
  if (symmetry != SymmetryFromInput && symmetry != LineField && symmetry != CrossField)
  {
    vtkErrorMacro("FieldSymmetry " << symmetry
                                   << " is neither 0 (from the input), 2 (a line "
                                      "field) nor 4 (a cross field); it stays "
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
void vtkCurvatureStrokeCoordinates::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Sparse factorisation: " << vtkHatchingSparse::CholeskyName() << "\n";
  os << indent
     << "DirectionArrayName: " << (this->DirectionArrayName ? this->DirectionArrayName : "(none)")
     << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
  os << indent << "SeamDistanceArrayName: "
     << (this->SeamDistanceArrayName ? this->SeamDistanceArrayName : "(none)") << "\n";
  os << indent << "DirectionWeight: " << this->DirectionWeight << "\n";
  os << indent << "FieldSymmetry: " << this->FieldSymmetry << "\n";
  os << indent << "UsedFieldSymmetry: " << this->UsedFieldSymmetry << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "NumberOfSeamEdges: " << this->NumberOfSeamEdges << "\n";
  os << indent << "NumberOfSeamPoints: " << this->NumberOfSeamPoints << "\n";
  os << indent << "Residual: " << this->Residual << "\n";
  os << indent << "IntegerJumps: " << (this->IntegerJumps ? "On" : "Off") << "\n";
  os << indent << "Period: " << this->Period << "\n";
  os << indent << "UsedPeriod: " << this->UsedPeriod << "\n";
  os << indent << "NumberOfSeamCurves: " << this->NumberOfSeamCurves << "\n";
  os << indent << "NumberOfSeamConflicts: " << this->NumberOfSeamConflicts << "\n";
}
