// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_CHOLMOD_SUPERNODAL_TRAITS_H
#define PME_CHOLMOD_SUPERNODAL_TRAITS_H

/// \file Cholmod_supernodal_traits.h
/// CHOLMOD's supernodal Cholesky factorization as a solver model (`cholmod` in `Automatic_solver_traits`).
/// The program links CHOLMOD (the package's target does when SuiteSparse is
/// found, and then defines `PME_HAS_CHOLMOD`, which makes it the default's factorization).

#include <Poisson_mesh_editing/internal/base/memory.h>
#include <Poisson_mesh_editing/internal/solvers/split_factorization.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstddef>
#include <memory>
#include <mutex>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingSolvers
/// How `Cholmod_supernodal_traits` orders and groups the matrix.
enum class Cholmod_ordering
{
  /// AMD only, and larger supernodes than CHOLMOD's defaults (up to 16, 64
  /// and 128 columns where 80%, 20% and 10% of their entries may be zeros):
  /// faster to analyse and to factor on mesh matrices, for a larger factor
  /// (the manual's solvers and performance pages). The default, and what
  /// the automatic choice runs.
  Amd_large_supernodes,
  /// CHOLMOD's own choice: AMD, and METIS as well on large matrices, with
  /// its default supernodes: a smaller factor whose analysis can cost more
  /// than it saves, unless a run makes many solves on a large mesh.
  Cholmod_default
};

namespace internal {

// SuiteSparse's memory functions, through which every CHOLMOD allocation
// goes (the analysis's and the factorization's work arrays: some 300 MB at
// 1M vertices besides the factor), wrapped so that their large blocks are
// advised to come in huge pages as ours are (advise_huge_pages(); the
// manual's performance chapter measures the gain). Installed once, before
// the first CHOLMOD factorization; the wrappers call the functions they
// replaced (a caller's own ones included) and change nothing else; free is
// not wrapped. A caller that sets SuiteSparse's functions later replaces
// them, and loses only the advice.
template <class = void>
struct Suitesparse_huge_pages
{
  // the functions the wrappers call: SuiteSparse's before install()
  struct Functions
  {
    void* (*malloc)(std::size_t) = nullptr;
    void* (*calloc)(std::size_t, std::size_t) = nullptr;
    void* (*realloc)(void*, std::size_t) = nullptr;
  };
  static Functions& next()
  {
    static Functions f;
    return f;
  }
  static void* advised_malloc(std::size_t bytes)
  {
    void* p = next().malloc(bytes);
    advise_huge_pages(p, bytes);
    return p;
  }
  static void* advised_calloc(std::size_t count, std::size_t size)
  {
    void* p = next().calloc(count, size);
    if(size != 0 && count <= std::size_t(-1) / size) advise_huge_pages(p, count * size);
    return p;
  }
  static void* advised_realloc(void* block, std::size_t bytes)
  {
    void* p = next().realloc(block, bytes);
    advise_huge_pages(p, bytes);
    return p;
  }
  static void install()
  {
    static std::once_flag once;
    std::call_once(once, [] {
      Functions& f = next();
#if SUITESPARSE_MAIN_VERSION >= 7
      f.malloc = SuiteSparse_config_malloc_func_get();
      f.calloc = SuiteSparse_config_calloc_func_get();
      f.realloc = SuiteSparse_config_realloc_func_get();
      if(!f.malloc || !f.calloc || !f.realloc) return; // no memory functions: nothing to wrap
      SuiteSparse_config_malloc_func_set(&advised_malloc);
      SuiteSparse_config_calloc_func_set(&advised_calloc);
      SuiteSparse_config_realloc_func_set(&advised_realloc);
#else
      f.malloc = SuiteSparse_config.malloc_func;
      f.calloc = SuiteSparse_config.calloc_func;
      f.realloc = SuiteSparse_config.realloc_func;
      if(!f.malloc || !f.calloc || !f.realloc) return;
      SuiteSparse_config.malloc_func = &advised_malloc;
      SuiteSparse_config.calloc_func = &advised_calloc;
      SuiteSparse_config.realloc_func = &advised_realloc;
#endif
    });
  }
};

// CHOLMOD's decomposition through Eigen, with a back-substitution that
// keeps its solution and work arrays from solve to solve (cholmod_solve2):
// Eigen's solve() calls cholmod_solve, which allocates them afresh each
// time, so that their pages (several times n x k doubles) are faulted in
// again on every iteration of a filter or frame of a morph.
template <class = void>
class Cholmod_decomposition : public Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>
{
  using Base = Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>;

public:
  explicit Cholmod_decomposition(Cholmod_ordering ordering)
  {
    Suitesparse_huge_pages<>::install();
    this->setMode(Eigen::CholmodSupernodalLLt);
    // No messages of CHOLMOD's own on the user's terminal (they name its
    // source files): a failure is reported by factor() / solve() and turned
    // into a Solver_failure with a message of ours.
    this->cholmod().print = 0;
    if(ordering == Cholmod_ordering::Amd_large_supernodes)
    {
      // AMD only: CHOLMOD's own choice also tries METIS on large meshes,
      // whose analysis costs more than it saves in the factorization.
      this->cholmod().nmethods = 1;
      this->cholmod().method[0].ordering = CHOLMOD_AMD;
      // Larger supernodes than CHOLMOD's defaults (4, 16, 48 columns and
      // 80%, 10%, 5% of zeros allowed): on a mesh's matrix most supernodes
      // are small, and merging them into blocks its dense kernels run well
      // on makes the factorization faster, for a larger factor.
      this->cholmod().nrelax[0] = 16;
      this->cholmod().nrelax[1] = 64;
      this->cholmod().nrelax[2] = 128;
      this->cholmod().zrelax[0] = 0.8;
      this->cholmod().zrelax[1] = 0.2;
      this->cholmod().zrelax[2] = 0.1;
    }
  }
  Cholmod_decomposition(const Cholmod_decomposition&) = delete;
  Cholmod_decomposition& operator=(const Cholmod_decomposition&) = delete;
  ~Cholmod_decomposition()
  {
    for(cholmod_dense** d : {&x_, &y_, &e_})
      if(*d) cholmod_free_dense(d, &this->cholmod());
  }

