// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_DENOISE_BY_NORMALS_H
#define PME_DENOISE_BY_NORMALS_H

/// \file denoise_by_normals.h
/// Normal-driven smoothing and denoising (Yu et al. 2004, 4.3).

// Normal-driven smoothing and denoising (Yu et al. 2004, section 4.3) on
// the shared engine. How this algorithm chooses its per-face maps: filter
// the face normals (bilateral: distance and normal angle; or Gaussian on
// distance only), then each face's map is the minimal rotation taking its
// normal onto the filtered one. One screened Poisson solve per iteration
// puts the rotated faces back together.

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/Sparse_solver_traits.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/face_rotations.h>
#include <Poisson_mesh_editing/internal/Indexed_mesh.h>
#include <Poisson_mesh_editing/internal/named_parameters.h>
#include <Poisson_mesh_editing/internal/parallel.h>
#include <Poisson_mesh_editing/mesh_checks.h>
#include <Poisson_mesh_editing/rotation_tools.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>

#ifdef PME_HAS_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingDenoising
/// How a filtered mesh is held in place; the paper is silent. Measured on
/// the denoising pairs (doc/denoising.md), `Screened` is closer to the
/// ground truth and is the default.
enum class Anchoring
{
  /// Screened solve `(L + S) x = Div w + S x_prev`: every vertex is pulled
  /// toward its position before the iteration, `S` = `screening_weight /
  /// (mean edge length)^2` times the vertex's lumped area (a third of the
  /// area of its faces).
  Screened,
  /// Only the constrained vertices (`vertex_is_constrained_map`, and the
  /// vertices outside the region) hold the mesh; a component with none
  /// keeps its vertex-mean barycentre.
  Constrained
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// What the range weight of the bilateral filter compares.
enum class Range_guidance
{
  /// The paper's bilateral filter: the angle between the two faces' own
  /// normals. A face whose normal the noise has flipped sees all its
  /// neighbours as "across an edge" and keeps its wrong normal.
  Own_normals,
  /// Our addition (after Zhang et al. 2015): the angle between the two
  /// faces' guidance normals, each the mean normal of the most consistent
  /// patch (the faces sharing a vertex with one face) containing the face.
  /// Near a sharp edge a face's most consistent patch lies on its own side,
  /// so edges stay sharp, and a flipped face takes its neighbours' normal.
  Patch_normals
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// The filter's settings, with their defaults (chosen by the measurements
/// in doc/denoising.md).
struct Normal_filter_settings
{
  /// `false`: Gaussian on distance only (`smooth_by_normals`).
  bool bilateral = true;
  /// Spatial Gaussian sigma, in units of the mean edge length of the input.
  double sigma_f = 1.0;
  /// Normal-angle Gaussian sigma, radians (bilateral only); with patch
  /// guidance the weight is zero beyond `2 sigma_g`.
  double sigma_g = 0.2 * 3.14159265358979323846;
  /// `0`: the neighbourhood of a face is every face whose centroid lies within
  /// `2 sigma_f` of its centroid (the spatial weight is cut off there), reached over shared edges; `k > 0`: the faces
  /// within `k` edge-rings.
  int rings = 0;
  /// Normal-filter passes per Poisson solve.
  int normal_iterations = 1;
  /// Poisson solves (outer iterations).
  int iterations = 5;
  /// What the range weight compares (bilateral only).
  Range_guidance guidance = Range_guidance::Patch_normals;
  /// How the mesh is held in place.
  Anchoring anchoring = Anchoring::Screened;
  /// See `Anchoring::Screened`; dimensionless.
  double screening_weight = 0.1;
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// What a filter did.
struct Filter_report
{
  std::size_t iterations = 0;        ///< Poisson solves a run makes
  std::size_t degenerate_faces = 0;  ///< zero-area faces of the input (identity map, zero weight)
  std::size_t components = 0;        ///< connected components
  std::size_t moved_vertices = 0;    ///< vertices free to move (not constrained, on a region face)
  double mean_edge_length = 0.0;     ///< the unit of `sigma_f`
};

/// \ingroup PkgPoissonMeshEditingDenoising
/// Normal-driven filtering of one triangle mesh, keeping its factorization
/// for repeated runs.
///
/// The Poisson operators are built on the mesh as given to the constructor,
/// and the factored matrix depends only on them, on the vertices that may not
/// move (constrained, or outside the region) and on the anchoring. So all
/// iterations, and repeated `run()` calls, reuse one factorization; a new
/// object (a refactorization) is needed when the mesh, the fixed vertices,
/// the region, the anchoring or the screening weight change. `sigma_f`,
/// `sigma_g` and the iteration counts can change between runs
/// (`set_settings()`) without refactoring.
///
/// \tparam TriangleMesh a model of `FaceGraph` with triangle faces
/// \tparam SolverTraits a sparse solver traits (see doc/solvers.md)
template <class TriangleMesh, class SolverTraits = Default_solver_traits>
class Normal_driven_filter
{
public:
  /// Vertex descriptor of the mesh type.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// Face descriptor of the mesh type.
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// `progress(done, total)`, called after each Poisson solve.
  using Progress_callback = std::function<void(std::size_t, std::size_t)>;

