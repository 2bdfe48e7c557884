// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_ANDERSON_ACCELERATION_H
#define PME_INTERNAL_ANDERSON_ACCELERATION_H

// Anderson acceleration of a fixed-point iteration x <- G(x) (type II,
// Walker and Ni 2011; as Peng et al. 2018 use it for local-global geometry
// solvers): the next iterate is the combination of the last `depth + 1`
// images G(x_j) whose residuals G(x_j) - x_j combine to the smallest norm.
// The caller keeps the energy safeguard (reject a step that raises the
// energy, then reset()).

#include <Eigen/Core>
#include <Eigen/QR>

#include <algorithm>

namespace Poisson_mesh_editing {
namespace internal {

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
    if(dF_.rows() != n) { dF_.resize(n, depth_); dG_.resize(n, depth_); reset(); }
    if(has_previous_)
    {
      dF_.col(next_column_) = f - f_previous_;
      dG_.col(next_column_) = gv - g_previous_;
      next_column_ = (next_column_ + 1) % depth_;
      stored_ = std::min(stored_ + 1, depth_);
    }
    f_previous_ = f;
    g_previous_ = gv;
    has_previous_ = true;
    if(stored_ == 0) return g;
    // theta = argmin |f - dF theta| by its normal equations (depth x depth),
    // solved rank-revealingly: nearly parallel residual changes are common
    // near convergence.
    const auto D = dF_.leftCols(stored_);
    const Eigen::MatrixXd N = D.transpose() * D;
    const Eigen::VectorXd theta = N.completeOrthogonalDecomposition().solve(D.transpose() * f);
    if(!theta.allFinite()) { reset(); return g; }
    Eigen::MatrixXd out(g.rows(), g.cols());
    Eigen::Map<Eigen::VectorXd>(out.data(), n) = gv - dG_.leftCols(stored_) * theta;
    return out;
  }

private:
  int depth_;
  int stored_ = 0, next_column_ = 0;
  bool has_previous_ = false;
  Eigen::MatrixXd dF_, dG_;
  Eigen::VectorXd f_previous_, g_previous_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_ANDERSON_ACCELERATION_H
