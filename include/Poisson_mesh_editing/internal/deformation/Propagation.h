// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_DEFORMATION_PROPAGATION_H
#define PME_INTERNAL_DEFORMATION_PROPAGATION_H

// How the frame and scale changes of the conditions reach the free
// vertices (Yu et al. 2004, 3.3), on index arrays: distances along the
// original mesh, each condition's strength field, weights within a
// condition (nearest, uniform, 1/d, Gaussian; farthest-point distance
// sources), and the strength-weighted average across conditions.

#include <Poisson_mesh_editing/deformation_settings.h>
#include <Poisson_mesh_editing/geodesic_distances.h>
#include <Poisson_mesh_editing/internal/deformation/Condition_set.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// `SolverTraits`: the heat method's factorization (the deformation's solver).
template <class SolverTraits>
class Change_propagation
{
public:
  // `settings` must outlive this object (the deformation owns both).
  Change_propagation(const Deformation_domain& domain, const Deformation_settings& settings,
                     const SolverTraits& traits)
    : domain_(domain), settings_(&settings), n_(domain.size()), mean_edge_(mean_edge_length(domain.X0, domain.faces)),
      traits_(traits)
  {}

  double mean_edge() const { return mean_edge_; }

  // Distances from a new condition (once per condition, with the method of
  // the settings in force), then its strength field.
  void attach(Condition_data& d)
  {
    if(!distances_ || distances_->method() != settings_->distances)
      distances_ = std::make_unique<Vertex_distances<SolverTraits>>(domain_.X0, domain_.faces, settings_->distances,
                                                                    traits_);
    d.dmin = distances_->from(d.vertices, &d.nearest);
    resolve_propagation(d);
  }

  // Radius, sigma and the strength field of a condition from its distances.
  void resolve_propagation(Condition_data& d)
  {
    const Propagation_settings& p = d.propagation;
    double far = 0.0;
    for(double x : d.dmin)
      if(std::isfinite(x)) far = std::max(far, x);
    // Automatic: just beyond the farthest reachable vertex, so that every
    // reachable vertex has a (possibly tiny) positive strength.
    const bool inverse = p.strength == Strength_field::Inverse_distance;
    d.radius = p.influence_radius > 0.0 ? p.influence_radius
               : inverse              ? std::numeric_limits<double>::infinity()
                                      : far * (1.0 + 1e-9);
    d.sigma = p.sigma_d > 0.0 ? p.sigma_d : 5.0 * mean_edge_;
    d.strength.assign(n_, 0.0);
    for(std::size_t v = 0; v < n_; ++v)
    {
      const double x = d.dmin[v];
      if(!std::isfinite(x)) continue;
      if(x == 0.0) { d.strength[v] = 1.0; continue; }
      if(!(d.radius > 0.0) || x > d.radius) continue;
      switch(p.strength)
      {
      case Strength_field::Constant: d.strength[v] = 1.0; break;
      case Strength_field::Linear: d.strength[v] = 1.0 - x / d.radius; break;
      case Strength_field::Cosine: d.strength[v] = 0.5 * (1.0 + std::cos(M_PI * x / d.radius)); break;
      case Strength_field::Inverse_distance: d.strength[v] = std::min(1.0, mean_edge_ / x); break;
      }
    }
    d.weights_ready = false;
    d.weights.clear();
  }

