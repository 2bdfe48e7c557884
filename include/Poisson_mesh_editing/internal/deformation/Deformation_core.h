// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_DEFORMATION_DEFORMATION_CORE_H
#define PME_INTERNAL_DEFORMATION_DEFORMATION_CORE_H

// Deformation by generalized boundary conditions on index arrays: the
// recipe of Yu et al. (2004, 3.2, 3.3) as conditions -> propagation ->
// per-face maps -> one Poisson solve. `Poisson_deformation` is this core
// behind a mesh; merging uses it directly on its parts.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Mesh_pyramid.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/internal/deformation/Condition_propagation.h>
#include <Poisson_mesh_editing/internal/deformation/Rigidity_refinement.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

template <class SolverTraits>
class Deformation_core
{
public:
  using Condition = Condition_set<>::Condition;

  Deformation_core(Point_matrix X0, std::vector<Triangle> F, const Deformation_settings& settings,
                   const SolverTraits& traits)
    : settings_(checked(settings)), field_(std::move(X0), std::move(F), settings_, traits),
      ops_(field_.domain().X0, field_.domain().faces), guidance_(ops_),
      refinement_(ops_, guidance_), traits_(traits)
  {
    if(field_.domain().faces.empty()) throw Invalid_input("mesh: no face to deform");
    report_.degenerate_faces = ops_.degenerate_faces().size();
  }

  Deformation_core(const Deformation_core&) = delete;
  Deformation_core& operator=(const Deformation_core&) = delete;

  std::size_t number_of_vertices() const { return field_.domain().size(); }
  const Point_matrix& original_points() const { return field_.domain().X0; }
  const std::vector<Triangle>& triangles() const { return field_.domain().faces; }
  const Deformation_settings& settings() const { return settings_; }
  void set_settings(const Deformation_settings& s)
  {
    const Multiresolution_settings& a = settings_.multiresolution;
    const Multiresolution_settings& b = checked(s).multiresolution;
    const bool same_pyramid = a.coarse_vertices == b.coarse_vertices && a.coarse_fraction == b.coarse_fraction &&
                              a.levels == b.levels;
    settings_ = s;
    field_.set_settings(s);
    if(!same_pyramid) drop_pyramid();
    if(coarse_) coarse_->set_settings(coarse_settings());
  }
  const Deformation_report& report() const { return report_; }
  const std::vector<Eigen::Quaterniond>& vertex_rotations() const { return field_.vertex_rotations(); }
  const std::vector<double>& vertex_scales() const { return field_.vertex_scales(); }

  // ---- conditions ----
  Condition add(Condition_kind kind, std::vector<int> vertices, Condition_shape shape, const Propagation_settings& p)
  {
    // Distances are computed when a full-resolution propagation first
    // needs them (multiresolution computes them on the coarse level only).
    const Condition c = field_.add(kind, std::move(vertices), shape, p);
    constrained_set_changed();
    return c;
  }
  void remove(Condition c) { field_.remove(c); constrained_set_changed(); }
  void set_propagation(Condition c, const Propagation_settings& p)
  {
    field_.set_propagation(c, p);
    if(coarse_) coarse_->set_propagation(coarse_conditions_[c], p);
  }
  const Condition_data& condition(Condition c) const { return field_.condition(c); }
  // The condition with its distances and strengths (computed now if needed).
  const Condition_data& attached(Condition c) { return field_.attached(c); }
  Condition_set<>& conditions() { return field_.conditions(); }
  std::size_t slot_in(Condition c, std::size_t i) const { return field_.conditions().slot_in(c, i); }

  // ---- solving ----

  // The deformed positions for the current conditions: on the pyramid's
  // coarsest level when multiresolution is on and the mesh is large enough.
  Point_matrix compute()
  {
    Point_matrix X;
    compute_into(X);
    return X;
  }
  void compute_into(Point_matrix& X)
  {
    if(settings_.multiresolution.enabled && ensure_pyramid())
      compute_multiresolution(X);
    else
    {
      X = compute_full_resolution();
      report_.level = settings_.multiresolution.enabled ? Solve_level::Mesh_too_small : Solve_level::Full_resolution;
    }
  }

