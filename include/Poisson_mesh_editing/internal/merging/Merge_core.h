// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_MERGING_MERGE_CORE_H
#define PME_INTERNAL_MERGING_MERGE_CORE_H

// Merging two parts at their borders on index arrays (Yu et al. 2004, 4.2),
// as explicit steps, each taking what it needs and returning its result
// (merge_steps.h): cut B (projection, cylindrical mapping) -> correspond ->
// seam -> stitch -> refine -> frames (Seam_fields) -> per weight: place the
// seam, the frames' face maps, one Poisson solve, the unfolding, the seam
// smoothing, the reshaping of the seam's faces. `Poisson_merger` is this
// core behind two meshes.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/filter_settings.h>
#include <Poisson_mesh_editing/internal/filtering/Normal_filter_core.h>
#include <Poisson_mesh_editing/internal/merging/correspondence.h>
#include <Poisson_mesh_editing/internal/merging/merge_steps.h>
#include <Poisson_mesh_editing/internal/merging/seam_fields.h>
#include <Poisson_mesh_editing/internal/merging/seam_reshaping.h>
#include <Poisson_mesh_editing/internal/merging/stitching.h>
#include <Poisson_mesh_editing/internal/merging/unfolding.h>
#include <Poisson_mesh_editing/merge_settings.h>
#include <Poisson_mesh_editing/normal_filters/Bilateral_normal_filter.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// The two parts (numbered by position, their borders chosen) and what the
// caller chose about them.
struct Merge_input
{
  Merge_part A, B;
  std::vector<int> LA;                   // boundary A (its loop)
  int ub = -1, vb = -1;                  // an edge of boundary B (-1: its only border); unused with a cut
  std::vector<std::pair<int, int>> keys; // Key_pairs: (vertex of A, vertex of B)
};

template <class SolverTraits>
class Merge_core
{
public:
  // Runs the steps up to the factorization; `settings` checked by the caller.
  Merge_core(Merge_input in, const Merge_settings& settings, const SolverTraits& traits)
    : settings_(settings), traits_(traits)
  {
    Merge_part& A = in.A;
    Merge_part& B = in.B; // cut and aligned below
    normalize(A, B);
    const std::vector<int>& LA = in.LA;
    report_.boundary_a_vertices = LA.size();
    weight_ = settings_.weight >= 0.0 ? settings_.weight : (cutting(settings_) ? 1.0 : 0.5);

    // cut (projection, cylindrical mapping): B cut where A's border landed
    std::vector<std::pair<int, int>> keys = std::move(in.keys);
    Point_matrix landing;
    if(cutting(settings_))
    {
      Cut cut = cut_b(A, LA, std::move(B), settings_);
      B = std::move(cut.b);
      keys = std::move(cut.keys);
      landing = std::move(cut.landing);
      b_cut_index_ = std::move(cut.b_cut_index);
      report_.cut_faces = cut.cut_faces;
      report_.exact_cut = cut.exact;
      report_.cut_snapped = cut.snapped;
      renumber_cut_b(B, keys);
    }
    const std::vector<int> LB = cutting(settings_) ? border_through(B, keys.front().second) : choose_border(B, in.ub, in.vb);
    if(const int w = vertex_outside_component(B, LB.front()); w >= 0)
      throw Invalid_input("mesh B: vertex " + std::to_string(B.user(w)) + " is not connected to the chosen border");
    report_.boundary_b_vertices = LB.size();
    if(LA.size() < 3 || LB.size() < 3) throw Invalid_input("merge: a boundary has fewer than 3 vertices");

    // correspond, seam, stitch, refine
    corr_ = correspond(A, LA, B, LB, std::move(keys), settings_.reorient);
    if(corr_.reverse_b)
    {
      for(Triangle& t : B.F) std::swap(t[1], t[2]);
      report_.reoriented_b = true;
    }
    Seam seam = build_seam(A, B, corr_, landing, settings_.snap_tolerance);
    report_.snapped_pairs = seam.snapped_pairs;
    report_.max_seam_gap = seam.max_gap;
    report_.seam_vertices = seam.vertices.size();
    const int flip_rings = settings_.seam_flip_rings >= 0 ? settings_.seam_flip_rings : (b_cut_index_.empty() ? 0 : 2);
    // the graded refinement after any cut (exact, or along B's edges where
    // the corefinement could not run): the seam then has A's landings
    st_ = refine(stitch(A, B, corr_, std::move(seam), report_.exact_cut), !b_cut_index_.empty(), flip_rings);
    report_.centre_vertices = st_.centre_vertices;
    report_.pockets_removed = st_.pockets_removed;
    report_.refined_vertices = st_.refined_vertices;
    report_.seam_flips = st_.seam_flips;
    report_.vertices = st_.vertices;
    report_.faces = st_.faces.size();
    if(st_.faces.empty())
      throw Invalid_input("merge: the stitched mesh has no face (each mesh is no more than its boundary); "
                          "nothing to merge");

    // frames, then the system (it depends only on the connectivity: factored once, here)
    fields_.build(A, B, corr_, st_, settings_, traits_);
    make_system(base_);
    report_.solver = base_.solver->solver_description();
  }

