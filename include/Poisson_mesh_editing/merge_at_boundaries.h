// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_MERGE_AT_BOUNDARIES_H
#define PME_MERGE_AT_BOUNDARIES_H

/// \file merge_at_boundaries.h
/// Merging two meshes at open boundaries (Yu et al. 2004, 4.2).

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/internal/deformation/Deformation_core.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/Sparse_solver_traits.h>
#include <Poisson_mesh_editing/denoise_by_normals.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/internal/Indexed_mesh.h>
#include <Poisson_mesh_editing/internal/named_parameters.h>
#include <Poisson_mesh_editing/internal/seam_tools.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingMerging
/// How the vertices of the two boundaries are put in correspondence
/// (Yu et al. 2004, 4.2, tools i to iii, plus an automatic one).
enum class Seam_correspondence
{
  /// Automatic: both boundaries parameterized by arc length, with the start
  /// and direction that best align them about their centroids.
  Arc_length,
  /// The user's key vertex pairs, interpolated by arc length in between.
  Key_pairs,
  /// Each vertex of boundary A cast along a direction onto mesh B (tool i):
  /// the nearest vertex of the face hit, joined by shortest edge paths, is
  /// boundary B, and the part of B it encloses is cut out.
  Projection,
  /// Boundary A flattened onto its mean plane and wrapped around a cylinder
  /// axis onto mesh B (tool ii), then as `Projection`.
  Cylindrical_mapping
};

/// \ingroup PkgPoissonMeshEditingMerging
/// The settings of a merge, with their defaults. Lengths in mesh units.
struct Merge_settings
{
  /// Correspondence tool.
  Seam_correspondence correspondence = Seam_correspondence::Arc_length;
  /// Where the seam goes: 0 on boundary A, 1 on boundary B, between them
  /// by linear interpolation. Negative: automatic, 1 when mesh B is cut
  /// (`Projection`, `Cylindrical_mapping`: the part goes onto the surface),
  /// 0.5 otherwise.
  double weight = -1.0;
  /// `Projection`: the casting direction (need not be unit).
  Eigen::Vector3d direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  /// `Cylindrical_mapping`: a point on the cylinder's axis and its direction.
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  /// \copydoc axis_point
  Eigen::Vector3d axis_direction = Eigen::Vector3d::UnitZ();
  /// `Key_pairs`: (vertex of A, vertex of B) by vertex index, on the two
  /// boundaries, in any order; along A the B vertices must follow one
  /// direction (else "key pairs out of order").
  std::vector<std::pair<std::size_t, std::size_t>> key_pairs;
  /// When the correspondence runs the two boundaries the same way, mesh B's
  /// faces are reversed so the result is consistently oriented; `false`
  /// makes that an error instead.
  bool reorient = true;
  /// A vertex of one boundary and one of the other closer (in seam
  /// parameter) than this fraction of the denser boundary's mean spacing become one
  /// seam vertex; others are inserted into the other boundary's edges.
  double snap_tolerance = 0.3;
  /// Seam tangents and scale ratios are chords over this fraction of the
  /// seam's vertices on each side (at least one vertex), which keeps jagged
  /// boundaries from giving noisy rotations.
  double tangent_window = 0.05;
  /// How each part receives its seam's frame changes (weighting, strength,
  /// radius; see the deformation chapter). Beyond its strength a vertex
  /// keeps its shape: the change is blended with the identity by strength.
  Propagation_settings propagation;
  /// `Naive`: identity maps (the parts keep their gradients and the change
  /// stays near the seam), the baseline the propagation is measured against.
  Editing_mode mode = Editing_mode::Propagated;
  /// Distances used by the propagation.
  Distance_method distances = Distance_method::Dijkstra;
  /// Seam smoothing after the solve (Yu et al. 2004, Fig. 14): the faces
  /// within this many vertex rings of the seam are filtered by the
  /// Gaussian normal filter of the denoising chapter (0: none).
  int seam_smoothing_rings = 0;
  /// Poisson solves of the seam smoothing.
  int seam_smoothing_iterations = 2;
};

/// \ingroup PkgPoissonMeshEditingMerging
/// What a merge did.
struct Merge_report
{
  std::size_t vertices = 0;              ///< vertices of the merged mesh
  std::size_t faces = 0;                 ///< faces of the merged mesh
  std::size_t boundary_a_vertices = 0;   ///< vertices of boundary A
  std::size_t boundary_b_vertices = 0;   ///< vertices of boundary B (after a cut)
  std::size_t seam_vertices = 0;         ///< vertices of the seam in the result
  std::size_t snapped_pairs = 0;         ///< boundary vertex pairs made one seam vertex
  std::size_t centre_vertices = 0;       ///< vertices added inside faces with several split edges
  std::size_t pockets_removed = 0;       ///< face pairs of A and B on the same three seam vertices, removed
  std::size_t cut_faces = 0;             ///< faces of B removed by the cut
  bool reoriented_b = false;             ///< mesh B's faces were reversed
  double weight = 0.5;                   ///< the seam weight used
  double max_seam_gap = 0.0;             ///< largest distance between corresponding points of the boundaries
  std::size_t flipped_faces = 0;         ///< faces turned against their guidance by the solve
  std::size_t smoothed_faces = 0;        ///< faces filtered by the seam smoothing
  std::size_t factorizations = 0;        ///< factorizations made
};

