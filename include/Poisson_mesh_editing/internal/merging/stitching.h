// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_STITCHING_H
#define PME_INTERNAL_MERGING_STITCHING_H

// Merging, step 2: the seam (both loops' vertices ordered by parameter,
// near pairs made one; build_seam) and the merged faces (each part's faces,
// its border edges split at the other loop's vertices, flat pockets
// removed; stitch), with each face's rest corners in its own part.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/merging/Merge_data.h>
#include <Poisson_mesh_editing/topology.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// The seam: both loops' vertices by parameter, near pairs made one.
inline void build_seam(Merge_data& mg)
{
  struct Event { double t; int key; int side; int pos; };
  std::vector<Event> ev;
  const std::size_t na = mg.LA.size(), nb = mg.LB.size();
  auto is_key = [&](double t) {
    return std::binary_search(mg.key_param.begin(), mg.key_param.end(), t) ? 0 : 1;
  };
  for(std::size_t i = 0; i < na; ++i) ev.push_back({mg.tA[i], is_key(mg.tA[i]), 0, int(i)});
  for(std::size_t j = 0; j < nb; ++j) ev.push_back({mg.tB[j], is_key(mg.tB[j]), 1, int(j)});
  std::sort(ev.begin(), ev.end(), [](const Event& x, const Event& y) {
    return x.t != y.t ? x.t < y.t : (x.key != y.key ? x.key < y.key : x.side < y.side);
  });
  // snapping distance: a fraction of the mean spacing of the denser loop
  const double snap = mg.settings.snap_tolerance / double(std::max(na, nb));
  mg.seam.clear();
  for(std::size_t e = 0; e < ev.size();)
  {
    Seam_vertex s;
    s.t = ev[e].t;
    s.pos[ev[e].side] = ev[e].pos;
    if(e + 1 < ev.size() && ev[e + 1].side != ev[e].side)
    {
      const Event& x = ev[e];
      const Event& y = ev[e + 1];
      const bool keys = x.key == 0 && y.key == 0 && x.t == y.t;
      const bool near = x.key == 1 && y.key == 1 && y.t - x.t <= snap;
      if(keys || near)
      {
        s.pos[y.side] = y.pos;
        ++mg.report.snapped_pairs;
        ++e;
      }
    }
    ++e;
    mg.seam.push_back(s);
  }
  // wrap: the last event and the first (the key at t = 0) are paired already.
  double gap = 0.0;
  for(Seam_vertex& s : mg.seam)
  {
    s.rest[0] = s.pos[0] >= 0 ? Eigen::Vector3d(mg.A.X.row(mg.LA[std::size_t(s.pos[0])]).transpose())
                              : loop_point(mg.A.X, mg.LA, mg.tA, s.t);
    s.rest[1] = s.pos[1] >= 0 ? Eigen::Vector3d(mg.B.X.row(mg.LB[std::size_t(s.pos[1])]).transpose())
                              : loop_point(mg.B.X, mg.LB, mg.tB, s.t);
    // A cut's border follows B's edges (a staircase under a smooth rim);
    // weight 1 puts the seam on the curve where A's border landed instead.
    s.on_b = mg.landing.rows() > 0 ? loop_point(mg.landing, mg.LA, mg.tA, s.t) : s.rest[1];
    gap = std::max(gap, (s.rest[0] - s.rest[1]).norm());
  }
  mg.report.max_seam_gap = gap;
  mg.report.seam_vertices = mg.seam.size();
}

// Where both boundaries go around an ear (a face with its three corners
// on the border) at the same place, the stitched mesh has a face of A and
// a face of B on the same three seam vertices: a flat pocket. Both faces
// are removed, so the seam takes the short cut; the middle seam vertex is
// then on no face (write() drops it).
inline void remove_pockets(Merge_data& mg, std::size_t S)
{
  std::map<std::array<int, 3>, std::vector<std::size_t>> on_seam;
  for(std::size_t f = 0; f < mg.faces.size(); ++f)
  {
    const Triangle& t = mg.faces[f];
    if(std::size_t(t[0]) >= S || std::size_t(t[1]) >= S || std::size_t(t[2]) >= S) continue;
    std::array<int, 3> key = {t[0], t[1], t[2]};
    std::sort(key.begin(), key.end());
    on_seam[key].push_back(f);
  }
  std::vector<char> drop(mg.faces.size(), 0);
  for(const auto& e : on_seam)
    if(e.second.size() == 2 && mg.face_part[e.second[0]] != mg.face_part[e.second[1]])
    {
      drop[e.second[0]] = drop[e.second[1]] = 1;
      ++mg.report.pockets_removed;
    }
  if(mg.report.pockets_removed == 0) return;
  std::size_t k = 0;
  for(std::size_t f = 0; f < mg.faces.size(); ++f)
    if(!drop[f])
    {
      mg.faces[k] = mg.faces[f];
      mg.face_part[k] = mg.face_part[f];
      mg.corners[k] = mg.corners[f];
      ++k;
    }
  mg.faces.resize(k);
  mg.face_part.resize(k);
  mg.corners.resize(k);
}

