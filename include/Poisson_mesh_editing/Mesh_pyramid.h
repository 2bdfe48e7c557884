// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_MESH_PYRAMID_H
#define PME_MESH_PYRAMID_H

/// \file Mesh_pyramid.h
/// A multiresolution pyramid of a triangle mesh with its details (Yu et al.
/// 2004, 4.1.1): coarser levels by half-edge collapses that keep chosen
/// vertices, and each finer vertex encoded against the next coarser surface.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>
#include <Poisson_mesh_editing/types.h>

#include <Poisson_mesh_editing/internal/pyramid/Half_edge_collapser.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDeformation
/// A mesh pyramid for multiresolution editing (Yu et al. 2004, 4.1.1; the
/// hierarchy is built as Guskov et al. 1999 do, by half-edge collapses, so
/// every coarser level's vertices are vertices of the finer one, at their
/// original positions). Level 0 is the mesh itself; the last level is the
/// coarsest. Each vertex a level removes is encoded against the next
/// coarser level's surface: the closest point (face and barycentric
/// coordinates) and the offset from it. `collapse()` adds the details back
/// onto an edited coarsest level: offsets turned by the rotation and scaled
/// by the scale blended at the base point, level by level, in time linear
/// in the vertex count (and in parallel with TBB).
///
/// Vertex rules: a vertex with `group < 0` and `pinned` false is free and
/// may collapse into any neighbour; a vertex with `group = g >= 0` may
/// collapse only into a neighbour of the same group (a condition's vertex
/// set stays one connected set); a pinned vertex is on every level. A
/// vertex on an outline (a border of the mesh; for a group's vertex, also
/// a neighbour of another group or of a free vertex) collapses only along
/// that outline, into a neighbour on it, and only where the outline is
/// straight (within 10 degrees): borders, a region's outline and a curve
/// keep their shape and their corners, an open curve its ends. No collapse
/// breaks the surface (the link condition), puts a face at 60 degrees or
/// more from the original surface its corners stand for (the summed area
/// normals of the vertices merged into each), or makes a sliver
/// (`4 sqrt(3) area / sum of squared edges` below 0.15).
class Mesh_pyramid
{
public:
  /// `progress(done, total)` after each level is simplified and encoded.
  using Progress_callback = std::function<void(std::size_t, std::size_t)>;

  /// One level: which finest-level vertices it keeps, and its triangles in
  /// its own numbering.
  struct Level
  {
    std::vector<int> vertices;     ///< finest-level index of each of its vertices
    std::vector<Triangle> faces;   ///< triangles, indices into `vertices`
  };

  /// Builds `levels` coarser levels down to about `coarse_vertices`
  /// vertices (geometrically spaced sizes). `group` and `pinned` (one entry
  /// per vertex, or empty: all free) give the vertex rules above. The
  /// coarsest level may keep more vertices than asked when the rules leave
  /// nothing to collapse. Throws `Invalid_input` if the sizes are out of
  /// range or an edge has more than two faces (naming it).
  template <class = void>
  Mesh_pyramid(const Point_matrix& X0, const std::vector<Triangle>& faces, std::size_t coarse_vertices, int levels = 1,
               const std::vector<int>& group = std::vector<int>(), const std::vector<char>& pinned = std::vector<char>(),
               const Progress_callback& progress = Progress_callback())
  {
    const std::size_t n = std::size_t(X0.rows());
    if(levels < 1 || levels > 16) throw Invalid_input("mesh pyramid: levels must be 1 to 16, got " + std::to_string(levels));
    if(coarse_vertices < 4 || coarse_vertices >= n)
      throw Invalid_input("mesh pyramid: the coarse size must be at least 4 and below the mesh's " + std::to_string(n) +
                          " vertices, got " + std::to_string(coarse_vertices));
    if((!group.empty() && group.size() != n) || (!pinned.empty() && pinned.size() != n))
      throw Invalid_input("mesh pyramid: one group and one pinned flag per vertex are needed");
    internal::Half_edge_collapser collapser(X0, faces, group, pinned);
    levels_.resize(std::size_t(levels) + 1);
    levels_[0].vertices.resize(n);
    for(std::size_t i = 0; i < n; ++i) levels_[0].vertices[i] = int(i);
    levels_[0].faces = faces;
    details_.resize(std::size_t(levels));
    for(int k = 1; k <= levels; ++k)
    {
      const double ratio = double(coarse_vertices) / double(n);
      const std::size_t target = std::max(coarse_vertices, std::size_t(double(n) * std::pow(ratio, double(k) / levels)));
      collapser.collapse_to(target);
      collapser.snapshot(levels_[std::size_t(k)].vertices, levels_[std::size_t(k)].faces);
      encode(X0, std::size_t(k));
      if(progress) progress(std::size_t(k), std::size_t(levels));
    }
  }

