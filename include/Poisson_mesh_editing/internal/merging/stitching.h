// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_STITCHING_H
#define PME_INTERNAL_MERGING_STITCHING_H

// Merging, step 2: the seam (both loops' vertices ordered by parameter,
// near pairs made one; build_seam) and the merged faces (each part's faces,
// its border edges split at the other loop's vertices, flat pockets
// removed; stitch), with each face's rest corners in its own part.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/merging/merge_steps.h>
#include <Poisson_mesh_editing/internal/merging/seam_refinement.h>
#include <Poisson_mesh_editing/shape_measures.h>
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
// `landing`: where A's border vertices landed on B (rows of A), or empty;
// `snap_tolerance`: Merge_settings::snap_tolerance.
template <class = void>
inline Seam build_seam(const Merge_part& A, const Merge_part& B, const Correspondence& c, const Point_matrix& landing,
                       double snap_tolerance)
{
  Seam seam;
  struct Event { double t; int key; int side; int pos; };
  std::vector<Event> ev;
  const std::size_t na = c.LA.size(), nb = c.LB.size();
  auto is_key = [&](double t) {
    return std::binary_search(c.key_param.begin(), c.key_param.end(), t) ? 0 : 1;
  };
  for(std::size_t i = 0; i < na; ++i) ev.push_back({c.tA[i], is_key(c.tA[i]), 0, int(i)});
  for(std::size_t j = 0; j < nb; ++j) ev.push_back({c.tB[j], is_key(c.tB[j]), 1, int(j)});
  std::sort(ev.begin(), ev.end(), [](const Event& x, const Event& y) {
    return x.t != y.t ? x.t < y.t : (x.key != y.key ? x.key < y.key : x.side < y.side);
  });
  // snapping distance: a fraction of the mean spacing of the denser loop
  const double snap = snap_tolerance / double(std::max(na, nb));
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
        ++seam.snapped_pairs;
        ++e;
      }
    }
    ++e;
    seam.vertices.push_back(s);
  }
  // wrap: the last event and the first (the key at t = 0) are paired already.
  double gap = 0.0;
  for(Seam_vertex& s : seam.vertices)
  {
    s.rest[0] = s.pos[0] >= 0 ? Eigen::Vector3d(A.X.row(c.LA[std::size_t(s.pos[0])]).transpose())
                              : loop_point(A.X, c.LA, c.tA, s.t);
    s.rest[1] = s.pos[1] >= 0 ? Eigen::Vector3d(B.X.row(c.LB[std::size_t(s.pos[1])]).transpose())
                              : loop_point(B.X, c.LB, c.tB, s.t);
    // A cut's border follows B's edges (a staircase under a smooth rim);
    // weight 1 puts the seam on the curve where A's border landed instead.
    s.on_b = landing.rows() > 0 ? loop_point(landing, c.LA, c.tA, s.t) : s.rest[1];
    gap = std::max(gap, (s.rest[0] - s.rest[1]).norm());
  }
  seam.max_gap = gap;
  return seam;
}

// Where both boundaries go around an ear (a face with its three corners
// on the border) at the same place, the stitched mesh has a face of A and
// a face of B on the same three seam vertices: a flat pocket. Both faces
// are removed, so the seam takes the short cut; the middle seam vertex is
// then on no face (write() drops it).
template <class = void>
inline void remove_pockets(Stitching& mg, std::size_t S)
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
      ++mg.pockets_removed;
    }
  if(mg.pockets_removed > 0) remove_faces(mg, drop);
}

// Each merged vertex's distance in vertex rings from the seam (0 on it),
// up to `rings`; -1 beyond.
template <class = void>
inline std::vector<int> seam_depths(const Stitching& mg, int rings)
{
  return ring_depths(mg.n(), mg.faces, mg.S(), rings);
}

template <class = void>
inline std::uint64_t undirected_key(int a, int b) { return edge_key(std::min(a, b), std::max(a, b)); }

