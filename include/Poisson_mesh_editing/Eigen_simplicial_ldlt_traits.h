// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_EIGEN_SIMPLICIAL_LDLT_TRAITS_H
#define PME_EIGEN_SIMPLICIAL_LDLT_TRAITS_H

/// \file Eigen_simplicial_ldlt_traits.h
/// Eigen's `SimplicialLDLT` as a solver model (`ldlt` in `Automatic_solver_traits`).

#include <Poisson_mesh_editing/internal/solvers/split_factorization.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace Poisson_mesh_editing {

namespace internal {
// Eigen's SimplicialLDLT, with the size of its factor after the symbolic
// analysis (analyzePattern() sizes the factor's storage from the
// elimination tree's column counts before any value is computed).
class Counting_simplicial_ldlt : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>
{
public:
  double factor_nonzeros() const { return double(this->m_matrix.nonZeros()); }
};
} // namespace internal

/// \ingroup PkgPoissonMeshEditingSolvers
/// Eigen's `SimplicialLDLT` with its default AMD ordering. Always available
/// (Eigen only). Model of `PoissonFactorizationTraits`: `factor(A)`,
/// `solve(B, X)`, `name()`; and of its split form, `analyze(A)`,
/// `factor_bytes()` (12 bytes per nonzero of the factor, as the symbolic
/// analysis sizes it), `factorize(A)` (after `analyze(A)`), which the
/// automatic choice uses. `Automatic_solver_traits` runs it as `ldlt`
/// (rank 10), and as its automatic factorization without CHOLMOD.
class Eigen_simplicial_ldlt_traits : public internal::Split_factorization<internal::Counting_simplicial_ldlt>
{
public:
  /// The symbolic analysis of `A` in a fresh solver (copies made before stay valid).
  template <class = void>
  bool analyze(const Eigen::SparseMatrix<double>& A)
  {
    return this->analyze_with(A);
  }
  /// The factor's memory after `analyze()`: 12 bytes per nonzero.
  double factor_bytes() const { return this->solver_ ? 12.0 * this->solver_->factor_nonzeros() : 0.0; }
  /// Analysis and factorization.
  template <class = void>
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    return analyze(A) && this->factorize(A);
  }
  /// `A X = B` for every column of `B`.
  template <class = void>
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    if(!this->solver_) return false;
    X = this->solver_->solve(B);
    return this->solver_->info() == Eigen::Success;
  }
  /// The name in messages.
  static const char* name() { return "Eigen SimplicialLDLT"; }
};

} // namespace Poisson_mesh_editing

#endif // PME_EIGEN_SIMPLICIAL_LDLT_TRAITS_H
