// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_EXACT_CUT_H
#define PME_INTERNAL_MERGING_EXACT_CUT_H

// Merging, step 1b (projection and cylindrical mapping): the exact cut.
// The lines cast from boundary A's vertices span a ruled band (consecutive
// lines joined by two triangles); CGAL's corefinement splits mesh B's faces
// along that band, so that B gets the landing curve as edges: the points
// where A's vertices landed and the points where the curve crosses B's
// edges. Ours: the band, the removal of the points its diagonals add (one
// per band quad, not on B's edges), and the sliver snapping (a vertex of B
// within a fraction of its edge length from the curve, or a crossing that
// close to the next one or to a vertex of B, is merged into it by an edge
// collapse that folds no face; a vertex of B that took a crossing's place
// then goes back onto the curve). The cut itself is cut_along
// (seam_tools.h) along this curve.

#include <Poisson_mesh_editing/internal/merging/line_casting.h>
#include <Poisson_mesh_editing/internal/merging/seam_tools.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// Mesh B refined along the landing curve.
struct Refined_part
{
  Merge_part part;               // B with the curve's vertices and edges
  std::vector<int> landing;      // per cast line: its landing vertex
  std::vector<int> old_to_new;   // per vertex of B before: its vertex after (the one it was snapped into)
  std::vector<int> cycle;        // the curve, through the landing vertices in line order
  std::size_t snapped = 0;       // vertices merged away (slivers and band diagonals)
};

// A template with one defaulted, unused parameter (`Exact_cutter<>`): compiled
// where the merge is instantiated, not in every translation unit that includes it.
template <class = void>
class Exact_cutter
{
public:
  // Refines `b` along the band of the lines origin[i] + s dir[i] through
  // their hits on b. Returns false (and leaves `out` unspecified) when the
  // corefinement cannot run (the band or b intersect themselves there) or
  // the curve does not close; the caller then cuts along b's edges.
  static bool refine(const Merge_part& b, const std::vector<Eigen::Vector3d>& origin,
                     const std::vector<Eigen::Vector3d>& dir, const std::vector<Line_hit>& hit, double snap,
                     Refined_part& out)
  {
    Exact_cutter c(b);
    if(!c.corefine_with_band(origin, dir, hit) || !c.find_landings(hit)) return false;
    c.remove_diagonal_points();
    if(snap > 0.0) c.snap_slivers(snap);
    return c.extract(b, out);
  }

private:
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  using V = Mesh::Vertex_index;
  using H = Mesh::Halfedge_index;
  using E = Mesh::Edge_index;

  explicit Exact_cutter(const Merge_part& b)
  {
    std::vector<V> vs;
    vs.reserve(std::size_t(b.X.rows()));
    for(Eigen::Index v = 0; v < b.X.rows(); ++v) vs.push_back(mesh_.add_vertex(K::Point_3(b.X(v, 0), b.X(v, 1), b.X(v, 2))));
    for(const Triangle& t : b.F)
      if(mesh_.add_face(vs[std::size_t(t[0])], vs[std::size_t(t[1])], vs[std::size_t(t[2])]) == Mesh::null_face())
        valid_ = false;
    old_ = mesh_.add_property_map<V, int>("v:pme_old", -1).first;
    h_ = mesh_.add_property_map<V, double>("v:pme_h", 0.0).first;
    land_ = mesh_.add_property_map<V, int>("v:pme_land", -1).first;
    curve_ = mesh_.add_property_map<E, bool>("e:pme_curve", false).first;
    for(std::size_t v = 0; v < vs.size(); ++v) old_[vs[v]] = int(v);
    double total = 0.0;
    std::size_t edges = 0;
    for(V v : mesh_.vertices())
    {
      if(mesh_.halfedge(v) == Mesh::null_halfedge()) continue; // a vertex on no face
      double sum = 0.0;
      int k = 0;
      for(H h : CGAL::halfedges_around_target(v, mesh_)) { sum += length(h); ++k; }
      h_[v] = k > 0 ? sum / k : 0.0;
    }
    for(E e : mesh_.edges()) { total += length(mesh_.halfedge(e)); ++edges; }
    h_mean_ = edges > 0 ? total / double(edges) : 0.0;
    where_.assign(vs.begin(), vs.end());
  }