  // The deformed positions by a solve on the whole mesh.
  Point_matrix compute_full_resolution()
  {
    attach_all();
    std::vector<bool> constrained;
    const Eigen::MatrixXd x = field_.conditions().constrained_values(constrained);
    ensure_solver(constrained);
    report_.conditions = field_.conditions().live();
    report_.solves = 0;
    std::vector<Eigen::Quaterniond> qc;
    std::vector<double> sc;
    field_.conditions().constrained_changes(qc, sc);
    const bool naive = settings_.mode == Editing_mode::Naive;
    if(!naive && field_.conditions().any_moved())
    {
      const Point_matrix Y = solve_with(qc, sc, x, false, false);
      field_.conditions().refit_moved(Y, qc);
    }
    report_.level = Solve_level::Full_resolution;
    report_.solve_vertices = field_.domain().size();
    if(!naive) field_.propagate(qc, sc);
    // The constrained changes are in the propagated field now: freed before
    // the solves (at 10M vertices they take 0.4 GB).
    std::vector<Eigen::Quaterniond>().swap(qc);
    std::vector<double>().swap(sc);
    return solve_with(qc, sc, x, naive, true, true);
  }

  // Per vertex, the linear map s R of the deformation X of the last solve
  // (X its result): the rotation nearest to the vertex's faces' gradients
  // and the propagated scale; what the details of a pyramid follow.
  void vertex_maps(const Point_matrix& X, std::vector<Eigen::Matrix3d>& A)
  {
    if(face_s_.size() != field_.domain().faces.size()) face_s_.assign(field_.domain().faces.size(), 1.0);
    Rigidity_refinement<>::Rotations& R = rotations_;
    if(R.vertex.size() != field_.size()) R.vertex = field_.vertex_rotations();
    refinement_.local_step(X, face_s_, R, false);
    A.resize(field_.domain().size());
    for(std::size_t v = 0; v < field_.domain().size(); ++v)
      A[v] = (field_.vertex_scales().size() == field_.size() ? field_.vertex_scales()[v] : 1.0) *
             R.vertex[v].toRotationMatrix();
  }

  // The propagation alone, into vertex_rotations() / vertex_scales().
  void propagate_changes()
  {
    std::vector<bool> constrained;
    field_.conditions().constrained_values(constrained); // throws without a condition
    report_.conditions = field_.conditions().live();
    field_.propagate_changes();
  }

  // The factorization for the current constrained set, now (the pyramid
  // and the coarse level's in multiresolution).
  void prepare()
  {
    std::vector<bool> constrained;
    field_.conditions().constrained_values(constrained);
    if(settings_.multiresolution.enabled && ensure_pyramid())
      coarse_->prepare();
    else
      ensure_solver(constrained);
  }

  // The pyramid of the current constrained set, or null (none built yet,
  // or the mesh is too small).
  const Mesh_pyramid* pyramid() const { return pyramid_.get(); }

private:
  static const Deformation_settings& checked(const Deformation_settings& s)
  {
    check_deformation_settings(s);
    return s;
  }

  void constrained_set_changed()
  {
    solver_.reset();
    drop_pyramid();
  }

  void drop_pyramid()
  {
    if(coarse_) retired_factorizations_ += coarse_->report().factorizations;
    pyramid_.reset();
    coarse_.reset();
    too_small_ = false;
  }

  Deformation_settings coarse_settings() const
  {
    Deformation_settings cs = settings_;
    cs.multiresolution = Multiresolution_settings();
    return cs;
  }

  // Every factorization made, of the mesh and of coarse levels.
  std::size_t factorizations() const
  {
    return fine_factorizations_ + retired_factorizations_ + (coarse_ ? coarse_->report().factorizations : 0);
  }

  void attach_all() { field_.attach_all(); }

