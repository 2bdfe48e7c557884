// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_COMPARE_MESHES_H
#define PME_COMPARE_MESHES_H

/// \file compare_meshes.h
/// Measures between two compatible meshes: normal angles, vertex distances, flipped faces.

// Measures between two compatible meshes (same connectivity): the quality
// figures of denoising against a ground truth, usable on any FaceGraph.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/mesh_checks.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

namespace internal {

// Angle between two unit normals in degrees, NaN if either is zero.
template <class = void>
inline double angle_in_degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  if(a.squaredNorm() == 0.0 || b.squaredNorm() == 0.0) return std::nan("");
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / 3.14159265358979323846;
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingMeasures
/// Figures comparing a mesh `A` with a reference `B` of the same connectivity.
struct Mesh_comparison
{
  double mean_normal_angle = 0.0;    ///< mean angle between corresponding face normals, degrees
  double max_normal_angle = 0.0;     ///< largest such angle, degrees
  double mean_vertex_distance = 0.0; ///< mean distance between corresponding vertices
  double max_vertex_distance = 0.0;  ///< largest such distance
  std::size_t flipped_faces = 0;     ///< faces of `A` more than 90 degrees from `B`'s, or of zero area
  std::size_t compared_faces = 0;    ///< faces with a normal in both (degenerate in `B` are skipped)
  double bounding_box_diagonal = 0.0; ///< of `B`, to make the distances relative
  double mean_edge_length = 0.0;     ///< of `B`, idem
};

/// \ingroup PkgPoissonMeshEditingMeasures
/// Angles, in degrees, between the unit normals of `A` and `B` face by face
/// (`NaN` where a face is degenerate in either shape).
template <class = void>
inline std::vector<double> normal_angles(const Point_matrix& A, const Point_matrix& B, const std::vector<Triangle>& faces)
{
  if(A.rows() != B.rows()) throw Invalid_input("normal_angles: the shapes have different vertex counts");
  const std::vector<Eigen::Vector3d> na = face_normals(A, faces), nb = face_normals(B, faces);
  std::vector<double> angle(faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f)
    angle[f] = internal::angle_in_degrees(na[f], nb[f]);
  return angle;
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// The figures of `Mesh_comparison` for two shapes on the same triangles.
template <class = void>
inline Mesh_comparison compare_shapes(const Point_matrix& A, const Point_matrix& B, const std::vector<Triangle>& faces)
{
  if(A.rows() != B.rows()) throw Invalid_input("compare_shapes: the shapes have different vertex counts");
  Mesh_comparison c;
  const std::vector<Eigen::Vector3d> na = face_normals(A, faces), nb = face_normals(B, faces);
  double sum = 0.0;
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    if(nb[f].squaredNorm() == 0.0) continue;
    ++c.compared_faces;
    const double angle = internal::angle_in_degrees(na[f], nb[f]);
    if(std::isnan(angle)) { ++c.flipped_faces; continue; } // collapsed in A
    sum += angle;
    c.max_normal_angle = std::max(c.max_normal_angle, angle);
    if(angle > 90.0) ++c.flipped_faces;
  }
  c.mean_normal_angle = c.compared_faces ? sum / double(c.compared_faces) : 0.0;
  if(A.rows() > 0)
  {
    const Eigen::VectorXd d = (A - B).rowwise().norm();
    c.mean_vertex_distance = d.mean();
    c.max_vertex_distance = d.maxCoeff();
  }
  c.bounding_box_diagonal = bounding_box_diagonal(B);
  c.mean_edge_length = mean_edge_length(B, faces);
  return c;
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Compares the mesh `a` with the reference `b`: normal angles, vertex
/// distances, flipped faces (`Mesh_comparison`).
/// `np1`, `np2`: `vertex_point_map`, `vertex_index_map`, `face_index_map` of each.
/// \throws Invalid_input if the meshes are not compatible (naming the first
///         differing face), not triangle meshes, or hold a non-finite coordinate
template <class TM1, class TM2, class NP1 = CGAL::parameters::Default_named_parameters,
          class NP2 = CGAL::parameters::Default_named_parameters>
Mesh_comparison compare_meshes(const TM1& a, const TM2& b, const NP1& np1 = CGAL::parameters::default_values(),
                               const NP2& np2 = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Indexed_mesh<TM1> ia(a, np1, "first mesh");
  Indexed_mesh<TM2> ib(b, np2, "second mesh");
  internal::check_same_connectivity(ia, ib);
  const Point_matrix A = ia.read_points(const_vertex_point_map_of(a, np1));
  const Point_matrix B = ib.read_points(const_vertex_point_map_of(b, np2));
  return compare_shapes(A, B, ia.triangles());
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Mean angle in degrees between the face normals of two compatible meshes
/// (`compare_meshes(a, b).mean_normal_angle`).
template <class TM1, class TM2, class NP1 = CGAL::parameters::Default_named_parameters,
          class NP2 = CGAL::parameters::Default_named_parameters>
double mean_normal_angle(const TM1& a, const TM2& b, const NP1& np1 = CGAL::parameters::default_values(),
                         const NP2& np2 = CGAL::parameters::default_values())
{
  return compare_meshes(a, b, np1, np2).mean_normal_angle;
}

} // namespace Poisson_mesh_editing

#endif // PME_COMPARE_MESHES_H
