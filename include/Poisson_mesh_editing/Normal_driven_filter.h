// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_NORMAL_DRIVEN_FILTER_H
#define PME_NORMAL_DRIVEN_FILTER_H

/// \file Normal_driven_filter.h
/// Normal-driven smoothing and denoising (Yu et al. 2004, 4.3).

// Normal-driven smoothing and denoising (Yu et al. 2004, section 4.3) on
// the shared engine. How this algorithm chooses its per-face maps: filter
// the face normals (bilateral: distance and normal angle; or Gaussian on
// distance only), then each face's map is the minimal rotation taking its
// normal onto the filtered one. One screened Poisson solve per iteration
// puts the rotated faces back together.

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/filter_settings.h>
#include <Poisson_mesh_editing/internal/filtering/Normal_filter_core.h>
#include <Poisson_mesh_editing/named_parameters.h>
#include <Poisson_mesh_editing/normal_filters/Automatic_normal_filter.h>
#include <Poisson_mesh_editing/normal_filters/Bilateral_normal_filter.h>
#include <Poisson_mesh_editing/normal_filters/Guided_normal_filter.h>
#include <Poisson_mesh_editing/mesh_checks.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

namespace internal {

// A `normal_filter` parameter as a shared pointer: a model by value is copied.
template <class Filter>
std::shared_ptr<const Normal_filter> shared_filter(const std::shared_ptr<Filter>& f)
{
  return f;
}
template <class Filter>
std::shared_ptr<const Normal_filter> shared_filter(const Filter& f)
{
  static_assert(std::is_base_of<Normal_filter, Filter>::value, "normal_filter: a model of Normal_filter");
  return std::make_shared<Filter>(f);
}

// The settings a one-call function reads from its named parameters:
// `PME::parameters::filter_settings(s)` as the base, then CGAL's
// `number_of_iterations` and our `normal_filter`; `sigma_f`, `sigma_g` and
// `neighborhood_rings` choose the guided filter (smoothing: the Gaussian)
// with those parameters, the others at their defaults.
template <class NamedParameters>
Normal_filter_settings settings_from(const NamedParameters& np, bool smoothing)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  Normal_filter_settings s = choose_parameter(get_parameter(np, internal_np::filter_settings), Normal_filter_settings());
  if constexpr(!is_default_parameter<NamedParameters, CGAL::internal_np::number_of_iterations_t>::value)
  {
    // Taken as given: a fractional count is refused, not truncated.
    const double k = double(get_parameter(np, CGAL::internal_np::number_of_iterations));
    if(!(k >= 1.0 && k <= 1e9 && k == std::floor(k)))
      throw Invalid_input("normal filter: number_of_iterations must be a whole number of at least 1, got " +
                          internal::number_text(k));
    s.iterations = int(k);
  }
  constexpr bool sigma_f_given = !is_default_parameter<NamedParameters, internal_np::sigma_f_t>::value;
  constexpr bool sigma_g_given = !is_default_parameter<NamedParameters, internal_np::sigma_g_t>::value;
  constexpr bool rings_given = !is_default_parameter<NamedParameters, internal_np::neighborhood_rings_t>::value;
  constexpr bool filter_given = !is_default_parameter<NamedParameters, internal_np::normal_filter_t>::value;
  if constexpr(filter_given) s.filter = internal::shared_filter(get_parameter(np, internal_np::normal_filter));
  if(smoothing && !filter_given)
  {
    Gaussian_normal_filter::Parameters p;
    p.sigma_s = choose_parameter(get_parameter(np, internal_np::sigma_f), p.sigma_s);
    p.rings = choose_parameter(get_parameter(np, internal_np::neighborhood_rings), p.rings);
    s.filter = std::make_shared<Gaussian_normal_filter>(p);
  }
  else if(sigma_f_given || sigma_g_given || rings_given)
  {
    if(filter_given)
      throw Invalid_input("normal filter: sigma_f, sigma_g and neighborhood_rings set the guided filter's parameters; "
                          "with normal_filter, give them to its constructor");
    Guided_normal_filter::Parameters p;
    p.sigma_s = choose_parameter(get_parameter(np, internal_np::sigma_f), p.sigma_s);
    p.sigma_r = choose_parameter(get_parameter(np, internal_np::sigma_g), p.sigma_r);
    p.rings = choose_parameter(get_parameter(np, internal_np::neighborhood_rings), p.rings);
    s.filter = std::make_shared<Guided_normal_filter>(p);
  }
  return s;
}

