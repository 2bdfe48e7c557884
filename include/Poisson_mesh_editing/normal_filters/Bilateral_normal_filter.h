// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_NORMAL_FILTERS_BILATERAL_NORMAL_FILTER_H
#define PME_NORMAL_FILTERS_BILATERAL_NORMAL_FILTER_H

/// \file Bilateral_normal_filter.h
/// The bilateral normal filter of Yu et al. 2004 (4.3) and Zheng et al.
/// 2011, and Gaussian smoothing of normals: models of `Normal_filter`.

#include <Poisson_mesh_editing/Normal_filter.h>

#include <string>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDenoising
/// The paper's bilateral filter (Yu et al. 2004, 4.3; the same as Zheng
/// et al.'s 2011 bilateral normal filter up to its range measure): a joint
/// bilateral pass whose range weight compares the two faces' own normals
/// (the angle between them), not cut off. Strong on fine detail; a face
/// the noise turned over sees all its neighbours as "across an edge" and
/// keeps its wrong normal.
class Bilateral_normal_filter : public Normal_filter
{
public:
  /// The filter's parameters.
  struct Parameters
  {
    double sigma_s = 1.0;                            ///< spatial sigma, mean edge lengths
    double sigma_r = 0.2 * 3.14159265358979323846;   ///< range sigma, radians (the paper's 0.2 pi)
    int passes = 1;                                  ///< passes per Poisson solve
    int rings = 0;                                   ///< neighbourhood: 0 by distance (2 sigma_s), k edge-rings
    int iterations = 5;                              ///< Poisson solves wanted when the settings leave it
  };

  /// A bilateral filter with the default parameters.
  Bilateral_normal_filter() : Bilateral_normal_filter(Parameters()) {}
  /// A filter with the parameters `p` (checked: `Invalid_input` naming the first one out of range).
  explicit Bilateral_normal_filter(const Parameters& p) : p_(p)
  {
    internal::check_joint_parameters("bilateral", p_.sigma_s, p_.sigma_r, p_.passes, p_.rings, p_.iterations);
  }

  /// The parameters.
  const Parameters& parameters() const { return p_; }

  std::string description() const override
  {
    return internal::joint_filter_description("bilateral", p_.sigma_s, p_.sigma_r, p_.passes);
  }

  int preferred_iterations() const override { return p_.iterations; }

  /// Filters `normals` in place (uses the workspace's vectors 1).
  void filter(const Normal_filter_domain& domain, const Face_geometry& geometry, std::vector<Eigen::Vector3d>& normals,
              Normal_filter_workspace& workspace) const override
  {
    self_guided_passes(domain, geometry, normals, internal::joint_weights(p_, p_.sigma_r, 4.0), p_.passes, workspace);
  }

private:
  Parameters p_;
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// Smoothing: a Gaussian on distance alone (no range weight), so sharp
/// features round off (`smooth_by_normals()`, and merging's seam).
class Gaussian_normal_filter : public Normal_filter
{
public:
  /// The filter's parameters.
  struct Parameters
  {
    double sigma_s = 1.0; ///< spatial sigma, mean edge lengths
    int passes = 1;       ///< passes per Poisson solve
    int rings = 0;        ///< neighbourhood: 0 by distance (2 sigma_s), k edge-rings
    int iterations = 5;   ///< Poisson solves wanted when the settings leave it
  };

  /// A Gaussian filter with the default parameters.
  Gaussian_normal_filter() : Gaussian_normal_filter(Parameters()) {}
  /// A filter with the parameters `p` (checked: `Invalid_input` naming the first one out of range).
  explicit Gaussian_normal_filter(const Parameters& p) : p_(p)
  {
    internal::check_joint_parameters("gaussian", p_.sigma_s, 1.0, p_.passes, p_.rings, p_.iterations);
  }

  /// The parameters.
  const Parameters& parameters() const { return p_; }

  std::string description() const override
  {
    return internal::joint_filter_description("gaussian", p_.sigma_s, 0.0, p_.passes);
  }

  bool keeps_sharp_features() const override { return false; }
  int preferred_iterations() const override { return p_.iterations; }

  /// Filters `normals` in place (uses the workspace's vectors 1).
  void filter(const Normal_filter_domain& domain, const Face_geometry& geometry, std::vector<Eigen::Vector3d>& normals,
              Normal_filter_workspace& workspace) const override
  {
    self_guided_passes(domain, geometry, normals, internal::joint_weights(p_, 0.0, 4.0), p_.passes, workspace);
  }

private:
  Parameters p_;
};

} // namespace Poisson_mesh_editing

#endif // PME_NORMAL_FILTERS_BILATERAL_NORMAL_FILTER_H
