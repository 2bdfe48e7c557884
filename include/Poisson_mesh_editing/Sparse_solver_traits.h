// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_SPARSE_SOLVER_TRAITS_H
#define PME_SPARSE_SOLVER_TRAITS_H

/// \file Sparse_solver_traits.h
/// Sparse factorizations the Poisson solver can use (CHOLMOD, Eigen's LDLT, any model of `PoissonFactorizationTraits`).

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
namespace internal {

// A direct Eigen sparse solver as a PoissonFactorizationTraits model;
// `Configure` prepares a fresh solver object before it factors.
template <class Solver, class Configure, class Name>
class Eigen_direct_traits
{
public:
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    solver_ = std::make_shared<Solver>(); // a fresh one: copies made before stay valid
    Configure()(*solver_);
    solver_->compute(A);
    return solver_->info() == Eigen::Success;
  }
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    if(!solver_) return false;
    X = solver_->solve(B);
    return solver_->info() == Eigen::Success;
  }
  static const char* name() { return Name::value(); }

private:
  std::shared_ptr<Solver> solver_;
};

struct No_configuration
{
  template <class S> void operator()(S&) const {}
};
struct Simplicial_ldlt_name
{
  static const char* value() { return "Eigen SimplicialLDLT"; }
};

} // namespace internal

/// \ingroup PkgPoissonMeshEditingSolvers
/// Eigen's `SimplicialLDLT` with its default AMD ordering. Always available.
/// Model of `PoissonFactorizationTraits`: `factor(A)`, `solve(B, X)`, `name()`.
using Eigen_simplicial_ldlt_traits =
  internal::Eigen_direct_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>,
                                internal::No_configuration, internal::Simplicial_ldlt_name>;

#ifdef PME_HAS_CHOLMOD
namespace internal {
struct Supernodal_mode
{
  template <class S> void operator()(S& s) const { s.setMode(Eigen::CholmodSupernodalLLt); }
};
struct Cholmod_supernodal_name
{
  static const char* value() { return "CHOLMOD supernodal"; }
};
} // namespace internal

/// \ingroup PkgPoissonMeshEditingSolvers
/// CHOLMOD's supernodal Cholesky factorization (SuiteSparse), through
/// Eigen's `CholmodSupport`. Defined when the library is configured with
/// CHOLMOD found (macro `PME_HAS_CHOLMOD`). Model of `PoissonFactorizationTraits`.
using Cholmod_supernodal_traits =
  internal::Eigen_direct_traits<Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>,
                                internal::Supernodal_mode, internal::Cholmod_supernodal_name>;

/// \ingroup PkgPoissonMeshEditingSolvers
/// The factorization used when none is given: CHOLMOD when available
/// (measured 2 to 7 times faster from 100K vertices on, see the performance page),
/// `Eigen_simplicial_ldlt_traits` otherwise.
using Default_solver_traits = Cholmod_supernodal_traits;
#else
using Default_solver_traits = Eigen_simplicial_ldlt_traits;
#endif

} // namespace Poisson_mesh_editing

#endif // PME_SPARSE_SOLVER_TRAITS_H
