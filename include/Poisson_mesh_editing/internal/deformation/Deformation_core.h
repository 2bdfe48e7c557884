// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_DEFORMATION_DEFORMATION_CORE_H
#define PME_INTERNAL_DEFORMATION_DEFORMATION_CORE_H

// Deformation by generalized boundary conditions on index arrays: the
// recipe of Yu et al. (2004, 3.2, 3.3) as conditions -> propagation ->
// per-face maps -> one Poisson solve. `Poisson_deformation` is this core
// behind a mesh; merging uses it directly on its parts.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/internal/deformation/Condition_set.h>
#include <Poisson_mesh_editing/internal/deformation/Propagation.h>
#include <Poisson_mesh_editing/internal/deformation/Rigidity_refinement.h>
#include <Poisson_mesh_editing/internal/parallel.h>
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
  using Condition = Condition_set::Condition;

  Deformation_core(Point_matrix X0, std::vector<Triangle> F, const Deformation_settings& settings,
                   const SolverTraits& traits)
    : settings_(checked(settings)), domain_(std::move(X0), std::move(F)), conditions_(domain_),
      propagation_(domain_, settings_), ops_(domain_.X0, domain_.faces), guidance_(ops_, domain_.X0),
      refinement_(ops_, guidance_), traits_(traits)
  {
    if(domain_.faces.empty()) throw Invalid_input("mesh: no face to deform");
    report_.degenerate_faces = ops_.degenerate_faces().size();
  }

  Deformation_core(const Deformation_core&) = delete;
  Deformation_core& operator=(const Deformation_core&) = delete;

  std::size_t number_of_vertices() const { return domain_.size(); }
  const Point_matrix& original_points() const { return domain_.X0; }
  const std::vector<Triangle>& triangles() const { return domain_.faces; }
  const Deformation_settings& settings() const { return settings_; }
  void set_settings(const Deformation_settings& s) { settings_ = checked(s); }
  const Deformation_report& report() const { return report_; }
  const std::vector<Eigen::Quaterniond>& vertex_rotations() const { return vertex_q_; }
  const std::vector<double>& vertex_scales() const { return vertex_s_; }

  // ---- conditions ----
  Condition add(Condition_kind kind, std::vector<int> vertices, Condition_shape shape, const Propagation_settings& p)
  {
    const Condition c = conditions_.add(kind, std::move(vertices), shape, p);
    propagation_.attach(conditions_.at(c));
    solver_.reset();
    return c;
  }
  void remove(Condition c) { conditions_.remove(c); solver_.reset(); }
  void set_propagation(Condition c, const Propagation_settings& p)
  {
    check_propagation_settings(p);
    Condition_data& d = conditions_.at(c);
    d.propagation = p;
    propagation_.resolve_propagation(d);
  }
  const Condition_data& condition(Condition c) const { return conditions_.at(c); }
  Condition_set& conditions() { return conditions_; }
  std::size_t slot_in(Condition c, std::size_t i) const { return conditions_.slot_in(c, i); }

  // ---- solving ----

  // The deformed positions for the current conditions.
  Point_matrix compute()
  {
    std::vector<bool> constrained;
    const Eigen::MatrixXd x = conditions_.constrained_values(constrained);
    ensure_solver(constrained);
    report_.conditions = conditions_.live();
    report_.solves = 0;
    std::vector<Eigen::Quaterniond> qc;
    std::vector<double> sc;
    conditions_.constrained_changes(qc, sc);
    const bool naive = settings_.mode == Editing_mode::Naive;
    if(!naive && conditions_.any_moved())
    {
      const Point_matrix Y = solve_with(qc, sc, x, false, false);
      conditions_.refit_moved(Y, qc);
    }
    return solve_with(qc, sc, x, naive);
  }

  // The propagation alone, into vertex_rotations() / vertex_scales().
  void propagate_changes()
  {
    std::vector<bool> constrained;
    conditions_.constrained_values(constrained); // throws without a condition
    report_.conditions = conditions_.live();
    std::vector<Eigen::Quaterniond> qc;
    std::vector<double> sc;
    conditions_.constrained_changes(qc, sc);
    propagation_.propagate(conditions_, qc, sc, vertex_q_, vertex_s_);
  }

  // The factorization for the current constrained set, now.
  void prepare()
  {
    std::vector<bool> constrained;
    conditions_.constrained_values(constrained);
    ensure_solver(constrained);
  }

