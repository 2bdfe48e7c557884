// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_SOLVERS_AGGREGATION_MULTIGRID_H
#define PME_INTERNAL_SOLVERS_AGGREGATION_MULTIGRID_H

// A smoothed-aggregation algebraic multigrid V-cycle (Vanek, Mandel and
// Brezina 1996), the preconditioner of Conjugate_gradient_traits with
// Cg_preconditioner::Multigrid. Setup, per level: the strong connections
// (|a_ij| >= theta sqrt(a_ii a_jj)); aggregates grown greedily from nodes
// whose strong neighbours are all free, the rest joined to a neighbouring
// aggregate or grouped among themselves (nodes with no strong connection,
// such as strongly screened rows, stay on their level: the smoother treats
// them); the tentative prolongator, constant per aggregate (the Laplacian's
// near null space); smoothed once by damped Jacobi, P = (I - w D^-1 A) P0
// with w = 4 / (3 rho(D^-1 A)); the coarse matrix P^T A P. Until a few
// hundred unknowns, factored by SimplicialLDLT (or, where the coarsening
// stalls above that, smoothed). The cycle: two damped
// Jacobi sweeps before and after the coarse correction, the same on the
// way down and up, so that the preconditioner is symmetric positive
// definite as conjugate gradients need.

#include <Poisson_mesh_editing/internal/solvers/sparse_products.h>
#include <Poisson_mesh_editing/topology.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

class Aggregation_multigrid
{
public:
  using Matrix = Eigen::SparseMatrix<double>;

  // Builds the hierarchy of A (symmetric positive definite, both triangles
  // stored); false if a diagonal entry is not positive or the coarsest
  // level does not factor.
  template <class = void>
  bool setup(const Matrix& A)
  {
    levels_.clear();
    levels_.reserve(max_depth); // no copy of a level when the list grows
    coarse_.reset();
    const Matrix* current = &A;
    top_ = &A;
    for(std::size_t depth = 0; depth < max_depth; ++depth)
    {
      Level level;
      if(!diagonal(*current, level.inverse_diagonal)) return false;
      level.omega = 4.0 / (3.0 * spectral_radius(*current, level.inverse_diagonal));
      const Eigen::Index n = current->rows();
      last_ = level;
      if(n <= coarsest_size) break;
      std::vector<int> aggregate;
      const int count = aggregates(*current, aggregate);
      if(count == 0 || double(count) > 0.8 * double(n)) break; // coarsening stalled (or a diagonal matrix)
      level.P = smoothed_prolongator(*current, level, aggregate, count);
      auto coarse = std::make_shared<Matrix>(sparse_product(Matrix(level.P.transpose()), sparse_product(*current, level.P)));
      symmetrize(*coarse); // to the last bit, as the cycle reads its columns as its rows
      level.coarse = std::move(coarse);
      levels_.push_back(std::move(level));
      current = levels_.back().coarse.get();
    }
    // the last level factored when small; else (the coarsening stalled on a
    // diagonally dominant matrix, where the smoother alone is a good inverse) smoothed
    if(current->rows() > 4 * coarsest_size) return true;
    coarse_ = std::make_unique<Eigen::SimplicialLDLT<Matrix>>(*current);
    return coarse_->info() == Eigen::Success;
  }

  // The buffers of the cycle, per level; kept by the caller from one cycle
  // to the next (conjugate gradients keeps one per solve).
  struct Workspace
  {
    std::vector<Eigen::MatrixXd> rhs, solution, next;
  };

  // Z = M^-1 R for every column (at most 3): one V-cycle from zero.
  template <class = void>
  void apply(const Eigen::MatrixXd& R, Eigen::MatrixXd& Z, Workspace& work) const
  {
    const std::size_t count = levels_.size() + 1;
    work.rhs.resize(count);
    work.solution.resize(count);
    work.next.resize(count);
    cycle(0, R, Z, work);
  }

  // Levels above the coarsest (factored or smoothed) one.
  std::size_t levels() const { return levels_.size(); }

private:
  static constexpr Eigen::Index coarsest_size = 400;
  static constexpr std::size_t max_depth = 20;
  static constexpr double strength = 0.08;

  struct Level
  {
    Eigen::VectorXd inverse_diagonal;
    double omega = 0.0;                 // Jacobi damping, 4 / (3 rho(D^-1 A))
    Matrix P;                           // to the next level (its transpose: from it; not stored)
    std::shared_ptr<Matrix> coarse;     // the next level's matrix
  };

  const Matrix& matrix(std::size_t l) const { return l == 0 ? *top_ : *levels_[l - 1].coarse; }

