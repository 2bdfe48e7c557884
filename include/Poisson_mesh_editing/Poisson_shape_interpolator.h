// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_POISSON_SHAPE_INTERPOLATOR_H
#define PME_POISSON_SHAPE_INTERPOLATOR_H

/// \file Poisson_shape_interpolator.h
/// Poisson shape interpolation between compatible meshes (Xu et al. 2005).

// Poisson shape interpolation (Xu et al. 2005) on the shared engine. How
// this algorithm chooses its per-face maps: each face's map from the source
// onto key shape i is split into a rotation R_i (a rotation vector r_i on a
// branch consistent with the neighbouring faces) and a stretch S_i; at
// weights w (w_0 for the source),
//     M_f = exp(sum_i w_i r_i) (w_0 I + sum_i w_i S_i)   [ * D_f(l) ]
// which for two shapes at transition state h is R^h ((1 - h) I + h S).

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/face_rotations.h>
#include <Poisson_mesh_editing/geodesic_distances.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/named_parameters.h>
#include <Poisson_mesh_editing/mesh_checks.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingInterpolation
/// What the interpolator found in its inputs. Each listed face was handled
/// deterministically (see the manual); none is an error.
struct Interpolation_report
{
  std::size_t degenerate_domain_faces = 0;  ///< zero-area domain faces (zero weight)
  std::size_t degenerate_source_faces = 0;  ///< source faces without a frame: identity map
  std::size_t collapsed_or_flipped_faces = 0; ///< faces with det H <= 0 toward some key shape
  std::size_t faces_beyond_half_turn = 0;   ///< faces rotated by more than 180 degrees (branch chosen)
  double max_rotation_angle = 0.0;          ///< largest rotation angle of a face, radians
  std::size_t components = 0;               ///< connected components of the domain
  /// The solver that ran (`Poisson_solver::solver_description()`: with the
  /// default `Automatic_solver_traits`, what it chose and why).
  std::string solver;
};

/// \ingroup PkgPoissonMeshEditingInterpolation
/// Poisson shape interpolation between key shapes with the same
/// connectivity. Construction computes the per-face polar factors and
/// factors the Poisson matrix once; every in-between is then a right-hand
/// side and a back-substitution.
///
/// Translation: by default each component's vertex-mean barycentre moves
/// like the vertex-wise linear blend (with a transition function, the blend
/// uses each vertex's own state), so a component keeps its place where its
/// state is 0. With `anchor_vertex`, that vertex moves linearly instead
/// (its component only; others keep the barycentre rule).
///
/// \tparam TriangleMesh a model of `FaceGraph` whose faces are triangles
/// \tparam SolverTraits a model of `PoissonFactorizationTraits`
template <class TriangleMesh, class SolverTraits = Default_solver_traits>
class Poisson_shape_interpolator
{
public:
  /// Vertex descriptor of the mesh type.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// `h(v, t)`: the transition state of source vertex `v` at time `t`;
  /// must be 0 at `t = 0` and 1 at `t = 1`.
  using Transition_function = std::function<double(vertex_descriptor, double)>;
  /// `progress(done, total)`, called after each batch of frames.
  using Progress_callback = std::function<void(std::size_t, std::size_t)>;

  /// Builds the interpolator from `source` to `target`.
  /// `np1` (source): `vertex_point_map`, `vertex_index_map`, `face_index_map`,
  /// `PME::parameters::anchor_vertex` (a source vertex), `PME::parameters::domain_mesh`
  /// (a pointer to a mesh read with the source's maps; default the source).
  /// `np2` (target): `vertex_point_map`, `vertex_index_map`, `face_index_map`.
  /// \throws Invalid_input if the meshes are not compatible triangle meshes,
  /// a coordinate is not finite, or the anchor is not a source vertex
  /// \throws Solver_failure if the factorization fails
  template <class NP1 = CGAL::parameters::Default_named_parameters,
            class NP2 = CGAL::parameters::Default_named_parameters>
  explicit Poisson_shape_interpolator(const TriangleMesh& source, const TriangleMesh& target,
                             const NP1& np1 = CGAL::parameters::default_values(),
                             const NP2& np2 = CGAL::parameters::default_values())
    : source_(source, np1, "source")
  {
    Indexed_mesh<TriangleMesh> tgt(target, np2, "target");
    internal::check_same_connectivity(source_, tgt);
    keys_.push_back(source_.read_points(point_map(source, np1)));
    keys_.push_back(tgt.read_points(point_map(target, np2)));
    setup(np1);
  }

