// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_POISSON_MERGER_H
#define PME_POISSON_MERGER_H

/// \file Poisson_merger.h
/// Merging two meshes at open boundaries (Yu et al. 2004, 4.2).

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/merging/Merge_core.h>
#include <Poisson_mesh_editing/internal/merging/seam_tools.h>
#include <Poisson_mesh_editing/merge_settings.h>
#include <Poisson_mesh_editing/named_parameters.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string>
#include <type_traits>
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
  {
    const Merge_settings settings =
      CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np_a, internal_np::merge_settings), Merge_settings());
    check_merge_settings(settings);
    settings_ = settings;
    internal::Merge_input in;
    int ua = -1, va = -1;
    read_part(a, a_border, np_a, "mesh A", in.A, ua, va);
    read_part(b, b_border, np_b, "mesh B", in.B, in.ub, in.vb);
    // The borders checked in the caller's numbering (so that errors name
    // the caller's vertices), then both parts numbered by position: the
    // result does not depend on the caller's numbering.
    const bool cutting = internal::Merge_core<SolverTraits>::cutting(settings);
    internal::choose_border(in.A, ua, va);
    if(!cutting) internal::choose_border(in.B, in.ub, in.vb);
    for(int side = 0; side < 2; ++side)
    {
      input_index_[side] = internal::number_by_position(side == 0 ? in.A : in.B);
      for(int* v : side == 0 ? std::array<int*, 2>{&ua, &va} : std::array<int*, 2>{&in.ub, &in.vb})
        if(*v >= 0) *v = input_index_[side][std::size_t(*v)];
    }
    in.LA = internal::choose_border(in.A, ua, va);
    if(const int w = internal::vertex_outside_component(in.A, in.LA.front()); w >= 0)
      throw Invalid_input("mesh A: vertex " + std::to_string(in.A.user(w)) + " is not connected to the chosen border");
    if(!cutting && settings.correspondence == Seam_correspondence::Key_pairs)
      for(const auto& k : settings.key_pairs)
      {
        if(k.first >= std::size_t(in.A.X.rows()))
          throw Invalid_input("key pairs: vertex " + std::to_string(k.first) + " is not a vertex of mesh A");
        if(k.second >= std::size_t(in.B.X.rows()))
          throw Invalid_input("key pairs: vertex " + std::to_string(k.second) + " is not a vertex of mesh B");
        in.keys.emplace_back(input_index_[0][k.first], input_index_[1][k.second]);
      }
    core_ = std::make_unique<internal::Merge_core<SolverTraits>>(std::move(in), settings,
                                                                 internal::solver_traits_from<SolverTraits>(np_a));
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
    core_->set_weight(w);
  }
  /// The seam weight in use.
  double weight() const { return core_->weight(); }

  /// The merged positions (one row per vertex of `triangles()`), writing
  /// nothing; updates `report()` (folded, unfolded and smoothed faces,
  /// seam ears, the weight). The factorization was made by the
  /// constructor: a call costs the propagation and one back-substitution
  /// (plus the unfolding and the seam smoothing), and a factorization
  /// where the placed seam turns back (`Merge_report::seam_ears`).
  /// \throws Solver_failure if a solve fails
  Point_matrix compute() { return core_->compute(); }

  /// Computes the merge and writes it into `out` (emptied first, its
  /// property maps kept), a model of `MutableFaceGraph`, through the named
  /// parameter `vertex_point_map` of `np_out` (default: its internal point
  /// map; a property map of `out` itself may be given). On failure `out`
  /// is left as it was.
  template <class OutputMesh, class NPOut = CGAL::parameters::Default_named_parameters>
  Merge_report write(OutputMesh& out, const NPOut& np_out = CGAL::parameters::default_values())
  {
    const Point_matrix X = compute();
    const std::vector<Triangle>& faces = triangles();
    const std::size_t n = std::size_t(X.rows());
    // vertices on no face (the middle of a removed pocket) are dropped
    std::vector<long> id(n, -1);
    for(const Triangle& t : faces)
      for(int c = 0; c < 3; ++c) id[std::size_t(t[c])] = 0;
    std::vector<Eigen::Vector3d> points;
    points.reserve(n);
    for(std::size_t v = 0; v < n; ++v)
      if(id[v] == 0)
      {
        id[v] = long(points.size());
        points.push_back(X.row(Eigen::Index(v)).transpose());
      }
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(faces.size());
    for(const Triangle& t : faces)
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

  /// The merged triangles (seam vertices first: `0 .. seam_vertices - 1`)
  /// of the last `compute()`: its seam ears and its reshaping
  /// (`Merge_settings::reshape_seam`), so they can differ between weights
  /// (the same vertices at every weight). A vertex may be on no face (see
  /// `Merge_report::pockets_removed`, `Merge_report::collapsed_vertices`);
  /// `write()` leaves such vertices out, so its vertex numbering can differ.
  const std::vector<Triangle>& triangles() const { return core_->stitching().faces; }
  /// 0 for a face from mesh A, 1 from mesh B.
  const std::vector<int>& face_parts() const { return core_->stitching().face_part; }
  /// The merged vertex of vertex `v` of mesh A (`part` 0, input indices) or
  /// of mesh B after any cut (`part` 1); -1 if the cut removed it; after a
  /// collapse of the last `compute()`'s reshaping, the vertex it went into.
  int merged_vertex(int part, std::size_t v) const
  {
    const std::size_t w = std::size_t(input_index_[part != 0].at(v));
    return part == 0 ? core_->a_merged(w) : core_->b_merged(w);
  }
  /// Rest positions of the merged vertices in their own part (for a seam
  /// vertex, on boundary A), one row per vertex.
  Point_matrix rest_points() const { return core_->rest_points(); }
  /// The seam's vertices' positions on boundary A (`part` 0) or B (1).
  Point_matrix seam_points(int part) const { return core_->seam_points(part); }
  /// What the construction and the last `compute()` did (lengths in mesh units).
  Merge_report report() const { return core_->report(); }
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

  std::array<std::vector<int>, 2> input_index_; // per part: the index by position of each of the caller's vertices
  Merge_settings settings_;                      // as given
  std::unique_ptr<internal::Merge_core<SolverTraits>> core_;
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