// The merged faces' edges (undirected keys) and the up to two faces at each
// ({-1, -1} when none): an open-addressing table in one array (the steps
// near the seam build one per pass, after every compute: a node per edge
// cost more than the flips it serves). Key 0 (the edge 0 - 0) never occurs.
// (A template, as Seam_refiner: compiled where the merge is instantiated.)
template <class = void>
class Edge_table
{
public:
  using Faces = std::array<int, 2>;
  explicit Edge_table(std::size_t expected = 16) { rehash(expected); }
  // The faces at edge k, nullptr if it is not an edge.
  Faces* find(std::uint64_t k)
  {
    const std::size_t i = slot(k);
    return keys_[i] == k ? &faces_[i] : nullptr;
  }
  bool contains(std::uint64_t k) const { return keys_[slot(k)] == k; }
  // The faces at edge k, made an edge with no face if it was none.
  Faces& operator[](std::uint64_t k)
  {
    std::size_t i = slot(k);
    if(keys_[i] == k) return faces_[i];
    if(2 * (used_ + 1) > keys_.size())
    {
      rehash(2 * size_ + 2);
      i = slot(k);
    }
    if(keys_[i] == 0) ++used_;
    keys_[i] = k;
    faces_[i] = Faces{{-1, -1}};
    ++size_;
    return faces_[i];
  }
  void erase(std::uint64_t k)
  {
    const std::size_t i = slot(k);
    if(keys_[i] != k) return;
    keys_[i] = gone; // (probes go on past it)
    --size_;
  }
  // Adds face f to edge k (once).
  void add(std::uint64_t k, int f)
  {
    Faces& e = (*this)[k];
    if(e[0] != f && e[1] != f) e[e[0] < 0 ? 0 : 1] = f;
  }

private:
  static constexpr std::uint64_t gone = ~std::uint64_t(0);
  // k's slot if present, else the first free or gone slot on its probe
  std::size_t slot(std::uint64_t k) const
  {
    const std::size_t mask = keys_.size() - 1;
    std::size_t i = std::size_t((k * 0x9E3779B97F4A7C15ull) >> 20) & mask, reuse = keys_.size();
    for(;; i = (i + 1) & mask)
    {
      if(keys_[i] == k) return i;
      if(keys_[i] == 0) return reuse < keys_.size() ? reuse : i;
      if(keys_[i] == gone && reuse == keys_.size()) reuse = i;
    }
  }
  void rehash(std::size_t expected)
  {
    std::size_t n = 16;
    while(n < 2 * expected) n *= 2;
    std::vector<std::uint64_t> keys(n, 0);
    std::vector<Faces> faces(n);
    keys.swap(keys_);
    faces.swap(faces_);
    used_ = size_ = 0;
    for(std::size_t i = 0; i < keys.size(); ++i)
      if(keys[i] != 0 && keys[i] != gone) (*this)[keys[i]] = faces[i];
  }
  std::vector<std::uint64_t> keys_;
  std::vector<Faces> faces_;
  std::size_t used_ = 0, size_ = 0; // slots not free; edges
};
using Edge_faces = Edge_table<>;

template <class = void>
inline Edge_faces edge_faces(const Stitching& mg)
{
  Edge_faces at(3 * mg.faces.size() / 2 + 3);
  for(std::size_t f = 0; f < mg.faces.size(); ++f)
    for(int c = 0; c < 3; ++c) at.add(undirected_key(mg.faces[f][c], mg.faces[f][(c + 1) % 3]), int(f));
  return at;
}

// The band that the flips near the seam work in: each merged vertex's
// distance in rings from the seam (-1 beyond the band's rings), the faces
// with a corner in the band and their edges (each such edge with all its
// faces). Flips and collapses in the band keep its faces' indices.
struct Flip_band
{
  std::vector<int> depth, faces;
  Edge_faces at;
};

