// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_NORMAL_FILTERS_H
#define PME_NORMAL_FILTERS_H

/// \file normal_filters.h
/// The normal filters by name: the list the tools (and the CGAL Lab plugin)
/// offer. Adding a filter is its header and one line in `normal_filter_list()`.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/normal_filters/Automatic_normal_filter.h>
#include <Poisson_mesh_editing/normal_filters/Bilateral_normal_filter.h>
#include <Poisson_mesh_editing/normal_filters/Guided_normal_filter.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDenoising
/// A filter's parameters as a user gives them by name; a field left at its
/// "not given" value keeps the filter's default.
struct Normal_filter_options
{
  double sigma_s = std::numeric_limits<double>::quiet_NaN(); ///< spatial sigma, mean edge lengths (NaN: not given)
  double sigma_r = std::numeric_limits<double>::quiet_NaN(); ///< range sigma, radians (NaN: not given)
  int passes = 0;                                            ///< passes per solve (0: not given)
  int rings = -1;                                            ///< edge-rings, 0 by distance (-1: not given)
  /// Whether any field is given.
  bool any() const { return !std::isnan(sigma_s) || !std::isnan(sigma_r) || passes != 0 || rings != -1; }
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// One entry of the list: a name, a line of help and how to make the filter.
struct Normal_filter_entry
{
  std::string name; ///< as `--filter NAME`
  std::string help; ///< one line
  std::function<std::shared_ptr<const Normal_filter>(const Normal_filter_options&)> make; ///< checked parameters
};

namespace internal {

template <class P>
void apply_joint_options(P& p, const Normal_filter_options& o)
{
  if(!std::isnan(o.sigma_s)) p.sigma_s = o.sigma_s;
  if(o.passes != 0) p.passes = o.passes;
  if(o.rings != -1) p.rings = o.rings;
}

// A filter with a range sigma, from the options.
template <class Filter>
std::shared_ptr<const Normal_filter> make_ranged_filter(const Normal_filter_options& o)
{
  typename Filter::Parameters p;
  apply_joint_options(p, o);
  if(!std::isnan(o.sigma_r)) p.sigma_r = o.sigma_r;
  return std::make_shared<Filter>(p);
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingDenoising
/// The filters, the default first.
template <class = void>
inline const std::vector<Normal_filter_entry>& normal_filter_list()
{
  static const std::vector<Normal_filter_entry> list = {
    {"auto", "guided, its range sigma and solves chosen from the input (piecewise flat or curved)",
     [](const Normal_filter_options& o) -> std::shared_ptr<const Normal_filter> {
       if(o.any())
         throw Invalid_input("normal filter: the automatic filter chooses its own parameters; name a filter to set them");
       return std::make_shared<Automatic_normal_filter>();
     }},
    {"guided", "guided normal filtering (after Zhang et al. 2015): range weight on patch guidance normals",
     internal::make_ranged_filter<Guided_normal_filter>},
    {"bilateral", "the paper's bilateral filter (Yu et al. 2004; Zheng et al. 2011): range weight on own normals",
     internal::make_ranged_filter<Bilateral_normal_filter>},
    {"gaussian", "smoothing: a Gaussian on distance only (sharp features round off)",
     [](const Normal_filter_options& o) -> std::shared_ptr<const Normal_filter> {
       if(!std::isnan(o.sigma_r)) throw Invalid_input("normal filter: the gaussian filter has no range sigma");
       Gaussian_normal_filter::Parameters p;
       internal::apply_joint_options(p, o);
       return std::make_shared<Gaussian_normal_filter>(p);
     }},
  };
  return list;
}

/// \ingroup PkgPoissonMeshEditingDenoising
/// The filter named `name` with the options `o`.
/// \throws Invalid_input for an unknown name (the message lists the names) or a parameter out of range
template <class = void>
inline std::shared_ptr<const Normal_filter> make_normal_filter(const std::string& name,
                                                               const Normal_filter_options& o = Normal_filter_options())
{
  std::string names;
  for(const Normal_filter_entry& e : normal_filter_list())
  {
    if(e.name == name) return e.make(o);
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw Invalid_input("normal filter: unknown filter '" + name + "' (the filters: " + names + ")");
}

} // namespace Poisson_mesh_editing

#endif // PME_NORMAL_FILTERS_H
