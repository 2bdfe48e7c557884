// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_TYPES_H
#define PME_TYPES_H

/// \file types.h
/// The index-level types every layer of the library shares: vertex
/// positions as a matrix, triangles as index triples, and a mesh as both.

#include <Eigen/Core>

#include <array>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingEngine
/// Vertex positions, one row per vertex index, columns x, y, z.
using Point_matrix = Eigen::Matrix<double, Eigen::Dynamic, 3>;

/// \ingroup PkgPoissonMeshEditingEngine
/// A triangle as three vertex indices, in the face's orientation.
using Triangle = std::array<int, 3>;

/// \ingroup PkgPoissonMeshEditingEngine
/// A mesh as index arrays: positions and triangles (see `read_indexed_mesh()`).
struct Indexed_shape
{
  Point_matrix points;             ///< one row per vertex index
  std::vector<Triangle> triangles; ///< by face index
};

} // namespace Poisson_mesh_editing

#endif // PME_TYPES_H