  /// The number of levels, the mesh itself included.
  std::size_t number_of_levels() const { return levels_.size(); }
  /// Level `k` (0: the mesh; `number_of_levels() - 1`: the coarsest).
  const Level& level(std::size_t k) const { return levels_.at(k); }
  /// The coarsest level.
  const Level& coarsest() const { return levels_.back(); }

  /// The finest-level positions after adding the details back onto the
  /// coarsest level's positions `Y` (one row per coarsest vertex), whose
  /// vertices carry the linear maps `A` of the edit (each `s R`: the
  /// rotation and scale of the local frame change each detail follows),
  /// into `out` (resized; reusing one matrix across edits saves its
  /// allocation). A detail follows the barycentric blend of its base
  /// face's maps (as linear blend skinning does: between neighbouring
  /// coarse vertices the rotations differ little, and offsets are short).
  template <class = void>
  void collapse(const Point_matrix& Y, const std::vector<Eigen::Matrix3d>& A, Point_matrix& out) const
  {
    const std::size_t top = levels_.size() - 1;
    if(std::size_t(Y.rows()) != levels_[top].vertices.size() || A.size() != levels_[top].vertices.size())
      throw Invalid_input("mesh pyramid: one coarse position and one map per coarsest vertex are needed");
    Point_matrix Yc = Y, Yf;
    std::vector<Eigen::Matrix3d> Ac = A, Af;
    for(std::size_t k = top; k-- > 0;)
    {
      const bool finest = k == 0;
      const std::vector<Detail>& D = details_[k];
      const std::vector<Triangle>& Fc = levels_[k + 1].faces;
      const std::size_t m = D.size();
      Point_matrix& Y_out = finest ? out : Yf;
      Y_out.resize(Eigen::Index(m), 3);
      if(!finest) Af.resize(m);
      internal::for_each_index(m, [&](std::size_t i) {
        const Detail& d = D[i];
        if(d.face < 0) // kept: the coarser vertex itself
        {
          const std::size_t j = std::size_t(-d.face - 1);
          Y_out.row(Eigen::Index(i)) = Yc.row(Eigen::Index(j));
          if(!finest) Af[i] = Ac[j];
          return;
        }
        const Triangle& t = Fc[std::size_t(d.face)];
        const double b0 = double(d.b[0]), b1 = double(d.b[1]), b2 = 1.0 - b0 - b1;
        const std::size_t v0 = std::size_t(t[0]), v1 = std::size_t(t[1]), v2 = std::size_t(t[2]);
        const Eigen::Matrix3d M = b0 * Ac[v0] + b1 * Ac[v1] + b2 * Ac[v2];
        const Eigen::Vector3d offset(double(d.offset[0]), double(d.offset[1]), double(d.offset[2]));
        const Eigen::Vector3d base = b0 * Yc.row(Eigen::Index(v0)).transpose() + b1 * Yc.row(Eigen::Index(v1)).transpose() +
                                     b2 * Yc.row(Eigen::Index(v2)).transpose();
        Y_out.row(Eigen::Index(i)) = (base + M * offset).transpose();
        if(!finest) Af[i] = M;
      });
      if(finest) break;
      Yc.swap(Yf);
      Ac.swap(Af);
    }
  }

private:
  using Kernel = CGAL::Epick;
  using Point = Kernel::Point_3;

