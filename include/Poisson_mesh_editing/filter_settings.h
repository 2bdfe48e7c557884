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
#include <memory>
#include <string>

namespace Poisson_mesh_editing {

class Normal_filter; // Normal_filter.h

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
/// Each face's linear map, from its normal `n` in the current shape and its
/// filtered normal `n'`.
enum class Face_map
{
  /// Our default: the projection `I - n' n'^T` onto the plane of `n'`
  /// (where `n` and `n'` are less than 45 degrees apart; from 60 degrees
  /// on, the rotation; in between, the two blended linearly in the cosine,
  /// so that the map is continuous): the least change of the face's edges that makes them
  /// orthogonal to `n'`. A face the noise tilted by `t` has its area
  /// grown by `1 / cos t`; the projection gives it back the area it had,
  /// where the rotation keeps the noisy area, and the closed meshes of the
  /// denoising pairs came out 0.4 to 3.3% larger in volume.
  Projection,
  /// The paper's: the minimal rotation taking `n` onto `n'` (axis `n x n'`).
  Rotation
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// The filter's settings, with their defaults (chosen by the measurements
/// in doc/denoising.md).
struct Normal_filter_settings
{
  /// The normal filter (a model of `Normal_filter`, see
  /// `normal_filters.h`); null, the default: `Automatic_normal_filter`,
  /// which chooses one from the input.
  std::shared_ptr<const Normal_filter> filter;
  /// Poisson solves (outer iterations); 0, the default: the filter's
  /// `preferred_iterations()`.
  int iterations = 0;
  /// Each face's map from its filtered normal.
  Face_map face_map = Face_map::Projection;
  /// How the mesh is held in place.
  Anchoring anchoring = Anchoring::Screened;
  /// See `Anchoring::Screened`; dimensionless.
  double screening_weight = 0.1;
  /// Our addition: with a filter that keeps sharp features (all but
  /// Gaussian smoothing), an input whose every edge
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
  std::string filter;                ///< the normal filter in use (its `description()`)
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
  /// `Normal_driven_filter::write()` and the one-call functions; the tools
  /// warn about them). A face the noise had turned over is not counted,
  /// nor are the two sides of a sharp crease.
  std::size_t flipped_faces = 0;
  /// The solver that ran (`Poisson_solver::solver_description()`: with the
  /// default `Automatic_solver_traits`, what it chose and why).
  std::string solver;
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// Throws `Invalid_input` naming the first setting of `s` out of range.
template <class = void>
inline void check_filter_settings(const Normal_filter_settings& s)
{
  auto bad = [](const std::string& what) { throw Invalid_input("normal filter: " + what); };
  if(s.iterations < 0) bad("number_of_iterations must be at least 1 (or 0: the filter's choice), got " + std::to_string(s.iterations));
  if(!(s.clean_feature_angle >= 0.0 && s.clean_feature_angle <= 3.14159265358979323846))
    bad("clean_feature_angle must be in [0, pi], got " + internal::number_text(s.clean_feature_angle));
  if(s.anchoring == Anchoring::Screened && !(s.screening_weight > 0.0 && std::isfinite(s.screening_weight)))
    bad("screening_weight must be positive and finite, got " + internal::number_text(s.screening_weight));
}

} // namespace Poisson_mesh_editing

#endif // PME_FILTER_SETTINGS_H
