// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_SEAM_RESHAPING_H
#define PME_INTERNAL_MERGING_SEAM_RESHAPING_H

// Merging, the last step of a compute (ours): the faces at the seam
// re-triangulated for shape in the merged positions. The faces there were
// shaped for their own part's border; where the placed seam is neither
// border (two jagged borders merged at a weight between them), the solve
// presses them into slivers that no choice made in the rest shapes
// foresees. Here, with every vertex where the solve put it:
// - edges within two rings of the seam, of a face under 30 degrees, are
//   flipped for the smallest angle (flip_for_shape) where the new faces face the way of the better shaped
//   old face, make no sharper crease than the one they replace (or 30
//   degrees), and the surface moves by at most 5% of the longer diagonal
//   (8% where a face is under 10 degrees);
// - a face with a seam corner, its smallest angle under 15 degrees and its
//   shortest edge under 0.3 of its longest (a needle: no flip helps), has
//   that edge collapsed: a seam vertex stays (of two, or of two free ones,
//   the lower index), the other goes into it, where the link condition holds
//   (a manifold result), no face there is on the mesh border, the smallest
//   angle around rises, no face turns by more than 45 degrees and the gone
//   vertex is within 20% of its longest edge from the new faces.
// Flips and collapses alternate (four rounds of flips at most). The seam
// keeps its vertices in place; a vertex that went is on no face (write()
// leaves it out) and `into` names where it went.

#include <Poisson_mesh_editing/internal/merging/merge_steps.h>
#include <Poisson_mesh_editing/internal/merging/stitching.h> // flip_band, flip_for_shape, smallest_angle_key, triangle_normal
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

struct Reshape_outcome
{
  std::size_t flips = 0, collapses = 0;
};