template <class = void>
inline Flip_band flip_band(const Stitching& mg, int rings)
{
  Flip_band band;
  band.depth = seam_depths(mg, rings);
  for(std::size_t f = 0; f < mg.faces.size(); ++f)
  {
    const Triangle& t = mg.faces[f];
    if(band.depth[std::size_t(t[0])] >= 0 || band.depth[std::size_t(t[1])] >= 0 || band.depth[std::size_t(t[2])] >= 0)
      band.faces.push_back(int(f));
  }
  band.at = Edge_faces(3 * band.faces.size() / 2 + 3);
  for(int f : band.faces)
    for(int c = 0; c < 3; ++c) band.at.add(undirected_key(mg.faces[std::size_t(f)][c], mg.faces[std::size_t(f)][(c + 1) % 3]), f);
  return band;
}

// The squared sine of a triangle's smallest angle (which is at most 60
// degrees, so this orders triangles as the angle does, without an
// arctangent: the flips ask for it at every edge near the seam).
template <class = void>
inline double smallest_angle_key(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d p[3] = {a, b, c};
  double l[3];
  for(int j = 0; j < 3; ++j) l[j] = (p[(j + 1) % 3] - p[(j + 2) % 3]).squaredNorm(); // opposite corner j
  const int k = l[0] <= l[1] ? (l[0] <= l[2] ? 0 : 2) : (l[1] <= l[2] ? 1 : 2);
  const double lu = l[(k + 2) % 3], lv = l[(k + 1) % 3]; // the edges at corner k
  if(!(lu > 0.0 && lv > 0.0)) return 0.0;
  return (p[(k + 1) % 3] - p[k]).cross(p[(k + 2) % 3] - p[k]).squaredNorm() / (lu * lv);
}

template <class = void>
inline Eigen::Vector3d triangle_normal(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  return (b - a).cross(c - a);
}

// The corner of face f opposite its edge b -> a (-1 if it has no such edge).
template <class = void>
inline int opposite_corner(const Stitching& mg, int f, int a, int b)
{
  const Triangle& t = mg.faces[std::size_t(f)];
  for(int j = 0; j < 3; ++j)
    if(t[j] == b && t[(j + 1) % 3] == a) return t[(j + 2) % 3];
  return -1;
}

// Whether flipping edge a -> b of (a, b, c) and (b, a, d) gives two faces that
// both face the way the two old faces do on average (the quad is convex).
template <class = void>
inline bool flip_keeps_facing(const Eigen::Vector3d& pa, const Eigen::Vector3d& pb, const Eigen::Vector3d& pc,
                              const Eigen::Vector3d& pd)
{
  const Eigen::Vector3d avg = triangle_normal(pa, pb, pc).normalized() + triangle_normal(pb, pa, pd).normalized();
  const Eigen::Vector3d m1 = triangle_normal(pa, pd, pc), m2 = triangle_normal(pd, pb, pc);
  return m1.dot(avg) > 0.0 && m2.dot(avg) > 0.0 && m1.norm() > 0.0 && m2.norm() > 0.0;
}

// Flips edge a -> b of f1 = (a, b, c), shared with f2 = (b, a, d), into
// f1 = (a, d, c) and f2 = (d, b, c), both of part `side`, with their rest corners anew.
template <class = void>
inline void flip_edge(Stitching& mg, Edge_faces& at, int side, int f1, int f2, int a, int b, int c, int d,
                      bool count = true)
{
  mg.faces[std::size_t(f1)] = Triangle{{a, d, c}};
  mg.faces[std::size_t(f2)] = Triangle{{d, b, c}};
  for(int f : {f1, f2})
    for(int r = 0; r < 3; ++r) mg.corners[std::size_t(f)].row(r) = mg.rest_in(side, mg.faces[std::size_t(f)][r]).transpose();
  at.erase(undirected_key(a, b));
  at[undirected_key(c, d)] = Edge_faces::Faces{{f1, f2}};
  auto move = [&](int u, int v, int from, int to) {
    for(int& g : at[undirected_key(u, v)])
      if(g == from) g = to;
  };
  move(a, d, f2, f1);
  move(b, c, f1, f2);
  if(count) ++mg.seam_flips;
}

