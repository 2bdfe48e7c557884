// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_NORMAL_FILTERS_AUTOMATIC_NORMAL_FILTER_H
#define PME_NORMAL_FILTERS_AUTOMATIC_NORMAL_FILTER_H

/// \file Automatic_normal_filter.h
/// The default normal filter: guided filtering with parameters chosen from the input.

#include <Poisson_mesh_editing/Normal_filter.h>
#include <Poisson_mesh_editing/normal_filters/Guided_normal_filter.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDenoising
/// The default filter: `Guided_normal_filter`, with its range sigma and
/// the number of Poisson solves chosen from the input alone.
///
/// How: five passes of the guided filter at `sigma_r = 0.15 pi` on the
/// input's normals (no solve), then the share of edges whose two faces'
/// filtered normals are within `flat_angle` (1 degree). A piecewise-flat
/// shape (CAD) has most of its edges flat by then, a curved one (a scan)
/// few: on the denoising pairs 0.57 to 0.78 for the four CAD pairs, 0.24 and
/// 0.26 for the bunny and the sharp sphere. At a share of at least
/// `flat_share` (0.4) the shape is taken as piecewise flat and filtered at
/// `sigma_r = 0.08 pi` for 12 solves (a narrower range weight keeps the
/// edges while more solves flatten the faces); otherwise at `0.18 pi` for 3
/// (more would flatten the curvature). The report's `filter` says which,
/// with the share.
///
/// The share measures flatness at the filter's scale (a degree between
/// neighbouring faces): a smooth shape meshed finely enough is flat at that
/// scale and is filtered as piecewise flat, which suits it (doc/denoising.md).
class Automatic_normal_filter : public Normal_filter
{
public:
  /// The test's parameters.
  struct Parameters
  {
    double flat_angle = 3.14159265358979323846 / 180.0; ///< an edge is flat within this angle, radians
    double flat_share = 0.4;                            ///< the share of flat edges of a piecewise-flat shape
    int test_passes = 5;                                ///< guided passes before the test
  };

  /// The test at its default parameters.
  Automatic_normal_filter() : Automatic_normal_filter(Parameters()) {}
  /// The test at the parameters `p` (checked).
  explicit Automatic_normal_filter(const Parameters& p) : p_(p)
  {
    if(!(p_.flat_angle > 0.0 && p_.flat_angle < 3.14159265358979323846))
      throw Invalid_input("automatic normal filter: flat_angle must be in (0, pi), got " + internal::number_text(p_.flat_angle));
    if(!(p_.flat_share >= 0.0 && p_.flat_share <= 1.0))
      throw Invalid_input("automatic normal filter: flat_share must be in [0, 1], got " + internal::number_text(p_.flat_share));
    if(p_.test_passes < 1)
      throw Invalid_input("automatic normal filter: test_passes must be at least 1, got " + std::to_string(p_.test_passes));
  }

  std::string description() const override { return "automatic"; }

  /// Filters with the filter `choose()` returns for `geometry`.
  void filter(const Normal_filter_domain& domain, const Face_geometry& geometry, std::vector<Eigen::Vector3d>& normals,
              Normal_filter_workspace& workspace) const override
  {
    choose(domain, geometry, workspace)->filter(domain, geometry, normals, workspace);
  }

  /// The share of flat edges after the test's passes (see the class), in
  /// the buffers of `workspace` (its vectors 4 and the guided filter's).
  double flat_edge_share(const Normal_filter_domain& domain, const Face_geometry& input,
                         Normal_filter_workspace& workspace) const
  {
    Guided_normal_filter::Parameters t;
    t.passes = p_.test_passes;
    std::vector<Eigen::Vector3d>& m = workspace.vectors(4);
    internal::reserve_large(m, input.normal.size());
    m.assign(input.normal.begin(), input.normal.end());
    Guided_normal_filter(t).filter(domain, input, m, workspace);
    const Face_lists& adjacency = *domain.edge_neighbours;
    const double flat = std::cos(p_.flat_angle);
    std::size_t edges = 0, flat_edges = 0;
    for(std::size_t f = 0; f < adjacency.size(); ++f)
    {
      if(!(*domain.in_region)[f] || m[f].squaredNorm() == 0.0) continue;
      for(int g : adjacency[f])
        if(std::size_t(g) > f && m[std::size_t(g)].squaredNorm() != 0.0)
        {
          ++edges;
          flat_edges += m[f].dot(m[std::size_t(g)]) >= flat ? 1 : 0;
        }
    }
    std::vector<Eigen::Vector3d>().swap(m); // not needed by the run
    return edges == 0 ? 0.0 : double(flat_edges) / double(edges);
  }

  /// The guided filter for this input (see the class).
  std::shared_ptr<const Normal_filter> choose(const Normal_filter_domain& domain, const Face_geometry& input,
                                              Normal_filter_workspace& workspace) const override
  {
    const double share = flat_edge_share(domain, input, workspace);
    const bool piecewise_flat = share >= p_.flat_share;
    Guided_normal_filter::Parameters g;
    g.sigma_r = (piecewise_flat ? 0.08 : 0.18) * 3.14159265358979323846;
    g.iterations = piecewise_flat ? 12 : 3;
    char why[96];
    std::snprintf(why, sizeof why, ", %d iterations: %s (%.0f%% of edges flat)", g.iterations,
                  piecewise_flat ? "piecewise flat" : "curved", 100.0 * share);
    return std::make_shared<Chosen>(g, "automatic: " + Guided_normal_filter(g).description() + why);
  }

private:
  // The guided filter chosen, described with the reason.
  class Chosen : public Guided_normal_filter
  {
  public:
    Chosen(const Parameters& p, std::string text) : Guided_normal_filter(p), text_(std::move(text)) {}
    std::string description() const override { return text_; }

  private:
    std::string text_;
  };

  Parameters p_;
};

} // namespace Poisson_mesh_editing

#endif // PME_NORMAL_FILTERS_AUTOMATIC_NORMAL_FILTER_H
