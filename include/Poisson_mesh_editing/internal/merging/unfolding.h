// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_UNFOLDING_H
#define PME_INTERNAL_MERGING_UNFOLDING_H

// Unfolding (ours): a Poisson solve can leave a face facing against the
// way its map turns it (its free corner on the wrong side of the opposite
// edge) where the fixed vertices turn an edge more than the maps do: the
// seam of a merge between two very different jagged borders. Each free
// vertex of such a face is moved, as little as possible, to where every
// face around it faces its way with some height: the nearest point of the
// intersection of one half-space per face (Dykstra's alternating
// projections; each face's condition is linear in the vertex). Where no
// such point exists for one vertex alone, it goes where its worst face is
// best (a small linear program in its tangent plane) and its free
// neighbours are moved too, round by round. A move stays within the
// vertex's ring and is kept only when it raises the vertex's worst face; a
// solve without folded faces is left as it was.

#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

struct Unfolding_outcome
{
  std::size_t folded_before = 0; // faces facing against their normals before
  std::size_t folded_after = 0;  // and after
  std::size_t moved = 0;         // vertices moved
  std::vector<int> folded;       // the faces still folded
};

// A template with one defaulted, unused parameter (`Unfolding<>`): compiled
// where the merge is instantiated, not in every translation unit that includes it.
template <class = void>
class Unfolding
{
public:
  /// `normals[f]`: the way face f should face (zero: no condition);
  /// `fixed[v]`: vertex v may not move. `margin`: the height each face
  /// around a moved vertex keeps, over its opposite edge's length.
  /// `faces` must outlive the object.
  Unfolding(std::size_t n, const std::vector<Triangle>& faces, std::vector<bool> fixed, double margin = 0.1)
    : n_(n), faces_(&faces), fixed_(std::move(fixed)), margin_(margin)
  {}

  /// Moves free vertices of `x` (one row per vertex) until no face with a
  /// non-zero normal faces against it, or `rounds` rounds have passed.
  Unfolding_outcome run(Eigen::MatrixXd& x, const std::vector<Eigen::Vector3d>& normals, int rounds = 30)
  {
    Unfolding_outcome out;
    std::vector<int> folded = folded_faces(x, normals);
    out.folded_before = folded.size();
    if(!folded.empty() && incident_.empty())
    {
      // built on the first fold: most solves have none
      incident_ = vertex_faces(n_, *faces_);
      rings_ = vertex_rings(n_, *faces_);
    }
    std::vector<char> moved(fixed_.size(), 0);
    std::vector<char> widen(fixed_.size(), 0); // vertices that could not unfold their faces alone
    for(int round = 0; round < rounds && !folded.empty(); ++round)
    {
      std::vector<int> active;
      std::vector<char> in(fixed_.size(), 0);
      auto add = [&](int v) {
        if(!fixed_[std::size_t(v)] && !in[std::size_t(v)]) { in[std::size_t(v)] = 1; active.push_back(v); }
      };
      for(int f : folded)
        for(int c = 0; c < 3; ++c)
        {
          const int v = (*faces_)[std::size_t(f)][c];
          add(v);
          if(widen[std::size_t(v)] || fixed_[std::size_t(v)])
            for(int w : rings_[std::size_t(v)]) add(w);
        }
      std::sort(active.begin(), active.end()); // a deterministic order
      for(int v : active)
      {
        const Eigen::Vector3d p = x.row(v).transpose();
        bool feasible = true;
        Eigen::Vector3d q = nearest_unfolded(x, normals, v, p, feasible);
        // a move stays within the vertex's ring
        double reach = 0.0;
        for(int w : rings_[std::size_t(v)]) reach = std::max(reach, (x.row(w).transpose() - p).norm());
        if(!feasible)
        {
          // no point unfolds all of v's faces: the one whose worst face is best
          widen[std::size_t(v)] = 1;
          q = best_worst_point(x, normals, v, p, 0.5 * reach);
        }
        if(q != p && (q - p).norm() <= reach && worst_height(x, normals, v, q) > worst_height(x, normals, v, p))
        {
          x.row(v) = q.transpose();
          moved[std::size_t(v)] = 1;
        }
      }
      folded = folded_faces(x, normals);
    }
    out.folded_after = folded.size();
    out.folded = std::move(folded);
    out.moved = std::size_t(std::count(moved.begin(), moved.end(), 1));
    return out;
  }

  /// The faces facing against their normals at `x`.
  std::vector<int> folded_faces(const Eigen::MatrixXd& x, const std::vector<Eigen::Vector3d>& normals) const
  {
    std::vector<int> f_out;
    for(std::size_t f = 0; f < faces_->size(); ++f)
    {
      if(normals[f].isZero()) continue;
      const Triangle& t = (*faces_)[f];
      const Eigen::Vector3d p0 = x.row(t[0]).transpose(), p1 = x.row(t[1]).transpose(), p2 = x.row(t[2]).transpose();
      if(!((p1 - p0).cross(p2 - p0).dot(normals[f]) > 0.0)) f_out.push_back(int(f));
    }
    return f_out;
  }

private:
  // Face f with corner v first: the other two corners in the face's order.
  void others(std::size_t f, int v, int& a, int& b) const
  {
    const Triangle& t = (*faces_)[f];
    const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    a = t[(c + 1) % 3];
    b = t[(c + 2) % 3];
  }

  // The condition of one face around a vertex v: its height over its
  // opposite edge (a, c), divided by that edge's length, is linear in v:
  // k - g . v, from (a - v) x (c - v) . N = (a x c) . N - v . (N x (a - c)).
  struct Condition
  {
    Eigen::Vector3d g;
    double k;
  };

