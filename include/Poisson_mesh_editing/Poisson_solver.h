// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_POISSON_SOLVER_H
#define PME_POISSON_SOLVER_H

/// \file Poisson_solver.h
/// The Poisson solver: the Laplacian factorized once, solved for many right-hand sides.

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Sparse_solver_traits.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/base/memory.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// A solver model's `description()` (what it chose and why, for reports)
// when it has one, its `name()` otherwise.
template <class T, class = void>
struct Has_description : std::false_type
{};
template <class T>
struct Has_description<T, std::void_t<decltype(std::declval<const T&>().description())>> : std::true_type
{};
template <class T>
std::string solver_description(const T& traits)
{
  if constexpr(Has_description<T>::value) return std::string(traits.description());
  else return std::string(traits.name());
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingEngine
/// Solves `L x = b` for the cotangent Laplacian `L` of a domain, with
/// Dirichlet values at constrained vertices, for any number of right-hand
/// side columns at once (three per shape: x, y, z).
///
/// The reduced matrix `L_FF` is assembled and factored once, in the
/// constructor; the object owns it. Every `solve()` is then a
/// right-hand-side update and a back-substitution.
///
/// A connected component without a constrained vertex has no unique
/// solution. The solver pins its lowest-index vertex (its *gauge vertex*),
/// and after the solve translates the component so that its vertex-mean
/// barycentre equals the barycentre of the values passed in (see `solve()`).
///
/// \tparam SolverTraits a model of `PoissonFactorizationTraits`, or one of
/// CGAL's solver traits (a model of `SparseLinearAlgebraWithFactorTraits_d`,
/// such as `CGAL::Eigen_solver_traits<...>`), adapted by `Cgal_factorization_traits`
template <class SolverTraits = Default_solver_traits>
class Poisson_solver
{
public:
  /// The solver traits as given.
  using Solver_traits = SolverTraits;
  /// The factorization that runs: `SolverTraits`, or
  /// `Cgal_factorization_traits<SolverTraits>` for CGAL's traits.
  using Factorization = internal::Factorization_of<SolverTraits>;
  static_assert(internal::Is_factorization_traits<Factorization>::value,
                "sparse_linear_solver: the solver traits must model PoissonFactorizationTraits "
                "(bool factor(const Eigen::SparseMatrix<double>&), bool solve(const Eigen::MatrixXd&, "
                "Eigen::MatrixXd&) const, name()) or CGAL's SparseLinearAlgebraWithFactorTraits_d "
                "(see the manual's solvers page)");

  /// Assembles and factors the system of `ops` with the vertices flagged
  /// in `is_constrained` (one flag per vertex) held at given values.
  /// Throws `Invalid_input` if the flag count is wrong, and
  /// `Solver_failure` if the factorization fails.
  Poisson_solver(const Discrete_operators& ops, const std::vector<bool>& is_constrained,
                 SolverTraits traits = SolverTraits())
    : Poisson_solver(ops, is_constrained, std::vector<double>(), std::move(traits))
  {}

  /// A screened system `(L + S) x = b + S x_0`: as above, plus a weight
  /// `screening[i] >= 0` per vertex pulling it toward the value passed in
  /// `x` to `solve()` (empty: no screening). A component with a positive
  /// weight somewhere needs no gauge. Throws `Invalid_input` on a wrong
  /// count or a negative or non-finite weight (naming the vertex).
  Poisson_solver(const Discrete_operators& ops, const std::vector<bool>& is_constrained,
                 const std::vector<double>& screening, SolverTraits traits = SolverTraits())
    : n_(ops.number_of_vertices()), traits_(Factorization(std::move(traits)))
  {
    if(is_constrained.size() != n_)
      throw Invalid_input("Poisson_solver: " + std::to_string(is_constrained.size()) +
                          " constraint flags for " + std::to_string(n_) + " vertices");
    if(!screening.empty() && screening.size() != n_)
      throw Invalid_input("Poisson_solver: " + std::to_string(screening.size()) + " screening weights for " +
                          std::to_string(n_) + " vertices");
    for(std::size_t i = 0; i < screening.size(); ++i)
      if(!(screening[i] >= 0.0 && std::isfinite(screening[i])))
        throw Invalid_input("Poisson_solver: the screening weight of vertex " + std::to_string(i) +
                            " is negative or not finite");
    const std::vector<int>& comp = ops.vertex_components();
    const std::size_t nc = ops.number_of_components();
    std::vector<char> has_constraint(nc, 0);
    for(std::size_t i = 0; i < n_; ++i)
      if(is_constrained[i] || (!screening.empty() && screening[i] > 0.0)) has_constraint[std::size_t(comp[i])] = 1;

    // Gauge: the lowest-index vertex of each component without a constraint.
    std::vector<int> gauge_of_component(nc, -1);
    std::vector<bool> fixed(n_, false);
    for(std::size_t i = 0; i < n_; ++i)
    {
      const std::size_t c = std::size_t(comp[i]);
      if(is_constrained[i]) { fixed[i] = true; continue; }
      if(!has_constraint[c] && gauge_of_component[c] < 0)
      {
        gauge_of_component[c] = int(i);
        fixed[i] = true;
      }
    }
    component_of_vertex_ = comp;
    gauge_component_index_.assign(nc, -1);
    for(std::size_t c = 0; c < nc; ++c)
      if(gauge_of_component[c] >= 0)
      {
        gauge_component_index_[c] = int(gauge_vertices_.size());
        gauge_vertices_.push_back(gauge_of_component[c]);
      }
    gauge_component_sizes_.assign(gauge_vertices_.size(), 0);
    for(std::size_t i = 0; i < n_; ++i)
    {
      const int g = gauge_component_index_[std::size_t(comp[i])];
      if(g >= 0) ++gauge_component_sizes_[std::size_t(g)];
    }

    free_index_.assign(n_, -1);
    fixed_index_.assign(n_, -1);
    for(std::size_t i = 0; i < n_; ++i)
    {
      if(fixed[i]) { fixed_index_[i] = int(fixed_list_.size()); fixed_list_.push_back(int(i)); }
      else { free_index_[i] = int(free_list_.size()); free_list_.push_back(int(i)); }
    }

    const Eigen::SparseMatrix<double>& L = ops.cotangent_laplacian();
    if(!screening.empty())
    {
      screening_.resize(Eigen::Index(free_list_.size()));
      for(std::size_t j = 0; j < free_list_.size(); ++j)
        screening_[Eigen::Index(j)] = screening[std::size_t(free_list_[j])];
    }
    A_ = submatrix(L, free_index_, free_list_.size(), free_list_, screening_);
    B_ = submatrix(L, free_index_, free_list_.size(), fixed_list_, Eigen::VectorXd());

    if(!free_list_.empty() && !traits_.factor(A_))
      throw Solver_failure("the Poisson system of " + std::to_string(free_list_.size()) +
                           " unknowns could not be factored (" + std::string(traits_.name()) +
                           "): is every face of a component degenerate?");
  }

  Poisson_solver(const Poisson_solver&) = delete;            // the factorization may point at A_
  Poisson_solver& operator=(const Poisson_solver&) = delete;

  /// Solves for every column of `rhs` (`n x k`, typically the divergence of
  /// a guidance field, three columns per shape).
  ///
  /// `x` (`n x k`) is read and written: on input, its rows at constrained
  /// vertices hold their Dirichlet values, its rows at screened vertices the
  /// values they are pulled toward, and over each component without a
  /// constraint or screening its column means give the requested barycentre; on
  /// output it holds the solution. Throws `Invalid_input` on a size
  /// mismatch and `Solver_failure` if the back-substitution fails; `x` is
  /// then left as it was.
  void solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) const
  {
    Solve_buffers buffers;
    solve(rhs, x, buffers);
  }

  /// The reduced system's right-hand side and solution of a `solve()`,
  /// kept by a caller that solves again and again (the iterations of a
  /// filter, the frames of a morph): a solve then finds their storage, and
  /// its pages, in place. One per thread that solves.
  struct Solve_buffers
  {
    Eigen::MatrixXd b;  ///< the right-hand side of the unknowns
    Eigen::MatrixXd xf; ///< their values: the starting guess, then the solution
  };

  /// `solve(rhs, x)` with its work buffers in `buffers`.
  void solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x, Solve_buffers& buffers) const
  {
    if(std::size_t(rhs.rows()) != n_ || std::size_t(x.rows()) != n_ || rhs.cols() != x.cols())
      throw Invalid_input("Poisson_solver::solve: sizes " + std::to_string(rhs.rows()) + "x" +
                          std::to_string(rhs.cols()) + " (rhs) and " + std::to_string(x.rows()) +
                          "x" + std::to_string(x.cols()) + " (x) do not match " +
                          std::to_string(n_) + " vertices");
    const Eigen::Index k = rhs.cols();
    const Eigen::MatrixXd target_mean = gauge_component_sums(x);
    // The system is solved for x - t, t the column means of the values
    // passed in: the solution is the same in exact arithmetic (the rows of
    // L sum to zero, so a constant moves the Dirichlet and screening terms
    // alike), and values far from the origin (a mesh at 1e8) lose no
    // digits in b_F - L_FC x_C.
    const Eigen::RowVectorXd t = n_ > 0 ? Eigen::RowVectorXd(x.colwise().mean()) : Eigen::RowVectorXd::Zero(k);
    Eigen::MatrixXd& b = buffers.b;
    internal::resize_large(b, Eigen::Index(free_list_.size()), k);
    internal::resize_large(buffers.xf, Eigen::Index(free_list_.size()), k);
    reduced_rhs(rhs, x, b, t);
    // The values passed in, as a starting guess for an iterative model (a
    // factorization ignores them).
    Eigen::MatrixXd& xf = buffers.xf;
    xf = x(free_list_, Eigen::all);
    xf.rowwise() -= t;
    if(!free_list_.empty() && (!traits_.solve(b, xf) || !xf.allFinite()))
      throw Solver_failure(std::string("Poisson_solver::solve: the ") + std::string(traits_.name()) +
                           " back-substitution failed");
    // Nothing can fail from here on: x is written in place.
    if(!free_list_.empty())
    {
      xf.rowwise() += t;
      x(free_list_, Eigen::all) = xf;
    }
    if(gauge_vertices_.empty()) return;
    Eigen::MatrixXd shift = target_mean - gauge_component_sums(x);
    for(std::size_t g = 0; g < gauge_vertices_.size(); ++g)
      shift.row(Eigen::Index(g)) /= double(gauge_component_sizes_[g]);
    for(Eigen::Index c = 0; c < k; ++c)
      for(std::size_t i = 0; i < n_; ++i)
      {
        const int g = gauge_component_index_[std::size_t(component_of_vertex_[i])];
        if(g >= 0) x(Eigen::Index(i), c) += shift(g, c);
      }
  }

  /// The right-hand side `b_F - L_FC x_C` of the factored system for
  /// `rhs` and the Dirichlet values in `x` (sizes as for `solve()`), one
  /// row per unknown: for callers that solve the reduced system another
  /// way (the benchmarks' conjugate-gradient baseline).
  Eigen::MatrixXd reduced_rhs(const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& x) const
  {
    Eigen::MatrixXd b;
    reduced_rhs(rhs, x, b);
    return b;
  }

  /// `reduced_rhs(rhs, x)` written into `b` (its storage reused when it has
  /// the size already); with `t` (one value per column), for the unknowns
  /// `x_F - t` (the values `x - t`).
  void reduced_rhs(const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& x, Eigen::MatrixXd& b,
                   const Eigen::RowVectorXd& t = Eigen::RowVectorXd()) const
  {
    b = rhs(free_list_, Eigen::all);
    const bool shifted = t.size() == x.cols() && !t.isZero(0.0);
    if(B_.nonZeros() > 0)
    {
      if(shifted)
      {
        Eigen::MatrixXd xc = x(fixed_list_, Eigen::all);
        xc.rowwise() -= t;
        b.noalias() -= B_ * xc;
      }
      else
        b.noalias() -= B_ * x(fixed_list_, Eigen::all);
    }
    if(screening_.size() > 0)
    {
      if(shifted) b += screening_.asDiagonal() * (x(free_list_, Eigen::all).rowwise() - t);
      else b += screening_.asDiagonal() * x(free_list_, Eigen::all);
    }
  }

  /// Number of vertices of the domain.
  std::size_t number_of_vertices() const { return n_; }
  /// Number of unknowns of the factored system.
  std::size_t number_of_unknowns() const { return free_list_.size(); }
  /// The pinned vertex of each component that had no constrained vertex.
  const std::vector<int>& gauge_vertices() const { return gauge_vertices_; }
  /// The reduced matrix `L_FF` that was factored.
  const Eigen::SparseMatrix<double>& reduced_matrix() const { return A_; }
  /// The factorization, for callers that want the bare back-substitution.
  const Factorization& factorization() const { return traits_; }
  /// The solver that was used, for reports: the model's `description()`
  /// when it has one (`Automatic_solver_traits`: what it chose and why),
  /// its `name()` otherwise.
  std::string solver_description() const { return internal::solver_description(traits_); }

