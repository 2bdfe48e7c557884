// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_AUTOMATIC_SOLVER_TRAITS_H
#define PME_AUTOMATIC_SOLVER_TRAITS_H

/// \file Automatic_solver_traits.h
/// The default solver: a factorization when its symbolic analysis says it
/// fits in memory, conjugate gradients otherwise; or one solver named at run time.

#include <Poisson_mesh_editing/Iterative_solver_traits.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/memory.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#ifdef PME_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#ifdef PME_HAS_PETSC
#include <Poisson_mesh_editing/Petsc_solver_traits.h>
#endif

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingSolvers
/// The solvers `Automatic_solver_traits` can run.
enum class Solver_kind
{
  Automatic,         ///< the factorization if it fits in the memory budget, conjugate gradients otherwise
  Cholmod,           ///< CHOLMOD supernodal (only when built with CHOLMOD, macro `PME_HAS_CHOLMOD`)
  Simplicial_ldlt,   ///< Eigen's `SimplicialLDLT`
  Conjugate_gradient, ///< `Conjugate_gradient_traits` with the given settings (Jacobi by default)
  Multigrid,          ///< `Conjugate_gradient_traits` with `Cg_preconditioner::Multigrid` (the given tolerance and iterations)
  Petsc               ///< `Petsc_solver_traits` (only when built with PETSc, macro `PME_HAS_PETSC`)
};

namespace internal {

// The default budget of the automatic choice: the factor may take what keeps
// this process within `share` of the memory it can reach (what it holds
// plus what the system has available), the rest left for the
// factorization's transient workspace and the algorithm's later arrays.
// Negative: unknown.
template <class = void>
inline double default_factor_budget(double share)
{
  const double held = resident_memory_bytes(), available = available_memory_bytes();
  if(!(available > 0.0)) return -1.0; // nothing to compare with: no limit
  return std::max(0.0, share * (held + available) - held);
}

// Whether the symmetric matrix A is screened (denoising): every row sums to
// a positive share of its diagonal (at least 1e-8), and 99% of the rows to
// at least 1e-4 of it. On such a matrix Jacobi-preconditioned conjugate
// gradients converge in about a hundred iterations whatever the size. A
// few rows may sum to less: on a noisy mesh, near-degenerate faces give
// their corners large cotangent weights (a noisy 1M-vertex sphere has 5
// rows under 1e-4, the lowest at 4.9e-5). A Laplacian held only at a few
// vertices (deformation, interpolation, merging) has rows summing to zero
// and needs thousands.
template <class = void>
inline bool is_screened(const Eigen::SparseMatrix<double>& A)
{
  Eigen::Index weak = 0;
  for(Eigen::Index k = 0; k < A.outerSize(); ++k)
  {
    double sum = 0.0, diagonal = 0.0;
    for(Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
    {
      sum += it.value();
      if(it.row() == k) diagonal = it.value();
    }
    if(!(sum >= 1e-8 * diagonal)) return false;
    if(!(sum >= 1e-4 * diagonal)) ++weak;
  }
  return A.outerSize() > 0 && weak <= A.outerSize() / 100;
}

template <class = void>
inline std::string gigabytes_text(double bytes)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GB", bytes / 1e9);
  return text;
}

// Eigen's SimplicialLDLT, with the size of its factor after the symbolic
// analysis (analyzePattern() sizes the factor's storage from the
// elimination tree's column counts before any value is computed).
class Counting_simplicial_ldlt : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>
{
public:
  double factor_nonzeros() const { return double(this->m_matrix.nonZeros()); }
};

#ifdef PME_HAS_CHOLMOD
// SuiteSparse's memory functions, through which every CHOLMOD allocation
// goes (the analysis's and the factorization's work arrays: some 300 MB at
// 1M vertices besides the factor), wrapped so that their large blocks are
// advised to come in huge pages as ours are (advise_huge_pages(); the
// manual's performance chapter measures the gain). Installed once, before
// the first factorization of an Automatic_cholmod; the wrappers call the
// functions they replaced (a caller's own ones included) and change nothing
// else; free is not wrapped. A caller that sets SuiteSparse's functions
// later replaces them, and loses only the advice.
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

// CHOLMOD's decomposition with a back-substitution that keeps its solution
// and work arrays from solve to solve (cholmod_solve2): Eigen's solve()
// calls cholmod_solve, which allocates them afresh each time, so that their
// pages (several times n x k doubles) are faulted in again on every
// iteration of a filter or frame of a morph.
class Automatic_cholmod : public Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>
{
  using Base = Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>;

public:
  Automatic_cholmod() { Suitesparse_huge_pages::install(); }
  Automatic_cholmod(const Automatic_cholmod&) = delete;
  Automatic_cholmod& operator=(const Automatic_cholmod&) = delete;
  ~Automatic_cholmod()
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
      internal::advise_huge_pages(L->x, L->xsize * sizeof(double));
    Base::factorize(A);
  }

