// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_POISSON_DEFORMATION_H
#define PME_POISSON_DEFORMATION_H

/// \file Poisson_deformation.h
/// Deformation by editing generalized boundary conditions (Yu et al. 2004, 3.2, 3.3, 4.1).

// The mesh front end of deformation by generalized boundary conditions. How
// this algorithm chooses its per-face maps: each constrained vertex carries
// the rotation and scale of its frame change; they are propagated to the
// free vertices by distance-based weights within a condition and
// strength-weighted averages across conditions; a face's map is the average
// of its corners' rotations times the geometric mean of their scales. One
// Poisson solve, with every constrained vertex at its position, stitches
// the faces. The parts: internal/deformation/Condition_set.h (conditions
// and edits), Propagation.h (distances, strengths, weights, averages),
// Deformation_core.h (maps and solves). This file reads and writes the mesh.

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/deformation/Deformation_core.h>
#include <Poisson_mesh_editing/named_parameters.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDeformation
/// Interactive deformation of a triangle mesh by generalized boundary
/// conditions `BC = (I, P, F, S, R)` (Yu et al. 2004): vertex sets with
/// positions, local frames (normal, tangent, binormal), scales and a
/// strength field. Add fixed and editable conditions, edit the editable
/// ones, call `write()`.
///
/// Cost model: the factorization depends only on which vertices are
/// constrained and is made on the first `write()` after the set changes
/// (adding or removing a condition); the distances depend only on a
/// condition's vertices and are computed once per condition. An edit then
/// costs the propagation, the right-hand side and one back-substitution.
///
/// \tparam TriangleMesh a model of `FaceGraph` whose faces are triangles
/// \tparam SolverTraits a model of `PoissonFactorizationTraits`
template <class TriangleMesh, class SolverTraits = Default_solver_traits>
class Poisson_deformation
{
  using Core = internal::Deformation_core<SolverTraits>;

public:
  /// The mesh's vertex type.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// A boundary condition's handle, returned by `add_fixed()` / `add_editable()`.
  using Condition = std::size_t;

