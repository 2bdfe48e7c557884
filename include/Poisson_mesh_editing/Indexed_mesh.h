// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INDEXED_MESH_H
#define PME_INDEXED_MESH_H

/// \file Indexed_mesh.h
/// The one place where a CGAL `FaceGraph` becomes index arrays, and back.

// Every algorithm reads its meshes through this, so the numerical cores work
// on plain arrays and know no mesh type.

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/internal/base/memory.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingEngine
/// Rotates a triangle so that its smallest index comes first, keeping the
/// orientation. Two meshes that list the same oriented triangle from
/// different starting halfedges then agree corner by corner.
template <class = void>
inline Triangle canonical_triangle(Triangle t)
{
  const int m = int(std::min_element(t.begin(), t.end()) - t.begin());
  std::rotate(t.begin(), t.begin() + m, t.end());
  return t;
}

namespace internal {

// A position in double precision: the value type of the point map below.
struct Double_point
{
  Double_point() = default;
  Double_point(double x, double y, double z) : c{x, y, z} {}
  double x() const { return c[0]; }
  double y() const { return c[1]; }
  double z() const { return c[2]; }
  double c[3] = {0.0, 0.0, 0.0};
};

// Whether `Mesh` stores its points as a 3-vector of doubles behind
// `point(v)` / `set_point(v, p)` (an OpenMesh with `Vec3d` points): CGAL's
// OpenMesh point map would cast them to float in `put`.
template <class Mesh, class = void>
struct Has_double_point_storage : std::false_type {};
template <class Mesh>
struct Has_double_point_storage<
  Mesh, std::void_t<typename Mesh::Point::value_type, decltype(Mesh::Point::size()),
                    decltype(std::declval<Mesh&>().set_point(
                      std::declval<typename boost::graph_traits<Mesh>::vertex_descriptor>(),
                      std::declval<const typename Mesh::Point&>())),
                    decltype(std::declval<const Mesh&>().point(
                      std::declval<typename boost::graph_traits<Mesh>::vertex_descriptor>())[2])>>
  : std::bool_constant<std::is_same<typename Mesh::Point::value_type, double>::value &&
                       Mesh::Point::size() == 3>
{};

// Reads and writes such a mesh's points at double precision.
template <class Mesh, class MeshPointer>
struct Double_point_storage_map
{
  using key_type = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using value_type = Double_point;
  using reference = Double_point;
  using category = std::conditional_t<std::is_const<std::remove_pointer_t<MeshPointer>>::value,
                                      boost::readable_property_map_tag, boost::read_write_property_map_tag>;
  MeshPointer mesh = nullptr;
  friend Double_point get(const Double_point_storage_map& m, key_type v)
  {
    const auto& p = m.mesh->point(v);
    return Double_point(p[0], p[1], p[2]);
  }
  // Any point with x(), y(), z() is written: `Double_point`, or the
  // `Point_3` of a `geom_traits` given beside this default map.
  template <class Point>
  friend void put(const Double_point_storage_map& m, key_type v, const Point& p)
  {
    m.mesh->set_point(v, typename Mesh::Point(double(p.x()), double(p.y()), double(p.z())));
  }
};

template <class Mesh>
auto default_point_map(Mesh& tm)
{
  if constexpr(Has_double_point_storage<Mesh>::value) return Double_point_storage_map<Mesh, Mesh*>{&tm};
  else return CGAL::get_property_map(CGAL::vertex_point, tm);
}
template <class Mesh>
auto default_const_point_map(const Mesh& tm)
{
  if constexpr(Has_double_point_storage<Mesh>::value) return Double_point_storage_map<Mesh, const Mesh*>{&tm};
  else return CGAL::get_const_property_map(CGAL::vertex_point, tm);
}

// Builds points of type Point from three doubles: Point(x, y, z), the
// default when no `geom_traits` is given.
template <class Point>
struct Construct_point_by_constructor
{
  Point operator()(double x, double y, double z) const { return Point(x, y, z); }
};
template <class Point>
struct Point_constructor_traits
{
  Construct_point_by_constructor<Point> construct_point_3_object() const { return {}; }
};

} // namespace internal