// The merged faces: each part's faces with its border edges split at the
// seam vertices inserted into them.
inline void stitch(Merge_data& mg)
{
  const std::size_t S = mg.seam.size();
  std::size_t next = S;
  const Merge_part* parts[2] = {&mg.A, &mg.B};
  const std::vector<int>* loops[2] = {&mg.LA, &mg.LB};
  std::vector<std::unordered_map<std::uint64_t, std::vector<int>>> inserts(2);
  for(int side = 0; side < 2; ++side)
  {
    const std::vector<int>& L = *loops[side];
    mg.map[side].assign(std::size_t(parts[side]->X.rows()), -1);
    std::vector<std::vector<int>> between(L.size());
    int cur = -1;
    for(std::size_t s = 0; s < S; ++s)
    {
      if(mg.seam[s].pos[side] >= 0)
      {
        cur = mg.seam[s].pos[side];
        mg.map[side][std::size_t(L[std::size_t(cur)])] = int(s);
      }
      else
        between[std::size_t(cur)].push_back(int(s));
    }
    for(std::size_t k = 0; k < L.size(); ++k)
    {
      const int u = L[k], v = L[(k + 1) % L.size()];
      // A's faces run v -> u along its border; B's (aligned) u -> v.
      std::vector<int> list = between[k];
      if(side == 0) { std::reverse(list.begin(), list.end()); inserts[0][edge_key(v, u)] = list; }
      else inserts[1][edge_key(u, v)] = list;
    }
    for(std::size_t v = 0; v < mg.map[side].size(); ++v)
      if(mg.map[side][v] < 0) mg.map[side][v] = int(next++);
  }
  std::vector<Eigen::Vector3d> rest(next);
  for(std::size_t s = 0; s < S; ++s) rest[s] = mg.seam[s].rest[0];
  for(int side = 0; side < 2; ++side)
    for(std::size_t v = 0; v < mg.map[side].size(); ++v)
    {
      const std::size_t m = std::size_t(mg.map[side][v]);
      if(m >= S) rest[m] = parts[side]->X.row(Eigen::Index(v)).transpose();
    }
  mg.faces.clear();
  mg.face_part.clear();
  mg.corners.clear();
  mg.centres.clear();
  for(int side = 0; side < 2; ++side)
  {
    auto rest_of = [&](int m) -> Eigen::Vector3d {
      if(std::size_t(m) < S) return mg.seam[std::size_t(m)].rest[side];
      return rest[std::size_t(m)];
    };
    auto emit = [&](int a, int b, int c, const std::array<Eigen::Vector3d, 3>& r) {
      mg.faces.push_back(Triangle{{a, b, c}});
      mg.face_part.push_back(side);
      Eigen::Matrix3d P;
      for(int k = 0; k < 3; ++k) P.row(k) = r[std::size_t(k)].transpose();
      mg.corners.push_back(P);
    };
    for(const Triangle& t : parts[side]->F)
    {
      std::array<int, 3> m;
      for(int c = 0; c < 3; ++c) m[std::size_t(c)] = mg.map[side][std::size_t(t[c])];
      std::array<const std::vector<int>*, 3> E = {nullptr, nullptr, nullptr};
      int split = 0, which = -1;
      for(int c = 0; c < 3; ++c)
      {
        auto it = inserts[std::size_t(side)].find(edge_key(t[c], t[(c + 1) % 3]));
        if(it != inserts[std::size_t(side)].end() && !it->second.empty())
        {
          E[std::size_t(c)] = &it->second;
          ++split;
          which = c;
        }
      }
      if(split == 0) { emit(m[0], m[1], m[2], {rest_of(m[0]), rest_of(m[1]), rest_of(m[2])}); continue; }
      std::vector<int> poly;
      const int first = split == 1 ? which : 0;
      for(int k = 0; k < 3; ++k)
      {
        const int c = (first + k) % 3;
        poly.push_back(m[std::size_t(c)]);
        if(E[std::size_t(c)]) poly.insert(poly.end(), E[std::size_t(c)]->begin(), E[std::size_t(c)]->end());
      }
      if(split == 1)
      {
        // fan from the corner opposite the split edge (the polygon's last vertex)
        const int apex = poly.back();
        for(std::size_t i = 0; i + 2 < poly.size(); ++i)
          emit(apex, poly[i], poly[i + 1], {rest_of(apex), rest_of(poly[i]), rest_of(poly[i + 1])});
        continue;
      }
      const int centre = int(next++);
      const Eigen::Vector3d rc = (rest_of(m[0]) + rest_of(m[1]) + rest_of(m[2])) / 3.0;
      rest.push_back(rc);
      mg.centres.push_back({centre, side, m});
      ++mg.report.centre_vertices;
      for(std::size_t i = 0; i < poly.size(); ++i)
      {
        const int p = poly[i], q = poly[(i + 1) % poly.size()];
        emit(centre, p, q, {rc, rest_of(p), rest_of(q)});
      }
    }
  }
  remove_pockets(mg, S);
  mg.n = next;
  mg.rest_guess.resize(Eigen::Index(mg.n), 3);
  for(std::size_t v = 0; v < mg.n; ++v) mg.rest_guess.row(Eigen::Index(v)) = rest[v].transpose();
  std::vector<char> used(mg.n, 0);
  for(const Triangle& t : mg.faces)
    for(int c = 0; c < 3; ++c) used[std::size_t(t[c])] = 1;
  mg.report.vertices = std::size_t(std::count(used.begin(), used.end(), 1));
  mg.report.faces = mg.faces.size();
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_STITCHING_H