  // The memory the numeric factorization will take, from the symbolic
  // analysis (after analyzePattern()): the supernodal factor's storage,
  // zeros of merged supernodes included, plus a fifth for the
  // factorization's workspace (it peaked at 1.11 to 1.19 times the
  // storage on the 1M-vertex sphere, whatever the supernode sizes).
  double factor_bytes()
  {
    const cholmod_factor* L = this->m_cholmodFactor;
    if(L && L->is_super) return 1.2 * 8.0 * double(L->xsize);
    return 1.6 * 8.0 * this->cholmod().lnz; // not supernodal: the nonzeros counted by the analysis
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
#endif

} // namespace internal

/// \ingroup PkgPoissonMeshEditingSolvers
/// The default model of `PoissonFactorizationTraits`
/// (`Default_solver_traits`), and the one behind the tools' `--solver NAME`.
///
/// With `Solver_kind::Automatic`, `factor()` runs the factorization's
/// symbolic analysis (CHOLMOD's, or Eigen's `SimplicialLDLT`'s without
/// CHOLMOD), estimates the memory of the numeric factorization from the
/// factor's nonzeros it reports, and factors only if the estimate is within
/// the memory budget; otherwise it keeps the matrix for conjugate gradients
/// (`Conjugate_gradient_traits`): preconditioned by multigrid
/// (`Solver_kind::Multigrid`) where the matrix is not screened (Dirichlet
/// systems, where the diagonal needs thousands of iterations), by the given
/// settings' preconditioner (the diagonal by default: a vector's memory)
/// where it is, and says so in `description()`, which the algorithms copy
/// into their reports (`solver`). The estimate: CHOLMOD's supernodal
/// factorization peaked at 1.11 to 1.19 times the factor's storage (8
/// bytes per entry of its supernodes, as the analysis sizes them; measured
/// at 1M vertices; the model uses 1.2); Eigen's `SimplicialLDLT` stores 12
/// bytes per nonzero. With another kind it runs that solver, and `factor()`
/// does no estimate. CHOLMOD runs here with the AMD ordering only (its own
/// choice, `Cholmod_supernodal_traits`, also tries METIS on large meshes:
/// slower to analyse than it saves, measured on the manual's solvers page)
/// and with larger supernodes than its defaults (faster to factor, for a
/// larger factor; the manual's performance page).
///
/// Every solver reaches the same solution within the conjugate-gradient
/// tolerance (default `1e-8` of the right-hand side); the factorizations
/// are faster wherever they fit (the manual's solvers page).
class Automatic_solver_traits
{
public:
  /// `kind`: what to run; `memory_budget`: bytes the factorization may take
  /// (0, the default: what keeps the process within a share `s` of the
  /// memory it can reach when `factor()` is called, `s (R + M) - R` for its
  /// resident memory `R` and the system's available memory `M`, from
  /// `/proc`; `s` is 0.6 for a screened matrix, where every row sums to a
  /// positive share of its diagonal (99% of them to at least 1e-4) and
  /// conjugate gradients converge in about a hundred iterations, and 0.9 otherwise, where they need thousands; no
  /// limit where the figures are not known); `cg`: the conjugate-gradient settings (tolerance,
  /// iterations). Throws `Invalid_input` for a negative or non-finite
  /// budget, and for `Solver_kind::Cholmod` in a build without CHOLMOD.
  explicit Automatic_solver_traits(Solver_kind kind = Solver_kind::Automatic, double memory_budget = 0.0,
                                   const Conjugate_gradient_traits& cg = Conjugate_gradient_traits())
    : kind_(kind), budget_(memory_budget), cg_(cg)
  {
    if(!(memory_budget >= 0.0 && memory_budget < 1e300))
      throw Invalid_input("automatic solver: the memory budget must be 0 (automatic) or a positive number of bytes, got " +
                          internal::number_text(memory_budget));
#ifndef PME_HAS_CHOLMOD
    if(kind == Solver_kind::Cholmod)
      throw Invalid_input("automatic solver: CHOLMOD was asked for, but the library was built without it (use ldlt or cg)");
#endif
#ifndef PME_HAS_PETSC
    if(kind == Solver_kind::Petsc)
      throw Invalid_input("automatic solver: PETSc was asked for, but this program was built without it (use ldlt or cg)");
#endif
  }