  /// Builds the interpolator over several key shapes, `keys[0]` the source
  /// (paper Fig. 8), all read with the same named parameters `np` (as `np1` above).
  /// \throws Invalid_input if fewer than two keys are given or two are not compatible
  template <class NP = CGAL::parameters::Default_named_parameters>
  explicit Poisson_shape_interpolator(const std::vector<std::reference_wrapper<const TriangleMesh>>& keys,
                             const NP& np = CGAL::parameters::default_values())
    : source_(check_key_count(keys).front().get(), np, "key shape 0")
  {
    keys_.push_back(source_.read_points(point_map(keys[0].get(), np)));
    for(std::size_t i = 1; i < keys.size(); ++i)
    {
      Indexed_mesh<TriangleMesh> k(keys[i].get(), np, "key shape " + std::to_string(i));
      internal::check_same_connectivity(source_, k);
      keys_.push_back(k.read_points(point_map(keys[i].get(), np)));
    }
    setup(np);
  }

  /// Sets the transition-state function (default: `h(v, t) = t`, global
  /// morphing). `h = t` on a region and 0 elsewhere morphs the region only
  /// (local morphing: at `t = 1` the region has the target's shape, the
  /// rest the source's). Values must lie in [0, 1] and be 0 at `t = 0`;
  /// for the end-point property at `t = 1`, `h(v, 1) = 1` everywhere.
  /// Two key shapes only; an empty function restores the default.
  /// \throws Invalid_input if `h(v, 0) != 0` for a vertex (named), or with
  /// more than two keys; a value outside [0, 1] met later throws then.
  void set_transition_function(Transition_function h)
  {
    if(keys_.size() != 2)
      throw Invalid_input("set_transition_function: only for two key shapes (use weights for more)");
    if(h)
      for(std::size_t i = 0; i < source_.number_of_vertices(); ++i)
      {
        const double a = h(source_.vertex(i), 0.0);
        if(a != 0.0)
          throw Invalid_input("set_transition_function: h(vertex " + std::to_string(i) + ", 0) = " +
                              std::to_string(a) + "; it must be 0");
      }
    transition_ = std::move(h);
  }

  /// Blends a deformation into the morph (paper 4.3): `edited_source` is
  /// an edited copy of the source (same connectivity); each face's map is
  /// composed with `D_f(l) = R_D^l ((1 - l) I + l S_D)`, `l = weight` in [0, 1].
  /// \throws Invalid_input on incompatible connectivity or a weight out of range
  template <class NP = CGAL::parameters::Default_named_parameters>
  void set_deformation(const TriangleMesh& edited_source, double weight,
                       const NP& np = CGAL::parameters::default_values())
  {
    if(!(weight >= 0.0 && weight <= 1.0))
      throw Invalid_input("set_deformation: the weight must be in [0, 1], got " + internal::number_text(weight));
    Indexed_mesh<TriangleMesh> e(edited_source, np, "edited source");
    internal::check_same_connectivity(source_, e);
    Face_polar_factors d = face_polar_factors(keys_[0], e.read_points(point_map(edited_source, np)),
                                              source_.triangles(), adjacency_);
    deformation_.resize(d.rotation.size());
    for(std::size_t f = 0; f < deformation_.size(); ++f)
      deformation_[f] = rotation_power(d.rotation[f], weight) *
                        ((1.0 - weight) * Eigen::Matrix3d::Identity() + weight * d.stretch[f]);
  }

  /// Removes a blended deformation.
  void clear_deformation() { deformation_.clear(); }

  /// The in-between shape at time `t` in [0, 1], one row per vertex index.
  /// \throws Invalid_input if `t` is out of range
  Point_matrix compute(double t) const
  {
    Eigen::MatrixXd rhs, x;
    frame_system(t, rhs, x);
    solver_->solve(rhs, x);
    return x;
  }

