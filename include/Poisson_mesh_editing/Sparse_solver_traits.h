// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_SPARSE_SOLVER_TRAITS_H
#define PME_SPARSE_SOLVER_TRAITS_H

/// \file Sparse_solver_traits.h
/// The concept `PoissonFactorizationTraits` (what the Poisson solver asks of a solver), and CGAL's solver traits adapted to it.
/// The models are each in a header of their own: `Automatic_solver_traits.h`
/// (the default), `Eigen_simplicial_ldlt_traits.h`, `Cholmod_supernodal_traits.h`,
/// `Iterative_solver_traits.h`, `Petsc_solver_traits.h`.

// A model of the concept `PoissonFactorizationTraits` (the
// manual's solvers page) is a default-constructible, copyable class with
//   bool factor(const Eigen::SparseMatrix<double>& A);   // A SPD, both triangles stored
//   bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const;  // A X = B, many columns
//   static const char* name();   // or a member returning std::string
// `factor()` may keep a reference to `A`: the Poisson solver owns `A` and
// keeps it alive, unmoved, as long as the traits object. Optional members:
//   int last_iterations() const;   // an iterative solver's count, for reports
//   bool analyze(const Eigen::SparseMatrix<double>& A);   // the split form:
//   double factor_bytes() const;   // symbolic analysis, memory estimate,
//   bool factorize(const Eigen::SparseMatrix<double>& A); // numeric factorization
// (the split form lets the automatic choice weigh the estimate; see
// Solver_registry.h for naming a model at run time).

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

namespace Poisson_mesh_editing {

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
