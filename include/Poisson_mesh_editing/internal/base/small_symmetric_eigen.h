// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_BASE_SMALL_SYMMETRIC_EIGEN_H
#define PME_INTERNAL_BASE_SMALL_SYMMETRIC_EIGEN_H

// The eigen decomposition A = V diag(d) V^T of a small symmetric matrix
// (the 4x4 quaternion moments, Anderson acceleration's depth x depth Gram
// matrices) by cyclic Jacobi rotations, in plain loops over coefficients.
// Eigen's SelfAdjointEigenSolver and completeOrthogonalDecomposition did
// the same work here, but each cost compile time in every program that
// included them (measured in doc/layout.md); this costs none, and
// Jacobi's method is accurate to rounding for every eigenvalue.

#include <Eigen/Core>

#include <cmath>

namespace Poisson_mesh_editing {
namespace internal {

// `A` symmetric (its upper triangle is read); `d` its eigenvalues (unsorted),
// `V` the eigenvectors as columns, orthonormal.
template <class Matrix, class Vector>
void small_symmetric_eigen(Matrix A, Vector& d, Matrix& V)
{
  const Eigen::Index n = A.rows();
  for(Eigen::Index p = 0; p < n; ++p)
    for(Eigen::Index q = p + 1; q < n; ++q) A(q, p) = A(p, q);
  V.setIdentity(n, n);
  for(int sweep = 0; sweep < 64; ++sweep)
  {
    double off = 0.0, diagonal = 0.0;
    for(Eigen::Index p = 0; p < n; ++p)
    {
      diagonal += A(p, p) * A(p, p);
      for(Eigen::Index q = p + 1; q < n; ++q) off += A(p, q) * A(p, q);
    }
    if(!(off > 1e-34 * diagonal)) break; // off-diagonal below rounding of the diagonal (or not finite)
    for(Eigen::Index p = 0; p < n; ++p)
      for(Eigen::Index q = p + 1; q < n; ++q)
      {
        const double apq = A(p, q);
        if(apq == 0.0) continue;
        // The plane rotation (c, s) in (p, q) that zeroes A(p, q): t = s / c
        // the smaller root of t^2 + 2 theta t - 1 = 0.
        const double theta = (A(q, q) - A(p, p)) / (2.0 * apq);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for(Eigen::Index k = 0; k < n; ++k)
        {
          const double akp = A(k, p), akq = A(k, q);
          A(k, p) = c * akp - s * akq;
          A(k, q) = s * akp + c * akq;
        }
        for(Eigen::Index k = 0; k < n; ++k)
        {
          const double apk = A(p, k), aqk = A(q, k);
          A(p, k) = c * apk - s * aqk;
          A(q, k) = s * apk + c * aqk;
        }
        A(p, q) = A(q, p) = 0.0;
        for(Eigen::Index k = 0; k < n; ++k)
        {
          const double vkp = V(k, p), vkq = V(k, q);
          V(k, p) = c * vkp - s * vkq;
          V(k, q) = s * vkp + c * vkq;
        }
      }
  }
  d.resize(n);
  for(Eigen::Index p = 0; p < n; ++p) d[p] = A(p, p);
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_BASE_SMALL_SYMMETRIC_EIGEN_H
