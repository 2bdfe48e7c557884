// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_PREPARE_MESH_H
#define PME_PREPARE_MESH_H

/// \file prepare_mesh.h
/// Repairs a mesh file's polygons into a triangle mesh the algorithms take,
/// with CGAL's repair functions, carrying the file's attributes along and
/// keeping what is needed to write the result back in the file's own
/// connectivity.

#include <Poisson_mesh_editing/IO/mesh_file.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingIO
/// Which repairs `prepare_mesh()` may make (all on by default). Each keeps
/// the geometry: points are merged only where they coincide exactly, faces
/// removed only where they repeat a vertex (they have no area), a face
/// turned only to agree with its neighbours, a vertex split only where its
/// faces form several fans, a polygon cut into triangles in its own place.
struct Mesh_preparation_settings
{
  /// Merge border points at exactly the same position: a triangle soup
  /// (STL, or a file with a vertex per corner; every edge of a soup is a
  /// border edge) becomes a mesh, a seam cut for texturing is closed.
  /// Coincident points inside the surface are left apart (a mesh that
  /// touches itself keeps its connectivity), which CGAL's
  /// `merge_duplicate_points_in_polygon_soup()` would weld.
  bool merge_duplicate_points = true;
  /// Drop a corner that repeats the vertex before it, and a face left with
  /// fewer than three vertices (a face with no area, which no mesh has).
  bool remove_degenerate_faces = true;
  /// Orient the faces consistently and split vertices and edges where the
  /// faces form several fans (CGAL's `orient_polygon_soup()`): in each
  /// connected part, the faces that disagree with the majority are turned.
  bool orient = true;
  /// Cut polygons of four or more corners into triangles (CGAL's
  /// `triangulate_faces()`, a constrained Delaunay triangulation of each in
  /// its plane).
  bool triangulate = true;
};

/// \ingroup PkgPoissonMeshEditingIO
/// What `prepare_mesh()` did, with a line for each repair (`lines()`).
struct Mesh_preparation_report
{
  std::size_t input_vertices = 0;       ///< vertices of the file
  std::size_t input_faces = 0;          ///< polygons of the file
  std::size_t merged_points = 0;        ///< points merged into a coincident one
  std::size_t dropped_corners = 0;      ///< corners that repeated their predecessor's vertex
  std::size_t removed_faces = 0;        ///< faces left with fewer than three vertices
  std::size_t reversed_faces = 0;       ///< faces turned to agree with their neighbours
  std::size_t split_vertices = 0;       ///< vertices whose faces formed several fans (or met at a non-manifold edge)
  std::size_t added_vertices = 0;       ///< copies made by the splits
  std::size_t triangulated_faces = 0;   ///< polygons of four or more corners cut into triangles
  std::size_t triangles = 0;            ///< triangles of the prepared mesh
  std::size_t unused_vertices = 0;      ///< vertices on no face (kept in the file as they are, not in the mesh)

  /// Whether anything was repaired.
  bool changed() const
  {
    return merged_points + dropped_corners + removed_faces + reversed_faces + split_vertices + triangulated_faces > 0;
  }
  /// One line per repair made, as the tools print them after "repaired: ".
  std::vector<std::string> lines() const
  {
    std::vector<std::string> out;
    auto plural = [](std::size_t n, const char* one, const char* many) {
      return std::to_string(n) + " " + (n == 1 ? one : many);
    };
    if(merged_points > 0)
      out.push_back("welded " + plural(input_vertices, "point", "points") + " into " +
                    plural(input_vertices - merged_points, "vertex", "vertices") +
                    " (coincident points merged; the file written keeps its own)");
    if(dropped_corners > 0) out.push_back("dropped " + plural(dropped_corners, "repeated corner", "repeated corners"));
    if(removed_faces > 0)
      out.push_back("removed " + plural(removed_faces, "degenerate face", "degenerate faces") +
                    " (fewer than three distinct vertices)");
    if(reversed_faces > 0)
      out.push_back("turned " + plural(reversed_faces, "face", "faces") + " to agree with their neighbours");
    if(split_vertices > 0)
      out.push_back("split " + plural(split_vertices, "non-manifold vertex", "non-manifold vertices") + " into " +
                    std::to_string(split_vertices + added_vertices) +
                    " (their fans joined again in the file written)");
    if(triangulated_faces > 0)
      out.push_back("triangulated " + plural(triangulated_faces, "polygon", "polygons") + " into " +
                    plural(triangles - (input_faces - removed_faces - triangulated_faces), "triangle", "triangles") +
                    " (the polygons kept in the file written)");
    return out;
  }
};

