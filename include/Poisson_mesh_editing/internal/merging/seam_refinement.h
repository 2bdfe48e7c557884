// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_SEAM_REFINEMENT_H
#define PME_INTERNAL_MERGING_SEAM_REFINEMENT_H

// Merging, step 2b (ours): graded refinement of one part's faces at the
// seam. After an exact cut, boundary A's edges receive the crossings of a
// denser B: the fans onto them are thin however they are flipped. Here the
// part's faces are refined, in its rest shape, towards the seam's spacing:
// an edge longer than `ratio` times the size wanted at its midpoint is split
// there (the size at a point: the seam's local edge length plus `grading`
// times the distance to that seam vertex, the least over the seam), the
// faces are flipped for their smallest angle where they are coplanar, and
// the new vertices are moved towards their neighbours' mean within their
// plane where that raises the smallest angle of their faces. Every vertex
// stays on the part's rest surface (midpoints of its edges, moves within
// flat regions), the seam and the part's own vertices stay where they are,
// and each new vertex takes its rotation from the vertices it was made
// from (a Centre).

#include <Poisson_mesh_editing/internal/merging/Merge_data.h>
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

class Seam_refiner
{
public:
  // `rest`: the rest positions of the merged vertices so far (seam vertices
  // excepted); new vertices are appended to it.
  Seam_refiner(Merge_data& mg, std::vector<Eigen::Vector3d>& rest, int side)
      : mg_(mg), rest_(rest), side_(side), S_(mg.seam.size()), first_(rest.size())
  {
    for(std::size_t f = 0; f < mg_.faces.size(); ++f)
      if(mg_.face_part[f] == side_) index(int(f));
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
    flip_for_shape();
    for(std::size_t f = 0; f < mg_.faces.size(); ++f)
      if(mg_.face_part[f] == side_)
        for(int c = 0; c < 3; ++c) mg_.corners[f].row(c) = P(mg_.faces[f][c]).transpose();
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
    for(int c = 0; c < 3; ++c) face_of_[edge_key(t[c], t[(c + 1) % 3])] = f;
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
  static bool coplanar(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2)
  {
    const double l = n1.norm() * n2.norm();
    return l > 0.0 && n1.dot(n2) >= std::cos(1.0 * M_PI / 180.0) * l;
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
      if(l > ratio * size_at(0.5 * (P(a) + P(b)), grading)) longer.emplace_back(-l, a, b);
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
      mg_.centres.push_back({m, side_, {a, b}});
      assign(f1, a, m, c);
      add(m, b, c);
      assign(f2, b, m, d);
      add(m, a, d);
      ++splits;
    }
    return splits;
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
      if(!coplanar(n1, n2)) continue;
      const Eigen::Vector3d m1 = (pd - pa).cross(pc - pa), m2 = (pb - pd).cross(pc - pd);
      if(!(m1.dot(n1) > 0.0 && m2.dot(n1) > 0.0)) continue; // the quad is convex
      const double before = std::min(smallest_angle(pa, pb, pc), smallest_angle(pb, pa, pd));
      const double after = std::min(smallest_angle(pa, pd, pc), smallest_angle(pd, pb, pc));
      if(!(after > before + 1e-9)) continue;
      assign(f1, a, d, c);
      assign(f2, d, b, c);
      for(const auto& [u, v] : {std::make_pair(a, d), std::make_pair(d, b), std::make_pair(b, c), std::make_pair(c, a)})
        queue.push_back(edge_key(std::min(u, v), std::max(u, v)));
    }
  }

  // New vertices moved towards their neighbours' mean, within their plane,
  // where that raises the smallest angle of their faces.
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
      for(int f : fs)
      {
        flat = flat && coplanar(n0, normal(f));
        n += normal(f);
        for(int c = 0; c < 3; ++c)
          if(mg_.faces[std::size_t(f)][c] != v) mean += P(mg_.faces[std::size_t(f)][c]) / double(2 * fs.size());
      }
      if(!flat || !(n.norm() > 0.0)) continue;
      n.normalize();
      const Eigen::Vector3d p = P(v);
      const Eigen::Vector3d step = (mean - p) - (mean - p).dot(n) * n;
      auto worst = [&](const Eigen::Vector3d& q, bool& folds) {
        double w = M_PI;
        for(int f : fs)
        {
          const Triangle& t = mg_.faces[std::size_t(f)];
          Eigen::Vector3d c[3];
          for(int k = 0; k < 3; ++k) c[k] = t[k] == v ? q : P(t[k]);
          if(!((c[1] - c[0]).cross(c[2] - c[0]).dot(n) > 0.0)) folds = true;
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
        if(worst(q, f) > now + 1e-9 && !f) { rest_[std::size_t(v)] = q; break; }
      }
    }
  }

  Merge_data& mg_;
  std::vector<Eigen::Vector3d>& rest_;
  int side_;
  std::size_t S_, first_;
  std::unordered_map<std::uint64_t, int> face_of_; // directed edge of this part's faces -> face
  std::vector<std::pair<int, double>> seam_;       // seam vertex, local edge length
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_SEAM_REFINEMENT_H