  /// Reads the whole of `tm` and factors the system, in CGAL's form: the
  /// settings as the named parameter `PME::parameters::filter_settings(s)`
  /// (default `Normal_filter_settings()`) beside the maps below.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Normal_driven_filter(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
    : Normal_driven_filter(tm, settings_of(np), np)
  {}

  /// Reads the whole of `tm` and factors the system.
  /// \param tm the mesh to filter (read only; see `apply()`)
  /// \param settings the filter's settings (checked)
  /// \param np optional named parameters: `vertex_point_map`, `vertex_index_map`,
  ///        `face_index_map`, `vertex_is_constrained_map` (vertices that must not
  ///        move), `sparse_linear_solver`
  /// \throws Invalid_input on a non-triangle face, a non-finite coordinate,
  ///         a mesh with no edge of positive length or a setting out of range
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Normal_driven_filter(const TriangleMesh& tm, const Normal_filter_settings& settings,
                       const NamedParameters& np = CGAL::parameters::default_values())
    : mesh_(tm, np, "mesh")
  {
    initialize(tm, std::vector<char>(mesh_.number_of_faces(), 1), settings, np);
  }

  /// Filters only the faces of `region` (a range of face descriptors of
  /// `tm`): a vertex that is not a corner of a region face does not move,
  /// and the faces outside the region keep their shape, so the border of the
  /// region stays continuous. Other parameters as above.
  /// \throws Invalid_input also if `region` is empty or names a face twice
  template <class FaceRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Normal_driven_filter(const FaceRange& region, const TriangleMesh& tm, const Normal_filter_settings& settings,
                       const NamedParameters& np = CGAL::parameters::default_values())
    : mesh_(tm, np, "mesh")
  {
    std::vector<char> in_region(mesh_.number_of_faces(), 0);
    std::size_t count = 0;
    for(face_descriptor f : region)
    {
      const std::size_t i = mesh_.face_index(f);
      if(in_region[i]) throw Invalid_input("region: face " + std::to_string(i) + " is given twice");
      in_region[i] = 1;
      ++count;
    }
    if(count == 0) throw Invalid_input("region: no face given");
    initialize(tm, std::move(in_region), settings, np);
  }

  /// The region form in CGAL's form (settings as `PME::parameters::filter_settings(s)`).
  template <class FaceRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Normal_driven_filter(const FaceRange& region, const TriangleMesh& tm,
                       const NamedParameters& np = CGAL::parameters::default_values())
    : Normal_driven_filter(region, tm, settings_of(np), np)
  {}

  Normal_driven_filter(const Normal_driven_filter&) = delete;
  Normal_driven_filter& operator=(const Normal_driven_filter&) = delete;

  /// Runs `settings().iterations` iterations from the input positions and
  /// returns the result, one row per vertex index. The object is unchanged.
  /// \throws Solver_failure if a solve fails
  Point_matrix run(const Progress_callback& progress = Progress_callback()) const
  {
    Point_matrix X = X0_;
    const std::vector<Triangle>& F = mesh_.triangles();
    const std::size_t total = std::size_t(settings_.iterations);
    Eigen::MatrixXd rhs, x;
    for(std::size_t it = 0; it < total; ++it)
    {
      const std::vector<Eigen::Vector3d> n0 = face_normals(X, F);
      const std::vector<Eigen::Vector3d> target = filter_from(X, n0);
      rhs.setZero(Eigen::Index(n()), 3);
      add_guidance_divergence(*ops_, X, [&](std::size_t f) -> Eigen::Matrix3d {
        if(!in_region_[f] || n0[f].squaredNorm() == 0.0 || target[f].squaredNorm() == 0.0)
          return Eigen::Matrix3d::Identity();
        return minimal_rotation(n0[f], target[f]);
      }, rhs);
      x = X;
      solver_->solve(rhs, x);
      X = x;
      if(progress) progress(it + 1, total);
    }
    return X;
  }