  /// The Poisson system of the frame at time `t`: the divergence
  /// right-hand side `rhs` and the Dirichlet and barycentre values `x`
  /// (`n x 3` each), as `solver().solve(rhs, x)` takes them.
  void frame_system(double t, Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) const
  {
    check_time(t);
    rhs = Eigen::MatrixXd::Zero(Eigen::Index(n()), 3);
    x.resize(Eigen::Index(n()), 3);
    add_frame(t, rhs, x, 0);
  }

  /// Writes the in-between at time `t` into `output`, a mesh compatible with
  /// the source, through `np`'s `vertex_point_map` (and index maps).
  /// \throws Invalid_input if `t` is out of range or `output` is not compatible;
  /// `output` is then unchanged
  template <class OutputMesh, class NP = CGAL::parameters::Default_named_parameters>
  void write(double t, OutputMesh& output, const NP& np = CGAL::parameters::default_values()) const
  {
    Indexed_mesh<OutputMesh> out(output, np, "output");
    internal::check_same_connectivity(source_, out);
    const Point_matrix X = compute(t);
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    auto vpm = vertex_point_map_of(output, np);
    out.write_points(X, vpm, point_construction_of<decltype(vpm)>(np));
  }

  /// Writes the in-between at time `t` through `vpm`, a writable property
  /// map keyed by the source's vertex descriptors.
  template <class VertexPointMap>
  void write_to_point_map(double t, VertexPointMap vpm) const
  {
    source_.write_points(compute(t), vpm);
  }

  /// The shape at key-shape weights `w` (one per key shape, `w[0]` the
  /// source; non-negative, summing to 1). With two keys, `{1 - t, t}` is
  /// `compute(t)` exactly. Rotations are blended as rotation vectors on
  /// consistent branches (order independent), stretches linearly.
  /// \throws Invalid_input on a wrong count, a negative weight or a sum other than 1
  Point_matrix compute_weights(const std::vector<double>& w) const
  {
    check_weights(w);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(n()), 3), x(Eigen::Index(n()), 3);
    const auto global = [&](std::size_t i) { return w[i]; };
    add_weighted_frame([&](std::size_t) { return global; }, [&](std::size_t) { return global; }, rhs, x, 0);
    solver_->solve(rhs, x);
    return x;
  }

  /// Many frames, reusing the factorization and solving `batch` frames per
  /// back-substitution: calls `frame(i, X)` for `times[i]` in order, and
  /// `progress(done, total)` after each batch.
  /// \throws Invalid_input if a time is out of range (before any frame is made)
  template <class FrameConsumer>
  void compute_sequence(const std::vector<double>& times, FrameConsumer&& frame,
                            const Progress_callback& progress = Progress_callback(), std::size_t batch = 1) const
  {
    for(double t : times) check_time(t);
    batch = std::max<std::size_t>(1, batch);
    // Buffers live across batches (the solve's too): fresh large
    // allocations page-fault on every frame, which costs as much as the
    // solve on a 1M-vertex mesh.
    Eigen::MatrixXd rhs, x;
    Point_matrix X;
    typename Poisson_solver<SolverTraits>::Solve_buffers buffers;
    for(std::size_t start = 0; start < times.size(); start += batch)
    {
      const std::size_t m = std::min(batch, times.size() - start);
      rhs.setZero(Eigen::Index(n()), Eigen::Index(3 * m));
      x.resize(Eigen::Index(n()), Eigen::Index(3 * m));
      for(std::size_t j = 0; j < m; ++j) add_frame(times[start + j], rhs, x, Eigen::Index(3 * j));
      solver_->solve(rhs, x, buffers);
      for(std::size_t j = 0; j < m; ++j)
      {
        X = x.middleCols(Eigen::Index(3 * j), 3);
        frame(start + j, static_cast<const Point_matrix&>(X));
      }
      if(progress) progress(start + m, times.size());
    }
  }

  /// Faces of `X` (a shape at time `t`) whose normal points more than 90
  /// degrees away from the normal the guidance asked for at `t`.
  std::size_t count_flipped_faces(const Point_matrix& X, double t) const
  {
    check_time(t);
    const std::vector<Eigen::Vector3d> n0 = face_normals(keys_[0], source_.triangles());
    std::vector<Eigen::Vector3d> expected(n0.size());
    const std::vector<double> hv = vertex_states(t);
    for(std::size_t f = 0; f < n0.size(); ++f)
    {
      expected[f] = (map_of_face(f, two_key_weights(face_state(hv, f, t))) * n0[f]).normalized();
    }
    return Poisson_mesh_editing::count_flipped_faces(X, source_.triangles(), expected);
  }

  /// What was found in the inputs.
  const Interpolation_report& report() const { return report_; }
  /// The key shapes as read, one row per vertex index.
  const std::vector<Point_matrix>& key_shapes() const { return keys_; }
  /// The triangles, by face index.
  const std::vector<Triangle>& triangles() const { return source_.triangles(); }
  /// The Poisson solver (for the bare back-substitution in benchmarks).
  const Poisson_solver<SolverTraits>& solver() const { return *solver_; }
  /// The operators on the domain mesh.
  const Discrete_operators& operators() const { return *ops_; }

