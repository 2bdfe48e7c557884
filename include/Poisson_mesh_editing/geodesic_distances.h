// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_GEODESIC_DISTANCES_H
#define PME_GEODESIC_DISTANCES_H

/// \file geodesic_distances.h
/// Multi-source distances along a mesh (Dijkstra on the edges or the heat method).

// Distances along a mesh from a set of source vertices, for propagating
// boundary-condition edits (Yu et al. 2004, section 3.3): shortest paths
// over the edges (Boost Graph's Dijkstra) or CGAL's heat method.

#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>
#include <Poisson_mesh_editing/exceptions.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDeformation
/// How distances along the mesh are measured.
enum class Distance_method
{
  /// Shortest paths over the mesh edges, weighted by their lengths (Boost
  /// Graph's Dijkstra): exact on the edge graph, longer than the true
  /// geodesic by up to about 8% on regular triangulations.
  Dijkstra,
  /// CGAL's heat method (`Heat_method_3`, direct mode): a smooth
  /// approximation of the true geodesic distance, two back-substitutions
  /// of a factorization made once per mesh.
  Heat_method
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Distances along a triangle mesh given as index arrays, from any set of
/// source vertices. Vertices of a component without a source are at
/// infinity. Built once per mesh; every query reuses the edge graph (and,
/// for the heat method, its factorization).
class Vertex_distances
{
public:
  /// Prepares the edge graph of `faces` over the vertices `X`
  /// (`Invalid_input` if a face names a vertex out of range).
  Vertex_distances(const Point_matrix& X, const std::vector<Triangle>& faces,
                   Distance_method method = Distance_method::Dijkstra)
    : X_(X), faces_(faces), method_(method), components_(X.rows(), -1)
  {
    const int n = int(X.rows());
    std::vector<std::pair<int, int>> edges;
    edges.reserve(6 * faces.size());
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int c = 0; c < 3; ++c)
      {
        const int a = faces[f][c], b = faces[f][(c + 1) % 3];
        if(a < 0 || b < 0 || a >= n || b >= n)
          throw Invalid_input("distances: face " + std::to_string(f) + " names a vertex out of range");
        edges.emplace_back(a, b);
        edges.emplace_back(b, a);
      }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<Edge_length> lengths(edges.size());
    for(std::size_t e = 0; e < edges.size(); ++e)
      lengths[e].length = (X.row(edges[e].first) - X.row(edges[e].second)).norm();
    graph_ = Graph(boost::edges_are_sorted, edges.begin(), edges.end(), lengths.begin(), std::size_t(n));

    components_ = vertex_components(std::size_t(n), faces).label; // the heat method needs them
  }

  /// The method in use.
  Distance_method method() const { return method_; }

  /// The distance of every vertex to the nearest of `sources` (vertex
  /// indices; at least one, `Invalid_input` otherwise or if one is out of
  /// range). If `nearest` is given it receives, for every vertex, the
  /// position in `sources` of the source it is nearest to along the edge
  /// graph (the Dijkstra tree, whatever the method), -1 where unreachable.
  std::vector<double> from(const std::vector<int>& sources, std::vector<int>* nearest = nullptr) const
  {
    const std::size_t n = std::size_t(X_.rows());
    if(sources.empty()) throw Invalid_input("distances: no source vertex");
    for(int s : sources)
      if(s < 0 || std::size_t(s) >= n)
        throw Invalid_input("distances: source vertex " + std::to_string(s) + " is out of range");
    std::vector<double> d;
    if(method_ == Distance_method::Dijkstra || nearest != nullptr) d = dijkstra(sources, nearest);
    if(method_ == Distance_method::Heat_method) d = heat(sources);
    return d;
  }

private:
  struct Edge_length { double length; };
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Edge_length>;
  using Heat_point = CGAL::Simple_cartesian<double>::Point_3;
  using Heat_mesh = CGAL::Surface_mesh<Heat_point>;
  using Heat_solver = CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Heat_mesh>;

