// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_NORMAL_FILTER_H
#define PME_NORMAL_FILTER_H

/// \file Normal_filter.h
/// The normal filter as a strategy: what the Poisson update of denoising
/// (`Normal_driven_filter`) asks of a filter of face normals, the mesh and
/// the geometry it hands it, and the tools every filter shares (the
/// neighbourhood of a face, the joint bilateral sum).

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/base/memory.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#ifdef PME_HAS_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDenoising
/// Lists of face indices, one per face, in one array (`lists[f]` is a range
/// of `int`).
using Face_lists = internal::Flat_lists;

/// \ingroup PkgPoissonMeshEditingDenoising
/// The mesh a normal filter works on, fixed for the life of a
/// `Normal_driven_filter`: its triangles and what a filter reads of their
/// connectivity.
struct Normal_filter_domain
{
  /// The triangles, by face index.
  const std::vector<Triangle>* faces = nullptr;
  /// Per face, the faces sharing an edge with it.
  const Face_lists* edge_neighbours = nullptr;
  /// Per face, the faces sharing a vertex with it, itself included, in
  /// increasing order (the "vertex-ring patch" of guided filtering).
  const Face_lists* vertex_neighbours = nullptr;
  /// Per face, whether it is filtered (outside the region a face keeps its
  /// normal, but it is a neighbour like any other).
  const std::vector<char>* in_region = nullptr;
  /// The mean edge length of the input: the unit of every filter's
  /// spatial parameters.
  double mean_edge_length = 0.0;
  /// The number of faces.
  std::size_t number_of_faces() const { return faces->size(); }
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// A face's centroid and area, packed (what a neighbour's distance test and
/// spatial weight read).
struct Face_site
{
  double x;    ///< centroid
  double y;    ///< centroid
  double z;    ///< centroid
  double area; ///< area
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// The geometry of one iteration: per face, its site and its unit normal
/// (zero for a degenerate face).
struct Face_geometry
{
  std::vector<Face_site> site;          ///< centroid and area, by face index
  std::vector<Eigen::Vector3d> normal;  ///< unit normal, by face index

  /// Fills both from the positions `X` (one row per vertex index).
  void compute(const Point_matrix& X, const std::vector<Triangle>& F)
  {
    const std::size_t nf = F.size();
    internal::resize_large(site, nf);
    internal::resize_large(normal, nf);
    internal::for_each_index(nf, [&](std::size_t f) {
      const Triangle& t = F[f];
      const Eigen::Vector3d a = X.row(t[0]).transpose(), b = X.row(t[1]).transpose(), c = X.row(t[2]).transpose();
      const Eigen::Vector3d m = (a + b + c) / 3.0;
      const Eigen::Vector3d n = (b - a).cross(c - a);
      const double l = n.norm();
      site[f] = {m.x(), m.y(), m.z(), 0.5 * l};
      normal[f] = l > 0.0 && std::isfinite(l) ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero();
    });
  }
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// Buffers a filter may keep between its calls within one run (their pages
/// stay in place on a large mesh): a few per-face vectors and scalars, and
/// the neighbourhood search's per-thread scratch. A run owns one; a filter
/// object itself stays constant, so one filter can serve several runs at once.
class Normal_filter_workspace
{
public:
  /// Per-face vectors number `k` (0 to 7), sized by the filter that uses it
  /// (`Guided_normal_filter` uses 0 to 3, the bilateral filters 1,
  /// `Automatic_normal_filter`'s test 4 and the guided filter's).
  std::vector<Eigen::Vector3d>& vectors(std::size_t k) { return vectors_[k]; }
  /// Per-face scalars number `k` (0 to 3; 3 is `joint_bilateral_pass()`'s).
  std::vector<double>& scalars(std::size_t k) { return scalars_[k]; }

  /// \cond INTERNAL
  struct Scratch
  {
    std::vector<std::uint32_t> stamp;
    std::vector<int> member;
    std::vector<double> scaled;
    std::uint32_t tag = 0;
    std::uint32_t next_tag()
    {
      if(++tag == 0)
      {
        std::fill(stamp.begin(), stamp.end(), 0u);
        tag = 1;
      }
      return tag;
    }
    void push(std::size_t& count, int face, double d2)
    {
      if(count == member.size())
      {
        member.resize(2 * count + 64);
        scaled.resize(2 * count + 64);
      }
      member[count] = face;
      scaled[count] = d2;
      ++count;
    }
  };

