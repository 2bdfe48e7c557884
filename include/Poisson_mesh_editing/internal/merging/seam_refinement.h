// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_SEAM_REFINEMENT_H
#define PME_INTERNAL_MERGING_SEAM_REFINEMENT_H

// Merging, step 2b (ours): graded refinement of each part's faces at the
// seam. After an exact cut the seam has A's landings and the crossings of
// B's edges: denser than the coarser part, whose fans onto it are thin
// however they are flipped (A's side when B is denser, B's side when A is).
// Here a part's faces within some rings of the seam are refined, in its
// rest shape, towards the seam's spacing: an edge longer than `ratio` times
// the size wanted at its midpoint is split there (the size at a point: the
// seam's local edge length plus `grading` times the distance to that seam
// vertex, the least over the seam); faces are flipped for their smallest
// angle where they are coplanar (or, on a curved part, where the new
// diagonal is within 1% of its length from the old one, 2% for a face under
// 15 degrees); new vertices are moved towards their neighbours' mean within
// their plane where their faces are flat, else along the edge they were
// made on, where that raises the smallest angle of their faces; and a new
// vertex with one edge much shorter than its others (two midpoints made
// close together, or a midpoint next to a seam vertex) is merged into that
// edge's other end where its faces are flat, or within 5 degrees of flat
// with the surface moving by at most 2% of the vertex's longest edge. Every
// vertex stays on the part's rest surface (a flip or a merge on a curved
// part moves the surface by no more than those bounds), the seam and the
// part's own vertices stay where they are, and each new vertex takes its
// rotation from the vertices it was made from (a Centre).

#include <Poisson_mesh_editing/internal/merging/merge_steps.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/topology.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// A template with one defaulted, unused parameter (`Seam_refiner<>`): compiled
// where the merge is instantiated, not in every translation unit that includes it.
template <class = void>
class Seam_refiner
{
public:
  // New vertices are appended to the stitching's rest positions. The faces of the part with
  // a corner within `rings` vertex rings of the seam are refined (the
  // edges to the others stay, as if they were borders).
  Seam_refiner(Stitching& mg, int side, int rings = 8)
      : mg_(mg), rest_(mg.rest), side_(side), S_(mg.S()), first_(mg.rest.size())
  {
    const std::vector<int> depth = ring_depths(rest_.size(), mg_.faces, S_, rings);
    for(std::size_t f = 0; f < mg_.faces.size(); ++f)
    {
      const Triangle& t = mg_.faces[f];
      if(mg_.face_part[f] == side_ && (depth[std::size_t(t[0])] >= 0 || depth[std::size_t(t[1])] >= 0 ||
                                       depth[std::size_t(t[2])] >= 0))
        index(int(f));
    }
  }

  // Refines; returns the vertices added.
  std::size_t run(double ratio = 1.3, double grading = 0.4, int rounds = 8)
  {
    seam_sizes();
    if(seam_.empty()) return 0;
    for(int r = 0; r < rounds; ++r)
    {
      if(split_long_edges(ratio, grading) == 0) break;
      for(int k = 0; k < 3; ++k)
      {
        flip_for_shape();
        relax();
      }
    }
    for(int k = 0; k < 2 && collapse_short_edges() > 0; ++k)
    {
      flip_for_shape();
      relax();
    }
    flip_for_shape();
    for(const auto& e : face_of_) // the refined faces' corners anew
      for(int c = 0; c < 3; ++c) mg_.corners[std::size_t(e.second)].row(c) = P(mg_.faces[std::size_t(e.second)][c]).transpose();
    compact();
    return rest_.size() - first_;
  }

private:
  Eigen::Vector3d P(int v) const
  {
    return std::size_t(v) < S_ ? mg_.seam[std::size_t(v)].rest[side_] : rest_[std::size_t(v)];
  }
  bool is_new(int v) const { return std::size_t(v) >= first_; }
  int face_at(int a, int b) const
  {
    const auto it = face_of_.find(edge_key(a, b));
    return it == face_of_.end() ? -1 : it->second;
  }
  int third(int f, int a, int b) const
  {
    const Triangle& t = mg_.faces[std::size_t(f)];
    for(int j = 0; j < 3; ++j)
      if(t[j] == a && t[(j + 1) % 3] == b) return t[(j + 2) % 3];
    return -1;
  }
  void index(int f)
  {
    const Triangle& t = mg_.faces[std::size_t(f)];
    for(int c = 0; c < 3; ++c)
    {
      face_of_[edge_key(t[c], t[(c + 1) % 3])] = f;
      if(is_new(t[c])) first_face_[t[c]] = f;
    }
  }
  void unindex(int f)
  {
    const Triangle& t = mg_.faces[std::size_t(f)];
    for(int c = 0; c < 3; ++c)
    {
      const auto it = face_of_.find(edge_key(t[c], t[(c + 1) % 3]));
      if(it != face_of_.end() && it->second == f) face_of_.erase(it);
    }
  }
  void assign(int f, int a, int b, int c)
  {
    unindex(f);
    mg_.faces[std::size_t(f)] = Triangle{{a, b, c}};
    index(f);
  }
  void add(int a, int b, int c)
  {
    mg_.faces.push_back(Triangle{{a, b, c}});
    mg_.face_part.push_back(side_);
    mg_.corners.push_back(Eigen::Matrix3d::Zero());
    index(int(mg_.faces.size() - 1));
  }
  Eigen::Vector3d normal(int f) const
  {
    const Triangle& t = mg_.faces[std::size_t(f)];
    return (P(t[1]) - P(t[0])).cross(P(t[2]) - P(t[0]));
  }
  static bool coplanar(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2, double degrees = 1.0)
  {
    const double l = n1.norm() * n2.norm();
    return l > 0.0 && n1.dot(n2) >= std::cos(degrees * M_PI / 180.0) * l;
  }