  Merge_core(const Merge_core&) = delete;
  Merge_core& operator=(const Merge_core&) = delete;

  void set_weight(double w) { weight_ = w; }
  double weight() const { return weight_; }

  // The merged positions (in the parts' units); see Poisson_merger::compute().
  Point_matrix compute()
  {
    Eigen::MatrixXd x0 = Eigen::MatrixXd::Zero(Eigen::Index(st_.n()), 3);
    const std::size_t S = st_.S();
    for(std::size_t s = 0; s < S; ++s)
      x0.row(Eigen::Index(s)) = ((1.0 - weight_) * st_.seam[s].rest[0] + weight_ * st_.seam[s].on_b).transpose();
    for(std::size_t v = S; v < st_.n(); ++v) x0.row(Eigen::Index(v)) = st_.rest[v].transpose();
    use(base_);
    Eigen::MatrixXd x = x0;
    Unfolding_outcome u = solve(base_, x);
    report_.seam_ears = 0;
    // Where the placed seam turns back on itself (very different jagged
    // borders), a face on it folds whatever its free corner does: ears of
    // that part take the turn, for this weight (a factorization of its own).
    for(int round = 0; round < 3 && settings_.unfold && u.folded_after > 0; ++round)
    {
      const std::size_t ears = add_turn_ears(st_, x, u.folded, facing_);
      if(ears == 0) break;
      report_.seam_ears += ears;
      variant_ = std::make_unique<System>();
      make_system(*variant_);
      current_ = variant_.get(); // st_ holds its faces already
      x = x0;
      const std::size_t before = u.folded_before;
      u = solve(*variant_, x);
      u.folded_before = before;
    }
    report_.folded_before_unfolding = u.folded_before;
    report_.flipped_faces = u.folded_after;
    report_.unfolded_vertices = u.moved;
    Point_matrix X = x;
    if(settings_.seam_smoothing_rings > 0) X = smooth_seam(X);
    report_.reshape_flips = report_.collapsed_vertices = 0;
    report_.vertices = st_.vertices;
    into_.clear();
    if(settings_.reshape_seam)
    {
      // (the construction's faces: their band is kept for the next computes)
      if(current_ == &base_ && base_band_.depth.empty()) base_band_ = flip_band(st_, 2);
      const Reshape_outcome r = reshape_seam(st_, X, into_, current_ == &base_ ? &base_band_ : nullptr);
      report_.reshape_flips = r.flips;
      report_.collapsed_vertices = r.collapses;
      report_.vertices = st_.vertices - r.collapses;
      current_ = nullptr; // st_'s faces are this weight's own: the next compute takes the system's again
    }
    report_.faces = st_.faces.size();
    report_.weight = weight_;
    return placed(X);
  }

  // The stitching of the last compute() (its seam ears).
  const Stitching& stitching() const { return st_; }
  // Merged vertex of part A's vertex v (by position); after the last
  // compute()'s collapses, the vertex it went into.
  int a_merged(std::size_t v) const { return kept(st_.map[0].at(v)); }
  // Merged vertex of part B's vertex v (by position, before any cut); -1 if cut away.
  int b_merged(std::size_t v) const
  {
    const int w = b_cut_index_.empty() ? int(v) : b_cut_index_.at(v);
    return w < 0 ? -1 : kept(st_.map[1].at(std::size_t(w)));
  }
  Point_matrix rest_points() const
  {
    Point_matrix R(Eigen::Index(st_.n()), 3);
    for(std::size_t v = 0; v < st_.n(); ++v) R.row(Eigen::Index(v)) = st_.rest[v].transpose();
    return placed(R);
  }
  Point_matrix seam_points(int part) const
  {
    Point_matrix P(Eigen::Index(st_.S()), 3);
    for(std::size_t s = 0; s < st_.S(); ++s) P.row(Eigen::Index(s)) = st_.seam[s].rest[part != 0].transpose();
    return placed(P);
  }
  Merge_report report() const
  {
    Merge_report r = report_;
    r.max_seam_gap *= unit_;
    return r;
  }