private:
  template <class Mesh, class NP>
  static auto point_map(const Mesh& m, const NP& np)
  {
    return const_vertex_point_map_of(m, np);
  }

  static const std::vector<std::reference_wrapper<const TriangleMesh>>&
  check_key_count(const std::vector<std::reference_wrapper<const TriangleMesh>>& keys)
  {
    if(keys.size() < 2)
      throw Invalid_input("Poisson_shape_interpolator: at least two key shapes are needed, got " +
                          std::to_string(keys.size()));
    return keys;
  }

  template <class NP>
  void setup(const NP& np)
  {
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::is_default_parameter;
    const std::vector<Triangle>& tris = source_.triangles();
    adjacency_ = internal::face_adjacency_lists(tris);
    for(std::size_t i = 1; i < keys_.size(); ++i)
    {
      Face_polar_factors pf = face_polar_factors(keys_[0], keys_[i], tris, adjacency_);
      report_.degenerate_source_faces = std::max(report_.degenerate_source_faces, pf.degenerate_source.size());
      report_.collapsed_or_flipped_faces = std::max(report_.collapsed_or_flipped_faces, pf.collapsed_or_flipped.size());
      report_.faces_beyond_half_turn = std::max(report_.faces_beyond_half_turn, pf.beyond_half_turn);
      report_.max_rotation_angle = std::max(report_.max_rotation_angle, pf.max_angle);
      rotations_.push_back(std::move(pf.rotation));
      stretches_.push_back(std::move(pf.stretch));
    }

    Point_matrix domain_points = keys_[0];
    bool own_domain = true; // the first key shape is the domain
    auto domain = get_parameter(np, internal_np::domain_mesh);
    if constexpr(!std::is_same<decltype(domain), CGAL::internal_np::Param_not_found>::value)
    {
      const TriangleMesh& dm = *domain;
      Indexed_mesh<TriangleMesh> d(dm, np, "domain");
      internal::check_same_connectivity(source_, d);
      domain_points = d.read_points(point_map(dm, np));
      own_domain = false;
    }
    ops_ = std::make_unique<Discrete_operators>(domain_points, tris);
    guidance_ = own_domain ? std::make_unique<Face_map_guidance>(*ops_)
                           : std::make_unique<Face_map_guidance>(*ops_, keys_[0]);
    report_.degenerate_domain_faces = ops_->degenerate_faces().size();
    report_.components = ops_->number_of_components();

    std::vector<bool> constrained(n(), false);
    auto anchor = get_parameter(np, internal_np::anchor_vertex);
    if constexpr(!std::is_same<decltype(anchor), CGAL::internal_np::Param_not_found>::value)
    {
      const vertex_descriptor a = anchor;
      const auto& vs = source_.vertex_list();
      const auto it = std::find(vs.begin(), vs.end(), a);
      if(it == vs.end()) throw Invalid_input("anchor_vertex: not a vertex of the source mesh");
      constrained[std::size_t(it - vs.begin())] = true;
    }
    solver_ = std::make_unique<Poisson_solver<SolverTraits>>(*ops_, constrained, internal::solver_traits_from<SolverTraits>(np));
    report_.solver = solver_->solver_description();
  }

  std::size_t n() const { return source_.number_of_vertices(); }

  static void check_time(double t)
  {
    if(!(t >= 0.0 && t <= 1.0)) throw Invalid_input("interpolation time must be in [0, 1], got " + internal::number_text(t));
  }

  void check_weights(const std::vector<double>& w) const
  {
    if(w.size() != keys_.size())
      throw Invalid_input("compute_weights: " + std::to_string(w.size()) + " weights for " +
                          std::to_string(keys_.size()) + " key shapes");
    double s = 0.0;
    for(std::size_t i = 0; i < w.size(); ++i)
    {
      if(!(w[i] >= 0.0)) throw Invalid_input("compute_weights: weight " + std::to_string(i) + " is negative or NaN");
      s += w[i];
    }
    if(std::abs(s - 1.0) > 1e-9) throw Invalid_input("compute_weights: the weights sum to " + std::to_string(s) + ", not 1");
  }

  // Per-vertex transition states at time t (empty: constant t).
  std::vector<double> vertex_states(double t) const
  {
    std::vector<double> h;
    if(!transition_) return h;
    h.resize(n());
    for(std::size_t i = 0; i < n(); ++i)
    {
      h[i] = transition_(source_.vertex(i), t);
      if(!(h[i] >= 0.0 && h[i] <= 1.0))
        throw Invalid_input("transition function: h(vertex " + std::to_string(i) + ", " + internal::number_text(t) +
                            ") = " + internal::number_text(h[i]) + " is not in [0, 1]");
    }
    return h;
  }

  double face_state(const std::vector<double>& hv, std::size_t f, double t) const
  {
    if(hv.empty()) return t;
    const Triangle& tri = source_.triangles()[f];
    return (hv[std::size_t(tri[0])] + hv[std::size_t(tri[1])] + hv[std::size_t(tri[2])]) / 3.0;
  }

  // The key weights (1 - h, h) of two key shapes at state h.
  static auto two_key_weights(double h)
  {
    return [h](std::size_t i) { return i == 0 ? 1.0 - h : h; };
  }

  // M_f at key weights w(i): exp(sum_i w_i r_i) (w_0 I + sum_i w_i S_i) [D_f].
  template <class Weights>
  Eigen::Matrix3d map_of_face(std::size_t f, const Weights& w) const
  {
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    Eigen::Matrix3d S = w(0) * Eigen::Matrix3d::Identity();
    for(std::size_t i = 1; i < keys_.size(); ++i)
    {
      const double wi = w(i);
      r += wi * rotations_[i - 1][f];
      S += wi * stretches_[i - 1][f];
    }
    Eigen::Matrix3d M = rotation_from_vector(r) * S;
    if(!deformation_.empty()) M = M * deformation_[f];
    return M;
  }

  // Adds one frame's right-hand side and Dirichlet/barycentre values in
  // columns col .. col + 2. face_weights(f) and vertex_weights(v) return the
  // key weights (a callable of the key index) at face f and vertex v.
  template <class FaceWeights, class VertexWeights>
  void add_weighted_frame(const FaceWeights& face_weights, const VertexWeights& vertex_weights,
                          Eigen::MatrixXd& rhs, Eigen::MatrixXd& x, Eigen::Index col) const
  {
    for(std::size_t v = 0; v < n(); ++v)
    {
      const auto w = vertex_weights(v);
      Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
      for(std::size_t i = 0; i < keys_.size(); ++i) p += w(i) * keys_[i].row(Eigen::Index(v));
      x.block<1, 3>(Eigen::Index(v), col) = p;
    }
    guidance_->add_divergence([&](std::size_t f) { return map_of_face(f, face_weights(f)); }, rhs, col);
  }

  void add_frame(double t, Eigen::MatrixXd& rhs, Eigen::MatrixXd& x, Eigen::Index col) const
  {
    if(keys_.size() != 2)
      throw Invalid_input("interpolation by time needs two key shapes; use compute_weights()");
    const std::vector<double> hv = vertex_states(t);
    add_weighted_frame([&](std::size_t f) { return two_key_weights(face_state(hv, f, t)); },
                       [&](std::size_t v) { return two_key_weights(hv.empty() ? t : hv[v]); }, rhs, x, col);
  }

  Indexed_mesh<TriangleMesh> source_;
  std::vector<Point_matrix> keys_;
  internal::Flat_lists adjacency_;
  std::vector<std::vector<Eigen::Vector3d>> rotations_; // per key shape 1.., per face
  std::vector<std::vector<Eigen::Matrix3d>> stretches_;
  std::vector<Eigen::Matrix3d> deformation_;            // D_f(l), empty when none
  Transition_function transition_;
  std::unique_ptr<Discrete_operators> ops_;
  std::unique_ptr<Face_map_guidance> guidance_;
  std::unique_ptr<Poisson_solver<SolverTraits>> solver_;
  Interpolation_report report_;
};

