// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_COMPARE_SURFACES_H
#define PME_COMPARE_SURFACES_H

/// \file compare_surfaces.h
/// Measures between two surfaces of any connectivity: distances (mean,
/// Hausdorff) and normal error by nearest point.

// compare_meshes() needs the same faces in both meshes; a repaired, remeshed
// or merged result has other faces. Here every measure goes by nearest
// point on the other surface (CGAL's AABB tree), in both directions.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingMeasures
/// Figures comparing a surface `A` with a reference surface `B` by nearest
/// points (any connectivity). The distances are measured at seven points of
/// every face (its corners, edge midpoints and centroid), means weighted by
/// face area; the normal figures at each face's centroid, against the
/// normal of `B`'s face nearest to it.
struct Surface_comparison
{
  double mean_distance_a_to_b = 0.0; ///< area-weighted mean distance from `A` to `B`
  double mean_distance_b_to_a = 0.0; ///< idem from `B` to `A`
  double mean_distance = 0.0;        ///< the mean of the two
  double max_distance_a_to_b = 0.0;  ///< the largest distance from `A`'s sample points to `B`
  double max_distance_b_to_a = 0.0;  ///< idem from `B` to `A`
  double hausdorff_distance = 0.0;   ///< the larger of the two (on the sample points)
  double mean_normal_angle = 0.0;    ///< area-weighted mean angle between `A`'s face normals and `B`'s nearest, degrees
  double max_normal_angle = 0.0;     ///< largest such angle, degrees
  std::size_t flipped_faces = 0;     ///< faces of `A` more than 90 degrees from `B`'s nearest face
  double bounding_box_diagonal = 0.0; ///< of `B`, to make the distances relative
  /// Per face of `A`, its normal's angle to `B`'s nearest face, degrees
  /// (`NaN` for a face of zero area).
  std::vector<double> face_normal_angles;
};

namespace internal {

// Nearest-point queries on one triangle set.
class Nearest_face
{
public:
  using K = CGAL::Simple_cartesian<double>;

  Nearest_face(const Point_matrix& X, const std::vector<Triangle>& faces)
  {
    triangles_.reserve(faces.size());
    normals_.reserve(faces.size());
    for(const Triangle& t : faces)
    {
      const Eigen::Vector3d a = X.row(t[0]).transpose(), b = X.row(t[1]).transpose(), c = X.row(t[2]).transpose();
      const Eigen::Vector3d n = (b - a).cross(c - a);
      if(!(n.norm() > 0.0)) continue; // a degenerate face: no normal, covered by its neighbours
      triangles_.emplace_back(point(a), point(b), point(c));
      normals_.push_back(n.normalized());
    }
    if(triangles_.empty()) throw Invalid_input("compare_surfaces: a surface has no face of positive area");
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.accelerate_distance_queries();
  }

  // The distance from p to the surface, and the normal of the nearest face.
  double distance(const Eigen::Vector3d& p, Eigen::Vector3d* normal = nullptr) const
  {
    const auto hit = tree_.closest_point_and_primitive(point(p));
    if(normal) *normal = normals_[std::size_t(hit.second - triangles_.begin())];
    return std::sqrt(CGAL::squared_distance(hit.first, point(p)));
  }

private:
  static K::Point_3 point(const Eigen::Vector3d& p) { return K::Point_3(p.x(), p.y(), p.z()); }
  using Iterator = std::vector<K::Triangle_3>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  std::vector<K::Triangle_3> triangles_;
  std::vector<Eigen::Vector3d> normals_;
  CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree_;
};

struct One_way_distance
{
  double mean = 0.0, max = 0.0;
};

// Distances from the faces of (X, faces) to `to`: area-weighted mean and max.
template <class = void>
inline One_way_distance one_way_distance(const Point_matrix& X, const std::vector<Triangle>& faces,
                                         const Nearest_face& to)
{
  One_way_distance d;
  double area = 0.0;
  for(const Triangle& t : faces)
  {
    const Eigen::Vector3d a = X.row(t[0]).transpose(), b = X.row(t[1]).transpose(), c = X.row(t[2]).transpose();
    const double w = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d samples[7] = {a, b, c, 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a), (a + b + c) / 3.0};
    double sum = 0.0;
    for(const Eigen::Vector3d& p : samples)
    {
      const double e = to.distance(p);
      sum += e;
      d.max = std::max(d.max, e);
    }
    d.mean += w * sum / 7.0;
    area += w;
  }
  d.mean = area > 0.0 ? d.mean / area : 0.0;
  return d;
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingMeasures
/// Compares the surface `(A, faces_a)` with the reference `(B, faces_b)`
/// by nearest points, for meshes of different connectivity (a repaired,
/// remeshed or merged result against its reference).
/// \throws Invalid_input if a surface has no face of positive area
template <class = void>
inline Surface_comparison compare_surfaces(const Point_matrix& A, const std::vector<Triangle>& faces_a,
                                           const Point_matrix& B, const std::vector<Triangle>& faces_b)
{
  const internal::Nearest_face near_a(A, faces_a), near_b(B, faces_b);
  Surface_comparison c;
  const internal::One_way_distance ab = internal::one_way_distance(A, faces_a, near_b),
                                   ba = internal::one_way_distance(B, faces_b, near_a);
  c.mean_distance_a_to_b = ab.mean;
  c.mean_distance_b_to_a = ba.mean;
  c.mean_distance = 0.5 * (ab.mean + ba.mean);
  c.max_distance_a_to_b = ab.max;
  c.max_distance_b_to_a = ba.max;
  c.hausdorff_distance = std::max(ab.max, ba.max);
  double area = 0.0, angles = 0.0;
  c.face_normal_angles.assign(faces_a.size(), std::nan(""));
  for(std::size_t f = 0; f < faces_a.size(); ++f)
  {
    const Triangle& t = faces_a[f];
    const Eigen::Vector3d a = A.row(t[0]).transpose(), b = A.row(t[1]).transpose(), cc = A.row(t[2]).transpose();
    const Eigen::Vector3d n = (b - a).cross(cc - a);
    const double w = 0.5 * n.norm();
    if(!(w > 0.0)) continue;
    Eigen::Vector3d nb;
    near_b.distance((a + b + cc) / 3.0, &nb);
    const double angle = std::atan2(n.normalized().cross(nb).norm(), n.normalized().dot(nb)) * 180.0 / 3.14159265358979323846;
    c.face_normal_angles[f] = angle;
    angles += w * angle;
    area += w;
    c.max_normal_angle = std::max(c.max_normal_angle, angle);
    if(angle > 90.0) ++c.flipped_faces;
  }
  c.mean_normal_angle = area > 0.0 ? angles / area : 0.0;
  if(B.rows() > 0) c.bounding_box_diagonal = (B.colwise().maxCoeff() - B.colwise().minCoeff()).norm();
  return c;
}

} // namespace Poisson_mesh_editing

#endif // PME_COMPARE_SURFACES_H