/// \ingroup PkgPoissonMeshEditingEngine
/// A triangle `FaceGraph` read as index arrays: its vertices and faces
/// numbered `0 .. n - 1`, the triangles as index triples, and the way back
/// from an index to a descriptor and from a descriptor to an index.
///
/// The numbering is the one of the named parameters `vertex_index_map` and
/// `face_index_map` when they are given (each must then be a bijection onto
/// `[0, n)`). Otherwise it is CGAL's initialized index map made dense: a
/// `CGAL::Surface_mesh` with removed elements that were not collected
/// (the state after Euler operations) is numbered as its live elements in
/// index order, so every algorithm gives the result of the collected mesh.
///
/// \tparam TriangleMesh a model of `FaceGraph`
template <class TriangleMesh>
class Indexed_mesh
{
  using GT = boost::graph_traits<TriangleMesh>;

public:
  /// The mesh's vertex type.
  using vertex_descriptor = typename GT::vertex_descriptor;
  /// The mesh's face type.
  using face_descriptor = typename GT::face_descriptor;

  /// Reads the connectivity of `tm`; `what` names the mesh in error
  /// messages ("source", "target", ...). Named parameters:
  /// `vertex_index_map`, `face_index_map`.
  /// \throws Invalid_input on a face that is not a triangle, or a given
  ///   index map that is not a bijection
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Indexed_mesh(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values(),
                        const std::string& what = "mesh")
    : name_(what)
  {
    using CGAL::parameters::is_default_parameter;
    // A given map is read as it is and checked below, in every build type
    // (CGAL's get_initialized_*_index_map would assert on a bad one in
    // debug builds only); without one, CGAL's initialized map.
    constexpr bool given_vim = !is_default_parameter<NamedParameters, CGAL::internal_np::vertex_index_t>::value;
    constexpr bool given_fim = !is_default_parameter<NamedParameters, CGAL::internal_np::face_index_t>::value;
    namespace np_tags = CGAL::internal_np;
    if constexpr(given_vim) raw_vertex_ = raw_index<vertex_descriptor>(CGAL::parameters::get_parameter(np, np_tags::vertex_index));
    else raw_vertex_ = raw_index<vertex_descriptor>(CGAL::get_initialized_vertex_index_map(tm));
    if constexpr(given_fim) raw_face_ = raw_index<face_descriptor>(CGAL::parameters::get_parameter(np, np_tags::face_index));
    else raw_face_ = raw_index<face_descriptor>(CGAL::get_initialized_face_index_map(tm));

    internal::reserve_large(vertices_, std::size_t(num_vertices(tm)));
    for(vertex_descriptor v : CGAL::make_range(vertices(tm))) vertices_.push_back(v);
    number(vertices_, raw_vertex_, vertex_dense_, given_vim, "vertex");
    std::vector<face_descriptor> fd;
    internal::reserve_large(fd, std::size_t(num_faces(tm)));
    for(face_descriptor f : CGAL::make_range(faces(tm))) fd.push_back(f);
    number(fd, raw_face_, face_dense_, given_fim, "face");
    face_descriptors_ = std::move(fd);

    internal::assign_large(faces_, face_descriptors_.size(), Triangle{{-1, -1, -1}});
    for(std::size_t fi = 0; fi < face_descriptors_.size(); ++fi)
    {
      Triangle t{{-1, -1, -1}};
      int k = 0;
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(face_descriptors_[fi], tm), tm))
      {
        if(k < 3) t[std::size_t(k)] = int(index(v));
        ++k;
      }
      if(k != 3)
        throw Invalid_input(name_ + ": face " + std::to_string(fi) + " has " + std::to_string(k) +
                            " vertices; only triangle meshes are supported");
      faces_[fi] = canonical_triangle(t);
    }
  }

  /// The name given at construction.
  const std::string& name() const { return name_; }
  /// Number of vertices (live ones only).
  std::size_t number_of_vertices() const { return vertices_.size(); }
  /// Number of faces (live ones only).
  std::size_t number_of_faces() const { return faces_.size(); }
  /// The triangles, by face index.
  const std::vector<Triangle>& triangles() const { return faces_; }
  /// The vertex descriptors, by vertex index.
  const std::vector<vertex_descriptor>& vertex_list() const { return vertices_; }
  /// The vertex of index `i`.
  vertex_descriptor vertex(std::size_t i) const { return vertices_.at(i); }
  /// The face of index `i`.
  face_descriptor face(std::size_t i) const { return face_descriptors_.at(i); }

  /// The index of vertex `v`. \throws Invalid_input if `v` is not a live
  /// vertex of the mesh
  std::size_t index(vertex_descriptor v) const { return dense(raw_vertex_(v), vertex_dense_, vertices_.size(), "vertex"); }
  /// The index of face `f`. \throws Invalid_input if `f` is not a live face of the mesh
  std::size_t face_index(face_descriptor f) const
  {
    return dense(raw_face_(f), face_dense_, faces_.size(), "face");
  }

  /// Reads the positions through `vpm`, one row per vertex index.
  /// \throws Invalid_input naming the vertex on a non-finite coordinate or
  ///         one beyond `max_coordinate_magnitude`, or if the mesh spans
  ///         less than `min_mesh_extent` (see `check_coordinates()`)
  template <class VertexPointMap>
  Point_matrix read_points(const VertexPointMap& vpm) const
  {
    Point_matrix X;
    internal::resize_large(X, Eigen::Index(vertices_.size()), 3);
    for(std::size_t i = 0; i < vertices_.size(); ++i)
    {
      const auto& p = get(vpm, vertices_[i]);
      X(Eigen::Index(i), 0) = CGAL::to_double(p.x());
      X(Eigen::Index(i), 1) = CGAL::to_double(p.y());
      X(Eigen::Index(i), 2) = CGAL::to_double(p.z());
    }
    check_coordinates(X, name_);
    return X;
  }

  /// Writes the rows of `X` through `vpm` (call only once every check has
  /// passed), each point built by `construct(x, y, z)` (default: the map's
  /// value type's constructor; see `point_construction_of()`).
  template <class VertexPointMap,
            class Construct = internal::Construct_point_by_constructor<
              typename boost::property_traits<VertexPointMap>::value_type>>
  void write_points(const Point_matrix& X, VertexPointMap vpm, const Construct& construct = Construct()) const
  {
    for(std::size_t i = 0; i < vertices_.size(); ++i)
      put(vpm, vertices_[i], construct(X(Eigen::Index(i), 0), X(Eigen::Index(i), 1), X(Eigen::Index(i), 2)));
  }

  /// Reads a boolean vertex property map into a vector indexed by vertex index.
  template <class VertexBoolMap>
  std::vector<bool> read_vertex_flags(const VertexBoolMap& m) const
  {
    std::vector<bool> flags(vertices_.size());
    for(std::size_t i = 0; i < vertices_.size(); ++i) flags[i] = bool(get(m, vertices_[i]));
    return flags;
  }