  // A vertex of level k: the coarser vertex it is (face < 0: vertex
  // -face - 1), or its base point on the coarser surface (barycentric
  // coordinates b0, b1 and 1 - b0 - b1 on face `face`) and the offset from
  // it; single precision (24 bytes: the collapse streams these).
  struct Detail
  {
    int face = -1;
    float b[2] = {0.0f, 0.0f};
    float offset[3] = {0.0f, 0.0f, 0.0f};
  };

  // Encodes level k - 1 against level k: the closest point of each removed
  // vertex on level k's original surface.
  template <class = void>
  void encode(const Point_matrix& X0, std::size_t k)
  {
    using Iterator = std::vector<Kernel::Triangle_3>::const_iterator;
    using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
    const Level& fine = levels_[k - 1];
    const Level& coarse = levels_[k];
    auto point = [&](int v) {
      return Point(X0(v, 0), X0(v, 1), X0(v, 2));
    };
    std::vector<Kernel::Triangle_3> triangles;
    triangles.reserve(coarse.faces.size());
    for(const Triangle& t : coarse.faces)
      triangles.emplace_back(point(coarse.vertices[std::size_t(t[0])]), point(coarse.vertices[std::size_t(t[1])]),
                             point(coarse.vertices[std::size_t(t[2])]));
    Tree tree(triangles.begin(), triangles.end());
    tree.accelerate_distance_queries();
    std::vector<int> coarse_of(X0.rows(), -1);
    for(std::size_t i = 0; i < coarse.vertices.size(); ++i) coarse_of[std::size_t(coarse.vertices[i])] = int(i);
    std::vector<Detail>& D = details_[k - 1];
    D.assign(fine.vertices.size(), Detail());
    if(triangles.empty()) throw Invalid_input("mesh pyramid: the coarse level has no face");
    tree.closest_point(point(fine.vertices.front())); // builds the search structure before the threads
    internal::for_each_index(fine.vertices.size(), [&](std::size_t i) {
      const int v = fine.vertices[i];
      Detail& d = D[i];
      if(coarse_of[std::size_t(v)] >= 0) { d.face = -coarse_of[std::size_t(v)] - 1; return; }
      const auto hit = tree.closest_point_and_primitive(point(v));
      d.face = int(hit.second - triangles.cbegin());
      const Triangle& t = coarse.faces[std::size_t(d.face)];
      const Eigen::Vector3d a = X0.row(coarse.vertices[std::size_t(t[0])]).transpose();
      const Eigen::Vector3d b = X0.row(coarse.vertices[std::size_t(t[1])]).transpose();
      const Eigen::Vector3d c = X0.row(coarse.vertices[std::size_t(t[2])]).transpose();
      const Eigen::Vector3d h(hit.first.x(), hit.first.y(), hit.first.z());
      double w[3];
      barycentric(h, a, b, c, w);
      d.b[0] = float(w[0]);
      d.b[1] = float(w[1]);
      const double w2 = 1.0 - double(d.b[0]) - double(d.b[1]); // as the collapse reads it
      const Eigen::Vector3d offset = X0.row(v).transpose() - (double(d.b[0]) * a + double(d.b[1]) * b + w2 * c);
      for(int j = 0; j < 3; ++j) d.offset[j] = float(offset(j));
    });
  }

  template <class = void>
  static void barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, double* w)
  {
    const Eigen::Vector3d e0 = b - a, e1 = c - a, e2 = p - a;
    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = e2.dot(e0), d21 = e2.dot(e1);
    const double den = d00 * d11 - d01 * d01;
    if(!(std::abs(den) > 0.0)) { w[0] = 1.0; w[1] = w[2] = 0.0; return; } // a degenerate face: its first corner
    double v = (d11 * d20 - d01 * d21) / den, u = (d00 * d21 - d01 * d20) / den;
    v = std::clamp(v, 0.0, 1.0);
    u = std::clamp(u, 0.0, 1.0 - v);
    w[0] = 1.0 - v - u;
    w[1] = v;
    w[2] = u;
  }

  std::vector<Level> levels_;
  std::vector<std::vector<Detail>> details_; // details_[k]: level k against level k + 1
};

} // namespace Poisson_mesh_editing

#endif // PME_MESH_PYRAMID_H
