// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_AUTOMATIC_SOLVER_TRAITS_H
#define PME_AUTOMATIC_SOLVER_TRAITS_H

/// \file Automatic_solver_traits.h
/// The default solver: a factorization when its symbolic analysis says it
/// fits in memory, conjugate gradients otherwise; or one solver named at run time.

#include <Poisson_mesh_editing/Eigen_simplicial_ldlt_traits.h>
#include <Poisson_mesh_editing/Iterative_solver_traits.h>
#include <Poisson_mesh_editing/Solver_registry.h>
#include <Poisson_mesh_editing/Sparse_solver_traits.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/base/memory.h>
#ifdef PME_HAS_CHOLMOD
// the default's factorization where the package found SuiteSparse
#include <Poisson_mesh_editing/Cholmod_supernodal_traits.h>
#endif

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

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

} // namespace internal

/// \ingroup PkgPoissonMeshEditingSolvers
/// The default model of `PoissonFactorizationTraits`
/// (`Default_solver_traits`), and the one behind the tools' `--solver NAME`.
///
/// It runs its own solvers by name (`cholmod` where `PME_HAS_CHOLMOD` is
/// defined, `ldlt`, `cg`, `amg`) and those of the `Solver_registry`, where
/// each further backend's header registers itself (`petsc` where the
/// program includes `Petsc_solver_traits.h`; a user's own the same way), so
/// a new backend changes no line here; a registered factorization of
/// higher automatic rank than its own replaces it in the automatic choice.
///
/// With `"auto"` (the default), `factor()` runs the symbolic analysis of
/// its factorization (CHOLMOD's, or Eigen's `SimplicialLDLT`'s without
/// CHOLMOD), reads the memory estimate of the
/// numeric factorization it gives (`factor_bytes()`), and factors only if
/// the estimate is within the memory budget; otherwise it keeps the matrix
/// for conjugate gradients (`Conjugate_gradient_traits`): preconditioned by
/// multigrid (`amg`) where the matrix is not screened (Dirichlet systems,
/// where the diagonal needs thousands of iterations), by the given
/// settings' preconditioner (the diagonal by default: a vector's memory)
/// where it is, and says so in `description()`, which the algorithms copy
/// into their reports (`solver`). With another name it runs that solver,
/// and `factor()` compares no estimate with a budget.
///
/// Every solver reaches the same solution within the conjugate-gradient
/// tolerance (default `1e-8` of the right-hand side); the factorizations
/// are faster wherever they fit (the manual's solvers page).
class Automatic_solver_traits
{
public:
  /// `solver`: what to run, `"auto"` or a name of `names()`;
  /// `memory_budget`: bytes the factorization may take (0, the default:
  /// what keeps the process within a share `s` of the memory it can reach
  /// when `factor()` is called, `s (R + M) - R` for its resident memory `R`
  /// and the system's available memory `M`, from `/proc`; `s` is 0.6 for a
  /// screened matrix, where every row sums to a positive share of its
  /// diagonal (99% of them to at least 1e-4) and conjugate gradients
  /// converge in about a hundred iterations, and 0.9 otherwise, where they
  /// need thousands; no limit where the figures are not known); `cg`: the
  /// conjugate-gradient settings (tolerance, iterations, preconditioner).
  /// Throws `Invalid_input` for a negative or non-finite budget, and for a
  /// name not in `names()` (naming it and listing them).
  explicit Automatic_solver_traits(std::string solver = "auto", double memory_budget = 0.0,
                                   const Conjugate_gradient_traits& cg = Conjugate_gradient_traits())
    : solver_(std::move(solver)), budget_(memory_budget), cg_(cg)
  {
    if(!(memory_budget >= 0.0 && memory_budget < 1e300))
      throw Invalid_input("automatic solver: the memory budget must be 0 (automatic) or a positive number of bytes, got " +
                          internal::number_text(memory_budget));
    const std::vector<std::string> all = names();
    if(std::find(all.begin(), all.end(), solver_) == all.end())
      throw Invalid_input("unknown solver '" + solver_ + "' (the solvers: " + name_list() + ")");
  }

  /// The names the tools take for `--solver`: `auto`, this model's own
  /// solvers (`cholmod` where `PME_HAS_CHOLMOD` is defined, `ldlt`, `cg`,
  /// `amg`), then the backends of the `Solver_registry` (for example
  /// `petsc`, where the program includes `Petsc_solver_traits.h`).
  static std::vector<std::string> names()
  {
    std::vector<std::string> n = {"auto"};
    for(const char* own : own_names()) n.push_back(own);
    for(const Solver_backend& b : Solver_registry::backends()) n.push_back(b.name);
    return n;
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
    if(solver_ != "auto")
    {
      s.chosen = solver_;
      s.solver = make_solver(solver_);
      if(!s.solver || !s.solver->analyze(A)) return false;
      s.estimate = std::max(0.0, s.solver->factor_bytes());
      return s.solver->factorize(A);
    }
    s.screened = internal::is_screened(A);
    s.budget = budget_ > 0.0 ? budget_ : internal::default_factor_budget(s.screened ? 0.6 : 0.9);
    // this model's own factorization, or a registered one of higher rank
    std::string best = own_names().front();
    const std::vector<Solver_backend> registered = Solver_registry::backends();
    if(!registered.empty() && registered.front().automatic_rank > own_factorization_rank())
      best = registered.front().name;
    std::unique_ptr<Runtime_factorization> f = make_solver(best);
    s.factorization = f->name();
    if(!f->analyze(A)) return false;
    s.estimate = f->factor_bytes();
    if(!(s.budget >= 0.0 && s.estimate > s.budget))
    {
      s.chosen = best;
      s.solver = std::move(f);
      return s.solver->factorize(A);
    }
    f.reset(); // the analysis's memory, before conjugate gradients set up
    // Not factored: conjugate gradients, with multigrid where the matrix is
    // not screened (Dirichlet systems: tens of iterations, not thousands);
    // the given preconditioner (the diagonal by default) on screened
    // systems (about a hundred iterations without any set-up, and no
    // hierarchy in memory).
    s.chosen = s.screened ? "cg" : "amg";
    s.solver = make_solver(s.chosen);
    return s.solver->factorize(A);
  }