private:
  static const Deformation_settings& checked(const Deformation_settings& s)
  {
    check_deformation_settings(s);
    return s;
  }

  void ensure_solver(const std::vector<bool>& constrained)
  {
    if(solver_) return;
    solver_ = std::make_unique<Poisson_solver<SolverTraits>>(ops_, constrained, traits_);
    ++report_.factorizations;
    const std::size_t n = domain_.size();
    report_.constrained_vertices = std::size_t(std::count(constrained.begin(), constrained.end(), true));
    report_.free_vertices = n - report_.constrained_vertices;
    report_.unconstrained_components.clear();
    std::vector<char> touched(ops_.number_of_components(), 0);
    const std::vector<int>& comp = ops_.vertex_components();
    for(std::size_t i = 0; i < n; ++i)
      if(constrained[i]) touched[std::size_t(comp[i])] = 1;
    std::vector<char> listed(touched.size(), 0);
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t c = std::size_t(comp[i]);
      if(!touched[c] && !listed[c]) { listed[c] = 1; report_.unconstrained_components.push_back(i); }
    }
  }

  // The per-face maps of the propagated changes: the average of the
  // corners' rotations and the geometric mean of their scales.
  void propagated_face_maps()
  {
    const std::vector<Triangle>& F = domain_.faces;
    face_q_.resize(F.size());
    face_s_.resize(F.size());
    for_each_index(F.size(), [&](std::size_t f) {
      const Triangle& t = F[f];
      const Eigen::Quaterniond q3[3] = {vertex_q_[std::size_t(t[0])], vertex_q_[std::size_t(t[1])],
                                        vertex_q_[std::size_t(t[2])]};
      const bool same = q3[0].coeffs() == q3[1].coeffs() && q3[0].coeffs() == q3[2].coeffs();
      static constexpr double ones[3] = {1.0, 1.0, 1.0};
      face_q_[f] = same ? q3[0] : average_rotations(q3, ones, 3, settings_.averaging);
      face_s_[f] = std::cbrt(vertex_s_[std::size_t(t[0])] * vertex_s_[std::size_t(t[1])] * vertex_s_[std::size_t(t[2])]);
    });
  }

  // One Poisson solve with the maps of the propagated changes (identity in
  // naive mode), then the as-rigid-as-possible refinement (or the older
  // fixed number of rotation refinements); x holds the Dirichlet values.
  Point_matrix solve_with(const std::vector<Eigen::Quaterniond>& qc, const std::vector<double>& sc,
                          const Eigen::MatrixXd& x_in, bool naive, bool refine = true)
  {
    if(naive)
    {
      vertex_q_.assign(domain_.size(), Eigen::Quaterniond::Identity());
      vertex_s_.assign(domain_.size(), 1.0);
    }
    else
      propagation_.propagate(conditions_, qc, sc, vertex_q_, vertex_s_);
    propagated_face_maps();
    Eigen::MatrixXd x = refinement_.global_step(
      [&](std::size_t f) -> Eigen::Matrix3d { return face_s_[f] * face_q_[f].toRotationMatrix(); }, x_in, *solver_);
    ++report_.solves;
    Refinement_settings r = settings_.refinement;
    const bool fixed_count = settings_.rotation_refinements > 0;
    if(fixed_count) r.max_iterations = settings_.rotation_refinements;
    if(naive || !refine) r.max_iterations = 0;
    report_.refinement_start = Refinement_start::Propagated;
    if(r.max_iterations > 0 && !fixed_count && r.start != Refinement_start::Propagated)
    {
      // Where the propagated rotations disagree with the handles' motion
      // (the cactus), naive editing can be nearer to rigid: start from the
      // solve of lower energy (one more back-substitution).
      Eigen::MatrixXd x_naive =
        refinement_.global_step([](std::size_t) { return Eigen::Matrix3d::Identity(); }, x_in, *solver_);
      ++report_.solves;
      rotations_.vertex = vertex_q_;
      const double E_naive = refinement_.local_step(x_naive, face_s_, rotations_, false);
      rotations_.vertex = vertex_q_;
      if(r.start == Refinement_start::Naive || E_naive < refinement_.local_step(x, face_s_, rotations_, false))
      {
        x.swap(x_naive);
        report_.refinement_start = Refinement_start::Naive;
      }
    }
    Rigidity_refinement::Outcome out;
    rotations_.vertex = vertex_q_; // the propagated rotations start the search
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
  Deformation_domain domain_;
  Condition_set conditions_;
  Change_propagation propagation_;
  Discrete_operators ops_;
  Face_map_guidance guidance_;
  Rigidity_refinement refinement_;
  SolverTraits traits_;
  std::unique_ptr<Poisson_solver<SolverTraits>> solver_;
  std::vector<Eigen::Quaterniond> vertex_q_;
  std::vector<double> vertex_s_;
  std::vector<Eigen::Quaterniond> face_q_; // per-face propagated rotations
  Rigidity_refinement::Rotations rotations_; // of the result (refined)
  std::vector<double> face_s_;             // per-face scales
  Deformation_report report_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_DEFORMATION_DEFORMATION_CORE_H