private:
  // An index map as the raw index of each element.
  template <class Descriptor, class IndexMap>
  static std::function<std::size_t(Descriptor)> raw_index(IndexMap map)
  {
    return [map](Descriptor d) { return std::size_t(get(map, d)); };
  }

  static constexpr int absent = -1;

  // Orders `elements` by index. Given maps must be bijections onto [0, n);
  // CGAL's own may leave gaps (removed elements), which are closed up.
  template <class Descriptor>
  void number(std::vector<Descriptor>& elements, const std::function<std::size_t(Descriptor)>& raw,
              std::vector<int>& dense_of_raw, bool given, const char* what) const
  {
    const std::size_t n = elements.size();
    std::vector<std::pair<std::size_t, Descriptor>> by_raw;
    internal::reserve_large(by_raw, n);
    for(const Descriptor& d : elements) by_raw.emplace_back(raw(d), d);
    std::sort(by_raw.begin(), by_raw.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    bool identity = true;
    for(std::size_t i = 0; i < n; ++i)
    {
      if(i > 0 && by_raw[i].first == by_raw[i - 1].first)
        throw Invalid_input(name_ + ": the " + what + " index map gives index " + std::to_string(by_raw[i].first) +
                            " twice");
      if(by_raw[i].first != i)
      {
        if(given)
          throw Invalid_input(name_ + ": the " + what + " index map is not a bijection onto [0, " + std::to_string(n) +
                              "): no " + what + " has index " + std::to_string(i) + " (one has " +
                              std::to_string(by_raw.back().first) + ")");
        identity = false;
      }
      elements[i] = by_raw[i].second;
    }
    dense_of_raw.clear();
    if(!identity)
    {
      dense_of_raw.assign(n == 0 ? 0 : by_raw.back().first + 1, absent);
      for(std::size_t i = 0; i < n; ++i) dense_of_raw[by_raw[i].first] = int(i);
    }
  }

  std::size_t dense(std::size_t raw, const std::vector<int>& dense_of_raw, std::size_t n, const char* what) const
  {
    const std::size_t slots = dense_of_raw.empty() ? n : dense_of_raw.size();
    if(raw >= slots)
      throw Invalid_input(name_ + ": " + what + " index " + std::to_string(raw) + " is out of range (" +
                          std::to_string(n) + " " + what + "s)");
    if(dense_of_raw.empty()) return raw;
    if(dense_of_raw[raw] == absent)
      throw Invalid_input(name_ + ": " + what + " index " + std::to_string(raw) +
                          " is not a " + what + " of the mesh (a removed element)");
    return std::size_t(dense_of_raw[raw]);
  }

  std::string name_;
  std::function<std::size_t(vertex_descriptor)> raw_vertex_;
  std::function<std::size_t(face_descriptor)> raw_face_;
  std::vector<vertex_descriptor> vertices_;
  std::vector<face_descriptor> face_descriptors_;
  std::vector<Triangle> faces_;
  std::vector<int> vertex_dense_, face_dense_;
};