/// \ingroup PkgPoissonMeshEditingInterpolation
/// One in-between of `source` and `target` at time `t`, written into
/// `output` (of any `FaceGraph` type, compatible with both: a copy of the
/// source, say, or the source itself) through `np_out`'s `vertex_point_map`
/// (default: the output's internal point map). `np1`, `np2` as for
/// `Poisson_shape_interpolator`; `np1`'s `sparse_linear_solver` chooses the
/// factorization.
/// \throws Invalid_input, Solver_failure as the class; `output` is then unchanged
template <class TriangleMesh, class OutputMesh, class NP1 = CGAL::parameters::Default_named_parameters,
          class NP2 = CGAL::parameters::Default_named_parameters,
          class NPOut = CGAL::parameters::Default_named_parameters>
Interpolation_report interpolate_shapes(const TriangleMesh& source, const TriangleMesh& target, double t,
                                        OutputMesh& output, const NP1& np1 = CGAL::parameters::default_values(),
                                        const NP2& np2 = CGAL::parameters::default_values(),
                                        const NPOut& np_out = CGAL::parameters::default_values())
{
  const Poisson_shape_interpolator<TriangleMesh, internal::Solver_traits_of<NP1, Default_solver_traits>> interpolator(
    source, target, np1, np2);
  interpolator.write(t, output, np_out);
  return interpolator.report();
}