  // body(i, scratch) for every face, in parallel on large meshes, with one
  // scratch space per thread.
  template <class Body>
  void for_each_face_with_scratch(std::size_t nf, const Body& body)
  {
    auto make = [nf] {
      Scratch s;
      internal::assign_large(s.stamp, nf, 0u);
      s.member.resize(256);
      s.scaled.resize(256);
      return s;
    };
#ifdef PME_HAS_TBB
    if(nf >= internal::parallel_threshold)
    {
      if(!scratch_) scratch_ = std::make_unique<tbb::enumerable_thread_specific<Scratch>>(make);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
        Scratch& s = scratch_->local();
        for(std::size_t i = r.begin(); i != r.end(); ++i) body(i, s);
      });
      return;
    }
#endif
    if(serial_.stamp.size() != nf) serial_ = make();
    for(std::size_t i = 0; i < nf; ++i) body(i, serial_);
  }
  /// \endcond

private:
  std::vector<Eigen::Vector3d> vectors_[8];
  std::vector<double> scalars_[4];
#ifdef PME_HAS_TBB
  std::unique_ptr<tbb::enumerable_thread_specific<Scratch>> scratch_;
#endif
  Scratch serial_;
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// The concept of a normal filter, as an interface: the Poisson update of
/// `Normal_driven_filter` (the paper's part: per face the minimal rotation
/// onto its filtered normal, one screened solve per iteration) calls
/// `filter()` once per iteration on the current shape. A model is one
/// header (see `normal_filters.h` for the list the tools offer); its
/// parameters are its constructor's, in units of the domain's mean edge
/// length and radians. A model is constant while it filters: what it keeps
/// between calls goes in the workspace.
class Normal_filter
{
public:
  virtual ~Normal_filter() = default;

  /// The filter's name and parameters, one line (the report's `filter`).
  virtual std::string description() const = 0;

  /// Filters `normals` (on entry the unit normals of `geometry`, zero for a
  /// degenerate face) in place: each face of the region gets a unit vector,
  /// a face outside the region or degenerate keeps its entry.
  virtual void filter(const Normal_filter_domain& domain, const Face_geometry& geometry,
                      std::vector<Eigen::Vector3d>& normals, Normal_filter_workspace& workspace) const = 0;

  /// Whether a clean mesh with sharp features (every edge flat or at
  /// least `Normal_filter_settings::clean_feature_angle`) is left as it
  /// is, so that the update may return such an input unchanged. `false`
  /// for a filter that rounds features off (Gaussian smoothing).
  virtual bool keeps_sharp_features() const { return true; }

  /// The filter to use on this input: `nullptr` (the default) for this
  /// one. A filter that decides from the input (`Automatic_normal_filter`)
  /// returns the model it chose; the update then uses that one, and
  /// reports its description. `workspace` is the run's (what the choice
  /// allocates there is reused by the first iteration).
  virtual std::shared_ptr<const Normal_filter> choose(const Normal_filter_domain& domain, const Face_geometry& input,
                                                      Normal_filter_workspace& workspace) const
  {
    (void)domain;
    (void)input;
    (void)workspace;
    return nullptr;
  }

