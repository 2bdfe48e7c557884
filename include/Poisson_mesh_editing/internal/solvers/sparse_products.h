// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_SOLVERS_SPARSE_PRODUCTS_H
#define PME_INTERNAL_SOLVERS_SPARSE_PRODUCTS_H

// The sparse products of the iterative solvers (conjugate gradients and the
// multigrid cycle), in parallel over blocks of rows. A column-major matrix M
// is read column by column, which gives the rows of M^T X: for a symmetric
// matrix (both triangles stored) that is A X, rows in parallel with no
// scatter; for a prolongator P it is the restriction P^T X. Each row's sums
// run in the matrix's storage order, and sums over rows are taken per block
// of a fixed size and added in block order, so that no result depends on
// the number of threads.

#include <Poisson_mesh_editing/internal/base/parallel.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

constexpr Eigen::Index product_block_rows = 8192;

template <class = void>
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
// M.cols() rows of the result, X with M.rows() rows; up to 3 columns with
// the widths fixed at compile time): row(r, s), s[c] the entry of column c.
template <class Row>
void transpose_product_rows(const Eigen::SparseMatrix<double>& M, const Eigen::MatrixXd& X, Eigen::Index first,
                            Eigen::Index last, const Row& row)
{
  switch(X.cols())
  {
  case 0: return;
  case 1: product_detail::fixed_width_rows<1>(M, X, first, last, row); return;
  case 2: product_detail::fixed_width_rows<2>(M, X, first, last, row); return;
  case 3: product_detail::fixed_width_rows<3>(M, X, first, last, row); return;
  default: break;
  }
  const int* outer = M.outerIndexPtr();
  const int* inner = M.innerIndexPtr();
  const double* value = M.valuePtr();
  std::vector<double> s(std::size_t(X.cols()));
  for(Eigen::Index r = first; r < last; ++r)
  {
    std::fill(s.begin(), s.end(), 0.0);
    for(int p = outer[r]; p < outer[r + 1]; ++p)
      for(Eigen::Index c = 0; c < X.cols(); ++c) s[std::size_t(c)] += value[p] * X(inner[p], c);
    row(r, s.data());
  }
}

// Y = M^T X (M column-major and compressed), rows in parallel. Y is
// resized if needed.
template <class = void>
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

// C = A B (A and B column-major and compressed), the columns of C in
// parallel: each column gathers its terms a(i, k) b(k, j) (B's entries in
// storage order, then A's), orders them by row (stably) and sums each
// row's terms in that order, so C does not depend on the threads. Every
// row that a term reaches is stored, even where the terms cancel, so the
// pattern is the structural product's (P^T A P is structurally symmetric
// when A is).
template <class = void>
inline Eigen::SparseMatrix<double> sparse_product(const Eigen::SparseMatrix<double>& A,
                                                  const Eigen::SparseMatrix<double>& B)
{
  using Matrix = Eigen::SparseMatrix<double>;
  const Eigen::Index columns = B.cols();
  constexpr Eigen::Index block = 1024;
  struct Part
  {
    std::vector<int> rows, counts;
    std::vector<double> values;
  };
  std::vector<Part> parts(std::size_t((columns + block - 1) / block));
  for_each_index(parts.size(), [&](std::size_t b) {
    Part& part = parts[b];
    std::vector<std::pair<int, double>> terms;
    const Eigen::Index first = Eigen::Index(b) * block, last = std::min(columns, first + block);
    part.counts.reserve(std::size_t(last - first));
    for(Eigen::Index j = first; j < last; ++j)
    {
      terms.clear();
      for(Matrix::InnerIterator bk(B, j); bk; ++bk)
        for(Matrix::InnerIterator ai(A, bk.row()); ai; ++ai) terms.emplace_back(int(ai.row()), ai.value() * bk.value());
      std::stable_sort(terms.begin(), terms.end(), [](const std::pair<int, double>& x, const std::pair<int, double>& y) {
        return x.first < y.first;
      });
      int count = 0;
      for(std::size_t t = 0; t < terms.size(); ++count)
      {
        const int row = terms[t].first;
        double sum = 0.0;
        for(; t < terms.size() && terms[t].first == row; ++t) sum += terms[t].second;
        part.rows.push_back(row);
        part.values.push_back(sum);
      }
      part.counts.push_back(count);
    }
  }, 1, 2);
  std::vector<std::size_t> offset(parts.size() + 1, 0);
  for(std::size_t b = 0; b < parts.size(); ++b) offset[b + 1] = offset[b] + parts[b].rows.size();
  Matrix C(A.rows(), columns);
  C.resizeNonZeros(Eigen::Index(offset.back()));
  int* outer = C.outerIndexPtr();
  outer[0] = 0;
  for(std::size_t b = 0; b < parts.size(); ++b)
  {
    Eigen::Index j = Eigen::Index(b) * block;
    for(int count : parts[b].counts)
    {
      outer[j + 1] = outer[j] + count;
      ++j;
    }
  }
  for_each_index(parts.size(), [&](std::size_t b) {
    std::copy(parts[b].rows.begin(), parts[b].rows.end(), C.innerIndexPtr() + offset[b]);
    std::copy(parts[b].values.begin(), parts[b].values.end(), C.valuePtr() + offset[b]);
    std::vector<int>().swap(parts[b].rows);
    std::vector<double>().swap(parts[b].values);
  }, 1, 2);
  return C;
}

// C = (C + C^T) / 2 in place, for a structurally symmetric C (column-major,
// compressed, rows sorted in each column), columns in parallel; an entry
// whose mirror is not stored is kept as it is.
template <class = void>
inline void symmetrize(Eigen::SparseMatrix<double>& C)
{
  const int* outer = C.outerIndexPtr();
  const int* inner = C.innerIndexPtr();
  const Eigen::SparseMatrix<double>::Scalar* value = C.valuePtr();
  std::vector<double> mean(std::size_t(C.nonZeros()));
  for_each_index(std::size_t(C.outerSize()), [&](std::size_t j) {
    for(int p = outer[j]; p < outer[j + 1]; ++p)
    {
      const int i = inner[p];
      const int* found = std::lower_bound(inner + outer[i], inner + outer[i + 1], int(j));
      mean[std::size_t(p)] = found != inner + outer[i + 1] && *found == int(j)
                               ? 0.5 * (value[p] + value[found - inner])
                               : value[p];
    }
  });
  std::copy(mean.begin(), mean.end(), C.valuePtr());
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_SOLVERS_SPARSE_PRODUCTS_H
