// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_SPARSE_PRODUCTS_H
#define PME_INTERNAL_SPARSE_PRODUCTS_H

// The sparse products of the iterative solvers (conjugate gradients and the
// multigrid cycle), in parallel over blocks of rows. A column-major matrix M
// is read column by column, which gives the rows of M^T X: for a symmetric
// matrix (both triangles stored) that is A X, rows in parallel with no
// scatter; for a prolongator P it is the restriction P^T X. Each row's sums
// run in the matrix's storage order, and sums over rows are taken per block
// of a fixed size and added in block order, so that no result depends on
// the number of threads.

#include <Poisson_mesh_editing/internal/parallel.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cstddef>

namespace Poisson_mesh_editing {
namespace internal {

constexpr Eigen::Index product_block_rows = 8192;

inline std::size_t row_blocks(Eigen::Index n)
{
  return std::size_t((n + product_block_rows - 1) / product_block_rows);
}

// body(first, last, block) for the rows first .. last of each block, the
// blocks in parallel.
template <class Body>
void for_each_row_block(Eigen::Index n, const Body& body)
{
  for_each_index(row_blocks(n), [&](std::size_t b) {
    const Eigen::Index first = Eigen::Index(b) * product_block_rows;
    body(first, std::min(n, first + product_block_rows), b);
  }, 1, 2);
}

namespace product_detail {

template <int K, class Row>
void fixed_width_rows(const Eigen::SparseMatrix<double>& M, const Eigen::MatrixXd& X, Eigen::Index first,
                      Eigen::Index last, const Row& row)
{
  const int* outer = M.outerIndexPtr();
  const int* inner = M.innerIndexPtr();
  const double* value = M.valuePtr();
  const double* x[K];
  for(int c = 0; c < K; ++c) x[c] = X.col(c).data();
  double s[K];
  for(Eigen::Index r = first; r < last; ++r)
  {
    for(int c = 0; c < K; ++c) s[c] = 0.0;
    for(int p = outer[r]; p < outer[r + 1]; ++p)
    {
      const double a = value[p];
      const int q = inner[p];
      for(int c = 0; c < K; ++c) s[c] += a * x[c][q];
    }
    row(r, s);
  }
}

} // namespace product_detail

// For the rows r = first .. last of M^T X (M column-major and compressed,
// M.cols() rows of the result, X with M.rows() rows and at most 3 columns):
// row(r, s), s[c] the entry of column c.
template <class Row>
void transpose_product_rows(const Eigen::SparseMatrix<double>& M, const Eigen::MatrixXd& X, Eigen::Index first,
                            Eigen::Index last, const Row& row)
{
  switch(X.cols())
  {
  case 1: product_detail::fixed_width_rows<1>(M, X, first, last, row); break;
  case 2: product_detail::fixed_width_rows<2>(M, X, first, last, row); break;
  case 3: product_detail::fixed_width_rows<3>(M, X, first, last, row); break;
  default: break;
  }
}

// Y = M^T X (M column-major and compressed; X at most 3 columns), rows in
// parallel. Y is resized if needed.
inline void transpose_product(const Eigen::SparseMatrix<double>& M, const Eigen::MatrixXd& X, Eigen::MatrixXd& Y)
{
  const Eigen::Index k = X.cols();
  Y.resize(M.cols(), k);
  for_each_row_block(M.cols(), [&](Eigen::Index first, Eigen::Index last, std::size_t) {
    transpose_product_rows(M, X, first, last, [&](Eigen::Index r, const double* s) {
      for(Eigen::Index c = 0; c < k; ++c) Y(r, c) = s[c];
    });
  });
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_SPARSE_PRODUCTS_H