  // Farthest-point samples of a condition and the normalized weight of each
  // sample at every vertex (Linear: 1/d; Gaussian around d_min).
  void prepare_weights(Condition_data& d)
  {
    if(d.weights_ready) return;
    const std::size_t m = d.vertices.size();
    const std::size_t K = std::min(m, settings_->max_distance_sources);
    std::vector<std::vector<double>> field;
    d.samples.clear();
    if(K == m)
      for(std::size_t k = 0; k < m; ++k) d.samples.push_back(int(k));
    else
    {
      // From the condition's first vertex by position, each next sample the
      // farthest from those taken (ties by position): the samples do not
      // depend on the order the vertices were given in.
      std::vector<double> to_set(m, std::numeric_limits<double>::infinity());
      auto before = [&](std::size_t a, std::size_t b) {
        const Eigen::Vector3d p = domain_.X0.row(d.vertices[a]), q = domain_.X0.row(d.vertices[b]);
        return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
      };
      std::size_t next = 0;
      for(std::size_t j = 1; j < m; ++j)
        if(before(j, next)) next = j;
      for(std::size_t k = 0; k < K; ++k)
      {
        d.samples.push_back(int(next));
        field.push_back(distances_->from({d.vertices[next]}));
        const std::vector<double>& f = field.back();
        for(std::size_t j = 0; j < m; ++j) to_set[j] = std::min(to_set[j], f[std::size_t(d.vertices[j])]);
        next = 0;
        for(std::size_t j = 1; j < m; ++j)
          if(to_set[j] > to_set[next] || (to_set[j] == to_set[next] && before(j, next))) next = j;
      }
    }
    if(field.empty())
      for(int k : d.samples) field.push_back(distances_->from({d.vertices[std::size_t(k)]}));
    d.cell.assign(m, 0);
    for(std::size_t j = 0; j < m; ++j)
    {
      double best = std::numeric_limits<double>::infinity();
      for(std::size_t k = 0; k < K; ++k)
        if(field[k][std::size_t(d.vertices[j])] < best) { best = field[k][std::size_t(d.vertices[j])]; d.cell[j] = int(k); }
    }
    d.weights.assign(n_ * K, 0.0f);
    const double tiny = 1e-12 * (mean_edge_ > 0.0 ? mean_edge_ : 1.0);
    const bool gauss = d.propagation.weighting == Weighting_scheme::Gaussian;
    for(std::size_t v = 0; v < n_; ++v)
    {
      if(!std::isfinite(d.dmin[v])) continue;
      double total = 0.0;
      float* w = &d.weights[v * K];
      for(std::size_t k = 0; k < K; ++k)
      {
        const double x = field[k][v];
        double wk = 0.0;
        if(std::isfinite(x))
          wk = gauss ? std::exp(-(x - d.dmin[v]) * (x - d.dmin[v]) / (2.0 * d.sigma * d.sigma)) : 1.0 / std::max(x, tiny);
        w[k] = float(wk);
        total += wk;
      }
      if(total > 0.0) for(std::size_t k = 0; k < K; ++k) w[k] = float(w[k] / total);
    }
    d.weights_ready = true;
  }

