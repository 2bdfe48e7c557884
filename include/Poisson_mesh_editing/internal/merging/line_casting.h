// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_LINE_CASTING_H
#define PME_INTERNAL_MERGING_LINE_CASTING_H

// Casting lines onto a merge part (projection and cylindrical mapping,
// Yu et al. 2004, 4.2): CGAL's AABB tree finds the faces a line crosses,
// so a cast costs O(log F + hits) instead of a test of every face.

#include <Poisson_mesh_editing/internal/merging/seam_tools.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// Where a line o + s d meets a part: the crossing with the preferred
// parameter, the one minimizing |s - prefer| among s >= min_s.
struct Line_hit
{
  int face = -1;
  double s = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// The faces of one part in an AABB tree, built once, cast many times.
// A template with one defaulted, unused parameter (`Line_caster<>`): compiled
// where the merge is instantiated, not in every translation unit that includes it.
template <class = void>
class Line_caster
{
public:
  explicit Line_caster(const Merge_part& part) : part_(part)
  {
    const K::Is_degenerate_3 degenerate = K().is_degenerate_3_object();
    for(std::size_t f = 0; f < part.F.size(); ++f)
    {
      const K::Triangle_3 t(point(part.F[f][0]), point(part.F[f][1]), point(part.F[f][2]));
      if(degenerate(t)) continue; // no crossing to find, and CGAL's tests require a proper triangle
      triangles_.push_back(t);
      face_of_.push_back(int(f));
    }
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.build();
  }

  Line_caster(const Line_caster&) = delete;
  Line_caster& operator=(const Line_caster&) = delete;

  // The crossing of o + s d (s >= min_s; min_s may be minus infinity) with
  // the preferred parameter; face -1 if the line misses the part.
  Line_hit cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double prefer, double min_s) const
  {
    Line_hit best;
    if(triangles_.empty() || !o.allFinite() || !d.allFinite() || !(d.norm() > 0.0) || std::isnan(min_s)) return best;
    std::vector<Primitive::Id> crossed;
    const K::Vector_3 dir(d.x(), d.y(), d.z());
    if(std::isfinite(min_s))
    {
      const Eigen::Vector3d start = o + min_s * d;
      if(!start.allFinite()) return best;
      tree_.all_intersected_primitives(K::Ray_3(K::Point_3(start.x(), start.y(), start.z()), dir),
                                       std::back_inserter(crossed));
    }
    else
      tree_.all_intersected_primitives(K::Line_3(K::Point_3(o.x(), o.y(), o.z()), dir), std::back_inserter(crossed));
    std::vector<int> faces;
    faces.reserve(crossed.size());
    for(const Primitive::Id& id : crossed) faces.push_back(face_of_[std::size_t(id - triangles_.begin())]);
    std::sort(faces.begin(), faces.end()); // ties go to the lowest face index
    // The parameter of each crossing (Moller-Trumbore), in double precision.
    double best_score = std::numeric_limits<double>::infinity();
    for(int f : faces)
    {
      const Triangle& t = part_.F[std::size_t(f)];
      const Eigen::Vector3d a = part_.X.row(t[0]).transpose(), b = part_.X.row(t[1]).transpose(),
                            c = part_.X.row(t[2]).transpose();
      const Eigen::Vector3d e1 = b - a, e2 = c - a, h = d.cross(e2);
      const double det = e1.dot(h);
      if(std::abs(det) < 1e-300) continue; // the line lies in the face's plane
      const Eigen::Vector3d w = o - a, q = w.cross(e1);
      const double s = e2.dot(q) / det;
      if(s < min_s) continue;
      const double score = std::abs(s - prefer);
      if(score < best_score)
      {
        best_score = score;
        best.face = f;
        best.s = s;
        best.point = o + s * d;
      }
    }
    return best;
  }

private:
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Triangles = std::vector<K::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

  K::Point_3 point(int v) const { return K::Point_3(part_.X(v, 0), part_.X(v, 1), part_.X(v, 2)); }

  const Merge_part& part_;
  Triangles triangles_;
  std::vector<int> face_of_;
  Tree tree_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_LINE_CASTING_H