// Max-min angle edge flips near the seam, the engine of the flips in the
// parts' rest shape (flip_near_seam) and in the merged shape
// (reshape_seam): an edge shared by two faces of one part (so never the
// seam itself), with its four corners in the band (`rings` vertex rings of the
// seam), is flipped when that raises the smaller of the two faces' smallest
// angles at the positions `P(side, v)` and `accept(pa, pb, pc, pd,
// at_centre, s1, s2)` allows it (a -> b the edge, c and d the opposite corners;
// `at_centre`: one of them is a centre vertex; s1, s2: the smallest angles
// of (a, b, c) and (b, a, d)), until no flip helps. `seeds` given (per
// merged vertex): only edges at a marked vertex start the queue (a pass
// after local changes; the flips then spread from them).
// `in_rest`: also no chord between two seam vertices flipped, nor a face of
// A made with three seam corners (before the solve, such a face has no free
// vertex: pressed flat onto B after a cut). Only pairs with a face whose
// smallest angle is under `below` (radians) are tried. Every vertex stays;
// the flipped faces get their rest corners anew. Returns the flips.
// (The band's table follows the flips: a later pass on the same band
// needs no new one.)
template <class Position, class Accept>
inline std::size_t flip_for_shape(Stitching& mg, Flip_band& band, const Position& P, const Accept& accept,
                                  bool in_rest, double below = M_PI, const std::vector<char>* seeds = nullptr)
{
  const std::size_t S = mg.S();
  const std::vector<int>& depth = band.depth;
  const auto key = &undirected_key<>;
  Edge_faces& at = band.at; // an edge with near corners has all its faces (and c-d below, if it exists)
  auto near = [&](int v) { return depth[std::size_t(v)] >= 0; };
  std::vector<char> centre(mg.n(), 0);
  for(const Centre& c : mg.centres) centre[std::size_t(c.vertex)] = 1;
  std::vector<double> shape(mg.faces.size(), -1.0); // smallest_angle_key per face, on first need
  auto shape_of = [&](int f) {
    double& s = shape[std::size_t(f)];
    if(s < 0.0)
    {
      const Triangle& t = mg.faces[std::size_t(f)];
      const int side = mg.face_part[std::size_t(f)];
      s = smallest_angle_key(P(side, t[0]), P(side, t[1]), P(side, t[2]));
    }
    return s;
  };
  auto angle = [](double key) { return std::asin(std::sqrt(std::min(key, 1.0))); };
  const double below_key = below >= M_PI / 2 ? 2.0 : std::pow(std::sin(below), 2);
  // the queue in the band's face order (deterministic), each edge once
  std::vector<std::uint64_t> queue;
  for(int f : band.faces)
  {
    const Triangle& t = mg.faces[std::size_t(f)];
    for(int c = 0; c < 3; ++c)
    {
      if(seeds && !(*seeds)[std::size_t(t[c])] && !(*seeds)[std::size_t(t[(c + 1) % 3])]) continue;
      const std::uint64_t k = key(t[c], t[(c + 1) % 3]);
      const Edge_faces::Faces* e = at.find(k);
      if(e && (*e)[0] == f && (*e)[1] >= 0 && (below_key > 1.0 || std::min(shape_of((*e)[0]), shape_of((*e)[1])) < below_key))
        queue.push_back(k);
    }
  }
  std::size_t budget = 20 * queue.size() + 100, flips = 0;
  while(!queue.empty() && budget-- > 0)
  {
    const std::uint64_t k = queue.back();
    queue.pop_back();
    const Edge_faces::Faces* e = at.find(k);
    if(!e || (*e)[1] < 0) continue;
    const int f1 = (*e)[0], f2 = (*e)[1];
    const int side = mg.face_part[std::size_t(f1)];
    if(mg.face_part[std::size_t(f2)] != side) continue;
    // f1 = (a, b, c) with a -> b, f2 = (b, a, d)
    const Triangle t1 = mg.faces[std::size_t(f1)];
    int a = -1, b = -1, c = -1;
    for(int i = 0; i < 3; ++i)
      if(key(t1[i], t1[(i + 1) % 3]) == k) { a = t1[i]; b = t1[(i + 1) % 3]; c = t1[(i + 2) % 3]; }
    const int d = a < 0 ? -1 : opposite_corner(mg, f2, a, b);
    if(d < 0 || c == d) continue;
    if(in_rest && ((std::size_t(a) < S && std::size_t(b) < S) || (side == 0 && std::size_t(c) < S && std::size_t(d) < S)))
      continue;
    if(!(near(a) && near(b) && near(c) && near(d))) continue;
    const bool at_centre = centre[std::size_t(a)] || centre[std::size_t(b)] || centre[std::size_t(c)] || centre[std::size_t(d)];
    if(at.contains(key(c, d))) continue;
    const double before = std::min(shape_of(f1), shape_of(f2));
    if(!(before < below_key)) continue;
    const Eigen::Vector3d pa = P(side, a), pb = P(side, b), pc = P(side, c), pd = P(side, d);
    const double after = std::min(smallest_angle_key(pa, pd, pc), smallest_angle_key(pd, pb, pc));
    if(!(after > before + 1e-9) || !accept(pa, pb, pc, pd, at_centre, angle(shape_of(f1)), angle(shape_of(f2)))) continue;
    flip_edge(mg, at, side, f1, f2, a, b, c, d, in_rest); // (Merge_report::seam_flips counts the construction's)
    shape[std::size_t(f1)] = shape[std::size_t(f2)] = -1.0;
    ++flips;
    for(const auto& e : {std::make_pair(a, d), std::make_pair(d, b), std::make_pair(b, c), std::make_pair(c, a)})
      queue.push_back(key(e.first, e.second));
  }
  return flips;
}

