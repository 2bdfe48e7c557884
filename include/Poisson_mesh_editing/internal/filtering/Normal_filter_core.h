// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_FILTERING_NORMAL_FILTER_CORE_H
#define PME_INTERNAL_FILTERING_NORMAL_FILTER_CORE_H

// The normal filter on index arrays (Yu et al. 2004, 4.3): it knows no mesh
// type. `Normal_driven_filter` reads a mesh into it; merging runs it on the
// stitched arrays to smooth the seam. How it chooses its per-face maps:
// filter the face normals (bilateral, or Gaussian on distance only), then
// each face's map is the minimal rotation taking its normal onto the
// filtered one; one Poisson solve per iteration puts the faces together.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/filter_settings.h>
#include <Poisson_mesh_editing/internal/memory.h>
#include <Poisson_mesh_editing/internal/parallel.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#ifdef PME_HAS_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <future>
#include <initializer_list>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {
namespace internal {

// The filter of one triangle domain, with its factorization. `in_region[f]`
// tells whether face f is filtered; `fixed[v]` whether vertex v may not move
// (a vertex on no region face never moves).
template <class SolverTraits>
class Normal_filter_core
{
public:
  using Progress_callback = std::function<void(std::size_t, std::size_t)>;

  Normal_filter_core(Point_matrix X0, std::vector<Triangle> faces, std::vector<char> in_region,
                     std::vector<bool> fixed, const Normal_filter_settings& settings, const SolverTraits& traits)
    : X0_(std::move(X0)), F_(std::move(faces)), in_region_(std::move(in_region))
  {
    check_filter_settings(settings);
    settings_ = settings;
    const std::vector<Triangle>& F = F_;
    if(F.empty()) throw Invalid_input("mesh: no face to filter");
    if(in_region_.size() != F.size() || fixed.size() != std::size_t(X0_.rows()))
      throw Invalid_input("normal filter: the region or the fixed vertices do not match the mesh");

    mean_edge_ = mean_edge_length(X0_, F);
    if(!(mean_edge_ > 0.0)) throw Invalid_input("mesh: no edge of positive length");

    ops_ = std::make_unique<Discrete_operators>(X0_, F);

    std::vector<char> on_region(n(), 0);
    for(std::size_t f = 0; f < F.size(); ++f)
      if(in_region_[f])
        for(int c = 0; c < 3; ++c) on_region[std::size_t(F[f][c])] = 1;
    for(std::size_t i = 0; i < n(); ++i)
      if(!on_region[i]) fixed[i] = true;

    std::vector<double> screening;
    if(settings_.anchoring == Anchoring::Screened)
    {
      screening.assign(n(), 0.0);
      const double mu = settings_.screening_weight / (mean_edge_ * mean_edge_);
      for(std::size_t f = 0; f < F.size(); ++f)
        for(int c = 0; c < 3; ++c) screening[std::size_t(F[f][c])] += mu * ops_->area(f) / 3.0;
    }

    // What the filter needs and the factorization does not: the face
    // adjacency, the patches, whether the input is clean and, if not, the
    // first iteration's right-hand side (it depends only on the input and
    // the settings; the first run() takes it). On a large mesh this runs on
    // another thread while the system is assembled and factored (ordering
    // and factoring make little use of the second core), if what it
    // allocates is a small share of the memory this process can reach: the
    // automatic solver's budget, read while it factors, then moves by at
    // most that share, and a mesh near the memory's limit keeps the peak it
    // had (the filter's buffers after the factorization's transients, not
    // beside them). The future is a local: if factoring throws, its
    // destructor waits for the thread before the members go.
    auto prepare_filter = [this] {
      adjacency_ = face_adjacency_lists(F_);
      build_patches();
      report_.clean_input = settings_.bilateral && settings_.clean_feature_angle > 0.0 && is_clean_piecewise_planar();
      if(clean()) return;
      // Its buffers are kept for the first run(), which would otherwise
      // allocate them again and fault their pages in anew.
      auto ws = std::make_unique<Prepared_buffers>();
      iteration_rhs(X0_, ws->filter, ws->guidance, first_rhs_);
      prepared_buffers_ = std::move(ws);
    };
    std::future<void> prepared;
    if(F.size() >= overlap_threshold &&
       overlap_bytes_per_face * double(F.size()) <=
         overlap_memory_share * (internal::resident_memory_bytes() + internal::available_memory_bytes()))
      prepared = std::async(std::launch::async, prepare_filter);
    else prepare_filter();
    solver_ = std::make_unique<Poisson_solver<SolverTraits>>(*ops_, fixed, screening, traits);
    if(prepared.valid()) prepared.get();

    report_.degenerate_faces = ops_->degenerate_faces().size();
    report_.components = ops_->number_of_components();
    report_.mean_edge_length = mean_edge_;
    report_.solver = solver_->solver_description();
    report_.moved_vertices = std::size_t(std::count(fixed.begin(), fixed.end(), false));
  }