private:
  // The rows of L with row_index[r] >= 0 (row r becoming row_index[r], an
  // increasing renumbering) and its columns `columns`, in that order, plus
  // `diagonal[j]` on entry (j, j) where it is positive (none if empty):
  // `rows` rows, assembled column by column (in parallel on large meshes).
  // L's rows are sorted within each column, and so are the result's; each
  // entry is L's, plus the diagonal term after it, as a triplet list in
  // that order would sum them.
  static Eigen::SparseMatrix<double> submatrix(const Eigen::SparseMatrix<double>& L, const std::vector<int>& row_index,
                                               std::size_t rows, const std::vector<int>& columns,
                                               const Eigen::VectorXd& diagonal)
  {
    using Iterator = Eigen::SparseMatrix<double>::InnerIterator;
    const std::size_t m = columns.size();
    // Whether column j's diagonal term needs an entry of its own (L has none there).
    auto lone_diagonal = [&](std::size_t j) {
      if(diagonal.size() == 0 || !(diagonal[Eigen::Index(j)] > 0.0)) return false;
      for(Iterator it(L, columns[j]); it; ++it)
        if(row_index[std::size_t(it.row())] == int(j)) return false;
      return true;
    };
    std::vector<int> count(m + 1, 0);
    internal::for_each_index(m, [&](std::size_t j) {
      int c = lone_diagonal(j) ? 1 : 0;
      for(Iterator it(L, columns[j]); it; ++it)
        if(row_index[std::size_t(it.row())] >= 0) ++c;
      count[j + 1] = c;
    });
    for(std::size_t j = 0; j < m; ++j) count[j + 1] += count[j];
    Eigen::SparseMatrix<double> S(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(m));
    S.resizeNonZeros(count[m]);
    internal::advise_huge_pages(S.innerIndexPtr(), std::size_t(count[m]) * sizeof(int));
    internal::advise_huge_pages(S.valuePtr(), std::size_t(count[m]) * sizeof(double));
    std::copy(count.begin(), count.end(), S.outerIndexPtr());
    int* const inner = S.innerIndexPtr();
    double* const value = S.valuePtr();
    internal::for_each_index(m, [&](std::size_t j) {
      bool lone = lone_diagonal(j);
      const double d = diagonal.size() == 0 ? 0.0 : diagonal[Eigen::Index(j)];
      int k = count[j];
      for(Iterator it(L, columns[j]); it; ++it)
      {
        const int r = row_index[std::size_t(it.row())];
        if(r < 0) continue;
        if(lone && r > int(j))
        {
          inner[k] = int(j);
          value[k++] = d;
          lone = false;
        }
        inner[k] = r;
        value[k] = it.value();
        if(r == int(j) && d > 0.0) value[k] += d;
        ++k;
      }
      if(lone)
      {
        inner[k] = int(j);
        value[k] = d;
      }
    });
    return S;
  }

  // Column sums of x over each gauged component (column by column: x is column-major).
  Eigen::MatrixXd gauge_component_sums(const Eigen::MatrixXd& x) const
  {
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(Eigen::Index(gauge_vertices_.size()), x.cols());
    if(gauge_vertices_.empty()) return sums;
    for(Eigen::Index c = 0; c < x.cols(); ++c)
      for(std::size_t i = 0; i < n_; ++i)
      {
        const int g = gauge_component_index_[std::size_t(component_of_vertex_[i])];
        if(g >= 0) sums(g, c) += x(Eigen::Index(i), c);
      }
    return sums;
  }

  std::size_t n_;
  std::vector<int> component_of_vertex_;
  std::vector<int> gauge_component_index_;
  std::vector<int> gauge_vertices_;
  std::vector<std::size_t> gauge_component_sizes_;
  std::vector<int> free_index_, fixed_index_, free_list_, fixed_list_;
  Eigen::SparseMatrix<double> A_; // owned: SolverTraits may refer to it
  Eigen::SparseMatrix<double> B_; // L_FC
  Eigen::VectorXd screening_;     // per unknown; empty without screening
  Factorization traits_;          // declared last: destroyed before A_
};

} // namespace Poisson_mesh_editing

#endif // PME_POISSON_SOLVER_H
