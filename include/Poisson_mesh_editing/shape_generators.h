// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_SHAPE_GENERATORS_H
#define PME_SHAPE_GENERATORS_H

/// \file shape_generators.h
/// Meshes with known geometry, of any size, for examples, tests and benchmarks.

// Meshes with known geometry, of any size: for examples, tests and
// benchmarks. Each generator returns a triangle soup; `soup_to_mesh()`
// builds any CGAL FaceGraph from it.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/Indexed_mesh.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingGenerators
/// Vertex positions and consistently oriented triangles.
struct Triangle_soup
{
  std::vector<Eigen::Vector3d> points;  ///< vertex positions
  std::vector<Triangle> triangles;      ///< vertex indices, counter-clockwise seen from outside
};

/// \ingroup PkgPoissonMeshEditingGenerators
/// The cube `[-side/2, side/2]^3`, each face an `n` by `n` grid of squares
/// split in two triangles; closed, outward normals, 6 n^2 + 2 vertices.
template <class = void>
inline Triangle_soup make_cube(int n, double side = 1.0)
{
  if(n < 1) throw Invalid_input("make_cube: n must be at least 1");
  Triangle_soup s;
  // Grid coordinates (i, j, k) in [0, n]^3 of the surface points, numbered
  // once (a map of the surface points only: a 1M-vertex cube has 68M grid points).
  std::unordered_map<std::uint64_t, int> id;
  id.reserve(6 * std::size_t(n) * std::size_t(n) + 2);
  auto vertex = [&](const std::array<int, 3>& g) {
    const std::uint64_t key = (std::uint64_t(g[0]) * std::uint64_t(n + 1) + std::uint64_t(g[1])) * std::uint64_t(n + 1) +
                              std::uint64_t(g[2]);
    const auto slot = id.emplace(key, int(s.points.size()));
    if(slot.second)
      s.points.emplace_back(side * (g[0] / double(n) - 0.5), side * (g[1] / double(n) - 0.5), side * (g[2] / double(n) - 0.5));
    return slot.first->second;
  };
  for(int axis = 0; axis < 3; ++axis)
    for(int high = 0; high < 2; ++high)
    {
      // (u, v, axis) right-handed; on the low side swap u and v to face outward.
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      if(!high) std::swap(u, v);
      auto corner = [&](int a, int b) {
        std::array<int, 3> g{};
        g[axis] = high ? n : 0;
        g[u] = a;
        g[v] = b;
        return vertex(g);
      };
      for(int a = 0; a < n; ++a)
        for(int b = 0; b < n; ++b)
        {
          const int p = corner(a, b), q = corner(a + 1, b), r = corner(a + 1, b + 1), t = corner(a, b + 1);
          s.triangles.push_back({{p, q, r}});
          s.triangles.push_back({{p, r, t}});
        }
    }
  return s;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A planar `nx` by `ny` grid of squares (each split in two triangles)
/// covering `[0, width] x [0, height]` in the plane z = 0; normals +z.
template <class = void>
inline Triangle_soup make_grid(int nx, int ny, double width = 1.0, double height = 1.0)
{
  if(nx < 1 || ny < 1) throw Invalid_input("make_grid: nx and ny must be at least 1");
  Triangle_soup s;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i)
      s.points.emplace_back(width * i / nx, height * j / ny, 0.0);
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i)
    {
      s.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return s;
}