  Normal_filter_core(const Normal_filter_core&) = delete;
  Normal_filter_core& operator=(const Normal_filter_core&) = delete;

  // settings().iterations iterations from the input positions (none for a
  // clean input, which is a fixed point).
  Point_matrix run(const Progress_callback& progress = Progress_callback()) const
  {
    Point_matrix X;
    internal::resize_large(X, X0_.rows(), 3);
    X = X0_;
    const std::size_t total = std::size_t(settings_.iterations);
    if(clean())
    {
      if(progress) progress(total, total);
      return X;
    }
    // The per-face buffers live through the iterations: allocated afresh,
    // their pages would be faulted in again on every pass.
    Prepared_buffers kept;
    Workspace& ws = kept.filter;
    Face_map_guidance::Workspace& guidance = kept.guidance;
    Eigen::MatrixXd rhs, x;
    internal::resize_large(x, X.rows(), 3);
    const bool prepared = take_prepared(rhs, kept);
    typename Poisson_solver<SolverTraits>::Solve_buffers buffers;
    for(std::size_t it = 0; it < total; ++it)
    {
      if(it != 0 || !prepared) iteration_rhs(X, ws, guidance, rhs);
      x = X;
      solver_->solve(rhs, x, buffers);
      X = x;
      if(progress) progress(it + 1, total);
    }
    return X;
  }

  std::vector<Eigen::Vector3d> filter_normals(const Point_matrix& X) const
  {
    Workspace ws;
    face_normals(X, F_, ws.input);
    std::vector<Eigen::Vector3d> filtered;
    filter_from(X, ws.input, ws, filtered);
    return filtered;
  }

  const Normal_filter_settings& settings() const { return settings_; }

  void set_settings(const Normal_filter_settings& s)
  {
    check_filter_settings(s);
    if(s.anchoring != settings_.anchoring ||
       (s.anchoring == Anchoring::Screened && s.screening_weight != settings_.screening_weight))
      throw Invalid_input("normal filter: the anchoring and the screening weight are factored into the matrix; "
                          "build a new filter to change them");
    {
      const std::lock_guard<std::mutex> lock(first_rhs_mutex_);
      first_rhs_.resize(0, 0); // computed with the old settings
    }
    settings_ = s;
    report_.clean_input = settings_.bilateral && settings_.clean_feature_angle > 0.0 && is_clean_piecewise_planar();
  }

  Filter_report report() const
  {
    Filter_report r = report_;
    r.iterations = clean() ? 0 : std::size_t(settings_.iterations);
    return r;
  }

  const std::vector<Triangle>& triangles() const { return F_; }
  // Whether a run returns the input unchanged (clean and piecewise planar,
  // under the settings in force).
  bool clean() const { return report_.clean_input; }
  const Point_matrix& input_points() const { return X0_; }

  // The faces that X folds: those whose normal is more than 90 degrees from
  // the normal one more pass of the filter gives them on X (the filter
  // itself would turn them over), and that were not so in the input: folds
  // a run made. A face the noise had turned over is not one, whether the
  // run turned it back or not, nor are the two sides of a sharp crease.
  std::size_t folded_faces(const Point_matrix& X) const
  {
    const std::vector<char> now = disagreeing_faces(X);
    if(std::find(now.begin(), now.end(), char(1)) == now.end()) return 0;
    const std::vector<char> before = disagreeing_faces(X0_);
    std::size_t folded = 0;
    for(std::size_t f = 0; f < now.size(); ++f) folded += now[f] && !before[f] ? 1 : 0;
    return folded;
  }

