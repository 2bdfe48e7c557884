// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_DEFORMATION_RIGIDITY_REFINEMENT_H
#define PME_INTERNAL_DEFORMATION_RIGIDITY_REFINEMENT_H

// The as-rigid-as-possible refinement of a deformation (our addition; see
// Refinement_settings): local-global iterations on the kept factorization
// (Sorkine and Alexa 2007), accelerated as Peng et al. (2018) do. One
// rotation R_v per vertex, and E = sum_f A_f / 3 sum_{v of f}
// |J_f - s_f R_v P_f|^2, with J_f the gradient of x on face f (zero along
// the original normal), P_f the original tangent projector and s_f the
// propagated scale: the spokes-and-rims energy of CGAL's SR-ARAP written
// with face gradients. Rotations per face alone would let the surface
// crease at no cost (each face rigid, the cactus folds); per vertex, the
// faces around a vertex share one. The local step is each vertex's nearest
// rotation; the face maps of the global step are the means of their
// corners' rotations (which is how deformation chooses its per-face maps
// here), and one Poisson solve with them minimizes E for those rotations.
// An anchor term w sum_v A_v |R_v - Rp_v|^2 draws the rotations toward
// given ones (the propagated field, where it is trusted): it only adds
// w A_v Rp_v to each vertex's local fit. Only the faces with a free vertex
// (and their corners' rotations) take part: the others cannot move.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/internal/base/Anderson_acceleration.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <limits>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// A template with one defaulted, unused parameter (used as `Rigidity_refinement<>`): its
// member functions are compiled only where the deformation is instantiated,
// not in every translation unit that includes this header.
template <class = void>
class Rigidity_refinement
{
public:
  struct Outcome
  {
    std::size_t iterations = 0, solves = 0, rejected = 0, folded_faces = 0;
    Refinement_stop stop = Refinement_stop::Not_run;
    double initial_energy = 0.0, energy = 0.0;
  };

  /// The rotations of one iterate: per vertex, the unknowns of the local
  /// step, each the start of its next search (quaternions: at 10M vertices
  /// a matrix per vertex would take 0.4 GB more). The faces' own rotations,
  /// for the fold count, are the object's: one set, of the last iterate
  /// whose faces were asked for.
  struct Rotations
  {
    std::vector<Eigen::Quaterniond> vertex;
  };

  Rigidity_refinement(const Discrete_operators& ops, const Face_map_guidance& guidance)
    : ops_(&ops), guidance_(&guidance), incident_(vertex_face_lists(ops.number_of_vertices(), ops.faces()))
  {
    for(std::size_t f = 0; f < ops.number_of_faces(); ++f) total_area_ += ops.area(f);
    set_constrained(std::vector<bool>());
  }

  /// The faces that can move: those with a free vertex (`constrained[v]`
  /// false; empty: every face), and their corners. `run()` works on these
  /// alone; `local_step()` without `active_only` still covers the mesh.
  void set_constrained(const std::vector<bool>& constrained)
  {
    const std::size_t nf = ops_->number_of_faces(), nv = ops_->number_of_vertices();
    std::vector<char> vertex_used(nv, 0);
    active_faces_.clear();
    active_area_ = 0.0;
    for(std::size_t f = 0; f < nf; ++f)
    {
      const Triangle& t = ops_->faces()[f];
      bool free = constrained.empty();
      for(int v : t) free = free || !constrained[std::size_t(v)];
      if(!free) continue;
      active_faces_.push_back(int(f));
      active_area_ += ops_->area(f);
      for(int v : t) vertex_used[std::size_t(v)] = 1;
    }
    active_vertices_.clear();
    for(std::size_t v = 0; v < nv; ++v)
      if(vertex_used[v]) active_vertices_.push_back(int(v));
  }

  /// Draws the local step's rotations toward `target` (per vertex; it must
  /// outlive the next `run()`) with the weight `weight`: adds
  /// `weight sum_v A_v |R_v - target_v|^2` to the energy. 0: no anchor.
  void set_anchor(const std::vector<Eigen::Quaterniond>* target, double weight)
  {
    anchor_ = weight > 0.0 ? target : nullptr;
    anchor_weight_ = anchor_ ? weight : 0.0;
  }