  /// The names the tools take for `--solver`: `auto`, `cholmod` (when
  /// built with CHOLMOD), `ldlt`, `cg` (Jacobi), `amg` (conjugate gradients
  /// with multigrid), `petsc` (when built with PETSc).
  static std::vector<std::string> names()
  {
    std::vector<std::string> n = {"auto"};
#ifdef PME_HAS_CHOLMOD
    n.push_back("cholmod");
#endif
    n.push_back("ldlt");
    n.push_back("cg");
    n.push_back("amg");
#ifdef PME_HAS_PETSC
    n.push_back("petsc");
#endif
    return n;
  }

  /// The kind named `name` (one of `names()`); throws `Invalid_input`
  /// naming it and listing the names otherwise.
  static Solver_kind kind_from_name(const std::string& name)
  {
    if(name == "auto") return Solver_kind::Automatic;
#ifdef PME_HAS_CHOLMOD
    if(name == "cholmod") return Solver_kind::Cholmod;
#endif
    if(name == "ldlt") return Solver_kind::Simplicial_ldlt;
    if(name == "cg") return Solver_kind::Conjugate_gradient;
    if(name == "amg") return Solver_kind::Multigrid;
#ifdef PME_HAS_PETSC
    if(name == "petsc") return Solver_kind::Petsc;
#endif
    throw Invalid_input("unknown solver '" + name + "' (the solvers: " + name_list() + ")");
  }

  /// `names()` separated by commas, for messages and help texts.
  static std::string name_list()
  {
    std::string list;
    for(const std::string& n : names()) list += (list.empty() ? "" : ", ") + n;
    return list;
  }