  // Per face, whether its normal in X is more than 90 degrees from its
  // filtered normal.
  std::vector<char> disagreeing_faces(const Point_matrix& X) const
  {
    const std::vector<Eigen::Vector3d> filtered = filter_normals(X), n = face_normals(X, F_);
    std::vector<char> out(F_.size(), 0);
    for(std::size_t f = 0; f < F_.size(); ++f) out[f] = n[f].dot(filtered[f]) < 0.0 ? 1 : 0;
    return out;
  }

private:
  // What a neighbour's distance test and weight read of a face.
  struct Face_site
  {
    double x, y, z, area; // centroid, area
  };
  struct Face_normals
  {
    double nx, ny, nz; // the normal, summed
    double rx, ry, rz; // the normal its range weight compares (the patch guidance, or itself)
  };

  // A thread's scratch space for the neighbourhood search: the members
  // gathered and their scaled squared distances.
  struct Face_scratch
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

  // The buffers of filter_from(), kept by a caller that filters again.
  struct Workspace
  {
    std::vector<Face_site> site;
    std::vector<Face_normals> normals;
    // an iteration's face normals and their filtered values (kept, as the
    // rest, so that a later iteration finds their pages in place)
    std::vector<Eigen::Vector3d> input, filtered;
    std::vector<Eigen::Vector3d> next, guide, mean, small_mean;
    std::vector<double> spread, small_spread;
#ifdef PME_HAS_TBB
    std::unique_ptr<tbb::enumerable_thread_specific<Face_scratch>> scratch; // per thread
#endif
    Face_scratch serial;
  };

  std::size_t n() const { return std::size_t(X0_.rows()); }

  // The right-hand side of an iteration from the shape X: the divergence
  // of the input's gradients turned, face by face, by the minimal rotation
  // from the face's normal in X to its filtered normal.
  void iteration_rhs(const Point_matrix& X, Workspace& ws, Face_map_guidance::Workspace& guidance,
                     Eigen::MatrixXd& rhs) const
  {
    face_normals(X, F_, ws.input);
    filter_from(X, ws.input, ws, ws.filtered);
    const std::vector<Eigen::Vector3d>& n0 = ws.input;
    const std::vector<Eigen::Vector3d>& target = ws.filtered;
    internal::resize_large(rhs, Eigen::Index(n()), 3);
    rhs.setZero();
    add_guidance_divergence(*ops_, X, [&](std::size_t f) -> Eigen::Matrix3d {
      if(!in_region_[f] || n0[f].squaredNorm() == 0.0 || target[f].squaredNorm() == 0.0)
        return Eigen::Matrix3d::Identity();
      return minimal_rotation(n0[f], target[f]);
    }, rhs, 0, guidance);
  }

  // What the constructor's preparation filled, for the first run().
  struct Prepared_buffers
  {
    Workspace filter;
    Face_map_guidance::Workspace guidance;
  };

  // Moves the buffers of the constructor's preparation into `buffers` (if
  // no run took them yet: they do not depend on the settings) and the first
  // iteration's right-hand side into rhs; false if there is no right-hand
  // side (a small mesh, a later run, or settings changed since).
  bool take_prepared(Eigen::MatrixXd& rhs, Prepared_buffers& buffers) const
  {
    const std::lock_guard<std::mutex> lock(first_rhs_mutex_);
    if(prepared_buffers_)
    {
      buffers = std::move(*prepared_buffers_);
      prepared_buffers_.reset();
    }
    if(first_rhs_.size() == 0) return false;
    rhs = std::move(first_rhs_);
    first_rhs_.resize(0, 0);
    return true;
  }

  // Faces from which the constructor prepares the filter beside the
  // factorization (below, a thread costs more than it saves).
  static constexpr std::size_t overlap_threshold = 1u << 16;
  // What the filter's preparation allocates per face, about (its buffers,
  // the patches and the adjacency: 350 bytes counted), and the largest
  // share of the reachable memory it may take beside the factorization.
  static constexpr double overlap_bytes_per_face = 400.0;
  static constexpr double overlap_memory_share = 0.05;

