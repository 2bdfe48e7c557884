// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_GEODESIC_DISTANCES_H
#define PME_GEODESIC_DISTANCES_H

/// \file geodesic_distances.h
/// Multi-source distances along a mesh (Dijkstra on the edges or the heat method).

// Distances along a mesh from a set of source vertices, for propagating
// boundary-condition edits (Yu et al. 2004, section 3.3): shortest paths
// over the edges (Boost Graph's Dijkstra) or the heat method of Crane et
// al. (2013) on the engine's operators and factorization.

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/method_choices.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {


/// \ingroup PkgPoissonMeshEditingDeformation
/// Distances along a triangle mesh given as index arrays, from any set of
/// source vertices. Vertices of a component without a source are at
/// infinity. Built once per mesh; every query reuses the edge graph (and,
/// for the heat method, the two factorizations, made by the constructor).
///
/// \tparam SolverTraits the heat method's factorization: a model of
/// `PoissonFactorizationTraits` or one of CGAL's solver traits (as for
/// `Poisson_solver`); the algorithms pass the user's `sparse_linear_solver`
template <class SolverTraits = Default_solver_traits>
class Vertex_distances
{
public:
  /// Prepares the edge graph of `faces` over the vertices `X` and, for the
  /// heat method, factors its two systems with copies of `traits`
  /// (`Invalid_input` if a face names a vertex out of range;
  /// `Solver_failure` if a factorization fails).
  Vertex_distances(const Point_matrix& X, const std::vector<Triangle>& faces,
                   Distance_method method = Distance_method::Dijkstra, const SolverTraits& traits = SolverTraits())
    : n_(std::size_t(X.rows())), method_(method)
  {
    const std::size_t n = std::size_t(X.rows());
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int c = 0; c < 3; ++c)
        if(faces[f][c] < 0 || std::size_t(faces[f][c]) >= n)
          throw Invalid_input("distances: face " + std::to_string(f) + " names a vertex out of range");
    // Each vertex's sorted ring gives its out-edges in order: the graph is
    // built in place, with no sort of the edge list.
    std::vector<std::size_t> from, to;
    std::vector<Edge_length> lengths;
    {
      const internal::Flat_lists ring = internal::vertex_ring_lists(n, faces);
      const std::size_t m = ring.items.size();
      from.reserve(m);
      to.reserve(m);
      lengths.reserve(m);
      for(std::size_t v = 0; v < n; ++v)
        for(int w : ring[v])
        {
          from.push_back(v);
          to.push_back(std::size_t(w));
          lengths.push_back(Edge_length{(X.row(Eigen::Index(v)) - X.row(w)).norm()});
        }
    }
    const std::size_t m = lengths.size();
    double total = 0.0;
    for(const Edge_length& e : lengths) total += e.length;
    const double mean_edge = m == 0 ? 0.0 : total / double(m);
    // (The in-place construction takes the arrays' contents.)
    graph_ = Graph(boost::construct_inplace_from_sources_and_targets, from, to, lengths, n);

    if(method_ == Distance_method::Heat_method)
    {
      components_ = vertex_components(n, faces).label;
      prepare_heat(X, faces, mean_edge, traits);
    }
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
    const std::size_t n = n_;
    if(sources.empty()) throw Invalid_input("distances: no source vertex");
    for(int s : sources)
      if(s < 0 || std::size_t(s) >= n)
        throw Invalid_input("distances: source vertex " + std::to_string(s) + " is out of range");
    std::vector<double> d;
    if(method_ == Distance_method::Dijkstra || nearest != nullptr) d = dijkstra(sources, nearest);
    if(method_ == Distance_method::Heat_method) d = heat(sources);
    return d;
  }

  /// The shortest path over the edges from vertex `a` to vertex `b`, both
  /// included (Dijkstra, stopped when `b` is reached); empty if `b` cannot
  /// be reached. `Invalid_input` if a vertex is out of range.
  std::vector<int> shortest_path(int a, int b) const
  {
    const std::size_t n = n_;
    if(a < 0 || b < 0 || std::size_t(a) >= n || std::size_t(b) >= n)
      throw Invalid_input("distances: path end " + std::to_string(a < 0 || std::size_t(a) >= n ? a : b) +
                          " is out of range");
    std::vector<double> d(n);
    std::vector<std::size_t> pred(n);
    const auto index = boost::get(boost::vertex_index, graph_);
    try
    {
      boost::dijkstra_shortest_paths(graph_, std::size_t(a),
                                     boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), index))
                                       .distance_map(boost::make_iterator_property_map(d.begin(), index))
                                       .weight_map(boost::get(&Edge_length::length, graph_))
                                       .visitor(Stop_at{std::size_t(b)}));
    }
    catch(const Reached&)
    {}
    std::vector<int> path;
    // (Boost's default "infinity" is the largest double: unreached is "no predecessor".)
    if(b != a && pred[std::size_t(b)] == std::size_t(b)) return path;
    for(std::size_t v = std::size_t(b);; v = pred[v])
    {
      path.push_back(int(v));
      if(v == std::size_t(a) || pred[v] == v) break;
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

private:
  struct Edge_length { double length; };
  // Dijkstra stops (by this exception, Boost Graph's way) once it settles the target.
  struct Reached {};
  struct Stop_at : boost::default_dijkstra_visitor
  {
    std::size_t target;
    explicit Stop_at(std::size_t t) : target(t) {}
    template <class Graph> void examine_vertex(std::size_t v, const Graph&) const
    {
      if(v == target) throw Reached();
    }
  };
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Edge_length>;
  std::vector<double> dijkstra(const std::vector<int>& sources, std::vector<int>* nearest) const
  {
    const std::size_t n = n_;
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

  // The heat method's matrices, as CGAL's direct mode builds them: the
  // lumped mass matrix M (a third of each face's area per corner), the
  // cotangent Laplacian L with 1e-8 added on the diagonal (so that it can
  // be factored), the time step t = h^2 (h the mean edge length); factored:
  // M + t L (the heat flow) and L (the Poisson step).
  void prepare_heat(const Point_matrix& X, const std::vector<Triangle>& faces, double h, const SolverTraits& traits)
  {
    heat_ = std::make_unique<Heat_data>(X, faces, traits);
    Heat_data& H = *heat_;
    const Eigen::Index n = X.rows();
    Eigen::VectorXd mass = Eigen::VectorXd::Zero(n);
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int c = 0; c < 3; ++c) mass[faces[f][c]] += H.ops.area(f) / 3.0;
    Eigen::SparseMatrix<double> I(n, n);
    I.setIdentity();
    H.poisson_matrix = H.ops.cotangent_laplacian() + 1e-8 * I;
    H.heat_matrix = h * h * H.poisson_matrix;
    for(Eigen::Index i = 0; i < n; ++i) H.heat_matrix.coeffRef(i, i) += mass[i];
    if(!H.heat_flow.factor(H.heat_matrix) || !H.poisson.factor(H.poisson_matrix))
      throw Solver_failure("distances: the heat method's factorization failed (" +
                           std::string(H.heat_flow.name()) + ")");
  }

  std::vector<double> heat(const std::vector<int>& sources) const
  {
    const std::size_t n = n_;
    std::vector<char> comp_has(components_.empty() ? 0 : std::size_t(*std::max_element(components_.begin(), components_.end()) + 1), 0);
    // Only the sources on the frontier of the source set: inside a source
    // region the heat gradient has no meaning, and integrating it makes
    // distances come out short by about the region's radius.
    std::vector<char> is_source(n, 0);
    for(int s : sources) is_source[std::size_t(s)] = 1;
    std::vector<int> frontier;
    for(int s : sources)
    {
      comp_has[std::size_t(components_[std::size_t(s)])] = 1;
      for(auto e : CGAL::make_range(boost::out_edges(std::size_t(s), graph_)))
        if(!is_source[boost::target(e, graph_)]) { frontier.push_back(s); break; }
    }
    std::sort(frontier.begin(), frontier.end());
    frontier.erase(std::unique(frontier.begin(), frontier.end()), frontier.end());
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> d(n, inf);
    if(frontier.empty())  // the sources cover their components
    {
      for(std::size_t i = 0; i < n; ++i)
        if(comp_has[std::size_t(components_[i])]) d[i] = 0.0;
      return d;
    }
    // 1. Heat flow for one time step from the sources.
    Eigen::MatrixXd delta = Eigen::MatrixXd::Zero(Eigen::Index(n), 1), u, phi;
    for(int s : frontier) delta(s, 0) = 1.0;
    const Heat_data& H = *heat_;
    if(!H.heat_flow.solve(delta, u)) throw Solver_failure("distances: the heat method's heat-flow solve failed");
    // 2. The unit field along the heat's gradient, face by face (heat
    // values scaled to unit size first, so that tiny ones keep a direction).
    const std::vector<Triangle>& faces = H.ops.faces();
    Eigen::Matrix<double, Eigen::Dynamic, 3> field(Eigen::Index(faces.size()), 3);
    for(std::size_t f = 0; f < faces.size(); ++f)
    {
      const Triangle& t = faces[f];
      Eigen::Vector3d uf(std::abs(u(t[0], 0)), std::abs(u(t[1], 0)), std::abs(u(t[2], 0)));
      const double top = uf.maxCoeff();
      if(top > 0.0) uf /= top;
      const Eigen::Vector3d g = H.ops.hat_gradients(f) * uf;
      const double l = g.norm();
      field.row(Eigen::Index(f)) = (l > 0.0 ? Eigen::Vector3d(g / l) : Eigen::Vector3d::Zero()).transpose();
    }
    // 3. The potential whose gradient best fits the field, L phi = -Div X
    // (the field points up the heat, toward the sources).
    const Eigen::MatrixXd div = -H.ops.divergence(field);
    if(!H.poisson.solve(div, phi)) throw Solver_failure("distances: the heat method's Poisson solve failed");
    // 4. Distances: how far phi is from its nearest value at a source.
    std::vector<double> at_sources;
    at_sources.reserve(frontier.size());
    for(int s : frontier) at_sources.push_back(phi(s, 0));
    std::sort(at_sources.begin(), at_sources.end());
    for(std::size_t i = 0; i < n; ++i)
    {
      if(!comp_has[std::size_t(components_[i])]) continue;
      const double p = phi(Eigen::Index(i), 0);
      const auto above = std::lower_bound(at_sources.begin(), at_sources.end(), p);
      double best = inf;
      if(above != at_sources.end()) best = *above - p;
      if(above != at_sources.begin()) best = std::min(best, p - *(above - 1));
      d[i] = best;
    }
    for(int s : sources) d[std::size_t(s)] = 0.0;
    return d;
  }

  std::size_t n_; // vertices
  Distance_method method_;
  Graph graph_;
  std::vector<int> components_;
  // The heat method's operators, matrices and factorizations, on the heap
  // so that moving the object does not move the matrices the traits may
  // keep references to.
  struct Heat_data
  {
    using Factorization = internal::Factorization_of<SolverTraits>;
    Heat_data(const Point_matrix& X, const std::vector<Triangle>& F, const SolverTraits& traits)
      : ops(X, F), heat_flow(Factorization(traits)), poisson(Factorization(traits))
    {}
    Discrete_operators ops;
    Eigen::SparseMatrix<double> heat_matrix, poisson_matrix;
    Factorization heat_flow, poisson;
  };
  std::unique_ptr<Heat_data> heat_;
};

} // namespace Poisson_mesh_editing

#endif // PME_GEODESIC_DISTANCES_H
