// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_SPARSE_SOLVER_TRAITS_H
#define PME_SPARSE_SOLVER_TRAITS_H

/// \file Sparse_solver_traits.h
/// Sparse factorizations the Poisson solver can use (CHOLMOD, Eigen's LDLT, any model of `PoissonFactorizationTraits`).

// The sparse symmetric positive definite factorizations the Poisson solver
// can use. A model of the concept `PoissonFactorizationTraits` (the
// manual's solvers page) is a default-constructible, copyable class with
//   bool factor(const Eigen::SparseMatrix<double>& A);   // A SPD, both triangles stored
//   bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const;  // A X = B, many columns
//   static const char* name();   // or a member returning std::string
// `factor()` may keep a reference to `A`: the Poisson solver owns `A` and
// keeps it alive, unmoved, as long as the traits object.

#include <Poisson_mesh_editing/Automatic_solver_traits.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#ifdef PME_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <memory>
#include <string>
#include <type_traits>
#include <utility>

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
  template <class S> void operator()(S& s) const
  {
    s.setMode(Eigen::CholmodSupernodalLLt);
    // No messages of CHOLMOD's own on the user's terminal (they name its
    // source files): a failure is reported by factor() / solve() and turned
    // into a Solver_failure with a message of ours.
    s.cholmod().print = 0;
  }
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
#endif

/// \ingroup PkgPoissonMeshEditingSolvers
/// The solver used when none is given: `Automatic_solver_traits` choosing
/// by itself, which factors with CHOLMOD when available (measured 2 to 7
/// times faster than `SimplicialLDLT` from 100K vertices on, see the
/// performance page) or `SimplicialLDLT` otherwise, and runs conjugate
/// gradients instead when the factor would not fit in memory.
using Default_solver_traits = Automatic_solver_traits;

/// \ingroup PkgPoissonMeshEditingSolvers
/// Makes a model of CGAL's `SparseLinearAlgebraWithFactorTraits_d` (for
/// example `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<...>>`, the
/// type CGAL's own `sparse_linear_solver` parameters take) a model of
/// `PoissonFactorizationTraits`. `Poisson_solver` applies it by itself, so
/// CGAL's traits may be passed as they are (`sparse_linear_solver(t)` or a
/// class's `SolverTraits`); naming the adapter is never needed: `factor()` copies the matrix into the
/// traits' `Matrix` type (kept alive here, since CGAL's traits keep a
/// pointer to it) and calls `factor(M, D)`; `solve()` calls
/// `linear_solver(b, x)` column by column.
/// \tparam CgalTraits a model of `SparseLinearAlgebraWithFactorTraits_d`
template <class CgalTraits>
class Cgal_factorization_traits
{
public:
  /// Uses `CgalTraits()`.
  Cgal_factorization_traits() = default;
  /// Uses a copy of `traits` (its solver settings).
  explicit Cgal_factorization_traits(const CgalTraits& traits) : prototype_(traits) {}

  /// Factors `A` (symmetric; entries above the diagonal are dropped by a
  /// symmetric CGAL matrix type).
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    using Matrix = typename CgalTraits::Matrix;
    matrix_ = std::make_shared<Matrix>(std::size_t(A.rows()));
    for(Eigen::Index k = 0; k < A.outerSize(); ++k)
      for(Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
        matrix_->set_coef(std::size_t(it.row()), std::size_t(it.col()), it.value(), true);
    traits_ = std::make_shared<CgalTraits>(prototype_);
    typename CgalTraits::NT D;
    return traits_->factor(*matrix_, D);
  }

  /// Solves `A X = B` for every column of `B`.
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    if(!traits_) return false;
    using Vector = typename CgalTraits::Vector;
    X.resize(B.rows(), B.cols());
    for(Eigen::Index c = 0; c < B.cols(); ++c)
    {
      Vector b(std::size_t(B.rows())), x(std::size_t(B.rows()));
      for(Eigen::Index i = 0; i < B.rows(); ++i) b[i] = B(i, c);
      if(!traits_->linear_solver(b, x)) return false;
      for(Eigen::Index i = 0; i < B.rows(); ++i) X(i, c) = x[i];
    }
    return true;
  }

  /// The name in messages.
  static const char* name() { return "CGAL solver traits"; }

private:
  CgalTraits prototype_;
  std::shared_ptr<typename CgalTraits::Matrix> matrix_;
  std::shared_ptr<CgalTraits> traits_;
};

namespace internal {

// Whether `T` is one of CGAL's sparse solver traits (a model of
// `SparseLinearAlgebraWithFactorTraits_d`: `Matrix`, `Vector`, `NT`,
// `linear_solver(b, x)`) rather than a `PoissonFactorizationTraits` model.
template <class T, class = void>
struct Is_cgal_solver_traits : std::false_type {};
template <class T>
struct Is_cgal_solver_traits<T, std::void_t<typename T::Matrix, typename T::Vector, typename T::NT,
                                            decltype(std::declval<T&>().linear_solver(
                                              std::declval<const typename T::Vector&>(),
                                              std::declval<typename T::Vector&>()))>> : std::true_type
{};

// The `PoissonFactorizationTraits` model that serves solver traits `T`:
// `T` itself, or CGAL's traits adapted by `Cgal_factorization_traits`.
template <class T>
using Factorization_of = std::conditional_t<Is_cgal_solver_traits<T>::value, Cgal_factorization_traits<T>, T>;

// Whether `T` has the members of `PoissonFactorizationTraits`.
template <class T, class = void>
struct Is_factorization_traits : std::false_type {};
template <class T>
struct Is_factorization_traits<
  T, std::void_t<decltype(bool(std::declval<T&>().factor(std::declval<const Eigen::SparseMatrix<double>&>()))),
                 decltype(bool(std::declval<const T&>().solve(std::declval<const Eigen::MatrixXd&>(),
                                                              std::declval<Eigen::MatrixXd&>()))),
                 decltype(std::string(std::declval<const T&>().name()))>> : std::true_type
{};

} // namespace internal

} // namespace Poisson_mesh_editing

#endif // PME_SPARSE_SOLVER_TRAITS_H
