// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_NORMAL_FILTERS_GUIDED_NORMAL_FILTER_H
#define PME_NORMAL_FILTERS_GUIDED_NORMAL_FILTER_H

/// \file Guided_normal_filter.h
/// Guided mesh normal filtering (after Zhang et al. 2015): a model of `Normal_filter`.

#include <Poisson_mesh_editing/Normal_filter.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDenoising
/// Guided normal filtering (after Zhang et al. 2015): per face a guidance
/// normal, the mean normal of the most consistent patch containing the face,
/// then a joint bilateral pass whose range weight compares guidance normals,
/// not the noisy ones. Near a sharp edge a face's most consistent patch lies
/// on its own side, so edges stay sharp, and a face the noise turned over
/// takes its neighbours' normal.
///
/// Patches: the vertex-ring patches (a face and the faces sharing a vertex
/// with it) of the faces in a face's own vertex ring, and the edge-ring
/// patches (a face and its edge neighbours) of the face and its edge
/// neighbours, for the faces whose three corners lie on a sharp edge (a
/// cube's corner triangles), which no vertex-ring patch keeps on one side.
/// A patch's consistency is the spread of its normals (the largest squared
/// distance of a member's normal from the patch's mean normal; smaller is
/// more consistent): a patch straddling a sharp edge has members far from
/// its mean and loses to a patch on one side. An edge-ring patch, being
/// smaller, is taken only if its spread is below a quarter of the best
/// vertex-ring patch's.
class Guided_normal_filter : public Normal_filter
{
public:
  /// The filter's parameters.
  struct Parameters
  {
    /// Spatial sigma, in mean edge lengths.
    double sigma_s = 1.0;
    /// Range sigma, radians (angle between guidance normals); the range
    /// weight is zero beyond `2 sigma_r`, so a clean mesh whose features
    /// are sharper than that is a fixed point.
    double sigma_r = 0.15 * 3.14159265358979323846;
    /// Passes (guidance, then joint bilateral sum) per Poisson solve.
    int passes = 1;
    /// Neighbourhood of the sum: 0, by distance (`2 sigma_s`); `k`, `k` edge-rings.
    int rings = 0;
    /// Poisson solves this filter wants when the settings leave it the choice.
    int iterations = 5;
  };

  /// A guided filter with the default parameters.
  Guided_normal_filter() : Guided_normal_filter(Parameters()) {}
  /// A filter with the parameters `p` (checked: `Invalid_input` naming the first one out of range).
  explicit Guided_normal_filter(const Parameters& p) : p_(p)
  {
    internal::check_joint_parameters("guided", p_.sigma_s, p_.sigma_r, p_.passes, p_.rings, p_.iterations);
  }

  /// The parameters.
  const Parameters& parameters() const { return p_; }

  /// "guided (sigma_s 1, sigma_r 0.15 pi, 1 pass)".
  std::string description() const override
  {
    return internal::joint_filter_description("guided", p_.sigma_s, p_.sigma_r, p_.passes);
  }

  int preferred_iterations() const override { return p_.iterations; }

  /// Filters `normals` in place (see `Normal_filter::filter()`). Uses the
  /// workspace's vectors 0 to 3 and scalars 0 and 1.
  void filter(const Normal_filter_domain& domain, const Face_geometry& geometry, std::vector<Eigen::Vector3d>& normals,
              Normal_filter_workspace& workspace) const override
  {
    // The range weight cut at two sigmas (see Parameters::sigma_r).
    const Joint_bilateral_weights w = internal::joint_weights(p_, p_.sigma_r, 2.0 * p_.sigma_r);
    std::vector<Eigen::Vector3d>& guide = workspace.vectors(0);
    std::vector<Eigen::Vector3d>& next = workspace.vectors(1);
    for(int pass = 0; pass < p_.passes; ++pass)
    {
      guidance_normals(domain, geometry, normals, guide, workspace);
      joint_bilateral_pass(domain, geometry, normals, guide, w, next, workspace);
      normals.swap(next);
    }
  }

  /// The guidance normal of every face from the normals `normals`, into
  /// `guide` (uses the workspace's vectors 2 and 3 and scalars 0 and 1).
  static void guidance_normals(const Normal_filter_domain& domain, const Face_geometry& geometry,
                               const std::vector<Eigen::Vector3d>& normals, std::vector<Eigen::Vector3d>& guide,
                               Normal_filter_workspace& workspace)
  {
    const std::size_t nf = normals.size();
    const Face_lists& patches = *domain.vertex_neighbours;
    const Face_lists& adjacency = *domain.edge_neighbours;
    const std::vector<Face_site>& site = geometry.site;
    std::vector<double>& score = workspace.scalars(0);
    std::vector<double>& small_score = workspace.scalars(1);
    std::vector<Eigen::Vector3d>& mean = workspace.vectors(2);
    std::vector<Eigen::Vector3d>& small_mean = workspace.vectors(3);
    for(std::vector<double>* v : {&score, &small_score}) internal::resize_large(*v, nf);
    for(std::vector<Eigen::Vector3d>* v : {&mean, &small_mean, &guide}) internal::resize_large(*v, nf);
    // A patch's mean normal and its spread: the largest squared distance
    // of a member's normal from the patch's area-weighted mean normal
    // (linear in the patch size, so a vertex of high valence costs no more
    // than its faces). We tried Zhang et al.'s measure (the largest normal
    // difference times a relative variation term): on the denoising pairs
    // it chose patches across edges more often (doc/denoising.md).
    auto measure = [&](std::size_t k, const Face_lists::Range& P, double& worst, Eigen::Vector3d& m) {
      m = site[k].area * normals[k];
      for(int q : P)
        if(std::size_t(q) != k) m += site[std::size_t(q)].area * normals[std::size_t(q)];
      const double l = m.norm();
      m = l > 0.0 ? Eigen::Vector3d(m / l) : normals[k];
      worst = (normals[k] - m).squaredNorm();
      for(int q : P) worst = std::max(worst, (normals[std::size_t(q)] - m).squaredNorm());
    };
    internal::for_each_index(nf, [&](std::size_t k) {
      measure(k, patches[k], score[k], mean[k]);
      measure(k, adjacency[k], small_score[k], small_mean[k]);
    });
    internal::for_each_index(nf, [&](std::size_t i) {
      std::size_t best = i;
      for(int k : patches[i])
        if(score[std::size_t(k)] < score[best]) best = std::size_t(k);
      guide[i] = mean[best];
      // A smaller patch has a smaller spread by its size alone; it is taken
      // only if it is much more consistent (a quarter of the squared spread).
      std::size_t small = i;
      for(int k : adjacency[i])
        if(small_score[std::size_t(k)] < small_score[small]) small = std::size_t(k);
      if(small_score[small] < 0.25 * score[best]) guide[i] = small_mean[small];
    });
  }

private:
  Parameters p_;
};

} // namespace Poisson_mesh_editing

#endif // PME_NORMAL_FILTERS_GUIDED_NORMAL_FILTER_H