/// \ingroup PkgPoissonMeshEditingInterpolation
/// A transition function for local morphing from a region of the source
/// (the CGAL Lab plugin's "region only" morph): `h(v, t) = t` on
/// the vertices of `region`, `t * (1 + cos(pi d / width)) / 2` at distance
/// `d < width` from it along the source's edges, 0 beyond, so the region
/// reaches the target's shape at `t = 1`, the rest keeps the source's and
/// the seam between them does not crease. Give it to
/// `Poisson_shape_interpolator::set_transition_function()`.
/// `np`: the source's `vertex_point_map`, `vertex_index_map`, `face_index_map`.
/// \throws Invalid_input if `region` is empty or names a vertex that is not
///   the source's, or `width` is not positive and finite
template <class TriangleMesh, class VertexRange, class NP = CGAL::parameters::Default_named_parameters>
std::function<double(typename boost::graph_traits<TriangleMesh>::vertex_descriptor, double)>
region_transition(const TriangleMesh& source, const VertexRange& region, double width,
                  const NP& np = CGAL::parameters::default_values())
{
  if(!(width > 0.0 && std::isfinite(width)))
    throw Invalid_input("region_transition: the width " + internal::number_text(width) + " is not positive");
  auto mesh = std::make_shared<const Indexed_mesh<TriangleMesh>>(source, np, "source");
  std::vector<int> sources;
  for(const auto v : region) sources.push_back(int(mesh->index(v)));
  if(sources.empty()) throw Invalid_input("region_transition: the region has no vertex");
  const Vertex_distances distances(mesh->read_points(const_vertex_point_map_of(source, np)), mesh->triangles());
  std::vector<double> d = distances.from(sources);
  for(double& x : d) x = x >= width ? 0.0 : 0.5 + 0.5 * std::cos(M_PI * x / width);  // also infinity -> 0
  return [mesh, ramp = std::move(d)](typename boost::graph_traits<TriangleMesh>::vertex_descriptor v, double t) {
    return t * ramp[mesh->index(v)];
  };
}

} // namespace Poisson_mesh_editing

#endif // PME_POISSON_SHAPE_INTERPOLATOR_H