  /// Runs the filter and writes the result into `tm` through `np`'s
  /// `vertex_point_map`; `face_normal_map` (if given) receives the unit
  /// normals of the result. `tm` must have the connectivity of the mesh
  /// the filter was built from (checked; it may be that mesh). Nothing is
  /// written if anything fails.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Filter_report apply(TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values(),
                      const Progress_callback& progress = Progress_callback()) const
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    internal::Indexed_mesh<TriangleMesh> out(tm, np, "output");
    internal::check_same_connectivity(mesh_, out);
    const Point_matrix X = run(progress);
    out.write_points(X, choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                         CGAL::get_property_map(CGAL::vertex_point, tm)));
    write_face_normals(out, X, get_parameter(np, CGAL::internal_np::face_normal));
    return report();
  }

  /// The filtered normals of the shape `X` (one row per vertex index), by
  /// `settings().normal_iterations` passes of the filter; one unit vector
  /// per face (zero for a degenerate face; unchanged outside the region).
  std::vector<Eigen::Vector3d> filter_normals(const Point_matrix& X) const
  {
    return filter_from(X, face_normals(X, mesh_.triangles()));
  }

  /// The settings in force.
  const Normal_filter_settings& settings() const { return settings_; }

  /// Changes the settings that do not enter the factored matrix (`bilateral`,
  /// `sigma_f`, `sigma_g`, `rings`, `guidance`, the iteration counts).
  /// \throws Invalid_input if a setting is out of range, or if `anchoring`
  ///         or `screening_weight` differ from the object's (they need a new object)
  void set_settings(const Normal_filter_settings& s)
  {
    check_settings(s);
    if(s.anchoring != settings_.anchoring ||
       (s.anchoring == Anchoring::Screened && s.screening_weight != settings_.screening_weight))
      throw Invalid_input("normal filter: the anchoring and the screening weight are factored into the matrix; "
                          "build a new filter to change them");
    settings_ = s;
  }

  /// What the filter found, and the number of iterations a run makes
  /// (`settings().iterations`: every run makes them all).
  Filter_report report() const
  {
    Filter_report r = report_;
    r.iterations = std::size_t(settings_.iterations);
    return r;
  }

  /// The triangles, by face index.
  const std::vector<Triangle>& triangles() const { return mesh_.triangles(); }
  /// The input positions, one row per vertex index.
  const Point_matrix& input_points() const { return X0_; }

