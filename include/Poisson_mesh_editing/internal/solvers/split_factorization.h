// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_SOLVERS_SPLIT_FACTORIZATION_H
#define PME_INTERNAL_SOLVERS_SPLIT_FACTORIZATION_H

// The split form of PoissonFactorizationTraits (analyze, factorize, factor,
// solve) over an Eigen sparse decomposition, for the factorization models.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <utility>

namespace Poisson_mesh_editing {
namespace internal {

// `Decomposition` (an Eigen sparse solver: analyzePattern, factorize, info)
// made afresh by each analysis, so that copies of the model made before
// keep the factorization they had. The model calls analyze_with(A,
// constructor arguments) from its analyze(A) and defines solve().
template <class Decomposition>
class Split_factorization
{
public:
  // The numeric factorization after an analysis.
  template <class = void>
  bool factorize(const Eigen::SparseMatrix<double>& A)
  {
    if(!solver_) return false;
    solver_->factorize(A);
    return solver_->info() == Eigen::Success;
  }

protected:
  template <class... Arguments>
  bool analyze_with(const Eigen::SparseMatrix<double>& A, Arguments&&... arguments)
  {
    solver_ = std::make_shared<Decomposition>(std::forward<Arguments>(arguments)...);
    solver_->analyzePattern(A);
    return solver_->info() == Eigen::Success;
  }
  // whether a factorization succeeded
  bool factored() const { return solver_ && solver_->info() == Eigen::Success; }

  std::shared_ptr<Decomposition> solver_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_SOLVERS_SPLIT_FACTORIZATION_H
