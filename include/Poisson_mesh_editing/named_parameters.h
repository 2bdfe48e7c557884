// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_NAMED_PARAMETERS_H
#define PME_NAMED_PARAMETERS_H

// The library's own named parameters, in CGAL's form. CGAL 5.5 fixes its
// list of tags (the member functions of Named_function_parameters), but its
// get_parameter() and Lookup_named_param_def work for any tag type. So our
// tags are enums of our own, and each comes as a free function that either
// starts a pack or extends one:
//   PME::parameters::anchor_vertex(v)
//   PME::parameters::anchor_vertex(v, CGAL::parameters::vertex_point_map(vpm))
// This leans on CGAL internals (Named_function_parameters' constructor
// from a value and a base pack); it is kept here alone, and tested.

#include <CGAL/Named_function_parameters.h>

#include <type_traits>

namespace Poisson_mesh_editing {
namespace internal_np {

enum anchor_vertex_t { anchor_vertex };
enum domain_mesh_t { domain_mesh };
enum sigma_f_t { sigma_f };
enum sigma_g_t { sigma_g };
enum neighborhood_rings_t { neighborhood_rings };
enum filter_settings_t { filter_settings };
enum normal_filter_t { normal_filter };
enum deformation_settings_t { deformation_settings };
enum propagation_settings_t { propagation_settings };
enum merge_settings_t { merge_settings };

} // namespace internal_np

namespace internal {

// The solver traits a pack asks for with CGAL's `sparse_linear_solver`
// (which here carries a model of our `PoissonFactorizationTraits`), or `Default`.
template <class NamedParameters, class Default>
using Solver_traits_of = typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::sparse_linear_solver_t,
                                                                            NamedParameters, Default>::type;

// The `sparse_linear_solver` object of a pack (a default-constructed one
// if absent); it must be of the class's SolverTraits type.
template <class SolverTraits, class NamedParameters>
SolverTraits solver_traits_from(const NamedParameters& np)
{
  constexpr bool agree = std::is_same<Solver_traits_of<NamedParameters, SolverTraits>, SolverTraits>::value;
  static_assert(agree, "the sparse_linear_solver named parameter must have the class's SolverTraits type");
  if constexpr(agree)
    return CGAL::parameters::choose_parameter<SolverTraits>(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::sparse_linear_solver));
  else return SolverTraits(); // (not compiled: the message above is the only one)
}

} // namespace internal

namespace parameters {

#define PME_ADD_NAMED_PARAMETER(NAME)                                                              \
  template <class T>                                                                               \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value)                   \
  {                                                                                                \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);                       \
  }                                                                                                \
  template <class T, class T2, class Tag2, class Base2>                                            \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t,                                        \
                                  CGAL::Named_function_parameters<T2, Tag2, Base2>>                \
  NAME(const T& value, const CGAL::Named_function_parameters<T2, Tag2, Base2>& base)               \
  {                                                                                                \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t,                               \
                                           CGAL::Named_function_parameters<T2, Tag2, Base2>>(value, base); \
  }

/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `anchor_vertex(v)`: a vertex (descriptor of the source mesh) that moves
/// linearly from its source to its target position; the shape is placed
/// by it instead of by its barycentre.
PME_ADD_NAMED_PARAMETER(anchor_vertex)
/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `domain_mesh(&m)`: a pointer to the mesh on which the Poisson operators
/// are built (same connectivity as the inputs; default: the source).
PME_ADD_NAMED_PARAMETER(domain_mesh)
/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `sigma_f(x)`: the spatial sigma of the normal filter, in units of the
/// mean edge length (`denoise_by_normals`, `smooth_by_normals`); given to
/// `denoise_by_normals`, it chooses `Guided_normal_filter` with it.
PME_ADD_NAMED_PARAMETER(sigma_f)
/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `sigma_g(x)`: the normal-angle (range) sigma of the guided normal filter, in
/// radians (`denoise_by_normals`; it chooses `Guided_normal_filter` with it).
PME_ADD_NAMED_PARAMETER(sigma_g)
/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `neighborhood_rings(k)`: filter over the faces within `k` edge-rings
/// instead of within a distance (`denoise_by_normals`, `smooth_by_normals`).
PME_ADD_NAMED_PARAMETER(neighborhood_rings)
/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `filter_settings(s)`: a whole `Normal_filter_settings` (filter,
/// iterations, anchoring ...); the other filter parameters override its fields.
PME_ADD_NAMED_PARAMETER(filter_settings)
/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `normal_filter(f)`: the normal filter of `denoise_by_normals` and
/// `smooth_by_normals`, a model of `Normal_filter` (by value) or a
/// `std::shared_ptr` to one (default: `Automatic_normal_filter` for
/// denoising, `Gaussian_normal_filter` for smoothing).
PME_ADD_NAMED_PARAMETER(normal_filter)
/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `deformation_settings(s)`: a `Deformation_settings` (editing mode,
/// quaternion averaging, distance method) for `deform_by_boundary_conditions`.
PME_ADD_NAMED_PARAMETER(deformation_settings)
/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `propagation_settings(p)`: the `Propagation_settings` (weighting scheme,
/// strength field, influence radius) of every boundary condition of
/// `deform_by_boundary_conditions`.
PME_ADD_NAMED_PARAMETER(propagation_settings)
/// \ingroup PkgPoissonMeshEditingNamedParameters
/// `merge_settings(s)`: the `Merge_settings` (correspondence, weight,
/// propagation, seam smoothing) of `merge_at_boundaries`.
PME_ADD_NAMED_PARAMETER(merge_settings)

#undef PME_ADD_NAMED_PARAMETER

} // namespace parameters
} // namespace Poisson_mesh_editing

#endif // PME_NAMED_PARAMETERS_H
