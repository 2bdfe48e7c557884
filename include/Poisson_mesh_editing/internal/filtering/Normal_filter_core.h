// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_FILTERING_NORMAL_FILTER_CORE_H
#define PME_INTERNAL_FILTERING_NORMAL_FILTER_CORE_H

// The normal filter on index arrays (Yu et al. 2004, 4.3): it knows no mesh
// type. `Normal_driven_filter` reads a mesh into it; merging runs it on the
// stitched arrays to smooth the seam. How it chooses its per-face maps:
// filter the face normals (by any `Normal_filter`), then each face's map is
// its projection onto the plane of its filtered normal (or the paper's
// minimal rotation taking its normal onto the filtered one); one Poisson
// solve per iteration puts the faces together.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/filter_settings.h>
#include <Poisson_mesh_editing/internal/base/memory.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>
#include <Poisson_mesh_editing/Normal_filter.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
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

  // `default_filter`: the filter where the settings name none (the front's
  // automatic one; merging always names its filter).
  Normal_filter_core(Point_matrix X0, std::vector<Triangle> faces, std::vector<char> in_region,
                     std::vector<bool> fixed, const Normal_filter_settings& settings, const SolverTraits& traits,
                     std::shared_ptr<const Normal_filter> default_filter = nullptr)
    : X0_(std::move(X0)), F_(std::move(faces)), in_region_(std::move(in_region)),
      default_filter_(std::move(default_filter))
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
    // beside them). If factoring throws, the thread is joined before the
    // members go; what the preparation throws is thrown here after it.
    auto prepare_filter = [this] {
      adjacency_ = face_adjacency_lists(F_);
      build_patches();
      domain_.faces = &F_;
      domain_.edge_neighbours = &adjacency_;
      domain_.vertex_neighbours = &patches_;
      domain_.in_region = &in_region_;
      domain_.mean_edge_length = mean_edge_;
      // The automatic filter's test runs in the buffers the first iteration
      // then uses (its geometry is the first iteration's): no second set
      // of per-face buffers beside them.
      auto ws = std::make_unique<Prepared_buffers>();
      choose_filter(ws->filter);
      report_.clean_input = is_clean_input();
      if(clean()) return;
      // Its buffers are kept for the first run(), which would otherwise
      // allocate them again and fault their pages in anew.
      iteration_rhs(X0_, ws->filter, ws->guidance, first_rhs_);
      prepared_buffers_ = std::move(ws);
    };
    std::exception_ptr preparation_error;
    std::thread preparing;
    struct Joined
    {
      std::thread& t;
      ~Joined()
      {
        if(t.joinable()) t.join();
      }
    } joined{preparing};
    if(F.size() >= overlap_threshold &&
       overlap_bytes_per_face * double(F.size()) <=
         overlap_memory_share * (internal::resident_memory_bytes() + internal::available_memory_bytes()))
      preparing = std::thread([&] {
        try { prepare_filter(); }
        catch(...) { preparation_error = std::current_exception(); }
      });
    else prepare_filter();
    solver_ = std::make_unique<Poisson_solver<SolverTraits>>(*ops_, fixed, screening, traits);
    if(preparing.joinable()) preparing.join();
    if(preparation_error) std::rethrow_exception(preparation_error);

    report_.degenerate_faces = ops_->degenerate_faces().size();
    report_.components = ops_->number_of_components();
    report_.mean_edge_length = mean_edge_;
    report_.solver = solver_->solver_description();
    report_.moved_vertices = std::size_t(std::count(fixed.begin(), fixed.end(), false));
    report_.filter = filter_->description();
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
    const std::size_t total = iterations();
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
    ws.geometry.compute(X, F_);
    std::vector<Eigen::Vector3d> filtered = ws.geometry.normal;
    filter_->filter(domain_, ws.geometry, filtered, ws.filter);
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
    // The automatic filter's test (five passes) is run again only for
    // another filter: the iterations or the face maps do not change its choice.
    const bool same_filter = s.filter == settings_.filter;
    settings_ = s;
    if(!same_filter)
    {
      Workspace ws;
      choose_filter(ws);
      report_.filter = filter_->description();
    }
    report_.clean_input = is_clean_input();
  }

  Filter_report report() const
  {
    Filter_report r = report_;
    r.iterations = clean() ? 0 : iterations();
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
  // The buffers of an iteration, kept by a caller that filters again.
  struct Workspace
  {
    Face_geometry geometry;
    std::vector<Eigen::Vector3d> filtered;
    Normal_filter_workspace filter;
  };

  std::size_t iterations() const
  {
    return std::size_t(settings_.iterations > 0 ? settings_.iterations : filter_->preferred_iterations());
  }

  // The filter: the settings', or the default automatic one; then the one
  // it chooses for this input (in the buffers `ws`).
  void choose_filter(Workspace& ws)
  {
    std::shared_ptr<const Normal_filter> f = settings_.filter ? settings_.filter : default_filter_;
    if(!f) throw Invalid_input("normal filter: no filter given (please report this)");
    ws.geometry.compute(X0_, F_);
    std::shared_ptr<const Normal_filter> chosen = f->choose(domain_, ws.geometry, ws.filter);
    filter_ = chosen ? chosen : f;
  }

  bool is_clean_input() const
  {
    return filter_->keeps_sharp_features() && settings_.clean_feature_angle > 0.0 && is_clean_piecewise_planar();
  }

  std::size_t n() const { return std::size_t(X0_.rows()); }

  // The right-hand side of an iteration from the shape X: the divergence
  // of the input's gradients turned, face by face, by the minimal rotation
  // from the face's normal in X to its filtered normal.
  void iteration_rhs(const Point_matrix& X, Workspace& ws, Face_map_guidance::Workspace& guidance,
                     Eigen::MatrixXd& rhs) const
  {
    ws.geometry.compute(X, F_);
    ws.filtered = ws.geometry.normal;
    filter_->filter(domain_, ws.geometry, ws.filtered, ws.filter);
    const std::vector<Eigen::Vector3d>& n0 = ws.geometry.normal;
    const std::vector<Eigen::Vector3d>& target = ws.filtered;
    internal::resize_large(rhs, Eigen::Index(n()), 3);
    rhs.setZero();
    add_guidance_divergence(*ops_, X, [&](std::size_t f) -> Eigen::Matrix3d {
      if(!in_region_[f] || n0[f].squaredNorm() == 0.0 || target[f].squaredNorm() == 0.0)
        return Eigen::Matrix3d::Identity();
      // Projection onto the plane of the filtered normal (our default; see
      // Face_map): the least change of the face's edges that makes them
      // orthogonal to it, and the area the face had before noise tilted it.
      // Between 60 and 45 degrees apart the map goes from the rotation to
      // the projection linearly, so that it is continuous in the normals
      // (a switch made results depend on rounding: a face near the switch
      // took either map).
      const double d = n0[f].dot(target[f]);
      if(settings_.face_map == Face_map::Rotation || d <= 0.5) return minimal_rotation(n0[f], target[f]);
      const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - target[f] * target[f].transpose();
      const double w = std::min(1.0, (d - 0.5) / (std::sqrt(0.5) - 0.5));
      if(w >= 1.0) return P;
      return Eigen::Matrix3d(w * P + (1.0 - w) * minimal_rotation(n0[f], target[f]));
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

  // body(i) for every face, in parallel on large meshes; each body writes
  // only its own face's entries, so results do not depend on the threads.
  template <class Body>
  static void for_each_face(std::size_t nf, const Body& body) { internal::for_each_index(nf, body); }

  Point_matrix X0_;
  std::vector<Triangle> F_;
  std::vector<char> in_region_;
  std::shared_ptr<const Normal_filter> default_filter_; // where the settings name no filter
  Normal_filter_settings settings_;
  std::unique_ptr<Discrete_operators> ops_;
  Flat_lists adjacency_; // the faces sharing an edge with each face
  Flat_lists patches_;   // the faces sharing a vertex with each face
  Normal_filter_domain domain_;
  std::shared_ptr<const Normal_filter> filter_;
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