  // The coarse size the settings ask for; 0 when the mesh is too small.
  std::size_t coarse_size() const
  {
    const Multiresolution_settings& m = settings_.multiresolution;
    const std::size_t n = field_.domain().size();
    std::size_t target = m.coarse_vertices;
    if(target == 0) target = m.coarse_fraction > 0.0 ? std::size_t(std::ceil(m.coarse_fraction * double(n))) : 3000;
    target = std::max<std::size_t>(target, 4);
    return n >= 2 * target ? target : 0;
  }

  // Builds the pyramid and the coarse level's conditions for the current
  // constrained set; false when the mesh is too small for the settings.
  bool ensure_pyramid()
  {
    if(coarse_) return true;
    if(too_small_) return false;
    std::vector<bool> constrained;
    field_.conditions().constrained_values(constrained); // throws without a condition
    const std::size_t target = coarse_size();
    if(target == 0) { too_small_ = true; return false; }
    // A vertex condition, and a vertex moved on its own, is on every
    // level; the other conditions' vertices merge only among themselves,
    // along their outlines where these are straight (Mesh_pyramid), so a
    // condition is the same connected set of the same shape there.
    const std::size_t n = field_.domain().size();
    std::vector<int> group(n, -1);
    std::vector<char> pinned(n, 0);
    const std::vector<Condition_data>& all = field_.conditions().all();
    for(std::size_t c = 0; c < all.size(); ++c)
    {
      if(!all[c].alive) continue;
      for(std::size_t k = 0; k < all[c].vertices.size(); ++k)
      {
        const std::size_t v = std::size_t(all[c].vertices[k]);
        group[v] = int(c);
        pinned[v] = all[c].shape == Condition_shape::Vertex || all[c].moved[k];
      }
    }
    const Multiresolution_settings& m = settings_.multiresolution;
    auto pyramid = std::make_unique<Mesh_pyramid>(field_.domain().X0, field_.domain().faces, target, m.levels, group, pinned, m.progress);
    const Mesh_pyramid::Level& top = pyramid->coarsest();
    Point_matrix Xc(Eigen::Index(top.vertices.size()), 3);
    std::vector<int> coarse_of(n, -1);
    for(std::size_t i = 0; i < top.vertices.size(); ++i)
    {
      Xc.row(Eigen::Index(i)) = field_.domain().X0.row(top.vertices[i]);
      coarse_of[std::size_t(top.vertices[i])] = int(i);
    }
    auto coarse = std::make_unique<Deformation_core>(std::move(Xc), top.faces, coarse_settings(), traits_);
    coarse_conditions_.assign(all.size(), 0);
    coarse_slots_.assign(all.size(), std::vector<std::size_t>());
    for(std::size_t c = 0; c < all.size(); ++c)
    {
      if(!all[c].alive) continue;
      std::vector<int> vertices;
      for(std::size_t k = 0; k < all[c].vertices.size(); ++k)
      {
        const int i = coarse_of[std::size_t(all[c].vertices[k])];
        if(i < 0) continue;
        vertices.push_back(i);
        coarse_slots_[c].push_back(k);
      }
      coarse_conditions_[c] = coarse->add(all[c].kind, std::move(vertices), all[c].shape, all[c].propagation);
    }
    pyramid_ = std::move(pyramid);
    coarse_ = std::move(coarse);
    ++report_.pyramids;
    return true;
  }

  // One edit on the coarsest level, then the details added back; the
  // constrained vertices end exactly at their conditions' positions.
  void compute_multiresolution(Point_matrix& X)
  {
    const std::vector<Condition_data>& all = field_.conditions().all();
    for(std::size_t c = 0; c < all.size(); ++c)
    {
      if(!all[c].alive) continue;
      Condition_data& d = coarse_->conditions().at(coarse_conditions_[c]);
      const std::vector<std::size_t>& slot = coarse_slots_[c];
      for(std::size_t k = 0; k < slot.size(); ++k)
      {
        d.P[k] = all[c].P[slot[k]];
        d.R[k] = all[c].R[slot[k]];
        d.s[k] = all[c].s[slot[k]];
        d.moved[k] = all[c].moved[slot[k]];
      }
    }
    const Point_matrix Y = coarse_->compute_full_resolution();
    coarse_->vertex_maps(Y, maps_);
    pyramid_->collapse(Y, maps_, X);
    for(const Condition_data& d : all)
      if(d.alive)
        for(std::size_t k = 0; k < d.vertices.size(); ++k) X.row(d.vertices[k]) = d.P[k].transpose();
    const std::size_t pyramids = report_.pyramids, degenerate = report_.degenerate_faces;
    report_ = coarse_->report();
    report_.factorizations = factorizations();
    report_.pyramids = pyramids;
    report_.degenerate_faces = degenerate;
    report_.level = Solve_level::Coarse_level;
  }

