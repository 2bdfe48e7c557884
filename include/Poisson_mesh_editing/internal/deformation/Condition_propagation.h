// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_DEFORMATION_CONDITION_PROPAGATION_H
#define PME_INTERNAL_DEFORMATION_CONDITION_PROPAGATION_H

// The generalized boundary conditions with their propagation, on index
// arrays and without a solver (Yu et al. 2004, 3.2 and 3.3): the original
// shape, the condition set and its edits, each condition's distances and
// strength field, and the per-vertex rotations and scales the changes
// spread to. The deformation core solves with these; merging carries a
// seam's frame changes into each part with them.

#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/internal/deformation/Condition_set.h>
#include <Poisson_mesh_editing/internal/deformation/Propagation.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// `SolverTraits`: the heat method's factorization (the deformation's solver).
template <class SolverTraits>
class Condition_propagation
{
public:
  using Condition = Condition_set<>::Condition;

  // The settings' averaging, distances and distance sources are used.
  Condition_propagation(Point_matrix X0, std::vector<Triangle> F, const Deformation_settings& settings,
                        const SolverTraits& traits)
    : settings_(settings), domain_(std::move(X0), std::move(F)), conditions_(domain_),
      propagation_(domain_, settings_, traits)
  {}

  Condition_propagation(const Condition_propagation&) = delete;
  Condition_propagation& operator=(const Condition_propagation&) = delete;

  const Deformation_domain& domain() const { return domain_; }
  std::size_t size() const { return domain_.size(); }
  void set_settings(const Deformation_settings& s) { settings_ = s; }

  // ---- conditions ----
  // Distances are computed when a propagation first needs them (attached()).
  Condition add(Condition_kind kind, std::vector<int> vertices, Condition_shape shape, const Propagation_settings& p)
  {
    return conditions_.add(kind, std::move(vertices), shape, p);
  }
  void remove(Condition c) { conditions_.remove(c); }
  void set_propagation(Condition c, const Propagation_settings& p)
  {
    check_propagation_settings(p);
    Condition_data& d = conditions_.at(c);
    d.propagation = p;
    if(!d.dmin.empty()) propagation_.resolve_propagation(d);
  }
  const Condition_data& condition(Condition c) const { return conditions_.at(c); }
  // The condition with its distances and strengths (computed now if needed).
  const Condition_data& attached(Condition c)
  {
    Condition_data& d = conditions_.at(c);
    if(d.dmin.empty()) propagation_.attach(d);
    return d;
  }
  void attach_all()
  {
    for(Condition_data& d : conditions_.all())
      if(d.alive && d.dmin.empty()) propagation_.attach(d);
  }
  Condition_set<>& conditions() { return conditions_; }
  const Condition_set<>& conditions() const { return conditions_; }

  // ---- propagation ----
  // The constrained vertices' changes `qc`, `sc` (Condition_set::
  // constrained_changes) spread to every vertex: vertex_rotations(),
  // vertex_scales().
  void propagate(const std::vector<Eigen::Quaterniond>& qc, const std::vector<double>& sc)
  {
    attach_all();
    propagation_.propagate(conditions_, qc, sc, vertex_q_, vertex_s_);
  }
  // The same from the conditions' current edits.
  void propagate_changes()
  {
    std::vector<Eigen::Quaterniond> qc;
    std::vector<double> sc;
    conditions_.constrained_changes(qc, sc);
    propagate(qc, sc);
  }
  // Every vertex unchanged (naive editing).
  void set_identity()
  {
    vertex_q_.assign(domain_.size(), Eigen::Quaterniond::Identity());
    vertex_s_.assign(domain_.size(), 1.0);
  }
  const std::vector<Eigen::Quaterniond>& vertex_rotations() const { return vertex_q_; }
  const std::vector<double>& vertex_scales() const { return vertex_s_; }

private:
  Deformation_settings settings_; // before propagation_, which points to it
  Deformation_domain domain_;
  Condition_set<> conditions_;
  Change_propagation<SolverTraits> propagation_;
  std::vector<Eigen::Quaterniond> vertex_q_;
  std::vector<double> vertex_s_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_DEFORMATION_CONDITION_PROPAGATION_H
