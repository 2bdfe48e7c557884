// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_PYRAMID_HALF_EDGE_COLLAPSER_H
#define PME_INTERNAL_PYRAMID_HALF_EDGE_COLLAPSER_H

// Mesh simplification by half-edge collapses on index arrays, for the mesh
// pyramid (Mesh_pyramid.h): a removed vertex merges into a neighbour that
// stays where it is, so a coarser level's vertices are vertices of the
// finer one. Passes of independent collapses, shortest edges first (no
// vertex is removed next to another removal or its target in one pass, which
// spreads them evenly and makes a pass linear in the vertex count, where
// CGAL's edge_collapse keeps one global queue). Every order is geometric
// (lengths, then positions), never the vertices' numbering, so that a
// renumbered mesh gets the same pyramid.
// Vertex rules keep chosen vertices, groups (a condition's vertices) and
// outlines (the mesh's borders, the outlines of groups: a curve condition
// is all outline) where they are not straight.
// A collapse is refused when it would break the surface (the link
// condition; a vertex left with too few neighbours), turn a face by 60
// degrees or more, or beyond 75 degrees from the original surface its
// corners stand for (the summed area normals of the vertices merged into
// them), or make a sliver.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

class Half_edge_collapser
{
public:
  // group / pinned: see Mesh_pyramid (empty: every vertex free).
  Half_edge_collapser(const Point_matrix& X, const std::vector<Triangle>& F, const std::vector<int>& group,
                      const std::vector<char>& pinned)
    : P_(std::size_t(X.rows())), F_(F), group_(group), pinned_(pinned), face_alive_(F.size(), 1), alive_(std::size_t(X.rows()), 1),
      star_(std::size_t(X.rows())), border_(std::size_t(X.rows()), 0), stamp_(std::size_t(X.rows()), 0)
  {
    const std::size_t n = std::size_t(X.rows());
    for(std::size_t v = 0; v < n; ++v) P_[v] = X.row(Eigen::Index(v)).transpose();
    cluster_.assign(n, Eigen::Vector3d::Zero());
    for(std::size_t f = 0; f < F.size(); ++f)
    {
      const Eigen::Vector3d a = normal(F[f]);
      for(int v : F[f])
      {
        star_[std::size_t(v)].push_back(int(f));
        cluster_[std::size_t(v)] += a;
      }
    }
    std::vector<int> ring;
    for(std::size_t v = 0; v < n; ++v)
    {
      if(star_[v].empty()) { alive_[v] = 0; continue; } // on no face: on no level
      ++live_;
      neighbours(int(v), ring);
      for(int w : ring)
      {
        const int k = edge_faces(int(v), w);
        if(k == 1) border_[v] = 1;
        if(k > 2)
          throw Invalid_input("mesh pyramid: the edge between vertices " + std::to_string(v) + " and " +
                              std::to_string(w) + " has " + std::to_string(k) + " faces (not a manifold)");
      }
    }
  }

  std::size_t live() const { return live_; }

  // Collapses until at most `target` vertices are left or nothing can go.
  void collapse_to(std::size_t target)
  {
    std::vector<std::pair<double, int>> order;
    std::vector<int> ring, targets;
    while(live_ > target)
    {
      ++pass_;
      order.clear();
      for(std::size_t v = 0; v < alive_.size(); ++v)
      {
        if(!alive_[v] || !removable(int(v))) continue;
        double best = -1.0;
        for(int f : star_[v])
          for(int w : F_[std::size_t(f)])
            if(w != int(v) && allowed(int(v), w))
            {
              const double l = distance2(int(v), w);
              if(best < 0.0 || l < best) best = l;
            }
        // quarter-octave buckets of length, by position within one: nearly
        // the shortest first, swept across the mesh, whatever the numbering
        if(best >= 0.0) order.emplace_back(best > 0.0 ? std::floor(2.0 * std::log2(best)) : -1e9, int(v));
      }
      std::sort(order.begin(), order.end(), [&](const std::pair<double, int>& a, const std::pair<double, int>& b) {
        if(a.first != b.first) return a.first < b.first;
        return before(a.second, b.second);
      });
      std::size_t done = 0;
      for(const auto& item : order)
      {
        if(live_ <= target) break;
        const int u = item.second;
        if(!alive_[std::size_t(u)] || stamp_[std::size_t(u)] == pass_) continue;
        neighbours(u, ring);
        targets.clear();
        for(int w : ring)
          if(allowed(u, w)) targets.push_back(w);
        std::sort(targets.begin(), targets.end(), [&](int a, int b) {
          const double la = distance2(u, a), lb = distance2(u, b);
          return la != lb ? la < lb : before(a, b);
        });
        for(int w : targets)
          if(valid(u, w, ring))
          {
            stamp_[std::size_t(u)] = pass_;
            for(int r : ring) stamp_[std::size_t(r)] = pass_;
            collapse(u, w);
            ++done;
            break;
          }
      }
      if(done == 0) break;
    }
  }