  // Eigen's factorize(A), with the numeric factor's storage allocated
  // first and advised to come in huge pages (internal::advise_huge_pages):
  // CHOLMOD would allocate it inside the factorization and fill its pages
  // (8 bytes per factor nonzero) one fault at a time.
  void factorize(const Eigen::SparseMatrix<double>& A)
  {
    cholmod_factor* L = this->m_cholmodFactor;
    if(L && L->is_super && L->xtype == CHOLMOD_PATTERN &&
       cholmod_change_factor(CHOLMOD_REAL, 1, 1, 1, 1, L, &this->cholmod()) && L->x)
      advise_huge_pages(L->x, L->xsize * sizeof(double));
    Base::factorize(A);
  }

  // The memory the numeric factorization will take, from the symbolic
  // analysis (after analyzePattern()): the supernodal factor's storage,
  // zeros of merged supernodes included, plus a fifth for the
  // factorization's workspace (the manual's solvers page measures the
  // peak against the storage).
  double factor_bytes() const
  {
    const cholmod_factor* L = this->m_cholmodFactor;
    if(L && L->is_super) return 1.2 * 8.0 * double(L->xsize);
    return 1.6 * 8.0 * const_cast<Cholmod_decomposition*>(this)->cholmod().lnz; // not supernodal: the nonzeros counted by the analysis
  }

  // A X = B for every column of B (after a successful factorization);
  // false if CHOLMOD fails. Not for concurrent calls (nor is Eigen's).
  bool solve_into(const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
  {
    if(!this->m_cholmodFactor || B.rows() != Eigen::Index(this->m_cholmodFactor->n)) return false;
    cholmod_dense b;
    b.nrow = std::size_t(B.rows());
    b.ncol = std::size_t(B.cols());
    b.nzmax = b.nrow * b.ncol;
    b.d = b.nrow;
    b.x = const_cast<double*>(B.data()); // read only (CHOLMOD's interface is not const)
    b.z = nullptr;
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    if(!cholmod_solve2(CHOLMOD_A, this->m_cholmodFactor, &b, nullptr, &x_, nullptr, &y_, &e_, &this->cholmod()) || !x_)
      return false;
    X = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x_->x), B.rows(), B.cols());
    return true;
  }

private:
  cholmod_dense* x_ = nullptr; // the solution, then CHOLMOD's work arrays
  cholmod_dense* y_ = nullptr;
  cholmod_dense* e_ = nullptr;
};

} // namespace internal

/// \ingroup PkgPoissonMeshEditingSolvers
/// CHOLMOD's supernodal Cholesky factorization (SuiteSparse), through
/// Eigen's `CholmodSupport`, with a back-substitution that keeps its work
/// arrays from solve to solve and the factor's storage advised to come in
/// huge pages. The program must link CHOLMOD (the package's
/// `Poisson_mesh_editing::Poisson_mesh_editing` target does where
/// SuiteSparse was found, macro `PME_HAS_CHOLMOD`). Model of
/// `PoissonFactorizationTraits` and of its split form (`analyze(A)`,
/// `factor_bytes()`, `factorize(A)` after `analyze(A)`). `Automatic_solver_traits` runs it
/// as `cholmod` (rank 20: its automatic factorization) where
/// `PME_HAS_CHOLMOD` is defined.
class Cholmod_supernodal_traits : public internal::Split_factorization<internal::Cholmod_decomposition<>>
{
public:
  /// `ordering`: see `Cholmod_ordering`.
  explicit Cholmod_supernodal_traits(Cholmod_ordering ordering = Cholmod_ordering::Amd_large_supernodes)
    : ordering_(ordering)
  {}

  /// The symbolic analysis of `A` in a fresh decomposition (copies made before stay valid).
  template <class = void>
  bool analyze(const Eigen::SparseMatrix<double>& A)
  {
    return this->analyze_with(A, ordering_);
  }
  /// The numeric factorization's memory estimate after `analyze()`: 1.2
  /// times the supernodal factor's storage (8 bytes per entry of its
  /// supernodes).
  double factor_bytes() const { return this->solver_ ? this->solver_->factor_bytes() : 0.0; }
  /// Analysis and factorization.
  template <class = void>
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    return analyze(A) && this->factorize(A);
  }
  /// `A X = B` for every column of `B`. Not for concurrent calls on one
  /// object (CHOLMOD's work arrays are kept).
  template <class = void>
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    return this->factored() && this->solver_->solve_into(B, X);
  }
  /// The name in messages.
  static const char* name() { return "CHOLMOD supernodal"; }
  /// The ordering.
  Cholmod_ordering ordering() const { return ordering_; }

private:
  Cholmod_ordering ordering_;
};

} // namespace Poisson_mesh_editing

#endif // PME_CHOLMOD_SUPERNODAL_TRAITS_H
