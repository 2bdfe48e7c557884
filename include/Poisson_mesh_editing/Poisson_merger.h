// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_POISSON_MERGER_H
#define PME_POISSON_MERGER_H

/// \file Poisson_merger.h
/// Merging two meshes at open boundaries (Yu et al. 2004, 4.2).

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/filter_settings.h>
#include <Poisson_mesh_editing/internal/filtering/Normal_filter_core.h>
#include <Poisson_mesh_editing/internal/merging/Merge_data.h>
#include <Poisson_mesh_editing/internal/merging/correspondence.h>
#include <Poisson_mesh_editing/internal/merging/seam_fields.h>
#include <Poisson_mesh_editing/internal/merging/stitching.h>
#include <Poisson_mesh_editing/named_parameters.h>
#include <Poisson_mesh_editing/internal/merging/unfolding.h>
#include <Poisson_mesh_editing/merge_settings.h>
#include <Poisson_mesh_editing/normal_filters/Bilateral_normal_filter.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

namespace internal {

// Empties a mesh and keeps its property maps (Surface_mesh's clear()
// removes those a user added; its clear_without_removing_property_maps()
// does not); any other FaceGraph by CGAL::clear().
template <class Mesh>
auto clear_keeping_property_maps_impl(Mesh& m, int) -> decltype(m.clear_without_removing_property_maps(), void())
{
  m.clear_without_removing_property_maps();
}
template <class Mesh>
void clear_keeping_property_maps_impl(Mesh& m, long)
{
  CGAL::clear(m);
}
template <class Mesh>
void clear_keeping_property_maps(Mesh& m)
{
  clear_keeping_property_maps_impl(m, 0);
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingMerging
/// Merges two triangle meshes at open boundaries (Yu et al. 2004, 4.2):
/// the correspondence and the stitched connectivity are made once by the
/// constructor; `compute()` places the seam (by the weight), turns each
/// part's seam frames to the seam's, propagates the changes into both
/// parts, and solves one Poisson system over the whole, then unfolds any
/// face the solve left facing against its map. The factorization depends
/// only on the connectivity, so trying other weights costs a propagation
/// and a back-substitution each; only a weight at which the placed seam
/// turns back on itself (very different jagged borders) changes the
/// stitching near the turn and costs a factorization of its own.
///
/// The result is one manifold mesh: A's faces, B's faces, and along the
/// seam the faces of the two boundaries split at the other boundary's
/// vertices (no duplicate seam vertices). The seam vertices are held at
/// `(1 - w) a(t) + w b(t)` (after a cut, `b` is the curve where A's border
/// landed on B); every other vertex is solved for.
///
/// \tparam SolverTraits a model of `PoissonFactorizationTraits`
template <class SolverTraits = Default_solver_traits>
class Poisson_merger
{
public:
  /// Reads the meshes and builds the merged connectivity. `a_border` /
  /// `b_border` name a halfedge on the chosen border of each mesh (either
  /// direction); `null_halfedge()` picks the mesh's only border. With
  /// `Projection` or `Cylindrical_mapping` boundary B is made by the cut and
  /// `b_border` is ignored. Named parameters, in CGAL's form: `np_a` has
  /// the settings, `PME::parameters::merge_settings(s)` (default
  /// `Merge_settings()`, checked), `sparse_linear_solver` and mesh A's
  /// `vertex_point_map`, `vertex_index_map`, `face_index_map`; `np_b`
  /// mesh B's maps.
  /// \throws Invalid_input (naming the mesh and the element) on a
  ///   non-triangle face, a non-finite coordinate, a mesh with no border or
  ///   several and none chosen, a halfedge not on a border, a non-manifold
  ///   border, a part not connected to its border, a key pair not on the
  ///   boundaries or out of order, an orientation mismatch with
  ///   `reorient = false`, a line that misses mesh B, a cut that does not
  ///   separate, or a setting out of range.
  template <class MeshA, class MeshB, class NPA = CGAL::parameters::Default_named_parameters,
            class NPB = CGAL::parameters::Default_named_parameters,
            std::enable_if_t<!std::is_same_v<NPA, Merge_settings>, int> = 0>
  Poisson_merger(const MeshA& a, typename boost::graph_traits<MeshA>::halfedge_descriptor a_border, const MeshB& b,
                 typename boost::graph_traits<MeshB>::halfedge_descriptor b_border,
                 const NPA& np_a = CGAL::parameters::default_values(),
                 const NPB& np_b = CGAL::parameters::default_values())
    : traits_(internal::solver_traits_from<SolverTraits>(np_a))
  {
    const Merge_settings settings =
      CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np_a, internal_np::merge_settings), Merge_settings());
    internal::check_merge_settings(settings);
    settings_ = settings;
    m_.settings = settings;
    int ua = -1, va = -1, ub = -1, vb = -1;
    read_part(a, a_border, np_a, "mesh A", m_.A, ua, va);
    read_part(b, b_border, np_b, "mesh B", m_.B, ub, vb);
    // The borders checked in the caller's numbering (so that errors name
    // the caller's vertices), then both parts numbered by position: the
    // result does not depend on the caller's numbering.
    internal::choose_border(m_.A, ua, va);
    if(!cutting(settings)) internal::choose_border(m_.B, ub, vb);
    for(int side = 0; side < 2; ++side)
    {
      input_index_[side] = internal::number_by_position(side == 0 ? m_.A : m_.B);
      for(int* v : side == 0 ? std::array<int*, 2>{&ua, &va} : std::array<int*, 2>{&ub, &vb})
        if(*v >= 0) *v = input_index_[side][std::size_t(*v)];
    }
    normalize();
    build(ua, va, ub, vb);
  }