/// \ingroup PkgPoissonMeshEditingIO
/// A mesh file prepared for the algorithms: `mesh`, the triangle mesh they
/// work on (vertex `v` of it is vertex `vertex_of[v]` of `file`), and
/// `file`, the repaired file in the vertices of the file read (degenerate
/// faces removed, faces oriented, but polygons, coincident points and
/// non-manifold vertices as they were) with all its attributes, into which
/// a result is written back (`written()`): a vertex of the file keeps its
/// own texture coordinates, colour and properties even where the mesh
/// merged it with a coincident one (a texture seam, a triangle soup).
struct Prepared_mesh
{
  Indexed_shape mesh;                  ///< the triangle mesh the algorithms work on
  std::vector<int> vertex_of;          ///< per vertex of `mesh`, its vertex of `file` (the first of the points it merged)
  std::vector<int> merged_vertex_of;   ///< per vertex of `file`, the first vertex at its position (itself if not merged)
  /// Per triangle of `mesh`, its polygon of `file` and the corner of that
  /// polygon at each of its three corners.
  std::vector<std::array<int, 4>> triangle_origin;
  Mesh_file file;                      ///< the repaired file, in its own connectivity
  Mesh_preparation_report report;      ///< what was repaired

  /// `file` with its positions replaced by those of `X` (one row per vertex
  /// of `mesh`): a vertex that was split gets the mean of its copies, and
  /// every point merged with it the same position.
  Mesh_file written(const Point_matrix& X) const
  {
    if(std::size_t(X.rows()) != vertex_of.size())
      throw Invalid_input("prepared mesh: " + std::to_string(X.rows()) + " positions for " +
                          std::to_string(vertex_of.size()) + " vertices");
    Mesh_file out = file;
    Point_matrix sum = Point_matrix::Zero(out.points.rows(), 3);
    std::vector<int> count(out.number_of_vertices(), 0);
    for(std::size_t v = 0; v < vertex_of.size(); ++v)
    {
      sum.row(vertex_of[v]) += X.row(Eigen::Index(v));
      ++count[std::size_t(vertex_of[v])];
    }
    for(std::size_t v = 0; v < count.size(); ++v)
    {
      const std::size_t first = std::size_t(merged_vertex_of[v]);
      if(count[first] > 0) out.points.row(Eigen::Index(v)) = sum.row(Eigen::Index(first)) / double(count[first]);
    }
    return out;
  }
};

namespace internal {

// The orientation's visitor (CGAL copies it: it points to its record).
struct Orientation_record
{
  std::vector<std::size_t> reversed;                    // polygons turned
  std::vector<std::pair<std::size_t, std::size_t>> copies; // (original point, its new copy)
  std::size_t non_manifold_vertices = 0;
};
struct Orientation_visitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  Orientation_record* record;
  explicit Orientation_visitor(Orientation_record* r) : record(r) {}
  void polygon_orientation_reversed(std::size_t p) { record->reversed.push_back(p); }
  void duplicated_vertex(std::size_t v, std::size_t copy) { record->copies.emplace_back(v, copy); }
  void non_manifold_vertex(std::size_t, std::size_t) { ++record->non_manifold_vertices; }
};

