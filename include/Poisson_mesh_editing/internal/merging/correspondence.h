// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_CORRESPONDENCE_H
#define PME_INTERNAL_MERGING_CORRESPONDENCE_H

// Merging, step 1 (Yu et al. 2004, 4.2, tools i to iii): which point of
// boundary B each point of boundary A meets. Projection and cylindrical
// mapping first cast A's border onto B and cut B there (cut_b); then both
// loops get seam parameters in [0, 1) from the keys (correspond).

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/merging/merge_steps.h>
#include <Poisson_mesh_editing/merge_settings.h>
#include <Poisson_mesh_editing/internal/merging/exact_cut.h>
#include <Poisson_mesh_editing/internal/merging/line_casting.h>
#include <Poisson_mesh_editing/internal/merging/seam_tools.h>
#include <Poisson_mesh_editing/topology.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// Projection / cylindrical mapping: cast boundary A (loop LA of A) onto B,
// cut B there; the landing vertices become key pairs.
template <class = void>
inline Cut cut_b(const Merge_part& A, const std::vector<int>& LA, Merge_part B, const Merge_settings& settings)
{
  Cut cut;
  const std::size_t m = LA.size();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(int v : LA) c += A.X.row(v).transpose();
  c /= double(m);
  std::vector<Eigen::Vector3d> origin(m), dir(m);
  std::vector<double> prefer(m, 0.0);
  double min_s = -std::numeric_limits<double>::infinity();
  Eigen::Vector3d centre_o, centre_d;
  double centre_prefer = 0.0;
  const Line_caster caster(B);
  if(settings.correspondence == Seam_correspondence::Projection)
  {
    const Eigen::Vector3d d = settings.direction.normalized();
    for(std::size_t i = 0; i < m; ++i) { origin[i] = A.X.row(LA[i]).transpose(); dir[i] = d; }
    centre_o = c;
    centre_d = d;
  }
  else
  {
    const Eigen::Vector3d ax = settings.axis_direction.normalized(), o = settings.axis_point;
    Eigen::Vector3d er = (c - o) - (c - o).dot(ax) * ax;
    if(!(er.norm() > 0.0)) throw Invalid_input("merge: boundary A's centre lies on the cylinder axis");
    er.normalize();
    const Eigen::Vector3d et = ax.cross(er);
    const double h0 = (c - o).dot(ax);
    min_s = 0.0;
    // prefer the surface nearest to boundary A: the hit closest to A's centre
    const Line_hit hc = caster.cast(o + h0 * ax, er, (c - o - h0 * ax).norm(), 0.0);
    if(hc.face < 0) throw Invalid_input("merge: the cylinder axis ray toward boundary A misses mesh B");
    const double r0 = hc.s;
    // Boundary A on its mean plane (Newell normal), axes along the cylinder.
    Eigen::Vector3d nrm = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < m; ++i)
      nrm += (A.X.row(LA[i]).transpose() - c).cross(A.X.row(LA[(i + 1) % m]).transpose() - c);
    Eigen::Vector3d ev = ax - ax.dot(nrm.normalized()) * nrm.normalized();
    if(!(nrm.norm() > 0.0) || !(ev.norm() > 1e-9))
      throw Invalid_input("merge: boundary A's mean plane is perpendicular to the cylinder axis");
    ev.normalize();
    Eigen::Vector3d eu = nrm.normalized().cross(ev);
    if(eu.dot(et) < 0.0) eu = -eu;
    for(std::size_t i = 0; i < m; ++i)
    {
      const Eigen::Vector3d q = A.X.row(LA[i]).transpose() - c;
      const double theta = q.dot(eu) / r0, h = h0 + q.dot(ev);
      origin[i] = o + h * ax;
      dir[i] = std::cos(theta) * er + std::sin(theta) * et;
      prefer[i] = r0;
    }
    centre_o = o + h0 * ax;
    centre_d = er;
    centre_prefer = r0;
  }
  cut.landing = Point_matrix::Zero(A.X.rows(), 3);
  std::vector<Line_hit> hits(m);
  for(std::size_t i = 0; i < m; ++i)
  {
    hits[i] = caster.cast(origin[i], dir[i], prefer[i], min_s);
    if(hits[i].face < 0)
      throw Invalid_input("merge: the line from boundary vertex " + std::to_string(A.user(LA[i])) +
                          " of mesh A misses mesh B");
    cut.landing.row(LA[i]) = hits[i].point.transpose();
  }
  if(settings.exact_cut)
  {
    // B's faces split along the landing curve; B's border is then that curve.
    Refined_part r;
    if(Exact_cutter<>::refine(B, origin, dir, hits, settings.cut_snap, r))
    {
      const Line_hit hc = Line_caster(r.part).cast(centre_o, centre_d, centre_prefer, min_s);
      if(hc.face >= 0)
      {
        B = std::move(r.part);
        std::vector<int> cut_index;
        cut.cut_faces = cut_along(B, r.cycle, hc.face, cut_index);
        cut.b_cut_index.assign(r.old_to_new.size(), -1);
        for(std::size_t v = 0; v < r.old_to_new.size(); ++v) cut.b_cut_index[v] = cut_index[std::size_t(r.old_to_new[v])];
        std::vector<std::pair<int, int>> keys;
        std::vector<char> used(std::size_t(B.X.rows()), 0);
        for(std::size_t i = 0; i < m; ++i)
        {
          const int w = cut_index[std::size_t(r.landing[i])];
          if(w < 0 || used[std::size_t(w)]) continue;
          used[std::size_t(w)] = 1;
          keys.emplace_back(LA[i], w);
        }
        cut.landing.resize(0, 3);
        cut.exact = true;
        cut.snapped = r.snapped;
        if(keys.empty()) throw Invalid_input("merge: no vertex of boundary A lands on the cut's border");
        cut.keys = std::move(keys);
        cut.b = std::move(B);
        return cut;
      }
    }
  }
  // Along B's edges: each landing snapped to the nearest corner of the face hit.
  std::vector<int> snapped;
  std::vector<int> source;
  for(std::size_t i = 0; i < m; ++i)
  {
    const Line_hit& h = hits[i];
    int best = B.F[std::size_t(h.face)][0];
    for(int k = 1; k < 3; ++k)
    {
      const int w = B.F[std::size_t(h.face)][k];
      if((B.X.row(w).transpose() - h.point).norm() < (B.X.row(best).transpose() - h.point).norm()) best = w;
    }
    if(!snapped.empty() && snapped.back() == best) continue;
    snapped.push_back(best);
    source.push_back(LA[i]);
  }
  while(snapped.size() > 1 && snapped.back() == snapped.front()) { snapped.pop_back(); source.pop_back(); }
  const Line_hit hc = caster.cast(centre_o, centre_d, centre_prefer, min_s);
  if(hc.face < 0) throw Invalid_input("merge: the line from boundary A's centre misses mesh B");
  const std::vector<int> cycle = closed_simple_path(B, snapped);
  if(cycle.size() < 3)
    throw Invalid_input("merge: boundary A lands on fewer than 3 vertices of mesh B (" + std::to_string(cycle.size()) + ")");
  std::vector<char> on(std::size_t(B.X.rows()), 0);
  for(int v : cycle) on[std::size_t(v)] = 1;
  cut.cut_faces = cut_along(B, cycle, hc.face, cut.b_cut_index);
  std::vector<std::pair<int, int>> keys;
  std::vector<char> used(std::size_t(B.X.rows()), 0);
  for(std::size_t k = 0; k < snapped.size(); ++k)
  {
    if(!on[std::size_t(snapped[k])]) continue;
    const int w = cut.b_cut_index[std::size_t(snapped[k])];
    if(w < 0 || used[std::size_t(w)]) continue;
    used[std::size_t(w)] = 1;
    keys.emplace_back(source[k], w);
  }
  if(keys.empty()) throw Invalid_input("merge: no vertex of boundary A lands on the cut's border");
  cut.keys = std::move(keys);
  cut.b = std::move(B);
  return cut;
}