  static bool diagonal(const Matrix& A, Eigen::VectorXd& inverse)
  {
    inverse.resize(A.rows());
    for(Eigen::Index i = 0; i < A.rows(); ++i)
    {
      const double d = A.coeff(i, i);
      if(!(d > 0.0 && std::isfinite(d))) return false;
      inverse[i] = 1.0 / d;
    }
    return true;
  }

  // rho(D^-1 A) by power iteration (15 steps from a fixed start), a little
  // over-estimated so that the damping stays safe.
  template <class = void>
  static double spectral_radius(const Matrix& A, const Eigen::VectorXd& inverse_diagonal)
  {
    Eigen::MatrixXd v(A.rows(), 1);
    for(Eigen::Index i = 0; i < v.rows(); ++i) v(i, 0) = 1.0 + 0.5 * std::sin(double(i) * 12.9898);
    double rho = 1.0;
    Eigen::MatrixXd Av;
    for(int k = 0; k < 15; ++k)
    {
      transpose_product(A, v, Av); // A v (A symmetric), in parallel
      const Eigen::VectorXd w = inverse_diagonal.cwiseProduct(Av.col(0));
      const double norm = w.norm(), vn = v.norm();
      if(!(norm > 0.0 && vn > 0.0)) break;
      rho = norm / vn;
      v = w / norm;
    }
    return 1.05 * rho;
  }

  // Greedy aggregation on the strong connections; returns the aggregates
  // (-1: a node with no strong connection, left out of the coarse level).
  template <class = void>
  static int aggregates(const Matrix& A, std::vector<int>& agg)
  {
    const Eigen::Index n = A.rows();
    std::vector<double> d(static_cast<std::size_t>(n));
    for(Eigen::Index i = 0; i < n; ++i) d[std::size_t(i)] = A.coeff(i, i);
    // strong neighbours, column by column (A is symmetric), in parallel
    auto is_strong = [&](const Matrix::InnerIterator& it, Eigen::Index j) {
      return it.row() != j && std::abs(it.value()) >= strength * std::sqrt(d[std::size_t(it.row())] * d[std::size_t(j)]);
    };
    std::vector<std::size_t> counts(static_cast<std::size_t>(n), 0);
    for_each_index(std::size_t(n), [&](std::size_t j) {
      for(Matrix::InnerIterator it(A, Eigen::Index(j)); it; ++it) counts[j] += is_strong(it, Eigen::Index(j)) ? 1 : 0;
    });
    Flat_lists strong;
    strong.from_counts(counts);
    for_each_index(std::size_t(n), [&](std::size_t j) {
      int* next = strong.items.data() + strong.start[j];
      for(Matrix::InnerIterator it(A, Eigen::Index(j)); it; ++it)
        if(is_strong(it, Eigen::Index(j))) *next++ = int(it.row());
    });
    agg.assign(std::size_t(n), -2); // -2: free
    int count = 0;
    for(std::size_t i = 0; i < std::size_t(n); ++i)
    {
      if(strong[i].empty()) { agg[i] = -1; continue; }
      if(agg[i] != -2) continue;
      bool free = true;
      for(int j : strong[i]) free = free && agg[std::size_t(j)] == -2;
      if(!free) continue;
      agg[i] = count;
      for(int j : strong[i]) agg[std::size_t(j)] = count;
      ++count;
    }
    // the rest joins the aggregate of its strongest aggregated neighbour
    const std::vector<int> first = agg;
    for(std::size_t i = 0; i < std::size_t(n); ++i)
    {
      if(agg[i] != -2) continue;
      double best = 0.0;
      for(Matrix::InnerIterator it(A, Eigen::Index(i)); it; ++it)
      {
        const int k = first[std::size_t(it.row())];
        if(std::size_t(it.row()) == i || k < 0) continue;
        if(std::abs(it.value()) > best) { best = std::abs(it.value()); agg[i] = k; }
      }
    }
    // still free (all strong neighbours free after the first pass): grouped
    for(std::size_t i = 0; i < std::size_t(n); ++i)
    {
      if(agg[i] != -2) continue;
      agg[i] = count;
      for(int j : strong[i])
        if(agg[std::size_t(j)] == -2) agg[std::size_t(j)] = count;
      ++count;
    }
    return count;
  }