/// \ingroup PkgPoissonMeshEditingMerging
/// Merges two triangle meshes at open boundaries (Yu et al. 2004, 4.2):
/// the correspondence and the stitched connectivity are made once by the
/// constructor; `compute()` places the seam (by the weight), turns each
/// part's seam frames to the seam's, propagates the changes into both
/// parts, and solves one Poisson system over the whole. The factorization
/// depends only on the connectivity, so trying other weights costs a
/// propagation and a back-substitution each.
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
  /// `b_border` is ignored. Named parameters `vertex_point_map`,
  /// `vertex_index_map`, `face_index_map` of each mesh.
  /// \throws Invalid_input (naming the mesh and the element) on a
  ///   non-triangle face, a non-finite coordinate, a mesh with no border or
  ///   several and none chosen, a halfedge not on a border, a non-manifold
  ///   border, a part not connected to its border, a key pair not on the
  ///   boundaries or out of order, an orientation mismatch with
  ///   `reorient = false`, a line that misses mesh B, a cut that does not
  ///   separate, or a setting out of range.
  template <class MeshA, class MeshB, class NPA = CGAL::parameters::Default_named_parameters,
            class NPB = CGAL::parameters::Default_named_parameters>
  Poisson_merger(const MeshA& a, typename boost::graph_traits<MeshA>::halfedge_descriptor a_border, const MeshB& b,
                 typename boost::graph_traits<MeshB>::halfedge_descriptor b_border,
                 const Merge_settings& settings = Merge_settings(),
                 const NPA& np_a = CGAL::parameters::default_values(),
                 const NPB& np_b = CGAL::parameters::default_values())
    : settings_(settings)
  {
    check_settings(settings_);
    int ua = -1, va = -1, ub = -1, vb = -1;
    read_part(a, a_border, np_a, "mesh A", A_, ua, va);
    read_part(b, b_border, np_b, "mesh B", B_, ub, vb);
    build(ua, va, ub, vb);
  }

  Poisson_merger(const Poisson_merger&) = delete;
  Poisson_merger& operator=(const Poisson_merger&) = delete;

  /// Sets the seam weight (0: on boundary A, 1: on boundary B).
  /// \throws Invalid_input if `w` is not in [0, 1]
  void set_weight(double w)
  {
    if(!(w >= 0.0 && w <= 1.0)) throw Invalid_input("merge: the weight must be in [0, 1], got " + std::to_string(w));
    weight_ = w;
  }
  /// The seam weight in use.
  double weight() const { return weight_; }

  /// The merged positions (one row per vertex of `triangles()`), writing
  /// nothing. \throws Solver_failure if a solve fails
  Point_matrix compute() const
  {
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(Eigen::Index(n_), 3);
    const std::size_t S = seam_.size();
    for(std::size_t s = 0; s < S; ++s)
      x.row(Eigen::Index(s)) = ((1.0 - weight_) * seam_[s].rest[0] + weight_ * seam_[s].on_b).transpose();
    for(std::size_t v = S; v < n_; ++v) x.row(Eigen::Index(v)) = rest_guess_.row(Eigen::Index(v));
    const std::vector<Eigen::Matrix3d> maps = face_maps(x);
    if(!solver_)
    {
      std::vector<bool> constrained(n_, false);
      for(std::size_t s = 0; s < S; ++s) constrained[s] = true;
      solver_ = std::make_unique<Poisson_solver<SolverTraits>>(*ops_, constrained);
      ++report_.factorizations;
    }
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(n_), 3);
    guidance_->add_divergence([&](std::size_t f) -> const Eigen::Matrix3d& { return maps[f]; }, rhs);
    solver_->solve(rhs, x);
    Point_matrix X = x;
    report_.flipped_faces = 0;
    for(std::size_t f = 0; f < faces_.size(); ++f)
    {
      if(ops_->area(f) == 0.0) continue;
      const Triangle& t = faces_[f];
      const Eigen::Vector3d p0 = X.row(t[0]).transpose(), p1 = X.row(t[1]).transpose(), p2 = X.row(t[2]).transpose();
      if((p1 - p0).cross(p2 - p0).dot(maps[f] * ops_->normal(f)) <= 0.0) ++report_.flipped_faces;
    }
    if(settings_.seam_smoothing_rings > 0) X = smooth_seam(X);
    report_.weight = weight_;
    return X;
  }

  /// Computes the merge and writes it into `out` (cleared first), a model
  /// of `MutableFaceGraph`, through its vertex point map. On failure `out`
  /// is left as it was.
  template <class OutputMesh>
  Merge_report write(OutputMesh& out) const
  {
    const Point_matrix X = compute();
    using Point = typename boost::property_traits<
      typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type>::value_type;
    // vertices on no face (the middle of a removed pocket) are dropped
    std::vector<long> id(n_, -1);
    for(const Triangle& t : faces_)
      for(int c = 0; c < 3; ++c) id[std::size_t(t[c])] = 0;
    std::vector<Point> points;
    points.reserve(n_);
    for(std::size_t v = 0; v < n_; ++v)
      if(id[v] == 0)
      {
        id[v] = long(points.size());
        points.emplace_back(X(Eigen::Index(v), 0), X(Eigen::Index(v), 1), X(Eigen::Index(v), 2));
      }
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(faces_.size());
    for(const Triangle& t : faces_)
      polygons.push_back({std::size_t(id[std::size_t(t[0])]), std::size_t(id[std::size_t(t[1])]),
                          std::size_t(id[std::size_t(t[2])])});
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
      throw Invalid_input("merge: the stitched faces do not form a manifold mesh (please report this)");
    OutputMesh result;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, result);
    out = std::move(result);
    return report_;
  }

  /// The merged triangles (seam vertices first: `0 .. seam_vertices - 1`).
  /// A seam vertex may be on no face (see `Merge_report::pockets_removed`);
  /// `write()` leaves such vertices out, so its vertex numbering can differ.
  const std::vector<Triangle>& triangles() const { return faces_; }
  /// 0 for a face from mesh A, 1 from mesh B.
  const std::vector<int>& face_parts() const { return face_part_; }
  /// The merged vertex of vertex `v` of mesh A (`part` 0, input indices) or
  /// of mesh B after any cut (`part` 1); -1 if the cut removed it.
  int merged_vertex(int part, std::size_t v) const { return part == 0 ? map_[0].at(v) : b_input_map(v); }
  /// Rest positions of the merged vertices in their own part (for a seam
  /// vertex, on boundary A), one row per vertex.
  const Point_matrix& rest_points() const { return rest_guess_; }
  /// The seam's vertices' positions on boundary A (`part` 0) or B (1).
  Point_matrix seam_points(int part) const
  {
    Point_matrix P(Eigen::Index(seam_.size()), 3);
    for(std::size_t s = 0; s < seam_.size(); ++s) P.row(Eigen::Index(s)) = seam_[s].rest[part != 0].transpose();
    return P;
  }
  /// What the construction and the last `compute()` did.
  const Merge_report& report() const { return report_; }
  /// The settings in use.
  const Merge_settings& settings() const { return settings_; }