  // The seam vertices of this part's border and their local edge lengths.
  void seam_sizes()
  {
    std::unordered_map<int, std::pair<double, int>> sum;
    for(const auto& e : face_of_)
    {
      const int a = int(e.first >> 32), b = int(std::uint32_t(e.first));
      if(std::size_t(a) >= S_ || std::size_t(b) >= S_ || face_at(b, a) >= 0) continue;
      const double l = (P(a) - P(b)).norm();
      for(int v : {a, b}) { sum[v].first += l; sum[v].second += 1; }
    }
    for(const auto& s : sum) seam_.emplace_back(s.first, s.second.first / s.second.second);
    std::sort(seam_.begin(), seam_.end());
  }
  double size_at(const Eigen::Vector3d& p, double grading) const
  {
    double h = HUGE_VAL;
    for(const auto& s : seam_) h = std::min(h, s.second + grading * (p - P(s.first)).norm());
    return h;
  }

  std::size_t split_long_edges(double ratio, double grading)
  {
    std::vector<std::tuple<double, int, int>> longer;
    for(const auto& e : face_of_)
    {
      const int a = int(e.first >> 32), b = int(std::uint32_t(e.first));
      if(a > b || face_at(b, a) < 0) continue; // interior edges of the part, once
      const double l = (P(a) - P(b)).norm();
      if(l > ratio * size_at(0.5 * (P(a) + P(b)), grading)) longer.emplace_back(-tie_rounded(l), a, b);
    }
    std::sort(longer.begin(), longer.end());
    std::size_t splits = 0;
    for(const auto& e : longer)
    {
      const int a = std::get<1>(e), b = std::get<2>(e);
      const int f1 = face_at(a, b), f2 = face_at(b, a);
      if(f1 < 0 || f2 < 0) continue; // split already from a neighbour's edge
      const int c = third(f1, a, b), d = third(f2, b, a);
      const int m = int(rest_.size());
      rest_.push_back(0.5 * (P(a) + P(b)));
      made_on_.push_back({P(a), P(b)});
      mg_.centres.push_back({m, side_, {a, b}});
      assign(f1, a, m, c);
      add(m, b, c);
      assign(f2, b, m, d);
      add(m, a, d);
      ++splits;
    }
    return splits;
  }

  // The faces around v in order, starting with the face on edge v -> w
  // (empty if v is on the region's border or w is not a neighbour).
  std::vector<int> fan(int v, int w) const
  {
    std::vector<int> fs;
    int f = face_at(v, w);
    while(f >= 0)
    {
      fs.push_back(f);
      const Triangle& t = mg_.faces[std::size_t(f)];
      int y = -1;
      for(int j = 0; j < 3; ++j)
        if(t[j] == v) y = t[(j + 2) % 3];
      f = face_at(v, y);
      if(f == fs.front()) return fs;
      if(fs.size() > 64) break;
    }
    return {};
  }