// Whether a polygon, seen along its Newell normal, is simple (no two
// edges meet but at their shared corner, a non-zero area): what CGAL's
// triangulation needs of a face (on a self-crossing one it can leave the
// mesh broken).
template <class Point>
bool is_simple_in_its_plane(const std::vector<Point>& q)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const std::size_t m = q.size();
  for(std::size_t k = 0; k < m; ++k)
  {
    const Point& a = q[k];
    const Point& b = q[(k + 1) % m];
    n += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                         (a.x() - b.x()) * (a.y() + b.y()));
  }
  if(!(n.norm() > 0.0)) return false;
  n.normalize();
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<K::Point_2> p;
  p.reserve(m);
  for(const Point& a : q)
  {
    const Eigen::Vector3d x(a.x(), a.y(), a.z());
    p.emplace_back(x.dot(u), x.dot(v));
  }
  for(std::size_t i = 0; i < m; ++i)
  {
    const K::Segment_2 e(p[i], p[(i + 1) % m]);
    if(e.is_degenerate()) return false;
    for(std::size_t j = i + 1; j < m; ++j)
    {
      const bool next = j == i + 1, wraps = i == 0 && j == m - 1;
      const K::Segment_2 f(p[j], p[(j + 1) % m]);
      if(next || wraps)
      {
        // neighbours share one corner: they must not overlap beyond it
        const K::Point_2& shared = next ? p[j] : p[i];
        const K::Point_2& a = next ? p[i] : p[(i + 1) % m];
        const K::Point_2& b = next ? p[(j + 1) % m] : p[j];
        if(CGAL::collinear(a, shared, b) && !CGAL::collinear_are_strictly_ordered_along_line(a, shared, b)) return false;
        continue;
      }
      if(CGAL::do_intersect(e, f)) return false;
    }
  }
  return true;
}

template <class = void>
inline void reverse_polygon(Mesh_file& m, std::size_t f)
{
  const std::uint32_t b = m.face_start[f], e = m.face_start[f + 1];
  std::reverse(m.corners.begin() + b, m.corners.begin() + e);
  if(!m.corner_texcoords.empty()) std::reverse(m.corner_texcoords.begin() + b, m.corner_texcoords.begin() + e);
}