  std::vector<double> dijkstra(const std::vector<int>& sources, std::vector<int>* nearest) const
  {
    const std::size_t n = std::size_t(X_.rows());
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> d(n, inf);
    std::vector<std::size_t> pred(n);
    std::vector<std::size_t> src(sources.begin(), sources.end());
    const auto index = boost::get(boost::vertex_index, graph_);
    boost::dijkstra_shortest_paths(graph_, src.begin(), src.end(), boost::make_iterator_property_map(pred.begin(), index),
                                   boost::make_iterator_property_map(d.begin(), index),
                                   boost::get(&Edge_length::length, graph_), index,
                                   std::less<double>(), std::plus<double>(), inf, 0.0,
                                   boost::default_dijkstra_visitor());
    if(nearest)
    {
      // Follow the shortest-path tree to its root, memoizing.
      std::vector<int> slot(n, -1);
      for(std::size_t k = 0; k < sources.size(); ++k)
        if(slot[std::size_t(sources[k])] < 0) slot[std::size_t(sources[k])] = int(k);
      nearest->assign(n, -1);
      std::vector<std::size_t> path;
      for(std::size_t v = 0; v < n; ++v)
      {
        if((*nearest)[v] >= 0 || d[v] == inf) continue;
        path.clear();
        std::size_t u = v;
        while((*nearest)[u] < 0 && slot[u] < 0 && pred[u] != u) { path.push_back(u); u = pred[u]; }
        const int root = (*nearest)[u] >= 0 ? (*nearest)[u] : slot[u];
        (*nearest)[u] = root;
        for(std::size_t p : path) (*nearest)[p] = root;
      }
    }
    return d;
  }

  std::vector<double> heat(const std::vector<int>& sources) const
  {
    if(!heat_)
    {
      heat_mesh_ = std::make_unique<Heat_mesh>();
      for(Eigen::Index i = 0; i < X_.rows(); ++i) heat_mesh_->add_vertex(Heat_point(X_(i, 0), X_(i, 1), X_(i, 2)));
      for(const Triangle& t : faces_)
        if(heat_mesh_->add_face(Heat_mesh::Vertex_index(t[0]), Heat_mesh::Vertex_index(t[1]),
                                Heat_mesh::Vertex_index(t[2])) == Heat_mesh::null_face())
          throw Invalid_input("distances: the heat method needs a manifold mesh");
      // CGAL 5.5's solver swaps members it has not initialized (UBSan: "load
      // of value 190 ... for type 'bool'" in its build()); construct it in
      // zero-filled storage so those members start defined.
      void* storage = ::operator new(sizeof(Heat_solver));
      std::memset(storage, 0, sizeof(Heat_solver));
      try
      {
        heat_.reset(new(storage) Heat_solver(*heat_mesh_));
      }
      catch(...)
      {
        ::operator delete(storage);
        throw;
      }
    }
    heat_->clear_sources();
    std::vector<char> reached(std::size_t(X_.rows()), 0);
    std::vector<char> comp_has(components_.empty() ? 0 : std::size_t(*std::max_element(components_.begin(), components_.end()) + 1), 0);
    // Only the sources on the frontier of the source set: inside a source
    // region the heat gradient has no meaning, and CGAL would integrate it
    // (distances then come out short by about the region's radius).
    std::vector<char> is_source(std::size_t(X_.rows()), 0);
    for(int s : sources) is_source[std::size_t(s)] = 1;
    std::size_t added = 0;
    for(int s : sources)
    {
      comp_has[std::size_t(components_[std::size_t(s)])] = 1;
      bool frontier = false;
      for(auto e : CGAL::make_range(boost::out_edges(std::size_t(s), graph_)))
        if(!is_source[boost::target(e, graph_)]) { frontier = true; break; }
      if(frontier) { heat_->add_source(Heat_mesh::Vertex_index(s)); ++added; }
    }
    std::vector<double> d(std::size_t(X_.rows()), std::numeric_limits<double>::infinity());
    if(added == 0)  // the sources cover their components
    {
      for(std::size_t i = 0; i < d.size(); ++i)
        if(comp_has[std::size_t(components_[i])]) d[i] = 0.0;
      return d;
    }
    auto dmap = heat_mesh_->add_property_map<Heat_mesh::Vertex_index, double>("v:pme_distance", 0.0).first;
    heat_->estimate_geodesic_distances(dmap);
    for(std::size_t i = 0; i < d.size(); ++i)
      d[i] = comp_has[std::size_t(components_[i])] ? std::max(0.0, double(dmap[Heat_mesh::Vertex_index(i)]))
                                                   : std::numeric_limits<double>::infinity();
    for(int s : sources) d[std::size_t(s)] = 0.0;
    heat_mesh_->remove_property_map(dmap);
    return d;
  }

  Point_matrix X_;
  std::vector<Triangle> faces_;
  Distance_method method_;
  Graph graph_;
  std::vector<int> components_;
  mutable std::unique_ptr<Heat_mesh> heat_mesh_;
  mutable std::unique_ptr<Heat_solver> heat_;
};

} // namespace Poisson_mesh_editing

#endif // PME_GEODESIC_DISTANCES_H