  // Every edge with a region face on a side is flat or a sharp feature (see
  // Normal_filter_settings::clean_feature_angle); no face is degenerate.
  bool is_clean_piecewise_planar() const
  {
    const std::vector<Eigen::Vector3d> nrm = face_normals(X0_, F_);
    const double sharp = std::cos(settings_.clean_feature_angle);
    for(std::size_t i = 0; i < F_.size(); ++i)
    {
      if(!in_region_[i]) continue;
      if(nrm[i].squaredNorm() == 0.0) return false;
      for(int j : adjacency_[i])
      {
        const Eigen::Vector3d& m = nrm[std::size_t(j)];
        if(m.squaredNorm() == 0.0) return false;
        const double flat = (nrm[i] - m).norm(); // the angle, to first order
        if(flat > 1e-9 && nrm[i].dot(m) > sharp) return false;
      }
    }
    return true;
  }

  // filter_normals(X) from the unit normals `input` of X, already
  // computed, into `normals` (which may be ws.filtered, but no other of
  // ws's buffers: the passes swap it with ws.next).
  void filter_from(const Point_matrix& X, const std::vector<Eigen::Vector3d>& input, Workspace& ws,
                   std::vector<Eigen::Vector3d>& normals) const
  {
    internal::reserve_large(normals, input.size());
    normals.assign(input.begin(), input.end());
    const std::vector<Triangle>& F = F_;
    const std::size_t nf = F.size();
    // Per face, what a neighbour's test and weight read, packed: the
    // centroid and area in one 32-byte record (the normal and its range
    // reference in another, below): one or two cache lines per neighbour.
    std::vector<Face_site>& site = ws.site;
    internal::resize_large(site, nf);
    for_each_face(nf, [&](std::size_t f) {
      const Triangle& t = F[f];
      const Eigen::Vector3d c = (X.row(t[0]) + X.row(t[1]) + X.row(t[2])).transpose() / 3.0;
      site[f] = {c.x(), c.y(), c.z(), 0.5 * (X.row(t[1]) - X.row(t[0])).cross(X.row(t[2]) - X.row(t[0])).norm()};
    });
    const double sf = settings_.sigma_f * mean_edge_;
    const double radius2 = 4.0 * sf * sf; // the neighbourhood: centroids within 2 sigma_f
    const double inv2f = 1.0 / (2.0 * sf * sf);
    const double inv2g = 1.0 / (2.0 * settings_.sigma_g * settings_.sigma_g);
    const bool patch = settings_.bilateral && settings_.guidance == Range_guidance::Patch_normals;
    // With patch guidance both Gaussians are cut off at two sigmas: a face
    // then ignores the faces across a feature sharper than 2 sigma_g (72
    // degrees by default), and a clean mesh with such features is a fixed
    // point of the filter. With the faces' own normals the range Gaussian
    // is the paper's, not cut: on strong noise nearly every neighbour is
    // beyond 2 sigma_g, and a cut would leave the noise in place.
    const double cutoff_angle = patch ? 2.0 * settings_.sigma_g : 4.0;
    const double min_cosine = cutoff_angle >= 3.14159265358979323846 ? -2.0 : std::cos(cutoff_angle);
    // The weights by table: exp(-x) for the spatial term (x <= 2 inside the
    // radius) and exp(-acos(c)^2 / 2 sigma_g^2) for the range term, both
    // smooth where they matter (acos(c)^2 is analytic at c = 1), linearly
    // interpolated between 8,192 samples: error below 1e-7 on a filtered normal, in
    // place of an acos and an exp per pair (about 40 pairs per face).
    const Weight_table spatial(0.0, 2.0, [](double x) { return std::exp(-x); });
    // (a dot product of unit vectors may pass 1 or -1 by rounding: it is
    // clamped, not given a margin, since the weight has a kink there and
    // an interval across it would be off by 1e-4 for the nearest normals)
    const Weight_table range(-1.0, 1.0, [inv2g](double c) {
      const double a = std::acos(std::max(-1.0, std::min(1.0, c)));
      return std::exp(-a * a * inv2g);
    });

    std::vector<Face_normals>& nr = ws.normals;
    std::vector<Eigen::Vector3d>& next = ws.next;
    internal::resize_large(nr, nf);
    internal::resize_large(next, nf);
    for(int pass = 0; pass < settings_.normal_iterations; ++pass)
    {
      if(patch) patch_guidance(normals, ws);
      const std::vector<Eigen::Vector3d>& ref = patch ? ws.guide : normals;
      for_each_face(nf, [&](std::size_t f) {
        nr[f] = {normals[f].x(), normals[f].y(), normals[f].z(), ref[f].x(), ref[f].y(), ref[f].z()};
      });
      // Each face gathers its neighbourhood (within `rings` edge-rings, or
      // the faces whose centroid lies within the radius, grown over shared
      // edges, so a facing sheet nearby in space but far along the surface
      // does not count), keeping each member's scaled squared distance;
      // then sums the members' weighted normals in the order gathered.
      // `stamp` marks the faces seen (per thread).
      const bool bilateral = settings_.bilateral;
      const int rings = settings_.rings;
      const std::uint32_t* adj_start = adjacency_.start.data();
      const int* adj_items = adjacency_.items.data();
      const char* in_region = in_region_.data();
      const Face_site* S = site.data();
      const Face_normals* N = nr.data();
      for_each_face_with_scratch(nf, ws, [&, S, N, adj_start, adj_items, in_region, bilateral, rings, radius2, inv2f,
                                      min_cosine](std::size_t i, Face_scratch& scratch) {
        next[i] = normals[i];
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
        const double rx = N[i].rx, ry = N[i].ry, rz = N[i].rz;
        double ax = 0.0, ay = 0.0, az = 0.0;
        for(std::size_t q = 0; q < count; ++q)
        {
          const std::size_t j = std::size_t(member[q]);
          const double d2 = scaled[q];
          double w = S[j].area * (d2 <= 2.0 ? spatial(d2) : std::exp(-d2));
          const Face_normals& m = N[j];
          if(bilateral)
          {
            const double c = rx * m.rx + ry * m.ry + rz * m.rz;
            w = c < min_cosine ? 0.0 : w * range(std::max(-1.0, std::min(1.0, c)));
          }
          ax += w * m.nx;
          ay += w * m.ny;
          az += w * m.nz;
        }
        const Eigen::Vector3d acc(ax, ay, az);
        const double l = acc.norm();
        if(l > 0.0) next[i] = acc / l;
      });
      normals.swap(next);
    }
  }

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

