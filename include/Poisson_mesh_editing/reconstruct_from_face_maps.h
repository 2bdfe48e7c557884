// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_RECONSTRUCT_FROM_FACE_MAPS_H
#define PME_RECONSTRUCT_FROM_FACE_MAPS_H

/// \file reconstruct_from_face_maps.h
/// The engine in one call: positions from per-face linear maps and constraints.

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/named_parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingEngine
/// What a reconstruction did besides succeeding.
struct Reconstruction_report
{
  std::size_t degenerate_faces = 0;     ///< faces given zero weight
  std::size_t gauge_components = 0;     ///< components with no constrained vertex (barycentre kept)
  std::size_t unknowns = 0;             ///< size of the factored system
  /// The solver that ran (`Poisson_solver::solver_description()`: with the
  /// default `Automatic_solver_traits`, what it chose and why).
  std::string solver;
};

/// \ingroup PkgPoissonMeshEditingEngine
/// The whole engine in one call: transforms every face of `tm` by its 3x3
/// map, and moves the vertices to the positions whose gradients match the
/// transformed faces best in the least-squares sense (one Poisson solve).
/// The domain and the source are `tm` as it is.
///
/// Vertices flagged by `vertex_is_constrained_map` keep their positions; a
/// connected component with none keeps its vertex-mean barycentre.
/// With every map the identity, `tm` comes back unchanged (to solver
/// precision); with one rotation for all faces, `tm` rotated about the
/// barycentres of its components.
///
/// \param tm a triangle mesh, modified in place on success only
/// \param face_maps a readable property map, face descriptor to `Eigen::Matrix3d`
/// \param np optional named parameters:
/// - `vertex_point_map` (default: the internal point map)
/// - `vertex_is_constrained_map` (default: nothing constrained)
/// - `vertex_index_map`, `face_index_map` (defaults: CGAL's initialized maps)
/// - `sparse_linear_solver`: a model of `PoissonFactorizationTraits` (default `Default_solver_traits`)
///
/// \throws Invalid_input on a non-triangle face or a non-finite coordinate
/// \throws Solver_failure if the factorization fails
template <class TriangleMesh, class FaceMapPropertyMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Reconstruction_report reconstruct_from_face_maps(TriangleMesh& tm, const FaceMapPropertyMap& face_maps,
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using Traits = internal::Solver_traits_of<NamedParameters, Default_solver_traits>;

  Indexed_mesh<TriangleMesh> im(tm, np);
  auto vpm = vertex_point_map_of(tm, np);
  auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                              CGAL::Static_boolean_property_map<vertex_descriptor, false>());
  const Point_matrix X0 = im.read_points(vpm);
  const Discrete_operators ops(X0, im.triangles());

  std::vector<Eigen::Matrix3d> maps(im.number_of_faces());
  for(std::size_t f = 0; f < maps.size(); ++f)
  {
    maps[f] = get(face_maps, im.face(f));
    if(!maps[f].allFinite())
      throw Invalid_input("reconstruct_from_face_maps: the map of face " + std::to_string(f) +
                          " has a non-finite entry");
  }

  const Poisson_solver<Traits> solver(ops, im.read_vertex_flags(vcm), internal::solver_traits_from<Traits>(np));
  const Eigen::MatrixXd rhs = guidance_divergence(ops, X0, maps);
  Eigen::MatrixXd X = X0;
  solver.solve(rhs, X);

  im.write_points(X, vpm, point_construction_of<decltype(vpm)>(np));
  Reconstruction_report report;
  report.degenerate_faces = ops.degenerate_faces().size();
  report.gauge_components = solver.gauge_vertices().size();
  report.unknowns = solver.number_of_unknowns();
  report.solver = solver.solver_description();
  return report;
}

} // namespace Poisson_mesh_editing

#endif // PME_RECONSTRUCT_FROM_FACE_MAPS_H