private:
  using Surface = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  using Part_deformation = internal::Deformation_core<SolverTraits>;

  struct Seam_vertex
  {
    int pos[2] = {-1, -1};      // position in loop A / aligned loop B, -1 if inserted
    double t = 0.0;             // seam parameter
    Eigen::Vector3d rest[2];    // on boundary A / B
    Eigen::Vector3d on_b;       // where weight 1 puts it: rest[1], or on the landing curve of a cut
  };

  struct Part_field
  {
    std::unique_ptr<Part_deformation> deformation;
    std::size_t condition = 0;
    std::vector<Eigen::Matrix3d> frames; // original frames of the loop vertices
  };

  static void check_settings(const Merge_settings& s)
  {
    if(!(s.weight <= 1.0) || std::isnan(s.weight))
      throw Invalid_input("merge: the weight must be in [0, 1] (or negative: automatic), got " +
                          std::to_string(s.weight));
    if(!(s.snap_tolerance >= 0.0 && s.snap_tolerance <= 0.5))
      throw Invalid_input("merge: snap_tolerance must be in [0, 0.5], got " + std::to_string(s.snap_tolerance));
    if(!(s.tangent_window >= 0.0 && s.tangent_window <= 0.25))
      throw Invalid_input("merge: tangent_window must be in [0, 0.25], got " + std::to_string(s.tangent_window));
    if(s.seam_smoothing_rings < 0 || s.seam_smoothing_iterations < 1)
      throw Invalid_input("merge: seam smoothing needs rings >= 0 and iterations >= 1");
    if(s.correspondence == Seam_correspondence::Projection && !(s.direction.allFinite() && s.direction.norm() > 0.0))
      throw Invalid_input("merge: the projection direction must be finite and non-zero");
    if(s.correspondence == Seam_correspondence::Cylindrical_mapping &&
       !(s.axis_point.allFinite() && s.axis_direction.allFinite() && s.axis_direction.norm() > 0.0))
      throw Invalid_input("merge: the cylinder axis must be finite with a non-zero direction");
    if(s.correspondence == Seam_correspondence::Key_pairs && s.key_pairs.empty())
      throw Invalid_input("merge: key-pair correspondence without key pairs");
  }

  template <class Mesh, class NP>
  static void read_part(const Mesh& m, typename boost::graph_traits<Mesh>::halfedge_descriptor h, const NP& np,
                        const std::string& name, internal::Merge_part& part, int& u, int& v)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    internal::Indexed_mesh<Mesh> im(m, np, name);
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                CGAL::get_const_property_map(CGAL::vertex_point, m));
    part.name = name;
    part.X = im.read_points(vpm);
    part.F = im.triangles();
    if(part.F.empty()) throw Invalid_input(name + ": no face");
    if(h != boost::graph_traits<Mesh>::null_halfedge())
    {
      auto vim = CGAL::get_initialized_vertex_index_map(m, np);
      u = int(get(vim, source(h, m)));
      v = int(get(vim, target(h, m)));
    }
  }

  int b_input_map(std::size_t v) const
  {
    const int w = b_cut_index_.empty() ? int(v) : b_cut_index_.at(v);
    return w < 0 ? -1 : map_[1].at(std::size_t(w));
  }

  // ---- construction ----------------------------------------------------

  void build(int ua, int va, int ub, int vb)
  {
    LA_ = internal::choose_border(A_, ua, va);
    if(const int w = internal::vertex_outside_component(A_, LA_.front()); w >= 0)
      throw Invalid_input("mesh A: vertex " + std::to_string(w) + " is not connected to the chosen border");
    report_.boundary_a_vertices = LA_.size();
    const bool cutting = settings_.correspondence == Seam_correspondence::Projection ||
                         settings_.correspondence == Seam_correspondence::Cylindrical_mapping;
    weight_ = settings_.weight >= 0.0 ? settings_.weight : (cutting ? 1.0 : 0.5);

    std::vector<std::pair<int, int>> keys; // (vertex of A, vertex of B)
    if(cutting) keys = cut_b();
    else if(settings_.correspondence == Seam_correspondence::Key_pairs)
      for(const auto& k : settings_.key_pairs)
      {
        if(k.first >= std::size_t(A_.X.rows()))
          throw Invalid_input("key pairs: vertex " + std::to_string(k.first) + " is not a vertex of mesh A");
        if(k.second >= std::size_t(B_.X.rows()))
          throw Invalid_input("key pairs: vertex " + std::to_string(k.second) + " is not a vertex of mesh B");
        keys.emplace_back(int(k.first), int(k.second));
      }
    const std::vector<int> LB =
      cutting ? border_through(B_, keys.front().second) : internal::choose_border(B_, ub, vb);
    if(const int w = internal::vertex_outside_component(B_, LB.front()); w >= 0)
      throw Invalid_input("mesh B: vertex " + std::to_string(w) + " is not connected to the chosen border");
    report_.boundary_b_vertices = LB.size();
    if(LA_.size() < 3 || LB.size() < 3) throw Invalid_input("merge: a boundary has fewer than 3 vertices");

    correspond(keys, LB);
    build_seam();
    stitch();
    build_fields();
  }

  // The border cycle of B through vertex v.
  static std::vector<int> border_through(const internal::Merge_part& p, int v)
  {
    for(const std::vector<int>& c : internal::border_cycles(internal::border_successors(p)))
      if(std::find(c.begin(), c.end(), v) != c.end()) return c;
    throw Invalid_input(p.name + ": vertex " + std::to_string(v) + " is not on the cut's border");
  }

  // Projection / cylindrical mapping: cast boundary A onto B, cut B there;
  // the landing vertices become key pairs.
  std::vector<std::pair<int, int>> cut_b()
  {
    const std::size_t m = LA_.size();
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(int v : LA_) c += A_.X.row(v).transpose();
    c /= double(m);
    std::vector<Eigen::Vector3d> origin(m), dir(m);
    std::vector<double> prefer(m, 0.0);
    double min_s = -std::numeric_limits<double>::infinity();
    Eigen::Vector3d centre_o, centre_d;
    double centre_prefer = 0.0;
    if(settings_.correspondence == Seam_correspondence::Projection)
    {
      const Eigen::Vector3d d = settings_.direction.normalized();
      for(std::size_t i = 0; i < m; ++i) { origin[i] = A_.X.row(LA_[i]).transpose(); dir[i] = d; }
      centre_o = c;
      centre_d = d;
    }
    else
    {
      const Eigen::Vector3d ax = settings_.axis_direction.normalized(), o = settings_.axis_point;
      Eigen::Vector3d er = (c - o) - (c - o).dot(ax) * ax;
      if(!(er.norm() > 0.0)) throw Invalid_input("merge: boundary A's centre lies on the cylinder axis");
      er.normalize();
      const Eigen::Vector3d et = ax.cross(er);
      const double h0 = (c - o).dot(ax);
      min_s = 0.0;
      // prefer the surface nearest to boundary A: the hit closest to A's centre
      const internal::Line_hit hc = internal::cast_line(B_, o + h0 * ax, er, (c - o - h0 * ax).norm(), 0.0);
      if(hc.face < 0) throw Invalid_input("merge: the cylinder axis ray toward boundary A misses mesh B");
      const double r0 = hc.s;
      // Boundary A on its mean plane (Newell normal), axes along the cylinder.
      Eigen::Vector3d nrm = Eigen::Vector3d::Zero();
      for(std::size_t i = 0; i < m; ++i)
        nrm += (A_.X.row(LA_[i]).transpose() - c).cross(A_.X.row(LA_[(i + 1) % m]).transpose() - c);
      Eigen::Vector3d ev = ax - ax.dot(nrm.normalized()) * nrm.normalized();
      if(!(nrm.norm() > 0.0) || !(ev.norm() > 1e-9))
        throw Invalid_input("merge: boundary A's mean plane is perpendicular to the cylinder axis");
      ev.normalize();
      Eigen::Vector3d eu = nrm.normalized().cross(ev);
      if(eu.dot(et) < 0.0) eu = -eu;
      for(std::size_t i = 0; i < m; ++i)
      {
        const Eigen::Vector3d q = A_.X.row(LA_[i]).transpose() - c;
        const double theta = q.dot(eu) / r0, h = h0 + q.dot(ev);
        origin[i] = o + h * ax;
        dir[i] = std::cos(theta) * er + std::sin(theta) * et;
        prefer[i] = r0;
      }
      centre_o = o + h0 * ax;
      centre_d = er;
      centre_prefer = r0;
    }
    std::vector<int> snapped;
    std::vector<int> source;
    landing_ = Point_matrix::Zero(A_.X.rows(), 3);
    for(std::size_t i = 0; i < m; ++i)
    {
      const internal::Line_hit h = internal::cast_line(B_, origin[i], dir[i], prefer[i], min_s);
      if(h.face < 0)
        throw Invalid_input("merge: the line from boundary vertex " + std::to_string(LA_[i]) +
                            " of mesh A misses mesh B");
      landing_.row(LA_[i]) = h.point.transpose();
      int best = B_.F[std::size_t(h.face)][0];
      for(int k = 1; k < 3; ++k)
      {
        const int w = B_.F[std::size_t(h.face)][k];
        if((B_.X.row(w).transpose() - h.point).norm() < (B_.X.row(best).transpose() - h.point).norm()) best = w;
      }
      if(!snapped.empty() && snapped.back() == best) continue;
      snapped.push_back(best);
      source.push_back(LA_[i]);
    }
    while(snapped.size() > 1 && snapped.back() == snapped.front()) { snapped.pop_back(); source.pop_back(); }
    const internal::Line_hit hc = internal::cast_line(B_, centre_o, centre_d, centre_prefer, min_s);
    if(hc.face < 0) throw Invalid_input("merge: the line from boundary A's centre misses mesh B");
    const std::vector<int> cycle = internal::closed_simple_path(B_, snapped);
    if(cycle.size() < 3)
      throw Invalid_input("merge: boundary A lands on fewer than 3 vertices of mesh B (" + std::to_string(cycle.size()) + ")");
    std::vector<char> on(std::size_t(B_.X.rows()), 0);
    for(int v : cycle) on[std::size_t(v)] = 1;
    report_.cut_faces = internal::cut_along(B_, cycle, hc.face, b_cut_index_);
    std::vector<std::pair<int, int>> keys;
    std::vector<char> used(std::size_t(B_.X.rows()), 0);
    for(std::size_t k = 0; k < snapped.size(); ++k)
    {
      if(!on[std::size_t(snapped[k])]) continue;
      const int w = b_cut_index_[std::size_t(snapped[k])];
      if(w < 0 || used[std::size_t(w)]) continue;
      used[std::size_t(w)] = 1;
      keys.emplace_back(source[k], w);
    }
    if(keys.empty()) throw Invalid_input("merge: no vertex of boundary A lands on the cut's border");
    return keys;
  }

  // Seam parameters of both loops: LA_ and LB_ (B aligned: its order runs
  // against its own border, so that the stitched faces agree), both
  // starting at the first key at t = 0.
  void correspond(std::vector<std::pair<int, int>> keys, std::vector<int> border_b)
  {
    const std::size_t na = LA_.size(), nb = border_b.size();
    std::vector<int> pos_a(std::size_t(A_.X.rows()), -1), pos_b(std::size_t(B_.X.rows()), -1);
    for(std::size_t i = 0; i < na; ++i) pos_a[std::size_t(LA_[i])] = int(i);
    for(std::size_t j = 0; j < nb; ++j) pos_b[std::size_t(border_b[j])] = int(j);
    // direction: +1 = B runs with its own border (needs reversing its faces)
    int direction = 0;
    if(keys.empty())
    {
      // automatic: a single key chosen by the best arc-length alignment
      const std::vector<double> ta = internal::loop_parameters(A_.X, LA_, {0}, smoothing(na));
      double best = std::numeric_limits<double>::infinity();
      for(int dir : {-1, 1})
      {
        std::vector<int> order(nb);
        for(std::size_t j = 0; j < nb; ++j) order[j] = border_b[dir > 0 ? j : (nb - j) % nb];
        const std::vector<double> tb0 = internal::loop_parameters(B_.X, order, {0}, smoothing(nb));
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
          const double cost = internal::alignment_cost(A_.X, LA_, ta, B_.X, rotated, tb);
          if(cost < best) { best = cost; direction = dir; keys.assign(1, {LA_[0], rotated[0]}); }
        }
      }
    }
    for(const auto& k : keys)
    {
      if(pos_a[std::size_t(k.first)] < 0)
        throw Invalid_input("key pairs: vertex " + std::to_string(k.first) + " of mesh A is not on boundary A");
      if(pos_b[std::size_t(k.second)] < 0)
        throw Invalid_input("key pairs: vertex " + std::to_string(k.second) + " of mesh B is not on boundary B");
    }
    std::sort(keys.begin(), keys.end(), [&](const auto& x, const auto& y) {
      return pos_a[std::size_t(x.first)] < pos_a[std::size_t(y.first)];
    });
    for(std::size_t k = 1; k < keys.size(); ++k)
      if(keys[k].first == keys[k - 1].first)
        throw Invalid_input("key pairs: vertex " + std::to_string(keys[k].first) + " of mesh A is in two pairs");
    {
      std::vector<int> bs;
      for(const auto& k : keys) bs.push_back(k.second);
      std::sort(bs.begin(), bs.end());
      for(std::size_t k = 1; k < bs.size(); ++k)
        if(bs[k] == bs[k - 1])
          throw Invalid_input("key pairs: vertex " + std::to_string(bs[k]) + " of mesh B is in two pairs");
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
            throw Invalid_input("key pairs out of order: pair (" + std::to_string(keys[k + 1].first) + ", " +
                                std::to_string(keys[k + 1].second) + ") goes back along boundary B after pair (" +
                                std::to_string(keys[k].first) + ", " + std::to_string(keys[k].second) + ")");
        }
        throw Invalid_input("key pairs out of order: the B vertices turn around boundary B more than once");
      }
    }
    auto params = [&](int dir, std::vector<int>& order, std::vector<double>& ta, std::vector<double>& tb) {
      // loops rotated to start at the first key
      const int a0 = pos_a[std::size_t(keys[0].first)];
      std::vector<int> la(na);
      for(std::size_t i = 0; i < na; ++i) la[i] = LA_[(std::size_t(a0) + i) % na];
      order.resize(nb);
      const int b0 = pos_b[std::size_t(keys[0].second)];
      for(std::size_t j = 0; j < nb; ++j)
        order[j] = border_b[std::size_t(((b0 + (dir > 0 ? int(j) : -int(j))) % int(nb) + int(nb)) % int(nb))];
      std::vector<int> ka, kb;
      std::vector<int> at_a(std::size_t(A_.X.rows()), -1), at_b(std::size_t(B_.X.rows()), -1);
      for(std::size_t i = 0; i < na; ++i) at_a[std::size_t(la[i])] = int(i);
      for(std::size_t j = 0; j < nb; ++j) at_b[std::size_t(order[j])] = int(j);
      for(const auto& k : keys) { ka.push_back(at_a[std::size_t(k.first)]); kb.push_back(at_b[std::size_t(k.second)]); }
      ta = internal::loop_parameters(A_.X, la, ka, smoothing(na));
      tb = internal::loop_parameters(B_.X, order, kb, smoothing(nb));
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
        const double cost = internal::alignment_cost(A_.X, la, a, B_.X, o, b);
        if(cost < best) { best = cost; direction = dir; }
      }
    }
    LA_ = params(direction, order, ta, tb);
    if(direction > 0)
    {
      if(!settings_.reorient)
        throw Invalid_input("merge: orientation mismatch: the correspondence runs boundary B the same way as "
                            "boundary A, so mesh B's faces would have to be reversed (reorient is off)");
      for(Triangle& t : B_.F) std::swap(t[1], t[2]);
      report_.reoriented_b = true;
    }
    LB_ = order;
    tA_ = ta;
    tB_ = tb;
    key_param_.clear();
    for(std::size_t k = 0; k < K; ++k) key_param_.push_back(double(k) / double(K));
  }

  // Smoothing passes of a loop of n vertices before its arc length is taken
  // as the seam parameter: enough to average out zigzags of about
  // sqrt(n) vertices (the jagged boundaries of the paper's Fig. 12).
  static int smoothing(std::size_t n) { return int(std::min<std::size_t>(n, 2000)); }

  // The seam: both loops' vertices by parameter, near pairs made one.
  void build_seam()
  {
    struct Event { double t; int key; int side; int pos; };
    std::vector<Event> ev;
    const std::size_t na = LA_.size(), nb = LB_.size();
    auto is_key = [&](double t) {
      return std::binary_search(key_param_.begin(), key_param_.end(), t) ? 0 : 1;
    };
    for(std::size_t i = 0; i < na; ++i) ev.push_back({tA_[i], is_key(tA_[i]), 0, int(i)});
    for(std::size_t j = 0; j < nb; ++j) ev.push_back({tB_[j], is_key(tB_[j]), 1, int(j)});
    std::sort(ev.begin(), ev.end(), [](const Event& x, const Event& y) {
      return x.t != y.t ? x.t < y.t : (x.key != y.key ? x.key < y.key : x.side < y.side);
    });
    // snapping distance: a fraction of the mean spacing of the denser loop
    const double snap = settings_.snap_tolerance / double(std::max(na, nb));
    seam_.clear();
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
          ++report_.snapped_pairs;
          ++e;
        }
      }
      ++e;
      seam_.push_back(s);
    }
    // wrap: the last event and the first (the key at t = 0) are paired already.
    double gap = 0.0;
    for(Seam_vertex& s : seam_)
    {
      s.rest[0] = s.pos[0] >= 0 ? Eigen::Vector3d(A_.X.row(LA_[std::size_t(s.pos[0])]).transpose())
                                : internal::loop_point(A_.X, LA_, tA_, s.t);
      s.rest[1] = s.pos[1] >= 0 ? Eigen::Vector3d(B_.X.row(LB_[std::size_t(s.pos[1])]).transpose())
                                : internal::loop_point(B_.X, LB_, tB_, s.t);
      // A cut's border follows B's edges (a staircase under a smooth rim);
      // weight 1 puts the seam on the curve where A's border landed instead.
      s.on_b = landing_.rows() > 0 ? internal::loop_point(landing_, LA_, tA_, s.t) : s.rest[1];
      gap = std::max(gap, (s.rest[0] - s.rest[1]).norm());
    }
    report_.max_seam_gap = gap;
    report_.seam_vertices = seam_.size();
  }

  // The merged faces: each part's faces with its border edges split at the
  // seam vertices inserted into them.
  void stitch()
  {
    const std::size_t S = seam_.size();
    std::size_t next = S;
    const internal::Merge_part* parts[2] = {&A_, &B_};
    const std::vector<int>* loops[2] = {&LA_, &LB_};
    std::vector<std::unordered_map<std::uint64_t, std::vector<int>>> inserts(2);
    for(int side = 0; side < 2; ++side)
    {
      const std::vector<int>& L = *loops[side];
      map_[side].assign(std::size_t(parts[side]->X.rows()), -1);
      std::vector<std::vector<int>> between(L.size());
      int cur = -1;
      for(std::size_t s = 0; s < S; ++s)
      {
        if(seam_[s].pos[side] >= 0)
        {
          cur = seam_[s].pos[side];
          map_[side][std::size_t(L[std::size_t(cur)])] = int(s);
        }
        else
          between[std::size_t(cur)].push_back(int(s));
      }
      for(std::size_t k = 0; k < L.size(); ++k)
      {
        const int u = L[k], v = L[(k + 1) % L.size()];
        // A's faces run v -> u along its border; B's (aligned) u -> v.
        std::vector<int> list = between[k];
        if(side == 0) { std::reverse(list.begin(), list.end()); inserts[0][internal::edge_key(v, u)] = list; }
        else inserts[1][internal::edge_key(u, v)] = list;
      }
      for(std::size_t v = 0; v < map_[side].size(); ++v)
        if(map_[side][v] < 0) map_[side][v] = int(next++);
    }
    std::vector<Eigen::Vector3d> rest(next);
    for(std::size_t s = 0; s < S; ++s) rest[s] = seam_[s].rest[0];
    for(int side = 0; side < 2; ++side)
      for(std::size_t v = 0; v < map_[side].size(); ++v)
      {
        const std::size_t m = std::size_t(map_[side][v]);
        if(m >= S) rest[m] = parts[side]->X.row(Eigen::Index(v)).transpose();
      }
    faces_.clear();
    face_part_.clear();
    corners_.clear();
    centres_.clear();
    for(int side = 0; side < 2; ++side)
    {
      auto rest_of = [&](int m) -> Eigen::Vector3d {
        if(std::size_t(m) < S) return seam_[std::size_t(m)].rest[side];
        return rest[std::size_t(m)];
      };
      auto emit = [&](int a, int b, int c, const std::array<Eigen::Vector3d, 3>& r) {
        faces_.push_back(Triangle{{a, b, c}});
        face_part_.push_back(side);
        Eigen::Matrix3d P;
        for(int k = 0; k < 3; ++k) P.row(k) = r[std::size_t(k)].transpose();
        corners_.push_back(P);
      };
      for(const Triangle& t : parts[side]->F)
      {
        std::array<int, 3> m;
        for(int c = 0; c < 3; ++c) m[std::size_t(c)] = map_[side][std::size_t(t[c])];
        std::array<const std::vector<int>*, 3> E = {nullptr, nullptr, nullptr};
        int split = 0, which = -1;
        for(int c = 0; c < 3; ++c)
        {
          auto it = inserts[std::size_t(side)].find(internal::edge_key(t[c], t[(c + 1) % 3]));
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
        centres_.push_back({centre, side, m});
        ++report_.centre_vertices;
        for(std::size_t i = 0; i < poly.size(); ++i)
        {
          const int p = poly[i], q = poly[(i + 1) % poly.size()];
          emit(centre, p, q, {rc, rest_of(p), rest_of(q)});
        }
      }
    }
    remove_pockets(S);
    n_ = next;
    rest_guess_.resize(Eigen::Index(n_), 3);
    for(std::size_t v = 0; v < n_; ++v) rest_guess_.row(Eigen::Index(v)) = rest[v].transpose();
    ops_ = std::make_unique<Discrete_operators>(n_, faces_, corners_);
    guidance_ = std::make_unique<Face_map_guidance>(*ops_, corners_);
    std::vector<char> used(n_, 0);
    for(const Triangle& t : faces_)
      for(int c = 0; c < 3; ++c) used[std::size_t(t[c])] = 1;
    report_.vertices = std::size_t(std::count(used.begin(), used.end(), 1));
    report_.faces = faces_.size();
  }

  // Where both boundaries go around an ear (a face with its three corners
  // on the border) at the same place, the stitched mesh has a face of A and
  // a face of B on the same three seam vertices: a flat pocket. Both faces
  // are removed, so the seam takes the short cut; the middle seam vertex is
  // then on no face (write() drops it).
  void remove_pockets(std::size_t S)
  {
    std::map<std::array<int, 3>, std::vector<std::size_t>> on_seam;
    for(std::size_t f = 0; f < faces_.size(); ++f)
    {
      const Triangle& t = faces_[f];
      if(std::size_t(t[0]) >= S || std::size_t(t[1]) >= S || std::size_t(t[2]) >= S) continue;
      std::array<int, 3> key = {t[0], t[1], t[2]};
      std::sort(key.begin(), key.end());
      on_seam[key].push_back(f);
    }
    std::vector<char> drop(faces_.size(), 0);
    for(const auto& e : on_seam)
      if(e.second.size() == 2 && face_part_[e.second[0]] != face_part_[e.second[1]])
      {
        drop[e.second[0]] = drop[e.second[1]] = 1;
        ++report_.pockets_removed;
      }
    if(report_.pockets_removed == 0) return;
    std::size_t k = 0;
    for(std::size_t f = 0; f < faces_.size(); ++f)
      if(!drop[f])
      {
        faces_[k] = faces_[f];
        face_part_[k] = face_part_[f];
        corners_[k] = corners_[f];
        ++k;
      }
    faces_.resize(k);
    face_part_.resize(k);
    corners_.resize(k);
  }

  // A deformation of each part with its loop as one editable closed curve:
  // its propagation carries the seam's frame changes inward.
  void build_fields()
  {
    if(settings_.mode == Editing_mode::Naive) return;
    const internal::Merge_part* parts[2] = {&A_, &B_};
    const std::vector<int>* loops[2] = {&LA_, &LB_};
    for(int side = 0; side < 2; ++side)
    {
      Part_field& pf = field_[side];
      const internal::Merge_part& p = *parts[side];
      Deformation_settings ds;
      ds.distances = settings_.distances;
      pf.deformation = std::make_unique<Part_deformation>(p.X, p.F, ds, SolverTraits());
      pf.condition = pf.deformation->add(Condition_kind::Editable, *loops[side], Condition_shape::Closed_curve,
                                         settings_.propagation);
      const internal::Condition_data& d = pf.deformation->condition(pf.condition);
      for(std::size_t k = 0; k < d.vertices.size(); ++k) pf.frames.push_back(d.R[k] * d.F0[k]);
    }
  }

  // ---- per compute ----------------------------------------------------

  // Rotation and scale of each seam vertex, from the frames of side `side`'s
  // seam to those of the placed seam x (rows 0 .. S-1).
  void seam_changes(int side, const Eigen::MatrixXd& x, std::vector<Eigen::Quaterniond>& q, std::vector<double>& s) const
  {
    const std::size_t S = seam_.size();
    const int k = std::max(1, int(std::lround(settings_.tangent_window * double(S))));
    auto curve = [&](int which, std::size_t i) -> Eigen::Vector3d {
      return which == 2 ? Eigen::Vector3d(x.row(Eigen::Index(i)).transpose()) : seam_[i].rest[which];
    };
    auto newell = [&](int which) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
      for(std::size_t i = 0; i < S; ++i) c += curve(which, i);
      c /= double(S);
      for(std::size_t i = 0; i < S; ++i) n += (curve(which, i) - c).cross(curve(which, (i + 1) % S) - c);
      return n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
    };
    const Eigen::Vector3d n_side = newell(side), n_seam = newell(2);
    auto frame = [&](int which, std::size_t i, const Eigen::Vector3d& nrm, double& chord) {
      const Eigen::Vector3d d = curve(which, (i + std::size_t(k)) % S) - curve(which, (i + S - std::size_t(k) % S) % S);
      chord = d.norm();
      Eigen::Vector3d tg = d, nn = nrm - nrm.dot(d.normalized()) * d.normalized();
      Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
      if(!(chord > 0.0) || !(nn.norm() > 1e-9)) { chord = 0.0; return F; }
      F.col(0) = nn.normalized();
      F.col(1) = tg.normalized();
      F.col(2) = F.col(0).cross(F.col(1));
      return F;
    };
    q.assign(S, Eigen::Quaterniond::Identity());
    s.assign(S, 1.0);
    for(std::size_t i = 0; i < S; ++i)
    {
      double c0 = 0.0, c1 = 0.0;
      const Eigen::Matrix3d F0 = frame(side, i, n_side, c0), F1 = frame(2, i, n_seam, c1);
      if(!(c0 > 0.0) || !(c1 > 0.0)) continue;
      q[i] = Eigen::Quaterniond(F1 * F0.transpose()).normalized();
      s[i] = c1 / c0;
    }
  }

  // Per-face maps s R of the propagated changes (identity in naive mode).
  std::vector<Eigen::Matrix3d> face_maps(const Eigen::MatrixXd& x) const
  {
    std::vector<Eigen::Matrix3d> maps(faces_.size(), Eigen::Matrix3d::Identity());
    if(settings_.mode == Editing_mode::Naive) return maps;
    const std::size_t S = seam_.size();
    // per side, the rotation and scale of every merged vertex of that side
    std::vector<Eigen::Quaterniond> vq[2];
    std::vector<double> vs[2];
    for(int side = 0; side < 2; ++side)
    {
      std::vector<Eigen::Quaterniond> sq;
      std::vector<double> ss;
      seam_changes(side, x, sq, ss);
      vq[side].assign(n_, Eigen::Quaterniond::Identity());
      vs[side].assign(n_, 1.0);
      for(std::size_t i = 0; i < S; ++i) { vq[side][i] = sq[i]; vs[side][i] = ss[i]; }
      const Part_field& pf = field_[side];
      const std::vector<int>& L = side == 0 ? LA_ : LB_;
      for(std::size_t k = 0; k < L.size(); ++k)
      {
        const std::size_t seam = std::size_t(map_[side][std::size_t(L[k])]);
        pf.deformation->conditions().set_frame(pf.condition, std::size_t(L[k]), sq[seam].toRotationMatrix() * pf.frames[k],
                                               ss[seam]);
      }
      pf.deformation->propagate_changes();
      const std::vector<Eigen::Quaterniond>& pq = pf.deformation->vertex_rotations();
      const std::vector<double>& ps = pf.deformation->vertex_scales();
      const std::vector<double>& strength = pf.deformation->condition(pf.condition).strength;
      for(std::size_t v = 0; v < map_[side].size(); ++v)
      {
        const std::size_t m = std::size_t(map_[side][v]);
        if(m < S) continue;
        const double r = std::clamp(strength[v], 0.0, 1.0);
        vq[side][m] = slerp(Eigen::Quaterniond::Identity(), pq[v], r);
        vs[side][m] = std::pow(ps[v], r);
      }
    }
    for(const Centre& c : centres_)
    {
      Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
      double l = 0.0;
      for(int m : c.corners)
      {
        const Eigen::Quaterniond& qq = vq[c.side][std::size_t(m)];
        M += qq.coeffs() * qq.coeffs().transpose();
        l += std::log(vs[c.side][std::size_t(m)]) / 3.0;
      }
      vq[c.side][std::size_t(c.vertex)] = quaternion_average_from_moment(M, vq[c.side][std::size_t(c.corners[0])]);
      vs[c.side][std::size_t(c.vertex)] = std::exp(l);
    }
    internal::for_each_index(faces_.size(), [&](std::size_t f) {
      const int side = face_part_[f];
      const Triangle& t = faces_[f];
      Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
      double l = 0.0;
      for(int c = 0; c < 3; ++c)
      {
        const Eigen::Quaterniond& qq = vq[side][std::size_t(t[c])];
        M += qq.coeffs() * qq.coeffs().transpose();
        l += std::log(vs[side][std::size_t(t[c])]) / 3.0;
      }
      maps[f] = std::exp(l) * quaternion_average_from_moment(M, vq[side][std::size_t(t[0])]).toRotationMatrix();
    });
    return maps;
  }

  // Gaussian normal filtering of the faces near the seam, the rest held.
  Point_matrix smooth_seam(const Point_matrix& X) const
  {
    const std::vector<std::vector<int>> ring = vertex_rings(n_, faces_);
    std::vector<int> depth(n_, -1);
    std::vector<int> frontier;
    for(std::size_t s = 0; s < seam_.size(); ++s) { depth[s] = 0; frontier.push_back(int(s)); }
    for(int d = 1; d < settings_.seam_smoothing_rings; ++d)
    {
      std::vector<int> next;
      for(int v : frontier)
        for(int w : ring[std::size_t(v)])
          if(depth[std::size_t(w)] < 0) { depth[std::size_t(w)] = d; next.push_back(w); }
      frontier = std::move(next);
    }
    Surface sm;
    std::vector<Surface::Vertex_index> vs;
    for(std::size_t v = 0; v < n_; ++v)
      vs.push_back(sm.add_vertex(Surface::Point(X(Eigen::Index(v), 0), X(Eigen::Index(v), 1), X(Eigen::Index(v), 2))));
    std::vector<Surface::Face_index> region;
    for(const Triangle& t : faces_)
    {
      const Surface::Face_index f = sm.add_face(vs[std::size_t(t[0])], vs[std::size_t(t[1])], vs[std::size_t(t[2])]);
      if(f == Surface::null_face()) throw Invalid_input("merge: the stitched faces are not manifold (please report this)");
      if(depth[std::size_t(t[0])] >= 0 || depth[std::size_t(t[1])] >= 0 || depth[std::size_t(t[2])] >= 0) region.push_back(f);
    }
    Normal_filter_settings fs;
    fs.bilateral = false;
    fs.iterations = settings_.seam_smoothing_iterations;
    fs.anchoring = Anchoring::Constrained;
    const Normal_driven_filter<Surface> filter(region, sm, fs);
    report_.smoothed_faces = region.size();
    return filter.run();
  }

  struct Centre
  {
    int vertex;
    int side;
    std::array<int, 3> corners;
  };

  Merge_settings settings_;
  internal::Merge_part A_, B_;
  std::vector<int> LA_, LB_;
  std::vector<double> tA_, tB_, key_param_;
  std::vector<int> b_cut_index_;
  Point_matrix landing_; // Projection / mapping: where each border vertex of A landed on B (empty otherwise)
  std::vector<Seam_vertex> seam_;
  std::vector<int> map_[2];
  std::vector<Triangle> faces_;
  std::vector<int> face_part_;
  std::vector<Eigen::Matrix3d> corners_;
  std::vector<Centre> centres_;
  std::size_t n_ = 0;
  Point_matrix rest_guess_;
  double weight_ = 0.5;
  std::unique_ptr<Discrete_operators> ops_;
  std::unique_ptr<Face_map_guidance> guidance_;
  Part_field field_[2];
  mutable std::unique_ptr<Poisson_solver<SolverTraits>> solver_;
  mutable Merge_report report_;
};

