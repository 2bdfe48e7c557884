// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_MERGE_SETTINGS_H
#define PME_MERGE_SETTINGS_H

/// \file merge_settings.h
/// The correspondence tools, settings and report of merging at open boundaries.

#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/exceptions.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingMerging
/// How the vertices of the two boundaries are put in correspondence
/// (Yu et al. 2004, 4.2, tools i to iii, plus an automatic one).
enum class Seam_correspondence
{
  /// Automatic: both boundaries parameterized by arc length, with the start
  /// and direction that best align them about their centroids.
  Arc_length,
  /// The user's key vertex pairs, interpolated by arc length in between.
  Key_pairs,
  /// Each vertex of boundary A cast along a direction onto mesh B (tool i):
  /// B's faces are split along the curve where the boundary lands
  /// (`Merge_settings::exact_cut`; else the nearest vertices of the faces
  /// hit, joined by shortest edge paths), that curve is boundary B, and the
  /// part of B it encloses is cut out.
  Projection,
  /// Boundary A flattened onto its mean plane and wrapped around a cylinder
  /// axis onto mesh B (tool ii), then as `Projection`.
  Cylindrical_mapping
};

/// \ingroup PkgPoissonMeshEditingMerging
/// The settings of a merge, with their defaults. Lengths in mesh units.
struct Merge_settings
{
  /// Correspondence tool.
  Seam_correspondence correspondence = Seam_correspondence::Arc_length;
  /// Where the seam goes: 0 on boundary A, 1 on boundary B, between them
  /// by linear interpolation. Negative: automatic, 1 when mesh B is cut
  /// (`Projection`, `Cylindrical_mapping`: the part goes onto the surface),
  /// 0.5 otherwise.
  double weight = -1.0;
  /// `Projection`: the casting direction (need not be unit).
  Eigen::Vector3d direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  /// `Cylindrical_mapping`: a point on the cylinder's axis and its direction.
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  /// \copydoc axis_point
  Eigen::Vector3d axis_direction = Eigen::Vector3d::UnitZ();
  /// `Key_pairs`: (vertex of A, vertex of B) by vertex index, on the two
  /// boundaries, in any order; along A the B vertices must follow one
  /// direction (else "key pairs out of order").
  std::vector<std::pair<std::size_t, std::size_t>> key_pairs;
  /// When the correspondence runs the two boundaries the same way, mesh B's
  /// faces are reversed so the result is consistently oriented; `false`
  /// makes that an error instead.
  bool reorient = true;
  /// A vertex of one boundary and one of the other closer (in seam
  /// parameter) than this fraction of the denser boundary's mean spacing become one
  /// seam vertex; others are inserted into the other boundary's edges.
  double snap_tolerance = 0.3;
  /// `Projection`, `Cylindrical_mapping`: split mesh B's faces along the
  /// curve where boundary A lands (CGAL's corefinement with the band of the
  /// cast lines), so that B's new border is that curve. `false`: cut along
  /// B's existing edges (the landing points snapped to vertices), the
  /// behaviour before; also what happens when the corefinement cannot run.
  bool exact_cut = true;
  /// Exact cut: a vertex of B closer to the landing curve than this
  /// fraction of its mean edge length, or a crossing of the curve this
  /// close to the next curve vertex, is merged into the curve vertex (no
  /// slivers), when that folds no face; 0 keeps every vertex.
  double cut_snap = 0.3;
  /// Edges within this many vertex rings of the seam are flipped, in each
  /// part's rest shape, where that improves the smallest angle of the two
  /// faces and they are nearly coplanar (within 30 degrees): the fans of
  /// split boundary faces and the faces of a cut are re-triangulated for
  /// shape. 0: the stitched faces as they are. Negative (the default):
  /// 2 after a cut (`Projection`, `Cylindrical_mapping`), where the seam's
  /// rest place on B is its place in the result, else 0 (measured: on two
  /// jagged borders that both move, flips chosen in the rest shapes fold as
  /// many faces as they save).
  int seam_flip_rings = -1;
  /// Seam tangents and scale ratios are chords over this fraction of the
  /// seam's vertices on each side (at least one vertex), which keeps jagged
  /// boundaries from giving noisy rotations.
  double tangent_window = 0.05;
  /// Seam frames that follow how the surfaces lean along a non-planar seam:
  /// the placed seam's frame at each vertex is also turned about the seam's
  /// tangent by the change in how the parts' surfaces lean there (each
  /// part's rest surface normal against its mean along the seam, weighted
  /// like the seam's position), so that a saddle-shaped seam propagates
  /// full rotations, not tangent turns only. The angle at which the two
  /// surfaces meet is kept, not matched (a tube stays upright on a plane).
  /// `false`: frames from each curve's tangent and mean-plane normal only.
  bool surface_frames = true;
  /// How each part receives its seam's frame changes (weighting, strength,
  /// radius; see the deformation chapter). Beyond its strength a vertex
  /// keeps its shape: the change is blended with the identity by strength,
  /// which therefore falls to 0 (linear strength by default, with the
  /// automatic radius: `Strength_field::Inverse_distance` would never).
  Propagation_settings propagation{Weighting_scheme::Linear, 0.0, Strength_field::Linear, 0.0};
  /// `Naive`: identity maps (the parts keep their gradients and the change
  /// stays near the seam), the baseline the propagation is measured against.
  Editing_mode mode = Editing_mode::Propagated;
  /// Distances used by the propagation.
  Distance_method distances = Distance_method::Dijkstra;
  /// Seam smoothing after the solve (Yu et al. 2004, Fig. 14): the faces
  /// within this many vertex rings of the seam are filtered by the
  /// Gaussian normal filter of the denoising chapter (0: none).
  int seam_smoothing_rings = 0;
  /// Poisson solves of the seam smoothing.
  int seam_smoothing_iterations = 2;
  /// Unfolding after the solve (ours): a free vertex of a face left facing
  /// against its map's way is moved, as little as possible, to where all
  /// its faces face their way; where the placed seam turns back on itself,
  /// ears are made for that weight (see the manual). `false`: the solve's
  /// result as it is (`Merge_report::flipped_faces` counts its folds).
  bool unfold = true;
  /// Reshaping after the solve (ours): the faces at the seam are
  /// re-triangulated for shape where the merged positions made them
  /// slivers: edges within two rings of the seam flipped for the smallest
  /// angle (the surface moving by at most 5% of the quad's longer diagonal,
  /// 8% where a face is under 10 degrees; no sharper crease than the one
  /// replaced, or 30 degrees), and the short edge of a needle at the seam
  /// (under 15 degrees, its shortest edge under 0.3 of its longest)
  /// collapsed into its seam vertex. No vertex moves; a collapsed vertex is
  /// on no face (`write()` leaves it out). The faces then depend on the
  /// weight; `false` keeps one connectivity for every weight (a sweep of
  /// weights to animate), with the slivers.
  bool reshape_seam = true;
};