  // body(i, scratch) for every face, in parallel on large meshes, with one
  // scratch space per thread (kept in `ws`).
  template <class Body>
  void for_each_face_with_scratch(std::size_t nf, Workspace& ws, const Body& body) const
  {
    auto make = [nf] {
      Face_scratch s;
      internal::assign_large(s.stamp, nf, 0u);
      s.member.resize(256);
      s.scaled.resize(256);
      return s;
    };
#ifdef PME_HAS_TBB
    if(nf >= internal::parallel_threshold)
    {
      if(!ws.scratch) ws.scratch = std::make_unique<tbb::enumerable_thread_specific<Face_scratch>>(make);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
        Face_scratch& s = ws.scratch->local();
        for(std::size_t i = r.begin(); i != r.end(); ++i) body(i, s);
      });
      return;
    }
#endif
    if(ws.serial.stamp.size() != nf) ws.serial = make();
    for(std::size_t i = 0; i < nf; ++i) body(i, ws.serial);
  }

  // Patch of face f: the faces sharing a vertex with f (f included), in
  // one array.
  void build_patches()
  {
    const std::vector<Triangle>& F = F_;
    const Flat_lists around = vertex_face_lists(n(), F);
    // The sum of a face's corner valences bounds its patch: each face's
    // corners' faces are gathered in a list of that size, then sorted and
    // made unique.
    const std::size_t nf = F.size();
    std::vector<std::size_t> bound;
    internal::assign_large(bound, nf, std::size_t(0));
    for(std::size_t f = 0; f < nf; ++f)
      for(int v : F[f]) bound[f] += around[std::size_t(v)].size();
    patches_.from_counts(bound);
    for_each_face(nf, [&](std::size_t f) {
      int* last = patches_.items.data() + patches_.start[f];
      for(int v : F[f])
        for(int g : around[std::size_t(v)]) *last++ = g;
    });
    patches_.sort_unique();
  }

  // Guidance normal of each face: the area-weighted mean normal of the
  // most consistent patch (smallest spread of normals) among the
  // patches containing the face. Candidates: the vertex-ring patches of the
  // faces it shares a vertex with, and the edge-ring patches (a face and its
  // edge neighbours) of the face and its edge neighbours. The second kind
  // matters where all three corners of a face lie on a sharp edge (a cube's
  // corner triangles): every vertex-ring patch through it then straddles the
  // edge, but an edge-ring patch on its own side does not. Being smaller, an
  // edge-ring patch is used only when it is far more consistent.
  // The result is ws.guide; the areas are ws.site's.
  void patch_guidance(const std::vector<Eigen::Vector3d>& normals, Workspace& ws) const
  {
    const std::size_t nf = normals.size();
    const std::vector<Face_site>& site = ws.site;
    std::vector<double>& spread = ws.spread;
    std::vector<double>& small_spread = ws.small_spread;
    std::vector<Eigen::Vector3d>& mean = ws.mean;
    std::vector<Eigen::Vector3d>& small_mean = ws.small_mean;
    std::vector<Eigen::Vector3d>& guide = ws.guide;
    for(std::vector<double>* v : {&spread, &small_spread}) internal::resize_large(*v, nf);
    for(std::vector<Eigen::Vector3d>* v : {&mean, &small_mean, &guide}) internal::resize_large(*v, nf);
    // Spread of a patch: the largest squared distance of a member's normal
    // from the patch's mean normal (linear in the patch size, so a vertex of
    // high valence costs no more than its faces).
    auto measure = [&](std::size_t k, const Flat_lists::Range& P, double& worst, Eigen::Vector3d& m) {
      m = site[k].area * normals[k];
      for(int q : P)
        if(std::size_t(q) != k) m += site[std::size_t(q)].area * normals[std::size_t(q)];
      const double l = m.norm();
      m = l > 0.0 ? Eigen::Vector3d(m / l) : normals[k];
      worst = (normals[k] - m).squaredNorm();
      for(int q : P) worst = std::max(worst, (normals[std::size_t(q)] - m).squaredNorm());
    };
    for_each_face(nf, [&](std::size_t k) {
      measure(k, patches_[k], spread[k], mean[k]);
      measure(k, adjacency_[k], small_spread[k], small_mean[k]);
    });
    for_each_face(nf, [&](std::size_t i) {
      std::size_t best = i;
      for(int k : patches_[i])
        if(spread[std::size_t(k)] < spread[best]) best = std::size_t(k);
      guide[i] = mean[best];
      // A smaller patch has a smaller spread by its size alone; it is taken
      // only if it is much more consistent (a quarter of the squared spread).
      std::size_t small = i;
      for(int k : adjacency_[i])
        if(small_spread[std::size_t(k)] < small_spread[small]) small = std::size_t(k);
      if(small_spread[small] < 0.25 * spread[best]) guide[i] = small_mean[small];
    });
  }

  // body(i) for every face, in parallel on large meshes; each body writes
  // only its own face's entries, so results do not depend on the threads.
  template <class Body>
  static void for_each_face(std::size_t nf, const Body& body) { internal::for_each_index(nf, body); }

  Point_matrix X0_;
  std::vector<Triangle> F_;
  std::vector<char> in_region_;
  Normal_filter_settings settings_;
  std::unique_ptr<Discrete_operators> ops_;
  Flat_lists adjacency_; // the faces sharing an edge with each face
  Flat_lists patches_;   // the faces sharing a vertex with each face
  double mean_edge_ = 0.0;
  std::unique_ptr<Poisson_solver<SolverTraits>> solver_;
  Filter_report report_;
  // The first iteration's right-hand side, until a run takes it (empty:
  // none), and the buffers that computed it.
  mutable Eigen::MatrixXd first_rhs_;
  mutable std::unique_ptr<Prepared_buffers> prepared_buffers_;
  mutable std::mutex first_rhs_mutex_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_FILTERING_NORMAL_FILTER_CORE_H