namespace internal {

// A closed tube along +z through the rings of `profile` (points of the
// cross-section in the xy-plane, counter-clockwise), `n_along` segments over
// `length`, both ends closed by a fan around a centre vertex (the two
// centres last).
template <class = void>
inline Triangle_soup make_capped_prism(const std::vector<Eigen::Vector2d>& profile, int n_along, double length)
{
  const int n_around = int(profile.size());
  Triangle_soup s;
  for(int r = 0; r <= n_along; ++r)
    for(const Eigen::Vector2d& q : profile) s.points.emplace_back(q.x(), q.y(), length * r / n_along);
  auto id = [n_around](int r, int k) { return r * n_around + ((k % n_around) + n_around) % n_around; };
  for(int r = 0; r < n_along; ++r)
    for(int k = 0; k < n_around; ++k)
    {
      s.triangles.push_back({{id(r, k), id(r, k + 1), id(r + 1, k + 1)}});
      s.triangles.push_back({{id(r, k), id(r + 1, k + 1), id(r + 1, k)}});
    }
  const int bottom = int(s.points.size());
  s.points.emplace_back(0.0, 0.0, 0.0);
  const int top = int(s.points.size());
  s.points.emplace_back(0.0, 0.0, length);
  for(int k = 0; k < n_around; ++k)
  {
    s.triangles.push_back({{bottom, id(0, k + 1), id(0, k)}});
    s.triangles.push_back({{top, id(n_along, k), id(n_along, k + 1)}});
  }
  return s;
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingGenerators
/// A closed tube along +z: `n_around` vertices per ring, `n_along`
/// segments over `length`, radius `radius`, both ends closed by a fan
/// around a centre vertex. Ring `r` (0 .. n_along) has vertices
/// `r * n_around .. r * n_around + n_around - 1` at height `r * length / n_along`;
/// the two centres come last.
template <class = void>
inline Triangle_soup make_capped_tube(int n_around, int n_along, double radius = 1.0,
                                      double length = 1.0)
{
  if(n_around < 3 || n_along < 1)
    throw Invalid_input("make_capped_tube: n_around must be at least 3 and n_along at least 1");
  std::vector<Eigen::Vector2d> profile;
  for(int k = 0; k < n_around; ++k)
  {
    const double a = 2.0 * M_PI * k / n_around;
    profile.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return internal::make_capped_prism(profile, n_along, length);
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A closed bar of square cross-section (side `width`, centred on the z
/// axis) along +z: `n_side` segments per side of a ring (rings of
/// `4 n_side` vertices), `n_along` segments over `length`, ends closed by
/// fans. Vertex layout as `make_capped_tube` with `n_around = 4 n_side`.
template <class = void>
inline Triangle_soup make_square_bar(int n_side, int n_along, double width = 1.0, double length = 1.0)
{
  if(n_side < 1 || n_along < 1)
    throw Invalid_input("make_square_bar: n_side and n_along must be at least 1");
  const double h = 0.5 * width;
  const Eigen::Vector2d corner[4] = {{h, -h}, {h, h}, {-h, h}, {-h, -h}};
  std::vector<Eigen::Vector2d> profile;
  for(int side = 0; side < 4; ++side)
    for(int k = 0; k < n_side; ++k)
      profile.push_back(corner[side] + (corner[(side + 1) % 4] - corner[side]) * (double(k) / n_side));
  return internal::make_capped_prism(profile, n_along, length);
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A closed sphere of radius `radius` centred at the origin, without poles:
/// `make_cube(n)` with each point `p` (in `[-1, 1]^3`) mapped by
/// `tan(pi/4 p)` coordinate-wise and then onto the sphere (the equal-angle
/// cube map). Faces of nearly one size (edge lengths within a factor of
/// about 1.5), valence at most 6: `6 n^2 + 2` vertices. The UV sphere's
/// rings of tiny faces around its poles make any per-face neighbourhood
/// (a filter's, a patch's) grow with the mesh; this one's do not, so the
/// benchmarks' scaling rows use it.
template <class = void>
inline Triangle_soup make_cube_sphere(int n, double radius = 1.0)
{
  if(n < 1) throw Invalid_input("make_cube_sphere: n must be at least 1");
  Triangle_soup s = make_cube(n, 2.0);
  for(Eigen::Vector3d& p : s.points)
  {
    const Eigen::Vector3d q(std::tan(0.25 * M_PI * p[0]), std::tan(0.25 * M_PI * p[1]), std::tan(0.25 * M_PI * p[2]));
    p = radius * q.normalized();
  }
  return s;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A closed UV sphere of radius `radius` centred at the origin: `n_lat`
/// bands between the poles and `n_lon` vertices per ring (2 + (n_lat-1) n_lon vertices).
template <class = void>
inline Triangle_soup make_uv_sphere(int n_lat, int n_lon, double radius = 1.0)
{
  if(n_lat < 2 || n_lon < 3) throw Invalid_input("make_uv_sphere: n_lat >= 2 and n_lon >= 3 required");
  Triangle_soup s;
  s.points.emplace_back(0.0, 0.0, -radius);
  for(int i = 1; i < n_lat; ++i)
  {
    const double th = M_PI * i / n_lat - M_PI / 2;
    for(int k = 0; k < n_lon; ++k)
    {
      const double ph = 2.0 * M_PI * k / n_lon;
      s.points.emplace_back(radius * std::cos(th) * std::cos(ph), radius * std::cos(th) * std::sin(ph),
                            radius * std::sin(th));
    }
  }
  s.points.emplace_back(0.0, 0.0, radius);
  const int south = 0, north = int(s.points.size()) - 1;
  auto id = [n_lon](int ring, int k) { return 1 + (ring - 1) * n_lon + ((k % n_lon) + n_lon) % n_lon; };
  for(int k = 0; k < n_lon; ++k) s.triangles.push_back({{south, id(1, k + 1), id(1, k)}});
  for(int i = 1; i + 1 < n_lat; ++i)
    for(int k = 0; k < n_lon; ++k)
    {
      s.triangles.push_back({{id(i, k), id(i, k + 1), id(i + 1, k + 1)}});
      s.triangles.push_back({{id(i, k), id(i + 1, k + 1), id(i + 1, k)}});
    }
  for(int k = 0; k < n_lon; ++k) s.triangles.push_back({{north, id(n_lat - 1, k), id(n_lat - 1, k + 1)}});
  return s;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// The positions of `s` as a `Point_matrix` (one row per vertex).
template <class = void>
inline Point_matrix soup_points(const Triangle_soup& s)
{
  Point_matrix X(Eigen::Index(s.points.size()), 3);
  for(std::size_t i = 0; i < s.points.size(); ++i) X.row(Eigen::Index(i)) = s.points[i].transpose();
  return X;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A copy of `s` with independent Gaussian noise of standard deviation
/// `sigma` on every coordinate, from `std::mt19937(seed)`: z, y, x of each
/// vertex in turn, in a fixed order so the result is the same with every
/// compiler (this order reproduces the noisy inputs of the measurements in
/// the manual).
template <class = void>
inline Triangle_soup with_gaussian_noise(Triangle_soup s, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  for(Eigen::Vector3d& p : s.points)
    for(int k = 2; k >= 0; --k) p[k] += g(rng);
  return s;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A copy of `s` with each vertex moved along its unit normal (the
/// area-weighted mean of its faces' normals) by independent Gaussian noise
/// of standard deviation `sigma`, from `std::mt19937(seed)`, vertex by
/// vertex in order: the noise of scanned surfaces, which moves points
/// across the surface rather than along it. A vertex on no face, or whose
/// faces' normals cancel, is not moved. Throws `Invalid_input` if `sigma`
/// is negative or not finite.
template <class = void>
inline Triangle_soup with_normal_noise(Triangle_soup s, double sigma, unsigned seed)
{
  if(!(sigma >= 0.0 && std::isfinite(sigma)))
    throw Invalid_input("with_normal_noise: sigma must be non-negative and finite");
  std::vector<Eigen::Vector3d> normal(s.points.size(), Eigen::Vector3d::Zero());
  for(const Triangle& t : s.triangles)
  {
    const Eigen::Vector3d& a = s.points[std::size_t(t[0])];
    const Eigen::Vector3d n = (s.points[std::size_t(t[1])] - a).cross(s.points[std::size_t(t[2])] - a);
    for(int c = 0; c < 3; ++c) normal[std::size_t(t[c])] += n;
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  for(std::size_t i = 0; i < s.points.size(); ++i)
  {
    const double d = g(rng);
    const double l = normal[i].norm();
    if(l > 0.0) s.points[i] += d * normal[i] / l;
  }
  return s;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A copy of `s` bent in the xz-plane: the segment `0 <= z <= length` of
/// the z axis becomes a circular arc of the same length turning by `angle`
/// radians toward +x; each point keeps its offset from the axis in the
/// arc's moving frame (the shape is bent, not stretched, along the axis).
template <class = void>
inline Triangle_soup bent_copy(const Triangle_soup& s, double angle, double length)
{
  if(!(length > 0.0)) throw Invalid_input("bent_copy: length must be positive");
  Triangle_soup out = s;
  if(angle == 0.0) return out;
  const double rho = length / angle;
  for(Eigen::Vector3d& p : out.points)
  {
    const double phi = angle * p.z() / length;
    const double r = rho - p.x();
    p = Eigen::Vector3d(rho - r * std::cos(phi), p.y(), r * std::sin(phi));
  }
  return out;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A copy of `s` whose part `z0 <= z <= z1` is bent in the xz-plane onto a
/// circular arc of length `z1 - z0` turning by `angle` radians toward +x
/// (as `bent_copy(s, angle, z1 - z0)` shifted by `z0`); the part below `z0`
/// stays, the part above `z1` moves rigidly with the arc's end. The
/// analytic solution of a tube bent by its end with its base held.
template <class = void>
inline Triangle_soup bent_copy(const Triangle_soup& s, double angle, double z0, double z1)
{
  if(!(z1 > z0)) throw Invalid_input("bent_copy: z1 must be above z0");
  Triangle_soup out = s;
  if(angle == 0.0) return out;
  const double rho = (z1 - z0) / angle;
  for(Eigen::Vector3d& p : out.points)
  {
    const double z = std::min(std::max(p.z(), z0), z1), beyond = p.z() - z;
    if(p.z() < z0) continue;
    const double phi = angle * (z - z0) / (z1 - z0), r = rho - p.x();
    // the arc point, then the part beyond z1 along the end's tangent
    p = Eigen::Vector3d(rho - r * std::cos(phi) + beyond * std::sin(phi), p.y(),
                        z0 + r * std::sin(phi) + beyond * std::cos(phi));
  }
  return out;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A copy of `s` twisted about the z axis: a point at height z turns by
/// `angle * z / length` radians (counter-clockwise seen from +z).
template <class = void>
inline Triangle_soup twisted_copy(const Triangle_soup& s, double angle, double length)
{
  if(!(length > 0.0)) throw Invalid_input("twisted_copy: length must be positive");
  Triangle_soup out = s;
  for(Eigen::Vector3d& p : out.points)
  {
    const double a = angle * p.z() / length;
    p = Eigen::Vector3d(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y(), p.z());
  }
  return out;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// The faces of `s` whose centroid passes `keep(const Eigen::Vector3d&)`,
/// with the vertices they use (renumbered in order of first use). Cutting a
/// mesh this way gives the jagged borders merging must handle.
template <class Predicate>
Triangle_soup select_faces(const Triangle_soup& s, const Predicate& keep)
{
  Triangle_soup out;
  std::vector<int> id(s.points.size(), -1);
  for(const Triangle& t : s.triangles)
  {
    const Eigen::Vector3d c =
      (s.points[std::size_t(t[0])] + s.points[std::size_t(t[1])] + s.points[std::size_t(t[2])]) / 3.0;
    if(!keep(c)) continue;
    Triangle u;
    for(int k = 0; k < 3; ++k)
    {
      int& i = id[std::size_t(t[k])];
      if(i < 0)
      {
        i = int(out.points.size());
        out.points.push_back(s.points[std::size_t(t[k])]);
      }
      u[k] = i;
    }
    out.triangles.push_back(u);
  }
  return out;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// The height field `z = height(x, y)` over `[-half_width, half_width]^2`,
/// `n` by `n` squares split in two, normals up (`(n + 1)^2` vertices, row by row).
template <class HeightFunction>
Triangle_soup make_height_field(int n, double half_width, const HeightFunction& height)
{
  if(n < 1) throw Invalid_input("make_height_field: n must be at least 1");
  Triangle_soup s;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      const double x = -half_width + 2.0 * half_width * i / n, y = -half_width + 2.0 * half_width * j / n;
      s.points.emplace_back(x, y, height(x, y));
    }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      s.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return s;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// A tube along +z of radius `radius` from `z0` to `z0 + length`, open at
/// the bottom, and at the top closed by a fan around a centre vertex (the
/// last vertex) when `cap_top`; outward normals. Ring `r` (0 .. n_along) has
/// vertices `r * n_around ..`.
template <class = void>
inline Triangle_soup make_open_tube(int n_around, int n_along, double radius, double z0, double length,
                                    bool cap_top = true)
{
  if(n_around < 3 || n_along < 1) throw Invalid_input("make_open_tube: n_around >= 3 and n_along >= 1 required");
  Triangle_soup s;
  for(int i = 0; i <= n_along; ++i)
    for(int k = 0; k < n_around; ++k)
    {
      const double a = 2.0 * M_PI * k / n_around;
      s.points.emplace_back(radius * std::cos(a), radius * std::sin(a), z0 + length * i / n_along);
    }
  auto id = [n_around](int i, int k) { return i * n_around + (k % n_around); };
  for(int i = 0; i < n_along; ++i)
    for(int k = 0; k < n_around; ++k)
    {
      s.triangles.push_back({{id(i, k), id(i, k + 1), id(i + 1, k + 1)}});
      s.triangles.push_back({{id(i, k), id(i + 1, k + 1), id(i + 1, k)}});
    }
  if(cap_top)
  {
    const int top = int(s.points.size());
    s.points.emplace_back(0.0, 0.0, z0 + length);
    for(int k = 0; k < n_around; ++k) s.triangles.push_back({{id(n_along, k), id(n_along, k + 1), top}});
  }
  return s;
}

/// \ingroup PkgPoissonMeshEditingGenerators
/// Fills the empty `FaceGraph` `tm` with the soup; vertex `i` of the soup
/// is the `i`-th vertex created. Throws `Invalid_input` if `tm` is not
/// empty or a triangle cannot be added (non-manifold soup).
template <class TriangleMesh>
void soup_to_mesh(const Triangle_soup& soup, TriangleMesh& tm)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  if(num_vertices(tm) != 0) throw Invalid_input("soup_to_mesh: the output mesh is not empty");
  auto vpm = vertex_point_map_of(tm);
  const auto construct = point_construction_of<decltype(vpm)>();
  std::vector<vertex_descriptor> vs;
  vs.reserve(soup.points.size());
  for(const Eigen::Vector3d& p : soup.points)
  {
    vertex_descriptor v = add_vertex(tm);
    put(vpm, v, construct(p.x(), p.y(), p.z()));
    vs.push_back(v);
  }
  for(std::size_t f = 0; f < soup.triangles.size(); ++f)
  {
    const Triangle& t = soup.triangles[f];
    std::vector<vertex_descriptor> corners{vs[std::size_t(t[0])], vs[std::size_t(t[1])], vs[std::size_t(t[2])]};
    if(CGAL::Euler::add_face(corners, tm) == boost::graph_traits<TriangleMesh>::null_face())
      throw Invalid_input("soup_to_mesh: triangle " + std::to_string(f) + " cannot be added");
  }
}

} // namespace Poisson_mesh_editing

#endif // PME_SHAPE_GENERATORS_H