  /// Not a constructor: settings are a named parameter of `np_a`. A call
  /// `Poisson_merger(a, ha, b, hb, settings)` fails to compile with one
  /// message naming the form to use, `Poisson_merger(a, ha, b, hb,
  /// PME::parameters::merge_settings(settings))`.
  template <class MeshA, class MeshB, class NPA = CGAL::parameters::Default_named_parameters,
            class NPB = CGAL::parameters::Default_named_parameters>
  Poisson_merger(const MeshA& a, typename boost::graph_traits<MeshA>::halfedge_descriptor a_border, const MeshB& b,
                 typename boost::graph_traits<MeshB>::halfedge_descriptor b_border, const Merge_settings&,
                 const NPA& = CGAL::parameters::default_values(), const NPB& = CGAL::parameters::default_values())
    : Poisson_merger(a, a_border, b, b_border)
  {
    static_assert(!std::is_same_v<NPA, NPA>, "Poisson_merger(a, ha, b, hb, settings): the settings are a named "
                                             "parameter, Poisson_merger(a, ha, b, hb, PME::parameters::merge_settings(settings))");
  }

  Poisson_merger(const Poisson_merger&) = delete;
  Poisson_merger& operator=(const Poisson_merger&) = delete;

  /// Sets the seam weight (0: on boundary A, 1: on boundary B).
  /// \throws Invalid_input if `w` is not in [0, 1]
  void set_weight(double w)
  {
    if(!(w >= 0.0 && w <= 1.0)) throw Invalid_input("merge: the weight must be in [0, 1], got " + std::to_string(w));
    m_.weight = w;
  }
  /// The seam weight in use.
  double weight() const { return m_.weight; }