/// \ingroup PkgPoissonMeshEditingMerging
/// What a merge did.
struct Merge_report
{
  std::size_t vertices = 0;              ///< vertices of the merged mesh (on a face: after the last compute's collapses)
  std::size_t faces = 0;                 ///< faces of the merged mesh (after the last compute's collapses)
  std::size_t boundary_a_vertices = 0;   ///< vertices of boundary A
  std::size_t boundary_b_vertices = 0;   ///< vertices of boundary B (after a cut)
  std::size_t seam_vertices = 0;         ///< vertices of the seam in the result
  std::size_t snapped_pairs = 0;         ///< boundary vertex pairs made one seam vertex
  std::size_t centre_vertices = 0;       ///< vertices added inside faces with several split edges
  std::size_t refined_vertices = 0;      ///< vertices added by the graded refinement of both parts' faces at the seam
  std::size_t pockets_removed = 0;       ///< face pairs of A and B on the same three seam vertices, removed
  std::size_t cut_faces = 0;             ///< faces of B removed by the cut
  bool exact_cut = false;                ///< B's faces were split along the landing curve
  std::size_t cut_snapped = 0;           ///< exact cut: vertices merged into the curve (slivers, band diagonals)
  std::size_t seam_flips = 0;            ///< edges flipped near the seam: for shape, and away from ears the seam would fold
  bool reoriented_b = false;             ///< mesh B's faces were reversed
  double weight = 0.5;                   ///< the seam weight used
  double max_seam_gap = 0.0;             ///< largest distance between corresponding points of the boundaries
  std::size_t flipped_faces = 0;         ///< faces of the result turned against their guidance
  std::size_t folded_before_unfolding = 0; ///< faces the solve left turned against their guidance
  std::size_t unfolded_vertices = 0;     ///< vertices the unfolding moved
  std::size_t seam_ears = 0;             ///< faces made for the last weight where the placed seam turns back
  std::size_t smoothed_faces = 0;        ///< faces filtered by the seam smoothing
  std::size_t reshape_flips = 0;         ///< edges the last compute's reshaping flipped (`Merge_settings::reshape_seam`)
  std::size_t collapsed_vertices = 0;    ///< vertices the last compute's reshaping collapsed (on no face)
  std::size_t factorizations = 0;        ///< factorizations made
  /// The solver that ran (`Poisson_solver::solver_description()`: with the
  /// default `Automatic_solver_traits`, what it chose and why).
  std::string solver;
};