template <class Position, class Accept>
inline std::size_t flip_for_shape(Stitching& mg, int rings, const Position& P, const Accept& accept, bool in_rest,
                                  double below = M_PI)
{
  Flip_band band = flip_band(mg, rings);
  return flip_for_shape(mg, band, P, accept, in_rest, below);
}

// Edge flips near the seam (ours): the split and fanned faces of both
// boundaries, and the faces of a cut, are re-triangulated for shape in each
// part's rest geometry (flip_for_shape), where the two faces are nearly
// coplanar there (normals within 30 degrees, 5 at a centre vertex: the
// flip must not change the part's shape) and the quad is convex.
template <class = void>
inline void flip_near_seam(Stitching& mg, int rings)
{
  // (5 degrees at a centre vertex: its faces may not reach across a crease
  // of the part, a tube's facets, which would tilt them off both facets)
  const double coplanar = std::cos(30.0 * M_PI / 180.0), centre_coplanar = std::cos(5.0 * M_PI / 180.0);
  auto rest = [&mg](int side, int v) { return mg.rest_in(side, v); };
  auto flat = [&](const Eigen::Vector3d& pa, const Eigen::Vector3d& pb, const Eigen::Vector3d& pc,
                  const Eigen::Vector3d& pd, bool at_centre, double, double) {
    const Eigen::Vector3d n1 = triangle_normal(pa, pb, pc), n2 = triangle_normal(pb, pa, pd);
    return n1.norm() > 0.0 && n2.norm() > 0.0 &&
           n1.normalized().dot(n2.normalized()) >= (at_centre ? centre_coplanar : coplanar) &&
           flip_keeps_facing(pa, pb, pc, pd);
  };
  flip_for_shape(mg, rings, rest, flat, true);
}