  static bool cutting(const Merge_settings& s)
  {
    return s.correspondence == Seam_correspondence::Projection ||
           s.correspondence == Seam_correspondence::Cylindrical_mapping;
  }

private:
  // The merge runs on both parts moved to their common bounding box's
  // centre and divided by its diagonal: every tolerance of the
  // correspondence, the cut, the stitching and the unfolding then sees the
  // same numbers (to rounding) at any scale and position, and the results
  // are the normalized ones placed back.
  void normalize(Merge_part& A, Merge_part& B)
  {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for(const Merge_part* p : {&A, &B})
      for(Eigen::Index i = 0; i < p->X.rows(); ++i)
      {
        lo = lo.cwiseMin(p->X.row(i).transpose());
        hi = hi.cwiseMax(p->X.row(i).transpose());
      }
    const double diagonal = (hi - lo).norm();
    if(!(diagonal > 0.0) || !std::isfinite(diagonal)) return;
    origin_ = 0.5 * (lo + hi);
    unit_ = diagonal;
    for(Merge_part* p : {&A, &B}) p->X = ((p->X.rowwise() - origin_.transpose()) / unit_).eval();
    settings_.axis_point = (settings_.axis_point - origin_) / unit_;
    Propagation_settings& prop = settings_.propagation;
    if(prop.influence_radius > 0.0 && std::isfinite(prop.influence_radius)) prop.influence_radius /= unit_;
    if(prop.sigma_d > 0.0) prop.sigma_d /= unit_;
  }

  // The cut B numbered by position (the order of its vertices came from the
  // cut's arithmetic, the corefinement's visits of B's faces: at another
  // scale it differs), so that every step after it sees the same numbering
  // at every scale. Messages still name the caller's vertices.
  void renumber_cut_b(Merge_part& B, std::vector<std::pair<int, int>>& keys)
  {
    std::vector<int> users(std::size_t(B.X.rows()));
    for(std::size_t v = 0; v < users.size(); ++v) users[v] = B.user(int(v));
    const std::vector<int> index = number_by_position(B);
    for(int& v : B.input) v = users[std::size_t(v)];
    for(int& w : b_cut_index_)
      if(w >= 0) w = index[std::size_t(w)];
    for(std::pair<int, int>& k : keys) k.second = index[std::size_t(k.second)];
  }

  // The vertex that merged vertex v went into by the reshaping's collapses (v if none).
  int kept(int v) const
  {
    while(v >= 0 && std::size_t(v) < into_.size() && into_[std::size_t(v)] >= 0) v = into_[std::size_t(v)];
    return v;
  }

  // Positions of the normalized merge in the parts' units.
  Point_matrix placed(const Point_matrix& X) const { return ((X * unit_).rowwise() + origin_.transpose()).eval(); }

  // One connectivity of the merged mesh and what is built on it.
  struct System
  {
    std::vector<int> face_part; // (the faces are ops->faces())
    std::vector<Eigen::Matrix3d> corners;
    std::unique_ptr<Discrete_operators> ops;
    std::unique_ptr<Face_map_guidance> guidance;
    std::unique_ptr<Poisson_solver<SolverTraits>> solver;
    std::unique_ptr<Unfolding<>> unfolding;
    std::vector<std::vector<int>> neighbours; // faces across each face's edges (built on first need)
  };

  // The system of the current faces of st_ (factored).
  void make_system(System& sys)
  {
    sys.face_part = st_.face_part;
    sys.corners = st_.corners;
    sys.ops = std::make_unique<Discrete_operators>(st_.n(), st_.faces, st_.corners);
    sys.guidance = std::make_unique<Face_map_guidance>(*sys.ops); // the corners are the domain
    std::vector<bool> constrained(st_.n(), false);
    for(std::size_t s = 0; s < st_.S(); ++s) constrained[s] = true;
    sys.solver = std::make_unique<Poisson_solver<SolverTraits>>(*sys.ops, constrained, traits_);
    sys.unfolding = std::make_unique<Unfolding<>>(st_.n(), sys.ops->faces(), constrained);
    ++report_.factorizations;
  }

