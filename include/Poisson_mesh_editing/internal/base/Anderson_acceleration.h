// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_BASE_ANDERSON_ACCELERATION_H
#define PME_INTERNAL_BASE_ANDERSON_ACCELERATION_H

// Anderson acceleration of a fixed-point iteration x <- G(x) (type II,
// Walker and Ni 2011; as Peng et al. 2018 use it for local-global geometry
// solvers): the next iterate is the combination of the last `depth + 1`
// images G(x_j) whose residuals G(x_j) - x_j combine to the smallest norm.
// The caller keeps the energy safeguard (reject a step that raises the
// energy, then reset()). The history of residual and image differences is
// kept in single precision (half the memory: at ten million vertices and
// depth 6 it is 1.4 GB, not 2.9), and made only from the second step on:
// it only weighs a correction of the plain step, whose own value is exact,
// and a difference that is zero (a held vertex's row) stays exactly zero.

#include <Poisson_mesh_editing/internal/base/small_symmetric_eigen.h>

#include <Eigen/Core>

#include <algorithm>
#include <limits>

namespace Poisson_mesh_editing {
namespace internal {

// A template with one defaulted, unused parameter (used as `Anderson_acceleration<>`): its
// member functions are compiled only where the deformation is instantiated,
// not in every translation unit that includes this header.
template <class = void>
class Anderson_acceleration
{
public:
  /// `depth` past steps are combined; 0 gives the plain iteration.
  explicit Anderson_acceleration(int depth) : depth_(std::max(0, depth)) {}

  /// Forgets the history (after a rejected step).
  void reset() { stored_ = 0; next_column_ = 0; has_previous_ = false; }

  /// The next iterate from the current one `x` and its image `g = G(x)`.
  Eigen::MatrixXd next(const Eigen::MatrixXd& x, const Eigen::MatrixXd& g)
  {
    const Eigen::Index n = g.size();
    const Eigen::Map<const Eigen::VectorXd> gv(g.data(), n), xv(x.data(), n);
    const Eigen::VectorXd f = gv - xv;
    if(depth_ == 0) return g;
    if(has_previous_ && f_previous_.size() != n) reset(); // another problem size
    if(has_previous_)
    {
      if(dF_.rows() != n) { dF_.resize(n, depth_); dG_.resize(n, depth_); gram_.resize(depth_, depth_); }
      const int c = next_column_;
      dF_.col(c) = (f - f_previous_.cast<double>()).cast<float>();
      dG_.col(c) = (gv - g_previous_).cast<float>();
      next_column_ = (next_column_ + 1) % depth_;
      stored_ = std::min(stored_ + 1, depth_);
      // The Gram matrix dF^T dF, kept: only the new column's entries change.
      for(int j = 0; j < stored_; ++j) gram_(c, j) = gram_(j, c) = dF_.col(c).cast<double>().dot(dF_.col(j).cast<double>());
    }
    f_previous_ = f.cast<float>();
    g_previous_ = gv;
    has_previous_ = true;
    if(stored_ == 0) return g;
    // theta = argmin |f - dF theta| by its normal equations (depth x depth),
    // the minimum-norm solution by the pseudo-inverse of N: nearly parallel
    // residual changes are common near convergence, and directions of N
    // below rounding of its largest eigenvalue are dropped.
    // (dot products and column sums: Eigen's general matrix products cost
    // compile time in every program that includes this; doc/layout.md)
    const Eigen::Index m = stored_;
    const Eigen::MatrixXd N = gram_.topLeftCorner(m, m);
    Eigen::VectorXd b(m);
    for(Eigen::Index i = 0; i < m; ++i) b[i] = dF_.col(i).cast<double>().dot(f);
    if(!N.allFinite() || !b.allFinite()) { reset(); return g; }
    Eigen::VectorXd lambda;
    Eigen::MatrixXd V;
    small_symmetric_eigen(N, lambda, V);
    const double floor = lambda.maxCoeff() * double(m) * std::numeric_limits<double>::epsilon();
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(m);
    for(Eigen::Index k = 0; k < m; ++k)
      if(lambda[k] > floor) theta += V.col(k) * (V.col(k).dot(b) / lambda[k]);
    if(!theta.allFinite()) { reset(); return g; }
    Eigen::MatrixXd out(g.rows(), g.cols());
    Eigen::Map<Eigen::VectorXd> o(out.data(), n);
    o = gv;
    for(Eigen::Index k = 0; k < m; ++k) o -= theta[k] * dG_.col(k).cast<double>();
    return out;
  }

private:
  int depth_;
  int stored_ = 0, next_column_ = 0;
  bool has_previous_ = false;
  Eigen::MatrixXf dF_, dG_;
  Eigen::MatrixXd gram_;
  Eigen::VectorXf f_previous_; // the residual's own rounding is below its differences' use
  Eigen::VectorXd g_previous_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_BASE_ANDERSON_ACCELERATION_H