// Selects the filter's constructor that takes resolved settings.
struct Resolved_settings
{};

} // namespace internal

/// \ingroup PkgPoissonMeshEditingDenoising
/// Normal-driven filtering of one triangle mesh, keeping its factorization
/// for repeated runs.
///
/// The Poisson operators are built on the mesh as given to the constructor,
/// and the factored matrix depends only on them, on the vertices that may not
/// move (constrained, or outside the region) and on the anchoring. So all
/// iterations, and repeated `compute()` calls, reuse one factorization; a new
/// object (a refactorization) is needed when the mesh, the fixed vertices,
/// the region, the anchoring or the screening weight change. `sigma_f`,
/// `sigma_g` and the iteration counts can change between runs
/// (`set_settings()`) without refactoring.
///
/// \tparam TriangleMesh a model of `FaceGraph` with triangle faces
/// \tparam SolverTraits a sparse solver traits (see doc/solvers.md)
template <class TriangleMesh, class SolverTraits = Default_solver_traits>
class Normal_driven_filter
{
public:
  /// Vertex descriptor of the mesh type.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// Face descriptor of the mesh type.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// `progress(done, total)`, called after each Poisson solve.
  using Progress_callback = std::function<void(std::size_t, std::size_t)>;

  /// Reads the whole of `tm` and factors the system. On a mesh of 65,536
  /// faces or more (and while that takes at most 5% of the memory the
  /// process can reach), the first iteration's right-hand side is computed
  /// on a second thread while the system is factored, and kept for the
  /// first `compute()` with the filter's buffers that computed it (about 250
  /// bytes per face; the same result, to the bit, as computing it there).
  /// \param tm the mesh to filter (read only; see `write()`)
  /// \param np optional named parameters, in CGAL's form: the settings as
  ///        `PME::parameters::filter_settings(s)` (default
  ///        `Normal_filter_settings()`, checked), the parameters of
  ///        `denoise_by_normals()` (`normal_filter`, `number_of_iterations`,
  ///        `sigma_f`, `sigma_g`, `neighborhood_rings`) over it,
  ///        `vertex_point_map`, `vertex_index_map`, `face_index_map`,
  ///        `vertex_is_constrained_map` (vertices that must not move),
  ///        `sparse_linear_solver`
  /// \throws Invalid_input on a non-triangle face, a non-finite coordinate,
  ///         a mesh with no edge of positive length or a setting out of range
  template <class NamedParameters = CGAL::parameters::Default_named_parameters,
            std::enable_if_t<!std::is_same_v<NamedParameters, Normal_filter_settings>, int> = 0>
  explicit Normal_driven_filter(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
    : Normal_driven_filter(internal::Resolved_settings(), tm, settings_of(np), np)
  {}

  /// Filters only the faces of `region` (a range of face descriptors of
  /// `tm`): a vertex that is not a corner of a region face does not move,
  /// and the faces outside the region keep their shape, so the border of the
  /// region stays continuous. Other parameters as above.
  /// \throws Invalid_input also if `region` is empty or names a face twice
  template <class FaceRange, class NamedParameters = CGAL::parameters::Default_named_parameters,
            std::enable_if_t<!std::is_same_v<NamedParameters, Normal_filter_settings>, int> = 0>
  Normal_driven_filter(const FaceRange& region, const TriangleMesh& tm,
                       const NamedParameters& np = CGAL::parameters::default_values())
    : Normal_driven_filter(internal::Resolved_settings(), region, tm, settings_of(np), np)
  {}

  /// Not a constructor: settings are a named parameter. A call
  /// `Normal_driven_filter(tm, settings)` fails to compile with one message
  /// naming the form to use, `Normal_driven_filter(tm,
  /// PME::parameters::filter_settings(settings))`.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Normal_driven_filter(const TriangleMesh& tm, const Normal_filter_settings&,
                       const NamedParameters& = CGAL::parameters::default_values())
    : Normal_driven_filter(tm)
  {
    static_assert(!std::is_same_v<NamedParameters, NamedParameters>,
                  "Normal_driven_filter(mesh, settings): the settings are a named parameter, "
                  "Normal_driven_filter(mesh, PME::parameters::filter_settings(settings))");
  }