  // A new vertex with an edge much shorter than its others (two midpoints
  // made close together, or a midpoint next to a seam vertex, which no flip
  // separates) is merged into the vertex at that edge's other end, when its
  // faces are flat (so the part's surface stays) or, on a curved part,
  // within 5 degrees of flat and the vertex is within 2% of its longest
  // edge from every new face's plane; no face folds, and the smallest angle
  // of its faces rises. Returns the merges.
  std::size_t collapse_short_edges()
  {
    dead_.resize(rest_.size() - first_, 0); // (no vertex is added after the splits)
    std::size_t merged = 0;
    for(int v = int(first_); v < int(rest_.size()); ++v)
    {
      if(dead_[std::size_t(v) - first_]) continue;
      // its neighbours, nearest first
      std::vector<std::pair<double, int>> nb;
      for(const auto& e : out_edges(v)) nb.emplace_back(tie_rounded((P(e) - P(v)).norm()), e);
      if(nb.size() < 3) continue;
      std::sort(nb.begin(), nb.end());
      const int w = nb.front().second;
      if(!(nb.front().first < 0.4 * nb.back().first)) continue;
      const std::vector<int> fs = fan(v, w);
      if(fs.size() < 3) continue;
      const Eigen::Vector3d n0 = normal(fs[0]);
      bool flat = true, nearly_flat = true;
      double before = M_PI;
      for(int f : fs)
      {
        flat = flat && coplanar(n0, normal(f));
        nearly_flat = nearly_flat && coplanar(n0, normal(f), 5.0);
        const Triangle& t = mg_.faces[std::size_t(f)];
        before = std::min(before, smallest_angle(P(t[0]), P(t[1]), P(t[2])));
      }
      if(!flat && !nearly_flat) continue;
      // the link condition: v and w share only the two faces' third corners
      const int c = third(fs.front(), v, w), d = third(face_at(w, v), w, v);
      std::vector<int> nv = out_edges(v), nw = out_edges(w);
      std::sort(nv.begin(), nv.end());
      std::sort(nw.begin(), nw.end());
      std::vector<int> common;
      std::set_intersection(nv.begin(), nv.end(), nw.begin(), nw.end(), std::back_inserter(common));
      if(common.size() != 2 || c < 0 || d < 0 || std::count(common.begin(), common.end(), c) != 1 ||
         std::count(common.begin(), common.end(), d) != 1)
        continue;
      const int f_vw = fs.front(), f_wv = face_at(w, v);
      double after = M_PI, moved = 0.0;
      bool folds = false;
      for(int f : fs)
      {
        if(f == f_vw || f == f_wv) continue;
        const Triangle& t = mg_.faces[std::size_t(f)];
        Eigen::Vector3d q[3];
        for(int j = 0; j < 3; ++j) q[j] = t[j] == v ? P(w) : P(t[j]);
        const Eigen::Vector3d m = (q[1] - q[0]).cross(q[2] - q[0]);
        if(!(m.dot(normal(f)) > 0.0)) folds = true;
        after = std::min(after, smallest_angle(q[0], q[1], q[2]));
        // on a curved part: the surface moves by v's distance from the new faces
        if(!flat && m.norm() > 0.0) moved = std::max(moved, std::abs((P(v) - q[0]).dot(m.normalized())));
      }
      if(folds || !(after > before + 1e-9) || moved > 0.02 * (P(nb.back().second) - P(v)).norm()) continue;
      unindex(f_vw);
      unindex(f_wv);
      dead_faces_.push_back(f_vw);
      dead_faces_.push_back(f_wv);
      for(int f : fs)
      {
        if(f == f_vw || f == f_wv) continue;
        Triangle t = mg_.faces[std::size_t(f)];
        for(int j = 0; j < 3; ++j)
          if(t[j] == v) t[j] = w;
        assign(f, t[0], t[1], t[2]);
      }
      dead_[std::size_t(v) - first_] = 1;
      into_[v] = w;
      ++merged;
    }
    return merged;
  }

