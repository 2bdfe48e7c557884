// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_IO_MESH_FILE_H
#define PME_IO_MESH_FILE_H

/// \file mesh_file.h
/// A strict reader of polygon mesh files (OFF, OBJ, ASCII and binary PLY,
/// ASCII and binary STL) into index arrays, with what the file carries
/// besides positions (colours, texture coordinates, groups and materials,
/// PLY properties), kept so that a result can be written back with it
/// (`write_mesh_file()`).

// Written for input that may be hostile: every number is read whole (an
// index is an integer in range, a coordinate a finite number), every error
// names the file, the line (or, in binary files, the element) and the cause,
// and memory grows with what the file holds, never with what its header
// claims (a count larger than the file could hold is refused before
// anything is allocated for it). Oddities of real files are read right: a
// UTF-8 byte order mark, CR LF line ends, OBJ's backslash line
// continuations, negative (relative) OBJ indices, coordinates below the
// smallest normal double (read as the subnormal they are).

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace Poisson_mesh_editing {

/// \ingroup PkgPoissonMeshEditingIO
/// A scalar property of PLY vertices or faces that the library does not
/// interpret (anything but positions, normals, colours and the faces'
/// vertex indices), kept to be written back.
struct Ply_property
{
  std::string name;   ///< as in the header
  std::string type;   ///< the PLY type name as in the header (`uchar`, `float`...)
  /// For a list property: the type of its count (empty: a scalar).
  std::string count_type;
};

/// \ingroup PkgPoissonMeshEditingIO
/// The state an OBJ face was read in: the group, object, material and
/// smoothing group statements in force (each the statement's whole line,
/// empty when none was given).
struct Obj_face_style
{
  std::string group;     ///< the `g` line in force
  std::string object;    ///< the `o` line in force
  std::string material;  ///< the `usemtl` line in force
  std::string smoothing; ///< the `s` line in force
  /// Whether the four statements are the same.
  bool operator==(const Obj_face_style& o) const
  {
    return group == o.group && object == o.object && material == o.material && smoothing == o.smoothing;
  }
};

/// \ingroup PkgPoissonMeshEditingIO
/// What a mesh file holds: positions, polygons, and the attributes the
/// library keeps for writing the file back (`write_mesh_file()`). Polygons
/// are flat: polygon `f` has the corners `face_start[f] ..
/// face_start[f + 1] - 1` of `corners`, each a vertex index. Per-vertex
/// arrays have one entry per vertex or are empty; per-corner arrays one
/// per corner or are empty; per-face arrays one per polygon or are empty.
struct Mesh_file
{
  std::string format;                        ///< "off", "obj", "ply" or "stl": what was read
  bool binary = false;                       ///< a binary PLY or STL file
  Point_matrix points;                       ///< one row per vertex
  std::vector<std::uint32_t> face_start{0};  ///< polygon offsets into `corners` (one more than the polygons)
  std::vector<int> corners;                  ///< the vertex of each corner

  /// Per-vertex colours, RGBA in [0, 1] (OFF `COFF`, OBJ `v x y z r g b`,
  /// PLY `red green blue [alpha]`).
  std::vector<std::array<float, 4>> vertex_colors;
  /// Per-face colours, RGBA in [0, 1] (OFF, PLY).
  std::vector<std::array<float, 4>> face_colors;
  /// Whether the file carried vertex normals (written back recomputed:
  /// OBJ `vn`, PLY `nx ny nz`, OFF `NOFF`).
  bool had_normals = false;

  /// OBJ: the texture coordinates (`vt`: u, v and w if given).
  std::vector<std::array<double, 3>> texcoords;
  int texcoord_dimension = 2;                ///< values per `vt` line (2 or 3)
  /// OBJ: the texture coordinate of each corner (-1: none).
  std::vector<int> corner_texcoords;
  /// OBJ: the style of each face (an index into `styles`).
  std::vector<int> face_styles;
  std::vector<Obj_face_style> styles;        ///< OBJ: the distinct styles, in order of first use
  std::vector<std::string> material_libraries; ///< OBJ: the `mtllib` lines, in order

  // PLY: the vertex and face properties kept as they are, and their
  // values (per element, the scalar properties in order, then each list
  // property's values; `*_value_start` gives each element's range).
  std::vector<Ply_property> vertex_properties;  ///< PLY: the vertex properties kept as they are
  std::vector<Ply_property> face_properties;    ///< PLY: the face properties kept as they are
  std::vector<double> vertex_values;            ///< PLY: per vertex, its kept properties' values in order (lists: their values)
  std::vector<double> face_values;              ///< PLY: per face, idem
  std::vector<std::uint32_t> vertex_value_start; ///< vertex `v`'s values are `vertex_value_start[v] .. [v + 1] - 1` (or empty)
  std::vector<std::uint32_t> face_value_start;   ///< face `f`'s values, idem
  std::vector<std::string> comments;         ///< PLY `comment` lines (without the keyword)

  /// Number of vertices.
  std::size_t number_of_vertices() const { return std::size_t(points.rows()); }
  /// Number of polygons.
  std::size_t number_of_faces() const { return face_start.size() - 1; }
  /// Number of corners of polygon `f`.
  std::size_t degree(std::size_t f) const { return std::size_t(face_start[f + 1] - face_start[f]); }
  /// Whether every polygon is a triangle.
  bool is_triangle_mesh() const
  {
    for(std::size_t f = 0; f < number_of_faces(); ++f)
      if(degree(f) != 3) return false;
    return true;
  }
  /// The polygons as triangles (every polygon must be one).
  std::vector<Triangle> triangles() const
  {
    std::vector<Triangle> t(number_of_faces());
    for(std::size_t f = 0; f < t.size(); ++f)
    {
      const std::uint32_t b = face_start[f];
      t[f] = {{corners[b], corners[b + 1], corners[b + 2]}};
    }
    return t;
  }
};

namespace internal {

// The reader's state: the file's name, the line being read, the output.
class Mesh_file_reader
{
public:
  Mesh_file_reader(std::string path, std::istream& in, std::uint64_t size) : path_(std::move(path)), in_(in), size_(size) {}

  [[noreturn]] void fail(const std::string& what) const
  {
    throw Invalid_input(path_ + (line_ > 0 ? ":" + std::to_string(line_) : std::string()) + ": " + what);
  }

  // One text line (CR LF ends and a UTF-8 byte order mark before the first
  // line read as plain); false at the end.
  bool raw_line(std::string& line)
  {
    if(!std::getline(in_, line)) return false;
    ++line_;
    if(line_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    if(!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }

  // The next line's words, comments (from '#') dropped; with
  // `continuations`, a line ending in a backslash goes on on the next one
  // (OBJ); false at the end.
  bool next_words(std::vector<std::string>& words, bool continuations = false)
  {
    std::string line, more;
    while(raw_line(line))
    {
      while(continuations && !line.empty() && line.back() == '\\')
      {
        line.pop_back();
        if(!raw_line(more)) break;
        line += ' ';
        line += more;
      }
      const std::size_t hash = line.find('#');
      if(hash != std::string::npos) line.erase(hash);
      split(line, words);
      if(!words.empty()) return true;
    }
    return false;
  }

  static void split(const std::string& line, std::vector<std::string>& words)
  {
    words.clear();
    std::size_t i = 0;
    while(i < line.size())
    {
      while(i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      std::size_t j = i;
      while(j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      if(j > i) words.push_back(line.substr(i, j - i));
      i = j;
    }
  }

  // A whole token as a finite coordinate. A value below the smallest
  // normal double is read as the subnormal (or zero) it rounds to; one
  // beyond the largest double is refused.
  double coordinate(const std::string& w, const char* what) const
  {
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    if(w.empty() || end != w.c_str() + w.size()) fail(std::string(what) + " '" + clip(w) + "' is not a number");
    if(std::isnan(x)) fail(std::string(what) + " '" + clip(w) + "' is not a number (NaN)");
    if(std::isinf(x))
      fail(std::string(what) + " '" + clip(w) + "' is " +
           (errno == ERANGE ? "beyond the largest double (about 1.8e308)" : "infinite"));
    return x; // ERANGE with a finite result: an underflow, the value is the nearest double
  }

  // A whole token as a non-negative integer at most `limit`.
  std::uint64_t count(const std::string& w, std::uint64_t limit, const char* what) const
  {
    if(w.empty() || w.find_first_not_of("0123456789") != std::string::npos)
      fail(std::string(what) + " '" + clip(w) + "' is not a non-negative integer");
    std::uint64_t v = 0;
    for(char c : w)
    {
      if(v > (limit - std::uint64_t(c - '0')) / 10) fail(std::string(what) + " " + clip(w) + " is too large (at most " + std::to_string(limit) + ")");
      v = 10 * v + std::uint64_t(c - '0');
    }
    return v;
  }

  // A whole token as a signed integer.
  std::int64_t signed_integer(const std::string& w, const char* what) const
  {
    const bool negative = !w.empty() && w[0] == '-';
    const std::string digits = negative || (!w.empty() && w[0] == '+') ? w.substr(1) : w;
    const std::int64_t v = std::int64_t(count(digits, std::uint64_t(std::numeric_limits<std::int32_t>::max()), what));
    return negative ? -v : v;
  }

  static std::string clip(const std::string& w) { return printable(w); }

  // A count declared by a header, refused if the rest of the file cannot
  // hold that many records of at least `min_bytes` bytes each; `what` is
  // the records' name in the plural ("vertices").
  std::uint64_t declared(const std::string& w, std::uint64_t min_bytes, const char* what)
  {
    const std::string number = std::string("number of ") + what;
    const std::uint64_t n = count(w, std::uint64_t(std::numeric_limits<std::int32_t>::max()), number.c_str());
    const std::uint64_t left = size_ > position() ? size_ - position() : 0;
    if(min_bytes > 0 && n > left / min_bytes)
      fail("the header declares " + std::to_string(n) + " " + what + ", more than the " + std::to_string(left) +
           " bytes left in the file can hold");
    return n;
  }

  std::uint64_t position()
  {
    const std::streamoff p = in_.tellg();
    return p < 0 ? size_ : std::uint64_t(p);
  }

  // For a format whose header gives the counts (checked by declared()
  // against the file's size): the vertices go straight into the point
  // matrix, and each face is checked as it is read, so that no second copy
  // of the positions and no per-face line numbers are held (at 10M
  // vertices: 240 MB and 160 MB).
  void reserve(std::uint64_t vertices, std::uint64_t faces)
  {
    if(vertices == 0) return; // finish() reports the missing vertices first
    declared_vertices_ = std::size_t(vertices);
    file_.points.resize(Eigen::Index(vertices), 3);
    file_.face_start.reserve(std::size_t(faces) + 1);
    file_.corners.reserve(3 * std::size_t(faces));
  }

  void add_vertex(double x, double y, double z)
  {
    if(declared_vertices_ > 0)
    {
      if(added_ == declared_vertices_) fail("more vertices than the header declares");
      file_.points.row(Eigen::Index(added_++)) << x, y, z;
      return;
    }
    points_.push_back(x);
    points_.push_back(y);
    points_.push_back(z);
  }
  std::size_t vertex_count() const { return declared_vertices_ > 0 ? added_ : points_.size() / 3; }

  // A polygon of at least three corners; a corner that names the vertex of
  // the one before it (a repeated vertex) is kept for prepare_mesh() to judge.
  void add_face(const std::vector<std::int64_t>& corners, std::size_t face)
  {
    if(corners.size() < 3)
      fail("face " + std::to_string(face) + " has " + std::to_string(corners.size()) +
           (corners.size() == 1 ? " vertex" : " vertices") + "; a face needs at least 3");
    if(file_.corners.size() + corners.size() > std::numeric_limits<std::uint32_t>::max())
      fail("more than 4 billion face corners");
    for(std::int64_t c : corners) file_.corners.push_back(int(c));
    file_.face_start.push_back(std::uint32_t(file_.corners.size()));
    if(declared_vertices_ > 0) check_face(file_.number_of_faces() - 1, declared_vertices_, "");
    else face_lines_.push_back(line_);
  }

  // Checks every face's indices against the vertex count (OBJ faces may
  // name vertices defined after them) and returns the file.
  Mesh_file finish(const char* format, const char* index_base_note)
  {
    const std::size_t n = vertex_count();
    if(n == 0) { line_ = 0; fail("no vertex"); }
    if(declared_vertices_ > 0)
    {
      if(added_ != declared_vertices_) fail("fewer vertices than the header declares");
    }
    else
    {
      for(std::size_t f = 0; f < file_.number_of_faces(); ++f)
      {
        line_ = face_lines_[f];
        check_face(f, n, index_base_note);
      }
      file_.points.resize(Eigen::Index(n), 3);
      for(std::size_t i = 0; i < n; ++i)
        for(int c = 0; c < 3; ++c) file_.points(Eigen::Index(i), c) = points_[3 * i + std::size_t(c)];
      std::vector<double>().swap(points_);
    }
    if(file_.number_of_faces() == 0) { line_ = 0; fail("no face"); }
    file_.format = format;
    return std::move(file_);
  }

  Mesh_file& file() { return file_; }
  std::size_t& line() { return line_; }
  std::istream& in() { return in_; }
  std::uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }

private:
  void check_face(std::size_t f, std::size_t n, const char* index_base_note)
  {
    for(std::uint32_t k = file_.face_start[f]; k < file_.face_start[f + 1]; ++k)
    {
      const int v = file_.corners[k];
      if(v < 0 || std::size_t(v) >= n)
        fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + index_base_note +
             ", but the file has " + std::to_string(n) + " vertices");
    }
  }

  std::string path_;
  std::istream& in_;
  std::uint64_t size_;
  std::size_t line_ = 0;
  Mesh_file file_;
  std::vector<double> points_;             // counts not declared (OBJ, STL)
  std::size_t declared_vertices_ = 0, added_ = 0;
  std::vector<std::size_t> face_lines_;    // counts not declared: for the error's line
};

// A colour channel: an integer in 0..255 (as OFF and PLY files mostly
// write them) or a number in [0, 1].
template <class = void>
inline float color_channel(Mesh_file_reader& r, const std::string& w, bool integer)
{
  const double x = r.coordinate(w, "colour channel");
  if(integer)
  {
    if(!(x >= 0.0 && x <= 255.0)) r.fail("colour channel '" + Mesh_file_reader::clip(w) + "' is not in 0..255");
    return float(x / 255.0);
  }
  if(!(x >= 0.0 && x <= 1.0)) r.fail("colour channel '" + Mesh_file_reader::clip(w) + "' is not in [0, 1]");
  return float(x);
}

template <class = void>
inline Mesh_file read_off(Mesh_file_reader& r)
{
  std::vector<std::string> w;
  if(!r.next_words(w)) r.fail("empty file");
  // "OFF", "COFF" (colours), "NOFF" (normals), "CNOFF", "STOFF" (texture
  // coordinates, skipped), counts on its line or the next.
  std::size_t first = 0;
  const std::string& key = w[0];
  bool colors = false, normals = false, texture = false;
  if(key.size() >= 3 && key.compare(key.size() - 3, 3, "OFF") == 0)
  {
    const std::string prefix = key.substr(0, key.size() - 3);
    if(prefix.find('4') != std::string::npos || prefix.find('n') != std::string::npos)
      r.fail("'" + Mesh_file_reader::clip(key) + "': only 3D OFF files are supported");
    colors = prefix.find('C') != std::string::npos;
    normals = prefix.find('N') != std::string::npos;
    texture = prefix.find("ST") != std::string::npos;
    first = 1;
    if(w.size() > 1 && w[1] == "BINARY") r.fail("binary OFF files are not supported");
  }
  if(w.size() <= first)
  {
    if(!r.next_words(w)) r.fail("the header has no vertex and face counts");
    first = 0;
  }
  if(w.size() < first + 2) r.fail("the header needs the vertex and face counts");
  // a vertex line holds at least "0 0 0\n" (6 bytes), a face line "3 0 0 0\n" (8)
  const std::uint64_t nv = r.declared(w[first], 6, "vertices"), nf = r.declared(w[first + 1], 8, "faces");
  r.reserve(nv, nf);
  Mesh_file& file = r.file();
  file.had_normals = normals;
  const std::size_t extra = (normals ? 3 : 0) + (texture ? 2 : 0);
  bool any_color = false;
  std::vector<std::array<float, 4>> vcolors;
  for(std::uint64_t i = 0; i < nv; ++i)
  {
    if(!r.next_words(w)) r.fail("the file ends after " + std::to_string(i) + " of its " + std::to_string(nv) + " vertices");
    if(w.size() < 3) r.fail("vertex " + std::to_string(i) + ": three coordinates expected");
    r.add_vertex(r.coordinate(w[0], "coordinate"), r.coordinate(w[1], "coordinate"), r.coordinate(w[2], "coordinate"));
    for(std::size_t k = 3; k < 3 + extra && k < w.size(); ++k) r.coordinate(w[k], "value");
    if(colors)
    {
      const std::size_t c0 = 3 + (normals ? 3 : 0);
      if(w.size() < c0 + 3) r.fail("vertex " + std::to_string(i) + ": a COFF vertex needs a colour");
      bool integer = true;
      for(std::size_t k = c0; k < w.size() && k < c0 + 4; ++k) integer = integer && w[k].find_first_of(".eE") == std::string::npos;
      std::array<float, 4> c{{1.0f, 1.0f, 1.0f, 1.0f}};
      for(std::size_t k = 0; k < 4 && c0 + k < w.size(); ++k) c[k] = color_channel(r, w[c0 + k], integer);
      vcolors.push_back(c);
      any_color = true;
    }
  }
  if(any_color) file.vertex_colors = std::move(vcolors);
  std::vector<std::int64_t> corners;
  std::vector<std::array<float, 4>> fcolors;
  bool face_color = false;
  for(std::uint64_t f = 0; f < nf; ++f)
  {
    if(!r.next_words(w)) r.fail("the file ends after " + std::to_string(f) + " of its " + std::to_string(nf) + " faces");
    const std::uint64_t k = r.count(w[0], 1000000, "vertex count");
    if(w.size() < k + 1)
      r.fail("face " + std::to_string(f) + ": " + std::to_string(k) + " vertex indices announced, " +
             std::to_string(w.size() - 1) + " given");
    corners.clear();
    for(std::uint64_t c = 0; c < k; ++c)
      corners.push_back(std::int64_t(r.count(w[std::size_t(c + 1)], std::uint64_t(std::numeric_limits<std::int32_t>::max()), "vertex index")));
    r.add_face(corners, std::size_t(f));
    // a colour after the indices: three or four channels
    std::array<float, 4> c{{1.0f, 1.0f, 1.0f, 1.0f}};
    const std::size_t c0 = std::size_t(k) + 1;
    if(w.size() >= c0 + 3)
    {
      bool integer = true;
      for(std::size_t q = c0; q < w.size() && q < c0 + 4; ++q) integer = integer && w[q].find_first_of(".eE") == std::string::npos;
      for(std::size_t q = 0; q < 4 && c0 + q < w.size(); ++q) c[q] = color_channel(r, w[c0 + q], integer);
      face_color = true;
    }
    fcolors.push_back(c);
  }
  if(face_color) file.face_colors = std::move(fcolors);
  return r.finish("off", ""); // (anything after the faces, such as edges, is not read)
}

template <class = void>
inline Mesh_file read_obj(Mesh_file_reader& r)
{
  std::vector<std::string> w;
  std::vector<std::int64_t> corners;
  std::vector<int> tex;
  std::size_t face = 0;
  Mesh_file& file = r.file();
  Obj_face_style style;
  int style_index = -1;
  bool any_texture = false, any_color = false;
  std::vector<std::array<float, 4>> colors;
  std::vector<int> corner_tex;
  auto rest_of = [&](std::size_t from) {
    std::string s;
    for(std::size_t k = from; k < w.size(); ++k) s += (k > from ? " " : "") + w[k];
    return s;
  };
  while(r.next_words(w, true))
  {
    const std::string& key = w[0];
    if(key == "v")
    {
      if(w.size() < 4) r.fail("vertex " + std::to_string(r.vertex_count()) + ": three coordinates expected");
      r.add_vertex(r.coordinate(w[1], "coordinate"), r.coordinate(w[2], "coordinate"), r.coordinate(w[3], "coordinate"));
      std::array<float, 4> c{{1.0f, 1.0f, 1.0f, 1.0f}};
      if(w.size() == 7 || w.size() == 8) // v x y z r g b [a]: a vertex colour, in [0, 1] or (some exporters) 0..255
      {
        bool bytes = false;
        for(std::size_t k = 4; k < w.size(); ++k) bytes = bytes || r.coordinate(w[k], "colour channel") > 1.0;
        for(std::size_t k = 0; k + 4 < w.size() && k < 4; ++k) c[k] = color_channel(r, w[4 + k], bytes);
        any_color = true;
      }
      else if(w.size() == 5)
        r.coordinate(w[4], "coordinate"); // the weight of a rational point: not used
      else if(w.size() > 8)
        r.fail("vertex " + std::to_string(r.vertex_count() - 1) + ": " + std::to_string(w.size() - 1) +
               " numbers (3 coordinates, then a weight or a colour)");
      colors.push_back(c);
    }
    else if(key == "vt")
    {
      if(w.size() < 2 || w.size() > 4) r.fail("texture coordinate " + std::to_string(file.texcoords.size()) + ": 1 to 3 numbers expected");
      std::array<double, 3> t{{0.0, 0.0, 0.0}};
      for(std::size_t k = 1; k < w.size(); ++k) t[k - 1] = r.coordinate(w[k], "texture coordinate");
      file.texcoords.push_back(t);
      file.texcoord_dimension = std::max(file.texcoord_dimension, int(w.size()) - 1);
    }
    else if(key == "vn")
    {
      if(w.size() != 4) r.fail("normal: three numbers expected");
      for(std::size_t k = 1; k < 4; ++k) r.coordinate(w[k], "normal component");
      file.had_normals = true;
    }
    else if(key == "f")
    {
      corners.clear();
      tex.clear();
      for(std::size_t k = 1; k < w.size(); ++k)
      {
        // "i", "i/t", "i/t/n", "i//n"
        const std::size_t slash = w[k].find('/');
        const std::string index = w[k].substr(0, slash);
        const std::int64_t i = r.signed_integer(index, "vertex index");
        if(i == 0) r.fail("face " + std::to_string(face) + ": vertex index 0 (OBJ counts vertices from 1)");
        // negative: relative to the vertices read so far
        corners.push_back(i > 0 ? i - 1 : std::int64_t(r.vertex_count()) + i);
        int t = -1;
        if(slash != std::string::npos)
        {
          const std::size_t slash2 = w[k].find('/', slash + 1);
          const std::string ti = w[k].substr(slash + 1, slash2 == std::string::npos ? std::string::npos : slash2 - slash - 1);
          if(!ti.empty())
          {
            const std::int64_t q = r.signed_integer(ti, "texture coordinate index");
            const std::int64_t resolved = q > 0 ? q - 1 : std::int64_t(file.texcoords.size()) + q;
            if(q == 0 || resolved < 0 || resolved >= std::int64_t(file.texcoords.size()))
              r.fail("face " + std::to_string(face) + ": texture coordinate " + ti + " is not among the " +
                     std::to_string(file.texcoords.size()) + " read before it");
            t = int(resolved);
            any_texture = true;
          }
          if(slash2 != std::string::npos && slash2 + 1 < w[k].size())
            r.signed_integer(w[k].substr(slash2 + 1), "normal index"); // normals are recomputed on writing
        }
        tex.push_back(t);
      }
      r.add_face(corners, face++);
      for(int t : tex) corner_tex.push_back(t);
      if(style_index < 0 || !(file.styles[std::size_t(style_index)] == style))
      {
        const auto it = std::find(file.styles.begin(), file.styles.end(), style);
        style_index = int(it - file.styles.begin());
        if(it == file.styles.end()) file.styles.push_back(style);
      }
      file.face_styles.push_back(style_index);
    }
    else if(key == "g") style.group = w.size() > 1 ? "g " + rest_of(1) : "g";
    else if(key == "o") style.object = "o " + rest_of(1);
    else if(key == "usemtl") style.material = "usemtl " + rest_of(1);
    else if(key == "s") style.smoothing = "s " + rest_of(1);
    else if(key == "mtllib") file.material_libraries.push_back("mtllib " + rest_of(1));
    // vp, l, p, curv, surf, ...: not geometry of a polygon mesh, skipped
  }
  if(any_color) file.vertex_colors = std::move(colors);
  if(any_texture) file.corner_texcoords = std::move(corner_tex);
  if(file.styles.size() == 1 && file.styles[0] == Obj_face_style())
  {
    file.styles.clear();
    file.face_styles.clear();
  }
  return r.finish("obj", " (counted from 0)");
}

// PLY: ASCII or binary, vertex x y z as any scalar type, faces as a list
// property; colours, normals and every other vertex and face property
// kept; other elements skipped.
template <class = void>
inline Mesh_file read_ply(Mesh_file_reader& r)
{
  struct Property
  {
    std::string name, type, count_type; // count_type set: a list
    // Resolved once from the header, so that the values are read without
    // comparing strings: the type codes of type_code(), and what the
    // property is (0 kept as it is, 1 x, 2 y, 3 z, 4 a face's vertex
    // indices, 5..8 red green blue alpha, 9 a normal component, 10 skipped).
    int type_id = -1, count_id = -1, role = 0;
  };
  struct Element
  {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
  };
  // 0 int8, 1 uint8, 2 int16, 3 uint16, 4 int32, 5 uint32, 6 float32, 7 float64
  auto type_code = [&](const std::string& t) -> int {
    if(t == "char" || t == "int8") return 0;
    if(t == "uchar" || t == "uint8") return 1;
    if(t == "short" || t == "int16") return 2;
    if(t == "ushort" || t == "uint16") return 3;
    if(t == "int" || t == "int32") return 4;
    if(t == "uint" || t == "uint32") return 5;
    if(t == "float" || t == "float32") return 6;
    if(t == "double" || t == "float64") return 7;
    r.fail("unknown PLY type '" + Mesh_file_reader::clip(t) + "'");
  };
  auto code_size = [](int code) -> std::size_t { return code < 2 ? 1 : code < 4 ? 2 : code < 7 ? 4 : 8; };
  auto type_size = [&](const std::string& t) -> std::size_t { return code_size(type_code(t)); };
  std::istream& in = r.in();
  std::string line;
  std::vector<std::string> w;
  Mesh_file& file = r.file();
  auto header_line = [&]() {
    if(!r.raw_line(line)) r.fail("the header has no end_header");
    Mesh_file_reader::split(line, w);
  };
  header_line();
  if(w.size() != 1 || w[0] != "ply") r.fail("not a PLY file (no 'ply' first line)");
  int format = -1; // 0 ascii, 1 little endian, 2 big endian
  std::vector<Element> elements;
  for(;;)
  {
    header_line();
    if(w.empty() || w[0] == "obj_info") continue;
    if(w[0] == "comment")
    {
      file.comments.push_back(line.size() > 8 ? line.substr(8) : std::string());
      continue;
    }
    if(w[0] == "end_header") break;
    if(w[0] == "format")
    {
      if(w.size() < 2) r.fail("format line without a format");
      if(w[1] == "ascii") format = 0;
      else if(w[1] == "binary_little_endian") format = 1;
      else if(w[1] == "binary_big_endian") format = 2;
      else r.fail("unknown PLY format '" + Mesh_file_reader::clip(w[1]) + "'");
    }
    else if(w[0] == "element")
    {
      if(w.size() != 3) r.fail("an element line is 'element NAME COUNT'");
      Element e;
      e.name = w[1];
      e.count = r.count(w[2], std::uint64_t(std::numeric_limits<std::int32_t>::max()), "element count");
      elements.push_back(e);
    }
    else if(w[0] == "property")
    {
      if(elements.empty()) r.fail("a property before any element");
      Property p;
      if(w.size() == 5 && w[1] == "list") { p.count_type = w[2]; p.type = w[3]; p.name = w[4]; }
      else if(w.size() == 3) { p.type = w[1]; p.name = w[2]; }
      else r.fail("a property line is 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
      if(!p.count_type.empty()) p.count_id = type_code(p.count_type);
      p.type_id = type_code(p.type);
      elements.back().properties.push_back(p);
    }
    else r.fail("unknown header line '" + Mesh_file_reader::clip(line) + "'");
  }
  if(format < 0) r.fail("the header has no format line");
  file.binary = format != 0;
  if(format != 0) r.line() = 0; // binary: errors name elements, not lines
  // Counts against what the rest of the file can hold: a record is at
  // least its fixed-size properties (binary), or two bytes a value (ASCII).
  for(const Element& e : elements)
  {
    std::uint64_t min_bytes = 0;
    for(const Property& p : e.properties)
      min_bytes += format == 0 ? 2 : (p.count_type.empty() ? type_size(p.type) : type_size(p.count_type));
    r.declared(std::to_string(e.count), std::max<std::uint64_t>(min_bytes, 1),
               (e.name == "vertex" ? std::string("vertices") : "'" + Mesh_file_reader::clip(e.name) + "' elements").c_str());
  }
  {
    // One vertex element and one face element (the usual file): read in place.
    std::uint64_t nv = 0, nf = 0;
    int vertex_elements = 0, face_elements = 0;
    for(const Element& e : elements)
    {
      if(e.name == "vertex") { nv = e.count; ++vertex_elements; }
      if(e.name == "face") { nf = e.count; ++face_elements; }
    }
    if(vertex_elements > 1 || face_elements > 1) r.fail("more than one vertex or face element");
    r.reserve(nv, nf);
  }
  const bool swap = format == 2;
  const int one = 1;
  const bool reverse_bytes = swap == (*reinterpret_cast<const char*>(&one) == 1);
  auto read_binary = [&](int code, const char* what, std::uint64_t index) -> double {
    unsigned char b[8];
    const std::size_t n = code_size(code);
    if(!in.read(reinterpret_cast<char*>(b), std::streamsize(n)))
      r.fail(std::string("the file ends inside ") + what + " " + std::to_string(index));
    if(reverse_bytes) std::reverse(b, b + n);
    switch(code)
    {
    case 0: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
    case 1: return b[0];
    case 2: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case 3: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case 4: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case 5: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case 6: { float v; std::memcpy(&v, b, 4); return double(v); }
    default: { double v; std::memcpy(&v, b, 8); return v; }
    }
  };
  // ASCII values come from a running list of words across lines.
  std::vector<std::string> words;
  std::size_t next_word = 0;
  auto read_ascii = [&](const char* what, std::uint64_t index) -> std::string {
    while(next_word >= words.size())
    {
      if(!r.raw_line(line)) r.fail(std::string("the file ends inside ") + what + " " + std::to_string(index));
      Mesh_file_reader::split(line, words);
      next_word = 0;
    }
    return words[next_word++];
  };
  auto integer_value = [&](double x, const char* what, std::uint64_t index) -> std::int64_t {
    if(!(x == std::floor(x)) || std::abs(x) > double(std::numeric_limits<std::int32_t>::max()))
      r.fail(std::string(what) + " " + std::to_string(index) + ": '" + number_text(x) +
             "' is not an integer index");
    return std::int64_t(x);
  };
  std::vector<std::int64_t> corners;
  std::size_t face = 0;
  for(Element& e : elements)
  {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    bool colors = false;
    std::vector<Ply_property>* kept = is_vertex ? &file.vertex_properties : is_face ? &file.face_properties : nullptr;
    for(Property& p : e.properties)
    {
      const bool scalar = p.count_type.empty();
      if(is_vertex && scalar && (p.name == "x" || p.name == "y" || p.name == "z")) p.role = 1 + (p.name[0] - 'x');
      else if(is_face && !scalar && (p.name == "vertex_indices" || p.name == "vertex_index")) p.role = 4;
      else if((is_vertex || is_face) && scalar && (p.name == "red" || p.name == "green" || p.name == "blue" || p.name == "alpha"))
      {
        p.role = p.name == "red" ? 5 : p.name == "green" ? 6 : p.name == "blue" ? 7 : 8;
        colors = true;
      }
      else if(is_vertex && scalar && (p.name == "nx" || p.name == "ny" || p.name == "nz"))
      {
        p.role = 9;
        file.had_normals = true;
      }
      else if(kept) { p.role = 0; kept->push_back({p.name, p.type, p.count_type}); }
      else p.role = 10;
    }
    std::vector<std::array<float, 4>>* color_out = colors ? (is_vertex ? &file.vertex_colors : &file.face_colors) : nullptr;
    std::vector<double>* values = is_vertex ? &file.vertex_values : &file.face_values;
    std::vector<std::uint32_t>* starts = is_vertex ? &file.vertex_value_start : &file.face_value_start;
    const bool keeping = kept && !kept->empty();
    if(keeping) starts->assign(1, 0);
    if(color_out) color_out->reserve(std::size_t(e.count));
    const char* what = is_vertex ? "vertex" : is_face ? "face" : "element";
    for(std::uint64_t i = 0; i < e.count; ++i)
    {
      double xyz[3] = {0.0, 0.0, 0.0};
      std::array<float, 4> color{{1.0f, 1.0f, 1.0f, 1.0f}};
      int seen = 0;
      bool has_list = false;
      corners.clear();
      for(const Property& p : e.properties)
      {
        if(p.count_type.empty())
        {
          double x = 0.0;
          if(format == 0) x = r.coordinate(read_ascii(what, i), "value");
          else x = read_binary(p.type_id, what, i);
          if(!std::isfinite(x)) r.fail(std::string(what) + " " + std::to_string(i) + ": a value is not finite");
          if(p.role >= 1 && p.role <= 3) { xyz[p.role - 1] = x; ++seen; }
          else if(p.role >= 5 && p.role <= 8)
          {
            const bool integer = p.type_id < 6;
            const double c = integer ? x / 255.0 : x;
            if(!(c >= 0.0 && c <= 1.0))
              r.fail(std::string(what) + " " + std::to_string(i) + ": colour channel " + number_text(x) + " out of range");
            color[std::size_t(p.role - 5)] = float(c);
          }
          else if(p.role == 0) values->push_back(x);
          continue;
        }
        const std::int64_t k = format == 0 ? r.signed_integer(read_ascii(what, i), "list length")
                                           : integer_value(read_binary(p.count_id, what, i), what, i);
        if(k < 0 || k > 1000000) r.fail(std::string(what) + " " + std::to_string(i) + ": a list of " + std::to_string(k) + " values");
        if(p.role == 0) values->push_back(double(k));
        for(std::int64_t c = 0; c < k; ++c)
        {
          if(p.role == 4)
          {
            const std::int64_t v = format == 0 ? r.signed_integer(read_ascii(what, i), "vertex index")
                                               : integer_value(read_binary(p.type_id, what, i), what, i);
            corners.push_back(v);
          }
          else
          {
            const double x = format == 0 ? r.coordinate(read_ascii(what, i), "value") : read_binary(p.type_id, what, i);
            if(!std::isfinite(x)) r.fail(std::string(what) + " " + std::to_string(i) + ": a value is not finite");
            if(p.role == 0) values->push_back(x);
          }
        }
        if(p.role == 4) has_list = true;
      }
      if(keeping)
      {
        if(values->size() > std::numeric_limits<std::uint32_t>::max()) r.fail("too many property values");
        starts->push_back(std::uint32_t(values->size()));
      }
      if(color_out) color_out->push_back(color);
      if(is_vertex)
      {
        if(seen != 3) r.fail("the vertex element needs properties x, y and z");
        r.add_vertex(xyz[0], xyz[1], xyz[2]);
      }
      if(is_face)
      {
        if(!has_list) r.fail("the face element needs a vertex_indices list");
        for(std::int64_t v : corners)
          if(v < 0) r.fail("face " + std::to_string(face) + " refers to vertex " + std::to_string(v) + ", a negative index");
        r.add_face(corners, face++);
      }
    }
  }
  return r.finish("ply", "");
}

// STL, ASCII ("solid" ... "facet normal" ... "vertex x y z" ...) or binary
// (an 80-byte header, a triangle count, 50 bytes a triangle): a triangle
// soup, every triangle with its own three vertices (prepare_mesh() welds
// them into a mesh).
template <class = void>
inline Mesh_file read_stl(Mesh_file_reader& r)
{
  std::istream& in = r.in();
  const std::uint64_t size = r.size();
  // Binary if the size is what the count in the header says (an ASCII file
  // may start with "solid" too, and some binary ones do).
  bool binary = false;
  std::uint32_t count = 0;
  if(size >= 84)
  {
    char header[84];
    in.read(header, 84);
    std::memcpy(&count, header + 80, 4);
    binary = in && size == 84 + 50 * std::uint64_t(count);
    in.clear();
    in.seekg(0);
  }
  std::vector<std::int64_t> corners;
  if(binary)
  {
    in.seekg(84);
    r.reserve(3 * std::uint64_t(count), count);
    std::vector<char> record(50);
    for(std::uint32_t f = 0; f < count; ++f)
    {
      if(!in.read(record.data(), 50)) r.fail("the file ends inside triangle " + std::to_string(f));
      corners.clear();
      for(int c = 0; c < 3; ++c)
      {
        float p[3];
        std::memcpy(p, record.data() + 12 + 12 * c, 12);
        for(float x : p)
          if(!std::isfinite(x)) r.fail("triangle " + std::to_string(f) + ": a coordinate is not finite");
        r.add_vertex(double(p[0]), double(p[1]), double(p[2]));
        corners.push_back(std::int64_t(3 * f) + c);
      }
      r.add_face(corners, f);
    }
    r.file().binary = true;
    return r.finish("stl", "");
  }
  std::vector<std::string> w;
  if(!r.next_words(w) || w[0] != "solid") r.fail("not an STL file (no 'solid' first line, and not the size of a binary one)");
  std::size_t face = 0;
  bool in_facet = false;
  while(r.next_words(w))
  {
    if(w[0] == "facet")
    {
      if(in_facet) r.fail("'facet' inside a facet");
      in_facet = true;
      corners.clear();
    }
    else if(w[0] == "vertex")
    {
      if(!in_facet) r.fail("'vertex' outside a facet");
      if(w.size() != 4) r.fail("a vertex line is 'vertex X Y Z'");
      corners.push_back(std::int64_t(r.vertex_count()));
      r.add_vertex(r.coordinate(w[1], "coordinate"), r.coordinate(w[2], "coordinate"), r.coordinate(w[3], "coordinate"));
    }
    else if(w[0] == "endfacet")
    {
      if(!in_facet) r.fail("'endfacet' outside a facet");
      r.add_face(corners, face++);
      in_facet = false;
    }
    else if(w[0] == "endsolid") break;
    else if(w[0] == "outer" || w[0] == "endloop") continue;
    else r.fail("unknown STL line '" + Mesh_file_reader::clip(w[0]) + "'");
  }
  if(in_facet) r.fail("the file ends inside a facet");
  return r.finish("stl", "");
}

// The format of a path by its extension ("off", "obj", "ply", "stl"), or "".
template <class = void>
inline std::string mesh_format_of(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? std::string() : path.substr(dot + 1);
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == "off" || ext == "obj" || ext == "ply" || ext == "stl" ? ext : std::string();
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingIO
/// Reads a polygon mesh in the format `format` (`"off"`, `"obj"`, `"ply"`
/// or `"stl"`) from `in`, which holds `size` bytes, strictly (see
/// `read_mesh_file()`); messages name `name`. `in` must be opened in
/// binary mode for binary PLY and STL.
/// \throws Invalid_input naming `name`, the line (binary files: the
///         element) and the cause
template <class = void>
inline Mesh_file read_mesh(std::istream& in, const std::string& format, const std::string& name, std::uint64_t size)
{
  internal::Mesh_file_reader r(name, in, size);
  if(format == "off") return internal::read_off(r);
  if(format == "obj") return internal::read_obj(r);
  if(format == "ply") return internal::read_ply(r);
  if(format == "stl") return internal::read_stl(r);
  throw Invalid_input(name + ": unsupported format '" + format + "' (use off, obj, ply or stl)");
}

/// \ingroup PkgPoissonMeshEditingIO
/// Reads a polygon mesh file (`.off`, `.obj`, `.ply`, `.stl`; PLY and STL
/// ASCII or binary) into index arrays and attributes, strictly:
/// coordinates must be finite numbers, indices integers in range, faces of
/// at least three corners; memory grows with the file's content, and a
/// header count the file cannot hold is refused. Vertex order and face
/// order are the file's. The polygons may be of any size and the mesh need
/// not be manifold: `prepare_mesh()` (prepare_mesh.h) repairs what can be
/// repaired.
/// \throws Invalid_input naming the file, the line (binary files: the
///         element) and the cause
template <class = void>
inline Mesh_file read_mesh_file(const std::string& path)
{
  const std::string ext = internal::mesh_format_of(path);
  if(ext.empty()) throw Invalid_input(path + ": unsupported file type (use .off, .obj, .ply or .stl)");
  std::error_code ec;
  if(std::filesystem::is_directory(path, ec)) throw Invalid_input(path + ": is a folder, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Invalid_input(path + ": cannot open the file");
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  in.seekg(0, std::ios::beg);
  if(end < 0 || !in) throw Invalid_input(path + ": cannot read the file (a folder?)");
  return read_mesh(in, ext, path, std::uint64_t(end));
}

namespace internal {
// A triangle mesh's arrays from a file's contents, or the error naming the
// first face that is not a triangle.
template <class = void>
inline Indexed_shape triangles_of(Mesh_file&& file, const std::string& name)
{
  for(std::size_t f = 0; f < file.number_of_faces(); ++f)
    if(file.degree(f) != 3)
      throw Invalid_input(name + ": face " + std::to_string(f) + " has " + std::to_string(file.degree(f)) +
                          " vertices; only triangle meshes are supported here (prepare_mesh() triangulates)");
  Indexed_shape s;
  s.triangles = file.triangles();
  s.points.swap(file.points);
  return s;
}
} // namespace internal

/// \ingroup PkgPoissonMeshEditingIO
/// Reads a triangle mesh in the format `format` from `in` (see
/// `read_mesh()`): the same reader, and every face must be a triangle.
/// \throws Invalid_input naming `name`, the line and the cause
template <class = void>
inline Indexed_shape read_triangle_mesh(std::istream& in, const std::string& format, const std::string& name,
                                        std::uint64_t size)
{
  return internal::triangles_of(read_mesh(in, format, name, size), name);
}

/// \ingroup PkgPoissonMeshEditingIO
/// Reads a triangle mesh file (`.off`, `.obj`, `.ply`, `.stl`) into index
/// arrays, strictly (see `read_mesh_file()`); every face must be a
/// triangle.
/// \throws Invalid_input naming the file, the line (binary files: the
///         element) and the cause
template <class = void>
inline Indexed_shape read_triangle_mesh_file(const std::string& path)
{
  return internal::triangles_of(read_mesh_file(path), path);
}

} // namespace Poisson_mesh_editing

#endif // PME_IO_MESH_FILE_H