  /// Reads `tm` as the original shape; `write()` writes into it through
  /// the same point map.
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map} \cgalParamDescription{positions, read and written}
  ///     \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map, face_index_map} \cgalParamDescription{the numbering
  ///     (see `Indexed_mesh`)} \cgalParamDefault{CGAL's, made dense} \cgalParamNEnd
  ///   \cgalParamNBegin{sparse_linear_solver} \cgalParamDescription{an object of type `SolverTraits`}
  ///     \cgalParamDefault{`SolverTraits()`} \cgalParamNEnd
  ///   \cgalParamNBegin{PME::parameters::deformation_settings} \cgalParamDescription{a `Deformation_settings`}
  ///     \cgalParamDefault{`Deformation_settings()`} \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Invalid_input on a non-triangle face, a non-finite coordinate
  ///   (naming it), a mesh without faces or settings out of range
  template <class NamedParameters = CGAL::parameters::Default_named_parameters,
            std::enable_if_t<!std::is_same_v<NamedParameters, Deformation_settings>, int> = 0>
  explicit Poisson_deformation(TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
    : mesh_(tm, np, "mesh"),
      core_(read(tm, np, mesh_), mesh_.triangles(),
            CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::deformation_settings),
                                               Deformation_settings()),
            internal::solver_traits_from<SolverTraits>(np))
  {
    auto vpm = vertex_point_map_of(tm, np);
    auto construct = point_construction_of<decltype(vpm)>(np);
    write_ = [this, vpm, construct](const Point_matrix& X) { mesh_.write_points(X, vpm, construct); };
  }

  /// Not a constructor: settings are a named parameter. A call
  /// `Poisson_deformation(tm, settings)` fails to compile with one message
  /// naming the form to use, `Poisson_deformation(tm,
  /// PME::parameters::deformation_settings(settings))`.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Poisson_deformation(TriangleMesh& tm, const Deformation_settings&,
                      const NamedParameters& = CGAL::parameters::default_values())
    : Poisson_deformation(tm)
  {
    static_assert(!std::is_same_v<NamedParameters, NamedParameters>,
                  "Poisson_deformation(mesh, settings): the settings are a named parameter, "
                  "Poisson_deformation(mesh, PME::parameters::deformation_settings(settings))");
  }

  Poisson_deformation(const Poisson_deformation&) = delete;
  Poisson_deformation& operator=(const Poisson_deformation&) = delete;

  /// \name Boundary conditions
  /// @{

  /// Adds a fixed condition over `vertices` (descriptors of the mesh, in
  /// curve order for a curve) of the given shape. Throws `Invalid_input`,
  /// naming the vertex, if one is not a vertex of the mesh, given twice,
  /// already in another condition, or the set does not have the declared shape.
  template <class VertexRange>
  Condition add_fixed(const VertexRange& vertices, Condition_shape shape = Condition_shape::Region,
                      const Propagation_settings& propagation = Propagation_settings())
  {
    return core_.add(Condition_kind::Fixed, indices(vertices), shape, propagation);
  }

  /// Adds an editable condition; as `add_fixed()`.
  template <class VertexRange>
  Condition add_editable(const VertexRange& vertices, Condition_shape shape = Condition_shape::Region,
                         const Propagation_settings& propagation = Propagation_settings())
  {
    return core_.add(Condition_kind::Editable, indices(vertices), shape, propagation);
  }

  /// Removes a condition; its vertices become free (the next `write()` refactors).
  void remove(Condition c) { core_.remove(c); }

  /// Changes how a condition propagates (weighting, strength, radius);
  /// distances are kept, the factorization too.
  void set_propagation(Condition c, const Propagation_settings& p) { core_.set_propagation(c, p); }

  /// The number of vertices of condition `c`.
  std::size_t size(Condition c) const { return core_.condition(c).vertices.size(); }
  /// The `k`-th vertex of condition `c`, as an index into the mesh's vertices.
  std::size_t vertex_index(Condition c, std::size_t k) const { return std::size_t(core_.condition(c).vertices.at(k)); }
  /// The current target position of the `k`-th vertex of `c`.
  Eigen::Vector3d position(Condition c, std::size_t k) const { return core_.condition(c).P.at(k); }
  /// The current local frame of the `k`-th vertex of `c` (columns: normal,
  /// tangent, binormal); the original frame before any edit.
  Eigen::Matrix3d frame(Condition c, std::size_t k) const
  {
    const internal::Condition_data& d = core_.condition(c);
    return d.R.at(k) * d.F0.at(k);
  }
  /// The current scale factor of the `k`-th vertex of `c` (1 before any edit).
  double scale_factor(Condition c, std::size_t k) const { return core_.condition(c).s.at(k); }
  /// The strength of condition `c` at every vertex (1 on its own vertices);
  /// computed on the first call (or full-resolution solve) after `c` is added.
  const std::vector<double>& strength(Condition c) const { return core_.attached(c).strength; }
  /// The distance along the original mesh from every vertex to condition `c`
  /// (computed as `strength()` is).
  const std::vector<double>& distance(Condition c) const { return core_.attached(c).dmin; }
  /// The mesh vertex of index `i` (for building vertex ranges).
  vertex_descriptor vertex(std::size_t i) const { return mesh_.vertex(i); }
  /// The index of mesh vertex `v` (\throws Invalid_input if it is not a vertex of the mesh).
  std::size_t index(vertex_descriptor v) const { return mesh_.index(v); }
  /// @}

  /// \name Edits (editable conditions only; `Invalid_input` otherwise, or on
  /// a non-finite value, a non-positive scale, a matrix that is not a rotation)
  /// @{

  /// Translates every vertex of `c`; frames and scales unchanged.
  void translate(Condition c, const Eigen::Vector3d& t) { core_.conditions().translate(c, t); }

  /// Rotates every vertex of `c` by `R` about `centre`, and their frames.
  void rotate(Condition c, const Eigen::Matrix3d& R, const Eigen::Vector3d& centre)
  {
    core_.conditions().rotate(c, R, centre);
  }

  /// Scales every vertex of `c` by `s > 0` about `centre`, and their scale factors.
  void scale(Condition c, double s, const Eigen::Vector3d& centre) { core_.conditions().scale(c, s, centre); }

  /// Applies the similarity `T` (4x4, affine; upper-left block `s R` with a
  /// rotation `R` and `s > 0`) to every vertex of `c`: positions, frames and
  /// scales. Throws `Invalid_input` if `T` is not such a similarity.
  void transform(Condition c, const Eigen::Matrix4d& T) { core_.conditions().transform(c, T); }

  /// Rotates each vertex normal of curve condition `c` about that vertex's
  /// own tangent by `angle * profile(u)` radians, `u` in [0, 1] the arc-length
  /// parameter along the curve (0 at its first vertex; a closed curve runs
  /// back to its start at 1). Positions are kept. `profile` defaults to 1;
  /// a cosine gives the paper's Fig. 5. Throws `Invalid_input` if `c` is
  /// not a curve.
  void rotate_normals_about_tangents(Condition c, double angle,
                                     const std::function<double(double)>& profile = std::function<double(double)>())
  {
    core_.conditions().rotate_normals_about_tangents(c, angle, profile);
  }

  /// Moves one vertex of `c` to `p`. Its frame change is read from an
  /// intermediate solve (see the manual): `write()` first solves with the
  /// frames the conditions have, then gives each individually moved vertex
  /// the rotation that best fits its one-ring in that intermediate shape.
  void move_vertex(Condition c, vertex_descriptor v, const Eigen::Vector3d& p)
  {
    core_.conditions().move_vertex(c, checked_index(c, v), p);
  }

  /// Sets the target frame (orthonormal, right-handed columns normal,
  /// tangent, binormal) and scale factor of every vertex of `c` (`vertex`
  /// not given) or of one of its vertices.
  void set_frame(Condition c, const Eigen::Matrix3d& frame, double scale = 1.0)
  {
    core_.conditions().set_frame(c, frame, scale);
  }
  /// \copydoc set_frame
  void set_frame(Condition c, vertex_descriptor vertex, const Eigen::Matrix3d& frame, double scale = 1.0)
  {
    core_.conditions().set_frame(c, checked_index(c, vertex), frame, scale);
  }

  /// Undoes every edit of `c` (original positions, frames and scales).
  void reset(Condition c) { core_.conditions().reset(c); }
  /// @}

  /// \name Solving
  /// @{

  /// The deformed positions (one row per vertex) for the current
  /// conditions, without writing the mesh. Factors on the first call after
  /// the constrained set changed, and updates `report()`. Throws
  /// `Invalid_input` if there is no condition, `Solver_failure` if the solve fails.
  Point_matrix compute() { return core_.compute(); }

  /// The propagation alone (Yu et al. 2004, 3.3): the rotation and scale the
  /// current edit gives every vertex, left in `vertex_rotations()` and
  /// `vertex_scales()`, without factoring or solving. An individually moved
  /// vertex contributes its frame as set (no intermediate solve). Throws
  /// `Invalid_input` if there is no condition.
  void propagate_changes() { core_.propagate_changes(); }

  /// Makes the factorization for the current constrained set now, so that
  /// the next edit costs only propagation and back-substitution (otherwise
  /// the first `compute()` or `write()` after a change of the set does it).
  /// In multiresolution (`Multiresolution_settings`), builds the pyramid
  /// and factors its coarsest level.
  void prepare() { core_.prepare(); }

  /// Computes the deformation and writes it into the mesh given at
  /// construction; returns what it did (`report()`). In multiresolution
  /// the edit is solved on the pyramid's coarsest level and the details
  /// are added back (`report().level` says which). On any failure it
  /// throws (`Invalid_input`, `Solver_failure`) with the reason and the
  /// mesh is left as it was.
  const Deformation_report& write()
  {
    core_.compute_into(result_);
    write_(result_);
    return core_.report();
  }

  /// As `compute()`, by a solve on the whole mesh whatever the
  /// multiresolution settings (the paper's final full-resolution solve;
  /// it factors the whole mesh on its first call for a constrained set).
  Point_matrix compute_full_resolution() { return core_.compute_full_resolution(); }

  /// As `write()`, by a solve on the whole mesh (see `compute_full_resolution()`).
  const Deformation_report& write_full_resolution()
  {
    result_ = core_.compute_full_resolution();
    write_(result_);
    return core_.report();
  }

  /// The pyramid of the current constrained set in multiresolution, or
  /// null (multiresolution off, not built yet, or the mesh too small).
  const Mesh_pyramid* pyramid() const { return core_.pyramid(); }

  /// Writes the original positions back into the mesh (conditions and
  /// edits are kept).
  void restore_original() { write_(core_.original_points()); }

  /// The original positions.
  const Point_matrix& original_points() const { return core_.original_points(); }
  /// The mesh's triangles as index triples.
  const std::vector<Triangle>& triangles() const { return core_.triangles(); }
  /// The per-vertex rotations and scales of the last full-resolution
  /// propagation (the maps of the last solve; identity in naive mode).
  const std::vector<Eigen::Quaterniond>& vertex_rotations() const { return core_.vertex_rotations(); }
  /// \copydoc vertex_rotations
  const std::vector<double>& vertex_scales() const { return core_.vertex_scales(); }
  /// What the last solve did.
  const Deformation_report& report() const { return core_.report(); }
  /// The settings.
  const Deformation_settings& settings() const { return core_.settings(); }
  /// Changes the settings (the distance method only takes effect for
  /// conditions added afterwards).
  void set_settings(const Deformation_settings& s) { core_.set_settings(s); }
  /// @}