  template <class = void>
  static Matrix smoothed_prolongator(const Matrix& A, const Level& level, const std::vector<int>& agg, int count)
  {
    const Eigen::Index n = A.rows();
    // P0: column c holds a 1 in the rows of aggregate c (by counting, rows increasing)
    Matrix P0(n, count);
    std::size_t members = 0;
    for(int a : agg) members += a >= 0 ? 1 : 0;
    P0.resizeNonZeros(Eigen::Index(members));
    int* outer = P0.outerIndexPtr();
    std::fill(outer, outer + count + 1, 0);
    for(int a : agg)
      if(a >= 0) ++outer[a + 1];
    for(int c = 0; c < count; ++c) outer[c + 1] += outer[c];
    std::vector<int> next(outer, outer + count);
    for(Eigen::Index i = 0; i < n; ++i)
      if(agg[std::size_t(i)] >= 0)
      {
        const int p = next[std::size_t(agg[std::size_t(i)])]++;
        P0.innerIndexPtr()[p] = int(i);
        P0.valuePtr()[p] = 1.0;
      }
    // P = P0 - w D^-1 A P0: A P0's pattern holds P0's (A has its diagonal),
    // so the sum changes its values in place
    Matrix P = sparse_product(A, P0);
    for_each_index(std::size_t(count), [&](std::size_t c) {
      for(Matrix::InnerIterator it(P, Eigen::Index(c)); it; ++it)
        it.valueRef() = (agg[std::size_t(it.row())] == int(c) ? 1.0 : 0.0) -
                        level.omega * level.inverse_diagonal[it.row()] * it.value();
    });
    P.prune(0.0);
    P.makeCompressed();
    return P;
  }

  // x = w D^-1 b: the first sweep, from zero.
  template <class = void>
  static void first_sweep(const Level& level, const Eigen::MatrixXd& b, Eigen::MatrixXd& x)
  {
    const Eigen::Index k = b.cols();
    x.resize(b.rows(), k);
    for_each_row_block(b.rows(), [&](Eigen::Index first, Eigen::Index last, std::size_t) {
      for(Eigen::Index c = 0; c < k; ++c)
        for(Eigen::Index r = first; r < last; ++r) x(r, c) = level.omega * level.inverse_diagonal[r] * b(r, c);
    });
  }

  // x += w D^-1 (b - A x), `sweeps` times (`next`: the new iterate's buffer).
  static void smooth(const Matrix& A, const Level& level, const Eigen::MatrixXd& b, Eigen::MatrixXd& x,
                     Eigen::MatrixXd& next, int sweeps)
  {
    const Eigen::Index k = b.cols();
    next.resize(b.rows(), k);
    for(int s = 0; s < sweeps; ++s)
    {
      for_each_row_block(A.rows(), [&](Eigen::Index first, Eigen::Index last, std::size_t) {
        transpose_product_rows(A, x, first, last, [&](Eigen::Index r, const double* ax) {
          const double w = level.omega * level.inverse_diagonal[r];
          for(Eigen::Index c = 0; c < k; ++c) next(r, c) = x(r, c) + w * (b(r, c) - ax[c]);
        });
      });
      x.swap(next);
    }
  }

  template <class = void>
  void cycle(std::size_t l, const Eigen::MatrixXd& b, Eigen::MatrixXd& x, Workspace& work) const
  {
    if(l == levels_.size())
    {
      if(coarse_) x = coarse_->solve(b);
      else
      {
        first_sweep(last_, b, x);
        smooth(matrix(l), last_, b, x, work.next[l], 3);
      }
      return;
    }
    const Level& level = levels_[l];
    const Matrix& A = matrix(l);
    const Eigen::Index k = b.cols();
    first_sweep(level, b, x);
    smooth(A, level, b, x, work.next[l], 1);
    // the residual (in `next`), restricted
    Eigen::MatrixXd& residual = work.next[l];
    for_each_row_block(A.rows(), [&](Eigen::Index first, Eigen::Index last, std::size_t) {
      transpose_product_rows(A, x, first, last, [&](Eigen::Index r, const double* ax) {
        for(Eigen::Index c = 0; c < k; ++c) residual(r, c) = b(r, c) - ax[c];
      });
    });
    transpose_product(level.P, residual, work.rhs[l + 1]);
    cycle(l + 1, work.rhs[l + 1], work.solution[l + 1], work);
    x.noalias() += level.P * work.solution[l + 1]; // a scatter: serial
    smooth(A, level, b, x, work.next[l], 2);
  }

  const Matrix* top_ = nullptr;
  std::vector<Level> levels_;
  Level last_; // the coarsest matrix's diagonal and damping (its P, R unused)
  std::unique_ptr<Eigen::SimplicialLDLT<Matrix>> coarse_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_SOLVERS_AGGREGATION_MULTIGRID_H
