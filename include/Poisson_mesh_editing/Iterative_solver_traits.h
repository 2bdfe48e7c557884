// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_ITERATIVE_SOLVER_TRAITS_H
#define PME_ITERATIVE_SOLVER_TRAITS_H

/// \file Iterative_solver_traits.h
/// A model of `PoissonFactorizationTraits` that does not factor: conjugate
/// gradients, preconditioned by the diagonal or by algebraic multigrid,
/// warm-started from the values passed in.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/solvers/Aggregation_multigrid.h>
#include <Poisson_mesh_editing/internal/solvers/sparse_products.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingSolvers
/// The preconditioners of `Conjugate_gradient_traits`.
enum class Cg_preconditioner
{
  Jacobi,   ///< the inverse diagonal: no set-up, one vector of memory
  Multigrid ///< a smoothed-aggregation algebraic multigrid V-cycle (set-up in `factor()`; about the matrix's memory again)
};

/// \ingroup PkgPoissonMeshEditingSolvers
/// Conjugate gradients with a Jacobi (diagonal) or multigrid preconditioner, as a model
/// of `PoissonFactorizationTraits`: `factor()` keeps a reference to the
/// matrix and its inverse diagonal (memory: one vector; no fill), and each
/// `solve()` iterates from the values `X` holds on input when its size
/// matches (the Poisson solver passes the current positions: the previous
/// frame, edit or iteration), from zero otherwise, until the residual of
/// every column is below `tolerance` times its right-hand side's norm.
/// The columns iterate three at a time (one pass over the matrix per
/// iteration serves the x, y and z of a shape); the products, the multigrid
/// cycle's included, run in parallel (TBB).
///
/// It converges in about a hundred iterations, whatever the mesh size, on
/// the screened systems of denoising, and in thousands on a plain
/// Laplacian with a few constrained vertices (deformation, interpolation);
/// a factorization is faster on both as long as it fits in memory (the
/// manual's solvers page has the measurements).
class Conjugate_gradient_traits
{
public:
  /// `tolerance`: relative residual `|b - A x| / |b|` per column, in `(0, 1)`;
  /// `max_iterations`: per column, at least 1 (a solve that does not
  /// converge within it fails: `solve()` returns false, and the Poisson
  /// solver throws `Solver_failure`); `preconditioner`: the diagonal, or
  /// smoothed-aggregation multigrid (tens of iterations where the diagonal
  /// needs thousands: Dirichlet systems). Throws `Invalid_input` naming a
  /// setting out of range.
  explicit Conjugate_gradient_traits(double tolerance = 1e-8, int max_iterations = 20000,
                                     Cg_preconditioner preconditioner = Cg_preconditioner::Jacobi)
    : tolerance_(tolerance), max_iterations_(max_iterations), preconditioner_(preconditioner)
  {
    if(!(tolerance > 0.0 && tolerance < 1.0))
      throw Invalid_input("conjugate gradients: tolerance must be in (0, 1), got " + internal::number_text(tolerance));
    if(max_iterations < 1)
      throw Invalid_input("conjugate gradients: max_iterations must be at least 1, got " + std::to_string(max_iterations));
  }

  /// Keeps a reference to `A` (symmetric positive definite, both triangles
  /// stored, alive as long as this object) and its inverse diagonal;
  /// false if a diagonal entry is not positive.
  template <class = void>
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    A_ = &A;
    state_ = std::make_shared<State>();
    state_->inverse_diagonal.resize(A.rows());
    for(Eigen::Index i = 0; i < A.rows(); ++i)
    {
      const double d = A.coeff(i, i);
      if(!(d > 0.0 && std::isfinite(d))) return false;
      state_->inverse_diagonal[i] = 1.0 / d;
    }
    if(preconditioner_ == Cg_preconditioner::Multigrid)
    {
      state_->multigrid = std::make_shared<internal::Aggregation_multigrid>();
      return state_->multigrid->setup(A);
    }
    return true;
  }

  /// Solves `A X = B` from the values of `X` (if it is `B.rows() x
  /// B.cols()`) or from zero. The columns iterate three at a time (one pass
  /// over the matrix per iteration serves the x, y and z of a shape): a
  /// batch of many shapes then costs each shape what it costs alone, and
  /// the work vectors stay four times `A.rows() x 3` whatever the batch.
  /// Each column's iterates depend on that column alone, so the result
  /// does not depend on the batch.
  template <class = void>
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    if(!A_ || !state_) return false;
    const Eigen::Index n = A_->rows(), k = B.cols();
    if(B.rows() != n) return false;
    if(X.rows() != n || X.cols() != k) X = Eigen::MatrixXd::Zero(n, k);
    state_->iterations = 0;
    Iteration_buffers buffers; // shared by the passes
    if(k <= columns_per_pass) return solve_columns(B, X, buffers);
    int most = 0;
    Eigen::MatrixXd b, x;
    for(Eigen::Index first = 0; first < k; first += columns_per_pass)
    {
      const Eigen::Index width = std::min(columns_per_pass, k - first);
      b = B.middleCols(first, width);
      x = X.middleCols(first, width);
      if(!solve_columns(b, x, buffers)) return false;
      X.middleCols(first, width) = x;
      most = std::max(most, state_->iterations);
    }
    state_->iterations = most;
    return true;
  }

  /// The largest number of iterations a column took in the last `solve()`.
  int last_iterations() const { return state_ ? state_->iterations : 0; }
  /// The tolerance (relative residual).
  double tolerance() const { return tolerance_; }
  /// The largest number of iterations per column.
  int max_iterations() const { return max_iterations_; }
  /// The name in messages: "conjugate gradients (Jacobi)" or "conjugate
  /// gradients (multigrid)".
  const char* name() const
  {
    return preconditioner_ == Cg_preconditioner::Multigrid ? "conjugate gradients (multigrid)" : "conjugate gradients (Jacobi)";
  }
  /// The preconditioner.
  Cg_preconditioner preconditioner() const { return preconditioner_; }
  /// Levels of the multigrid hierarchy above its factored coarsest level (0 with Jacobi).
  std::size_t multigrid_levels() const { return state_ && state_->multigrid ? state_->multigrid->levels() : 0; }