// Ears (ours): a face with its three corners on the seam has no free vertex:
// the placed seam alone decides which way it faces. Where the other part's
// border turns the other way there (the same three seam points face against
// the other part's surface in its rest shape), the seam folds the ear at some
// weight. Such an ear's edge to a face of its own part with a free opposite
// corner is flipped (when the two new faces face the part's way in its rest
// shape), which leaves two faces with a free corner each. Ears that face the
// same way on both borders stay (a part cut and merged back keeps its faces).
template <class = void>
inline void remove_seam_ears(Stitching& mg)
{
  const std::size_t S = mg.S();
  const auto key = &undirected_key<>;
  Edge_faces at = edge_faces(mg);
  const std::array<std::vector<Eigen::Vector3d>, 2> surface = seam_surface_normals(mg);
  auto folding_ear = [&](std::size_t f) {
    const Triangle& t = mg.faces[f];
    const int other = 1 - mg.face_part[f];
    const Eigen::Vector3d n = triangle_normal(mg.rest_in(other, t[0]), mg.rest_in(other, t[1]), mg.rest_in(other, t[2]));
    const Eigen::Vector3d N = surface[std::size_t(other)][std::size_t(t[0])] + surface[std::size_t(other)][std::size_t(t[1])] +
                              surface[std::size_t(other)][std::size_t(t[2])];
    return !(n.dot(N) > 0.0);
  };
  // the folding ears and the ears joined to them (a chain of ears along the
  // border is flipped from its end where a free corner is)
  auto is_ear = [&](std::size_t f) {
    const Triangle& t = mg.faces[f];
    return std::size_t(t[0]) < S && std::size_t(t[1]) < S && std::size_t(t[2]) < S;
  };
  std::vector<char> marked(mg.faces.size(), 0);
  std::vector<std::size_t> stack;
  for(std::size_t f = 0; f < mg.faces.size(); ++f)
    if(is_ear(f) && folding_ear(f)) { marked[f] = 1; stack.push_back(f); }
  while(!stack.empty())
  {
    const std::size_t f = stack.back();
    stack.pop_back();
    for(int i = 0; i < 3; ++i)
      for(int g : at[key(mg.faces[f][i], mg.faces[f][(i + 1) % 3])])
        if(g >= 0 && !marked[std::size_t(g)] && mg.face_part[std::size_t(g)] == mg.face_part[f] && is_ear(std::size_t(g)))
        {
          marked[std::size_t(g)] = 1;
          stack.push_back(std::size_t(g));
        }
  }
  for(bool changed = true; changed;)
  {
    changed = false;
    for(std::size_t f1 = 0; f1 < mg.faces.size(); ++f1)
    {
      if(!marked[f1] || !is_ear(f1)) continue;
      const int side = mg.face_part[f1];
      for(int i = 0; i < 3; ++i)
      {
        const Triangle t1 = mg.faces[f1];
        const int a = t1[i], b = t1[(i + 1) % 3], c = t1[(i + 2) % 3];
        const Edge_faces::Faces* e = at.find(key(a, b));
        if(!e || (*e)[1] < 0) continue;
        const int f2 = (*e)[0] == int(f1) ? (*e)[1] : (*e)[0];
        if(mg.face_part[std::size_t(f2)] != side) continue;
        const int d = opposite_corner(mg, f2, a, b);
        if(d < 0 || std::size_t(d) < S || at.contains(key(c, d))) continue;
        if(!flip_keeps_facing(mg.rest_in(side, a), mg.rest_in(side, b), mg.rest_in(side, c), mg.rest_in(side, d)))
          continue;
        flip_edge(mg, at, side, int(f1), f2, a, b, c, d);
        changed = true;
        break;
      }
    }
  }
}

