// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkHatchingSparseCholesky.h
 * @brief   The sparse Cholesky factorisation of the curvature filters.
 *
 * vtkPrincipalCurvatureDirections (the global direction field, a complex Hermitian
 * system with one unknown per point) and vtkCurvatureStrokeCoordinates (two real
 * least-squares systems on one pattern) factor a symmetric positive definite matrix
 * the size of the mesh. On a surface mesh the factor's fill is large enough that a
 * supernodal factorisation, which does the work on dense blocks with BLAS, is several
 * times faster than a simplicial one: with SuiteSparse present (Debian's
 * `libsuitesparse-dev`), the module is built with CHOLMOD's supernodal LL^T through
 * Eigen's CholmodSupport (CHOLMOD orders with METIS or AMD, whichever fills less);
 * without it, Eigen's own SimplicialLDLT gives the same solution more slowly.
 *
 * Private to the module: not installed, not wrapped.
 */

#ifndef vtkHatchingSparseCholesky_h
#define vtkHatchingSparseCholesky_h

#include <Eigen/Sparse>

#include <vector>

#ifdef VTKHATCHING_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif
#ifdef VTKHATCHING_HAS_OPENMP
#include <omp.h>
#endif

namespace vtkHatchingSparse
{
/**
 * While it lives, OpenMP regions opened by the calling thread get as many threads as the
 * runtime judges free: at most OMP_NUM_THREADS (or the cores), fewer on a loaded machine
 * (OpenMP's dynamic adjustment, a setting of the calling thread only, restored after).
 * Why: CHOLMOD's supernodal factorisation asks for a fixed number of threads (4 in
 * Debian's build, CHOLMOD_OMP_NUM_THREADS) in its many small parallel regions, whatever
 * OMP_NUM_THREADS says; where the cores are busy those threads wait and spin, which
 * costs the filters a fifth or more of their processor time without making them faster.
 */
class DynamicThreads
{
public:
#ifdef VTKHATCHING_HAS_OPENMP
  DynamicThreads()
    : Was(omp_get_dynamic())
  {
    omp_set_dynamic(1);
  }
  ~DynamicThreads()
  {
    omp_set_dynamic(this->Was);
  }

private:
  int Was;
#else
  DynamicThreads() = default;
#endif
  DynamicThreads(const DynamicThreads&) = delete;
  DynamicThreads& operator=(const DynamicThreads&) = delete;
};

#ifdef VTKHATCHING_HAS_CHOLMOD
/// Factorisation of a symmetric (Hermitian) positive definite matrix; reads its upper
/// half (CHOLMOD permutes an upper half with one transpose, a lower half with two; the
/// filters store both halves).
template <typename Scalar>
using Cholesky = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<Scalar>, Eigen::Upper>;
/// For a matrix whose factor fills little (the cut mesh of vtkCurvatureStrokeCoordinates, a
/// topological disk): CHOLMOD picks its simplicial or its supernodal factorisation by the
/// flops per entry of the factor. At low fill the supernodal one's cost per supernode
/// dominates (the brain at 1 mm, cut: 0.3 s supernodal, 0.1 s simplicial).
template <typename Scalar>
using LowFillCholesky = Eigen::CholmodDecomposition<Eigen::SparseMatrix<Scalar>, Eigen::Upper>;
/// The name given in messages and printed by the filters.
inline const char* CholeskyName()
{
  return "CHOLMOD supernodal LL^T";
}
/// CHOLMOD prints its own warnings (a matrix not positive definite) to stdout; the
/// filters report a failed factorisation with their own VTK message instead.
template <typename Solver>
void Quiet(Solver& solver)
{
  solver.cholmod().print = 0;
}
#else
template <typename Scalar>
using Cholesky = Eigen::SimplicialLDLT<Eigen::SparseMatrix<Scalar>, Eigen::Lower>;
template <typename Scalar>
using LowFillCholesky = Cholesky<Scalar>;
inline const char* CholeskyName()
{
  return "Eigen SimplicialLDLT";
}
template <typename Solver>
void Quiet(Solver&)
{
}
#endif

/**
 * The factorisation of a real symmetric positive definite matrix (as Cholesky<double>),
 * which tells the fill-reducing order it chose, or factors in the order given: a
 * matrix whose pattern contains another's can lend it its order (the other's indices
 * in the order they come), which saves that one the ordering. Without CHOLMOD the order
 * is not told (Order() is empty) and each factorisation orders its own.
 */
#ifdef VTKHATCHING_HAS_CHOLMOD
class OrderedCholesky
  : public Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Upper>
{
public:
  /// natural: factor in the order given (the matrix is ordered already)
  explicit OrderedCholesky(bool natural)
  {
    this->cholmod().print = 0;
    if (natural)
    {
      this->cholmod().nmethods = 1;
      this->cholmod().method[0].ordering = CHOLMOD_NATURAL;
    }
  }
  /// After analyzePattern: position k of the factor holds index Order()[k].
  std::vector<int> Order() const
  {
    if (!this->m_cholmodFactor || !this->m_cholmodFactor->Perm)
    {
      return std::vector<int>();
    }
    const int* perm = static_cast<const int*>(this->m_cholmodFactor->Perm);
    return std::vector<int>(perm, perm + this->m_cholmodFactor->n);
  }
};
#else
class OrderedCholesky : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper>
{
public:
  explicit OrderedCholesky(bool) {}
  std::vector<int> Order() const { return std::vector<int>(); }
};
#endif
}

#endif
// VTK-HeaderTest-Exclude: vtkHatchingSparseCholesky.h