  /// Throws `Invalid_input` naming the first setting out of range.
  static void check_settings(const Normal_filter_settings& s)
  {
    auto bad = [](const std::string& what) { throw Invalid_input("normal filter: " + what); };
    if(!(s.sigma_f > 0.0 && std::isfinite(s.sigma_f))) bad("sigma_f must be positive and finite, got " + std::to_string(s.sigma_f));
    if(s.bilateral && !(s.sigma_g > 0.0 && std::isfinite(s.sigma_g)))
      bad("sigma_g must be positive and finite, got " + std::to_string(s.sigma_g));
    if(s.rings < 0) bad("rings must be 0 (neighbourhood by distance) or positive, got " + std::to_string(s.rings));
    if(s.normal_iterations < 1) bad("normal_iterations must be at least 1, got " + std::to_string(s.normal_iterations));
    if(s.iterations < 1) bad("number_of_iterations must be at least 1, got " + std::to_string(s.iterations));
    if(s.anchoring == Anchoring::Screened && !(s.screening_weight > 0.0 && std::isfinite(s.screening_weight)))
      bad("screening_weight must be positive and finite, got " + std::to_string(s.screening_weight));
  }

private:
  template <class NamedParameters>
  static Normal_filter_settings settings_of(const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::filter_settings),
                                              Normal_filter_settings());
  }

  std::size_t n() const { return mesh_.number_of_vertices(); }

  // filter_normals(X) from the unit normals of X, already computed.
  std::vector<Eigen::Vector3d> filter_from(const Point_matrix& X, std::vector<Eigen::Vector3d> normals) const
  {
    const std::vector<Triangle>& F = mesh_.triangles();
    const std::size_t nf = F.size();
    std::vector<Eigen::Vector3d> centroid(nf);
    std::vector<double> area(nf);
    for(std::size_t f = 0; f < nf; ++f)
    {
      const Triangle& t = F[f];
      centroid[f] = (X.row(t[0]) + X.row(t[1]) + X.row(t[2])).transpose() / 3.0;
      area[f] = 0.5 * (X.row(t[1]) - X.row(t[0])).cross(X.row(t[2]) - X.row(t[0])).norm();
    }
    const double sf = settings_.sigma_f * mean_edge_;
    const std::vector<std::vector<int>> nbhd = neighbourhoods(centroid, 2.0 * sf);
    const double inv2f = 1.0 / (2.0 * sf * sf);
    const double inv2g = 1.0 / (2.0 * settings_.sigma_g * settings_.sigma_g);
    const bool patch = settings_.bilateral && settings_.guidance == Range_guidance::Patch_normals;
    // With patch guidance both Gaussians are cut off at two sigmas: a face
    // then ignores the faces across a feature sharper than 2 sigma_g (72
    // degrees by default), and a clean mesh with such features is a fixed
    // point of the filter. With the faces' own normals the range Gaussian
    // is the paper's, not cut: on strong noise nearly every neighbour is
    // beyond 2 sigma_g, and a cut would leave the noise in place.
    const double range_cutoff = patch ? 2.0 * settings_.sigma_g : std::numeric_limits<double>::infinity();

    std::vector<Eigen::Vector3d> next(nf), guide;
    for(int pass = 0; pass < settings_.normal_iterations; ++pass)
    {
      if(patch) guide = patch_guidance(normals, area);
      const std::vector<Eigen::Vector3d>& ref = patch ? guide : normals;
      for_each_face(nf, [&](std::size_t i) {
        next[i] = normals[i];
        if(normals[i].squaredNorm() == 0.0 || !in_region_[i]) return;
        Eigen::Vector3d acc = Eigen::Vector3d::Zero();
        for(int jj : nbhd[i])
        {
          const std::size_t j = std::size_t(jj);
          if(normals[j].squaredNorm() == 0.0) continue;
          double exponent = (centroid[i] - centroid[j]).squaredNorm() * inv2f;
          if(settings_.bilateral)
          {
            const double a = std::acos(std::max(-1.0, std::min(1.0, ref[i].dot(ref[j]))));
            if(a > range_cutoff) continue;
            exponent += a * a * inv2g;
          }
          acc += area[j] * std::exp(-exponent) * normals[j];
        }
        const double l = acc.norm();
        if(l > 0.0) next[i] = acc / l;
      });
      normals.swap(next);
    }
    return normals;
  }


  template <class NamedParameters>
  void initialize(const TriangleMesh& tm, std::vector<char> in_region, const Normal_filter_settings& settings,
                  const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    check_settings(settings);
    settings_ = settings;
    in_region_ = std::move(in_region);
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                CGAL::get_const_property_map(CGAL::vertex_point, tm));
    auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                CGAL::Static_boolean_property_map<vertex_descriptor, false>());
    X0_ = mesh_.read_points(vpm);
    const std::vector<Triangle>& F = mesh_.triangles();
    if(F.empty()) throw Invalid_input("mesh: no face to filter");

    mean_edge_ = mean_edge_length(X0_, F);
    if(!(mean_edge_ > 0.0)) throw Invalid_input("mesh: no edge of positive length");

    ops_ = std::make_unique<Discrete_operators>(X0_, F);
    adjacency_ = face_adjacency(F);
    build_patches();

    std::vector<bool> fixed = mesh_.read_vertex_flags(vcm);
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
    solver_ = std::make_unique<Poisson_solver<SolverTraits>>(*ops_, fixed, screening,
                                                             internal::solver_traits_from<SolverTraits>(np));

    report_.degenerate_faces = ops_->degenerate_faces().size();
    report_.components = ops_->number_of_components();
    report_.mean_edge_length = mean_edge_;
    report_.moved_vertices = std::size_t(std::count(fixed.begin(), fixed.end(), false));
  }

  // Patch of face f: the faces sharing a vertex with f (f included).
  void build_patches()
  {
    const std::vector<Triangle>& F = mesh_.triangles();
    std::vector<std::vector<int>> around(n());
    for(std::size_t f = 0; f < F.size(); ++f)
      for(int c = 0; c < 3; ++c) around[std::size_t(F[f][c])].push_back(int(f));
    patches_.assign(F.size(), {});
    for(std::size_t f = 0; f < F.size(); ++f)
    {
      std::vector<int>& P = patches_[f];
      for(int c = 0; c < 3; ++c)
        P.insert(P.end(), around[std::size_t(F[f][c])].begin(), around[std::size_t(F[f][c])].end());
      std::sort(P.begin(), P.end());
      P.erase(std::unique(P.begin(), P.end()), P.end());
    }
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
  std::vector<Eigen::Vector3d> patch_guidance(const std::vector<Eigen::Vector3d>& normals,
                                              const std::vector<double>& area) const
  {
    const std::size_t nf = normals.size();
    std::vector<double> spread(nf), small_spread(nf);
    std::vector<Eigen::Vector3d> mean(nf), small_mean(nf), guide(nf);
    // Spread of a patch: the largest squared distance of a member's normal
    // from the patch's mean normal (linear in the patch size, so a vertex of
    // high valence costs no more than its faces).
    auto measure = [&](std::size_t k, const std::vector<int>& P, double& worst, Eigen::Vector3d& m) {
      m = area[k] * normals[k];
      for(int q : P)
        if(std::size_t(q) != k) m += area[std::size_t(q)] * normals[std::size_t(q)];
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
    return guide;
  }

  // Faces near each face: within `rings` edge-rings, or whose centroid lies
  // within `radius`, grown over shared edges (so a facing sheet of the
  // surface nearby in space but far along it does not count).
  std::vector<std::vector<int>> neighbourhoods(const std::vector<Eigen::Vector3d>& centroid, double radius) const
  {
    const std::size_t nf = centroid.size();
    std::vector<std::vector<int>> out(nf);
    // mark[g] == i + 1: face g is already in face i's neighbourhood.
    auto gather = [&](std::size_t i, std::vector<std::size_t>& mark) {
      std::vector<int>& N = out[i];
      N.push_back(int(i));
      mark[i] = i + 1;
      std::size_t ring_begin = 0;
      for(int ring = 1; ring_begin < N.size(); ++ring)
      {
        if(settings_.rings > 0 && ring > settings_.rings) break;
        const std::size_t ring_end = N.size();
        for(std::size_t q = ring_begin; q < ring_end; ++q)
          for(int g : adjacency_[std::size_t(N[q])])
          {
            if(mark[std::size_t(g)] == i + 1) continue;
            mark[std::size_t(g)] = i + 1;
            if(settings_.rings == 0 && (centroid[std::size_t(g)] - centroid[i]).norm() > radius) continue;
            N.push_back(g);
          }
        ring_begin = ring_end;
      }
    };
#ifdef PME_HAS_TBB
    if(nf >= internal::parallel_threshold)
    {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 1 + nf / 16), [&](const tbb::blocked_range<std::size_t>& r) {
        std::vector<std::size_t> mark(nf, 0);
        for(std::size_t i = r.begin(); i != r.end(); ++i) gather(i, mark);
      });
      return out;
    }
#endif
    std::vector<std::size_t> mark(nf, 0);
    for(std::size_t i = 0; i < nf; ++i) gather(i, mark);
    return out;
  }

  // body(i) for every face, in parallel on large meshes; each body writes
  // only its own face's entries, so results do not depend on the threads.
  template <class Body>
  static void for_each_face(std::size_t nf, const Body& body) { internal::for_each_index(nf, body); }

  template <class FaceNormalMap>
  void write_face_normals(const internal::Indexed_mesh<TriangleMesh>& out, const Point_matrix& X,
                          const FaceNormalMap& fnm) const
  {
    using Vector = typename boost::property_traits<FaceNormalMap>::value_type;
    const std::vector<Eigen::Vector3d> nx = face_normals(X, mesh_.triangles());
    for(std::size_t f = 0; f < nx.size(); ++f) put(fnm, out.face(f), Vector(nx[f].x(), nx[f].y(), nx[f].z()));
  }
  void write_face_normals(const internal::Indexed_mesh<TriangleMesh>&, const Point_matrix&,
                          CGAL::internal_np::Param_not_found) const
  {}

  internal::Indexed_mesh<TriangleMesh> mesh_;
  Normal_filter_settings settings_;
  Point_matrix X0_;
  std::unique_ptr<Discrete_operators> ops_;
  std::vector<std::vector<int>> adjacency_;
  std::vector<std::vector<int>> patches_;
  std::vector<char> in_region_;
  double mean_edge_ = 0.0;
  std::unique_ptr<Poisson_solver<SolverTraits>> solver_;
  Filter_report report_;
};

