// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_FILTER_SETTINGS_H
#define PME_FILTER_SETTINGS_H

/// \file filter_settings.h
/// The settings and report of normal-driven smoothing and denoising
/// (Yu et al. 2004, 4.3), shared by `Normal_driven_filter` and merging's
/// seam smoothing.

#include <Poisson_mesh_editing/exceptions.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDenoising
/// How a filtered mesh is held in place; the paper is silent. Measured on
/// the denoising pairs (doc/denoising.md), `Screened` is closer to the
/// ground truth and is the default.
enum class Anchoring
{
  /// Screened solve `(L + S) x = Div w + S x_prev`: every vertex is pulled
  /// toward its position before the iteration, `S` = `screening_weight /
  /// (mean edge length)^2` times the vertex's lumped area (a third of the
  /// area of its faces).
  Screened,
  /// Only the constrained vertices (`vertex_is_constrained_map`, and the
  /// vertices outside the region) hold the mesh; a component with none
  /// keeps its vertex-mean barycentre.
  Constrained
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// What the range weight of the bilateral filter compares.
enum class Range_guidance
{
  /// The paper's bilateral filter: the angle between the two faces' own
  /// normals. A face whose normal the noise has flipped sees all its
  /// neighbours as "across an edge" and keeps its wrong normal.
  Own_normals,
  /// Our addition (after Zhang et al. 2015): the angle between the two
  /// faces' guidance normals, each the mean normal of the most consistent
  /// patch (the faces sharing a vertex with one face) containing the face.
  /// Near a sharp edge a face's most consistent patch lies on its own side,
  /// so edges stay sharp, and a flipped face takes its neighbours' normal.
  Patch_normals
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// The filter's settings, with their defaults (chosen by the measurements
/// in doc/denoising.md).
struct Normal_filter_settings
{
  /// `false`: Gaussian on distance only (`smooth_by_normals`).
  bool bilateral = true;
  /// Spatial Gaussian sigma, in units of the mean edge length of the input.
  double sigma_f = 1.0;
  /// Normal-angle Gaussian sigma, radians (bilateral only); with patch
  /// guidance the weight is zero beyond `2 sigma_g`.
  double sigma_g = 0.2 * 3.14159265358979323846;
  /// `0`: the neighbourhood of a face is every face whose centroid lies within
  /// `2 sigma_f` of its centroid (the spatial weight is cut off there), reached over shared edges; `k > 0`: the faces
  /// within `k` edge-rings.
  int rings = 0;
  /// Normal-filter passes per Poisson solve.
  int normal_iterations = 1;
  /// Poisson solves (outer iterations).
  int iterations = 5;
  /// What the range weight compares (bilateral only).
  Range_guidance guidance = Range_guidance::Patch_normals;
  /// How the mesh is held in place.
  Anchoring anchoring = Anchoring::Screened;
  /// See `Anchoring::Screened`; dimensionless.
  double screening_weight = 0.1;
  /// Our addition: with the bilateral filter, an input whose every edge
  /// (within the region) is flat (its two faces' normals within 1e-9
  /// radians) or at least this sharp (radians) is a clean, piecewise-planar
  /// mesh: it has nothing to denoise and is returned unchanged (the report's
  /// `clean_input`). A cube's edges are 90 degrees, an octahedron's 70.5, a
  /// tetrahedron's 109.5; noise leaves edges in between. `0` turns the test
  /// off. In `[0, pi]`.
  double clean_feature_angle = 3.14159265358979323846 / 3.0;
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// What a filter did.
struct Filter_report
{
  std::size_t iterations = 0;        ///< Poisson solves a run makes
  std::size_t degenerate_faces = 0;  ///< zero-area faces of the input (identity map, zero weight)
  std::size_t components = 0;        ///< connected components
  std::size_t moved_vertices = 0;    ///< vertices free to move (not constrained, on a region face)
  double mean_edge_length = 0.0;     ///< the unit of `sigma_f`
  /// The input is clean and piecewise planar (see
  /// `Normal_filter_settings::clean_feature_angle`): a run returns it unchanged.
  bool clean_input = false;
  /// Faces the run folded: more than 90 degrees from the normal one more
  /// pass of the filter gives them on the result (the filter itself would
  /// turn them over), and not so in the input (filled by
  /// `Normal_driven_filter::apply()` and the one-call functions; the tools
  /// warn about them). A face the noise had turned over is not counted,
  /// nor are the two sides of a sharp crease.
  std::size_t flipped_faces = 0;
  /// The solver that ran (`Poisson_solver::solver_description()`: with the
  /// default `Automatic_solver_traits`, what it chose and why).
  std::string solver;
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// Throws `Invalid_input` naming the first setting of `s` out of range.
inline void check_filter_settings(const Normal_filter_settings& s)
{
  auto bad = [](const std::string& what) { throw Invalid_input("normal filter: " + what); };
  if(!(s.sigma_f > 0.0 && std::isfinite(s.sigma_f))) bad("sigma_f must be positive and finite, got " + internal::number_text(s.sigma_f));
  if(s.bilateral && !(s.sigma_g > 0.0 && std::isfinite(s.sigma_g)))
    bad("sigma_g must be positive and finite, got " + internal::number_text(s.sigma_g));
  if(s.rings < 0) bad("rings must be 0 (neighbourhood by distance) or positive, got " + std::to_string(s.rings));
  if(s.normal_iterations < 1) bad("normal_iterations must be at least 1, got " + std::to_string(s.normal_iterations));
  if(s.iterations < 1) bad("number_of_iterations must be at least 1, got " + std::to_string(s.iterations));
  if(!(s.clean_feature_angle >= 0.0 && s.clean_feature_angle <= 3.14159265358979323846))
    bad("clean_feature_angle must be in [0, pi], got " + internal::number_text(s.clean_feature_angle));
  if(s.anchoring == Anchoring::Screened && !(s.screening_weight > 0.0 && std::isfinite(s.screening_weight)))
    bad("screening_weight must be positive and finite, got " + internal::number_text(s.screening_weight));
}

} // namespace Poisson_mesh_editing

#endif // PME_FILTER_SETTINGS_H