  void ensure_solver(const std::vector<bool>& constrained)
  {
    if(!solver_)
    {
      solver_ = std::make_unique<Poisson_solver<SolverTraits>>(ops_, constrained, traits_);
      refinement_.set_constrained(constrained);
      ++fine_factorizations_;
      const std::size_t n = field_.domain().size();
      fine_.constrained_vertices = std::size_t(std::count(constrained.begin(), constrained.end(), true));
      fine_.free_vertices = n - fine_.constrained_vertices;
      fine_.unconstrained_components.clear();
      std::vector<char> touched(ops_.number_of_components(), 0);
      const std::vector<int>& comp = ops_.vertex_components();
      for(std::size_t i = 0; i < n; ++i)
        if(constrained[i]) touched[std::size_t(comp[i])] = 1;
      std::vector<char> listed(touched.size(), 0);
      for(std::size_t i = 0; i < n; ++i)
      {
        const std::size_t c = std::size_t(comp[i]);
        if(!touched[c] && !listed[c]) { listed[c] = 1; fine_.unconstrained_components.push_back(i); }
      }
    }
    report_.factorizations = factorizations();
    report_.constrained_vertices = fine_.constrained_vertices;
    report_.free_vertices = fine_.free_vertices;
    report_.unconstrained_components = fine_.unconstrained_components;
    report_.solver = solver_->solver_description();
  }

  // The per-face scales of the propagated changes: the geometric mean of
  // the corners' scales.
  void propagated_face_scales()
  {
    const std::vector<Triangle>& F = field_.domain().faces;
    face_s_.resize(F.size());
    for_each_index(F.size(), [&](std::size_t f) {
      const Triangle& t = F[f];
      const std::vector<double>& s = field_.vertex_scales();
      face_s_[f] = std::cbrt(s[std::size_t(t[0])] * s[std::size_t(t[1])] * s[std::size_t(t[2])]);
    });
  }

  // The per-face rotation of the propagated changes: the average of the
  // corners' rotations (computed where the guidance asks for it: it is
  // used once per edit, and at 20M faces it would take 640 MB to keep).
  Eigen::Quaterniond propagated_face_rotation(std::size_t f) const
  {
    const Triangle& t = field_.domain().faces[f];
    const std::vector<Eigen::Quaterniond>& q = field_.vertex_rotations();
    const Eigen::Quaterniond q3[3] = {q[std::size_t(t[0])], q[std::size_t(t[1])], q[std::size_t(t[2])]};
    const bool same = q3[0].coeffs() == q3[1].coeffs() && q3[0].coeffs() == q3[2].coeffs();
    static constexpr double ones[3] = {1.0, 1.0, 1.0};
    return same ? q3[0] : average_rotations(q3, ones, 3, settings_.averaging);
  }