// Ears for one weight (ours): where the placed seam x turns back on itself
// (very different jagged borders: the seam edge of a face runs against its
// part's border there), a face over that edge folds wherever its free corner
// goes. Such a folded face, with two seam corners and a free one v, has its
// edge from v to a seam corner flipped when the face of its part across
// that edge has its third corner on the seam too: the flip leaves an ear
// (three seam corners, which takes the turn) and a face from v over the
// chord. Of the two edges, the one whose ear faces the old faces' way most
// in x is flipped (none if neither faces that way). Returns the flips.
template <class = void>
inline std::size_t add_turn_ears(Stitching& mg, const Eigen::MatrixXd& x, const std::vector<int>& folded,
                                 const std::vector<Eigen::Vector3d>& facing)
{
  const std::size_t S = mg.S();
  Edge_faces at = edge_faces(mg);
  std::vector<char> touched(mg.faces.size(), 0);
  auto X = [&](int v) { return Eigen::Vector3d(x.row(v).transpose()); };
  auto seam = [&](int v) { return std::size_t(v) < S; };
  std::size_t flips = 0;
  for(int f : folded)
  {
    const Triangle t = mg.faces[std::size_t(f)];
    if(touched[std::size_t(f)] || int(seam(t[0])) + int(seam(t[1])) + int(seam(t[2])) != 2) continue;
    const int side = mg.face_part[std::size_t(f)];
    double best = 0.0;
    std::array<int, 5> choice = {{-1, -1, -1, -1, -1}}; // f2, a, b, c, d
    for(int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      if(seam(a) && seam(b)) continue; // the seam edge stays
      const Edge_faces::Faces* e = at.find(undirected_key(a, b));
      if(!e || (*e)[1] < 0) continue;
      const int f2 = (*e)[0] == f ? (*e)[1] : (*e)[0];
      if(touched[std::size_t(f2)] || mg.face_part[std::size_t(f2)] != side) continue;
      const int d = opposite_corner(mg, f2, a, b);
      if(d < 0 || !seam(d) || d == c || at.contains(undirected_key(c, d))) continue;
      const Eigen::Vector3d N = facing[std::size_t(f)] + facing[std::size_t(f2)];
      // the new faces are (a, d, c) and (d, b, c); the one without v is the ear
      const Eigen::Vector3d ear = seam(a) ? triangle_normal(X(a), X(d), X(c)) : triangle_normal(X(d), X(b), X(c));
      if(!(ear.norm() > 0.0 && N.norm() > 0.0)) continue;
      const double facing_way = ear.normalized().dot(N.normalized());
      if(facing_way > best) { best = facing_way; choice = {{f2, a, b, c, d}}; }
    }
    if(choice[0] < 0) continue;
    flip_edge(mg, at, side, f, choice[0], choice[1], choice[2], choice[3], choice[4], false);
    touched[std::size_t(f)] = touched[std::size_t(choice[0])] = 1;
    ++flips;
  }
  return flips;
}

