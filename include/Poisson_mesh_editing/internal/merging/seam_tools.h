// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_SEAM_TOOLS_H
#define PME_INTERNAL_MERGING_SEAM_TOOLS_H

// Index-level tools of merging (Yu et al. 2004, 4.2): border cycles, seam
// parameters from key pairs, and cutting a mesh along a
// closed vertex path. Meshes are index arrays (Point_matrix + triangles).

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/geodesic_distances.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/topology.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// One mesh to merge, as index arrays.
struct Merge_part
{
  std::string name;
  Point_matrix X;
  std::vector<Triangle> F;
  std::vector<int> input; // per vertex: the caller's index (empty: the same numbering)
  // The caller's index of vertex v, for messages.
  int user(int v) const { return input.empty() || v < 0 || std::size_t(v) >= input.size() ? v : input[std::size_t(v)]; }
};

// Renumbers a part's vertices in an order of positions only, and orders
// its faces (each starting at its smallest vertex, then sorted), so that
// nothing the merge does depends on how the caller numbered the mesh. The
// order is breadth first over the edges, from the lexicographically least
// vertex of each component, neighbours by position (coincident points by
// the caller's index): it keeps neighbours near in the numbering, which the
// factorization's ordering and the caches want (a lexicographic numbering
// made the construction slower). Returns the new index of
// each of the caller's vertices; `input` keeps the way back.
template <class = void>
inline std::vector<int> number_by_position(Merge_part& p)
{
  const std::size_t n = std::size_t(p.X.rows());
  std::vector<int> by_position(n);
  for(std::size_t v = 0; v < n; ++v) by_position[v] = int(v);
  std::stable_sort(by_position.begin(), by_position.end(), [&p](int a, int b) {
    for(Eigen::Index c = 0; c < 3; ++c)
      if(p.X(a, c) != p.X(b, c)) return p.X(a, c) < p.X(b, c);
    return false;
  });
  std::vector<int> rank(n);
  for(std::size_t k = 0; k < n; ++k) rank[std::size_t(by_position[k])] = int(k);
  std::vector<std::vector<int>> ring = vertex_rings(n, p.F);
  for(std::vector<int>& r : ring)
    std::sort(r.begin(), r.end(), [&rank](int a, int b) { return rank[std::size_t(a)] < rank[std::size_t(b)]; });
  std::vector<int> order;
  order.reserve(n);
  std::vector<char> seen(n, 0);
  for(int start : by_position)
  {
    if(seen[std::size_t(start)]) continue;
    seen[std::size_t(start)] = 1;
    const std::size_t head = order.size();
    order.push_back(start);
    for(std::size_t k = head; k < order.size(); ++k)
      for(int w : ring[std::size_t(order[k])])
        if(!seen[std::size_t(w)]) { seen[std::size_t(w)] = 1; order.push_back(w); }
  }
  std::vector<int> index(n);
  Point_matrix X(p.X.rows(), 3);
  for(std::size_t k = 0; k < n; ++k)
  {
    index[std::size_t(order[k])] = int(k);
    X.row(Eigen::Index(k)) = p.X.row(order[k]);
  }
  for(Triangle& t : p.F)
  {
    for(int& v : t) v = index[std::size_t(v)];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  }
  std::sort(p.F.begin(), p.F.end());
  p.X = std::move(X);
  p.input = std::move(order);
  return index;
}

using Poisson_mesh_editing::border_cycles;

// The border tools of topology.h on a part.
template <class = void>
inline std::vector<int> border_successors(const Merge_part& p)
{
  return Poisson_mesh_editing::border_successors(std::size_t(p.X.rows()), p.F, p.name);
}

template <class = void>
inline std::vector<int> choose_border(const Merge_part& p, int u, int v)
{
  return Poisson_mesh_editing::choose_border(std::size_t(p.X.rows()), p.F, u, v, p.name);
}

// A vertex of p outside the component of `seed` (the lowest; -1 if p is connected).
template <class = void>
inline int vertex_outside_component(const Merge_part& p, int seed)
{
  const Components c = vertex_components(std::size_t(p.X.rows()), p.F);
  for(std::size_t v = 0; v < c.label.size(); ++v)
    if(c.label[v] != c.label[std::size_t(seed)]) return int(v);
  return -1;
}