  // One Poisson solve with the maps of the propagated changes (identity in
  // naive mode), then the as-rigid-as-possible refinement (or the older
  // fixed number of rotation refinements); x holds the Dirichlet values.
  // `propagated`: the propagation was run already (qc and sc unused).
  Point_matrix solve_with(const std::vector<Eigen::Quaterniond>& qc, const std::vector<double>& sc,
                          const Eigen::MatrixXd& x_in, bool naive, bool refine = true, bool propagated = false)
  {
    if(naive)
      field_.set_identity();
    else if(!propagated)
      field_.propagate(qc, sc);
    propagated_face_scales();
    Eigen::MatrixXd x = refinement_.global_step(
      [&](std::size_t f) -> Eigen::Matrix3d { return face_s_[f] * propagated_face_rotation(f).toRotationMatrix(); },
      x_in, *solver_, true);
    ++report_.solves;
    Refinement_settings r = settings_.refinement;
    const bool fixed_count = settings_.rotation_refinements > 0;
    if(fixed_count) r.max_iterations = settings_.rotation_refinements;
    if(naive || !refine) r.max_iterations = 0;
    report_.refinement_start = Refinement_start::Propagated;
    const bool refining = r.max_iterations > 0 && !fixed_count;
    double trust = 0.0;
    refinement_.set_anchor(nullptr, 0.0);
    if(refining && (r.start != Refinement_start::Propagated || r.rotation_anchoring > 0.0))
    {
      // Naive editing's solve (one more back-substitution), and the
      // rigidity of both: where the propagated rotations disagree with the
      // handles' motion (the cactus), naive editing is nearer to rigid and
      // the refinement starts there; where the propagation is much more
      // rigid than naive editing (a bend, a twist), its rotations are
      // trusted and anchor the refinement.
      Eigen::MatrixXd x_naive =
        refinement_.global_step([](std::size_t) { return Eigen::Matrix3d::Identity(); }, x_in, *solver_, true);
      ++report_.solves;
      rotations_.vertex = field_.vertex_rotations();
      const double E_naive = refinement_.local_step(x_naive, face_s_, rotations_, false, true);
      rotations_.vertex = field_.vertex_rotations();
      const double E_propagated = refinement_.local_step(x, face_s_, rotations_, false, true);
      if(r.start == Refinement_start::Naive || (r.start == Refinement_start::Lower_energy && E_naive < E_propagated))
      {
        x.swap(x_naive);
        report_.refinement_start = Refinement_start::Naive;
      }
      if(E_naive > 0.0) trust = std::max(0.0, 1.0 - 2.0 * E_propagated / E_naive);
    }
    report_.rotation_anchoring = refining ? r.rotation_anchoring * trust : 0.0;
    refinement_.set_anchor(&field_.vertex_rotations(), report_.rotation_anchoring);
    Rigidity_refinement<>::Outcome out;
    rotations_.vertex = field_.vertex_rotations(); // the propagated rotations start the search
    x = refinement_.run(std::move(x), x_in, face_s_, rotations_, r, *solver_, out, fixed_count);
    report_.solves += out.solves;
    report_.refinement_iterations = out.iterations;
    report_.rejected_accelerations = out.rejected;
    report_.refinement_stop = out.stop;
    report_.initial_energy = out.initial_energy;
    report_.energy = out.energy;
    report_.folded_faces = out.folded_faces;
    return x;
  }

  Deformation_settings settings_;
  Condition_propagation<SolverTraits> field_; // the conditions and their propagation
  Discrete_operators ops_;
  Face_map_guidance guidance_;
  Rigidity_refinement<> refinement_;
  SolverTraits traits_;
  std::unique_ptr<Poisson_solver<SolverTraits>> solver_;
  Rigidity_refinement<>::Rotations rotations_; // of the result (refined)
  std::vector<double> face_s_;             // per-face scales
  Deformation_report report_;
  // Multiresolution: the pyramid of the constrained set, the coarse level's
  // deformation, each condition's coarse counterpart and which of its
  // slots survive there.
  std::unique_ptr<Mesh_pyramid> pyramid_;
  std::unique_ptr<Deformation_core> coarse_;
  std::vector<Condition> coarse_conditions_;
  std::vector<std::vector<std::size_t>> coarse_slots_;
  std::vector<Eigen::Matrix3d> maps_;
  Deformation_report fine_; // the counts of the full-resolution factorization
  std::size_t fine_factorizations_ = 0, retired_factorizations_ = 0;
  bool too_small_ = false;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_DEFORMATION_DEFORMATION_CORE_H