  // The live vertices (their indices) and the live faces, renumbered.
  void snapshot(std::vector<int>& vertices, std::vector<Triangle>& faces) const
  {
    std::vector<int> number(alive_.size(), -1);
    vertices.clear();
    for(std::size_t v = 0; v < alive_.size(); ++v)
      if(alive_[v]) { number[v] = int(vertices.size()); vertices.push_back(int(v)); }
    faces.clear();
    for(std::size_t f = 0; f < F_.size(); ++f)
      if(face_alive_[f])
        faces.push_back({number[std::size_t(F_[f][0])], number[std::size_t(F_[f][1])], number[std::size_t(F_[f][2])]});
  }

private:
  bool removable(int u) const { return pinned_.empty() || !pinned_[std::size_t(u)]; }

  // A strict order of the vertices by position (x, then y, then z; the
  // index only for coincident ones).
  bool before(int a, int b) const
  {
    const Eigen::Vector3d& p = P_[std::size_t(a)];
    const Eigen::Vector3d& q = P_[std::size_t(b)];
    if(p.x() != q.x()) return p.x() < q.x();
    if(p.y() != q.y()) return p.y() < q.y();
    if(p.z() != q.z()) return p.z() < q.z();
    return a < b;
  }

  int group(int v) const { return group_.empty() ? -1 : group_[std::size_t(v)]; }

  // The vertex rules: u may merge into w. A vertex of a group merges only
  // into its own group. A vertex on an outline (the mesh's border; for a
  // group's vertex, also next to another group or a free vertex) moves
  // along that outline only, and only where it is straight (within 10
  // degrees): corners, curve ends and curved outlines stay.
  bool allowed(int u, int w) const
  {
    if(!removable(u)) return false;
    const int g = group(u);
    if(g >= 0 && group(w) != g) return false;
    if(!on_outline(u)) return true;
    if(!outline_edge(u, w)) return false;
    int ends[2] = {-1, -1}, count = 0;
    for(int f : star_[std::size_t(u)])
      for(int x : F_[std::size_t(f)])
        if(x != u && x != ends[0] && x != ends[1] && outline_edge(u, x))
        {
          if(count < 2) ends[count] = x;
          ++count;
        }
    if(count != 2) return false;
    const Eigen::Vector3d a = P_[std::size_t(u)] - P_[std::size_t(ends[0])], b = P_[std::size_t(ends[1])] - P_[std::size_t(u)];
    return a.dot(b) >= 0.985 * a.norm() * b.norm();
  }

  bool on_outline(int u) const
  {
    if(border_[std::size_t(u)]) return true;
    const int g = group(u);
    if(g < 0) return false;
    for(int f : star_[std::size_t(u)])
      for(int x : F_[std::size_t(f)])
        if(group(x) != g) return true;
    return false;
  }

  // Whether the edge u-x runs along an outline through u.
  bool outline_edge(int u, int x) const
  {
    const int g = group(u);
    if(group(x) != g) return false;
    int faces = 0;
    bool mixed = false;
    for(int f : star_[std::size_t(u)])
    {
      const Triangle& t = F_[std::size_t(f)];
      if(t[0] != x && t[1] != x && t[2] != x) continue;
      ++faces;
      if(g >= 0)
        for(int y : t) mixed = mixed || group(y) != g;
    }
    return faces == 1 || mixed;
  }