  /// The merged positions (one row per vertex of `triangles()`), writing
  /// nothing; updates `report()` (folded, unfolded and smoothed faces,
  /// seam ears, the weight). The factorization was made by the
  /// constructor: a call costs the propagation and one back-substitution
  /// (plus the unfolding and the seam smoothing), and a factorization
  /// where the placed seam turns back (`Merge_report::seam_ears`).
  /// \throws Solver_failure if a solve fails
  Point_matrix compute()
  {
    Eigen::MatrixXd x0 = Eigen::MatrixXd::Zero(Eigen::Index(m_.n), 3);
    const std::size_t S = m_.seam.size();
    for(std::size_t s = 0; s < S; ++s)
      x0.row(Eigen::Index(s)) = ((1.0 - m_.weight) * m_.seam[s].rest[0] + m_.weight * m_.seam[s].on_b).transpose();
    for(std::size_t v = S; v < m_.n; ++v) x0.row(Eigen::Index(v)) = m_.rest_guess.row(Eigen::Index(v));
    use(base_);
    Eigen::MatrixXd x = x0;
    internal::Unfolding_outcome u = solve(base_, x);
    m_.report.seam_ears = 0;
    // Where the placed seam turns back on itself (very different jagged
    // borders), a face on it folds whatever its free corner does: ears of
    // that part take the turn, for this weight (a factorization of its own).
    for(int round = 0; round < 3 && m_.settings.unfold && u.folded_after > 0; ++round)
    {
      const std::size_t ears = internal::add_turn_ears(m_, x, u.folded, facing_);
      if(ears == 0) break;
      m_.report.seam_ears += ears;
      variant_ = std::make_unique<System>();
      make_system(*variant_);
      current_ = variant_.get(); // m_ holds its faces already
      x = x0;
      const std::size_t before = u.folded_before;
      u = solve(*variant_, x);
      u.folded_before = before;
    }
    m_.report.folded_before_unfolding = u.folded_before;
    m_.report.flipped_faces = u.folded_after;
    m_.report.unfolded_vertices = u.moved;
    Point_matrix X = x;
    if(m_.settings.seam_smoothing_rings > 0) X = smooth_seam(X);
    m_.report.weight = m_.weight;
    return placed(X);
  }

  /// Computes the merge and writes it into `out` (emptied first, its
  /// property maps kept), a model of `MutableFaceGraph`, through the named
  /// parameter `vertex_point_map` of `np_out` (default: its internal point
  /// map; a property map of `out` itself may be given). On failure `out`
  /// is left as it was.
  template <class OutputMesh, class NPOut = CGAL::parameters::Default_named_parameters>
  Merge_report write(OutputMesh& out, const NPOut& np_out = CGAL::parameters::default_values())
  {
    const Point_matrix X = compute();
    // vertices on no face (the middle of a removed pocket) are dropped
    std::vector<long> id(m_.n, -1);
    for(const Triangle& t : m_.faces)
      for(int c = 0; c < 3; ++c) id[std::size_t(t[c])] = 0;
    std::vector<Eigen::Vector3d> points;
    points.reserve(m_.n);
    for(std::size_t v = 0; v < m_.n; ++v)
      if(id[v] == 0)
      {
        id[v] = long(points.size());
        points.push_back(X.row(Eigen::Index(v)).transpose());
      }
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(m_.faces.size());
    for(const Triangle& t : m_.faces)
      polygons.push_back({std::size_t(id[std::size_t(t[0])]), std::size_t(id[std::size_t(t[1])]),
                          std::size_t(id[std::size_t(t[2])])});
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
      throw Invalid_input("merge: the stitched faces do not form a manifold mesh (please report this)");
    // Built in `out` itself, emptied with its property maps kept, so that a
    // point map of `out` given in `np_out` stays valid.
    internal::clear_keeping_property_maps(out);
    using GT = boost::graph_traits<OutputMesh>;
    std::vector<typename GT::vertex_descriptor> vs;
    vs.reserve(points.size());
    for(std::size_t v = 0; v < points.size(); ++v) vs.push_back(add_vertex(out));
    for(const std::vector<std::size_t>& p : polygons)
      CGAL::Euler::add_face(std::vector<typename GT::vertex_descriptor>{vs[p[0]], vs[p[1]], vs[p[2]]}, out);
    auto vpm = vertex_point_map_of(out, np_out);
    const auto construct = point_construction_of<decltype(vpm)>(np_out);
    for(std::size_t v = 0; v < points.size(); ++v)
      put(vpm, vs[v], construct(points[v].x(), points[v].y(), points[v].z()));
    return report();
  }

