// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_INTERNAL_INDEXED_MESH_H
#define PME_INTERNAL_INDEXED_MESH_H

// The one place where a CGAL FaceGraph is turned into index arrays. Every
// algorithm reads its meshes through this, so the numerical engine works on
// plain arrays and stays independent of the mesh type.

#include <Poisson_mesh_editing/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingEngine
/// Vertex positions, one row per vertex index, columns x, y, z.
using Point_matrix = Eigen::Matrix<double, Eigen::Dynamic, 3>;

/// \ingroup PkgPoissonMeshEditingEngine
/// A triangle as three vertex indices, in the face's orientation.
using Triangle = std::array<int, 3>;

namespace internal {

// Rotates a triangle so that its smallest index comes first, keeping the
// orientation. Two meshes that list the same oriented triangle from different
// starting halfedges then agree corner by corner.
inline Triangle canonical_triangle(Triangle t)
{
  const int m = int(std::min_element(t.begin(), t.end()) - t.begin());
  std::rotate(t.begin(), t.begin() + m, t.end());
  return t;
}

// The neighbours of every vertex through the triangles, sorted.
inline std::vector<std::vector<int>> vertex_rings(std::size_t n, const std::vector<Triangle>& F)
{
  std::vector<std::vector<int>> ring(n);
  for(const Triangle& t : F)
    for(int c = 0; c < 3; ++c)
    {
      ring[std::size_t(t[c])].push_back(t[(c + 1) % 3]);
      ring[std::size_t(t[c])].push_back(t[(c + 2) % 3]);
    }
  for(std::vector<int>& r : ring)
  {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  return ring;
}

template <class TriangleMesh>
class Indexed_mesh
{
  using GT = boost::graph_traits<TriangleMesh>;

public:
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;

  // `what` names the mesh in error messages ("source", "target", ...).
  template <class NamedParameters>
  Indexed_mesh(const TriangleMesh& tm, const NamedParameters& np, const std::string& what = "mesh")
    : name_(what)
  {
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    auto fim = CGAL::get_initialized_face_index_map(tm, np);

    const std::size_t nv = std::size_t(num_vertices(tm));
    const std::size_t nf = std::size_t(num_faces(tm));
    vertices_.assign(nv, vertex_descriptor());
    std::vector<char> seen(nv, 0);
    for(vertex_descriptor v : CGAL::make_range(vertices(tm)))
    {
      const std::size_t i = std::size_t(get(vim, v));
      if(i >= nv || seen[i])
        throw Invalid_input(name_ + ": the vertex index map is not a bijection onto [0, " +
                            std::to_string(nv) + ") (index " + std::to_string(i) + ")");
      seen[i] = 1;
      vertices_[i] = v;
    }

    faces_.assign(nf, Triangle{{-1, -1, -1}});
    face_descriptors_.assign(nf, face_descriptor());
    std::vector<char> fseen(nf, 0);
    for(face_descriptor f : CGAL::make_range(faces(tm)))
    {
      const std::size_t fi = std::size_t(get(fim, f));
      if(fi >= nf || fseen[fi])
        throw Invalid_input(name_ + ": the face index map is not a bijection onto [0, " +
                            std::to_string(nf) + ") (index " + std::to_string(fi) + ")");
      fseen[fi] = 1;
      Triangle t;
      int k = 0;
      for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      {
        if(k < 3) t[k] = int(get(vim, v));
        ++k;
      }
      if(k != 3)
        throw Invalid_input(name_ + ": face " + std::to_string(fi) + " has " + std::to_string(k) +
                            " vertices; only triangle meshes are supported");
      faces_[fi] = canonical_triangle(t);
      face_descriptors_[fi] = f;
    }
  }

  const std::string& name() const { return name_; }
  std::size_t number_of_vertices() const { return vertices_.size(); }
  std::size_t number_of_faces() const { return faces_.size(); }
  const std::vector<Triangle>& triangles() const { return faces_; }
  const std::vector<vertex_descriptor>& vertex_list() const { return vertices_; }
  vertex_descriptor vertex(std::size_t i) const { return vertices_[i]; }
  face_descriptor face(std::size_t i) const { return face_descriptors_[i]; }

  // Reads the positions through `vpm`; a non-finite coordinate is an error
  // naming the vertex.
  template <class VertexPointMap>
  Point_matrix read_points(const VertexPointMap& vpm) const
  {
    Point_matrix X(Eigen::Index(vertices_.size()), 3);
    for(std::size_t i = 0; i < vertices_.size(); ++i)
    {
      const auto& p = get(vpm, vertices_[i]);
      X(Eigen::Index(i), 0) = CGAL::to_double(p.x());
      X(Eigen::Index(i), 1) = CGAL::to_double(p.y());
      X(Eigen::Index(i), 2) = CGAL::to_double(p.z());
      if(!X.row(Eigen::Index(i)).allFinite())
        throw Invalid_input(name_ + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
    return X;
  }

  // Writes rows of X through `vpm`. Call only after every check has passed.
  template <class VertexPointMap>
  void write_points(const Point_matrix& X, VertexPointMap vpm) const
  {
    using Point = typename boost::property_traits<VertexPointMap>::value_type;
    for(std::size_t i = 0; i < vertices_.size(); ++i)
      put(vpm, vertices_[i],
          Point(X(Eigen::Index(i), 0), X(Eigen::Index(i), 1), X(Eigen::Index(i), 2)));
  }

  // Reads a boolean vertex property map into a vector indexed by vertex index.
  template <class VertexBoolMap>
  std::vector<bool> read_vertex_flags(const VertexBoolMap& m) const
  {
    std::vector<bool> flags(vertices_.size());
    for(std::size_t i = 0; i < vertices_.size(); ++i)
      flags[i] = bool(get(m, vertices_[i]));
    return flags;
  }

private:
  std::string name_;
  std::vector<vertex_descriptor> vertices_;
  std::vector<Triangle> faces_;
  std::vector<face_descriptor> face_descriptors_;
};

} // namespace internal
} // namespace Poisson_mesh_editing

#endif // PME_INTERNAL_INDEXED_MESH_H
