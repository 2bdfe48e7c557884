// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_MESH_CHECKS_H
#define PME_MESH_CHECKS_H

/// \file mesh_checks.h
/// Input checks that throw `Invalid_input` naming the offending element.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>

#include <CGAL/Named_function_parameters.h>

#include <string>
#include <vector>

namespace Poisson_mesh_editing {

namespace internal {

// Throws naming the first difference between two index meshes.
template <class TM1, class TM2>
void check_same_connectivity(const Indexed_mesh<TM1>& a, const Indexed_mesh<TM2>& b)
{
  if(a.number_of_vertices() != b.number_of_vertices())
    throw Invalid_input(a.name() + " and " + b.name() + " are not compatible: " +
                        std::to_string(a.number_of_vertices()) + " vertices against " +
                        std::to_string(b.number_of_vertices()));
  if(a.number_of_faces() != b.number_of_faces())
    throw Invalid_input(a.name() + " and " + b.name() + " are not compatible: " +
                        std::to_string(a.number_of_faces()) + " faces against " +
                        std::to_string(b.number_of_faces()));
  for(std::size_t f = 0; f < a.number_of_faces(); ++f)
    if(a.triangles()[f] != b.triangles()[f])
    {
      const Triangle& x = a.triangles()[f];
      const Triangle& y = b.triangles()[f];
      throw Invalid_input(a.name() + " and " + b.name() + " are not compatible: face " +
                          std::to_string(f) + " is (" + std::to_string(x[0]) + " " +
                          std::to_string(x[1]) + " " + std::to_string(x[2]) + ") against (" +
                          std::to_string(y[0]) + " " + std::to_string(y[1]) + " " +
                          std::to_string(y[2]) + ")");
    }
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingChecks
/// Throws `Invalid_input`, naming the face, unless every face of `tm` is a
/// triangle. Named parameters: `vertex_index_map`, `face_index_map`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
void check_triangle_mesh(const TriangleMesh& tm,
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  Indexed_mesh<TriangleMesh> im(tm, np);
  (void)im;
}

/// \ingroup PkgPoissonMeshEditingChecks
/// Throws `Invalid_input` unless `tm1` and `tm2` are compatible: both
/// triangle meshes with the same vertex count and, face index by face
/// index, the same oriented triangle of vertex indices (the starting corner
/// may differ). The message names the first differing face.
/// `np1`, `np2`: `vertex_index_map`, `face_index_map` of each mesh.
template <class TM1, class TM2, class NP1 = CGAL::parameters::Default_named_parameters,
          class NP2 = CGAL::parameters::Default_named_parameters>
void check_compatible(const TM1& tm1, const TM2& tm2,
                      const NP1& np1 = CGAL::parameters::default_values(),
                      const NP2& np2 = CGAL::parameters::default_values())
{
  Indexed_mesh<TM1> a(tm1, np1, "first mesh");
  Indexed_mesh<TM2> b(tm2, np2, "second mesh");
  internal::check_same_connectivity(a, b);
}

/// \ingroup PkgPoissonMeshEditingChecks
/// True when `check_compatible(tm1, tm2, np1, np2)` would not throw.
template <class TM1, class TM2, class NP1 = CGAL::parameters::Default_named_parameters,
          class NP2 = CGAL::parameters::Default_named_parameters>
bool is_compatible(const TM1& tm1, const TM2& tm2,
                   const NP1& np1 = CGAL::parameters::default_values(),
                   const NP2& np2 = CGAL::parameters::default_values())
{
  try { check_compatible(tm1, tm2, np1, np2); }
  catch(const Invalid_input&) { return false; }
  return true;
}

/// \ingroup PkgPoissonMeshEditingChecks
/// Indices (under the face index map) of the degenerate faces of `tm`:
/// zero area to relative tolerance `Discrete_operators::default_degenerate_tolerance`.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<int> degenerate_faces(const TriangleMesh& tm,
                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  return make_discrete_operators(tm, np).degenerate_faces();
}

/// \ingroup PkgPoissonMeshEditingChecks
/// Connected component of every vertex (by vertex index) through
/// non-degenerate faces, numbered from 0 in order of first vertex.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<int> vertex_components(const TriangleMesh& tm,
                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  return make_discrete_operators(tm, np).vertex_components();
}

} // namespace Poisson_mesh_editing

#endif // PME_MESH_CHECKS_H