  /// The merged triangles (seam vertices first: `0 .. seam_vertices - 1`).
  /// A seam vertex may be on no face (see `Merge_report::pockets_removed`);
  /// `write()` leaves such vertices out, so its vertex numbering can differ.
  /// The stitching of the last `compute()` (its seam ears; the same
  /// vertices and number of faces at every weight).
  const std::vector<Triangle>& triangles() const { return m_.faces; }
  /// 0 for a face from mesh A, 1 from mesh B.
  const std::vector<int>& face_parts() const { return m_.face_part; }
  /// The merged vertex of vertex `v` of mesh A (`part` 0, input indices) or
  /// of mesh B after any cut (`part` 1); -1 if the cut removed it.
  int merged_vertex(int part, std::size_t v) const
  {
    const std::size_t w = std::size_t(input_index_[part != 0].at(v));
    return part == 0 ? m_.map[0].at(w) : b_input_map(w);
  }
  /// Rest positions of the merged vertices in their own part (for a seam
  /// vertex, on boundary A), one row per vertex.
  Point_matrix rest_points() const { return placed(m_.rest_guess); }
  /// The seam's vertices' positions on boundary A (`part` 0) or B (1).
  Point_matrix seam_points(int part) const
  {
    Point_matrix P(Eigen::Index(m_.seam.size()), 3);
    for(std::size_t s = 0; s < m_.seam.size(); ++s) P.row(Eigen::Index(s)) = m_.seam[s].rest[part != 0].transpose();
    return placed(P);
  }
  /// What the construction and the last `compute()` did (lengths in mesh units).
  Merge_report report() const
  {
    Merge_report r = m_.report;
    r.max_seam_gap *= unit_;
    return r;
  }
  /// The settings in use.
  const Merge_settings& settings() const { return settings_; }

private:
  template <class Mesh, class NP>
  static void read_part(const Mesh& m, typename boost::graph_traits<Mesh>::halfedge_descriptor h, const NP& np,
                        const std::string& name, internal::Merge_part& part, int& u, int& v)
  {
    Indexed_mesh<Mesh> im(m, np, name);
    auto vpm = const_vertex_point_map_of(m, np);
    part.name = name;
    part.X = im.read_points(vpm);
    part.F = im.triangles();
    if(part.F.empty()) throw Invalid_input(name + ": no face");
    if(h != boost::graph_traits<Mesh>::null_halfedge())
    {
      u = int(im.index(source(h, m)));
      v = int(im.index(target(h, m)));
    }
  }

  // The merge runs on both parts moved to their common bounding box's
  // centre and divided by its diagonal: every tolerance of the
  // correspondence, the cut, the stitching and the unfolding then sees the
  // same numbers (to rounding) at any scale and position, and the results
  // are the normalized ones placed back.
  void normalize()
  {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for(const internal::Merge_part* p : {&m_.A, &m_.B})
      for(Eigen::Index i = 0; i < p->X.rows(); ++i)
      {
        lo = lo.cwiseMin(p->X.row(i).transpose());
        hi = hi.cwiseMax(p->X.row(i).transpose());
      }
    const double diagonal = (hi - lo).norm();
    if(!(diagonal > 0.0) || !std::isfinite(diagonal)) return;
    origin_ = 0.5 * (lo + hi);
    unit_ = diagonal;
    for(internal::Merge_part* p : {&m_.A, &m_.B})
      p->X = ((p->X.rowwise() - origin_.transpose()) / unit_).eval();
    m_.settings.axis_point = (m_.settings.axis_point - origin_) / unit_;
    Propagation_settings& prop = m_.settings.propagation;
    if(prop.influence_radius > 0.0 && std::isfinite(prop.influence_radius)) prop.influence_radius /= unit_;
    if(prop.sigma_d > 0.0) prop.sigma_d /= unit_;
  }