  static Eigen::Vector3d to_eigen(const K::Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
  Eigen::Vector3d pos(V v) const { return to_eigen(mesh_.point(v)); }
  double length(H h) const { return (pos(mesh_.target(h)) - pos(mesh_.source(h))).norm(); }
  bool on_curve(V v) const
  {
    if(mesh_.halfedge(v) == Mesh::null_halfedge()) return false;
    for(H h : CGAL::halfedges_around_target(v, mesh_))
      if(curve_[mesh_.edge(h)]) return true;
    return false;
  }
  // CGAL's corefinement numbers the new vertices in an order that depends
  // on memory addresses (its boxes' ids): every choice below follows the
  // positions instead, so that the result does not.
  bool before(V a, V b) const
  {
    const K::Point_3 &p = mesh_.point(a), &q = mesh_.point(b);
    if(p.x() != q.x()) return p.x() < q.x();
    if(p.y() != q.y()) return p.y() < q.y();
    if(p.z() != q.z()) return p.z() < q.z();
    return a < b;
  }
  void sort_by_position(std::vector<V>& vs) const
  {
    std::sort(vs.begin(), vs.end(), [this](V a, V b) { return before(a, b); });
  }
  std::vector<V> curve_neighbours(V v) const
  {
    std::vector<V> n;
    for(H h : CGAL::halfedges_around_target(v, mesh_))
      if(curve_[mesh_.edge(h)]) n.push_back(mesh_.source(h));
    sort_by_position(n);
    return n;
  }
  std::vector<V> curve_vertices() const
  {
    std::vector<V> curve;
    for(V v : mesh_.vertices())
      if(on_curve(v)) curve.push_back(v);
    sort_by_position(curve);
    return curve;
  }

  // The band: for each line, the segment of it within delta of its hit;
  // consecutive segments joined by two triangles.
  bool corefine_with_band(const std::vector<Eigen::Vector3d>& origin, const std::vector<Eigen::Vector3d>& dir,
                          const std::vector<Line_hit>& hit)
  {
    if(!valid_) return false;
    const std::size_t m = origin.size();
    Mesh band;
    std::vector<V> lo(m), hi(m);
    for(std::size_t i = 0; i < m; ++i)
    {
      const std::size_t p = (i + m - 1) % m, n = (i + 1) % m;
      const double reach = std::max((hit[i].point - hit[p].point).norm(), (hit[i].point - hit[n].point).norm());
      const double rise = std::max(std::abs(hit[i].s - hit[p].s), std::abs(hit[i].s - hit[n].s));
      const double delta = 3.0 * h_mean_ + 2.0 * reach + rise;
      const Eigen::Vector3d d = dir[i].normalized();
      const Eigen::Vector3d a = hit[i].point - delta * d, b = hit[i].point + delta * d;
      lo[i] = band.add_vertex(K::Point_3(a.x(), a.y(), a.z()));
      hi[i] = band.add_vertex(K::Point_3(b.x(), b.y(), b.z()));
    }
    for(std::size_t i = 0; i < m; ++i)
    {
      const std::size_t n = (i + 1) % m;
      if(band.add_face(lo[i], lo[n], hi[n]) == Mesh::null_face() || band.add_face(lo[i], hi[n], hi[i]) == Mesh::null_face())
        return false;
    }
    for(Mesh::Face_index f : band.faces())
    {
      const H h = band.halfedge(f);
      if(CGAL::collinear(band.point(band.source(h)), band.point(band.target(h)), band.point(band.target(band.next(h)))))
        return false;
    }
    diagonals_.resize(m);
    for(std::size_t i = 0; i < m; ++i) diagonals_[i] = {to_eigen(band.point(lo[i])), to_eigen(band.point(hi[(i + 1) % m]))};
    namespace PMP = CGAL::Polygon_mesh_processing;
    try
    {
      PMP::corefine(mesh_, band, CGAL::parameters::edge_is_constrained_map(curve_).throw_on_self_intersection(true),
                    CGAL::parameters::do_not_modify(true).throw_on_self_intersection(true));
    }
    catch(const PMP::Corefinement::Self_intersection_exception&) { return false; }
    return true;
  }

  // Each line's landing vertex: the curve vertex at its hit point.
  bool find_landings(const std::vector<Line_hit>& hit)
  {
    const std::vector<V> curve = curve_vertices();
    if(curve.empty()) return false;
    landing_.resize(hit.size());
    for(std::size_t i = 0; i < hit.size(); ++i)
    {
      V best = curve.front();
      double bd = (pos(best) - hit[i].point).norm();
      for(V v : curve)
      {
        const double d = (pos(v) - hit[i].point).norm();
        if(d < bd) { bd = d; best = v; }
      }
      if(!(bd <= 1e-6 * h_mean_)) return false;
      landing_[i] = best;
      if(land_[best] < 0) land_[best] = int(i);
    }
    return true;
  }

  // Would moving v onto the position q fold or flatten a face around v
  // (other than those on the edge to `keep`)? Measured against the mean
  // normal around v, so that the slivers being removed (whose own normals
  // are rounding noise) do not block their removal.
  bool folds(V v, V keep, const Eigen::Vector3d& q) const
  {
    Eigen::Vector3d ref = Eigen::Vector3d::Zero();
    const Eigen::Vector3d pv = pos(v);
    for(H h : CGAL::halfedges_around_target(v, mesh_))
      if(!mesh_.is_border(h)) ref += (pos(mesh_.target(mesh_.next(h))) - pv).cross(pos(mesh_.source(h)) - pv);
    if(!(ref.norm() > 0.0)) return true;
    for(H h : CGAL::halfedges_around_target(v, mesh_))
    {
      if(mesh_.is_border(h)) continue;
      const V a = mesh_.target(mesh_.next(h)), b = mesh_.source(h);
      if(a == keep || b == keep) continue;
      const Eigen::Vector3d before = (pos(a) - pv).cross(pos(b) - pv), after = (pos(a) - q).cross(pos(b) - q);
      if(!(before.norm() > 1e-9 * ref.norm())) continue; // a sliver already: its neighbours' collapses remove it
      if(!(after.dot(ref) > 1e-6 * ref.norm() * after.norm()) || !(after.norm() > 1e-9 * ref.norm())) return true;
    }
    return false;
  }

  // The smallest angle of the faces around v with v at q: all of them, or
  // (`with_edge` false) those not on the edge to `keep`.
  double worst_angle(V v, V keep, const Eigen::Vector3d& q, bool with_edge) const
  {
    double w = M_PI;
    for(H h : CGAL::halfedges_around_target(v, mesh_))
    {
      if(mesh_.is_border(h)) continue;
      const V a = mesh_.target(mesh_.next(h)), b = mesh_.source(h);
      if(!with_edge && (a == keep || b == keep)) continue;
      w = std::min(w, smallest_angle(q, pos(a), pos(b)));
    }
    return w;
  }

  // Collapses v into `keep` (which keeps its position) when the result
  // stays manifold and unfolded; curve flags follow the kept edges.
  bool collapse_into(V v, V keep)
  {
    const std::pair<H, bool> hh = CGAL::halfedge(v, keep, mesh_);
    if(!hh.second) return false;
    const E e = mesh_.edge(hh.first);
    if(!CGAL::Euler::does_satisfy_link_condition(e, mesh_) || folds(v, keep, pos(keep))) return false;
    // The curve edges at both ends: a collapse keeps one of each pair of
    // edges it merges, not necessarily the flagged one.
    std::vector<V> others;
    for(V w : curve_neighbours(v))
      if(w != keep) others.push_back(w);
    const bool v_curve = !others.empty() || curve_[e];
    for(V w : curve_neighbours(keep))
      if(w != v) others.push_back(w);
    const K::Point_3 at = mesh_.point(keep);
    const int old_keep = old_[keep], land_keep = land_[keep];
    const double h_keep = h_[keep];
    // CGAL keeps the target of the edge's halfedge: either vertex may
    // survive; the survivor takes keep's place and properties.
    const V kept = v_curve ? CGAL::Euler::collapse_edge(e, mesh_) : CGAL::Euler::collapse_edge(e, mesh_, curve_);
    mesh_.point(kept) = at;
    old_[kept] = old_keep;
    land_[kept] = land_keep;
    h_[kept] = h_keep;
    forward_[kept == keep ? v : keep] = kept;
    for(V w : others)
    {
      const std::pair<H, bool> g = CGAL::halfedge(kept, w, mesh_);
      if(g.second) curve_[mesh_.edge(g.first)] = true;
    }
    ++snapped_;
    return true;
  }

  // The points where the band's diagonals crossed B are not on B's edges:
  // each is merged into a neighbour along the curve.
  void remove_diagonal_points()
  {
    std::vector<V> doomed;
    for(V v : mesh_.vertices())
    {
      if(old_[v] >= 0 || land_[v] >= 0 || !on_curve(v)) continue;
      const Eigen::Vector3d p = pos(v);
      for(const auto& d : diagonals_)
      {
        const Eigen::Vector3d u = d.second - d.first;
        const double t = (p - d.first).dot(u) / u.squaredNorm();
        if(t < 0.0 || t > 1.0) continue;
        if((d.first + t * u - p).norm() <= 1e-9 * u.norm()) { doomed.push_back(v); break; }
      }
    }
    sort_by_position(doomed);
    for(V v : doomed)
      for(V w : curve_neighbours(v))
        if(collapse_into(v, w)) break;
  }

  // Local edge length at a vertex: its own (B's vertices) or its neighbours' mean.
  double local_h(V v) const
  {
    if(h_[v] > 0.0) return h_[v];
    double s = 0.0;
    int k = 0;
    for(V w : CGAL::vertices_around_target(mesh_.halfedge(v), mesh_))
      if(h_[w] > 0.0) { s += h_[w]; ++k; }
    return k > 0 ? s / k : h_mean_;
  }

  void snap_slivers(double snap)
  {
    for(int pass = 0; pass < 3; ++pass)
    {
      bool changed = false;
      const std::vector<V> curve = curve_vertices();
      // a vertex of B next to the curve merged into the curve vertex
      for(V c : curve)
      {
        if(mesh_.is_removed(c)) continue;
        std::vector<std::pair<double, V>> near; // nearest first, ties by position
        const std::vector<V> along = curve_neighbours(c);
        for(V w : CGAL::vertices_around_target(mesh_.halfedge(c), mesh_))
        {
          if(on_curve(w) || mesh_.is_border(w)) continue;
          // near the curve: to c, or to a curve edge at c while c is its nearer end
          const Eigen::Vector3d pw = pos(w), pc = pos(c);
          double d = (pw - pc).norm();
          for(V o : along)
          {
            const Eigen::Vector3d u = pos(o) - pc;
            const double t = std::clamp((pw - pc).dot(u) / u.squaredNorm(), 0.0, 1.0);
            if(t <= 0.5) d = std::min(d, (pc + t * u - pw).norm());
          }
          if(d < snap * local_h(w) && (pw - pc).norm() < 0.6 * local_h(w)) near.emplace_back(d / local_h(w), w);
        }
        std::sort(near.begin(), near.end(), [this](const std::pair<double, V>& x, const std::pair<double, V>& y) {
          return x.first != y.first ? x.first < y.first : before(x.second, y.second);
        });
        for(const auto& n : near)
          if(!mesh_.is_removed(n.second) && !on_curve(n.second) && collapse_into(n.second, c)) changed = true;
      }
      // a crossing next to another curve vertex merged into it (landings stay)
      for(V c : curve)
      {
        if(mesh_.is_removed(c) || land_[c] >= 0 || mesh_.is_border(c)) continue;
        for(V w : curve_neighbours(c))
          if((pos(w) - pos(c)).norm() < snap * local_h(c) && collapse_into(c, w)) { changed = true; break; }
      }
      // a crossing whose short curve edge is the base of a thin face
      // (under 15 degrees) merged into that neighbour, when its faces are
      // better shaped after and the curve edge it leaves is no longer than
      // the local edge length
      for(V c : curve)
      {
        if(mesh_.is_removed(c) || land_[c] >= 0 || mesh_.is_border(c)) continue;
        const std::vector<V> along = curve_neighbours(c);
        if(along.size() != 2) continue;
        for(int k = 0; k < 2; ++k)
        {
          const V w = along[std::size_t(k)], n = along[std::size_t(1 - k)];
          if(!((pos(w) - pos(c)).norm() < 0.5 * local_h(c)) || !((pos(n) - pos(w)).norm() <= local_h(c))) continue;
          const double now = worst_angle(c, w, pos(c), true);
          if(!(now < 15.0 * M_PI / 180.0) || !(worst_angle(c, w, pos(w), false) > now)) continue;
          if(collapse_into(c, w)) { changed = true; break; }
        }
      }
      // a crossing that makes a thin face with its two curve neighbours
      // (the curve nearly straight through it) merged into the nearer one
      for(V c : curve)
      {
        if(mesh_.is_removed(c) || land_[c] >= 0 || mesh_.is_border(c)) continue;
        const std::vector<V> n = curve_neighbours(c);
        if(n.size() != 2 || !CGAL::halfedge(n[0], n[1], mesh_).second) continue;
        bool thin = false;
        for(H h : CGAL::halfedges_around_target(c, mesh_))
          if(!mesh_.is_border(h) && ((mesh_.source(h) == n[0] && mesh_.target(mesh_.next(h)) == n[1]) ||
                                     (mesh_.source(h) == n[1] && mesh_.target(mesh_.next(h)) == n[0])))
            thin = smallest_angle(pos(c), pos(n[0]), pos(n[1])) < 20.0 * M_PI / 180.0;
        if(!thin) continue;
        const V w = (pos(n[0]) - pos(c)).norm() <= (pos(n[1]) - pos(c)).norm() ? n[0] : n[1];
        if(collapse_into(c, w) || collapse_into(c, w == n[0] ? n[1] : n[0])) changed = true;
      }
      // a crossing next to a vertex of B (closer than a fraction of its
      // curve edges too) merged into that vertex: the curve moves onto B's
      // vertex, which stays where it is (where a curve passes close by a
      // vertex, it crosses several of its edges close to it, and moving the
      // vertex onto one crossing, above, folds its faces over the others)
      for(V c : curve_vertices())
      {
        if(mesh_.is_removed(c) || land_[c] >= 0 || mesh_.is_border(c)) continue;
        std::vector<std::pair<double, V>> near;
        double along = std::numeric_limits<double>::infinity();
        for(V o : curve_neighbours(c)) along = std::min(along, (pos(o) - pos(c)).norm());
        for(V w : CGAL::vertices_around_target(mesh_.halfedge(c), mesh_))
          if(!on_curve(w) && !mesh_.is_border(w) && old_[w] >= 0)
          {
            const double d = (pos(w) - pos(c)).norm();
            if(d < snap * std::min(local_h(w), along)) near.emplace_back(d / local_h(w), w);
          }
        std::sort(near.begin(), near.end(), [this](const std::pair<double, V>& x, const std::pair<double, V>& y) {
          return x.first != y.first ? x.first < y.first : before(x.second, y.second);
        });
        const Eigen::Vector3d exact = pos(c);
        for(const auto& n : near)
          if(collapse_into(c, n.second))
          {
            changed = true;
            if(!back_.count(n.second)) back_[n.second] = exact;
            break;
          }
      }
      if(!changed) break;
    }
    // The vertices of B that took a crossing's place go to where it was (on
    // the landing curve), or part of the way, when that folds no face: the
    // curve stays where A's border landed, and B's vertex moves by less than
    // a fraction of its edges, along B's surface. (Where the curve is
    // straight through such a vertex, a landing and another such vertex, the
    // face of the three would flatten: that vertex stays off the curve, by
    // less than a tenth of an edge in the benchmark's cases.)
    std::vector<std::pair<V, Eigen::Vector3d>> moves(back_.begin(), back_.end());
    std::sort(moves.begin(), moves.end(), [this](const auto& x, const auto& y) { return before(x.first, y.first); });
    for(const auto& m : moves)
    {
      if(mesh_.is_removed(m.first) || !on_curve(m.first)) continue;
      const Eigen::Vector3d from = pos(m.first);
      for(double f : {1.0, 0.5, 0.25}) // all the way if possible
      {
        const Eigen::Vector3d q = from + f * (m.second - from);
        if(folds(m.first, m.first, q)) continue;
        mesh_.point(m.first) = K::Point_3(q.x(), q.y(), q.z());
        break;
      }
    }
  }

  bool extract(const Merge_part& b, Refined_part& out) const
  {
    std::map<V, int> id;
    Merge_part& p = out.part;
    p.name = b.name;
    p.X.resize(Eigen::Index(mesh_.number_of_vertices()), 3);
    std::vector<V> all(mesh_.vertices().begin(), mesh_.vertices().end());
    sort_by_position(all);
    int next = 0;
    for(V v : all)
    {
      p.X.row(next) = pos(v).transpose();
      id[v] = next++;
    }
    p.F.clear();
    for(Mesh::Face_index f : mesh_.faces())
    {
      Triangle t;
      int c = 0;
      for(V v : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)) t[c++] = id.at(v);
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      p.F.push_back(t);
    }
    std::sort(p.F.begin(), p.F.end());
    out.old_to_new.assign(where_.size(), -1);
    for(std::size_t o = 0; o < where_.size(); ++o)
    {
      V v = where_[o];
      for(auto it = forward_.find(v); it != forward_.end(); it = forward_.find(v)) v = it->second;
      out.old_to_new[o] = id.at(v);
    }
    out.landing.clear();
    for(V v : landing_)
    {
      for(auto it = forward_.find(v); it != forward_.end(); it = forward_.find(v)) v = it->second;
      out.landing.push_back(id.at(v));
    }
    // the curve's edges, and the path along them from landing to landing
    std::vector<std::vector<int>> adj(static_cast<std::size_t>(next));
    for(E e : mesh_.edges())
      if(curve_[e])
      {
        const int a = id.at(mesh_.vertex(e, 0)), c = id.at(mesh_.vertex(e, 1));
        adj[std::size_t(a)].push_back(c);
        adj[std::size_t(c)].push_back(a);
      }
    out.cycle.clear();
    const std::size_t m = out.landing.size();
    std::vector<int> from(std::size_t(next), -2);
    for(std::size_t k = 0; k < m; ++k)
    {
      const int s = out.landing[k], t = out.landing[(k + 1) % m];
      if(s == t) continue;
      std::fill(from.begin(), from.end(), -2);
      std::queue<int> q;
      q.push(s);
      from[std::size_t(s)] = -1;
      while(!q.empty() && from[std::size_t(t)] == -2)
      {
        const int u = q.front();
        q.pop();
        for(int w : adj[std::size_t(u)])
          if(from[std::size_t(w)] == -2) { from[std::size_t(w)] = u; q.push(w); }
      }
      if(from[std::size_t(t)] == -2) return false;
      std::vector<int> seg;
      for(int u = t; u != s; u = from[std::size_t(u)]) seg.push_back(u);
      out.cycle.push_back(s);
      out.cycle.insert(out.cycle.end(), seg.rbegin(), seg.rend() - 1);
    }
    // a simple closed path
    std::vector<char> seen(std::size_t(next), 0);
    for(int v : out.cycle)
    {
      if(seen[std::size_t(v)]) return false;
      seen[std::size_t(v)] = 1;
    }
    out.snapped = snapped_;
    return out.cycle.size() >= 3;
  }

  Mesh mesh_;
  bool valid_ = true;
  Mesh::Property_map<V, int> old_, land_;
  Mesh::Property_map<V, double> h_;
  Mesh::Property_map<E, bool> curve_;
  double h_mean_ = 0.0;
  std::vector<V> where_, landing_;
  std::map<V, V> forward_;
  std::map<V, Eigen::Vector3d> back_; // a vertex of B that took a crossing's place: where the crossing was
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> diagonals_;
  std::size_t snapped_ = 0;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_EXACT_CUT_H