  /// Not a constructor: as above, for a region,
  /// `Normal_driven_filter(region, tm, PME::parameters::filter_settings(settings))`.
  template <class FaceRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Normal_driven_filter(const FaceRange& region, const TriangleMesh& tm, const Normal_filter_settings&,
                       const NamedParameters& = CGAL::parameters::default_values())
    : Normal_driven_filter(region, tm)
  {
    static_assert(!std::is_same_v<NamedParameters, NamedParameters>,
                  "Normal_driven_filter(region, mesh, settings): the settings are a named parameter, "
                  "Normal_driven_filter(region, mesh, PME::parameters::filter_settings(settings))");
  }

  /// \cond SKIP_IN_MANUAL
  // The settings resolved already (the one-call functions: smoothing's
  // defaults differ, and the pack's parameters must not apply twice).
  template <class NamedParameters>
  Normal_driven_filter(internal::Resolved_settings, const TriangleMesh& tm, const Normal_filter_settings& settings,
                       const NamedParameters& np)
    : mesh_(tm, np, "mesh")
  {
    initialize(tm, std::vector<char>(mesh_.number_of_faces(), 1), settings, np);
  }

  template <class FaceRange, class NamedParameters>
  Normal_driven_filter(internal::Resolved_settings, const FaceRange& region, const TriangleMesh& tm,
                       const Normal_filter_settings& settings, const NamedParameters& np)
    : mesh_(tm, np, "mesh")
  {
    std::vector<char> in_region(mesh_.number_of_faces(), 0);
    std::size_t count = 0;
    for(face_descriptor f : region)
    {
      const std::size_t i = mesh_.face_index(f);
      if(in_region[i]) throw Invalid_input("region: face " + std::to_string(i) + " is given twice");
      in_region[i] = 1;
      ++count;
    }
    if(count == 0) throw Invalid_input("region: no face given");
    initialize(tm, std::move(in_region), settings, np);
  }
  /// \endcond

  Normal_driven_filter(const Normal_driven_filter&) = delete;
  Normal_driven_filter& operator=(const Normal_driven_filter&) = delete;

  /// Runs `settings().iterations` iterations from the input positions and
  /// returns the result, one row per vertex index (a clean input, see
  /// `Filter_report::clean_input`, comes back unchanged). The object is unchanged.
  /// \throws Solver_failure if a solve fails
  Point_matrix compute(const Progress_callback& progress = Progress_callback()) const { return core_->run(progress); }