  /// Solves `A X = B`; conjugate gradients start from `X` (see
  /// `Conjugate_gradient_traits::solve()`), a factorization overwrites it.
  template <class = void>
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    return state_ && state_->solver && state_->solver->solve(B, X);
  }

  /// The registered name of the solver the last `factor()` ran (`"cholmod"`,
  /// `"ldlt"`, `"cg"`, `"amg"`, ...; `"auto"` before any).
  std::string chosen() const { return state_ && !state_->chosen.empty() ? state_->chosen : "auto"; }

  /// The name in messages: the chosen solver's.
  std::string name() const
  {
    return state_ && state_->solver ? state_->solver->name() : std::string("automatic solver");
  }

  /// The estimated memory of the factorization, in bytes (0 when no
  /// symbolic analysis gave one: an iterative solver asked for by name).
  double estimated_factor_bytes() const { return state_ ? state_->estimate : 0.0; }

  /// The budget the automatic choice compared it with (negative with a
  /// named solver, or where the memory figures are not known: no limit).
  double memory_budget_bytes() const { return state_ ? state_->budget : -1.0; }

  /// Whether the automatic choice found the matrix screened (see the constructor).
  bool screened() const { return state_ && state_->screened; }

  /// Iterations of the last iterative solve (0 with a factorization).
  int last_iterations() const { return state_ && state_->solver ? state_->solver->last_iterations() : 0; }

  /// What was chosen and why, for reports: for example "CHOLMOD supernodal
  /// (automatic: factor about 0.83 GB, budget 16.10 GB)" or "conjugate
  /// gradients (Jacobi) (automatic: a CHOLMOD supernodal factor would take
  /// about 31.02 GB, more than the budget of 16.10 GB)".
  std::string description() const
  {
    if(!state_ || solver_ != "auto") return name();
    const State& s = *state_;
    const std::string budget = internal::gigabytes_text(s.budget);
    if(s.chosen != "cg" && s.chosen != "amg")
      return name() + " (automatic: factor about " + internal::gigabytes_text(s.estimate) +
             (s.budget >= 0.0 ? ", budget " + budget + ")" : ", no memory figure to compare with)");
    return name() + " (automatic: a " + s.factorization + " factor would take about " +
           internal::gigabytes_text(s.estimate) + ", more than the budget of " + budget + ")";
  }

private:
  // This model's own solvers, its factorization first (a Runtime_model
  // each, made by make_solver(): compiled only where a program solves).
  static std::vector<const char*> own_names()
  {
#ifdef PME_HAS_CHOLMOD
    return {"cholmod", "ldlt", "cg", "amg"};
#else
    return {"ldlt", "cg", "amg"};
#endif
  }
  // the automatic rank of own_names().front() (see Solver_backend)
  static int own_factorization_rank() { return std::string(own_names().front()) == "cholmod" ? 20 : 10; }

  // The solver named `name` (one of names() but auto), fresh.
  template <class = void>
  std::unique_ptr<Runtime_factorization> make_solver(const std::string& name) const
  {
#ifdef PME_HAS_CHOLMOD
    if(name == "cholmod") return std::make_unique<Runtime_model<Cholmod_supernodal_traits>>();
#endif
    if(name == "ldlt") return std::make_unique<Runtime_model<Eigen_simplicial_ldlt_traits>>();
    if(name == "cg") return std::make_unique<Runtime_model<Conjugate_gradient_traits>>(cg_);
    if(name == "amg")
      return std::make_unique<Runtime_model<Conjugate_gradient_traits>>(
        Conjugate_gradient_traits(cg_.tolerance(), cg_.max_iterations(), Cg_preconditioner::Multigrid));
    const Solver_backend b = Solver_registry::find(name);
    return b.make ? b.make(cg_) : nullptr;
  }

  struct State
  {
    std::string chosen;        // the registered name of what runs
    std::string factorization; // the automatic choice's factorization, run or not
    double estimate = 0.0, budget = -1.0;
    bool screened = false;
    std::unique_ptr<Runtime_factorization> solver;
  };

  std::string solver_;
  double budget_;
  Conjugate_gradient_traits cg_;
  std::shared_ptr<State> state_; // a fresh one per factor(): copies made before stay valid
};

/// \ingroup PkgPoissonMeshEditingSolvers
/// The solver used when none is given: `Automatic_solver_traits` choosing
/// by itself, which factors with CHOLMOD when available (measured 2 to 7
/// times faster than `SimplicialLDLT` from 100K vertices on, see the
/// performance page) or `SimplicialLDLT` otherwise, and runs conjugate
/// gradients instead when the factor would not fit in memory.
using Default_solver_traits = Automatic_solver_traits;

} // namespace Poisson_mesh_editing

#endif // PME_AUTOMATIC_SOLVER_TRAITS_H
