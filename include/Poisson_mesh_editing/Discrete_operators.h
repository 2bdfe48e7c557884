// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_DISCRETE_OPERATORS_H
#define PME_DISCRETE_OPERATORS_H

/// \file Discrete_operators.h
/// Per-face gradients, divergence and the cotangent Laplacian of a triangle mesh.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/topology.h>
#include <Poisson_mesh_editing/types.h>
#include <Poisson_mesh_editing/internal/base/memory.h>
#include <Poisson_mesh_editing/internal/base/parallel.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingEngine
/// Piecewise-linear finite-element operators on a triangulated domain:
/// per-face hat-function gradients and areas, the gradient of a PL field,
/// the divergence of a per-face field and the cotangent Laplacian, with
/// `L == Div * grad` (see the manual's engine chapter).
///
/// A face whose doubled area is below `degenerate_tolerance` times its
/// squared longest edge is degenerate: it gets zero area and zero gradients,
/// so it contributes nothing, and it is listed by `degenerate_faces()`.
///
/// The class works on index arrays; `make_discrete_operators()` builds it
/// from any triangle `FaceGraph`.
class Discrete_operators
{
  // The constructors and the members that do Eigen work are templates with
  // one defaulted, unused parameter: compiled only where they are called,
  // not in every translation unit that includes this header.
public:
  /// Default relative tolerance below which a face counts as degenerate.
  static constexpr double default_degenerate_tolerance = 1e-12;

  /// Builds the operators of the triangles `faces` over the vertex
  /// positions `points` (one row per vertex). Throws `Invalid_input` if a
  /// face names a vertex out of range or a coordinate is out of range (see
  /// `check_coordinates()`).
  template <class = void>
  Discrete_operators(const Point_matrix& points, std::vector<Triangle> faces,
                     double degenerate_tolerance = default_degenerate_tolerance)
    : n_(std::size_t(points.rows())), faces_(std::move(faces))
  {
    check_coordinates(points, "domain mesh");
    build([&](std::size_t f, int c) -> Eigen::Vector3d { return points.row(faces_[f][c]).transpose(); },
          degenerate_tolerance);
  }

  /// Builds the operators of the triangles `faces` over `n_vertices`
  /// vertices from a metric given face by face: row `c` of `corners[f]` is
  /// the position of corner `c` of face `f` in that face's own rest shape.
  /// Faces sharing a vertex need not agree on its position, so a domain can
  /// be assembled from pieces placed apart (merging joins two meshes this
  /// way). With corners taken from one vertex array it equals the other
  /// constructor. Throws `Invalid_input` on a size mismatch, a face naming a
  /// vertex out of range or a non-finite corner.
  template <class = void>
  Discrete_operators(std::size_t n_vertices, std::vector<Triangle> faces, const std::vector<Eigen::Matrix3d>& corners,
                     double degenerate_tolerance = default_degenerate_tolerance)
    : n_(n_vertices), faces_(std::move(faces))
  {
    if(corners.size() != faces_.size())
      throw Invalid_input("domain mesh: " + std::to_string(corners.size()) + " face corner sets for " +
                          std::to_string(faces_.size()) + " faces");
    for(std::size_t f = 0; f < corners.size(); ++f)
      if(!corners[f].allFinite())
        throw Invalid_input("domain mesh: face " + std::to_string(f) + " has a non-finite corner");
    build([&](std::size_t f, int c) -> Eigen::Vector3d { return corners[f].row(c).transpose(); },
          degenerate_tolerance);
  }

  /// Number of vertices of the domain.
  std::size_t number_of_vertices() const { return n_; }
  /// Number of faces of the domain.
  std::size_t number_of_faces() const { return faces_.size(); }
  /// The triangles, by face index.
  const std::vector<Triangle>& faces() const { return faces_; }
  /// Area of face `f` (zero for a degenerate face).
  double area(std::size_t f) const { return areas_[f]; }
  /// Unit normal of face `f` (zero for a degenerate face).
  const Eigen::Vector3d& normal(std::size_t f) const { return normals_[f]; }
  /// Hat-function gradients of face `f`: column `c` is the gradient of the
  /// hat function of corner `c` (zero for a degenerate face).
  const Eigen::Matrix3d& hat_gradients(std::size_t f) const { return grads_[f]; }
  /// Indices of the degenerate faces, increasing.
  const std::vector<int>& degenerate_faces() const { return degenerate_; }