  /// Runs the filter and writes the result into `tm` through `np`'s
  /// `vertex_point_map`; `face_normal_map` (if given) receives the unit
  /// normals of the result. `tm` must have the connectivity of the mesh
  /// the filter was built from (checked; it may be that mesh). Nothing is
  /// written if anything fails.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Filter_report write(TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values(),
                      const Progress_callback& progress = Progress_callback()) const
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Indexed_mesh<TriangleMesh> out(tm, np, "output");
    internal::check_same_connectivity(mesh_, out);
    const Point_matrix X = compute(progress);
    auto vpm = vertex_point_map_of(tm, np);
    out.write_points(X, vpm, point_construction_of<decltype(vpm)>(np));
    write_face_normals(out, X, get_parameter(np, CGAL::internal_np::face_normal));
    Filter_report r = report();
    r.flipped_faces = flipped_faces(X);
    return r;
  }

  /// The faces that `X` (one row per vertex index) folds and the input did
  /// not: more than 90 degrees from the normal that one more pass of the
  /// filter gives them on `X`, and not so in the input. On the result of a
  /// run, the folds it made (a face the noise had turned over is not one).
  /// `disagreeing_faces(X)` gives the per-face test itself.
  std::size_t flipped_faces(const Point_matrix& X) const { return core_->folded_faces(X); }

  /// Per face of `X` (one row per vertex index), 1 where its normal is more
  /// than 90 degrees from the normal one more pass of the filter gives it:
  /// on a noisy input, the faces the noise turned over.
  std::vector<char> disagreeing_faces(const Point_matrix& X) const { return core_->disagreeing_faces(X); }

  /// The filtered normals of the shape `X` (one row per vertex index), by
  /// `settings().normal_iterations` passes of the filter; one unit vector
  /// per face (zero for a degenerate face; unchanged outside the region).
  std::vector<Eigen::Vector3d> filter_normals(const Point_matrix& X) const { return core_->filter_normals(X); }

  /// The settings in force.
  const Normal_filter_settings& settings() const { return core_->settings(); }

  /// Changes the settings that do not enter the factored matrix (`bilateral`,
  /// `sigma_f`, `sigma_g`, `rings`, `guidance`, the iteration counts).
  /// \throws Invalid_input if a setting is out of range, or if `anchoring`
  ///         or `screening_weight` differ from the object's (they need a new object)
  void set_settings(const Normal_filter_settings& s) { core_->set_settings(s); }

  /// What the filter found, and the number of iterations a run makes
  /// (`settings().iterations`: every run makes them all).
  Filter_report report() const { return core_->report(); }

  /// The triangles, by face index.
  const std::vector<Triangle>& triangles() const { return mesh_.triangles(); }
  /// The input positions, one row per vertex index.
  const Point_matrix& input_points() const { return core_->input_points(); }

  /// Throws `Invalid_input` naming the first setting out of range.
  static void check_settings(const Normal_filter_settings& s) { check_filter_settings(s); }

private:
  // The settings of a pack: `filter_settings(s)`, then the filter
  // parameters the one-call functions take (`normal_filter`,
  // `number_of_iterations`, `sigma_f`, `sigma_g`, `neighborhood_rings`).
  template <class NamedParameters>
  static Normal_filter_settings settings_of(const NamedParameters& np)
  {
    return internal::settings_from(np, false);
  }

  template <class NamedParameters>
  void initialize(const TriangleMesh& tm, std::vector<char> in_region, const Normal_filter_settings& settings,
                  const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    check_filter_settings(settings);
    auto vpm = const_vertex_point_map_of(tm, np);
    auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                CGAL::Static_boolean_property_map<vertex_descriptor, false>());
    core_ = std::make_unique<internal::Normal_filter_core<SolverTraits>>(
      mesh_.read_points(vpm), mesh_.triangles(), std::move(in_region), mesh_.read_vertex_flags(vcm), settings,
      internal::solver_traits_from<SolverTraits>(np), std::make_shared<Automatic_normal_filter>());
  }

  template <class FaceNormalMap>
  void write_face_normals(const Indexed_mesh<TriangleMesh>& out, const Point_matrix& X,
                          const FaceNormalMap& fnm) const
  {
    using Vector = typename boost::property_traits<FaceNormalMap>::value_type;
    const std::vector<Eigen::Vector3d> nx = face_normals(X, mesh_.triangles());
    for(std::size_t f = 0; f < nx.size(); ++f) put(fnm, out.face(f), Vector(nx[f].x(), nx[f].y(), nx[f].z()));
  }
  void write_face_normals(const Indexed_mesh<TriangleMesh>&, const Point_matrix&,
                          CGAL::internal_np::Param_not_found) const
  {}

  Indexed_mesh<TriangleMesh> mesh_;
  std::unique_ptr<internal::Normal_filter_core<SolverTraits>> core_;
};