  // Positions of the normalized merge in mesh units.
  Point_matrix placed(const Point_matrix& X) const
  {
    return ((X * unit_).rowwise() + origin_.transpose()).eval();
  }

  // Mesh B's vertex v (numbered by position) in the merged mesh.
  int b_input_map(std::size_t v) const
  {
    const int w = m_.b_cut_index.empty() ? int(v) : m_.b_cut_index.at(v);
    return w < 0 ? -1 : m_.map[1].at(std::size_t(w));
  }

  static bool cutting(const Merge_settings& s)
  {
    return s.correspondence == Seam_correspondence::Projection ||
           s.correspondence == Seam_correspondence::Cylindrical_mapping;
  }

  void build(int ua, int va, int ub, int vb)
  {
    m_.LA = internal::choose_border(m_.A, ua, va);
    if(const int w = internal::vertex_outside_component(m_.A, m_.LA.front()); w >= 0)
      throw Invalid_input("mesh A: vertex " + std::to_string(m_.A.user(w)) + " is not connected to the chosen border");
    m_.report.boundary_a_vertices = m_.LA.size();
    const bool cutting = Poisson_merger::cutting(m_.settings);
    m_.weight = m_.settings.weight >= 0.0 ? m_.settings.weight : (cutting ? 1.0 : 0.5);

    std::vector<std::pair<int, int>> keys; // (vertex of A, vertex of B)
    if(cutting) keys = internal::cut_b(m_);
    else if(m_.settings.correspondence == Seam_correspondence::Key_pairs)
      for(const auto& k : m_.settings.key_pairs)
      {
        if(k.first >= std::size_t(m_.A.X.rows()))
          throw Invalid_input("key pairs: vertex " + std::to_string(k.first) + " is not a vertex of mesh A");
        if(k.second >= std::size_t(m_.B.X.rows()))
          throw Invalid_input("key pairs: vertex " + std::to_string(k.second) + " is not a vertex of mesh B");
        keys.emplace_back(input_index_[0][k.first], input_index_[1][k.second]);
      }
    const std::vector<int> LB =
      cutting ? internal::border_through(m_.B, keys.front().second) : internal::choose_border(m_.B, ub, vb);
    if(const int w = internal::vertex_outside_component(m_.B, LB.front()); w >= 0)
      throw Invalid_input("mesh B: vertex " + std::to_string(m_.B.user(w)) + " is not connected to the chosen border");
    m_.report.boundary_b_vertices = LB.size();
    if(m_.LA.size() < 3 || LB.size() < 3) throw Invalid_input("merge: a boundary has fewer than 3 vertices");

    internal::correspond(m_, keys, LB);
    internal::build_seam(m_);
    internal::stitch(m_);
    if(m_.faces.empty())
      throw Invalid_input("merge: the stitched mesh has no face (each mesh is no more than its boundary); "
                          "nothing to merge");
    fields_.build(m_, traits_);
    // The matrix depends only on the connectivity: factored once, here.
    make_system(base_);
    m_.report.solver = base_.solver->solver_description();
  }

  // One connectivity of the merged mesh and what is built on it.
  struct System
  {
    std::vector<int> face_part; // (the faces are ops->faces())
    std::vector<Eigen::Matrix3d> corners;
    std::unique_ptr<Discrete_operators> ops;
    std::unique_ptr<Face_map_guidance> guidance;
    std::unique_ptr<Poisson_solver<SolverTraits>> solver;
    std::unique_ptr<internal::Unfolding<>> unfolding;
    std::vector<std::vector<int>> neighbours; // faces across each face's edges (built on first need)
  };