  /// Gradient of the PL field `u` (one value per vertex), one row per face.
  template <class = void>
  Eigen::Matrix<double, Eigen::Dynamic, 3> gradient(const Eigen::VectorXd& u) const
  {
    check_rows(u.rows(), n_, "gradient: the field");
    Eigen::Matrix<double, Eigen::Dynamic, 3> g(Eigen::Index(faces_.size()), 3);
    for(std::size_t f = 0; f < faces_.size(); ++f)
    {
      const Triangle& t = faces_[f];
      g.row(Eigen::Index(f)) =
        (grads_[f] * Eigen::Vector3d(u[t[0]], u[t[1]], u[t[2]])).transpose();
    }
    return g;
  }

  /// Divergence of the per-face vector field `w` (one row per face):
  /// `(Div w)_i = sum_{f ni i} A_f g_i|_f . w_f`.
  template <class = void>
  Eigen::VectorXd divergence(const Eigen::Matrix<double, Eigen::Dynamic, 3>& w) const
  {
    check_rows(w.rows(), faces_.size(), "divergence: the field");
    Eigen::VectorXd d = Eigen::VectorXd::Zero(Eigen::Index(n_));
    for(std::size_t f = 0; f < faces_.size(); ++f)
    {
      const Eigen::Vector3d s = areas_[f] * (grads_[f].transpose() * w.row(Eigen::Index(f)).transpose());
      for(int c = 0; c < 3; ++c) d[faces_[f][c]] += s[c];
    }
    return d;
  }

  /// The gradient as a sparse `3F x n` matrix (rows `3f`, `3f+1`, `3f+2`
  /// are the x, y, z components on face `f`).
  template <class = void>
  Eigen::SparseMatrix<double> gradient_matrix() const
  {
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(9 * faces_.size());
    for(std::size_t f = 0; f < faces_.size(); ++f)
      for(int c = 0; c < 3; ++c)
        for(int d = 0; d < 3; ++d)
          if(grads_[f](d, c) != 0.0) trip.emplace_back(int(3 * f) + d, faces_[f][c], grads_[f](d, c));
    Eigen::SparseMatrix<double> G(Eigen::Index(3 * faces_.size()), Eigen::Index(n_));
    G.setFromTriplets(trip.begin(), trip.end());
    return G;
  }

  /// The cotangent Laplacian, `L_ij = -(cot a_ij + cot b_ij)/2`,
  /// `L_ii = -sum_j L_ij`: positive semidefinite, `x^T L x = sum_f A_f |grad x|^2`.
  const Eigen::SparseMatrix<double>& cotangent_laplacian() const { return L_; }

  /// Connected component of each vertex, through non-degenerate faces only
  /// (the components the Laplacian sees). An isolated vertex is a component.
  const std::vector<int>& vertex_components() const { return component_; }
  /// Number of connected components (see `vertex_components()`).
  std::size_t number_of_components() const { return n_components_; }

private:
  template <class CornerFunction>
  void build(const CornerFunction& corner, double degenerate_tolerance)
  {
    if(!(degenerate_tolerance >= 0.0 && degenerate_tolerance < 1.0))
      throw Invalid_input("degenerate_tolerance must be in [0, 1), got " +
                          internal::number_text(degenerate_tolerance));
    const std::size_t nf = faces_.size();
    for(std::size_t f = 0; f < nf; ++f)
      for(int c = 0; c < 3; ++c)
        if(faces_[f][c] < 0 || std::size_t(faces_[f][c]) >= n_)
          throw Invalid_input("face " + std::to_string(f) + " refers to vertex " + std::to_string(faces_[f][c]) +
                              ", out of range");
    internal::assign_large(areas_, nf, 0.0);
    internal::assign_large(normals_, nf, Eigen::Vector3d(Eigen::Vector3d::Zero()));
    internal::assign_large(grads_, nf, Eigen::Matrix3d(Eigen::Matrix3d::Zero()));
    // Face by face, in parallel on large meshes (each writes its own
    // entries); the degenerate faces are flagged, then listed in order.
    std::vector<char> degenerate(nf, 0);
    internal::for_each_index(nf, [&](std::size_t f) {
      const Triangle& t = faces_[f];
      if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      {
        degenerate[f] = 1;
        return;
      }
      const Eigen::Vector3d p0 = corner(f, 0);
      const Eigen::Vector3d p1 = corner(f, 1);
      const Eigen::Vector3d p2 = corner(f, 2);
      const Eigen::Vector3d cr = (p1 - p0).cross(p2 - p0);
      const double twice_area = cr.norm();
      const double longest2 =
        std::max({(p1 - p0).squaredNorm(), (p2 - p1).squaredNorm(), (p0 - p2).squaredNorm()});
      if(!(twice_area > degenerate_tolerance * longest2) || twice_area == 0.0)
      {
        degenerate[f] = 1;
        return;
      }
      const Eigen::Vector3d n = cr / twice_area;
      areas_[f] = 0.5 * twice_area;
      normals_[f] = n;
      // g_i = n x (x_k - x_j) / (2A): the edge opposite i rotated into the face.
      grads_[f].col(0) = n.cross(p2 - p1) / twice_area;
      grads_[f].col(1) = n.cross(p0 - p2) / twice_area;
      grads_[f].col(2) = n.cross(p1 - p0) / twice_area;
    });
    for(std::size_t f = 0; f < nf; ++f)
      if(degenerate[f]) degenerate_.push_back(int(f));
    build_laplacian();
    build_components();
  }