namespace internal {

template <class TriangleMesh, class NamedParameters>
using Filter_solver_traits = Solver_traits_of<NamedParameters, Default_solver_traits>;

// The one-call functions: build the filter (on a region when `region` is
// given), run it and write the result into `tm`.
template <class TriangleMesh, class NamedParameters, class... Region>
Filter_report filter_in_place(TriangleMesh& tm, const NamedParameters& np, bool smoothing, const Region&... region)
{
  const Normal_driven_filter<TriangleMesh, Filter_solver_traits<TriangleMesh, NamedParameters>> filter(
    Resolved_settings(), region..., tm, settings_from(np, smoothing), np);
  return filter.write(tm, np);
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingDenoising
/// Feature-preserving denoising of the faces `faces` of `tm` (Yu et al.
/// 2004, 4.3): bilateral filtering of the face normals, minimal rotation of
/// each face onto its filtered normal, one screened Poisson solve per
/// iteration. Vertices not on a face of `faces` do not move.
///
/// \param faces a range of face descriptors of `tm` (the region to filter)
/// \param tm a triangle mesh, modified in place on success only
/// \param np optional named parameters:
///   - `PME::parameters::sigma_f(x)`: spatial sigma in mean edge lengths (default 1.0)
///   - `PME::parameters::sigma_g(x)`: normal-angle sigma in radians (default 0.2 pi)
///   - `PME::parameters::neighborhood_rings(k)`: neighbourhood of k edge-rings (default 0: by distance, 2 sigma_f)
///   - `CGAL::parameters::number_of_iterations(k)`: Poisson solves (default 5)
///   - `PME::parameters::filter_settings(s)`: every other setting (`Normal_filter_settings`)
///   - `CGAL::parameters::vertex_point_map`, `vertex_index_map`, `face_index_map` (no
///     `geom_traits` is needed: the arithmetic is in double precision, and results are
///     written as the point map's and the normal map's own value types)
///   - `CGAL::parameters::face_normal_map(m)`: receives the unit normals of the result
///   - `CGAL::parameters::vertex_is_constrained_map(m)`: vertices that must not move
///   - `CGAL::parameters::sparse_linear_solver(t)`: the solver traits
/// \throws Invalid_input on a non-triangle face, a non-finite coordinate or
///         a parameter out of range; `tm` is then unchanged
template <class FaceRange, class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Filter_report denoise_by_normals(const FaceRange& faces, TriangleMesh& tm,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::filter_in_place(tm, np, false, faces);
}

/// \ingroup PkgPoissonMeshEditingDenoising
/// `denoise_by_normals()` on every face of `tm`.
template <class TriangleMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Filter_report denoise_by_normals(TriangleMesh& tm, const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  // (The pack's type is spelled out so that a call with a face range and a
  // mesh picks the region overload.)
  return internal::filter_in_place(tm, np, false);
}

/// \ingroup PkgPoissonMeshEditingDenoising
/// Smoothing of the faces `faces` of `tm`: as `denoise_by_normals()`, but
/// the normals are filtered by a Gaussian on distance only (no normal-angle
/// weight, so sharp features round off); `sigma_g` is ignored.
template <class FaceRange, class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Filter_report smooth_by_normals(const FaceRange& faces, TriangleMesh& tm,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::filter_in_place(tm, np, true, faces);
}

/// \ingroup PkgPoissonMeshEditingDenoising
/// `smooth_by_normals()` on every face of `tm`.
template <class TriangleMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Filter_report smooth_by_normals(TriangleMesh& tm, const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return internal::filter_in_place(tm, np, true);
}

} // namespace Poisson_mesh_editing

#endif // PME_NORMAL_DRIVEN_FILTER_H