  /// The local step at `x`: each vertex's rotation nearest to the
  /// area-weighted sum of its faces' gradients (plus the anchor's pull; the
  /// search starts from `R.vertex`), and the energy per area with those
  /// rotations. With `face_rotations`, also each face's own nearest
  /// rotation (for the fold count). `active_only`: the faces with a free
  /// vertex and their corners only (`run()`'s iterations; the other faces
  /// cannot change); otherwise every vertex and face. The face gradients
  /// are computed where they are used, not stored.
  double local_step(const Eigen::MatrixXd& x, const std::vector<double>& scales, Rotations& R,
                    bool face_rotations = true, bool active_only = false)
  {
    const std::size_t nf = ops_->number_of_faces(), nv = ops_->number_of_vertices();
    const std::size_t n_faces = active_only ? active_faces_.size() : nf;
    const std::size_t n_vertices = active_only ? active_vertices_.size() : nv;
    auto face_at = [&](std::size_t i) { return active_only ? std::size_t(active_faces_[i]) : i; };
    auto vertex_at = [&](std::size_t i) { return active_only ? std::size_t(active_vertices_[i]) : i; };
    if(face_rotations) own_face_rotations(x, active_only);
    R.vertex.resize(nv, Eigen::Quaterniond::Identity());
    for_each_index(n_vertices, [&](std::size_t i) {
      const std::size_t v = vertex_at(i);
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for(int f : incident_[v])
        if(ops_->area(std::size_t(f)) != 0.0)
          C += (ops_->area(std::size_t(f)) * scales[std::size_t(f)]) * gradient(x, std::size_t(f));
      // The anchor's term is -2 w A_v tr(R^T Rp); the faces' is -2/3 tr(R^T sum A_f s_f J_f).
      if(anchor_) C += (3.0 * anchor_weight_ * vertex_area(v)) * (*anchor_)[v].toRotationMatrix();
      nearest_rotation(C, R.vertex[v], 4, 1e-8); // warm: from the last iterate's rotation
    });
    // Summed block by block in face order (the blocks in parallel), so that
    // the sum does not depend on the threads and no value is kept per face.
    constexpr std::size_t block = 4096;
    const std::size_t blocks = (n_faces + block - 1) / block;
    energy_.assign(blocks, 0.0);
    for_each_index(blocks, [&](std::size_t b) {
      double e = 0.0;
      for(std::size_t i = b * block; i < std::min(n_faces, (b + 1) * block); ++i)
      {
        const std::size_t f = face_at(i);
        const double a = ops_->area(f);
        if(a == 0.0) continue;
        const double s = scales[f];
        const Eigen::Matrix3d J = gradient(x, f);
        e += a * (J.squaredNorm() - 2.0 * s * face_map(f, R.vertex).cwiseProduct(J).sum() + 2.0 * s * s);
      }
      energy_[b] = e;
    }, 1, 2);
    double sum = 0.0;
    for(double v : energy_) sum += v; // in block order: independent of the threads
    if(anchor_)
      for(std::size_t i = 0; i < n_vertices; ++i)
      {
        // |R - Rp|^2 = 8 (1 - (q . qp)^2) for unit quaternions
        const std::size_t v = vertex_at(i);
        const double c = R.vertex[v].dot((*anchor_)[v]);
        sum += anchor_weight_ * vertex_area(v) * 8.0 * (1.0 - c * c);
      }
    const double area = active_only ? active_area_ : total_area_;
    return area > 0.0 ? std::max(0.0, sum / area) : 0.0;
  }