// What keeps `polygons` from being an oriented manifold mesh, in the
// file's numbering (`vertex` per point, `face` per polygon): the first edge
// of more than two faces, edge two faces run the same way, or vertex whose
// faces form several fans.
template <class = void>
inline std::string manifold_fault(const std::vector<std::vector<std::size_t>>& polygons, const std::vector<int>& vertex,
                                  const std::vector<std::size_t>& face)
{
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> edges; // undirected edge -> polygons
  for(std::size_t p = 0; p < polygons.size(); ++p)
    for(std::size_t k = 0; k < polygons[p].size(); ++k)
    {
      const std::size_t a = polygons[p][k], b = polygons[p][(k + 1) % polygons[p].size()];
      edges[std::minmax(a, b)].push_back(p);
    }
  auto edge_name = [&](const std::pair<std::size_t, std::size_t>& e) {
    return "edge " + std::to_string(vertex[e.first]) + "," + std::to_string(vertex[e.second]);
  };
  auto runs_forward = [&](std::size_t p, std::size_t a, std::size_t b) {
    const std::vector<std::size_t>& q = polygons[p];
    for(std::size_t k = 0; k < q.size(); ++k)
      if(q[k] == a && q[(k + 1) % q.size()] == b) return true;
    return false;
  };
  for(const auto& e : edges)
    if(e.second.size() > 2)
      return edge_name(e.first) + " has " + std::to_string(e.second.size()) +
             " faces (a non-manifold edge); splitting repairs it";
  for(const auto& e : edges)
    if(e.second.size() == 2 &&
       runs_forward(e.second[0], e.first.first, e.first.second) == runs_forward(e.second[1], e.first.first, e.first.second))
      return "faces " + std::to_string(face[e.second[0]]) + " and " + std::to_string(face[e.second[1]]) + " run " +
             edge_name(e.first) + " the same way (one is turned against the other); orienting repairs it";
  // fans: around each vertex, its faces joined through the edges at it
  std::vector<std::vector<std::size_t>> around(vertex.size());
  for(std::size_t p = 0; p < polygons.size(); ++p)
    for(std::size_t v : polygons[p]) around[v].push_back(p);
  for(std::size_t v = 0; v < around.size(); ++v)
  {
    const std::vector<std::size_t>& faces = around[v];
    if(faces.size() < 2) continue;
    std::vector<std::size_t> parent(faces.size());
    for(std::size_t k = 0; k < parent.size(); ++k) parent[k] = k;
    auto find = [&](std::size_t k) {
      while(parent[k] != k) k = parent[k] = parent[parent[k]];
      return k;
    };
    std::map<std::size_t, std::size_t> first_at; // the other end of an edge at v -> a face on it
    for(std::size_t k = 0; k < faces.size(); ++k)
    {
      const std::vector<std::size_t>& q = polygons[faces[k]];
      for(std::size_t c = 0; c < q.size(); ++c)
        if(q[c] == v)
          for(std::size_t w : {q[(c + 1) % q.size()], q[(c + q.size() - 1) % q.size()]})
          {
            const auto it = first_at.emplace(w, k).first;
            parent[find(k)] = find(it->second);
          }
    }
    std::size_t fans = 0;
    for(std::size_t k = 0; k < faces.size(); ++k) fans += find(k) == k ? 1 : 0;
    if(fans > 1)
      return "the faces at vertex " + std::to_string(vertex[v]) + " form " + std::to_string(fans) +
             " fans (a non-manifold vertex); splitting repairs it";
  }
  return "the faces do not form an oriented manifold mesh; orienting and splitting repair it";
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingIO
/// Repairs `input` into a triangle mesh, each repair by CGAL's own
/// functions (see `Mesh_preparation_settings`), and returns it with the
/// repaired file in its own connectivity and the report. Attributes follow:
/// a merged point keeps the first one's, a face keeps its corners' texture
/// coordinates and its style, a triangle of a polygon its polygon's.
/// Throws `Invalid_input` naming the first polygon that cannot be
/// triangulated, or, with a repair turned off, the first fault that repair
/// would have mended (a face that repeats a vertex, a non-manifold vertex,
/// a polygon of four or more corners).
template <class = void>
inline Prepared_mesh prepare_mesh(Mesh_file input, const Mesh_preparation_settings& settings = Mesh_preparation_settings(),
                                  const std::string& name = "mesh")
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  Prepared_mesh out;
  Mesh_preparation_report& r = out.report;
  r.input_vertices = input.number_of_vertices();
  r.input_faces = input.number_of_faces();
  std::vector<K::Point_3> points;
  points.reserve(input.number_of_vertices());
  for(Eigen::Index i = 0; i < input.points.rows(); ++i)
    points.emplace_back(input.points(i, 0), input.points(i, 1), input.points(i, 2));
  std::vector<std::vector<std::size_t>> polygons(input.number_of_faces());
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::uint32_t k = input.face_start[f]; k < input.face_start[f + 1]; ++k)
      polygons[f].push_back(std::size_t(input.corners[k]));

  // 1. Coincident points on the border merged: a soup's corners (every
  // edge of a soup is a border edge), the two sides of a seam. Points
  // inside the surface are not merged: a valid mesh that touches itself
  // (a bent tube, a morph's frame) keeps its connectivity. Point j of the
  // merged soup stands for vertex file_vertex[j] of the file, the first
  // border point at its position.
  std::vector<int>& first_at = out.merged_vertex_of;
  first_at.resize(points.size());
  for(std::size_t i = 0; i < first_at.size(); ++i) first_at[i] = int(i);
  std::vector<int> file_vertex = first_at;
  {
    std::vector<char> on_border(points.size(), 0);
    {
      std::vector<std::pair<std::size_t, std::size_t>> edges;
      for(const std::vector<std::size_t>& p : polygons)
        for(std::size_t k = 0; k < p.size(); ++k)
          if(p[k] != p[(k + 1) % p.size()]) edges.push_back(std::minmax(p[k], p[(k + 1) % p.size()]));
      std::sort(edges.begin(), edges.end());
      for(std::size_t k = 0; k < edges.size();)
      {
        std::size_t e = k;
        while(e < edges.size() && edges[e] == edges[k]) ++e;
        if(e - k == 1) on_border[edges[k].first] = on_border[edges[k].second] = 1;
        k = e;
      }
    }
    std::vector<std::size_t> order(points.size());
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
    for(std::size_t k = 0; k < order.size();)
    {
      std::size_t e = k;
      while(e < order.size() && points[order[e]] == points[order[k]]) ++e;
      // a run of coincident points, in file order: its first border point
      // takes the others on the border
      long first = -1;
      for(std::size_t j = k; j < e; ++j)
        if(on_border[order[j]])
        {
          if(first < 0) first = long(order[j]);
          else if(settings.merge_duplicate_points) first_at[order[j]] = int(first);
          else
            throw Invalid_input(name + ": vertices " + std::to_string(first) + " and " + std::to_string(order[j]) +
                                " are at the same position on the border (a triangle soup, or a mesh cut along a "
                                "seam); merging coincident points repairs it");
        }
      k = e;
    }
    file_vertex.clear();
    std::vector<std::size_t> number(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
      if(first_at[i] == int(i))
      {
        number[i] = file_vertex.size();
        file_vertex.push_back(int(i));
      }
    r.merged_points = points.size() - file_vertex.size();
    if(r.merged_points > 0)
    {
      std::vector<K::Point_3> kept;
      kept.reserve(file_vertex.size());
      for(int i : file_vertex) kept.push_back(points[std::size_t(i)]);
      points.swap(kept);
      for(std::vector<std::size_t>& p : polygons)
        for(std::size_t& v : p) v = number[std::size_t(first_at[v])];
    }
  }

  // The repaired file: the vertices of the file read, with their attributes.
  Mesh_file& file = out.file;
  file.format = input.format;
  file.had_normals = input.had_normals;
  file.points = std::move(input.points);
  file.vertex_colors = std::move(input.vertex_colors);
  file.vertex_values = std::move(input.vertex_values);
  file.vertex_value_start = std::move(input.vertex_value_start);
  file.texcoords = std::move(input.texcoords);
  file.texcoord_dimension = input.texcoord_dimension;
  file.styles = std::move(input.styles);
  file.material_libraries = std::move(input.material_libraries);
  file.vertex_properties = std::move(input.vertex_properties);
  file.face_properties = std::move(input.face_properties);
  file.comments = std::move(input.comments);

  // 2. Repeated corners dropped, faces with fewer than three vertices removed.
  std::vector<std::size_t> kept_faces;
  {
    std::vector<std::vector<std::size_t>> clean;
    for(std::size_t f = 0; f < polygons.size(); ++f)
    {
      const std::vector<std::size_t>& p = polygons[f];
      std::vector<std::size_t> q, corner_of;
      for(std::size_t k = 0; k < p.size(); ++k)
      {
        const std::size_t previous = p[(k + p.size() - 1) % p.size()];
        if(p[k] == previous && p.size() > 1) continue;
        q.push_back(p[k]);
        corner_of.push_back(k);
      }
      std::vector<std::size_t> sorted = q;
      std::sort(sorted.begin(), sorted.end());
      const bool repeats = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
      if(!settings.remove_degenerate_faces && (q.size() != p.size() || repeats))
        throw Invalid_input(name + ": face " + std::to_string(f) + " names a vertex twice" +
                            (settings.merge_duplicate_points && r.merged_points > 0 ? " (after merging coincident points)" : ""));
      if(q.size() < 3 || repeats)
      {
        ++r.removed_faces;
        continue;
      }
      r.dropped_corners += p.size() - q.size();
      // the face's corners (the file's own vertices) and per-corner attributes
      for(std::size_t k : corner_of) file.corners.push_back(input.corners[input.face_start[f] + k]);
      if(!input.corner_texcoords.empty())
        for(std::size_t k : corner_of) file.corner_texcoords.push_back(input.corner_texcoords[input.face_start[f] + k]);
      file.face_start.push_back(std::uint32_t(file.corners.size()));
      if(!input.face_colors.empty()) file.face_colors.push_back(input.face_colors[f]);
      if(!input.face_styles.empty()) file.face_styles.push_back(input.face_styles[f]);
      if(!input.face_value_start.empty())
      {
        if(file.face_value_start.empty()) file.face_value_start.assign(1, 0);
        file.face_values.insert(file.face_values.end(), input.face_values.begin() + input.face_value_start[f],
                                input.face_values.begin() + input.face_value_start[f + 1]);
        file.face_value_start.push_back(std::uint32_t(file.face_values.size()));
      }
      clean.push_back(std::move(q));
      kept_faces.push_back(f);
    }
    polygons.swap(clean);
  }
  if(polygons.empty()) throw Invalid_input(name + ": no face is left with three distinct vertices");

  // 3. Orientation, and the splits of non-manifold vertices and edges.
  std::vector<int> vertex_of = file_vertex; // per point of the soup, its vertex of the file
  if(settings.orient)
  {
    internal::Orientation_record record;
    PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(internal::Orientation_visitor(&record)));
    std::vector<char> turned(polygons.size(), 0);
    for(std::size_t p : record.reversed) turned[p] ^= 1;
    // In each connected part (through shared edges, now that non-manifold
    // ones are split) the majority's orientation is kept: CGAL orients a
    // part after its first face, which may be the turned one.
    {
      std::vector<std::size_t> parent(polygons.size());
      for(std::size_t p = 0; p < parent.size(); ++p) parent[p] = p;
      auto find = [&](std::size_t p) {
        while(parent[p] != p) p = parent[p] = parent[parent[p]];
        return p;
      };
      std::vector<std::vector<std::size_t>> around(points.size());
      for(std::size_t p = 0; p < polygons.size(); ++p)
        for(std::size_t v : polygons[p]) around[v].push_back(p);
      for(const std::vector<std::size_t>& faces : around)
        for(std::size_t k = 1; k < faces.size(); ++k) parent[find(faces[k])] = find(faces[0]);
      std::vector<std::size_t> size(polygons.size(), 0), flipped(polygons.size(), 0);
      for(std::size_t p = 0; p < polygons.size(); ++p)
      {
        ++size[find(p)];
        flipped[find(p)] += turned[p];
      }
      for(std::size_t p = 0; p < polygons.size(); ++p)
        if(2 * flipped[find(p)] > size[find(p)])
        {
          std::reverse(polygons[p].begin(), polygons[p].end());
          turned[p] ^= 1;
        }
    }
    for(std::size_t p = 0; p < polygons.size(); ++p)
      if(turned[p])
      {
        internal::reverse_polygon(file, p);
        ++r.reversed_faces;
      }
    vertex_of.resize(points.size());
    std::vector<char> split(file.number_of_vertices(), 0);
    for(const auto& c : record.copies) // a copy of a point, or of an earlier copy
    {
      vertex_of[c.second] = vertex_of[c.first];
      split[std::size_t(vertex_of[c.first])] = 1;
      ++r.added_vertices;
    }
    r.split_vertices = std::size_t(std::count(split.begin(), split.end(), char(1)));
    // a split vertex's copies were given some of its polygons: the file's
    // polygons keep the original vertex (the copies are joined on writing)
  }
  else
  {
    if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
      throw Invalid_input(name + ": " + internal::manifold_fault(polygons, file_vertex, kept_faces));
  }

  // 4. Triangles: polygons cut by CGAL's triangulation, through a mesh.
  bool polygons_left = false;
  for(const std::vector<std::size_t>& p : polygons) polygons_left = polygons_left || p.size() > 3;
  if(polygons_left && !settings.triangulate)
  {
    for(std::size_t p = 0; p < polygons.size(); ++p)
      if(polygons[p].size() > 3)
        throw Invalid_input(name + ": face " + std::to_string(kept_faces[p]) + " has " + std::to_string(polygons[p].size()) +
                            " vertices; only triangles are supported without triangulation");
  }
  std::vector<std::array<int, 4>>& origin = out.triangle_origin;
  if(polygons_left)
  {
    // Each polygon cut by CGAL's triangulation in a mesh of its own (in the
    // whole mesh, a diagonal that is already an edge elsewhere would break
    // the halfedge structure).
    using Mesh = CGAL::Surface_mesh<K::Point_3>;
    for(std::size_t p = 0; p < polygons.size(); ++p)
    {
      const std::vector<std::size_t>& corners_of = polygons[p];
      if(corners_of.size() == 3)
      {
        origin.push_back({{int(p), 0, 1, 2}});
        continue;
      }
      ++r.triangulated_faces;
      {
        std::vector<K::Point_3> q;
        for(std::size_t v : corners_of) q.push_back(points[v]);
        if(!internal::is_simple_in_its_plane(q))
          throw Invalid_input(name + ": face " + std::to_string(kept_faces[p]) + " (" + std::to_string(corners_of.size()) +
                              " corners) could not be cut into triangles (seen in its plane, its edges cross or overlap)");
      }
      Mesh m;
      std::vector<Mesh::Vertex_index> corners;
      for(std::size_t v : corners_of) corners.push_back(m.add_vertex(points[v]));
      const Mesh::Face_index f = m.add_face(corners);
      auto refuse = [&](const char* why) {
        return Invalid_input(name + ": face " + std::to_string(kept_faces[p]) + " (" + std::to_string(corners_of.size()) +
                             " corners) could not be cut into triangles (" + why + ")");
      };
      if(f == Mesh::null_face()) throw refuse("its corners do not make a polygon");
      if(!PMP::triangulate_face(f, m)) throw refuse("its corners fold over in its plane");
      const std::size_t first = origin.size();
      for(Mesh::Face_index t : m.faces())
      {
        // Counted with a bound: on some degenerate polygons CGAL's
        // triangulation leaves a face whose halfedges do not cycle back
        // (found by fuzzing), where Surface_mesh::degree() never returns.
        std::size_t degree = 0;
        const Mesh::Halfedge_index h0 = m.halfedge(t);
        Mesh::Halfedge_index h = h0;
        do
        {
          h = m.next(h);
          ++degree;
        } while(h != h0 && degree <= corners_of.size());
        if(degree != 3) throw refuse("its corners fold over in its plane");
        std::array<int, 4> o{{int(p), -1, -1, -1}};
        int c = 0;
        for(Mesh::Vertex_index v : vertices_around_face(m.halfedge(t), m)) o[std::size_t(1 + c++)] = int(v.idx());
        origin.push_back(o);
      }
      if(origin.size() - first != corners_of.size() - 2) throw refuse("not every corner is on a triangle");
    }
    // A diagonal may repeat an edge of another face: refused, named.
    std::vector<std::vector<std::size_t>> cut;
    cut.reserve(origin.size());
    for(const std::array<int, 4>& o : origin)
    {
      const std::vector<std::size_t>& q = polygons[std::size_t(o[0])];
      cut.push_back({q[std::size_t(o[1])], q[std::size_t(o[2])], q[std::size_t(o[3])]});
    }
    if(!PMP::is_polygon_soup_a_polygon_mesh(cut))
    {
      std::map<std::pair<std::size_t, std::size_t>, std::size_t> directed;
      for(const std::vector<std::size_t>& t : cut)
        for(int k = 0; k < 3; ++k) ++directed[{t[std::size_t(k)], t[std::size_t((k + 1) % 3)]}];
      for(std::size_t k = 0; k < cut.size(); ++k)
        if(polygons[std::size_t(origin[k][0])].size() > 3)
          for(int e = 0; e < 3; ++e)
          {
            const std::size_t a = cut[k][std::size_t(e)], b = cut[k][std::size_t((e + 1) % 3)];
            if(directed[{a, b}] > 1 || (directed.count({b, a}) && directed[{b, a}] > 1))
              throw Invalid_input(name + ": face " + std::to_string(kept_faces[std::size_t(origin[k][0])]) +
                                  " cannot be cut into triangles: its diagonal " + std::to_string(vertex_of[a]) + "," +
                                  std::to_string(vertex_of[b]) + " is already an edge of another face");
          }
      throw Invalid_input(name + ": the polygons cut into triangles do not form a manifold mesh");
    }
  }
  else
    for(std::size_t p = 0; p < polygons.size(); ++p) origin.push_back({{int(p), 0, 1, 2}});

  // The triangle mesh: the (split) points on a face, in order, and the
  // triangles; a point on no face stays in the file as it was.
  std::vector<int> number(points.size(), -1);
  for(const std::vector<std::size_t>& p : polygons)
    for(std::size_t v : p) number[v] = 0;
  int used = 0;
  for(int& k : number)
    if(k == 0) k = used++;
  r.unused_vertices = points.size() - std::size_t(used);
  out.mesh.points.resize(used, 3);
  out.vertex_of.resize(std::size_t(used));
  for(std::size_t i = 0; i < points.size(); ++i)
    if(number[i] >= 0)
    {
      out.mesh.points.row(number[i]) << points[i].x(), points[i].y(), points[i].z();
      out.vertex_of[std::size_t(number[i])] = vertex_of[i];
    }
  out.mesh.triangles.reserve(origin.size());
  for(const std::array<int, 4>& o : origin)
  {
    const std::vector<std::size_t>& p = polygons[std::size_t(o[0])];
    out.mesh.triangles.push_back({{number[p[std::size_t(o[1])]], number[p[std::size_t(o[2])]], number[p[std::size_t(o[3])]]}});
  }
  r.triangles = out.mesh.triangles.size();
  return out;
}