  // A condition's rotation and log-scale at every vertex (its propagated
  // change, before strengths are applied).
  void condition_field(Condition_data& d, std::vector<Eigen::Quaterniond>& qf, std::vector<double>& lf,
                       const std::vector<Eigen::Quaterniond>& qc, const std::vector<double>& sc)
  {
    const std::size_t m = d.vertices.size();
    qf.assign(n_, Eigen::Quaterniond::Identity());
    lf.assign(n_, 0.0);
    if(d.kind == Condition_kind::Fixed) return;
    std::vector<Eigen::Quaterniond> qv(m);
    std::vector<double> lv(m);
    bool same = true;
    for(std::size_t k = 0; k < m; ++k)
    {
      qv[k] = qc[std::size_t(d.vertices[k])];
      lv[k] = std::log(sc[std::size_t(d.vertices[k])]);
      same = same && qv[k].coeffs() == qv[0].coeffs() && lv[k] == lv[0];
    }
    if(same || d.propagation.weighting == Weighting_scheme::Uniform)
    {
      std::vector<double> ones(m, 1.0);
      const Eigen::Quaterniond qa = same ? qv[0] : average_rotations(qv.data(), ones.data(), m, settings_->averaging);
      double la = 0.0;
      for(double l : lv) la += l;
      la = same ? lv[0] : la / double(m);
      std::fill(qf.begin(), qf.end(), qa);
      std::fill(lf.begin(), lf.end(), la);
      return;
    }
    if(d.propagation.weighting == Weighting_scheme::Nearest)
    {
      for(std::size_t v = 0; v < n_; ++v)
        if(d.nearest[v] >= 0) { qf[v] = qv[std::size_t(d.nearest[v])]; lf[v] = lv[std::size_t(d.nearest[v])]; }
      return;
    }
    prepare_weights(d);
    const std::size_t K = d.samples.size();
    // Each sample carries the average change of its cell.
    std::vector<Eigen::Quaterniond> qs(K);
    std::vector<double> ls(K, 0.0), count(K, 0.0);
    {
      std::vector<std::vector<Eigen::Quaterniond>> members(K);
      for(std::size_t j = 0; j < m; ++j)
      {
        members[std::size_t(d.cell[j])].push_back(qv[j]);
        ls[std::size_t(d.cell[j])] += lv[j];
        count[std::size_t(d.cell[j])] += 1.0;
      }
      for(std::size_t k = 0; k < K; ++k)
      {
        std::vector<double> ones(members[k].size(), 1.0);
        qs[k] = members[k].empty() ? qv[std::size_t(d.samples[k])] : average_rotations(members[k].data(), ones.data(), ones.size(), settings_->averaging);
        ls[k] = count[k] > 0.0 ? ls[k] / count[k] : lv[std::size_t(d.samples[k])];
      }
    }
    internal::for_each_index(n_, [&](std::size_t v) {
      if(!std::isfinite(d.dmin[v])) return;
      std::vector<double> w(K);
      double l = 0.0;
      for(std::size_t k = 0; k < K; ++k) { w[k] = double(d.weights[v * K + k]); l += w[k] * ls[k]; }
      qf[v] = average_rotations(qs.data(), w.data(), K, settings_->averaging);
      lf[v] = l;
    });
  }

  // Per-vertex rotations and scales: a constrained vertex keeps its own; a
  // free vertex averages every condition's field weighted by its strength
  // there (fixed conditions as the identity), identity where none reaches.
  void propagate(Condition_set<>& conditions, const std::vector<Eigen::Quaterniond>& qc, const std::vector<double>& sc,
                 std::vector<Eigen::Quaterniond>& vertex_q_, std::vector<double>& vertex_s_)
  {
    std::vector<Condition_data*> live;
    vertex_q_.assign(n_, Eigen::Quaterniond::Identity());
    vertex_s_.assign(n_, 1.0);
    for(Condition_data& d : conditions.all()) if(d.alive) live.push_back(&d);
    const std::size_t B = live.size();
    std::vector<std::vector<Eigen::Quaterniond>> qf(B);
    std::vector<std::vector<double>> lf(B);
    for(std::size_t b = 0; b < B; ++b) condition_field(*live[b], qf[b], lf[b], qc, sc);
    internal::for_each_index(n_, [&](std::size_t v) {
      if(conditions.owner(v) >= 0) { vertex_q_[v] = qc[v]; vertex_s_[v] = sc[v]; return; }
      std::vector<Eigen::Quaterniond> q(B);
      std::vector<double> w(B);
      double total = 0.0, l = 0.0;
      for(std::size_t b = 0; b < B; ++b)
      {
        q[b] = qf[b][v];
        w[b] = live[b]->strength[v];
        total += w[b];
        l += w[b] * lf[b][v];
      }
      if(!(total > 0.0)) return;
      vertex_q_[v] = average_rotations(q.data(), w.data(), B, settings_->averaging);
      vertex_s_[v] = std::exp(l / total);
    });
  }

private:
  const Deformation_domain& domain_;
  const Deformation_settings* settings_;
  std::size_t n_;
  double mean_edge_;
  SolverTraits traits_;
  std::unique_ptr<Vertex_distances<SolverTraits>> distances_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_DEFORMATION_PROPAGATION_H