  /// Factors `A` (symmetric positive definite, both triangles stored; kept
  /// by reference for conjugate gradients) with the solver chosen as above.
  template <class = void>
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    state_ = std::make_shared<State>();
    State& s = *state_;
    Solver_kind run = kind_;
    if(run == Solver_kind::Automatic)
    {
      s.screened = internal::is_screened(A);
      s.budget = budget_ > 0.0 ? budget_ : internal::default_factor_budget(s.screened ? 0.6 : 0.9);
#ifdef PME_HAS_CHOLMOD
      run = Solver_kind::Cholmod;
#else
      run = Solver_kind::Simplicial_ldlt;
#endif
    }
#ifdef PME_HAS_CHOLMOD
    if(run == Solver_kind::Cholmod)
    {
      s.cholmod = std::make_shared<internal::Automatic_cholmod>();
      s.cholmod->setMode(Eigen::CholmodSupernodalLLt);
      s.cholmod->cholmod().print = 0; // failures are ours to report
      // AMD only: CHOLMOD's own choice also tries METIS on large meshes,
      // whose analysis costs more than it saves in the factorization (the
      // manual's performance chapter, on 1M and 10M vertices).
      s.cholmod->cholmod().nmethods = 1;
      s.cholmod->cholmod().method[0].ordering = CHOLMOD_AMD;
      // Larger supernodes than CHOLMOD's defaults (4, 16, 48 columns and
      // 80%, 10%, 5% of zeros allowed): on a mesh's matrix most supernodes
      // are small, and merging them into blocks its dense kernels run well
      // on makes the factorization faster, for a larger factor (measured in
      // the manual's performance chapter, "Larger supernodes").
      s.cholmod->cholmod().nrelax[0] = 16;
      s.cholmod->cholmod().nrelax[1] = 64;
      s.cholmod->cholmod().nrelax[2] = 128;
      s.cholmod->cholmod().zrelax[0] = 0.8;
      s.cholmod->cholmod().zrelax[1] = 0.2;
      s.cholmod->cholmod().zrelax[2] = 0.1;
      if(const std::optional<bool> factored =
           analyze_and_factor(s.cholmod, A, Solver_kind::Cholmod, [&] { return s.cholmod->factor_bytes(); }))
        return *factored;
    }
#endif
#ifdef PME_HAS_PETSC
    if(run == Solver_kind::Petsc)
    {
      s.chosen = Solver_kind::Petsc;
      s.petsc = std::make_shared<Petsc_solver_traits>();
      return s.petsc->factor(A);
    }
#endif
    if(run == Solver_kind::Simplicial_ldlt)
    {
      s.ldlt = std::make_shared<internal::Counting_simplicial_ldlt>();
      if(const std::optional<bool> factored =
           analyze_and_factor(s.ldlt, A, Solver_kind::Simplicial_ldlt, [&] { return 12.0 * s.ldlt->factor_nonzeros(); }))
        return *factored;
    }
    // Not factored: conjugate gradients, with multigrid where the matrix is
    // not screened (Dirichlet systems: tens of iterations, not thousands)
    // or where it was named; the diagonal on screened systems (about a
    // hundred iterations without any set-up, and no hierarchy in memory).
    const bool multigrid = run == Solver_kind::Multigrid || (kind_ == Solver_kind::Automatic && !s.screened);
    s.chosen = multigrid ? Solver_kind::Multigrid : Solver_kind::Conjugate_gradient;
    s.cg = std::make_shared<Conjugate_gradient_traits>(
      multigrid ? Conjugate_gradient_traits(cg_.tolerance(), cg_.max_iterations(), Cg_preconditioner::Multigrid) : cg_);
    return s.cg->factor(A);
  }

