// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_POISSON_DEFORMATION_H
#define PME_POISSON_DEFORMATION_H

/// \file Poisson_deformation.h
/// Deformation by editing generalized boundary conditions (Yu et al. 2004, 3.2, 3.3, 4.1).

// Deformation by editing generalized boundary conditions (Yu et al. 2004,
// sections 3.2, 3.3 and 4.1) on the shared engine. How this algorithm
// chooses its per-face maps: each constrained vertex carries the rotation
// and scale of its frame change; they are propagated to the free vertices
// by distance-based weights within a condition and strength-weighted
// averages across conditions; a face's map is the average of its corners'
// rotations times the geometric mean of their scales. One Poisson solve,
// with every constrained vertex at its position, stitches the faces.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/Sparse_solver_traits.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/geodesic_distances.h>
#include <Poisson_mesh_editing/internal/Indexed_mesh.h>
#include <Poisson_mesh_editing/internal/named_parameters.h>
#include <Poisson_mesh_editing/internal/parallel.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDeformation
/// Whether a boundary condition holds its vertices still or is edited.
enum class Condition_kind
{
  Fixed,    ///< held still; takes part in the propagation as the identity
  Editable  ///< moved, rotated, scaled by the edit operations
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// The shape of a boundary condition's vertex set, checked when it is added.
enum class Condition_shape
{
  Vertex,        ///< one vertex
  Open_curve,    ///< a path: consecutive vertices share an edge
  Closed_curve,  ///< a cycle: also the last and the first share an edge
  Region         ///< a set connected through the mesh edges among its vertices
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// How a free vertex weighs the constrained vertices of one condition
/// (distances `d_c` along the original mesh, `d_min` the smallest).
enum class Weighting_scheme
{
  Nearest,   ///< the rotation and scale of the nearest constrained vertex
  Uniform,   ///< all constrained vertices equally
  Linear,    ///< weight `1 / d_c`
  Gaussian   ///< weight `exp(-(d_c - d_min)^2 / (2 sigma_d^2))`
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// The strength of a condition at a free vertex, a function of `d_min` and
/// the influence radius `r`.
enum class Strength_field
{
  Constant,  ///< 1 for `d_min <= r`, 0 beyond
  Linear,    ///< `1 - d_min / r`, 0 beyond `r`
  Cosine     ///< `(1 + cos(pi d_min / r)) / 2`, 0 beyond `r`
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// How weighted rotations are averaged (within a condition, across
/// conditions, and over a face's three corners).
enum class Quaternion_averaging
{
  /// The dominant eigenvector of the weighted quaternion moment
  /// (`weighted_quaternion_average`): independent of order and signs.
  Order_independent,
  /// The paper's sequence of slerps in a fixed order (condition order,
  /// sample order, corner order; `sequential_slerp_average`).
  Sequential_slerp
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Propagated (the paper's method) or naive Poisson editing.
enum class Editing_mode
{
  /// Frame and scale changes propagated to every face (Yu et al. 2004, 3.3).
  Propagated,
  /// Constrained vertices moved, original gradients kept (identity maps):
  /// the paper's Fig. 7 baseline, which confines the change to narrow bands.
  Naive
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// How one condition's changes reach the free vertices. Lengths are in the
/// mesh's units; 0 asks for the automatic value.
struct Propagation_settings
{
  /// Weights within the condition.
  Weighting_scheme weighting = Weighting_scheme::Linear;
  /// Width of the Gaussian weighting; 0: five mean edge lengths.
  double sigma_d = 0.0;
  /// Strength across conditions.
  Strength_field strength = Strength_field::Linear;
  /// Influence radius `r`; 0: just beyond the largest distance from the
  /// condition to a vertex it can reach, so the strength falls to nearly 0
  /// at the farthest vertex. Infinity is allowed with `Strength_field::Constant`.
  double influence_radius = 0.0;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Settings of a `Poisson_deformation` that apply to every condition.
struct Deformation_settings
{
  Editing_mode mode = Editing_mode::Propagated;                               ///< propagated or naive
  Quaternion_averaging averaging = Quaternion_averaging::Order_independent;   ///< rotation averaging
  Distance_method distances = Distance_method::Dijkstra;                      ///< distance along the mesh
  /// `Linear` and `Gaussian` weighting use up to this many constrained
  /// vertices of a condition as distance sources (farthest-point samples
  /// along it; each carries the average change of the constrained vertices
  /// nearest to it). A condition with at most this many vertices is exact.
  std::size_t max_distance_sources = 64;
  /// Our addition, not in the paper (0: the paper's method): after the
  /// propagated solve, this many passes that replace each face's rotation by
  /// the rotation of its deformation gradient in the last solution (keeping
  /// the propagated scale) and solve again, one back-substitution each. It
  /// lets the rotations adapt where the propagated field disagrees with the
  /// handle positions (see the manual).
  int rotation_refinements = 0;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// What the last `deform()` or `compute()` did.
struct Deformation_report
{
  std::size_t conditions = 0;            ///< boundary conditions in use
  std::size_t constrained_vertices = 0;  ///< vertices held at their condition's positions
  std::size_t free_vertices = 0;         ///< vertices solved for
  std::size_t degenerate_faces = 0;      ///< zero-area faces (identity map, zero weight)
  std::size_t factorizations = 0;        ///< factorizations made since construction
  std::size_t solves = 0;                ///< Poisson solves of the last edit (2 with moved vertices)
  /// One vertex (the lowest index) of every connected component that no
  /// condition touches: such a component has no guidance and stays where it is.
  std::vector<std::size_t> unconstrained_components;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Interactive deformation of a triangle mesh by generalized boundary
/// conditions `BC = (I, P, F, S, R)` (Yu et al. 2004): vertex sets with
/// positions, local frames (normal, tangent, binormal), scales and a
/// strength field. Add fixed and editable conditions, edit the editable
/// ones, call `deform()`.
///
/// Cost model: the factorization depends only on which vertices are
/// constrained and is made on the first `deform()` after the set changes
/// (adding or removing a condition); the distances depend only on a
/// condition's vertices and are computed once per condition. An edit then
/// costs the propagation, the right-hand side and one back-substitution.
///
/// \tparam TriangleMesh a model of `FaceGraph` whose faces are triangles
/// \tparam SolverTraits a model of `PoissonFactorizationTraits`
template <class TriangleMesh, class SolverTraits = Default_solver_traits>
class Poisson_deformation
{
public:
  /// The mesh's vertex type.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// A boundary condition's handle, returned by `add_fixed()` / `add_editable()`.
  using Condition = std::size_t;

  /// Reads `tm` (positions through `vertex_point_map`, indices through
  /// `vertex_index_map` / `face_index_map`) as the original shape.
  /// `deform()` writes into `tm` through the same point map. Named
  /// parameters: those three and `sparse_linear_solver` (of type
  /// `SolverTraits`). Throws `Invalid_input` on a non-triangle face or a
  /// non-finite coordinate (naming it).
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Poisson_deformation(TriangleMesh& tm, const Deformation_settings& settings = Deformation_settings(),
                               const NamedParameters& np = CGAL::parameters::default_values())
    : mesh_(tm, np, "mesh")
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    check_settings(settings);
    settings_ = settings;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                CGAL::get_property_map(CGAL::vertex_point, tm));
    X0_ = mesh_.read_points(vpm);
    if(mesh_.number_of_faces() == 0) throw Invalid_input("mesh: no face to deform");
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    index_of_ = [vim](vertex_descriptor v) { return std::size_t(get(vim, v)); };
    write_ = [this, vpm](const Point_matrix& X) { mesh_.write_points(X, vpm); };
    ops_ = std::make_unique<Discrete_operators>(X0_, mesh_.triangles());
    mean_edge_ = mean_edge_length(X0_, mesh_.triangles());
    owner_.assign(n(), -1);
    slot_.assign(n(), -1);
    build_rings();
    using Traits_from_np = typename CGAL::internal_np::Lookup_named_param_def<
      CGAL::internal_np::sparse_linear_solver_t, NamedParameters, SolverTraits>::type;
    static_assert(std::is_same<Traits_from_np, SolverTraits>::value,
                  "the sparse_linear_solver named parameter must have the class's SolverTraits type");
    traits_ = choose_parameter<SolverTraits>(get_parameter(np, CGAL::internal_np::sparse_linear_solver));
    report_.degenerate_faces = ops_->degenerate_faces().size();
  }

  Poisson_deformation(const Poisson_deformation&) = delete;
  Poisson_deformation& operator=(const Poisson_deformation&) = delete;

  /// \name Boundary conditions
  /// @{

  /// Adds a fixed condition over `vertices` (descriptors of the mesh, in
  /// curve order for a curve) of the given shape. Throws `Invalid_input`,
  /// naming the vertex, if one is out of range, given twice, already in
  /// another condition, or the set does not have the declared shape.
  template <class VertexRange>
  Condition add_fixed(const VertexRange& vertices, Condition_shape shape = Condition_shape::Region,
                      const Propagation_settings& propagation = Propagation_settings())
  {
    return add(Condition_kind::Fixed, vertices, shape, propagation);
  }

  /// Adds an editable condition; as `add_fixed()`.
  template <class VertexRange>
  Condition add_editable(const VertexRange& vertices, Condition_shape shape = Condition_shape::Region,
                         const Propagation_settings& propagation = Propagation_settings())
  {
    return add(Condition_kind::Editable, vertices, shape, propagation);
  }

  /// Removes a condition; its vertices become free (the next `deform()`
  /// refactors).
  void remove(Condition c)
  {
    Data& d = at(c);
    for(int v : d.vertices) { owner_[std::size_t(v)] = -1; slot_[std::size_t(v)] = -1; }
    d.alive = false;
    d.vertices.clear();
    solver_.reset();
  }

  /// Changes how a condition propagates (weighting, strength, radius);
  /// distances are kept, the factorization too.
  void set_propagation(Condition c, const Propagation_settings& p)
  {
    Data& d = at(c);
    check_propagation(p);
    d.propagation = p;
    resolve_propagation(d);
  }

  /// The number of vertices of condition `c`.
  std::size_t size(Condition c) const { return at(c).vertices.size(); }
  /// The `k`-th vertex of condition `c`, as an index into the mesh's vertices.
  std::size_t vertex_index(Condition c, std::size_t k) const { return std::size_t(at(c).vertices.at(k)); }
  /// The current target position of the `k`-th vertex of `c`.
  Eigen::Vector3d position(Condition c, std::size_t k) const { return at(c).P.at(k); }
  /// The current local frame of the `k`-th vertex of `c` (columns: normal,
  /// tangent, binormal); the original frame before any edit.
  Eigen::Matrix3d frame(Condition c, std::size_t k) const { const Data& d = at(c); return d.R.at(k) * d.F0.at(k); }
  /// The current scale factor of the `k`-th vertex of `c` (1 before any edit).
  double scale_factor(Condition c, std::size_t k) const { return at(c).s.at(k); }
  /// The strength of condition `c` at every vertex (1 on its own vertices).
  const std::vector<double>& strength(Condition c) const { return at(c).strength; }
  /// The distance along the original mesh from every vertex to condition `c`.
  const std::vector<double>& distance(Condition c) const { return at(c).dmin; }
  /// The mesh vertex of index `i` (for building vertex ranges).
  vertex_descriptor vertex(std::size_t i) const { return mesh_.vertex(i); }
  /// @}

  /// \name Edits (editable conditions only; `Invalid_input` otherwise, or on
  /// a non-finite value, a non-positive scale, a matrix that is not a rotation)
  /// @{

  /// Translates every vertex of `c`; frames and scales unchanged.
  void translate(Condition c, const Eigen::Vector3d& t)
  {
    Data& d = editable(c, "translate");
    check_finite(t, "translate: the translation");
    for(Eigen::Vector3d& p : d.P) p += t;
  }

  /// Rotates every vertex of `c` by `R` about `centre`, and their frames.
  void rotate(Condition c, const Eigen::Matrix3d& R, const Eigen::Vector3d& centre)
  {
    Data& d = editable(c, "rotate");
    check_rotation(R, "rotate");
    check_finite(centre, "rotate: the centre");
    for(std::size_t k = 0; k < d.P.size(); ++k)
    {
      d.P[k] = centre + R * (d.P[k] - centre);
      d.R[k] = R * d.R[k];
    }
  }

  /// Scales every vertex of `c` by `s > 0` about `centre`, and their scale factors.
  void scale(Condition c, double s, const Eigen::Vector3d& centre)
  {
    Data& d = editable(c, "scale");
    if(!(s > 0.0) || !std::isfinite(s)) throw Invalid_input("scale: the factor must be positive and finite");
    check_finite(centre, "scale: the centre");
    for(std::size_t k = 0; k < d.P.size(); ++k)
    {
      d.P[k] = centre + s * (d.P[k] - centre);
      d.s[k] *= s;
    }
  }

  /// Applies the similarity `T` (4x4, affine; upper-left block `s R` with a
  /// rotation `R` and `s > 0`) to every vertex of `c`: positions, frames and
  /// scales. Throws `Invalid_input` if `T` is not such a similarity.
  void transform(Condition c, const Eigen::Matrix4d& T)
  {
    Data& d = editable(c, "transform");
    const Eigen::Matrix3d A = T.topLeftCorner<3, 3>();
    double s = 0.0;
    Eigen::Matrix3d R;
    similarity_parts(T, s, R);
    const Eigen::Vector3d t = T.topRightCorner<3, 1>();
    for(std::size_t k = 0; k < d.P.size(); ++k)
    {
      d.P[k] = A * d.P[k] + t;
      d.R[k] = R * d.R[k];
      d.s[k] *= s;
    }
  }

  /// Rotates each vertex normal of curve condition `c` about that vertex's
  /// own tangent by `angle * profile(u)` radians, `u` in [0, 1] the arc-length
  /// parameter along the curve (0 at its first vertex; a closed curve runs
  /// back to its start at 1). Positions are kept. `profile` defaults to 1;
  /// a cosine gives the paper's Fig. 5. Throws `Invalid_input` if `c` is
  /// not a curve.
  void rotate_normals_about_tangents(Condition c, double angle,
                                     const std::function<double(double)>& profile = std::function<double(double)>())
  {
    Data& d = editable(c, "rotate_normals_about_tangents");
    if(d.shape != Condition_shape::Open_curve && d.shape != Condition_shape::Closed_curve)
      throw Invalid_input("rotate_normals_about_tangents: condition " + std::to_string(c) + " is not a curve");
    if(!std::isfinite(angle)) throw Invalid_input("rotate_normals_about_tangents: the angle is not finite");
    for(std::size_t k = 0; k < d.P.size(); ++k)
    {
      const double a = angle * (profile ? profile(d.arc[k]) : 1.0);
      if(!std::isfinite(a))
        throw Invalid_input("rotate_normals_about_tangents: the profile is not finite at vertex " +
                            std::to_string(d.vertices[k]));
      const Eigen::Vector3d tangent = (d.R[k] * d.F0[k]).col(1);
      d.R[k] = Eigen::AngleAxisd(a, tangent).toRotationMatrix() * d.R[k];
    }
  }

  /// Moves one vertex of `c` to `p`. Its frame change is read from an
  /// intermediate solve (see the manual): `deform()` first solves with the
  /// frames the conditions have, then gives each individually moved vertex
  /// the rotation that best fits its one-ring in that intermediate shape.
  void move_vertex(Condition c, vertex_descriptor v, const Eigen::Vector3d& p)
  {
    Data& d = editable(c, "move_vertex");
    check_finite(p, "move_vertex: the position");
    const std::size_t k = slot_in(c, v);
    d.P[k] = p;
    d.moved[k] = 1;
  }

  /// Sets the target frame (orthonormal, right-handed columns normal,
  /// tangent, binormal) and scale factor of every vertex of `c` (`vertex`
  /// not given) or of one of its vertices.
  void set_frame(Condition c, const Eigen::Matrix3d& frame, double scale = 1.0)
  {
    Data& d = editable(c, "set_frame");
    check_rotation(frame, "set_frame");
    check_scale(scale);
    for(std::size_t k = 0; k < d.P.size(); ++k) { d.R[k] = frame * d.F0[k].transpose(); d.s[k] = scale; d.moved[k] = 0; }
  }
  /// \copydoc set_frame
  void set_frame(Condition c, vertex_descriptor vertex, const Eigen::Matrix3d& frame, double scale = 1.0)
  {
    Data& d = editable(c, "set_frame");
    check_rotation(frame, "set_frame");
    check_scale(scale);
    const std::size_t k = slot_in(c, vertex);
    d.R[k] = frame * d.F0[k].transpose();
    d.s[k] = scale;
    d.moved[k] = 0;
  }

  /// Undoes every edit of `c` (original positions, frames and scales).
  void reset(Condition c)
  {
    Data& d = at(c);
    d.P = d.P0;
    std::fill(d.R.begin(), d.R.end(), Eigen::Matrix3d::Identity());
    std::fill(d.s.begin(), d.s.end(), 1.0);
    std::fill(d.moved.begin(), d.moved.end(), 0);
  }
  /// @}

  /// \name Solving
  /// @{

  /// The deformed positions (one row per vertex) for the current
  /// conditions, without writing anything. Throws `Invalid_input` if there
  /// is no condition, `Solver_failure` if the solve fails.
  Point_matrix compute() const
  {
    std::vector<Eigen::Quaterniond> qc;
    std::vector<double> sc;
    std::vector<bool> constrained;
    Eigen::MatrixXd x = constrained_values(constrained);
    ensure_solver(constrained);
    report_.solves = 0;

    const bool naive = settings_.mode == Editing_mode::Naive;
    constrained_changes(qc, sc);
    if(!naive && any_moved())
    {
      const Point_matrix Y = solve_with(qc, sc, x, false);
      refit_moved(Y, qc);
    }
    return solve_with(qc, sc, x, naive);
  }

  /// The propagation alone (Yu et al. 2004, 3.3): the rotation and scale the
  /// current edit gives every vertex, left in `vertex_rotations()` and
  /// `vertex_scales()`, without factoring or solving. An individually moved
  /// vertex contributes its frame as set (no intermediate solve). Merging
  /// uses it to carry the seam's frame changes into each part. Throws
  /// `Invalid_input` if there is no condition.
  void propagate_changes() const
  {
    std::vector<bool> constrained;
    constrained_values(constrained);
    std::vector<Eigen::Quaterniond> qc;
    std::vector<double> sc;
    constrained_changes(qc, sc);
    vertex_q_.assign(n(), Eigen::Quaterniond::Identity());
    vertex_s_.assign(n(), 1.0);
    propagate(qc, sc);
  }

  /// Makes the factorization for the current constrained set now, so that
  /// the next edit costs only propagation and back-substitution (otherwise
  /// the first `compute()` or `deform()` after a change of the set does it).
  void prepare() const
  {
    std::vector<bool> constrained;
    constrained_values(constrained);
    ensure_solver(constrained);
  }

  /// Computes the deformation and writes it into the mesh given at
  /// construction. Returns true; on any failure it throws (`Invalid_input`,
  /// `Solver_failure`) with the reason and the mesh is left as it was.
  bool deform()
  {
    const Point_matrix X = compute();
    write_(X);
    return true;
  }

  /// Writes the original positions back into the mesh (conditions and
  /// edits are kept).
  void restore_original() { write_(X0_); }

  /// The original positions.
  const Point_matrix& original_points() const { return X0_; }
  /// The mesh's triangles as index triples.
  const std::vector<Triangle>& triangles() const { return mesh_.triangles(); }
  /// The per-vertex rotations and scales of the last propagation (the maps
  /// of the last solve; identity in naive mode).
  const std::vector<Eigen::Quaterniond>& vertex_rotations() const { return vertex_q_; }
  /// \copydoc vertex_rotations
  const std::vector<double>& vertex_scales() const { return vertex_s_; }
  /// What the last solve did.
  const Deformation_report& report() const { return report_; }
  /// The settings.
  const Deformation_settings& settings() const { return settings_; }
  /// Changes the settings (the distance method only takes effect for
  /// conditions added afterwards).
  void set_settings(const Deformation_settings& s) { check_settings(s); settings_ = s; }
  /// @}

private:
  struct Data
  {
    bool alive = true;
    Condition_kind kind = Condition_kind::Fixed;
    Condition_shape shape = Condition_shape::Region;
    Propagation_settings propagation;
    std::vector<int> vertices;
    std::vector<Eigen::Vector3d> P0, P;
    std::vector<Eigen::Matrix3d> F0, R;
    std::vector<double> s, arc;
    std::vector<char> moved;
    // Cached from the original mesh.
    std::vector<double> dmin, strength;
    std::vector<int> nearest;
    double radius = 0.0, sigma = 0.0;
    // Distance sources of Linear / Gaussian weighting (made on first need).
    std::vector<int> samples;           // positions in `vertices`
    std::vector<int> cell;              // per constrained vertex: its sample slot
    std::vector<float> weights;         // n x samples, rows normalized
    bool weights_ready = false;
  };

  std::size_t n() const { return mesh_.number_of_vertices(); }

  static void check_settings(const Deformation_settings& s)
  {
    if(s.rotation_refinements < 0)
      throw Invalid_input("deformation settings: rotation_refinements must be 0 or more, got " +
                          std::to_string(s.rotation_refinements));
    if(s.max_distance_sources < 1)
      throw Invalid_input("deformation settings: max_distance_sources must be at least 1");
  }

  static void check_propagation(const Propagation_settings& p)
  {
    if(!(p.sigma_d >= 0.0) || !std::isfinite(p.sigma_d))
      throw Invalid_input("propagation: sigma_d must be 0 (automatic) or positive and finite, got " +
                          std::to_string(p.sigma_d));
    if(!(p.influence_radius >= 0.0) || (std::isinf(p.influence_radius) && p.strength != Strength_field::Constant))
      throw Invalid_input("propagation: the influence radius must be 0 (automatic) or positive, and finite "
                          "unless the strength is constant; got " + std::to_string(p.influence_radius));
  }

  static void check_finite(const Eigen::Vector3d& v, const std::string& what)
  {
    if(!v.allFinite()) throw Invalid_input(what + " is not finite");
  }

  static void check_scale(double s)
  {
    if(!(s > 0.0) || !std::isfinite(s)) throw Invalid_input("set_frame: the scale must be positive and finite");
  }

  static void check_rotation(const Eigen::Matrix3d& R, const std::string& what)
  {
    if(!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0)
      throw Invalid_input(what + ": the matrix is not a rotation (orthonormal, determinant +1)");
  }

  // T's linear part as s R; throws if it is not a similarity.
  static void similarity_parts(const Eigen::Matrix4d& T, double& s, Eigen::Matrix3d& R)
  {
    if(!T.allFinite()) throw Invalid_input("transform: the matrix is not finite");
    if((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
      throw Invalid_input("transform: the last row of the matrix must be 0 0 0 1");
    const Eigen::Matrix3d A = T.topLeftCorner<3, 3>();
    const double det = A.determinant();
    if(!(det > 0.0))
      throw Invalid_input("transform: the matrix is singular or a reflection (determinant " + std::to_string(det) + ")");
    s = std::cbrt(det);
    R = A / s;
    // Files print matrices to about six digits: accept that much rounding,
    // and use the nearest rotation for the frames.
    if((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-4)
      throw Invalid_input("transform: the matrix is not a rotation times a uniform scale");
    R = polar_decomposition(R).R;
  }

  const Data& at(Condition c) const
  {
    if(c >= conditions_.size() || !conditions_[c].alive)
      throw Invalid_input("condition " + std::to_string(c) + " does not exist");
    return conditions_[c];
  }
  Data& at(Condition c) { return const_cast<Data&>(static_cast<const Poisson_deformation&>(*this).at(c)); }

  Data& editable(Condition c, const char* what)
  {
    Data& d = at(c);
    if(d.kind != Condition_kind::Editable)
      throw Invalid_input(std::string(what) + ": condition " + std::to_string(c) + " is fixed");
    return d;
  }

  // The position of vertex v in condition c (Invalid_input if it is not there).
  std::size_t slot_in(Condition c, vertex_descriptor v) const
  {
    const std::size_t i = index_of_(v);
    if(i >= n() || owner_[i] != int(c))
      throw Invalid_input("vertex " + std::to_string(i) + " is not in condition " + std::to_string(c));
    return std::size_t(slot_[i]);
  }

  void build_rings() { rings_ = internal::vertex_rings(n(), mesh_.triangles()); }

  bool adjacent(int a, int b) const
  {
    const std::vector<int>& r = rings_[std::size_t(a)];
    return std::binary_search(r.begin(), r.end(), b);
  }

  template <class VertexRange>
  Condition add(Condition_kind kind, const VertexRange& range, Condition_shape shape, const Propagation_settings& p)
  {
    check_propagation(p);
    Data d;
    d.kind = kind;
    d.shape = shape;
    d.propagation = p;
    const Condition id = conditions_.size();
    std::vector<char> mine(n(), 0);
    for(vertex_descriptor v : range)
    {
      const std::size_t i = index_of_(v);
      if(i >= n())
        throw Invalid_input("condition: vertex index " + std::to_string(i) + " is out of range (" +
                            std::to_string(n()) + " vertices)");
      if(mine[i]) throw Invalid_input("condition: vertex " + std::to_string(i) + " is given twice");
      if(owner_[i] >= 0)
        throw Invalid_input("condition: vertex " + std::to_string(i) + " is already in condition " +
                            std::to_string(owner_[i]));
      mine[i] = 1;
      d.vertices.push_back(int(i));
    }
    check_shape(d);
    if(rings_[std::size_t(d.vertices.front())].empty())
      throw Invalid_input("condition: vertex " + std::to_string(d.vertices.front()) + " is on no face");

    const std::size_t m = d.vertices.size();
    d.P0.resize(m);
    for(std::size_t k = 0; k < m; ++k) d.P0[k] = X0_.row(d.vertices[k]).transpose();
    d.P = d.P0;
    d.R.assign(m, Eigen::Matrix3d::Identity());
    d.s.assign(m, 1.0);
    d.moved.assign(m, 0);
    build_frames(d);

    // Distances on the original mesh, once per condition.
    if(!distances_ || distances_->method() != settings_.distances)
      distances_ = std::make_unique<Vertex_distances>(X0_, mesh_.triangles(), settings_.distances);
    d.dmin = distances_->from(d.vertices, &d.nearest);
    resolve_propagation(d);

    for(std::size_t k = 0; k < m; ++k)
    {
      owner_[std::size_t(d.vertices[k])] = int(id);
      slot_[std::size_t(d.vertices[k])] = int(k);
    }
    conditions_.push_back(std::move(d));
    solver_.reset();
    return id;
  }

  void check_shape(const Data& d) const
  {
    const std::vector<int>& V = d.vertices;
    if(V.empty()) throw Invalid_input("condition: no vertex given");
    auto name = [](int v) { return std::to_string(v); };
    switch(d.shape)
    {
    case Condition_shape::Vertex:
      if(V.size() != 1) throw Invalid_input("condition: a vertex condition has one vertex, got " + std::to_string(V.size()));
      break;
    case Condition_shape::Open_curve:
    case Condition_shape::Closed_curve:
    {
      const bool closed = d.shape == Condition_shape::Closed_curve;
      if(V.size() < (closed ? 3u : 2u))
        throw Invalid_input(std::string("condition: a") + (closed ? " closed curve needs 3" : "n open curve needs 2") +
                            " vertices, got " + std::to_string(V.size()));
      for(std::size_t k = 0; k + 1 < V.size(); ++k)
        if(!adjacent(V[k], V[k + 1]))
          throw Invalid_input("condition: curve vertices " + name(V[k]) + " and " + name(V[k + 1]) +
                              " do not share an edge");
      if(closed && !adjacent(V.back(), V.front()))
        throw Invalid_input("condition: the closed curve's last vertex " + name(V.back()) + " and first vertex " +
                            name(V.front()) + " do not share an edge");
      break;
    }
    case Condition_shape::Region:
    {
      std::vector<char> in(n(), 0), seen(n(), 0);
      for(int v : V) in[std::size_t(v)] = 1;
      std::vector<int> stack(1, V.front());
      seen[std::size_t(V.front())] = 1;
      while(!stack.empty())
      {
        const int v = stack.back();
        stack.pop_back();
        for(int w : rings_[std::size_t(v)])
          if(in[std::size_t(w)] && !seen[std::size_t(w)]) { seen[std::size_t(w)] = 1; stack.push_back(w); }
      }
      for(int v : V)
        if(!seen[std::size_t(v)])
          throw Invalid_input("condition: region vertex " + name(v) + " is not connected to vertex " +
                              name(V.front()) + " through the region's edges");
      break;
    }
    }
  }

  // Frames [normal, tangent, binormal] of the original mesh; the tangent
  // follows a curve, elsewhere the direction to the first ring neighbour.
  void build_frames(Data& d) const
  {
    const std::size_t m = d.vertices.size();
    const bool curve = d.shape == Condition_shape::Open_curve || d.shape == Condition_shape::Closed_curve;
    const bool closed = d.shape == Condition_shape::Closed_curve;
    if(vertex_normals_.empty()) compute_vertex_normals();
    d.F0.resize(m);
    d.arc.assign(m, 0.0);
    double length = 0.0;
    for(std::size_t k = 0; k < m; ++k)
    {
      const Eigen::Vector3d nrm = vertex_normals_[std::size_t(d.vertices[k])];
      Eigen::Vector3d dir;
      if(curve)
      {
        const std::size_t prev = k > 0 ? k - 1 : (closed ? m - 1 : k);
        const std::size_t next = k + 1 < m ? k + 1 : (closed ? 0 : k);
        dir = d.P0[next] - d.P0[prev];
        if(k > 0) length += (d.P0[k] - d.P0[k - 1]).norm();
        d.arc[k] = length;
      }
      else
        dir = X0_.row(rings_[std::size_t(d.vertices[k])].front()).transpose() - d.P0[k];
      d.F0[k] = orthonormal_frame(nrm, dir);
    }
    if(curve)
    {
      const double total = length + (closed ? (d.P0.front() - d.P0.back()).norm() : 0.0);
      if(total > 0.0) for(double& u : d.arc) u /= total;
    }
  }

  static Eigen::Matrix3d orthonormal_frame(Eigen::Vector3d nrm, Eigen::Vector3d dir)
  {
    if(!(nrm.norm() > 0.0)) nrm = Eigen::Vector3d::UnitZ();
    nrm.normalize();
    dir -= dir.dot(nrm) * nrm;
    if(!(dir.norm() > 1e-12 * (1.0 + dir.norm())))
    {
      Eigen::Index k;
      nrm.cwiseAbs().minCoeff(&k);
      dir = nrm.cross(Eigen::Vector3d::Unit(k));
    }
    dir.normalize();
    Eigen::Matrix3d F;
    F.col(0) = nrm;
    F.col(1) = dir;
    F.col(2) = nrm.cross(dir);
    return F;
  }

  void compute_vertex_normals() const
  {
    vertex_normals_.assign(n(), Eigen::Vector3d::Zero());
    for(const Triangle& t : mesh_.triangles())
    {
      const Eigen::Vector3d a = X0_.row(t[0]), b = X0_.row(t[1]), c = X0_.row(t[2]);
      const Eigen::Vector3d area_normal = (b - a).cross(c - a);
      for(int k = 0; k < 3; ++k) vertex_normals_[std::size_t(t[k])] += area_normal;
    }
  }

  // Radius, sigma and the strength field of a condition from its distances.
  void resolve_propagation(Data& d) const
  {
    const Propagation_settings& p = d.propagation;
    double far = 0.0;
    for(double x : d.dmin)
      if(std::isfinite(x)) far = std::max(far, x);
    // Automatic: just beyond the farthest reachable vertex, so that every
    // reachable vertex has a (possibly tiny) positive strength.
    d.radius = p.influence_radius > 0.0 ? p.influence_radius : far * (1.0 + 1e-9);
    d.sigma = p.sigma_d > 0.0 ? p.sigma_d : 5.0 * mean_edge_;
    d.strength.assign(n(), 0.0);
    for(std::size_t v = 0; v < n(); ++v)
    {
      const double x = d.dmin[v];
      if(!std::isfinite(x)) continue;
      if(x == 0.0) { d.strength[v] = 1.0; continue; }
      if(!(d.radius > 0.0) || x > d.radius) continue;
      switch(p.strength)
      {
      case Strength_field::Constant: d.strength[v] = 1.0; break;
      case Strength_field::Linear: d.strength[v] = 1.0 - x / d.radius; break;
      case Strength_field::Cosine: d.strength[v] = 0.5 * (1.0 + std::cos(M_PI * x / d.radius)); break;
      }
    }
    d.weights_ready = false;
    d.weights.clear();
  }

  // Farthest-point samples of a condition and the normalized weight of each
  // sample at every vertex (Linear: 1/d; Gaussian around d_min).
  void prepare_weights(Data& d) const
  {
    if(d.weights_ready) return;
    const std::size_t m = d.vertices.size();
    const std::size_t K = std::min(m, settings_.max_distance_sources);
    std::vector<std::vector<double>> field;
    d.samples.clear();
    if(K == m)
      for(std::size_t k = 0; k < m; ++k) d.samples.push_back(int(k));
    else
    {
      std::vector<double> to_set(m, std::numeric_limits<double>::infinity());
      int next = 0;
      for(std::size_t k = 0; k < K; ++k)
      {
        d.samples.push_back(next);
        field.push_back(distances_->from({d.vertices[std::size_t(next)]}));
        const std::vector<double>& f = field.back();
        for(std::size_t j = 0; j < m; ++j) to_set[j] = std::min(to_set[j], f[std::size_t(d.vertices[j])]);
        next = int(std::max_element(to_set.begin(), to_set.end()) - to_set.begin());
      }
    }
    if(field.empty())
      for(int k : d.samples) field.push_back(distances_->from({d.vertices[std::size_t(k)]}));
    d.cell.assign(m, 0);
    for(std::size_t j = 0; j < m; ++j)
    {
      double best = std::numeric_limits<double>::infinity();
      for(std::size_t k = 0; k < K; ++k)
        if(field[k][std::size_t(d.vertices[j])] < best) { best = field[k][std::size_t(d.vertices[j])]; d.cell[j] = int(k); }
    }
    d.weights.assign(n() * K, 0.0f);
    const double tiny = 1e-12 * (mean_edge_ > 0.0 ? mean_edge_ : 1.0);
    const bool gauss = d.propagation.weighting == Weighting_scheme::Gaussian;
    for(std::size_t v = 0; v < n(); ++v)
    {
      if(!std::isfinite(d.dmin[v])) continue;
      double total = 0.0;
      float* w = &d.weights[v * K];
      for(std::size_t k = 0; k < K; ++k)
      {
        const double x = field[k][v];
        double wk = 0.0;
        if(std::isfinite(x))
          wk = gauss ? std::exp(-(x - d.dmin[v]) * (x - d.dmin[v]) / (2.0 * d.sigma * d.sigma)) : 1.0 / std::max(x, tiny);
        w[k] = float(wk);
        total += wk;
      }
      if(total > 0.0) for(std::size_t k = 0; k < K; ++k) w[k] = float(w[k] / total);
    }
    d.weights_ready = true;
  }

  bool any_moved() const
  {
    for(const Data& d : conditions_)
      if(d.alive && std::find(d.moved.begin(), d.moved.end(), 1) != d.moved.end()) return true;
    return false;
  }

  // Dirichlet values (rows of constrained vertices) and the constraint flags.
  Eigen::MatrixXd constrained_values(std::vector<bool>& constrained) const
  {
    Eigen::MatrixXd x = X0_;
    constrained.assign(n(), false);
    std::size_t count = 0;
    for(const Data& d : conditions_)
    {
      if(!d.alive) continue;
      ++count;
      for(std::size_t k = 0; k < d.vertices.size(); ++k)
      {
        x.row(d.vertices[k]) = d.P[k].transpose();
        constrained[std::size_t(d.vertices[k])] = true;
      }
    }
    if(count == 0) throw Invalid_input("deform: no boundary condition has been added");
    report_.conditions = count;
    return x;
  }

  void ensure_solver(const std::vector<bool>& constrained) const
  {
    if(solver_) return;
    solver_ = std::make_unique<Poisson_solver<SolverTraits>>(*ops_, constrained, traits_);
    ++report_.factorizations;
    report_.constrained_vertices = std::size_t(std::count(constrained.begin(), constrained.end(), true));
    report_.free_vertices = n() - report_.constrained_vertices;
    report_.unconstrained_components.clear();
    std::vector<char> touched(ops_->number_of_components(), 0);
    const std::vector<int>& comp = ops_->vertex_components();
    for(std::size_t i = 0; i < n(); ++i)
      if(constrained[i]) touched[std::size_t(comp[i])] = 1;
    std::vector<char> listed(touched.size(), 0);
    for(std::size_t i = 0; i < n(); ++i)
    {
      const std::size_t c = std::size_t(comp[i]);
      if(!touched[c] && !listed[c]) { listed[c] = 1; report_.unconstrained_components.push_back(i); }
    }
  }

  // The rotation and scale of every constrained vertex's frame change.
  void constrained_changes(std::vector<Eigen::Quaterniond>& q, std::vector<double>& s) const
  {
    q.assign(n(), Eigen::Quaterniond::Identity());
    s.assign(n(), 1.0);
    for(const Data& d : conditions_)
      if(d.alive)
        for(std::size_t k = 0; k < d.vertices.size(); ++k)
        {
          q[std::size_t(d.vertices[k])] = Eigen::Quaterniond(d.R[k]).normalized();
          s[std::size_t(d.vertices[k])] = d.s[k];
        }
  }

  // Individually moved vertices: the rotation fitting their one-ring from
  // the original to the intermediate shape Y.
  void refit_moved(const Point_matrix& Y, std::vector<Eigen::Quaterniond>& q) const
  {
    for(const Data& d : conditions_)
      if(d.alive)
        for(std::size_t k = 0; k < d.vertices.size(); ++k)
        {
          if(!d.moved[k]) continue;
          const int i = d.vertices[k];
          Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
          for(int j : rings_[std::size_t(i)])
            H += (Y.row(j) - Y.row(i)).transpose() * (X0_.row(j) - X0_.row(i));
          q[std::size_t(i)] = Eigen::Quaterniond(polar_decomposition(H).R).normalized();
        }
  }

  Eigen::Quaterniond average(const Eigen::Quaterniond* q, const double* w, std::size_t k) const
  {
    std::size_t best = 0, used = 0;
    for(std::size_t i = 0; i < k; ++i)
      if(w[i] > 0.0) { ++used; if(w[i] > w[best] || w[best] == 0.0) best = i; }
    if(used == 1) return q[best];
    if(settings_.averaging == Quaternion_averaging::Sequential_slerp)
    {
      Eigen::Quaterniond acc = q[best];
      double total = 0.0;
      for(std::size_t i = 0; i < k; ++i)
      {
        if(!(w[i] > 0.0)) continue;
        total += w[i];
        acc = total == w[i] ? q[i] : slerp(acc, q[i], w[i] / total);
      }
      return acc;
    }
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    for(std::size_t i = 0; i < k; ++i)
      if(w[i] > 0.0) M.noalias() += w[i] * q[i].coeffs() * q[i].coeffs().transpose();
    return quaternion_average_from_moment(M, q[best]);
  }

  // A condition's rotation and log-scale at every vertex (its propagated
  // change, before strengths are applied).
  void condition_field(Data& d, std::vector<Eigen::Quaterniond>& qf, std::vector<double>& lf,
                       const std::vector<Eigen::Quaterniond>& qc, const std::vector<double>& sc) const
  {
    const std::size_t m = d.vertices.size();
    qf.assign(n(), Eigen::Quaterniond::Identity());
    lf.assign(n(), 0.0);
    if(d.kind == Condition_kind::Fixed) return;
    std::vector<Eigen::Quaterniond> qv(m);
    std::vector<double> lv(m);
    bool same = true;
    for(std::size_t k = 0; k < m; ++k)
    {
      qv[k] = qc[std::size_t(d.vertices[k])];
      lv[k] = std::log(sc[std::size_t(d.vertices[k])]);
      same = same && qv[k].coeffs() == qv[0].coeffs() && lv[k] == lv[0];
    }
    if(same || d.propagation.weighting == Weighting_scheme::Uniform)
    {
      std::vector<double> ones(m, 1.0);
      const Eigen::Quaterniond qa = same ? qv[0] : average(qv.data(), ones.data(), m);
      double la = 0.0;
      for(double l : lv) la += l;
      la = same ? lv[0] : la / double(m);
      std::fill(qf.begin(), qf.end(), qa);
      std::fill(lf.begin(), lf.end(), la);
      return;
    }
    if(d.propagation.weighting == Weighting_scheme::Nearest)
    {
      for(std::size_t v = 0; v < n(); ++v)
        if(d.nearest[v] >= 0) { qf[v] = qv[std::size_t(d.nearest[v])]; lf[v] = lv[std::size_t(d.nearest[v])]; }
      return;
    }
    prepare_weights(d);
    const std::size_t K = d.samples.size();
    // Each sample carries the average change of its cell.
    std::vector<Eigen::Quaterniond> qs(K);
    std::vector<double> ls(K, 0.0), count(K, 0.0);
    {
      std::vector<std::vector<Eigen::Quaterniond>> members(K);
      for(std::size_t j = 0; j < m; ++j)
      {
        members[std::size_t(d.cell[j])].push_back(qv[j]);
        ls[std::size_t(d.cell[j])] += lv[j];
        count[std::size_t(d.cell[j])] += 1.0;
      }
      for(std::size_t k = 0; k < K; ++k)
      {
        std::vector<double> ones(members[k].size(), 1.0);
        qs[k] = members[k].empty() ? qv[std::size_t(d.samples[k])] : average(members[k].data(), ones.data(), ones.size());
        ls[k] = count[k] > 0.0 ? ls[k] / count[k] : lv[std::size_t(d.samples[k])];
      }
    }
    internal::for_each_index(n(), [&](std::size_t v) {
      if(!std::isfinite(d.dmin[v])) return;
      std::vector<double> w(K);
      double l = 0.0;
      for(std::size_t k = 0; k < K; ++k) { w[k] = double(d.weights[v * K + k]); l += w[k] * ls[k]; }
      qf[v] = average(qs.data(), w.data(), K);
      lf[v] = l;
    });
  }

  // One Poisson solve with the maps of the propagated changes (or the
  // identity in naive mode); x holds the Dirichlet values.
  Point_matrix solve_with(const std::vector<Eigen::Quaterniond>& qc, const std::vector<double>& sc,
                          const Eigen::MatrixXd& x_in, bool naive) const
  {
    const std::vector<Triangle>& F = mesh_.triangles();
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(n()), 3);
    vertex_q_.assign(n(), Eigen::Quaterniond::Identity());
    vertex_s_.assign(n(), 1.0);
    if(naive)
      add_guidance_divergence(*ops_, X0_, [](std::size_t) { return Eigen::Matrix3d::Identity(); }, rhs);
    else
    {
      propagate(qc, sc);
      add_guidance_divergence(*ops_, X0_, [&](std::size_t f) -> Eigen::Matrix3d {
        const Triangle& t = F[f];
        const Eigen::Quaterniond q3[3] = {vertex_q_[std::size_t(t[0])], vertex_q_[std::size_t(t[1])],
                                          vertex_q_[std::size_t(t[2])]};
        const double ones[3] = {1.0, 1.0, 1.0};
        const bool same = q3[0].coeffs() == q3[1].coeffs() && q3[0].coeffs() == q3[2].coeffs();
        const Eigen::Quaterniond qf = same ? q3[0] : average(q3, ones, 3);
        const double sf = std::cbrt(vertex_s_[std::size_t(t[0])] * vertex_s_[std::size_t(t[1])] *
                                    vertex_s_[std::size_t(t[2])]);
        return sf * qf.toRotationMatrix();
      }, rhs);
    }
    Eigen::MatrixXd x = x_in;
    solver_->solve(rhs, x);
    ++report_.solves;
    for(int pass = 0; !naive && pass < settings_.rotation_refinements; ++pass)
    {
      const Point_matrix X = x;
      rhs.setZero();
      add_guidance_divergence(*ops_, X0_, [&](std::size_t f) -> Eigen::Matrix3d {
        const Triangle& t = F[f];
        Eigen::Matrix3d H;
        if(!deformation_gradient(X0_.row(t[0]).transpose(), X0_.row(t[1]).transpose(), X0_.row(t[2]).transpose(),
                                 X.row(t[0]).transpose(), X.row(t[1]).transpose(), X.row(t[2]).transpose(), H))
          return Eigen::Matrix3d::Identity();
        const double sf = std::cbrt(vertex_s_[std::size_t(t[0])] * vertex_s_[std::size_t(t[1])] *
                                    vertex_s_[std::size_t(t[2])]);
        return sf * polar_decomposition(H).R;
      }, rhs);
      x = x_in;
      solver_->solve(rhs, x);
      ++report_.solves;
    }
    return x;
  }

  // Per-vertex rotations and scales: a constrained vertex keeps its own; a
  // free vertex averages every condition's field weighted by its strength
  // there (fixed conditions as the identity), identity where none reaches.
  void propagate(const std::vector<Eigen::Quaterniond>& qc, const std::vector<double>& sc) const
  {
    std::vector<Data*> live;
    for(Data& d : conditions_) if(d.alive) live.push_back(&d);
    const std::size_t B = live.size();
    std::vector<std::vector<Eigen::Quaterniond>> qf(B);
    std::vector<std::vector<double>> lf(B);
    for(std::size_t b = 0; b < B; ++b) condition_field(*live[b], qf[b], lf[b], qc, sc);
    internal::for_each_index(n(), [&](std::size_t v) {
      if(owner_[v] >= 0) { vertex_q_[v] = qc[v]; vertex_s_[v] = sc[v]; return; }
      std::vector<Eigen::Quaterniond> q(B);
      std::vector<double> w(B);
      double total = 0.0, l = 0.0;
      for(std::size_t b = 0; b < B; ++b)
      {
        q[b] = qf[b][v];
        w[b] = live[b]->strength[v];
        total += w[b];
        l += w[b] * lf[b][v];
      }
      if(!(total > 0.0)) return;
      vertex_q_[v] = average(q.data(), w.data(), B);
      vertex_s_[v] = std::exp(l / total);
    });
  }

  internal::Indexed_mesh<TriangleMesh> mesh_;
  Deformation_settings settings_;
  Point_matrix X0_;
  double mean_edge_ = 0.0;
  std::function<std::size_t(vertex_descriptor)> index_of_;
  std::function<void(const Point_matrix&)> write_;
  std::unique_ptr<Discrete_operators> ops_;
  std::vector<std::vector<int>> rings_;
  std::vector<int> owner_, slot_;
  mutable std::vector<Data> conditions_;   // mutable: weights are made on first need
  mutable std::vector<Eigen::Vector3d> vertex_normals_;
  std::unique_ptr<Vertex_distances> distances_;
  SolverTraits traits_;
  mutable std::unique_ptr<Poisson_solver<SolverTraits>> solver_;
  mutable std::vector<Eigen::Quaterniond> vertex_q_;
  mutable std::vector<double> vertex_s_;
  mutable Deformation_report report_;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// One-call deformation: holds `fixed_vertices` still, applies the
/// similarity `transformation` (4x4; rotation times uniform scale, plus
/// translation) to `handle_vertices` and their frames, propagates, and
/// writes the result into `tm`. Both ranges are regions (connected
/// vertex sets); a range may be empty for `fixed_vertices`. Named
/// parameters: `vertex_point_map`, `vertex_index_map`, `face_index_map`,
/// `sparse_linear_solver`, and `PME::parameters::deformation_settings`,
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
  using Traits = typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::sparse_linear_solver_t,
                                                                    NamedParameters, Default_solver_traits>::type;
  const Deformation_settings settings =
    choose_parameter(get_parameter(np, internal_np::deformation_settings), Deformation_settings());
  const Propagation_settings propagation =
    choose_parameter(get_parameter(np, internal_np::propagation_settings), Propagation_settings());
  Poisson_deformation<TriangleMesh, Traits> deformation(tm, settings, np);
  if(std::begin(fixed_vertices) != std::end(fixed_vertices))
    deformation.add_fixed(fixed_vertices, Condition_shape::Region, propagation);
  const auto handle = deformation.add_editable(handle_vertices, Condition_shape::Region, propagation);
  deformation.transform(handle, transformation);
  deformation.deform();
  return deformation.report();
}

} // namespace Poisson_mesh_editing

#endif // PME_POISSON_DEFORMATION_H