  // The system of the current faces of m_ (factored).
  void make_system(System& sys)
  {
    sys.face_part = m_.face_part;
    sys.corners = m_.corners;
    sys.ops = std::make_unique<Discrete_operators>(m_.n, m_.faces, m_.corners);
    sys.guidance = std::make_unique<Face_map_guidance>(*sys.ops); // the corners are the domain
    std::vector<bool> constrained(m_.n, false);
    for(std::size_t s = 0; s < m_.seam.size(); ++s) constrained[s] = true;
    sys.solver = std::make_unique<Poisson_solver<SolverTraits>>(*sys.ops, constrained, traits_);
    sys.unfolding = std::make_unique<internal::Unfolding<>>(m_.n, sys.ops->faces(), constrained);
    ++m_.report.factorizations;
  }

  // The faces of `sys` become the merged mesh's.
  void use(const System& sys)
  {
    if(current_ == &sys) return;
    m_.faces = sys.ops->faces();
    m_.face_part = sys.face_part;
    m_.corners = sys.corners;
    current_ = &sys;
  }

  // The Poisson solve on `sys` from the placed seam in `x` (the result in
  // `x`), then the unfolding. Each face should face the way its map turns
  // its rest normal; a face with its three corners on the seam, the way its
  // neighbours do (its rest shape is a sliver of its part's border).
  internal::Unfolding_outcome solve(System& sys, Eigen::MatrixXd& x)
  {
    const std::vector<Eigen::Matrix3d> maps = fields_.face_maps(m_, x);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(m_.n), 3);
    sys.guidance->add_divergence([&](std::size_t f) -> const Eigen::Matrix3d& { return maps[f]; }, rhs);
    sys.solver->solve(rhs, x);
    const std::vector<Triangle>& faces = sys.ops->faces();
    const std::size_t S = m_.seam.size(), nf = faces.size();
    std::vector<Eigen::Vector3d>& facing = facing_;
    facing.assign(nf, Eigen::Vector3d::Zero());
    auto on_seam = [&](std::size_t f) {
      const Triangle& t = faces[f];
      return std::size_t(t[0]) < S && std::size_t(t[1]) < S && std::size_t(t[2]) < S;
    };
    for(std::size_t f = 0; f < nf; ++f)
      if(sys.ops->area(f) > 0.0 && !on_seam(f)) facing[f] = (maps[f] * sys.ops->normal(f)).normalized();
    for(std::size_t f = 0; f < nf; ++f)
      if(on_seam(f))
      {
        if(sys.neighbours.empty()) sys.neighbours = face_adjacency(faces); // on first need
        for(int g : sys.neighbours[f])
          if(!on_seam(std::size_t(g))) facing[f] += facing[std::size_t(g)];
      }
    if(m_.settings.unfold) return sys.unfolding->run(x, facing);
    internal::Unfolding_outcome u;
    u.folded = sys.unfolding->folded_faces(x, facing);
    u.folded_before = u.folded_after = u.folded.size();
    return u;
  }

  // Gaussian normal filtering of the faces near the seam, the rest held.
  Point_matrix smooth_seam(const Point_matrix& X)
  {
    const std::vector<int> depth = internal::seam_depths(m_, m_.settings.seam_smoothing_rings - 1);
    std::vector<char> region(m_.faces.size(), 0);
    for(std::size_t f = 0; f < m_.faces.size(); ++f)
    {
      const Triangle& t = m_.faces[f];
      region[f] = depth[std::size_t(t[0])] >= 0 || depth[std::size_t(t[1])] >= 0 || depth[std::size_t(t[2])] >= 0;
    }
    Normal_filter_settings fs;
    fs.filter = std::make_shared<Gaussian_normal_filter>();
    fs.face_map = Face_map::Rotation; // as measured in doc/merging.md
    fs.iterations = m_.settings.seam_smoothing_iterations;
    fs.anchoring = Anchoring::Constrained;
    m_.report.smoothed_faces = std::size_t(std::count(region.begin(), region.end(), 1));
    const internal::Normal_filter_core<SolverTraits> filter(X, m_.faces, std::move(region),
                                                            std::vector<bool>(m_.n, false), fs, traits_);
    return filter.run();
  }

  internal::Merge_data m_;
  std::array<std::vector<int>, 2> input_index_; // per part: the index by position of each of the caller's vertices
  SolverTraits traits_;
  internal::Seam_fields<SolverTraits> fields_;
  Merge_settings settings_;                          // as given (m_.settings: normalized)
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero(); // normalize()
  double unit_ = 1.0;
  System base_;                     // the stitching of the construction
  std::unique_ptr<System> variant_; // with the last weight's turn ears
  const System* current_ = &base_;  // whose faces m_ holds
  std::vector<Eigen::Vector3d> facing_; // of the last solve, per face
};