  /// The number of Poisson solves this filter wants when the settings
  /// leave it to the filter (`Normal_filter_settings::iterations` 0).
  virtual int preferred_iterations() const { return 5; }
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// The weights of a joint bilateral sum (the step every filter of this
/// library ends with): face `i` becomes the normalized sum over its
/// neighbourhood `N(i)` of `area_j W_s(|c_i - c_j|) W_r(angle(r_i, r_j)) n_j`,
/// with `W_s` and `W_r` Gaussians and `r` the range reference (the faces'
/// own normals for a bilateral filter, guidance normals for a guided one,
/// none for Gaussian smoothing).
struct Joint_bilateral_weights
{
  /// Spatial sigma, in mean edge lengths.
  double sigma_s = 1.0;
  /// Range sigma, radians; 0: no range weight.
  double sigma_r = 0.0;
  /// Range weights beyond this angle (radians) are zero; at least pi: none cut.
  double range_cutoff = 4.0;
  /// 0: `N(i)` is the faces whose centroid lies within `2 sigma_s` of face
  /// i's, reached over shared edges (so a sheet near in space but far along
  /// the surface does not count); `k > 0`: the faces within `k` edge-rings.
  int rings = 0;
};

namespace internal {

// A function on [lo, hi] sampled at 8,193 points, linearly interpolated.
class Weight_table
{
public:
  template <class Function>
  Weight_table(double lo, double hi, const Function& f) : lo_(lo), scale_(double(size) / (hi - lo)), value_(size + 2)
  {
    for(std::size_t k = 0; k <= size; ++k) value_[k] = f(lo + double(k) / scale_);
    value_[size + 1] = value_[size];
  }
  // x in [lo, hi] (not checked: the callers' arguments are in range by construction)
  double operator()(double x) const
  {
    const double u = (x - lo_) * scale_;
    const int k = int(u);
    const double r = u - double(k);
    const double* v = value_.data() + k;
    return v[0] + r * (v[1] - v[0]);
  }

private:
  static constexpr std::size_t size = 8192;
  double lo_, scale_;
  std::vector<double> value_;
};

} // namespace internal

/// \ingroup PkgPoissonMeshEditingDenoising
/// One joint bilateral pass (see `Joint_bilateral_weights`): `out[i]` for
/// every face from `normals` (summed) and `reference` (compared by the
/// range weight; may be `normals` itself; ignored when `w.sigma_r` is 0).
/// A face outside the region or with a zero normal keeps its entry. Uses
/// `workspace.scalars(3)` and the scratch.
template <class = void>
inline void joint_bilateral_pass(const Normal_filter_domain& domain, const Face_geometry& geometry,
                                 const std::vector<Eigen::Vector3d>& normals,
                                 const std::vector<Eigen::Vector3d>& reference, const Joint_bilateral_weights& w,
                                 std::vector<Eigen::Vector3d>& out, Normal_filter_workspace& workspace)
{
  const std::size_t nf = domain.number_of_faces();
  const double sf = w.sigma_s * domain.mean_edge_length;
  const double radius2 = 4.0 * sf * sf; // the neighbourhood: centroids within 2 sigma_s
  const double inv2f = 1.0 / (2.0 * sf * sf);
  const bool ranged = w.sigma_r > 0.0;
  const double inv2g = ranged ? 1.0 / (2.0 * w.sigma_r * w.sigma_r) : 0.0;
  const double min_cosine = w.range_cutoff >= 3.14159265358979323846 ? -2.0 : std::cos(w.range_cutoff);
  // The weights by table: exp(-x) for the spatial term (x <= 2 inside the
  // radius) and exp(-acos(c)^2 / 2 sigma_r^2) for the range term, both
  // smooth where they matter (acos(c)^2 is analytic at c = 1), linearly
  // interpolated between 8,192 samples: error below 1e-7 on a filtered
  // normal, in place of an acos and an exp per pair. (A dot product of unit
  // vectors may pass 1 or -1 by rounding: it is clamped.)
  static const internal::Weight_table spatial(0.0, 2.0, [](double x) { return std::exp(-x); });
  const internal::Weight_table range(-1.0, 1.0, [inv2g](double c) {
    const double a = std::acos(std::max(-1.0, std::min(1.0, c)));
    return std::exp(-a * a * inv2g);
  });
  // The summed normal and its range reference packed in one record of six
  // doubles: one cache line per neighbour.
  std::vector<double>& packed = workspace.scalars(3);
  internal::resize_large(packed, 6 * nf);
  double* N = packed.data();
  internal::for_each_index(nf, [&](std::size_t f) {
    const Eigen::Vector3d& r = ranged ? reference[f] : normals[f];
    double* p = N + 6 * f;
    p[0] = normals[f].x(), p[1] = normals[f].y(), p[2] = normals[f].z();
    p[3] = r.x(), p[4] = r.y(), p[5] = r.z();
  });
  internal::resize_large(out, nf);
  const std::uint32_t* adj_start = domain.edge_neighbours->start.data();
  const int* adj_items = domain.edge_neighbours->items.data();
  const char* in_region = domain.in_region->data();
  const Face_site* S = geometry.site.data();
  const int rings = w.rings;
  workspace.for_each_face_with_scratch(nf, [&](std::size_t i, Normal_filter_workspace::Scratch& scratch) {
    out[i] = normals[i];
    if(normals[i].squaredNorm() == 0.0 || !in_region[i]) return;
    const std::uint32_t tag = scratch.next_tag();
    std::uint32_t* stamp = scratch.stamp.data();
    const double cx = S[i].x, cy = S[i].y, cz = S[i].z;
    std::size_t count = 0;
    scratch.push(count, int(i), 0.0);
    stamp[i] = tag;
    std::size_t ring_begin = 0;
    for(int ring = 1; ring_begin < count; ++ring)
    {
      const std::size_t ring_end = count;
      if(rings != 0 && ring > rings) break; // the last ring is in; it does not grow
      for(std::size_t q = ring_begin; q < ring_end; ++q)
      {
        const std::size_t j = std::size_t(scratch.member[q]);
        for(std::uint32_t k = adj_start[j]; k < adj_start[j + 1]; ++k)
        {
          const std::size_t g = std::size_t(adj_items[k]);
          if(stamp[g] == tag) continue;
          stamp[g] = tag;
          const double dx = S[g].x - cx, dy = S[g].y - cy, dz = S[g].z - cz;
          const double r2 = dx * dx + dy * dy + dz * dz;
          if(rings == 0 && r2 > radius2) continue;
          scratch.push(count, int(g), r2 * inv2f);
        }
      }
      ring_begin = ring_end;
    }
    const int* member = scratch.member.data();
    const double* scaled = scratch.scaled.data();
    const double rx = N[6 * i + 3], ry = N[6 * i + 4], rz = N[6 * i + 5];
    double ax = 0.0, ay = 0.0, az = 0.0;
    for(std::size_t q = 0; q < count; ++q)
    {
      const std::size_t j = std::size_t(member[q]);
      const double d2 = scaled[q];
      double wt = S[j].area * (d2 <= 2.0 ? spatial(d2) : std::exp(-d2));
      const double* m = N + 6 * j;
      if(ranged)
      {
        const double c = rx * m[3] + ry * m[4] + rz * m[5];
        wt = c < min_cosine ? 0.0 : wt * range(std::max(-1.0, std::min(1.0, c)));
      }
      ax += wt * m[0];
      ay += wt * m[1];
      az += wt * m[2];
    }
    const Eigen::Vector3d acc(ax, ay, az);
    const double l = acc.norm();
    if(l > 0.0) out[i] = acc / l;
  });
}

/// \ingroup PkgPoissonMeshEditingDenoising
/// `passes` joint bilateral passes whose range reference is each pass's
/// own input (a bilateral filter; none with `w.sigma_r` 0: Gaussian
/// smoothing), in place on `normals`. Uses `workspace.vectors(1)` beside
/// `joint_bilateral_pass()`'s buffers.
template <class = void>
inline void self_guided_passes(const Normal_filter_domain& domain, const Face_geometry& geometry,
                               std::vector<Eigen::Vector3d>& normals, const Joint_bilateral_weights& w, int passes,
                               Normal_filter_workspace& workspace)
{
  std::vector<Eigen::Vector3d>& next = workspace.vectors(1);
  for(int pass = 0; pass < passes; ++pass)
  {
    joint_bilateral_pass(domain, geometry, normals, normals, w, next, workspace);
    normals.swap(next);
  }
}

namespace internal {

// Throws Invalid_input naming the first of a joint bilateral filter's
// parameters out of range (`what`: the filter's name).
template <class = void>
inline void check_joint_parameters(const std::string& what, double sigma_s, double sigma_r, int passes, int rings,
                                   int iterations)
{
  auto bad = [&](const std::string& m) { throw Invalid_input(what + " normal filter: " + m); };
  if(!(sigma_s > 0.0 && std::isfinite(sigma_s)))
    bad("sigma_s (sigma_f) must be positive and finite, got " + number_text(sigma_s));
  if(!(sigma_r > 0.0 && std::isfinite(sigma_r)))
    bad("sigma_r (sigma_g) must be positive and finite, got " + number_text(sigma_r));
  if(passes < 1) bad("passes must be at least 1, got " + std::to_string(passes));
  if(rings < 0) bad("rings must be 0 (neighbourhood by distance) or positive, got " + std::to_string(rings));
  if(iterations < 1) bad("iterations must be at least 1, got " + std::to_string(iterations));
}

// The weights of a filter whose parameters have sigma_s, sigma_r and rings.
template <class Parameters>
Joint_bilateral_weights joint_weights(const Parameters& p, double sigma_r, double range_cutoff)
{
  Joint_bilateral_weights w;
  w.sigma_s = p.sigma_s;
  w.sigma_r = sigma_r;
  w.range_cutoff = range_cutoff;
  w.rings = p.rings;
  return w;
}

// "NAME (sigma_s S[, sigma_r R pi], P pass[es])", a joint filter's description.
template <class = void>
inline std::string joint_filter_description(const std::string& name, double sigma_s, double sigma_r, int passes)
{
  std::ostringstream s;
  s << name << " (sigma_s " << sigma_s;
  if(sigma_r > 0.0) s << ", sigma_r " << sigma_r / 3.14159265358979323846 << " pi";
  s << ", " << passes << (passes == 1 ? " pass" : " passes") << ")";
  return s.str();
}

} // namespace internal

} // namespace Poisson_mesh_editing

#endif // PME_NORMAL_FILTER_H
