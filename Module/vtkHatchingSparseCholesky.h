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
// OpenBLAS's thread count is looked up at run time (it is not what the module links)
#if defined(VTKHATCHING_HAS_CHOLMOD) && defined(__has_include)
#if __has_include(<dlfcn.h>)
#include <dlfcn.h>
#define VTKHATCHING_HAS_DLSYM 1
#endif
#endif
#ifndef VTKHATCHING_HAS_DLSYM
#define VTKHATCHING_HAS_DLSYM 0
#endif
// CHOLMOD's large blocks on transparent huge pages (Linux's madvise)
#if defined(VTKHATCHING_HAS_CHOLMOD) && defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif
#if defined(VTKHATCHING_HAS_CHOLMOD) && defined(MADV_HUGEPAGE)
#define VTKHATCHING_HAS_HUGE_PAGES 1
#include <cstdint>
#include <cstdlib>
#include <mutex>
#else
#define VTKHATCHING_HAS_HUGE_PAGES 0
#endif

namespace vtkHatchingSparse
{
#if VTKHATCHING_HAS_DLSYM
/// A function of the BLAS loaded, or null: in the global scope, else in OpenBLAS's
/// library or the system's BLAS when they are loaded already (into a Python process, for
/// example, whose extension modules load privately)
inline void* FindBlasFunction(const char* name)
{
  if (void* found = dlsym(RTLD_DEFAULT, name))
  {
    return found;
  }
  for (const char* library : { "libopenblas.so.0", "libblas.so.3" })
  {
    if (void* handle = dlopen(library, RTLD_LAZY | RTLD_NOLOAD))
    {
      void* found = dlsym(handle, name);
      dlclose(handle); // (still loaded: CHOLMOD uses it)
      if (found)
      {
        return found;
      }
    }
  }
  return nullptr;
}
#endif

/**
 * While it lives, the factorisations run on the calling thread alone: OpenMP regions it
 * opens get one thread (no active levels of parallelism and a thread count of one,
 * settings of the calling thread only: a region takes the calling thread at once, where
 * dynamic adjustment asked the system for its load in each region that wanted threads),
 * and OpenBLAS, where it is the BLAS loaded, uses one thread (a setting of the process,
 * found at run time; other BLAS libraries are left as they are). Both are restored after.
 * Why: on a surface mesh CHOLMOD's supernodes are small. Factoring the brain at 1 mm it
 * opens about 200,000 OpenMP regions per factorisation, asking for a fixed number of
 * threads (4 in Debian's build) whatever OMP_NUM_THREADS says, and makes as many BLAS
 * calls of a few microseconds each. Extra threads there wait and spin between regions
 * and calls: with OpenBLAS's two threads on a 2-core machine the two curvature filters
 * took 1.6 times the processor time of one thread (6.6 s against 4.2 s on the brain at
 * 1 mm) for 3% less wall-clock time.
 */
class CallingThreadOnly
{
public:
  CallingThreadOnly()
  {
#ifdef VTKHATCHING_HAS_OPENMP
    this->Levels = omp_get_max_active_levels();
    this->Threads = omp_get_max_threads();
    omp_set_max_active_levels(0);
    omp_set_num_threads(1);
#endif
#if VTKHATCHING_HAS_DLSYM
    using Get = int (*)();
    this->SetBlasThreads =
      reinterpret_cast<SetThreads>(FindBlasFunction("openblas_set_num_threads"));
    const Get get = reinterpret_cast<Get>(FindBlasFunction("openblas_get_num_threads"));
    if (this->SetBlasThreads && get)
    {
      this->BlasThreads = get();
      this->SetBlasThreads(1);
    }
    else
    {
      this->SetBlasThreads = nullptr;
    }
#endif
  }
  ~CallingThreadOnly()
  {
#ifdef VTKHATCHING_HAS_OPENMP
    omp_set_num_threads(this->Threads);
    omp_set_max_active_levels(this->Levels);
#endif
#if VTKHATCHING_HAS_DLSYM
    if (this->SetBlasThreads)
    {
      this->SetBlasThreads(this->BlasThreads);
    }
#endif
  }
  CallingThreadOnly(const CallingThreadOnly&) = delete;
  CallingThreadOnly& operator=(const CallingThreadOnly&) = delete;

private:
#ifdef VTKHATCHING_HAS_OPENMP
  int Levels = 1;
  int Threads = 1;
#endif
#if VTKHATCHING_HAS_DLSYM
  using SetThreads = void (*)(int);
  SetThreads SetBlasThreads = nullptr;
  int BlasThreads = 1;
#endif
};

/**
 * While one lives, CHOLMOD's blocks of 4 MiB and more are allocated on transparent huge
 * pages where the kernel offers them on request (Linux's madvise mode, Debian's
 * default): the blocks are the C library's own (SuiteSparse_config's malloc, calloc and
 * realloc call them and then advise the kernel; free is unchanged), so a block freed
 * after the last one is gone is freed as any other.
 * Why: a factor of the brain at 1 mm holds 8 million entries (68 MB real, 127 MB
 * complex), new for each factorisation (the C library maps blocks that large afresh and
 * unmaps them when freed), and CHOLMOD writes them in its first pass. Faulting that in
 * 4 KiB pages cost more than the arithmetic on a virtual machine: the direction field's
 * factorisation took 1.13 s on small pages and 0.66 s on huge ones, the stroke
 * coordinates' first 0.65 s and 0.29 s (the later ones, which reuse the factor, 0.3 s
 * either way).
 * SuiteSparse_config is the process's: the hooks are installed only where they are the C
 * library's functions (never over an application's own), by the first of the filters
 * running at once, and put back by the last, so that no hook of this module outlives it.
 */
class LargeBlocksOnHugePages
{
public:
  LargeBlocksOnHugePages()
  {
#if VTKHATCHING_HAS_HUGE_PAGES
    Installation& state = Shared();
    const std::lock_guard<std::mutex> lock(state.Mutex);
    if (state.Users++ == 0 && SuiteSparse_config.malloc_func == &std::malloc &&
      SuiteSparse_config.calloc_func == &std::calloc &&
      SuiteSparse_config.realloc_func == &std::realloc)
    {
      SuiteSparse_config.malloc_func = &Malloc;
      SuiteSparse_config.calloc_func = &Calloc;
      SuiteSparse_config.realloc_func = &Realloc;
      state.Hooked = true;
    }
#endif
  }
  ~LargeBlocksOnHugePages()
  {
#if VTKHATCHING_HAS_HUGE_PAGES
    Installation& state = Shared();
    const std::lock_guard<std::mutex> lock(state.Mutex);
    if (--state.Users == 0 && state.Hooked)
    {
      SuiteSparse_config.malloc_func = &std::malloc;
      SuiteSparse_config.calloc_func = &std::calloc;
      SuiteSparse_config.realloc_func = &std::realloc;
      state.Hooked = false;
    }
#endif
  }
  LargeBlocksOnHugePages(const LargeBlocksOnHugePages&) = delete;
  LargeBlocksOnHugePages& operator=(const LargeBlocksOnHugePages&) = delete;

private:
#if VTKHATCHING_HAS_HUGE_PAGES
  /// Who holds the hooks: the filters factoring now, and whether theirs are installed
  struct Installation
  {
    std::mutex Mutex;
    int Users = 0;
    bool Hooked = false;
  };
  static Installation& Shared()
  {
    static Installation installation;
    return installation;
  }
  /// The whole pages inside a block, advised (a hint: a kernel without huge pages on
  /// request ignores or refuses it, and the block stays on small pages)
  static void* Advise(void* block, std::size_t size)
  {
    const std::size_t large = std::size_t(4) << 20;
    if (block && size >= large)
    {
      const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
      const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(block);
      const std::uintptr_t first = (start + page - 1) / page * page;
      const std::uintptr_t last = (start + size) / page * page;
      if (last > first)
      {
        madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
      }
    }
    return block;
  }
  static void* Malloc(std::size_t size)
  {
    return Advise(std::malloc(size), size);
  }
  static void* Calloc(std::size_t count, std::size_t size)
  {
    return Advise(std::calloc(count, size), count * size);
  }
  static void* Realloc(void* block, std::size_t size)
  {
    return Advise(std::realloc(block, size), size);
  }
#endif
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
 * Lets CHOLMOD merge three times as many columns into a supernode as its defaults allow
 * (a supernode of fewer than 12 columns always takes its child, of fewer than 48 or 144
 * while at most 80% or 10% of the merged block is zero, else 5%). The factor holds more
 * entries and flops, but has far fewer supernodes, and on a surface mesh the cost of a
 * real factorisation is in its supernodes (an OpenMP region and a few BLAS calls each)
 * as much as in its flops: the stroke coordinates' systems of the brain at 1 mm took
 * 0.28 s to 0.30 s per factorisation instead of 0.37 s to 0.40 s. Not for the complex
 * systems, whose four times the flops per entry outweigh that (the same time or more).
 */
template <typename Solver>
void Amalgamate(Solver& solver)
{
#ifdef VTKHATCHING_HAS_CHOLMOD
  cholmod_common& common = solver.cholmod();
  for (int k = 0; k < 3; ++k)
  {
    common.nrelax[k] *= 3;
  }
#else
  (void)solver;
#endif
}
}

#endif
// VTK-HeaderTest-Exclude: vtkHatchingSparseCholesky.h