namespace internal {

// The settings a one-call function reads from its named parameters:
// `PME::parameters::filter_settings(s)` as the base, then CGAL's
// `number_of_iterations` and our `sigma_f`, `sigma_g`, `neighborhood_rings`.
template <class NamedParameters>
Normal_filter_settings settings_from(const NamedParameters& np, bool bilateral)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Normal_filter_settings s = choose_parameter(get_parameter(np, internal_np::filter_settings), Normal_filter_settings());
  s.bilateral = bilateral;
  s.iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), s.iterations);
  s.sigma_f = choose_parameter(get_parameter(np, internal_np::sigma_f), s.sigma_f);
  s.sigma_g = choose_parameter(get_parameter(np, internal_np::sigma_g), s.sigma_g);
  s.rings = choose_parameter(get_parameter(np, internal_np::neighborhood_rings), s.rings);
  return s;
}

template <class TriangleMesh, class NamedParameters>
using Filter_solver_traits = Solver_traits_of<NamedParameters, Default_solver_traits>;

// The one-call functions: build the filter (on a region when `region` is
// given), run it and write the result into `tm`.
template <class TriangleMesh, class NamedParameters, class... Region>
Filter_report filter_in_place(TriangleMesh& tm, const NamedParameters& np, bool bilateral, const Region&... region)
{
  const Normal_driven_filter<TriangleMesh, Filter_solver_traits<TriangleMesh, NamedParameters>> filter(
    region..., tm, settings_from(np, bilateral), np);
  return filter.apply(tm, np);
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingDenoising
/// Feature-preserving denoising of the faces `faces` of `tm` (Yu et al.
/// 2004, 4.3): bilateral filtering of the face normals, minimal rotation of
/// each face onto its filtered normal, one screened Poisson solve per
/// iteration. Vertices not on a face of `faces` do not move.
///
/// \param faces a range of face descriptors of `tm` (the region to filter)
/// \param tm a triangle mesh, modified in place on success only
/// \param np optional named parameters:
///   - `PME::parameters::sigma_f(x)`: spatial sigma in mean edge lengths (default 1.0)
///   - `PME::parameters::sigma_g(x)`: normal-angle sigma in radians (default 0.2 pi)
///   - `PME::parameters::neighborhood_rings(k)`: neighbourhood of k edge-rings (default 0: by distance, 2 sigma_f)
///   - `CGAL::parameters::number_of_iterations(k)`: Poisson solves (default 5)
///   - `PME::parameters::filter_settings(s)`: every other setting (`Normal_filter_settings`)
///   - `CGAL::parameters::vertex_point_map`, `vertex_index_map`, `face_index_map` (no
///     `geom_traits` is needed: the arithmetic is in double precision, and results are
///     written as the point map's and the normal map's own value types)
///   - `CGAL::parameters::face_normal_map(m)`: receives the unit normals of the result
///   - `CGAL::parameters::vertex_is_constrained_map(m)`: vertices that must not move
///   - `CGAL::parameters::sparse_linear_solver(t)`: the solver traits
/// \throws Invalid_input on a non-triangle face, a non-finite coordinate or
///         a parameter out of range; `tm` is then unchanged
template <class FaceRange, class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Filter_report denoise_by_normals(const FaceRange& faces, TriangleMesh& tm,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::filter_in_place(tm, np, true, faces);
}

/// \ingroup PkgPoissonMeshEditingDenoising
/// `denoise_by_normals()` on every face of `tm`.
template <class TriangleMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Filter_report denoise_by_normals(TriangleMesh& tm, const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  // (The pack's type is spelled out so that a call with a face range and a
  // mesh picks the region overload.)
  return internal::filter_in_place(tm, np, true);
}

/// \ingroup PkgPoissonMeshEditingDenoising
/// Smoothing of the faces `faces` of `tm`: as `denoise_by_normals()`, but
/// the normals are filtered by a Gaussian on distance only (no normal-angle
/// weight, so sharp features round off); `sigma_g` is ignored.
template <class FaceRange, class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Filter_report smooth_by_normals(const FaceRange& faces, TriangleMesh& tm,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::filter_in_place(tm, np, false, faces);
}

/// \ingroup PkgPoissonMeshEditingDenoising
/// `smooth_by_normals()` on every face of `tm`.
template <class TriangleMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Filter_report smooth_by_normals(TriangleMesh& tm, const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return internal::filter_in_place(tm, np, false);
}

} // namespace Poisson_mesh_editing

#endif // PME_DENOISE_BY_NORMALS_H