/// \ingroup PkgPoissonMeshEditingMerging
/// Merges `mesh_a` and `mesh_b` at the borders through `border_a` and
/// `border_b` (`null_halfedge()`: the mesh's only border) into `output`
/// (emptied first, its property maps kept), in one call. Named parameters:
/// `merge_settings` (a `Merge_settings`) and the maps of `mesh_a` in
/// `np_a`; the maps of `mesh_b` in `np_b`; the output's `vertex_point_map`
/// (a map of `output` itself may be given) and `geom_traits` in `np_out`.
/// On failure it throws and `output` is left as it was.
template <class MeshA, class MeshB, class OutputMesh, class NPA = CGAL::parameters::Default_named_parameters,
          class NPB = CGAL::parameters::Default_named_parameters,
          class NPOut = CGAL::parameters::Default_named_parameters>
Merge_report merge_at_boundaries(const MeshA& mesh_a, typename boost::graph_traits<MeshA>::halfedge_descriptor border_a,
                                 const MeshB& mesh_b, typename boost::graph_traits<MeshB>::halfedge_descriptor border_b,
                                 OutputMesh& output, const NPA& np_a = CGAL::parameters::default_values(),
                                 const NPB& np_b = CGAL::parameters::default_values(),
                                 const NPOut& np_out = CGAL::parameters::default_values())
{
  Poisson_merger<internal::Solver_traits_of<NPA, Default_solver_traits>> merger(mesh_a, border_a, mesh_b, border_b,
                                                                               np_a, np_b);
  return merger.write(output, np_out);
}

/// \ingroup PkgPoissonMeshEditingMerging
/// `merge_at_boundaries()` at the only border of each mesh (or, with a
/// cutting correspondence, the only border of `mesh_a`); `np_a`, `np_b`,
/// `np_out` as there.
// (The packs are spelled as CGAL's class so that a call with halfedges,
// the form above, can never match this one.)
template <class MeshA, class MeshB, class OutputMesh, typename CGAL_NP_TEMPLATE_PARAMETERS_1,
          typename CGAL_NP_TEMPLATE_PARAMETERS_2, typename NP_T3 = bool,
          typename NP_Tag3 = CGAL::internal_np::all_default_t, typename NP_Base3 = CGAL::internal_np::No_property>
Merge_report merge_at_boundaries(const MeshA& mesh_a, const MeshB& mesh_b, OutputMesh& output,
                                 const CGAL_NP_CLASS_1& np_a = CGAL::parameters::default_values(),
                                 const CGAL_NP_CLASS_2& np_b = CGAL::parameters::default_values(),
                                 const CGAL::Named_function_parameters<NP_T3, NP_Tag3, NP_Base3>& np_out =
                                   CGAL::parameters::default_values())
{
  return merge_at_boundaries(mesh_a, boost::graph_traits<MeshA>::null_halfedge(), mesh_b,
                             boost::graph_traits<MeshB>::null_halfedge(), output, np_a, np_b, np_out);
}

} // namespace Poisson_mesh_editing

#endif // PME_POISSON_MERGER_H