  // The vertices at the other end of v's edges.
  std::vector<int> out_edges(int v) const
  {
    std::vector<int> out;
    const std::vector<int> fs = fan_any(v);
    for(int f : fs)
    {
      const Triangle& t = mg_.faces[std::size_t(f)];
      for(int j = 0; j < 3; ++j)
        if(t[j] == v) out.push_back(t[(j + 1) % 3]);
    }
    return out;
  }
  // The faces around v from any of its edges (v a new vertex: interior to the region).
  std::vector<int> fan_any(int v) const
  {
    const auto it = first_face_.find(v);
    if(it == first_face_.end()) return {};
    const Triangle& t = mg_.faces[std::size_t(it->second)];
    for(int j = 0; j < 3; ++j)
      if(t[j] == v) return fan(v, t[(j + 1) % 3]);
    return {};
  }

  // Merged vertices and the faces they removed taken out of the numbering.
  void compact()
  {
    if(dead_faces_.empty()) return;
    dead_.resize(rest_.size() - first_, 0);
    std::vector<int> id(rest_.size(), -1);
    int next = int(first_);
    for(std::size_t v = 0; v < first_; ++v) id[v] = int(v);
    std::vector<Eigen::Vector3d> kept(rest_.begin(), rest_.begin() + std::ptrdiff_t(first_));
    for(std::size_t v = first_; v < rest_.size(); ++v)
      if(!dead_[v - first_]) { id[v] = next++; kept.push_back(rest_[v]); }
    auto final_of = [&](int v) {
      for(auto it = into_.find(v); it != into_.end(); it = into_.find(v)) v = it->second;
      return id[std::size_t(v)];
    };
    std::vector<char> gone(mg_.faces.size(), 0);
    for(int f : dead_faces_) gone[std::size_t(f)] = 1;
    for(Triangle& t : mg_.faces)
      for(int& v : t) v = final_of(v);
    remove_faces(mg_, gone);
    std::vector<Centre> centres;
    for(Centre c : mg_.centres)
    {
      if(std::size_t(c.vertex) >= first_ && dead_[std::size_t(c.vertex) - first_]) continue;
      c.vertex = final_of(c.vertex);
      for(int& k : c.corners) k = final_of(k);
      centres.push_back(c);
    }
    mg_.centres = std::move(centres);
    rest_ = std::move(kept);
  }

  // Max-min angle flips of coplanar face pairs touching a new or seam vertex.
  void flip_for_shape()
  {
    std::vector<std::uint64_t> queue;
    for(const auto& e : face_of_)
    {
      const int a = int(e.first >> 32), b = int(std::uint32_t(e.first));
      if(a < b && face_at(b, a) >= 0) queue.push_back(e.first);
    }
    std::sort(queue.begin(), queue.end(), std::greater<std::uint64_t>());
    std::size_t budget = 20 * queue.size() + 100;
    while(!queue.empty() && budget-- > 0)
    {
      const std::uint64_t k = queue.back();
      queue.pop_back();
      const int a = int(k >> 32), b = int(std::uint32_t(k));
      const int f1 = face_at(a, b), f2 = face_at(b, a);
      if(f1 < 0 || f2 < 0) continue;
      const int c = third(f1, a, b), d = third(f2, b, a);
      if(c == d || face_at(c, d) >= 0 || face_at(d, c) >= 0) continue;
      auto touched = [&](int v) { return is_new(v) || std::size_t(v) < S_; };
      if(!(touched(a) || touched(b) || touched(c) || touched(d))) continue;
      if(std::size_t(c) < S_ && std::size_t(d) < S_) continue; // no face of three seam corners
      const Eigen::Vector3d pa = P(a), pb = P(b), pc = P(c), pd = P(d);
      const Eigen::Vector3d n1 = normal(f1), n2 = normal(f2);
      // coplanar, or (a curved part) the new diagonal within 1% of its
      // length from the old one (2% for a face under 15 degrees) and the
      // faces within 10 degrees
      const double before = std::min(smallest_angle(pa, pb, pc), smallest_angle(pb, pa, pd));
      const double bound = before < 15.0 * M_PI / 180.0 ? 0.02 : 0.01;
      if(!coplanar(n1, n2) &&
         !(coplanar(n1, n2, 10.0) && segment_distance(pa, pb, pc, pd) <= bound * (pc - pd).norm()))
        continue;
      const Eigen::Vector3d m1 = (pd - pa).cross(pc - pa), m2 = (pb - pd).cross(pc - pd);
      if(!(m1.dot(n1) > 0.0 && m2.dot(n1) > 0.0)) continue; // the quad is convex
      const double after = std::min(smallest_angle(pa, pd, pc), smallest_angle(pd, pb, pc));
      if(!(after > before + 1e-9)) continue;
      assign(f1, a, d, c);
      assign(f2, d, b, c);
      for(const auto& [u, v] : {std::make_pair(a, d), std::make_pair(d, b), std::make_pair(b, c), std::make_pair(c, a)})
        queue.push_back(edge_key(std::min(u, v), std::max(u, v)));
    }
  }