/// \ingroup PkgPoissonMeshEditingMerging
/// Merges `mesh_a` and `mesh_b` at the borders through `border_a` and
/// `border_b` (`null_halfedge()`: the mesh's only border) into `output`
/// (cleared first), in one call. Named parameters: `merge_settings` (a
/// `Merge_settings`) and the maps of `mesh_a` in `np_a`; the maps of
/// `mesh_b` in `np_b`. On failure it throws and `output` is left as it was.
template <class MeshA, class MeshB, class OutputMesh, class NPA = CGAL::parameters::Default_named_parameters,
          class NPB = CGAL::parameters::Default_named_parameters>
Merge_report merge_at_boundaries(const MeshA& mesh_a, typename boost::graph_traits<MeshA>::halfedge_descriptor border_a,
                                 const MeshB& mesh_b, typename boost::graph_traits<MeshB>::halfedge_descriptor border_b,
                                 OutputMesh& output, const NPA& np_a = CGAL::parameters::default_values(),
                                 const NPB& np_b = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Merge_settings settings =
    choose_parameter(get_parameter(np_a, internal_np::merge_settings), Merge_settings());
  const Poisson_merger<> merger(mesh_a, border_a, mesh_b, border_b, settings, np_a, np_b);
  return merger.write(output);
}

/// \ingroup PkgPoissonMeshEditingMerging
/// `merge_at_boundaries()` at the only border of each mesh (or, with a
/// cutting correspondence, the only border of `mesh_a`).
template <class MeshA, class MeshB, class OutputMesh, class NPA = CGAL::parameters::Default_named_parameters>
Merge_report merge_at_boundaries(const MeshA& mesh_a, const MeshB& mesh_b, OutputMesh& output,
                                 const NPA& np_a = CGAL::parameters::default_values())
{
  return merge_at_boundaries(mesh_a, boost::graph_traits<MeshA>::null_halfedge(), mesh_b,
                             boost::graph_traits<MeshB>::null_halfedge(), output, np_a);
}

} // namespace Poisson_mesh_editing

#endif // PME_MERGE_AT_BOUNDARIES_H