// One pass of needle collapses (see above) at the positions x, in the
// flips' band (whose edge table it keeps up to date); a vertex touched by a
// collapse waits for the next pass (and is marked in `touched`). The faces
// that go are marked in `dead` (they stay in mg.faces, on no edge of the
// band, for the caller to remove). Returns the collapses.
template <class = void>
inline std::size_t collapse_seam_needles(Stitching& mg, Flip_band& band, const Point_matrix& x, std::vector<int>& into,
                                         std::vector<char>& touched, std::vector<char>& dead)
{
  touched.assign(mg.n(), 0);
  const std::size_t S = mg.S();
  auto P = [&x](int v) -> Eigen::Vector3d { return x.row(Eigen::Index(v)).transpose(); };
  // the needles first (most computes have none: nothing else is built);
  // every face with a seam corner is in the band
  const double needle = std::pow(std::sin(15.0 * M_PI / 180.0), 2), turn = std::cos(45.0 * M_PI / 180.0);
  std::vector<std::pair<int, int>> needles; // face, its shortest edge's first corner
  for(int f : band.faces)
  {
    const Triangle& t = mg.faces[std::size_t(f)];
    if(dead[std::size_t(f)] || !(std::size_t(t[0]) < S || std::size_t(t[1]) < S || std::size_t(t[2]) < S)) continue;
    if(!(smallest_angle_key(P(t[0]), P(t[1]), P(t[2])) < needle)) continue;
    int shortest = 0;
    double ls = 0.0, ll = 0.0;
    for(int c = 0; c < 3; ++c)
    {
      const double l = (P(t[(c + 1) % 3]) - P(t[c])).norm();
      if(c == 0 || l < ls) { ls = l; shortest = c; }
      ll = std::max(ll, l);
    }
    if(ls < 0.3 * ll) needles.emplace_back(f, shortest);
  }
  if(needles.empty()) return 0;
  // each band vertex's faces (all of them), in one array: first[v] .. first[v + 1]
  std::vector<int> first(mg.n() + 1, 0), faces_at;
  for(int f : band.faces)
    if(!dead[std::size_t(f)])
      for(int v : mg.faces[std::size_t(f)]) ++first[std::size_t(v) + 1];
  for(std::size_t v = 0; v < mg.n(); ++v) first[v + 1] += first[v];
  faces_at.resize(std::size_t(first.back()));
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for(int f : band.faces)
      if(!dead[std::size_t(f)])
        for(int v : mg.faces[std::size_t(f)]) faces_at[std::size_t(fill[std::size_t(v)]++)] = f;
  }
  struct Span
  {
    const int *b, *e;
    const int* begin() const { return b; }
    const int* end() const { return e; }
  };
  auto around = [&](int v) {
    return Span{faces_at.data() + first[std::size_t(v)], faces_at.data() + first[std::size_t(v) + 1]};
  };
  // the corners next to v over its faces, sorted: each twice, once across a border edge
  auto next_to = [&](int v) {
    std::vector<int> n;
    for(int g : around(v))
      for(int w : mg.faces[std::size_t(g)])
        if(w != v) n.push_back(w);
    std::sort(n.begin(), n.end());
    return n;
  };
  auto on_border = [](const std::vector<int>& n) {
    for(std::size_t i = 0; i < n.size();)
    {
      std::size_t j = i;
      while(j < n.size() && n[j] == n[i]) ++j;
      if(j - i == 1) return true;
      i = j;
    }
    return false;
  };
  std::size_t collapses = 0;
  for(const auto& [f, shortest] : needles)
  {
    const Triangle t = mg.faces[std::size_t(f)];
    if(dead[std::size_t(f)] || touched[std::size_t(t[0])] || touched[std::size_t(t[1])] || touched[std::size_t(t[2])]) continue;
    int u = t[shortest], v = t[(shortest + 1) % 3]; // v goes into u
    const bool su = std::size_t(u) < S, sv = std::size_t(v) < S;
    if((sv && !su) || (su == sv && v < u)) std::swap(u, v);
    std::vector<int> nu = next_to(u), nv = next_to(v);
    if(on_border(nu) || on_border(nv)) continue; // (so the edge u-v has two faces)
    // the link condition: u and v have exactly the edge's two opposite corners as common neighbours
    for(std::vector<int>* n : {&nu, &nv}) n->erase(std::unique(n->begin(), n->end()), n->end());
    std::vector<int> common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    if(common.size() != 2) continue;
    double before = M_PI, after = M_PI, distance = 0.0, longest = 0.0;
    bool keeps = true;
    for(int g : around(v))
    {
      const Triangle& old = mg.faces[std::size_t(g)];
      before = std::min(before, smallest_angle(P(old[0]), P(old[1]), P(old[2])));
      for(int w : old)
        if(w != v) longest = std::max(longest, (P(w) - P(v)).norm());
      if(std::find(old.begin(), old.end(), u) != old.end()) continue; // goes with the edge
      Triangle now = old;
      for(int& w : now)
        if(w == v) w = u;
      const Eigen::Vector3d n0 = triangle_normal(P(old[0]), P(old[1]), P(old[2]));
      const Eigen::Vector3d n1 = triangle_normal(P(now[0]), P(now[1]), P(now[2]));
      if(!(n0.norm() > 0.0 && n1.norm() > 0.0) || n1.normalized().dot(n0.normalized()) < turn) { keeps = false; break; }
      after = std::min(after, smallest_angle(P(now[0]), P(now[1]), P(now[2])));
      distance = std::max(distance, std::abs((P(v) - P(now[0])).dot(n1.normalized())));
    }
    if(!keeps || !(after > before) || distance > 0.2 * longest) continue;
    // the band's edges at u or v go, then come back from the faces that stay
    auto edges_at = [&](int g, int w, const auto& visit) {
      const Triangle& tg = mg.faces[std::size_t(g)];
      for(int c = 0; c < 3; ++c)
        if(tg[c] == w || tg[(c + 1) % 3] == w) visit(undirected_key(tg[c], tg[(c + 1) % 3]));
    };
    for(int w : {u, v})
      for(int g : around(w)) edges_at(g, w, [&](std::uint64_t k) { band.at.erase(k); });
    for(int g : around(v))
    {
      Triangle& tg = mg.faces[std::size_t(g)];
      if(std::find(tg.begin(), tg.end(), u) != tg.end()) { dead[std::size_t(g)] = 1; continue; }
      for(int& w : tg)
        if(w == v) w = u;
      for(int r = 0; r < 3; ++r)
        mg.corners[std::size_t(g)].row(r) = mg.rest_in(mg.face_part[std::size_t(g)], tg[r]).transpose();
    }
    for(int w : {u, v})
      for(int g : around(w))
        if(!dead[std::size_t(g)])
          edges_at(g, u, [&](std::uint64_t k) { band.at.add(k, g); });
    for(int w : nv) touched[std::size_t(w)] = 1;
    for(int w : nu) touched[std::size_t(w)] = 1;
    into[std::size_t(v)] = u;
    ++collapses;
  }
  return collapses;
}

