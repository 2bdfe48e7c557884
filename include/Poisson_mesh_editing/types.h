// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_TYPES_H
#define PME_TYPES_H

/// \file types.h
/// The index-level types every layer of the library shares: vertex
/// positions as a matrix, triangles as index triples, and a mesh as both.

#include <Poisson_mesh_editing/exceptions.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <string>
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

/// \ingroup PkgPoissonMeshEditingEngine
/// The largest coordinate magnitude the algorithms accept, 1e70: fourth
/// powers of lengths (squared areas) stay finite in double precision. A
/// larger mesh is refused, with a message that says to scale it.
constexpr double max_coordinate_magnitude = 1e70;

/// \ingroup PkgPoissonMeshEditingEngine
/// The smallest extent (largest side of the bounding box) of a mesh with
/// any extent, 1e-70:
/// fourth powers of lengths stay normal numbers. A smaller mesh (other
/// than one whose points all coincide) is refused, with a message that says
/// to scale it.
constexpr double min_mesh_extent = 1e-70;

/// \ingroup PkgPoissonMeshEditingEngine
/// Checks that every coordinate of `X` is finite and at most
/// `max_coordinate_magnitude` in magnitude, and that the points span at
/// least `min_mesh_extent` unless they all coincide. Throws `Invalid_input`
/// naming `name` and the first offending vertex (or the extent).
inline void check_coordinates(const Point_matrix& X, const std::string& name)
{
  for(Eigen::Index i = 0; i < X.rows(); ++i)
    for(int c = 0; c < 3; ++c)
    {
      const double x = X(i, c);
      if(!std::isfinite(x))
        throw Invalid_input(name + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
      if(std::abs(x) > max_coordinate_magnitude)
        throw Invalid_input(name + ": vertex " + std::to_string(i) + " has the coordinate " + internal::number_text(x) +
                            ", beyond the supported magnitude 1e70 (scale the mesh down)");
    }
  if(X.rows() == 0) return;
  // The bounding box's largest side (a diagonal's squares could underflow).
  const double extent = (X.colwise().maxCoeff() - X.colwise().minCoeff()).maxCoeff();
  if(extent > 0.0 && extent < min_mesh_extent)
    throw Invalid_input(name + ": the mesh spans only " + internal::number_text(extent) +
                        " (largest side of its bounding box), below the supported 1e-70 (scale the mesh up)");
}

} // namespace Poisson_mesh_editing

#endif // PME_TYPES_H
