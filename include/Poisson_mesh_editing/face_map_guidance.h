// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_FACE_MAP_GUIDANCE_H
#define PME_FACE_MAP_GUIDANCE_H

// Step 2 of the engine: per-face 3x3 maps in, divergence right-hand sides
// out. The source triangles (possibly another mesh with the domain's
// connectivity) are transformed by their face's map, and the gradient of
// each coordinate of the transformed triangle is taken on the domain face.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/exceptions.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingEngine
/// The guidance field of face `f` as a 3x3 matrix `W` whose column `d` is
/// the gradient, on the domain face, of coordinate `d` of the source face
/// mapped by `M`: `W = (sum_c g_c p_c^T) M^T`.
inline Eigen::Matrix3d mapped_face_gradient(const Discrete_operators& ops, const Point_matrix& source,
                                            std::size_t f, const Eigen::Matrix3d& M)
{
  const Triangle& t = ops.faces()[f];
  Eigen::Matrix3d P; // rows: source corners
  for(int c = 0; c < 3; ++c) P.row(c) = source.row(t[c]);
  return ops.hat_gradients(f) * P * M.transpose();
}

/// \ingroup PkgPoissonMeshEditingEngine
/// Adds the divergence of the guidance field given by per-face maps into
/// columns `first_column .. first_column + 2` of `rhs` (`n x k`).
/// `map_of_face(f)` returns the 3x3 map of face `f` (by face index); it is
/// called once per non-degenerate face. `source` has one row per domain
/// vertex. Throws `Invalid_input` on a size mismatch.
template <class FaceMapFunction>
void add_guidance_divergence(const Discrete_operators& ops, const Point_matrix& source,
                             const FaceMapFunction& map_of_face, Eigen::MatrixXd& rhs,
                             Eigen::Index first_column = 0)
{
  if(std::size_t(source.rows()) != ops.number_of_vertices())
    throw Invalid_input("guidance: the source has " + std::to_string(source.rows()) +
                        " vertices, the domain " + std::to_string(ops.number_of_vertices()));
  if(std::size_t(rhs.rows()) != ops.number_of_vertices() || first_column < 0 ||
     first_column + 3 > rhs.cols())
    throw Invalid_input("guidance: the right-hand side matrix has the wrong size");
  for(std::size_t f = 0; f < ops.number_of_faces(); ++f)
  {
    const double A = ops.area(f);
    if(A == 0.0) continue;
    const Eigen::Matrix3d W = mapped_face_gradient(ops, source, f, map_of_face(f));
    const Eigen::Matrix3d contrib = A * ops.hat_gradients(f).transpose() * W; // row c: corner c
    const Triangle& t = ops.faces()[f];
    for(int c = 0; c < 3; ++c)
      rhs.block<1, 3>(t[c], first_column) += contrib.row(c);
  }
}

/// \ingroup PkgPoissonMeshEditingEngine
/// The divergence right-hand side (`n x 3`) of the guidance field of the
/// per-face maps `maps` (one per face, by face index) applied to `source`.
/// With every map the identity and `source` the domain, solving returns the
/// domain; with one rotation `R` for all faces, the domain rotated by `R`.
inline Eigen::MatrixXd guidance_divergence(const Discrete_operators& ops, const Point_matrix& source,
                                           const std::vector<Eigen::Matrix3d>& maps)
{
  if(maps.size() != ops.number_of_faces())
    throw Invalid_input("guidance: " + std::to_string(maps.size()) + " face maps for " +
                        std::to_string(ops.number_of_faces()) + " faces");
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(ops.number_of_vertices()), 3);
  add_guidance_divergence(ops, source, [&](std::size_t f) -> const Eigen::Matrix3d& { return maps[f]; },
                          rhs, 0);
  return rhs;
}

} // namespace Poisson_mesh_editing

#endif // PME_FACE_MAP_GUIDANCE_H