// The loop's vertices (in loop order) after `iterations` passes of
// neighbour averaging (weight 1/2): the arc length of this smoothed copy
// follows the loop's large-scale shape, not its jaggedness.
template <class = void>
inline Point_matrix smoothed_loop(const Point_matrix& X, const std::vector<int>& loop, int iterations)
{
  const std::size_t n = loop.size();
  Point_matrix P(Eigen::Index(n), 3), Q(Eigen::Index(n), 3);
  for(std::size_t i = 0; i < n; ++i) P.row(Eigen::Index(i)) = X.row(loop[i]);
  for(int it = 0; it < iterations; ++it)
  {
    for(std::size_t i = 0; i < n; ++i)
      Q.row(Eigen::Index(i)) = 0.5 * P.row(Eigen::Index(i)) +
                               0.25 * (P.row(Eigen::Index((i + n - 1) % n)) + P.row(Eigen::Index((i + 1) % n)));
    P.swap(Q);
  }
  return P;
}

// A monotone position along the loop for each of its vertices (from 0 at
// loop[0]; `total` the loop's length): the arc length, on the smoothed loop
// P, of the vertex's closest point on P within a window of its own index.
// A staircase boundary's steps then share the position of the large-scale
// curve they lie on, instead of spreading along it.
template <class = void>
inline std::vector<double> projected_positions(const Point_matrix& X, const std::vector<int>& loop,
                                               const Point_matrix& P, double& total)
{
  const std::size_t n = loop.size();
  std::vector<double> cum(n + 1, 0.0);
  for(std::size_t i = 0; i < n; ++i)
    cum[i + 1] = cum[i] + (P.row(Eigen::Index((i + 1) % n)) - P.row(Eigen::Index(i))).norm();
  total = cum[n];
  const long window = long(std::max<std::size_t>(2, n / 8));
  std::vector<double> s(n, 0.0);
  double last = 0.0;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Eigen::RowVector3d x = X.row(loop[i]);
    double best = std::numeric_limits<double>::infinity(), at = cum[i];
    for(long d = -window; d < window; ++d)
    {
      const long j = long(i) + d;
      const std::size_t k = std::size_t(((j % long(n)) + long(n)) % long(n));
      const Eigen::RowVector3d a = P.row(Eigen::Index(k)), b = P.row(Eigen::Index((k + 1) % n));
      const double len2 = (b - a).squaredNorm();
      const double u = len2 > 0.0 ? std::clamp((x - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
      const double dist = (x - (a + u * (b - a))).squaredNorm();
      if(dist < best)
      {
        best = dist;
        // unwrap around loop[0] so that positions stay near cum[i]
        at = cum[k] + u * (cum[k + 1] - cum[k]) + double(j < 0 ? -1 : (j >= long(n) ? 1 : 0)) * total;
      }
    }
    at = i == 0 ? 0.0 : std::clamp(at, last, total);
    s[i] = at;
    last = at;
  }
  return s;
}

// Parameters in [0, 1) of the vertices of a closed loop from monotone
// positions s along it (s[0] = 0, loop length total) and keys at loop
// positions key_pos (strictly increasing cyclically from key_pos[0]): key k
// gets k / K, the vertices between two keys their fraction of the way.
template <class = void>
inline std::vector<double> key_parameters(const std::vector<double>& s, double total, const std::vector<int>& key_pos)
{
  const std::size_t n = s.size(), K = key_pos.size();
  std::vector<double> t(n, 0.0);
  auto ahead = [&](std::size_t a, std::size_t b) { // position of b seen from a, going forward
    double d = s[b] - s[a];
    return b < a || (b == a) ? d + total : d;
  };
  for(std::size_t k = 0; k < K; ++k)
  {
    const std::size_t a = std::size_t(key_pos[k]);
    const std::size_t b = std::size_t(key_pos[(k + 1) % K]);
    std::size_t steps = (b + n - a) % n;
    if(steps == 0) steps = n;
    const double length = ahead(a, b);
    for(std::size_t i = 0; i < steps; ++i)
    {
      const std::size_t v = (a + i) % n;
      const double done = i == 0 ? 0.0 : ahead(a, v);
      const double frac = length > 0.0 ? std::clamp(done / length, 0.0, 1.0) : double(i) / double(steps);
      t[v] = (double(k) + frac) / double(K);
    }
  }
  // strictly increasing: ties (a step's vertices) get spread by a hair
  for(std::size_t i = 1; i < n; ++i)
    if(t[i] <= t[i - 1]) t[i] = std::nextafter(t[i - 1], 1.0);
  return t;
}

// Seam parameters of a loop: its vertices' positions along its smoothed
// copy (see projected_positions), cut at the keys.
// A quarter of each position is the vertex's own arc length, so the
// vertices of a staircase step stay apart (no sliver faces when they are
// inserted into the other boundary's edges).
template <class = void>
inline std::vector<double> loop_parameters(const Point_matrix& X, const std::vector<int>& loop,
                                           const std::vector<int>& key_pos, int smoothing)
{
  double total = 0.0;
  std::vector<double> s = projected_positions(X, loop, smoothed_loop(X, loop, smoothing), total);
  const std::size_t n = loop.size();
  std::vector<double> arc(n, 0.0);
  for(std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + (X.row(loop[i]) - X.row(loop[i - 1])).norm();
  const double arc_total = arc[n - 1] + (X.row(loop[0]) - X.row(loop[n - 1])).norm();
  for(std::size_t i = 0; i < n; ++i)
    s[i] = 0.75 * (total > 0.0 ? s[i] / total : 0.0) + 0.25 * (arc_total > 0.0 ? arc[i] / arc_total : 0.0);
  return key_parameters(s, 1.0, key_pos);
}

// The point at parameter u of the closed polyline through the loop
// vertices with increasing parameters t (t[0] = 0, the loop closes at 1).
template <class = void>
inline Eigen::Vector3d loop_point(const Point_matrix& X, const std::vector<int>& loop, const std::vector<double>& t,
                                  double u, std::size_t* edge = nullptr)
{
  const std::size_t n = loop.size();
  std::size_t k = std::size_t(std::upper_bound(t.begin(), t.end(), u) - t.begin());
  k = k == 0 ? 0 : k - 1;
  const double t0 = t[k], t1 = k + 1 < n ? t[k + 1] : 1.0;
  const double a = t1 > t0 ? std::clamp((u - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
  if(edge) *edge = k;
  return (1.0 - a) * X.row(loop[k]).transpose() + a * X.row(loop[(k + 1) % n]).transpose();
}

// Sum of squared distances between the loops A and B (parameters tA, tB),
// both taken about their centroids, at up to 128 samples of A.
template <class = void>
inline double alignment_cost(const Point_matrix& XA, const std::vector<int>& LA, const std::vector<double>& tA,
                             const Point_matrix& XB, const std::vector<int>& LB, const std::vector<double>& tB)
{
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for(int v : LA) ca += XA.row(v).transpose();
  for(int v : LB) cb += XB.row(v).transpose();
  ca /= double(LA.size());
  cb /= double(LB.size());
  const std::size_t step = std::max<std::size_t>(1, LA.size() / 128);
  double cost = 0.0;
  for(std::size_t i = 0; i < LA.size(); i += step)
    cost += (XA.row(LA[i]).transpose() - ca - (loop_point(XB, LB, tB, tA[i]) - cb)).squaredNorm();
  return cost;
}

// A closed vertex path through the snapped vertices (in order), joined by
// shortest edge paths, with every loop it makes on itself cut out so that
// it visits each vertex once. keep[k] tells whether snapped vertex k is on it.
template <class = void>
inline std::vector<int> closed_simple_path(const Merge_part& p, const std::vector<int>& snapped)
{
  const Vertex_distances edges(p.X, p.F);
  std::vector<int> walk;
  for(std::size_t k = 0; k < snapped.size(); ++k)
  {
    const int a = snapped[k], b = snapped[(k + 1) % snapped.size()];
    if(a == b) continue;
    const std::vector<int> seg = edges.shortest_path(a, b);
    if(seg.empty())
      throw Invalid_input(p.name + ": vertices " + std::to_string(p.user(a)) + " and " + std::to_string(p.user(b)) +
                          ", where consecutive boundary vertices of the other mesh land, are not connected");
    walk.insert(walk.end(), seg.begin(), seg.end() - 1);
  }
  std::vector<int> simple;
  std::unordered_map<int, std::size_t> at;
  for(int v : walk)
  {
    auto it = at.find(v);
    if(it != at.end())
    {
      for(std::size_t i = it->second + 1; i < simple.size(); ++i) at.erase(simple[i]);
      simple.resize(it->second + 1);
      continue;
    }
    at[v] = simple.size();
    simple.push_back(v);
  }
  return simple;
}

// Removes the faces of p on the side of the closed simple vertex path
// `cycle` that contains face `inside`, and the vertices left on no face.
// new_index[v] is the index of old vertex v afterwards (-1 if removed).
// Throws if the path does not cut p into two sides.
template <class = void>
inline std::size_t cut_along(Merge_part& p, const std::vector<int>& cycle, int inside, std::vector<int>& new_index)
{
  std::unordered_map<std::uint64_t, char> cut;
  for(std::size_t k = 0; k < cycle.size(); ++k)
  {
    const int a = cycle[k], b = cycle[(k + 1) % cycle.size()];
    cut[edge_key(std::min(a, b), std::max(a, b))] = 1;
  }
  std::unordered_map<std::uint64_t, std::vector<int>> edge_faces;
  for(std::size_t f = 0; f < p.F.size(); ++f)
    for(int c = 0; c < 3; ++c)
    {
      const int a = p.F[f][c], b = p.F[f][(c + 1) % 3];
      edge_faces[edge_key(std::min(a, b), std::max(a, b))].push_back(int(f));
    }
  std::vector<char> in(p.F.size(), 0);
  std::vector<int> stack(1, inside);
  in[std::size_t(inside)] = 1;
  while(!stack.empty())
  {
    const int f = stack.back();
    stack.pop_back();
    for(int c = 0; c < 3; ++c)
    {
      const int a = p.F[std::size_t(f)][c], b = p.F[std::size_t(f)][(c + 1) % 3];
      const std::uint64_t key = edge_key(std::min(a, b), std::max(a, b));
      if(cut.count(key)) continue;
      for(int g : edge_faces[key])
        if(!in[std::size_t(g)]) { in[std::size_t(g)] = 1; stack.push_back(g); }
    }
  }
  const std::size_t removed = std::size_t(std::count(in.begin(), in.end(), 1));
  if(removed == p.F.size())
    throw Invalid_input(p.name + ": the boundary landing on it (a closed path of " + std::to_string(cycle.size()) +
                        " vertices) does not cut it into two parts");
  std::vector<Triangle> kept;
  for(std::size_t f = 0; f < p.F.size(); ++f)
    if(!in[f]) kept.push_back(p.F[f]);
  new_index.assign(std::size_t(p.X.rows()), -1);
  int next = 0;
  for(const Triangle& t : kept)
    for(int c = 0; c < 3; ++c)
      if(new_index[std::size_t(t[c])] < 0) new_index[std::size_t(t[c])] = next++;
  Point_matrix Y(next, 3);
  std::vector<int> input(std::size_t(next), -1);
  for(std::size_t v = 0; v < new_index.size(); ++v)
    if(new_index[v] >= 0)
    {
      Y.row(new_index[v]) = p.X.row(Eigen::Index(v));
      input[std::size_t(new_index[v])] = p.user(int(v));
    }
  for(Triangle& t : kept)
    for(int c = 0; c < 3; ++c) t[c] = new_index[std::size_t(t[c])];
  p.X = Y;
  p.F = std::move(kept);
  p.input = std::move(input);
  return removed;
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_SEAM_TOOLS_H