  // New vertices moved towards their neighbours' mean where that raises the
  // smallest angle of their faces: within their plane where their faces
  // are flat, else along the edge they were made on (a crease of the part:
  // a tube's facets), so that they stay on the part's surface.
  void relax()
  {
    std::vector<std::vector<int>> around(rest_.size() - first_);
    for(const auto& e : face_of_)
    {
      const int a = int(e.first >> 32);
      if(is_new(a)) around[std::size_t(a) - first_].push_back(e.second);
    }
    for(std::size_t i = 0; i < around.size(); ++i)
    {
      const int v = int(first_ + i);
      std::vector<int>& fs = around[i];
      std::sort(fs.begin(), fs.end()); // sums in one order
      if(fs.size() < 3) continue;
      const Eigen::Vector3d n0 = normal(fs[0]);
      Eigen::Vector3d n = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
      bool flat = true;
      std::vector<Eigen::Vector3d> before;
      for(int f : fs)
      {
        flat = flat && coplanar(n0, normal(f));
        n += normal(f);
        before.push_back(normal(f));
        for(int c = 0; c < 3; ++c)
          if(mg_.faces[std::size_t(f)][c] != v) mean += P(mg_.faces[std::size_t(f)][c]) / double(2 * fs.size());
      }
      if(!(n.norm() > 0.0)) continue;
      n.normalize();
      const Eigen::Vector3d p = P(v);
      const Eigen::Vector3d& ea = made_on_[i].first;
      const Eigen::Vector3d& eb = made_on_[i].second;
      const Eigen::Vector3d along = (eb - ea).normalized();
      const Eigen::Vector3d step =
        flat ? Eigen::Vector3d((mean - p) - (mean - p).dot(n) * n) : Eigen::Vector3d(along * along.dot(mean - p));
      auto worst = [&](const Eigen::Vector3d& q, bool& folds) {
        double w = M_PI;
        for(std::size_t k = 0; k < fs.size(); ++k)
        {
          const Triangle& t = mg_.faces[std::size_t(fs[k])];
          Eigen::Vector3d c[3];
          for(int j = 0; j < 3; ++j) c[j] = t[j] == v ? q : P(t[j]);
          const Eigen::Vector3d m = (c[1] - c[0]).cross(c[2] - c[0]);
          if(!(m.dot(flat ? n : before[k]) > 0.0) || (!flat && !coplanar(m, before[k], 5.0))) folds = true;
          w = std::min(w, smallest_angle(c[0], c[1], c[2]));
        }
        return w;
      };
      bool folds = false;
      const double now = worst(p, folds);
      for(double s : {1.0, 0.5, 0.25})
      {
        bool f = false;
        const Eigen::Vector3d q = p + s * step;
        // on the edge: between its 20% and 80%
        const double t = (q - ea).dot(eb - ea) / (eb - ea).squaredNorm();
        if(!flat && !(t >= 0.2 && t <= 0.8)) continue;
        if(worst(q, f) > now + 1e-9 && !f) { rest_[std::size_t(v)] = q; break; }
      }
    }
  }

  Stitching& mg_;
  std::vector<Eigen::Vector3d>& rest_;
  int side_;
  std::size_t S_, first_;
  std::unordered_map<std::uint64_t, int> face_of_; // directed edge of this part's faces -> face
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> made_on_; // per new vertex: the edge it split
  std::unordered_map<int, int> first_face_;         // per new vertex: a face around it (the last indexed)
  std::vector<char> dead_;                          // per new vertex: merged into another
  std::unordered_map<int, int> into_;               // merged vertex -> the vertex it went into
  std::vector<int> dead_faces_;                     // faces the merges removed
  std::vector<std::pair<int, double>> seam_;       // seam vertex, local edge length
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_SEAM_REFINEMENT_H
