// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_IO_WRITE_MESH_FILE_H
#define PME_IO_WRITE_MESH_FILE_H

/// \file write_mesh_file.h
/// Writes a `Mesh_file` (positions, polygons and the attributes read with
/// them) as OFF, OBJ, PLY (ASCII or binary) or STL (ASCII or binary).

#include <Poisson_mesh_editing/IO/mesh_file.h>
#include <Poisson_mesh_editing/exceptions.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingIO
/// How `write_mesh()` writes a file.
struct Mesh_write_options
{
  /// PLY and STL: binary (the default) or ASCII. OFF and OBJ are text.
  bool binary = true;
};

/// \ingroup PkgPoissonMeshEditingIO
/// What a format could not hold of a file's attributes (for the tools'
/// warnings: "texture coordinates dropped: PLY keeps none from OBJ").
struct Mesh_write_report
{
  std::vector<std::string> dropped; ///< one line per attribute not written
};

namespace internal {

// Area-weighted vertex normals of the polygons (fans from the first corner).
template <class = void>
inline std::vector<Eigen::Vector3d> vertex_normals(const Mesh_file& m)
{
  std::vector<Eigen::Vector3d> n(m.number_of_vertices(), Eigen::Vector3d::Zero());
  for(std::size_t f = 0; f < m.number_of_faces(); ++f)
  {
    const std::uint32_t b = m.face_start[f], e = m.face_start[f + 1];
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    const Eigen::Vector3d a = m.points.row(m.corners[b]);
    for(std::uint32_t k = b + 1; k + 1 < e; ++k)
      area += (Eigen::Vector3d(m.points.row(m.corners[k])) - a).cross(Eigen::Vector3d(m.points.row(m.corners[k + 1])) - a);
    for(std::uint32_t k = b; k < e; ++k) n[std::size_t(m.corners[k])] += area;
  }
  for(Eigen::Vector3d& v : n)
    if(v.norm() > 0.0) v.normalize();
  return n;
}

template <class = void>
inline int color_byte(float c) { return int(std::lround(std::min(1.0f, std::max(0.0f, c)) * 255.0f)); }

template <class T>
void put_binary(std::ostream& os, T value)
{
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  os.write(b, sizeof(T)); // little-endian machines write binary_little_endian
}

template <class = void>
inline void put_ply_value(std::ostream& os, const std::string& type, double x, bool binary)
{
  if(!binary)
  {
    if(type == "float" || type == "float32" || type == "double" || type == "float64") os << x;
    else os << std::llround(x);
    return;
  }
  if(type == "char" || type == "int8") put_binary(os, std::int8_t(x));
  else if(type == "uchar" || type == "uint8") put_binary(os, std::uint8_t(x));
  else if(type == "short" || type == "int16") put_binary(os, std::int16_t(x));
  else if(type == "ushort" || type == "uint16") put_binary(os, std::uint16_t(x));
  else if(type == "int" || type == "int32") put_binary(os, std::int32_t(x));
  else if(type == "uint" || type == "uint32") put_binary(os, std::uint32_t(x));
  else if(type == "float" || type == "float32") put_binary(os, float(x));
  else put_binary(os, x);
}

// The kept PLY values of element i (scalars, then lists with their counts).
template <class = void>
inline void put_ply_kept(std::ostream& os, const std::vector<Ply_property>& props, const std::vector<double>& values,
                         const std::vector<std::uint32_t>& start, std::size_t i, bool binary)
{
  if(start.empty()) return;
  std::uint32_t k = start[i];
  for(const Ply_property& p : props)
  {
    if(p.count_type.empty())
    {
      if(!binary) os << ' ';
      put_ply_value(os, p.type, values[k++], binary);
      continue;
    }
    const std::size_t n = std::size_t(values[k++]);
    if(!binary) os << ' ';
    put_ply_value(os, p.count_type, double(n), binary);
    for(std::size_t q = 0; q < n; ++q)
    {
      if(!binary) os << ' ';
      put_ply_value(os, p.type, values[k++], binary);
    }
  }
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingIO
/// Writes `m` to `os` in `format` (`"off"`, `"obj"`, `"ply"`, `"stl"`),
/// with every attribute the format can hold: OFF vertex and face colours
/// (`COFF`) and normals (`NOFF`); OBJ vertex colours, texture coordinates,
/// groups, objects, materials, smoothing groups and material libraries,
/// normals; PLY colours, normals and every kept property and comment; STL
/// facet normals. Normals are recomputed from the positions (area-weighted
/// per vertex; per facet for STL). Coordinates with 17 significant digits
/// (text) or in double precision (binary PLY; STL is single precision by
/// its format). `os` must be binary for binary PLY and STL. Returns what
/// the format could not hold.
template <class = void>
inline Mesh_write_report write_mesh(std::ostream& os, const Mesh_file& m, const std::string& format,
                                    const Mesh_write_options& options = Mesh_write_options())
{
  Mesh_write_report report;
  const std::size_t nv = m.number_of_vertices(), nf = m.number_of_faces();
  const bool vcolors = !m.vertex_colors.empty(), fcolors = !m.face_colors.empty();
  const bool texture = !m.texcoords.empty() && !m.corner_texcoords.empty();
  auto dropped = [&](bool had, const std::string& what, const std::string& keep) {
    if(had) report.dropped.push_back(what + " dropped: " + format + " files keep none (write " + keep + ")");
  };
  os.precision(17);
  if(format == "off")
  {
    std::vector<Eigen::Vector3d> normals;
    if(m.had_normals) normals = internal::vertex_normals(m);
    os << (vcolors ? "C" : "") << (m.had_normals ? "N" : "") << "OFF\n" << nv << ' ' << nf << " 0\n";
    for(std::size_t v = 0; v < nv; ++v)
    {
      os << m.points(Eigen::Index(v), 0) << ' ' << m.points(Eigen::Index(v), 1) << ' ' << m.points(Eigen::Index(v), 2);
      if(m.had_normals) os << ' ' << normals[v].x() << ' ' << normals[v].y() << ' ' << normals[v].z();
      if(vcolors)
        for(float c : m.vertex_colors[v]) os << ' ' << internal::color_byte(c);
      os << '\n';
    }
    for(std::size_t f = 0; f < nf; ++f)
    {
      os << m.degree(f);
      for(std::uint32_t k = m.face_start[f]; k < m.face_start[f + 1]; ++k) os << ' ' << m.corners[k];
      if(fcolors)
        for(float c : m.face_colors[f]) os << ' ' << internal::color_byte(c);
      os << '\n';
    }
    dropped(texture, "texture coordinates", ".obj");
    dropped(!m.styles.empty(), "groups and materials", ".obj");
    dropped(!m.vertex_properties.empty() || !m.face_properties.empty(), "PLY properties", ".ply");
  }
  else if(format == "obj")
  {
    std::vector<Eigen::Vector3d> normals;
    if(m.had_normals) normals = internal::vertex_normals(m);
    for(const std::string& line : m.material_libraries) os << line << '\n';
    for(std::size_t v = 0; v < nv; ++v)
    {
      os << "v " << m.points(Eigen::Index(v), 0) << ' ' << m.points(Eigen::Index(v), 1) << ' ' << m.points(Eigen::Index(v), 2);
      if(vcolors) os << ' ' << m.vertex_colors[v][0] << ' ' << m.vertex_colors[v][1] << ' ' << m.vertex_colors[v][2];
      os << '\n';
    }
    if(texture)
      for(const std::array<double, 3>& t : m.texcoords)
      {
        os << "vt " << t[0] << ' ' << t[1];
        if(m.texcoord_dimension > 2) os << ' ' << t[2];
        os << '\n';
      }
    for(const Eigen::Vector3d& n : normals) os << "vn " << n.x() << ' ' << n.y() << ' ' << n.z() << '\n';
    int style = -1;
    for(std::size_t f = 0; f < nf; ++f)
    {
      if(!m.face_styles.empty() && m.face_styles[f] != style)
      {
        const Obj_face_style& now = m.styles[std::size_t(m.face_styles[f])];
        const Obj_face_style before = style < 0 ? Obj_face_style() : m.styles[std::size_t(style)];
        if(now.object != before.object && !now.object.empty()) os << now.object << '\n';
        if(now.group != before.group) os << (now.group.empty() ? std::string("g") : now.group) << '\n';
        if(now.material != before.material && !now.material.empty()) os << now.material << '\n';
        if(now.smoothing != before.smoothing) os << (now.smoothing.empty() ? std::string("s off") : now.smoothing) << '\n';
        style = m.face_styles[f];
      }
      os << 'f';
      // a face has texture coordinates at every corner or at none
      bool textured = texture;
      for(std::uint32_t k = m.face_start[f]; textured && k < m.face_start[f + 1]; ++k)
        textured = m.corner_texcoords[k] >= 0;
      for(std::uint32_t k = m.face_start[f]; k < m.face_start[f + 1]; ++k)
      {
        const int v = m.corners[k] + 1;
        os << ' ' << v;
        const int t = textured ? m.corner_texcoords[k] : -1;
        if(t >= 0 || m.had_normals) os << '/';
        if(t >= 0) os << t + 1;
        if(m.had_normals) os << '/' << v;
      }
      os << '\n';
    }
    dropped(fcolors, "face colours", ".off or .ply");
    dropped(!m.vertex_properties.empty() || !m.face_properties.empty(), "PLY properties", ".ply");
  }
  else if(format == "ply")
  {
    const bool binary = options.binary;
    std::vector<Eigen::Vector3d> normals;
    if(m.had_normals) normals = internal::vertex_normals(m);
    // alpha only where a colour is not opaque (a reader takes 255 otherwise)
    auto translucent = [](const std::vector<std::array<float, 4>>& colors) {
      for(const std::array<float, 4>& c : colors)
        if(c[3] < 1.0f) return true;
      return false;
    };
    const bool valpha = vcolors && translucent(m.vertex_colors), falpha = fcolors && translucent(m.face_colors);
    os << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n";
    for(const std::string& c : m.comments) os << "comment " << c << '\n';
    os << "element vertex " << nv << "\nproperty double x\nproperty double y\nproperty double z\n";
    if(m.had_normals) os << "property double nx\nproperty double ny\nproperty double nz\n";
    if(vcolors) os << "property uchar red\nproperty uchar green\nproperty uchar blue\n" << (valpha ? "property uchar alpha\n" : "");
    auto header_of = [&](const std::vector<Ply_property>& props) {
      for(const Ply_property& p : props)
      {
        if(p.count_type.empty()) os << "property " << p.type << ' ' << p.name << '\n';
        else os << "property list " << p.count_type << ' ' << p.type << ' ' << p.name << '\n';
      }
    };
    header_of(m.vertex_properties);
    os << "element face " << nf << "\nproperty list uchar int vertex_indices\n";
    if(fcolors) os << "property uchar red\nproperty uchar green\nproperty uchar blue\n" << (falpha ? "property uchar alpha\n" : "");
    header_of(m.face_properties);
    os << "end_header\n";
    for(std::size_t v = 0; v < nv; ++v)
    {
      for(int c = 0; c < 3; ++c)
      {
        if(!binary && c > 0) os << ' ';
        internal::put_ply_value(os, "double", m.points(Eigen::Index(v), c), binary);
      }
      if(m.had_normals)
        for(int c = 0; c < 3; ++c)
        {
          if(!binary) os << ' ';
          internal::put_ply_value(os, "double", normals[v][c], binary);
        }
      if(vcolors)
        for(int c = 0; c < (valpha ? 4 : 3); ++c)
        {
          if(!binary) os << ' ';
          internal::put_ply_value(os, "uchar", internal::color_byte(m.vertex_colors[v][std::size_t(c)]), binary);
        }
      internal::put_ply_kept(os, m.vertex_properties, m.vertex_values, m.vertex_value_start, v, binary);
      if(!binary) os << '\n';
    }
    for(std::size_t f = 0; f < nf; ++f)
    {
      if(m.degree(f) > 255) throw Invalid_input("write: face " + std::to_string(f) + " has more than 255 corners (PLY's uchar count)");
      internal::put_ply_value(os, "uchar", double(m.degree(f)), binary);
      for(std::uint32_t k = m.face_start[f]; k < m.face_start[f + 1]; ++k)
      {
        if(!binary) os << ' ';
        internal::put_ply_value(os, "int", m.corners[k], binary);
      }
      if(fcolors)
        for(int c = 0; c < (falpha ? 4 : 3); ++c)
        {
          if(!binary) os << ' ';
          internal::put_ply_value(os, "uchar", internal::color_byte(m.face_colors[f][std::size_t(c)]), binary);
        }
      internal::put_ply_kept(os, m.face_properties, m.face_values, m.face_value_start, f, binary);
      if(!binary) os << '\n';
    }
    dropped(texture, "texture coordinates", ".obj");
    dropped(!m.styles.empty(), "groups and materials", ".obj");
  }
  else if(format == "stl")
  {
    // Triangles only: a polygon is written as a fan from its first corner.
    std::size_t triangles = 0;
    for(std::size_t f = 0; f < nf; ++f) triangles += m.degree(f) - 2;
    auto each_triangle = [&](auto&& body) {
      for(std::size_t f = 0; f < nf; ++f)
        for(std::uint32_t k = m.face_start[f] + 1; k + 1 < m.face_start[f + 1]; ++k)
        {
          const Eigen::Vector3d a = m.points.row(m.corners[m.face_start[f]]), b = m.points.row(m.corners[k]),
                                c = m.points.row(m.corners[k + 1]);
          Eigen::Vector3d n = (b - a).cross(c - a);
          if(n.norm() > 0.0) n.normalize();
          body(n, a, b, c);
        }
    };
    if(options.binary)
    {
      char header[80] = {};
      std::strncpy(header, "binary STL written by Poisson_mesh_editing", sizeof header - 1);
      os.write(header, 80);
      if(triangles > 0xffffffffu) throw Invalid_input("write: more than 4 billion triangles for a binary STL file");
      internal::put_binary(os, std::uint32_t(triangles));
      each_triangle([&](const Eigen::Vector3d& n, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
        for(const Eigen::Vector3d* p : {&n, &a, &b, &c})
          for(int q = 0; q < 3; ++q) internal::put_binary(os, float((*p)[q]));
        internal::put_binary(os, std::uint16_t(0));
      });
    }
    else
    {
      os << "solid mesh\n";
      each_triangle([&](const Eigen::Vector3d& n, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
        os << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\nouter loop\n";
        for(const Eigen::Vector3d* p : {&a, &b, &c}) os << "vertex " << p->x() << ' ' << p->y() << ' ' << p->z() << '\n';
        os << "endloop\nendfacet\n";
      });
      os << "endsolid mesh\n";
    }
    dropped(vcolors || fcolors, "colours", ".off, .obj or .ply");
    dropped(texture, "texture coordinates", ".obj");
    dropped(!m.styles.empty(), "groups and materials", ".obj");
    dropped(!m.vertex_properties.empty() || !m.face_properties.empty(), "PLY properties", ".ply");
  }
  else
    throw Invalid_input("write: unsupported format '" + format + "' (use off, obj, ply or stl)");
  return report;
}

} // namespace Poisson_mesh_editing

#endif // PME_IO_WRITE_MESH_FILE_H