  // The faces of `sys` become the stitching's.
  void use(const System& sys)
  {
    if(current_ == &sys) return;
    st_.faces = sys.ops->faces();
    st_.face_part = sys.face_part;
    st_.corners = sys.corners;
    current_ = &sys;
  }

  // The Poisson solve on `sys` from the placed seam in `x` (the result in
  // `x`), then the unfolding. Each face should face the way its map turns
  // its rest normal; a face with its three corners on the seam, the way its
  // neighbours do (its rest shape is a sliver of its part's border).
  Unfolding_outcome solve(System& sys, Eigen::MatrixXd& x)
  {
    const std::vector<Eigen::Matrix3d> maps = fields_.face_maps(st_, weight_, x);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(st_.n()), 3);
    sys.guidance->add_divergence([&](std::size_t f) -> const Eigen::Matrix3d& { return maps[f]; }, rhs);
    sys.solver->solve(rhs, x);
    const std::vector<Triangle>& faces = sys.ops->faces();
    const std::size_t S = st_.S(), nf = faces.size();
    std::vector<Eigen::Vector3d>& facing = facing_;
    facing.assign(nf, Eigen::Vector3d::Zero());
    auto on_seam = [&](std::size_t f) {
      const Triangle& t = faces[f];
      return std::size_t(t[0]) < S && std::size_t(t[1]) < S && std::size_t(t[2]) < S;
    };
    for(std::size_t f = 0; f < nf; ++f)
      if(sys.ops->area(f) > 0.0 && !on_seam(f)) facing[f] = (maps[f] * sys.ops->normal(f)).normalized();
    for(std::size_t f = 0; f < nf; ++f)
      if(on_seam(f))
      {
        if(sys.neighbours.empty()) sys.neighbours = face_adjacency(faces); // on first need
        for(int g : sys.neighbours[f])
          if(!on_seam(std::size_t(g))) facing[f] += facing[std::size_t(g)];
      }
    if(settings_.unfold) return sys.unfolding->run(x, facing);
    Unfolding_outcome u;
    u.folded = sys.unfolding->folded_faces(x, facing);
    u.folded_before = u.folded_after = u.folded.size();
    return u;
  }

  // Gaussian normal filtering of the faces near the seam, the rest held.
  Point_matrix smooth_seam(const Point_matrix& X)
  {
    const std::vector<int> depth = seam_depths(st_, settings_.seam_smoothing_rings - 1);
    std::vector<char> region(st_.faces.size(), 0);
    for(std::size_t f = 0; f < st_.faces.size(); ++f)
    {
      const Triangle& t = st_.faces[f];
      region[f] = depth[std::size_t(t[0])] >= 0 || depth[std::size_t(t[1])] >= 0 || depth[std::size_t(t[2])] >= 0;
    }
    Normal_filter_settings fs;
    fs.filter = std::make_shared<Gaussian_normal_filter>();
    fs.face_map = Face_map::Rotation; // as measured in doc/merging.md
    fs.iterations = settings_.seam_smoothing_iterations;
    fs.anchoring = Anchoring::Constrained;
    report_.smoothed_faces = std::size_t(std::count(region.begin(), region.end(), 1));
    const Normal_filter_core<SolverTraits> filter(X, st_.faces, std::move(region), std::vector<bool>(st_.n(), false),
                                                  fs, traits_);
    return filter.run();
  }

  Merge_settings settings_; // normalized
  SolverTraits traits_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero(); // normalize()
  double unit_ = 1.0;
  std::vector<int> b_cut_index_;
  Correspondence corr_;
  Stitching st_;            // faces of the system in use (current_)
  Seam_fields<SolverTraits> fields_;
  double weight_ = 0.5;
  Merge_report report_;
  System base_;                     // the stitching of the construction
  std::unique_ptr<System> variant_; // with the last weight's turn ears
  const System* current_ = &base_;  // whose faces st_ holds
  std::vector<Eigen::Vector3d> facing_; // of the last solve, per face
  std::vector<int> into_;               // the last compute's collapses: vertex -> where it went (-1: stays)
  Flip_band base_band_;                 // the reshaping's band on base_'s faces (once needed)
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_MERGING_MERGE_CORE_H