  /// Each face's own nearest rotation at `x` (`active_only`: the faces
  /// with a free vertex only; the others keep theirs), for folded_faces().
  /// Single precision: the test against 90 degrees needs no more, and at
  /// 20M faces it takes 0.3 GB.
  void own_face_rotations(const Eigen::MatrixXd& x, bool active_only)
  {
    const std::size_t nf = ops_->number_of_faces();
    std::vector<Eigen::Quaternionf>& rotation = face_rotations_;
    rotation.resize(nf, Eigen::Quaternionf::Identity());
    for_each_index(active_only ? active_faces_.size() : nf, [&](std::size_t i) {
      const std::size_t f = active_only ? std::size_t(active_faces_[i]) : i;
      if(ops_->area(f) == 0.0)
      {
        rotation[f].setIdentity();
        return;
      }
      const Triangle& t = ops_->faces()[f];
      const Eigen::Vector3d& n0 = ops_->normal(f);
      const Eigen::Vector3d p0 = x.row(t[0]).transpose(), p1 = x.row(t[1]).transpose(), p2 = x.row(t[2]).transpose();
      Eigen::Vector3d n1 = (p1 - p0).cross(p2 - p0);
      const double l = n1.norm();
      n1 = l > 0.0 ? Eigen::Vector3d(n1 / l) : n0; // a collapsed face: any plane will do
      const Eigen::Matrix3d R = nearest_face_rotation(gradient(x, f), n0, n1);
      rotation[f] = Eigen::Quaternionf(Eigen::Matrix3f(R.cast<float>()));
    });
  }

  /// One Poisson solve with the maps `map_of_face(f)`; `x_fixed` holds the
  /// Dirichlet values. `active_only`: the faces with a free vertex only
  /// (the others add to the rows of held vertices alone, which the solve
  /// ignores).
  template <class FaceMapFunction, class Solver>
  Eigen::MatrixXd global_step(const FaceMapFunction& map_of_face, const Eigen::MatrixXd& x_fixed, const Solver& solver,
                              bool active_only = false)
  {
    rhs_.setZero(x_fixed.rows(), 3);
    guidance_->add_divergence(map_of_face, rhs_, 0, scratch_, active_only ? &active_faces_ : nullptr);
    Eigen::MatrixXd x = x_fixed;
    solver.solve(rhs_, x);
    return x;
  }

  /// Faces turned by more than 90 degrees from an edge neighbour
  /// (`count_folded_faces()`; the neighbours found through each vertex's
  /// faces, no face adjacency kept).
  std::size_t folded_faces()
  {
    const std::vector<Eigen::Quaternionf>& rotation = face_rotations_;
    const std::vector<Triangle>& F = ops_->faces();
    auto folded = [&](std::size_t f) {
      const Triangle& t = F[f];
      for(int c = 0; c < 3; ++c)
      {
        const int a = t[c], b = t[(c + 1) % 3];
        for(int g : incident_[std::size_t(a)])
        {
          if(std::size_t(g) == f) continue;
          const Triangle& u = F[std::size_t(g)];
          if((u[0] == b || u[1] == b || u[2] == b) && turned_apart(rotation[f], rotation[std::size_t(g)])) return true;
        }
      }
      return false;
    };
    constexpr std::size_t block = 4096;
    const std::size_t blocks = (F.size() + block - 1) / block;
    folded_.assign(blocks, 0);
    for_each_index(blocks, [&](std::size_t b) {
      for(std::size_t f = b * block; f < std::min(F.size(), (b + 1) * block); ++f) folded_[b] += folded(f) ? 1 : 0;
    }, 1, 2);
    std::size_t count = 0;
    for(std::size_t k : folded_) count += k;
    return count;
  }

