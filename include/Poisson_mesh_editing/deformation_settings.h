// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_DEFORMATION_SETTINGS_H
#define PME_DEFORMATION_SETTINGS_H

/// \file deformation_settings.h
/// The kinds, shapes, settings and report of deformation by generalized
/// boundary conditions (Yu et al. 2004, 3.2, 3.3), shared by
/// `Poisson_deformation` and merging.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/method_choices.h>

#include <cmath>
#include <cstddef>
#include <functional>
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
/// the influence radius `r`. Across conditions, a free vertex averages
/// their changes with their strengths as weights.
enum class Strength_field
{
  Constant,  ///< 1 for `d_min <= r`, 0 beyond
  Linear,    ///< `1 - d_min / r`, 0 beyond `r`
  Cosine,    ///< `(1 + cos(pi d_min / r)) / 2`, 0 beyond `r`
  /// `min(1, e / d_min)`, `e` the mean edge length, 0 beyond `r` when a
  /// radius is given (none by default): across conditions, each condition
  /// weighs in inverse proportion to its distance (Shepard's
  /// interpolation), so between two conditions a vertex's share of one is
  /// its distance to the other over the sum of both distances: along a bar
  /// held at one end and turned at the other, the share grows linearly
  /// from 0 to 1, as the exact bend and twist turn.
  Inverse_distance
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
  Strength_field strength = Strength_field::Inverse_distance;
  /// Influence radius `r`; 0: automatic, none for `Inverse_distance` (every
  /// vertex the condition reaches), and for the others just beyond the
  /// largest distance from the condition to a vertex it can reach, so the
  /// strength falls to nearly 0 at the farthest vertex. Infinity is
  /// allowed with `Strength_field::Constant` and `Inverse_distance`.
  double influence_radius = 0.0;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Where the rigidity refinement starts.
enum class Refinement_start
{
  /// The solve of lower rigidity energy among the propagated one and naive
  /// editing's (one more back-substitution): the propagated solve where the
  /// conditions turn, naive editing where the propagated rotations
  /// disagree with the handles' motion.
  Lower_energy,
  Propagated,  ///< the propagated solve (the paper's result)
  Naive        ///< naive Poisson editing's solve (original gradients)
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Our addition to the paper: the as-rigid-as-possible refinement that
/// follows the propagated solve. It minimizes
/// `E = sum_f A_f / 3 sum_{v of f} |J_f - s_f R_v P_f|^2 + w sum_v A_v |R_v - Rp_v|^2`
/// (`J_f` the face's deformation gradient, `P_f` its tangent projector,
/// `s_f` the propagated scale, one rotation `R_v` per vertex, `Rp_v` the
/// propagated one and `w` the anchor's weight, see `rotation_anchoring`) by
/// local-global steps on the kept factorization: each vertex's `R_v` is the
/// rotation nearest to its faces' gradients (and its anchor), then one
/// back-substitution gives new positions; Anderson acceleration combines
/// the last steps (a step that raises `E` is replaced by the plain one). A
/// handle that is moved rather than turned thereby turns the faces it
/// drags, which the propagation alone cannot; a turned handle keeps the
/// propagated rotations, and with them round sections and the volume (see
/// the manual).
struct Refinement_settings
{
  /// The most local-global iterations per edit; 0 switches the refinement
  /// off (the paper's method).
  int max_iterations = 30;
  /// Stop when `E` falls by less than this fraction per iteration, on
  /// average over the last three iterations.
  double tolerance = 1e-3;
  /// How many past steps Anderson acceleration combines (0: plain
  /// local-global iterations).
  int acceleration_depth = 6;
  /// Stop before an iteration that makes a face fold (turn by more than 90
  /// degrees from a neighbour, `count_folded_faces()`) when the propagated
  /// solution has no fold: converged ARAP buckles a compressed bar into
  /// folds, which a user rarely wants.
  bool stop_before_folding = true;
  /// The solve the iterations start from.
  Refinement_start start = Refinement_start::Lower_energy;
  /// How strongly each vertex's rotation is drawn toward its propagated
  /// one: the term `w sum_v A_v |R_v - Rp_v|^2` (`A_v` a third of the
  /// vertex's face areas, `Rp_v` its propagated rotation) is added to `E`
  /// with `w = rotation_anchoring * max(0, 1 - 2 E_p / E_n)`, `E_p` and
  /// `E_n` the rigidity energies of the propagated solve and of naive
  /// editing's. Where the handles turn and the propagation agrees with
  /// where they go (a bend, a twist: `E_p` a few percent of `E_n`), the
  /// refinement keeps the propagated rotations, and with them round
  /// cross-sections and the volume, which a surface rigidity energy alone
  /// gives up (a bent tube's section flattens); where the handles move
  /// rather than turn (`E_p = E_n`), or turn against their motion
  /// (`E_p >= E_n / 2`), the term vanishes and the refinement is plain
  /// as-rigid-as-possible. 0: never.
  double rotation_anchoring = 2.0;
  /// Measure the result's rigidity energy and folded faces (one local step
  /// over every face and vertex) also when no iteration runs. Off, an edit
  /// with `max_iterations = 0` is one propagation and one solve, and the
  /// report's `initial_energy`, `energy` and `folded_faces` are 0: what an
  /// interactive preview wants (the CGAL Lab plugin's drags).
  bool measure = true;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Why the refinement of the last edit stopped.
enum class Refinement_stop
{
  Not_run,         ///< refinement off, or naive editing
  Converged,       ///< the energy fell by less than the tolerance
  Iteration_limit, ///< `max_iterations` reached
  Folding          ///< the next iteration would have folded a face; its previous result is kept
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Multiresolution editing (Yu et al. 2004, 4.1.1): a `Mesh_pyramid` built
/// once per constrained set keeps every condition on its coarsest level;
/// propagation, the Poisson solve and the refinement run there, and every
/// edit returns the full mesh with its details added back. Off by default.
struct Multiresolution_settings
{
  /// Solve on the coarse level (on: multiresolution; off: full resolution).
  bool enabled = false;
  /// Vertices of the coarsest level; 0: `coarse_fraction` of the mesh's if
  /// that is positive, else 3,000. A mesh with fewer than twice as many
  /// vertices is edited at full resolution (the report says so).
  std::size_t coarse_vertices = 0;
  /// The coarsest level's share of the vertices when `coarse_vertices` is
  /// 0 (in (0, 0.5]; 0: not used).
  double coarse_fraction = 0.0;
  /// Coarser levels in the pyramid (1 to 16); the details of each level
  /// are encoded against the next coarser one.
  int levels = 1;
  /// `progress(done, total)` after each level of the pyramid is built.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Where the last edit was solved.
enum class Solve_level
{
  Full_resolution,  ///< on the mesh itself (multiresolution off, or a full-resolution solve asked for)
  Coarse_level,     ///< on the pyramid's coarsest level, details added back
  Mesh_too_small    ///< multiresolution on, but the mesh has fewer than twice the coarse size: full resolution
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Settings of a `Poisson_deformation` that apply to every condition.
struct Deformation_settings
{
  Editing_mode mode = Editing_mode::Propagated;                               ///< propagated or naive
  Quaternion_averaging averaging = Quaternion_averaging::Geodesic;           ///< rotation averaging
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
  /// The as-rigid-as-possible refinement (our addition; on by default).
  /// `rotation_refinements > 0` replaces it by that many plain passes.
  Refinement_settings refinement;
  /// Multiresolution editing (off by default).
  Multiresolution_settings multiresolution;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// What the last `write()` or `compute()` did.
struct Deformation_report
{
  std::size_t conditions = 0;            ///< boundary conditions in use
  std::size_t constrained_vertices = 0;  ///< vertices held at their condition's positions
  std::size_t free_vertices = 0;         ///< vertices solved for
  std::size_t degenerate_faces = 0;      ///< zero-area faces (identity map, zero weight)
  std::size_t factorizations = 0;        ///< factorizations made since construction
  /// Back-substitutions of the last edit: 1 for the propagated solve (2
  /// with moved vertices), 1 for naive editing's when the refinement starts
  /// from the solve of lower energy, and one per refinement iteration (and
  /// one more when it stops before a fold).
  std::size_t solves = 0;
  std::size_t refinement_iterations = 0;  ///< refinement iterations of the last edit
  std::size_t rejected_accelerations = 0; ///< accelerated steps replaced by plain ones
  Refinement_stop refinement_stop = Refinement_stop::Not_run; ///< why the refinement stopped
  Refinement_start refinement_start = Refinement_start::Propagated; ///< the solve it started from
  /// The weight the refinement's anchor to the propagated rotations had
  /// (`Refinement_settings::rotation_anchoring` times the trust in the
  /// propagation; 0: plain as-rigid-as-possible).
  double rotation_anchoring = 0.0;
  /// The rigidity energy `E / sum_f A_f` (see `Refinement_settings`; an
  /// area-weighted mean) of the solve the refinement started from.
  double initial_energy = 0.0;
  /// The rigidity energy of the result (equal to `initial_energy` when the
  /// refinement did not run).
  double energy = 0.0;
  /// Faces of the result turned by more than 90 degrees from a neighbour.
  std::size_t folded_faces = 0;
  /// Where the edit was solved.
  Solve_level level = Solve_level::Full_resolution;
  /// Vertices of the mesh the edit was solved on (the coarsest level's in
  /// multiresolution; the counts above and the energies are of that mesh).
  std::size_t solve_vertices = 0;
  /// Pyramids built since construction (one per constrained set).
  std::size_t pyramids = 0;
  /// One vertex (the lowest index) of every connected component that no
  /// condition touches: such a component has no guidance and stays where it is.
  std::vector<std::size_t> unconstrained_components;
  /// The solver that ran (`Poisson_solver::solver_description()`: with the
  /// default `Automatic_solver_traits`, what it chose and why).
  std::string solver;
};

/// \ingroup PkgPoissonMeshEditingDeformation
/// Throws `Invalid_input` naming the first setting of `s` out of range.
template <class = void>
inline void check_deformation_settings(const Deformation_settings& s)
{
  if(s.rotation_refinements < 0)
    throw Invalid_input("deformation settings: rotation_refinements must be 0 or more, got " +
                        std::to_string(s.rotation_refinements));
  const Refinement_settings& r = s.refinement;
  if(r.max_iterations < 0 || r.max_iterations > 100000)
    throw Invalid_input("deformation settings: refinement.max_iterations must be 0 to 100000, got " +
                        std::to_string(r.max_iterations));
  if(!(r.tolerance >= 0.0 && r.tolerance < 1.0))
    throw Invalid_input("deformation settings: refinement.tolerance must be in [0, 1), got " +
                        internal::number_text(r.tolerance));
  if(!(r.rotation_anchoring >= 0.0) || !std::isfinite(r.rotation_anchoring))
    throw Invalid_input("deformation settings: refinement.rotation_anchoring must be 0 or positive and finite, got " +
                        internal::number_text(r.rotation_anchoring));
  if(r.acceleration_depth < 0 || r.acceleration_depth > 50)
    throw Invalid_input("deformation settings: refinement.acceleration_depth must be 0 to 50, got " +
                        std::to_string(r.acceleration_depth));
  const Multiresolution_settings& m = s.multiresolution;
  if(m.coarse_vertices != 0 && m.coarse_vertices < 4)
    throw Invalid_input("deformation settings: multiresolution.coarse_vertices must be 0 (automatic) or at least 4, got " +
                        std::to_string(m.coarse_vertices));
  if(!(m.coarse_fraction >= 0.0 && m.coarse_fraction <= 0.5))
    throw Invalid_input("deformation settings: multiresolution.coarse_fraction must be in [0, 0.5], got " +
                        internal::number_text(m.coarse_fraction));
  if(m.levels < 1 || m.levels > 16)
    throw Invalid_input("deformation settings: multiresolution.levels must be 1 to 16, got " + std::to_string(m.levels));
  if(s.max_distance_sources < 1)
    throw Invalid_input("deformation settings: max_distance_sources must be at least 1");
}

/// \ingroup PkgPoissonMeshEditingDeformation
/// Throws `Invalid_input` naming the first setting of `p` out of range.
template <class = void>
inline void check_propagation_settings(const Propagation_settings& p)
{
  if(!(p.sigma_d >= 0.0) || !std::isfinite(p.sigma_d))
    throw Invalid_input("propagation: sigma_d must be 0 (automatic) or positive and finite, got " +
                        internal::number_text(p.sigma_d));
  if(!(p.influence_radius >= 0.0) || (std::isinf(p.influence_radius) && p.strength != Strength_field::Constant &&
                                       p.strength != Strength_field::Inverse_distance))
    throw Invalid_input("propagation: the influence radius must be 0 (automatic) or positive, and finite "
                        "unless the strength is constant or inverse-distance; got " +
                        internal::number_text(p.influence_radius));
}

namespace internal {
using Poisson_mesh_editing::check_deformation_settings;
using Poisson_mesh_editing::check_propagation_settings;
} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_DEFORMATION_SETTINGS_H