private:
  template <class NamedParameters>
  static Point_matrix read(const TriangleMesh& tm, const NamedParameters& np, const Indexed_mesh<TriangleMesh>& mesh)
  {
    auto vpm = const_vertex_point_map_of(tm, np);
    return mesh.read_points(vpm);
  }

  template <class VertexRange>
  std::vector<int> indices(const VertexRange& range) const
  {
    std::vector<int> out;
    for(vertex_descriptor v : range) out.push_back(int(vertex_index_of(v)));
    return out;
  }

  std::size_t vertex_index_of(vertex_descriptor v) const { return mesh_.index(v); }

  std::size_t checked_index(Condition c, vertex_descriptor v) const
  {
    const std::size_t i = vertex_index_of(v);
    core_.slot_in(c, i);
    return i;
  }

  Indexed_mesh<TriangleMesh> mesh_;
  mutable Core core_; // distances are computed on first demand
  Point_matrix result_; // kept across edits: no allocation per edit
  std::function<void(const Point_matrix&)> write_;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// One-call deformation: holds `fixed_vertices` still, applies the
/// similarity `transformation` (4x4; rotation times uniform scale, plus
/// translation) to `handle_vertices` and their frames, propagates, and
/// writes the result into `tm`. Both ranges are regions (connected
/// vertex sets); a range may be empty for `fixed_vertices`. Named
/// parameters: `vertex_point_map`, `vertex_index_map`, `face_index_map`,
/// `sparse_linear_solver`, `number_of_iterations` (the refinement's
/// `max_iterations`, as CGAL's `deform(iterations)`; a whole number from 0
/// to 100000), and `PME::parameters::deformation_settings`,
/// `propagation_settings` (applied to both conditions). Throws as
/// `Poisson_deformation` does; `tm` is then unchanged.
template <class TriangleMesh, class FixedRange, class HandleRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Deformation_report deform_by_boundary_conditions(TriangleMesh& tm, const FixedRange& fixed_vertices,
                                                 const HandleRange& handle_vertices,
                                                 const Eigen::Matrix4d& transformation,
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Traits = internal::Solver_traits_of<NamedParameters, Default_solver_traits>;
  Deformation_settings settings =
    choose_parameter(get_parameter(np, internal_np::deformation_settings), Deformation_settings());
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters,
                                                       CGAL::internal_np::number_of_iterations_t>::value)
  {
    // CGAL's deform(iterations): the refinement's local-global iterations,
    // taken as given (a fractional count is refused, not truncated).
    const double k = double(get_parameter(np, CGAL::internal_np::number_of_iterations));
    if(!(k >= 0.0 && k <= 100000.0 && k == std::floor(k)))
      throw Invalid_input("deformation: number_of_iterations must be a whole number from 0 to 100000, got " +
                          internal::number_text(k));
    settings.refinement.max_iterations = int(k);
  }
  const Propagation_settings propagation =
    choose_parameter(get_parameter(np, internal_np::propagation_settings), Propagation_settings());
  // the settings as changed above, ahead of the caller's in the pack
  Poisson_deformation<TriangleMesh, Traits> deformation(tm, parameters::deformation_settings(settings, np));
  if(std::begin(fixed_vertices) != std::end(fixed_vertices))
    deformation.add_fixed(fixed_vertices, Condition_shape::Region, propagation);
  const auto handle = deformation.add_editable(handle_vertices, Condition_shape::Region, propagation);
  deformation.transform(handle, transformation);
  deformation.write();
  return deformation.report();
}

} // namespace Poisson_mesh_editing

#endif // PME_POISSON_DEFORMATION_H
