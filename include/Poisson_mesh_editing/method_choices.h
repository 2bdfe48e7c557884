// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_METHOD_CHOICES_H
#define PME_METHOD_CHOICES_H

/// \file method_choices.h
/// The enumerations that choose a method of a ground-level tool (distances
/// along the mesh, rotation averaging), apart from the tools themselves, so
/// that a settings header naming them stays plain data.

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDeformation
/// How distances along the mesh are measured.
enum class Distance_method
{
  /// Shortest paths over the mesh edges, weighted by their lengths (Boost
  /// Graph's Dijkstra): exact on the edge graph, longer than the true
  /// geodesic by up to about 8% on regular triangulations.
  Dijkstra,
  /// The heat method (Crane, Weischedel and Wardetzky 2013), in the form
  /// of CGAL's `Heat_method_3` direct mode: a smooth approximation of the
  /// true geodesic distance, two back-substitutions of factorizations
  /// made once per mesh (with the engine's operators and default solver).
  Heat_method
};

/// \ingroup PkgPoissonMeshEditingRotations
/// How weighted rotations are averaged (within a condition, across
/// conditions, and over a face's three corners).
enum class Quaternion_averaging
{
  /// The dominant eigenvector of the weighted quaternion moment
  /// (`weighted_quaternion_average`): independent of order and signs.
  Order_independent,
  /// The paper's sequence of slerps in a fixed order (condition order,
  /// sample order, corner order; `sequential_slerp_average`).
  Sequential_slerp,
  /// The weighted geodesic (Karcher) mean (`geodesic_quaternion_average`):
  /// the rotation minimizing the weighted sum of squared rotation angles to
  /// the inputs; independent of order and signs. Between two rotations it
  /// turns in proportion to the weights (their slerp), where the
  /// eigenvector average leans toward the heavier one: with weights 3/4 and
  /// 1/4 and 135 degrees apart, it gives 17.1 degrees instead of 33.75.
  Geodesic
};

} // namespace Poisson_mesh_editing

#endif // PME_METHOD_CHOICES_H
