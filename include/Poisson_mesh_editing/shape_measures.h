// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_SHAPE_MEASURES_H
#define PME_SHAPE_MEASURES_H

/// \file shape_measures.h
/// Measures of shapes given as index arrays: volume, area, normals, distortion.

// Measures of shapes given as index arrays (read a mesh with
// `read_indexed_mesh()` of Indexed_mesh.h), used by the tests, tools and benchmarks.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/Indexed_mesh.h> // read_indexed_mesh(), which callers of the measures use
#include <Poisson_mesh_editing/internal/base/memory.h>
#include <Poisson_mesh_editing/types.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/topology.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingMeasures
/// How far a deformation is from rigid, face by face.
struct Distortion
{
  double mean = 0.0;        ///< area-weighted mean over the faces
  double rms = 0.0;         ///< area-weighted root mean square (the square root of an ARAP-type energy per area)
  double max = 0.0;         ///< largest face value
  std::size_t faces = 0;    ///< non-degenerate faces measured
};

/// \ingroup PkgPoissonMeshEditingMeasures
/// The distortion of the deformation `X0 -> X`: for each face, the
/// Frobenius distance `|H - R|` of its deformation gradient `H` (the linear
/// map taking the face's edges and unit normal in `X0` to those in `X`) from
/// the nearest rotation `R` (polar decomposition). Zero for a rigid motion;
/// `|s - 1| sqrt(2)` for a uniform scale `s` of a face. Degenerate faces of
/// `X0` are skipped.
template <class = void>
inline Distortion deformation_distortion(const Point_matrix& X0, const Point_matrix& X,
                                         const std::vector<Triangle>& faces)
{
  Distortion d;
  double area_sum = 0.0, acc = 0.0, acc2 = 0.0;
  for(const Triangle& t : faces)
  {
    const Eigen::Vector3d p0 = X0.row(t[0]).transpose(), p1 = X0.row(t[1]).transpose(), p2 = X0.row(t[2]).transpose();
    Eigen::Matrix3d H;
    if(!deformation_gradient(p0, p1, p2, X.row(t[0]).transpose(), X.row(t[1]).transpose(), X.row(t[2]).transpose(), H))
      continue;
    const double a = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    const double e = (H - polar_decomposition(H).R).norm();
    acc += a * e;
    acc2 += a * e * e;
    area_sum += a;
    d.max = std::max(d.max, e);
    ++d.faces;
  }
  if(area_sum > 0.0)
  {
    d.mean = acc / area_sum;
    d.rms = std::sqrt(acc2 / area_sum);
  }
  return d;
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// The number of faces that the deformation `X0 -> X` turns by more than 90
/// degrees from an edge neighbour (`count_folded_faces()` of the rotations
/// of the faces' deformation gradients): the folds that a deformation which
/// buckles makes. Degenerate faces of `X0` count as unrotated.
template <class = void>
inline std::size_t folded_faces(const Point_matrix& X0, const Point_matrix& X, const std::vector<Triangle>& faces)
{
  if(X0.rows() != X.rows()) throw Invalid_input("folded_faces: different vertex counts");
  std::vector<Eigen::Quaterniond> q(faces.size(), Eigen::Quaterniond::Identity());
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const Triangle& t = faces[f];
    Eigen::Matrix3d H;
    if(deformation_gradient(X0.row(t[0]).transpose(), X0.row(t[1]).transpose(), X0.row(t[2]).transpose(),
                            X.row(t[0]).transpose(), X.row(t[1]).transpose(), X.row(t[2]).transpose(), H))
      q[f] = Eigen::Quaterniond(polar_decomposition(H).R);
  }
  return count_folded_faces(q, face_adjacency(faces));
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Signed volume enclosed by the triangles (divergence theorem); meaningful
/// for a closed, consistently oriented mesh (positive for outward normals).
template <class = void>
inline double enclosed_volume(const Point_matrix& X, const std::vector<Triangle>& faces)
{
  double v = 0.0;
  for(const Triangle& t : faces)
    v += X.row(t[0]).dot(X.row(t[1]).cross(X.row(t[2])));
  return v / 6.0;
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// The smallest angle, in radians, of the triangle (a, b, c); 0 for a
/// degenerate one (a zero-length edge).
template <class = void>
inline double smallest_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d p[3] = {a, b, c};
  // the angle opposite the shortest edge (one arctangent: the merge's
  // reshaping asks for it at every edge near the seam after each compute)
  int k = 0;
  double shortest = (b - c).squaredNorm();
  for(int j = 1; j < 3; ++j)
  {
    const double l = (p[(j + 1) % 3] - p[(j + 2) % 3]).squaredNorm();
    if(l < shortest) { shortest = l; k = j; }
  }
  const Eigen::Vector3d u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
  if(!(u.squaredNorm() > 0.0 && v.squaredNorm() > 0.0)) return 0.0;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Total area of the triangles.
template <class = void>
inline double surface_area(const Point_matrix& X, const std::vector<Triangle>& faces)
{
  double a = 0.0;
  for(const Triangle& t : faces)
    a += 0.5 * (X.row(t[1]) - X.row(t[0])).cross(X.row(t[2]) - X.row(t[0])).norm();
  return a;
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Unit normals of the triangles (zero for a degenerate one), written into
/// `n` (resized; its storage is reused when it has the size already, for a
/// caller that computes them on every iteration).
template <class = void>
inline void face_normals(const Point_matrix& X, const std::vector<Triangle>& faces, std::vector<Eigen::Vector3d>& n)
{
  internal::resize_large(n, faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const Triangle& t = faces[f];
    const Eigen::Vector3d c = (X.row(t[1]) - X.row(t[0])).cross(X.row(t[2]) - X.row(t[0])).transpose();
    const double l = c.norm();
    n[f] = l > 0.0 ? Eigen::Vector3d(c / l) : Eigen::Vector3d::Zero();
  }
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Unit normals of the triangles (zero for a degenerate one).
template <class = void>
inline std::vector<Eigen::Vector3d> face_normals(const Point_matrix& X, const std::vector<Triangle>& faces)
{
  std::vector<Eigen::Vector3d> n;
  face_normals(X, faces, n);
  return n;
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Number of faces whose normal in `X` points more than 90 degrees away
/// from `expected[f]` (or that collapsed to zero area).
template <class = void>
inline std::size_t count_flipped_faces(const Point_matrix& X, const std::vector<Triangle>& faces,
                                       const std::vector<Eigen::Vector3d>& expected)
{
  if(expected.size() != faces.size())
    throw Invalid_input("count_flipped_faces: " + std::to_string(expected.size()) + " normals for " +
                        std::to_string(faces.size()) + " faces");
  const std::vector<Eigen::Vector3d> n = face_normals(X, faces);
  std::size_t k = 0;
  for(std::size_t f = 0; f < faces.size(); ++f)
    if(!(n[f].dot(expected[f]) > 0.0)) ++k;
  return k;
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Mean length of the triangles' edges (an inner edge counts once per face;
/// 0 without faces).
template <class = void>
inline double mean_edge_length(const Point_matrix& X, const std::vector<Triangle>& faces)
{
  double total = 0.0;
  for(const Triangle& t : faces)
    for(int c = 0; c < 3; ++c) total += (X.row(t[c]) - X.row(t[(c + 1) % 3])).norm();
  return faces.empty() ? 0.0 : total / double(3 * faces.size());
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Length of the diagonal of the axis-aligned bounding box.
template <class = void>
inline double bounding_box_diagonal(const Point_matrix& X)
{
  if(X.rows() == 0) return 0.0;
  return (X.colwise().maxCoeff() - X.colwise().minCoeff()).norm();
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Largest distance between corresponding vertices of two shapes.
template <class = void>
inline double max_vertex_distance(const Point_matrix& A, const Point_matrix& B)
{
  if(A.rows() != B.rows()) throw Invalid_input("max_vertex_distance: different vertex counts");
  return A.rows() == 0 ? 0.0 : (A - B).rowwise().norm().maxCoeff();
}

/// \ingroup PkgPoissonMeshEditingMeasures
/// Linear vertex interpolation `(1 - t) A + t B`: the baseline.
template <class = void>
inline Point_matrix linear_interpolation(const Point_matrix& A, const Point_matrix& B, double t)
{
  if(A.rows() != B.rows()) throw Invalid_input("linear_interpolation: different vertex counts");
  return (1.0 - t) * A + t * B;
}

} // namespace Poisson_mesh_editing

#endif // PME_SHAPE_MEASURES_H