  static void check_rows(Eigen::Index got, std::size_t want, const char* what)
  {
    if(std::size_t(got) != want)
      throw Invalid_input(std::string(what) + " has " + std::to_string(got) + " rows, expected " +
                          std::to_string(want));
  }

  template <class = void>
  void build_laplacian()
  {
    // Assembled from the same hat gradients as Div and grad: entry
    // A_f g_a . g_b equals the cotangent formula, and L == Div grad exactly.
    // Column by column (in parallel on large meshes): column v holds the
    // vertices sharing a non-degenerate face with v, sorted, and each entry
    // sums its faces' terms by increasing face index (the sums a triplet
    // list in face order gives, without its copy and sort).
    const internal::Flat_lists around = internal::vertex_face_lists(n_, faces_);
    std::vector<std::size_t> bound(n_, 0);
    for(std::size_t v = 0; v < n_; ++v)
      for(int f : around[v])
        if(areas_[std::size_t(f)] != 0.0) bound[v] += 3;
    internal::Flat_lists rows;
    rows.from_counts(bound);
    internal::for_each_index(n_, [&](std::size_t v) {
      int* last = rows.items.data() + rows.start[v];
      for(int f : around[v])
        if(areas_[std::size_t(f)] != 0.0)
          for(int u : faces_[std::size_t(f)]) *last++ = u;
    });
    rows.sort_unique();
    L_.resize(Eigen::Index(n_), Eigen::Index(n_));
    L_.resizeNonZeros(Eigen::Index(rows.items.size()));
    internal::advise_huge_pages(L_.innerIndexPtr(), rows.items.size() * sizeof(int));
    internal::advise_huge_pages(L_.valuePtr(), rows.items.size() * sizeof(double));
    std::copy(rows.start.begin(), rows.start.end(), L_.outerIndexPtr());
    const int* const inner = L_.innerIndexPtr();
    std::copy(rows.items.begin(), rows.items.end(), L_.innerIndexPtr());
    double* const value = L_.valuePtr();
    internal::for_each_index(n_, [&](std::size_t v) {
      const std::size_t first = rows.start[v], size = rows.start[v + 1] - first;
      std::fill(value + first, value + first + size, 0.0);
      for(int f : around[v])
      {
        const std::size_t g = std::size_t(f);
        if(areas_[g] == 0.0) continue;
        const Triangle& t = faces_[g];
        const int c = t[0] == int(v) ? 0 : (t[1] == int(v) ? 1 : 2);
        const Eigen::Matrix3d K = areas_[g] * grads_[g].transpose() * grads_[g];
        for(int a = 0; a < 3; ++a)
          value[first + std::size_t(std::lower_bound(inner + first, inner + first + size, t[a]) - (inner + first))] +=
            K(a, c);
      }
    });
  }

  template <class = void>
  void build_components()
  {
    Components c = Poisson_mesh_editing::vertex_components(n_, faces_, [&](std::size_t f) { return areas_[f] != 0.0; });
    component_ = std::move(c.label);
    n_components_ = c.count;
  }

  std::size_t n_;
  std::vector<Triangle> faces_;
  std::vector<double> areas_;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<Eigen::Matrix3d> grads_;
  std::vector<int> degenerate_;
  Eigen::SparseMatrix<double> L_;
  std::vector<int> component_;
  std::size_t n_components_ = 0;
};

/// \ingroup PkgPoissonMeshEditingEngine
/// Builds the operators of a triangle `FaceGraph`, read through the
/// named parameters `vertex_point_map`, `vertex_index_map` and
/// `face_index_map` (CGAL's defaults otherwise).
/// Throws `Invalid_input` on a non-triangle face or a non-finite coordinate.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Discrete_operators make_discrete_operators(const TriangleMesh& tm,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  Indexed_shape shape = read_indexed_mesh(tm, np);
  return Discrete_operators(shape.points, std::move(shape.triangles));
}

} // namespace Poisson_mesh_editing

#endif // PME_DISCRETE_OPERATORS_H