  /// Solves `A X = B`; conjugate gradients start from `X` (see
  /// `Conjugate_gradient_traits::solve()`), a factorization overwrites it.
  template <class = void>
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    if(!state_) return false;
    const State& s = *state_;
#ifdef PME_HAS_CHOLMOD
    if(s.cholmod)
    {
      return s.cholmod->info() == Eigen::Success && s.cholmod->solve_into(B, X);
    }
#endif
    if(s.ldlt)
    {
      X = s.ldlt->solve(B);
      return s.ldlt->info() == Eigen::Success;
    }
#ifdef PME_HAS_PETSC
    if(s.petsc) return s.petsc->solve(B, X);
#endif
    return s.cg && s.cg->solve(B, X);
  }

  /// The solver the last `factor()` chose (`Solver_kind::Automatic` before any).
  Solver_kind chosen() const { return state_ ? state_->chosen : Solver_kind::Automatic; }

  /// The name in messages: the chosen solver's.
  std::string name() const
  {
    switch(chosen())
    {
    case Solver_kind::Cholmod: return "CHOLMOD supernodal";
    case Solver_kind::Simplicial_ldlt: return "Eigen SimplicialLDLT";
    case Solver_kind::Conjugate_gradient:
    case Solver_kind::Multigrid: return state_->cg->name();
#ifdef PME_HAS_PETSC
    case Solver_kind::Petsc: return state_->petsc->name();
#endif
    default: return "automatic solver";
    }
  }

  /// The estimated memory of the factorization, in bytes (0 when no
  /// symbolic analysis was run: conjugate gradients asked for by name).
  double estimated_factor_bytes() const { return state_ ? state_->estimate : 0.0; }

  /// The budget the automatic choice compared it with (negative with a
  /// named kind, or where the memory figures are not known: no limit).
  double memory_budget_bytes() const { return state_ ? state_->budget : -1.0; }

  /// Whether the automatic choice found the matrix screened (see the constructor).
  bool screened() const { return state_ && state_->screened; }

  /// Iterations of the last conjugate-gradient solve (0 with a factorization).
  int last_iterations() const
  {
#ifdef PME_HAS_PETSC
    if(state_ && state_->petsc) return state_->petsc->last_iterations();
#endif
    return state_ && state_->cg ? state_->cg->last_iterations() : 0;
  }

  /// What was chosen and why, for reports: for example "CHOLMOD supernodal
  /// (automatic: factor about 0.83 GB, budget 16.10 GB)" or "conjugate
  /// gradients (Jacobi) (automatic: a CHOLMOD supernodal factor would take
  /// about 31.02 GB, more than the budget of 16.10 GB)".
  std::string description() const
  {
    if(!state_ || kind_ != Solver_kind::Automatic) return name();
    const State& s = *state_;
    const std::string budget = internal::gigabytes_text(s.budget);
    if(s.chosen != Solver_kind::Conjugate_gradient && s.chosen != Solver_kind::Multigrid)
      return name() + " (automatic: factor about " + internal::gigabytes_text(s.estimate) +
             (s.budget >= 0.0 ? ", budget " + budget + ")" : ", no memory figure to compare with)");
#ifdef PME_HAS_CHOLMOD
    const char* factorization = "CHOLMOD supernodal";
#else
    const char* factorization = "Eigen SimplicialLDLT";
#endif
    return name() + " (automatic: a " + factorization + " factor would take about " +
           internal::gigabytes_text(s.estimate) + ", more than the budget of " + budget + ")";
  }

private:
  // The symbolic analysis of A by `solver`, the estimate `bytes()` from it,
  // then the numeric factorization unless the automatic choice finds the
  // estimate over the budget: then nothing (and `solver` released), for
  // conjugate gradients; otherwise whether the factorization succeeded.
  template <class Solver, class Bytes>
  std::optional<bool> analyze_and_factor(std::shared_ptr<Solver>& solver, const Eigen::SparseMatrix<double>& A,
                                         Solver_kind kind, const Bytes& bytes)
  {
    State& s = *state_;
    solver->analyzePattern(A);
    if(solver->info() != Eigen::Success) return false;
    s.estimate = bytes();
    if(kind_ == Solver_kind::Automatic && s.budget >= 0.0 && s.estimate > s.budget)
    {
      solver.reset();
      return std::nullopt;
    }
    s.chosen = kind;
    solver->factorize(A);
    return solver->info() == Eigen::Success;
  }

  struct State
  {
    Solver_kind chosen = Solver_kind::Automatic;
    double estimate = 0.0, budget = -1.0;
    bool screened = false;
#ifdef PME_HAS_CHOLMOD
    std::shared_ptr<internal::Automatic_cholmod> cholmod;
#endif
    std::shared_ptr<internal::Counting_simplicial_ldlt> ldlt;
    std::shared_ptr<Conjugate_gradient_traits> cg;
#ifdef PME_HAS_PETSC
    std::shared_ptr<Petsc_solver_traits> petsc;
#endif
  };

  Solver_kind kind_;
  double budget_;
  Conjugate_gradient_traits cg_;
  std::shared_ptr<State> state_; // a fresh one per factor(): copies made before stay valid
};

} // namespace Poisson_mesh_editing

#endif // PME_AUTOMATIC_SOLVER_TRAITS_H