private:
  static constexpr Eigen::Index columns_per_pass = 3;

  // The work vectors of one pass and the multigrid cycle's buffers,
  // allocated by the first pass of a solve and reused by the others.
  struct Iteration_buffers
  {
    Eigen::MatrixXd R, Z, P, Q;
    internal::Aggregation_multigrid::Workspace work;
  };

  // Conjugate gradients on the columns of B together (at most
  // columns_per_pass of them), X of B's size.
  template <class = void>
  bool solve_columns(const Eigen::MatrixXd& B, Eigen::MatrixXd& X, Iteration_buffers& buffers) const
  {
    const Eigen::Index n = A_->rows(), k = B.cols();
    state_->iterations = 0;
    if(k == 0) return true;
    Eigen::MatrixXd &R = buffers.R, &Z = buffers.Z, &P = buffers.P, &Q = buffers.Q;
    for(Eigen::MatrixXd* m : {&R, &Z, &P, &Q}) m->resize(n, k);
    internal::Aggregation_multigrid::Workspace& work = buffers.work;
    multiply(X, Q, nullptr);
    R = B - Q;
    Eigen::VectorXd goal(k), rz(k), pq(k), rr(k), rz_next(k), alpha = Eigen::VectorXd::Zero(k);
    std::vector<char> active(std::size_t(k), 0);
    Eigen::Index running = 0;
    for(Eigen::Index c = 0; c < k; ++c)
    {
      goal[c] = tolerance_ * std::sqrt(dot(B.col(c), B.col(c)));
      if(std::sqrt(dot(R.col(c), R.col(c))) > goal[c])
      {
        active[std::size_t(c)] = 1;
        ++running;
      }
    }
    precondition(R, Z, work);
    P = Z;
    for(Eigen::Index c = 0; c < k; ++c) rz[c] = dot(R.col(c), Z.col(c));
    const bool jacobi = !state_->multigrid;
    const double* d = state_->inverse_diagonal.data();
    for(int it = 1; running > 0; ++it)
    {
      if(it > max_iterations_) return false;
      multiply(P, Q, &pq); // the converged columns ride along: one pass over A either way
      for(Eigen::Index c = 0; c < k; ++c)
      {
        if(!active[std::size_t(c)]) continue;
        if(!(pq[c] > 0.0)) return false; // not positive definite (or a breakdown)
        alpha[c] = rz[c] / pq[c];
      }
      // One pass per column: the step, the residual's norm and, with the
      // diagonal, the preconditioned residual and its product.
      blocked_sums(n, k, active, [&](Eigen::Index c, Eigen::Index first, Eigen::Index last, double* sums) {
        double* x = X.col(c).data();
        double* r = R.col(c).data();
        double* z = Z.col(c).data();
        const double* p = P.col(c).data();
        const double* q = Q.col(c).data();
        const double a = alpha[c];
        double s_rr = 0.0, s_rz = 0.0;
        for(Eigen::Index i = first; i < last; ++i)
        {
          x[i] += a * p[i];
          r[i] -= a * q[i];
          s_rr += r[i] * r[i];
          if(jacobi)
          {
            z[i] = d[i] * r[i];
            s_rz += r[i] * z[i];
          }
        }
        sums[0] = s_rr;
        sums[1] = s_rz;
      }, rr, rz_next);
      for(Eigen::Index c = 0; c < k; ++c)
        if(active[std::size_t(c)] && std::sqrt(rr[c]) <= goal[c])
        {
          active[std::size_t(c)] = 0;
          --running;
          state_->iterations = it;
        }
      if(running == 0) break;
      if(!jacobi)
      {
        precondition(R, Z, work); // every column: the multigrid cycle serves them together
        for(Eigen::Index c = 0; c < k; ++c)
          if(active[std::size_t(c)]) rz_next[c] = dot(R.col(c), Z.col(c));
      }
      Eigen::VectorXd beta = Eigen::VectorXd::Zero(k);
      for(Eigen::Index c = 0; c < k; ++c)
        if(active[std::size_t(c)])
        {
          beta[c] = rz_next[c] / rz[c];
          rz[c] = rz_next[c];
        }
      for_each_block(n, [&](Eigen::Index first, Eigen::Index last, std::size_t) {
        for(Eigen::Index c = 0; c < k; ++c)
        {
          if(!active[std::size_t(c)]) continue;
          double* p = P.col(c).data();
          const double* z = Z.col(c).data();
          const double b = beta[c];
          for(Eigen::Index i = first; i < last; ++i) p[i] = z[i] + b * p[i];
        }
      });
    }
    return true;
  }

  struct State
  {
    Eigen::VectorXd inverse_diagonal;
    std::shared_ptr<internal::Aggregation_multigrid> multigrid;
    int iterations = 0;
  };

  template <class = void>
  void precondition(const Eigen::MatrixXd& R, Eigen::MatrixXd& Z, internal::Aggregation_multigrid::Workspace& work) const
  {
    if(state_->multigrid) state_->multigrid->apply(R, Z, work);
    else Z = state_->inverse_diagonal.asDiagonal() * R;
  }

  template <class Body>
  static void for_each_block(Eigen::Index n, const Body& body) { internal::for_each_row_block(n, body); }
  static std::size_t blocks_of(Eigen::Index n) { return internal::row_blocks(n); }

  // part(c, first, last, sums) writes two sums of the rows first .. last of
  // column c into sums[0], sums[1], for every active column; their totals
  // go into first[c], second[c].
  template <class Part>
  static void blocked_sums(Eigen::Index n, Eigen::Index k, const std::vector<char>& active, const Part& part,
                           Eigen::VectorXd& first, Eigen::VectorXd& second)
  {
    const std::size_t blocks = blocks_of(n);
    std::vector<double> sums(2 * blocks * std::size_t(k), 0.0);
    for_each_block(n, [&](Eigen::Index begin, Eigen::Index end, std::size_t b) {
      for(Eigen::Index c = 0; c < k; ++c)
        if(active[std::size_t(c)]) part(c, begin, end, sums.data() + 2 * (b * std::size_t(k) + std::size_t(c)));
    });
    for(Eigen::Index c = 0; c < k; ++c)
    {
      double s0 = 0.0, s1 = 0.0;
      for(std::size_t b = 0; b < blocks; ++b)
      {
        s0 += sums[2 * (b * std::size_t(k) + std::size_t(c))];
        s1 += sums[2 * (b * std::size_t(k) + std::size_t(c)) + 1];
      }
      first[c] = s0;
      second[c] = s1;
    }
  }

  // Y = A X (at most 3 columns), rows in parallel; with `xy`, also the
  // products X.col(c) . Y.col(c) in the same pass.
  template <class = void>
  void multiply(const Eigen::MatrixXd& X, Eigen::MatrixXd& Y, Eigen::VectorXd* xy) const
  {
    const Eigen::SparseMatrix<double>& A = *A_;
    const Eigen::Index n = A.rows(), k = X.cols();
    std::vector<double> sums(blocks_of(n) * std::size_t(k), 0.0);
    for_each_block(n, [&](Eigen::Index first, Eigen::Index last, std::size_t b) {
      double d[columns_per_pass] = {0.0, 0.0, 0.0};
      internal::transpose_product_rows(A, X, first, last, [&](Eigen::Index r, const double* s) {
        for(Eigen::Index c = 0; c < k; ++c)
        {
          Y(r, c) = s[c];
          d[c] += X(r, c) * s[c];
        }
      });
      for(Eigen::Index c = 0; c < k; ++c) sums[b * std::size_t(k) + std::size_t(c)] = d[c];
    });
    if(!xy) return;
    xy->setZero(k);
    for(std::size_t b = 0; b < blocks_of(n); ++b)
      for(Eigen::Index c = 0; c < k; ++c) (*xy)[c] += sums[b * std::size_t(k) + std::size_t(c)];
  }

  static double dot(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b)
  {
    std::vector<double> partial(blocks_of(a.size()), 0.0);
    for_each_block(a.size(), [&](Eigen::Index first, Eigen::Index last, std::size_t block) {
      partial[block] = a.segment(first, last - first).dot(b.segment(first, last - first));
    });
    double s = 0.0;
    for(double p : partial) s += p;
    return s;
  }

  double tolerance_;
  int max_iterations_;
  Cg_preconditioner preconditioner_;
  const Eigen::SparseMatrix<double>* A_ = nullptr;
  std::shared_ptr<State> state_;
};

} // namespace Poisson_mesh_editing

#endif // PME_ITERATIVE_SOLVER_TRAITS_H