// Re-triangulates the faces at the seam for shape at the merged positions
// x (see above); `into` gets, per merged vertex, the vertex it went into
// (-1: it stays). `start`: flip_band(mg, 2) of these faces if the caller
// keeps it (the faces of a system, the same at every compute).
template <class = void>
inline Reshape_outcome reshape_seam(Stitching& mg, const Point_matrix& x, std::vector<int>& into,
                                    const Flip_band* start = nullptr)
{
  Reshape_outcome out;
  into.assign(mg.n(), -1);
  auto placed = [&x](int, int v) -> Eigen::Vector3d { return x.row(Eigen::Index(v)).transpose(); };
  const double crease = std::cos(30.0 * M_PI / 180.0), sliver = 10.0 * M_PI / 180.0;
  auto accept = [&](const Eigen::Vector3d& pa, const Eigen::Vector3d& pb, const Eigen::Vector3d& pc,
                    const Eigen::Vector3d& pd, bool, double s1, double s2) {
    const Eigen::Vector3d n1 = triangle_normal(pa, pb, pc), n2 = triangle_normal(pb, pa, pd);
    const Eigen::Vector3d m1 = triangle_normal(pa, pd, pc), m2 = triangle_normal(pd, pb, pc);
    if(!(n1.norm() > 0.0 && n2.norm() > 0.0 && m1.norm() > 0.0 && m2.norm() > 0.0)) return false;
    // a sliver's own normal says little: the better shaped face decides the way
    const Eigen::Vector3d& way = s1 >= s2 ? n1 : n2;
    if(!(m1.dot(way) > 0.0 && m2.dot(way) > 0.0)) return false;
    if(m1.normalized().dot(m2.normalized()) < std::min(crease, n1.normalized().dot(n2.normalized()))) return false;
    const double bound = std::min(s1, s2) < sliver ? 0.08 : 0.05;
    return segment_distance(pa, pb, pc, pd) <= bound * std::max((pa - pb).norm(), (pc - pd).norm());
  };
  Flip_band band = start ? *start : flip_band(mg, 2);
  // The first pass starts from the edges at a vertex within one ring of the
  // seam (the flips spread from there into the second ring: on every
  // benchmark case the same smallest angles and creases as from the whole
  // band, in less time), a later one where the collapses changed faces.
  std::vector<char> touched(mg.n(), 0), dead(mg.faces.size(), 0);
  for(std::size_t v = 0; v < mg.n(); ++v) touched[v] = band.depth[v] == 0 || band.depth[v] == 1;
  for(int round = 0;; ++round)
  {
    out.flips += flip_for_shape(mg, band, placed, accept, false, 30.0 * M_PI / 180.0, &touched);
    if(round == 3) break;
    const std::size_t c = collapse_seam_needles(mg, band, x, into, touched, dead);
    out.collapses += c;
    if(c == 0) break;
  }
  if(out.collapses > 0) remove_faces(mg, dead);
  return out;
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_SEAM_RESHAPING_H