  std::vector<Condition> conditions(const Eigen::MatrixXd& x, const std::vector<Eigen::Vector3d>& normals, int v) const
  {
    std::vector<Condition> out;
    for(int f : incident_[std::size_t(v)])
    {
      const Eigen::Vector3d& N0 = normals[std::size_t(f)];
      if(N0.isZero()) continue;
      const Eigen::Vector3d N = N0.normalized();
      int ia, ic;
      others(std::size_t(f), v, ia, ic);
      const Eigen::Vector3d a = x.row(ia).transpose(), c = x.row(ic).transpose();
      const double l2 = (c - a).squaredNorm();
      if(!(l2 > 0.0)) continue;
      out.push_back({N.cross(a - c) / l2, a.cross(c).dot(N) / l2});
    }
    return out;
  }

  // The smallest height over opposite edge length of the faces around v, with v at p (signed).
  double worst_height(const Eigen::MatrixXd& x, const std::vector<Eigen::Vector3d>& normals, int v,
                      const Eigen::Vector3d& p) const
  {
    double worst = 1e300;
    for(const Condition& c : conditions(x, normals, v)) worst = std::min(worst, c.k - c.g.dot(p));
    return worst;
  }

  // The point of the plane through p across the mean normal of v's faces,
  // within `reach` of p along each axis of the plane, where the smallest
  // height over opposite edge length of v's faces is largest (at most
  // margin): a linear program in (u, w, t), solved at the vertices of its
  // constraints' arrangement (a vertex has few faces).
  Eigen::Vector3d best_worst_point(const Eigen::MatrixXd& x, const std::vector<Eigen::Vector3d>& normals, int v,
                                   const Eigen::Vector3d& p, double reach) const
  {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for(int f : incident_[std::size_t(v)])
      if(!normals[std::size_t(f)].isZero()) n += normals[std::size_t(f)].normalized();
    if(!(n.norm() > 0.0) || !(reach > 0.0)) return p;
    n.normalize();
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    std::vector<Eigen::Vector3d> A; // rows: coefficients of (u, w, t), A z <= b
    std::vector<double> b;
    for(const Condition& c : conditions(x, normals, v))
    {
      A.emplace_back(c.g.dot(e1), c.g.dot(e2), 1.0);
      b.push_back(c.k - c.g.dot(p));
    }
    for(int sgn : {1, -1})
    {
      A.emplace_back(sgn, 0.0, 0.0);
      b.push_back(reach);
      A.emplace_back(0.0, sgn, 0.0);
      b.push_back(reach);
    }
    A.emplace_back(0.0, 0.0, 1.0);
    b.push_back(margin_);
    const std::size_t m = A.size();
    double best_t = -1e300;
    Eigen::Vector3d best(0.0, 0.0, 0.0);
    for(std::size_t i = 0; i < m; ++i)
      for(std::size_t j = i + 1; j < m; ++j)
        for(std::size_t k = j + 1; k < m; ++k)
        {
          // the vertex of the three planes, by Cramer's rule
          const Eigen::Vector3d jk = A[j].cross(A[k]), ki = A[k].cross(A[i]), ij = A[i].cross(A[j]);
          const double det = A[i].dot(jk);
          if(std::abs(det) < 1e-12) continue;
          const Eigen::Vector3d z = (b[i] * jk + b[j] * ki + b[k] * ij) / det;
          if(!(z.z() > best_t)) continue;
          bool ok = true;
          for(std::size_t r = 0; r < m && ok; ++r) ok = A[r].dot(z) <= b[r] + 1e-12 * (1.0 + std::abs(b[r]));
          if(ok) { best_t = z.z(); best = z; }
        }
    return best_t > -1e300 ? Eigen::Vector3d(p + best.x() * e1 + best.y() * e2) : p;
  }

  // The point nearest to p where every face around v faces its normal with
  // a height of at least margin times its opposite edge (g . v <= k - margin).
  Eigen::Vector3d nearest_unfolded(const Eigen::MatrixXd& x, const std::vector<Eigen::Vector3d>& normals, int v,
                                   const Eigen::Vector3d& p, bool& feasible) const
  {
    std::vector<Eigen::Vector3d> g;
    std::vector<double> h;
    for(const Condition& c : conditions(x, normals, v))
    {
      if(!(c.g.squaredNorm() > 0.0)) continue;
      g.push_back(c.g);
      h.push_back(c.k - margin_);
    }
    // Dykstra: the nearest point of the intersection of the half-spaces
    Eigen::Vector3d q = p;
    std::vector<Eigen::Vector3d> inc(g.size(), Eigen::Vector3d::Zero());
    for(int it = 0; it < 500; ++it)
    {
      const Eigen::Vector3d before = q;
      for(std::size_t i = 0; i < g.size(); ++i)
      {
        const Eigen::Vector3d y = q + inc[i];
        const double over = g[i].dot(y) - h[i];
        q = over > 0.0 ? Eigen::Vector3d(y - over / g[i].squaredNorm() * g[i]) : y;
        inc[i] = y - q;
      }
      if((q - before).squaredNorm() <= 1e-24 * (1.0 + q.squaredNorm())) break;
    }
    feasible = true;
    for(std::size_t i = 0; i < g.size(); ++i)
      if(g[i].dot(q) > h[i] + 1e-9 * g[i].norm() * (1.0 + q.norm())) feasible = false;
    return q;
  }

  std::size_t n_;
  const std::vector<Triangle>* faces_;
  std::vector<bool> fixed_;
  std::vector<std::vector<int>> incident_, rings_;
  double margin_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_UNFOLDING_H