/// \ingroup PkgPoissonMeshEditingMerging
/// Throws `Invalid_input` naming the first setting of `s` out of range (the
/// check `Poisson_merger` makes before it reads a mesh; a tool calls it to
/// refuse bad options before reading its input files).
template <class = void>
inline void check_merge_settings(const Merge_settings& s)
{
  if(!(s.weight <= 1.0) || std::isnan(s.weight))
    throw Invalid_input("merge: the weight must be in [0, 1] (or negative: automatic), got " +
                        internal::number_text(s.weight));
  if(!(s.snap_tolerance >= 0.0 && s.snap_tolerance <= 0.5))
    throw Invalid_input("merge: snap_tolerance must be in [0, 0.5], got " + internal::number_text(s.snap_tolerance));
  if(!(s.cut_snap >= 0.0 && s.cut_snap <= 0.5))
    throw Invalid_input("merge: cut_snap must be in [0, 0.5], got " + internal::number_text(s.cut_snap));
  if(!(s.tangent_window >= 0.0 && s.tangent_window <= 0.25))
    throw Invalid_input("merge: tangent_window must be in [0, 0.25], got " + internal::number_text(s.tangent_window));
  if(s.seam_smoothing_rings < 0 || s.seam_smoothing_iterations < 1)
    throw Invalid_input("merge: seam smoothing needs rings >= 0 and iterations >= 1");
  if(s.correspondence == Seam_correspondence::Projection && !(s.direction.allFinite() && s.direction.norm() > 0.0))
    throw Invalid_input("merge: the projection direction must be finite and non-zero");
  if(s.correspondence == Seam_correspondence::Cylindrical_mapping &&
     !(s.axis_point.allFinite() && s.axis_direction.allFinite() && s.axis_direction.norm() > 0.0))
    throw Invalid_input("merge: the cylinder axis must be finite with a non-zero direction");
  if(s.correspondence == Seam_correspondence::Key_pairs && s.key_pairs.empty())
    throw Invalid_input("merge: key-pair correspondence without key pairs");
  check_propagation_settings(s.propagation);
}

namespace internal {
using Poisson_mesh_editing::check_merge_settings;
} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_MERGE_SETTINGS_H