// Seam parameters of both loops: loop LA of A and B's border (B aligned: its
// order runs against its own border, so that the stitched faces agree),
// both starting at the first key at t = 0. `reorient`: B's faces may be
// reversed (else a correspondence that needs it is refused).
template <class = void>
inline Correspondence correspond(const Merge_part& A, const std::vector<int>& LA, const Merge_part& B,
                                 const std::vector<int>& border_b, std::vector<std::pair<int, int>> keys, bool reorient)
{
  Correspondence result;
  const std::size_t na = LA.size(), nb = border_b.size();
  std::vector<int> pos_a(std::size_t(A.X.rows()), -1), pos_b(std::size_t(B.X.rows()), -1);
  for(std::size_t i = 0; i < na; ++i) pos_a[std::size_t(LA[i])] = int(i);
  for(std::size_t j = 0; j < nb; ++j) pos_b[std::size_t(border_b[j])] = int(j);
  // direction: +1 = B runs with its own border (needs reversing its faces)
  int direction = 0;
  if(keys.empty())
  {
    // automatic: a single key chosen by the best arc-length alignment
    const std::vector<double> ta = loop_parameters(A.X, LA, {0}, loop_smoothing(na));
    double best = std::numeric_limits<double>::infinity();
    for(int dir : {-1, 1})
    {
      std::vector<int> order(nb);
      for(std::size_t j = 0; j < nb; ++j) order[j] = border_b[dir > 0 ? j : (nb - j) % nb];
      const std::vector<double> tb0 = loop_parameters(B.X, order, {0}, loop_smoothing(nb));
      for(std::size_t j = 0; j < nb; ++j)
      {
        // start at order[j]: shift parameters
        std::vector<int> rotated(nb);
        std::vector<double> tb(nb);
        for(std::size_t k = 0; k < nb; ++k)
        {
          rotated[k] = order[(j + k) % nb];
          double u = tb0[(j + k) % nb] - tb0[j];
          tb[k] = u < 0.0 ? u + 1.0 : u;
        }
        const double cost = alignment_cost(A.X, LA, ta, B.X, rotated, tb);
        if(cost < best) { best = cost; direction = dir; keys.assign(1, {LA[0], rotated[0]}); }
      }
    }
  }
  if(keys.empty()) // every alignment cost was NaN or infinite
    throw Invalid_input("merge: no alignment of the two boundaries has a finite cost (coordinates too large?)");
  for(const auto& k : keys)
  {
    if(pos_a[std::size_t(k.first)] < 0)
      throw Invalid_input("key pairs: vertex " + std::to_string(A.user(k.first)) + " of mesh A is not on boundary A");
    if(pos_b[std::size_t(k.second)] < 0)
      throw Invalid_input("key pairs: vertex " + std::to_string(B.user(k.second)) + " of mesh B is not on boundary B");
  }
  std::sort(keys.begin(), keys.end(), [&](const auto& x, const auto& y) {
    return pos_a[std::size_t(x.first)] < pos_a[std::size_t(y.first)];
  });
  for(std::size_t k = 1; k < keys.size(); ++k)
    if(keys[k].first == keys[k - 1].first)
      throw Invalid_input("key pairs: vertex " + std::to_string(A.user(keys[k].first)) + " of mesh A is in two pairs");
  {
    std::vector<int> bs;
    for(const auto& k : keys) bs.push_back(k.second);
    std::sort(bs.begin(), bs.end());
    for(std::size_t k = 1; k < bs.size(); ++k)
      if(bs[k] == bs[k - 1])
        throw Invalid_input("key pairs: vertex " + std::to_string(B.user(bs[k])) + " of mesh B is in two pairs");
  }
  const std::size_t K = keys.size();
  if(direction == 0 && K >= 3)
  {
    // the B positions must turn once around boundary B, one way
    for(int dir : {1, -1})
    {
      std::size_t total = 0;
      for(std::size_t k = 0; k < K; ++k)
      {
        const int p0 = pos_b[std::size_t(keys[k].second)], p1 = pos_b[std::size_t(keys[(k + 1) % K].second)];
        total += std::size_t(((dir > 0 ? p1 - p0 : p0 - p1) % int(nb) + int(nb)) % int(nb));
      }
      if(total == nb) { direction = dir; break; }
    }
    if(direction == 0)
    {
      // name the first pair against the majority direction
      int up = 0;
      for(std::size_t k = 0; k < K; ++k)
      {
        const int d = (pos_b[std::size_t(keys[(k + 1) % K].second)] - pos_b[std::size_t(keys[k].second)] + int(nb)) % int(nb);
        up += 2 * d < int(nb) ? 1 : -1;
      }
      for(std::size_t k = 0; k + 1 < K; ++k)
      {
        const int d = (pos_b[std::size_t(keys[k + 1].second)] - pos_b[std::size_t(keys[k].second)] + int(nb)) % int(nb);
        if((2 * d < int(nb)) != (up >= 0))
          throw Invalid_input("key pairs out of order: pair (" + std::to_string(A.user(keys[k + 1].first)) + ", " +
                              std::to_string(B.user(keys[k + 1].second)) +
                              ") goes back along boundary B after pair (" + std::to_string(A.user(keys[k].first)) +
                              ", " + std::to_string(B.user(keys[k].second)) + ")");
      }
      throw Invalid_input("key pairs out of order: the B vertices turn around boundary B more than once");
    }
  }
  auto params = [&](int dir, std::vector<int>& order, std::vector<double>& ta, std::vector<double>& tb) {
    // loops rotated to start at the first key
    const int a0 = pos_a[std::size_t(keys[0].first)];
    std::vector<int> la(na);
    for(std::size_t i = 0; i < na; ++i) la[i] = LA[(std::size_t(a0) + i) % na];
    order.resize(nb);
    const int b0 = pos_b[std::size_t(keys[0].second)];
    for(std::size_t j = 0; j < nb; ++j)
      order[j] = border_b[std::size_t(((b0 + (dir > 0 ? int(j) : -int(j))) % int(nb) + int(nb)) % int(nb))];
    std::vector<int> ka, kb;
    std::vector<int> at_a(std::size_t(A.X.rows()), -1), at_b(std::size_t(B.X.rows()), -1);
    for(std::size_t i = 0; i < na; ++i) at_a[std::size_t(la[i])] = int(i);
    for(std::size_t j = 0; j < nb; ++j) at_b[std::size_t(order[j])] = int(j);
    for(const auto& k : keys) { ka.push_back(at_a[std::size_t(k.first)]); kb.push_back(at_b[std::size_t(k.second)]); }
    ta = loop_parameters(A.X, la, ka, loop_smoothing(na));
    tb = loop_parameters(B.X, order, kb, loop_smoothing(nb));
    return la;
  };
  std::vector<int> order;
  std::vector<double> ta, tb;
  if(direction == 0)
  {
    // one or two keys: the direction that aligns the loops best
    double best = std::numeric_limits<double>::infinity();
    for(int dir : {-1, 1})
    {
      std::vector<int> o;
      std::vector<double> a, b;
      const std::vector<int> la = params(dir, o, a, b);
      const double cost = alignment_cost(A.X, la, a, B.X, o, b);
      if(cost < best) { best = cost; direction = dir; }
    }
  }
  result.LA = params(direction, order, ta, tb);
  if(direction > 0)
  {
    if(!reorient)
      throw Invalid_input("merge: orientation mismatch: the correspondence runs boundary B the same way as "
                          "boundary A, so mesh B's faces would have to be reversed (reorient is off)");
    result.reverse_b = true;
  }
  result.LB = std::move(order);
  result.tA = std::move(ta);
  result.tB = std::move(tb);
  for(std::size_t k = 0; k < K; ++k) result.key_param.push_back(double(k) / double(K));
  return result;
}

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_CORRESPONDENCE_H