  void neighbours(int v, std::vector<int>& out) const
  {
    out.clear();
    for(int f : star_[std::size_t(v)])
      for(int x : F_[std::size_t(f)])
        if(x != v) out.push_back(x);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  int edge_faces(int u, int w) const
  {
    int k = 0;
    for(int f : star_[std::size_t(u)])
    {
      const Triangle& t = F_[std::size_t(f)];
      k += (t[0] == w || t[1] == w || t[2] == w) ? 1 : 0;
    }
    return k;
  }

  double distance2(int a, int b) const { return (P_[std::size_t(a)] - P_[std::size_t(b)]).squaredNorm(); }

  Eigen::Vector3d normal(const Triangle& t) const
  {
    const Eigen::Vector3d& a = P_[std::size_t(t[0])];
    return (P_[std::size_t(t[1])] - a).cross(P_[std::size_t(t[2])] - a);
  }

  // Whether collapsing u into w keeps a manifold of well-shaped faces
  // (ring: u's neighbours).
  bool valid(int u, int w, const std::vector<int>& ring)
  {
    neighbours(w, ring_w_);
    std::size_t common = 0;
    for(int x : ring)
      if(std::binary_search(ring_w_.begin(), ring_w_.end(), x))
      {
        ++common;
        // the opposite vertex of a removed face loses a neighbour
        const std::size_t need = border_[std::size_t(x)] ? 3 : 4;
        neighbours(x, ring_x_);
        if(ring_x_.size() < need) return false;
      }
    if(common != std::size_t(edge_faces(u, w))) return false; // the link condition
    for(int f : star_[std::size_t(u)])
    {
      Triangle t = F_[std::size_t(f)];
      if(t[0] == w || t[1] == w || t[2] == w) continue; // removed
      const Eigen::Vector3d before = normal(t);
      for(int& x : t)
        if(x == u) x = w;
      // turned by less than 60 degrees, and within 75 degrees of the
      // original surface its corners stand for (so turns do not add up
      // over collapses)
      const Eigen::Vector3d after = normal(t);
      if(!(after.dot(before) >= 0.5 * after.norm() * before.norm())) return false;
      const Eigen::Vector3d c = cluster_[std::size_t(t[0])] + cluster_[std::size_t(t[1])] + cluster_[std::size_t(t[2])];
      if(!(after.dot(c) >= 0.25 * after.norm() * c.norm())) return false;
      const double sum = distance2(t[0], t[1]) + distance2(t[1], t[2]) + distance2(t[2], t[0]);
      if(!(after.norm() * 3.4641016151377544 >= 0.15 * sum)) return false; // 4 sqrt(3) area / sum of squares
    }
    return true;
  }

  void collapse(int u, int w)
  {
    for(int f : star_[std::size_t(u)])
    {
      Triangle& t = F_[std::size_t(f)];
      if(t[0] == w || t[1] == w || t[2] == w)
      {
        face_alive_[std::size_t(f)] = 0;
        for(int x : t)
          if(x != u)
          {
            std::vector<int>& s = star_[std::size_t(x)];
            s.erase(std::find(s.begin(), s.end(), f));
          }
        continue;
      }
      for(int& x : t)
        if(x == u) x = w;
      star_[std::size_t(w)].push_back(f);
    }
    cluster_[std::size_t(w)] += cluster_[std::size_t(u)];
    star_[std::size_t(u)].clear();
    star_[std::size_t(u)].shrink_to_fit();
    alive_[std::size_t(u)] = 0;
    --live_;
  }

  std::vector<Eigen::Vector3d> P_;       // positions, contiguous
  // per vertex, the sum of the original area normals of the vertices merged
  // into it (and its own): the normal of the original surface it stands for
  std::vector<Eigen::Vector3d> cluster_;
  std::vector<Triangle> F_;
  const std::vector<int>& group_;
  const std::vector<char>& pinned_;
  std::vector<char> face_alive_, alive_;
  std::vector<std::vector<int>> star_;
  std::vector<char> border_;
  std::vector<unsigned> stamp_;
  unsigned pass_ = 0;
  std::size_t live_ = 0;
  std::vector<int> ring_w_, ring_x_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_PYRAMID_HALF_EDGE_COLLAPSER_H
