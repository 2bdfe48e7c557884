// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_SPARSE_SOLVER_TRAITS_H
#define PME_SPARSE_SOLVER_TRAITS_H

// The sparse symmetric positive definite factorizations the Poisson solver
// can use. A model of the concept `PoissonFactorizationTraits` is a
// default-constructible, movable class with
//   bool factor(const Eigen::SparseMatrix<double>& A);   // A SPD, both triangles stored
//   bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const;  // A X = B, many columns
//   static const char* name();
// `factor()` may keep a reference to `A`: the Poisson solver owns `A` and
// keeps it alive, unmoved, as long as the traits object.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#ifdef PME_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <memory>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingSolvers
/// Eigen's `SimplicialLDLT` with its default AMD ordering. Always available.
/// Model of `PoissonFactorizationTraits`.
class Eigen_simplicial_ldlt_traits
{
public:
  /// Factors the SPD matrix `A`; returns false on numerical failure.
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    ldlt_ = std::make_shared<Solver>();
    ldlt_->compute(A);
    return ldlt_->info() == Eigen::Success;
  }
  /// Solves `A X = B` for every column of `B`; returns false on failure.
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    if(!ldlt_) return false;
    X = ldlt_->solve(B);
    return ldlt_->info() == Eigen::Success;
  }
  /// Short name used by benchmarks and reports.
  static const char* name() { return "Eigen SimplicialLDLT"; }

private:
  using Solver = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
  std::shared_ptr<Solver> ldlt_; // a copy before factor() shares nothing; factor() makes a new one
};

#ifdef PME_HAS_CHOLMOD
/// \ingroup PkgPoissonMeshEditingSolvers
/// CHOLMOD's supernodal Cholesky factorization (SuiteSparse), through
/// Eigen's `CholmodSupport`. Defined when the library is configured with
/// CHOLMOD found (macro `PME_HAS_CHOLMOD`). Model of `PoissonFactorizationTraits`.
class Cholmod_supernodal_traits
{
public:
  /// Factors the SPD matrix `A`; returns false on numerical failure.
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    llt_ = std::make_shared<Solver>();
    llt_->setMode(Eigen::CholmodSupernodalLLt);
    llt_->compute(A);
    return llt_->info() == Eigen::Success;
  }
  /// Solves `A X = B` for every column of `B`; returns false on failure.
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    if(!llt_) return false;
    X = llt_->solve(B);
    return llt_->info() == Eigen::Success;
  }
  /// Short name used by benchmarks and reports.
  static const char* name() { return "CHOLMOD supernodal"; }

private:
  using Solver = Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>;
  std::shared_ptr<Solver> llt_;
};

/// \ingroup PkgPoissonMeshEditingSolvers
/// The factorization used when none is given: CHOLMOD when available
/// (measured faster from 10K vertices on, see the performance page),
/// `Eigen_simplicial_ldlt_traits` otherwise.
using Default_solver_traits = Cholmod_supernodal_traits;
#else
using Default_solver_traits = Eigen_simplicial_ldlt_traits;
#endif

} // namespace Poisson_mesh_editing

#endif // PME_SPARSE_SOLVER_TRAITS_H