// The merged faces: each part's faces (B's as aligned by the
// correspondence) with its border edges split at the seam vertices
// inserted into them, flat pockets removed. `exact_cut`: the seam is held on
// B's surface (A's ears get a centre vertex, A's dense splits may).
template <class = void>
inline Stitching stitch(const Merge_part& A, const Merge_part& B, const Correspondence& c, Seam seam, bool exact_cut)
{
  Stitching mg;
  mg.seam = std::move(seam.vertices);
  const std::size_t S = mg.S();
  std::size_t next = S;
  const Merge_part* parts[2] = {&A, &B};
  const std::vector<int>* loops[2] = {&c.LA, &c.LB};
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
  std::vector<Eigen::Vector3d>& rest = mg.rest;
  rest.resize(next);
  for(std::size_t s = 0; s < S; ++s) rest[s] = mg.seam[s].rest[0];
  for(int side = 0; side < 2; ++side)
    for(std::size_t v = 0; v < mg.map[side].size(); ++v)
    {
      const std::size_t m = std::size_t(mg.map[side][v]);
      if(m >= S) rest[m] = parts[side]->X.row(Eigen::Index(v)).transpose();
    }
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
      // After an exact cut the seam is held on B's surface, so a face of A
      // with its three corners on the seam (an ear of A's border) would be
      // pressed flat onto B, either way up: it gets a free centre vertex.
      const bool ear = exact_cut && side == 0 && std::size_t(m[0]) < S && std::size_t(m[1]) < S &&
                       std::size_t(m[2]) < S;
      if(split == 0 && !ear) { emit(m[0], m[1], m[2], {rest_of(m[0]), rest_of(m[1]), rest_of(m[2])}); continue; }
      std::vector<int> poly;
      const int first = split == 1 ? which : 0;
      for(int k = 0; k < 3; ++k)
      {
        const int c = (first + k) % 3;
        poly.push_back(m[std::size_t(c)]);
        if(E[std::size_t(c)]) poly.insert(poly.end(), E[std::size_t(c)]->begin(), E[std::size_t(c)]->end());
      }
      const Eigen::Vector3d rc = (rest_of(m[0]) + rest_of(m[1]) + rest_of(m[2])) / 3.0;
      bool fan = split == 1;
      if(fan && exact_cut && side == 0 && poly.size() > 4)
      {
        // After a cut, A's border edges receive the crossings of a denser B:
        // a face with one edge split more than once is fanned from its apex
        // or, where that fan has an angle under 10 degrees, gets a centre
        // vertex if that is better shaped (in A's rest).
        double fan_min = M_PI, centre_min = M_PI;
        const int apex = poly.back();
        for(std::size_t i = 0; i + 2 < poly.size(); ++i)
          fan_min = std::min(fan_min, smallest_angle(rest_of(apex), rest_of(poly[i]), rest_of(poly[i + 1])));
        for(std::size_t i = 0; i < poly.size(); ++i)
          centre_min = std::min(centre_min, smallest_angle(rc, rest_of(poly[i]), rest_of(poly[(i + 1) % poly.size()])));
        fan = !(fan_min < 10.0 * M_PI / 180.0 && centre_min > fan_min);
      }
      if(fan)
      {
        // fan from the corner opposite the split edge (the polygon's last vertex)
        const int apex = poly.back();
        for(std::size_t i = 0; i + 2 < poly.size(); ++i)
          emit(apex, poly[i], poly[i + 1], {rest_of(apex), rest_of(poly[i]), rest_of(poly[i + 1])});
        continue;
      }
      const int centre = int(next++);
      rest.push_back(rc);
      mg.centres.push_back({centre, side, {m[0], m[1], m[2]}});
      ++mg.centre_vertices;
      for(std::size_t i = 0; i < poly.size(); ++i)
      {
        const int p = poly[i], q = poly[(i + 1) % poly.size()];
        emit(centre, p, q, {rc, rest_of(p), rest_of(q)});
      }
    }
  }
  remove_pockets(mg, S);
  return mg;
}

// The stitching refined for shape at the seam: after a cut (`graded`),
// both parts' faces graded towards the seam's spacing (Seam_refiner); then edges
// flipped within `flip_rings` rings of the seam (flip_near_seam; none if
// 0), and away from ears the seam would fold (remove_seam_ears).
template <class = void>
inline Stitching refine(Stitching mg, bool graded, int flip_rings)
{
  if(graded)
  {
    mg.refined_vertices = Seam_refiner<>(mg, 0).run();
    mg.refined_vertices += Seam_refiner<>(mg, 1).run();
  }
  std::vector<char> used(mg.n(), 0);
  for(const Triangle& t : mg.faces)
    for(int c = 0; c < 3; ++c) used[std::size_t(t[c])] = 1;
  mg.vertices = std::size_t(std::count(used.begin(), used.end(), 1));
  if(flip_rings > 0) flip_near_seam(mg, flip_rings);
  remove_seam_ears(mg);
  return mg;
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_STITCHING_H