/// \ingroup PkgPoissonMeshEditingIO
/// The positions of `reference.mesh`'s vertices taken from `other`, a file
/// with the same vertices and polygons as the one `reference` was prepared
/// from (another pose of a compatible set): the same repairs, made the
/// same way, so that the two prepared meshes stay compatible (the same
/// triangles, the same vertices). Throws `Invalid_input`, naming `name`,
/// if `other` has another vertex count, or if points the reference merged
/// (they coincided there) do not coincide in `other`.
template <class = void>
inline Point_matrix prepared_positions(const Prepared_mesh& reference, const Mesh_file& other, const std::string& name)
{
  const std::vector<int>& first = reference.merged_vertex_of;
  if(other.number_of_vertices() != first.size())
    throw Invalid_input(name + ": " + std::to_string(other.number_of_vertices()) + " vertices, the other mesh " +
                        std::to_string(first.size()));
  for(std::size_t i = 0; i < first.size(); ++i)
    if(other.points.row(Eigen::Index(i)) != other.points.row(first[i]))
      throw Invalid_input(name + ": vertices " + std::to_string(first[i]) + " and " + std::to_string(i) +
                          " coincide in the other mesh (they were merged there) but not in this one");
  Point_matrix X(Eigen::Index(reference.vertex_of.size()), 3);
  for(std::size_t v = 0; v < reference.vertex_of.size(); ++v)
    X.row(Eigen::Index(v)) = other.points.row(reference.vertex_of[v]);
  return X;
}

} // namespace Poisson_mesh_editing

#endif // PME_PREPARE_MESH_H