/// \ingroup PkgPoissonMeshEditingEngine
/// The vertex point map an algorithm reads and writes: `np`'s
/// `vertex_point_map`, else the mesh's own. For a mesh that stores its
/// points as doubles behind `point(v)` / `set_point(v, p)` (an OpenMesh
/// with `Vec3d` points) the mesh's own map is read and written at double
/// precision (CGAL's OpenMesh map casts to float when it writes).
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto vertex_point_map_of(TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                            internal::default_point_map(tm));
}

/// \ingroup PkgPoissonMeshEditingEngine
/// `vertex_point_map_of()` for reading only.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto const_vertex_point_map_of(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                            internal::default_const_point_map(tm));
}

/// \ingroup PkgPoissonMeshEditingEngine
/// The functor that builds the points an algorithm writes through the
/// point map `VertexPointMap`: `np`'s `geom_traits`' `construct_point_3_object()`
/// if given, else `Point(x, y, z)` of the map's value type.
template <class VertexPointMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
auto point_construction_of(const NamedParameters& np = CGAL::parameters::default_values())
{
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  using Traits = typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t, NamedParameters,
                                                                    internal::Point_constructor_traits<Point>>::type;
  return CGAL::parameters::choose_parameter<Traits>(CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits))
    .construct_point_3_object();
}

/// \ingroup PkgPoissonMeshEditingEngine
/// Reads any triangle `FaceGraph` into index arrays through the named
/// parameters `vertex_point_map`, `vertex_index_map`, `face_index_map`
/// (numbering as `Indexed_mesh`).
/// \throws Invalid_input on a non-triangle face or a non-finite coordinate
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Indexed_shape read_indexed_mesh(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Indexed_mesh<TriangleMesh> im(tm, np);
  return Indexed_shape{im.read_points(const_vertex_point_map_of(tm, np)), im.triangles()};
}

} // namespace Poisson_mesh_editing

#endif // PME_INDEXED_MESH_H