  /// Refines `x` (positions meeting the Dirichlet values `x_fixed`); the
  /// vertex rotations of `R` start the first local step, and `R` receives
  /// the final rotations. `exact_count` runs exactly `s.max_iterations`
  /// plain iterations (the older `rotation_refinements`).
  template <class Solver>
  Eigen::MatrixXd run(Eigen::MatrixXd x, const Eigen::MatrixXd& x_fixed, const std::vector<double>& scales,
                      Rotations& R, const Refinement_settings& s, const Solver& solver, Outcome& out,
                      bool exact_count = false)
  {
    out = Outcome();
    if(s.max_iterations == 0 && !s.measure) return x;  // out.stop: Not_run
    // Every face's rotation once (the faces without a free vertex keep
    // theirs: their corners are held), then the iterations' region only.
    own_face_rotations(x, false);
    double E = local_step(x, scales, R, false, true);
    out.initial_energy = E;
    const bool watch_folds = s.stop_before_folding && !exact_count && s.max_iterations > 0 && folded_faces() == 0;
    // Watching for folds, each candidate's face rotations (of the faces
    // with a free vertex); otherwise the result's only.
    bool faces_current = true; // whether the face rotations belong to x
    const double tolerance = exact_count ? -std::numeric_limits<double>::infinity() : s.tolerance;
    const bool accelerated = s.acceleration_depth > 0 && !exact_count;
    Anderson_acceleration<> accelerate(accelerated ? s.acceleration_depth : 0);
    out.stop = s.max_iterations > 0 ? Refinement_stop::Iteration_limit : Refinement_stop::Not_run;
    constexpr std::size_t window = 3;
    std::vector<double> history{E};
    for(int it = 0; it < s.max_iterations; ++it)
    {
      const Eigen::MatrixXd g = global_step(
        [&](std::size_t f) -> Eigen::Matrix3d { return scales[f] * face_map(f, R.vertex); }, x_fixed, solver, true);
      ++out.solves;
      Eigen::MatrixXd x_next = accelerate.next(x, g);
      next_.vertex = R.vertex;
      double E_next = local_step(x_next, scales, next_, watch_folds, true);
      if(accelerated && !(E_next <= E))
      {
        // The accelerated step raised the energy (or left the valid
        // region): take the plain step, which cannot, and start afresh.
        ++out.rejected;
        accelerate.reset();
        x_next = g;
        next_.vertex = R.vertex;
        E_next = local_step(x_next, scales, next_, watch_folds, true);
      }
      if(watch_folds && folded_faces() > 0)
      {
        out.stop = Refinement_stop::Folding;
        faces_current = false; // they are the rejected candidate's
        break;
      }
      x = std::move(x_next);
      std::swap(R, next_);
      faces_current = watch_folds;
      E = E_next;
      ++out.iterations;
      // The mean relative decrease per iteration over the last `window`
      // iterations: accelerated steps fall unevenly, so one small step
      // does not mean convergence.
      history.push_back(E);
      const std::size_t back = std::min<std::size_t>(window, history.size() - 1);
      const double before = history[history.size() - 1 - back];
      const double decrease = before > 0.0 ? (before - E) / before / double(back) : 0.0;
      if(decrease < tolerance || E == 0.0)
      {
        out.stop = Refinement_stop::Converged;
        break;
      }
    }
    out.energy = E;
    if(!faces_current) own_face_rotations(x, true); // the result's, for the count
    out.folded_faces = folded_faces();
    return x;
  }

private:
  // The global step's map of face f: the mean of its corners' rotations (it
  // minimizes the corners' energies sum_c |J - s R_c P|^2 / 3).
  Eigen::Matrix3d face_map(std::size_t f, const std::vector<Eigen::Quaterniond>& vertex) const
  {
    const Triangle& t = ops_->faces()[f];
    return (vertex[std::size_t(t[0])].toRotationMatrix() + vertex[std::size_t(t[1])].toRotationMatrix() +
            vertex[std::size_t(t[2])].toRotationMatrix()) /
           3.0;
  }

  // A third of the areas of vertex v's faces.
  double vertex_area(std::size_t v) const
  {
    double a = 0.0;
    for(int f : incident_[v]) a += ops_->area(std::size_t(f));
    return a / 3.0;
  }

  // The gradient of x on face f: J(k, d) = d x_k / d d.
  Eigen::Matrix3d gradient(const Eigen::MatrixXd& x, std::size_t f) const
  {
    const Triangle& t = ops_->faces()[f];
    Eigen::Matrix3d P; // rows: corners
    for(int c = 0; c < 3; ++c) P.row(c) = x.row(t[c]);
    return (ops_->hat_gradients(f) * P).transpose();
  }

  const Discrete_operators* ops_;
  const Face_map_guidance* guidance_;
  Flat_lists incident_; // faces around each vertex
  std::vector<int> active_faces_, active_vertices_; // with a free vertex; their corners
  double total_area_ = 0.0, active_area_ = 0.0;
  const std::vector<Eigen::Quaterniond>* anchor_ = nullptr;
  double anchor_weight_ = 0.0;
  // Scratch space of the iterations, kept across them.
  std::vector<double> energy_; // per block of faces
  std::vector<Eigen::Quaternionf> face_rotations_;
  std::vector<std::size_t> folded_; // per block of faces
  Rotations next_;
  Eigen::MatrixXd rhs_;
  Face_map_guidance::Workspace scratch_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_DEFORMATION_RIGIDITY_REFINEMENT_H
