// Copyright (c) 2026 The Poisson_mesh_editing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PME_IO_MESH_FILE_H
#define PME_IO_MESH_FILE_H

/// \file mesh_file.h
/// A strict reader of triangle mesh files (OFF, OBJ, ASCII and binary PLY)
/// into index arrays.

// Written for input that may be hostile: every number is read whole (an
// index is an integer in range, a coordinate a finite number), every error
// names the file, the line (or, in binary PLY, the element) and the cause,
// and memory grows with what the file holds, never with what its header
// claims (a count larger than the file could hold is refused before
// anything is allocated for it).

#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/types.h>

#include <Eigen/Core>

#include <algorithm>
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

  // The next line's words, comments (from '#') dropped; false at the end.
  bool next_words(std::vector<std::string>& words)
  {
    std::string line;
    while(std::getline(in_, line))
    {
      ++line_;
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

  // A whole token as a finite coordinate.
  double coordinate(const std::string& w, const char* what) const
  {
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    if(w.empty() || end != w.c_str() + w.size()) fail(std::string(what) + " '" + clip(w) + "' is not a number");
    if(!std::isfinite(x) || errno == ERANGE)
      fail(std::string(what) + " '" + clip(w) + "' is not a finite number in double precision");
    return x;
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
  // matrix that finish() returns, and each face is checked as it is read,
  // so that no second copy of the positions and no per-face line numbers
  // are held (at 10M vertices: 240 MB and 160 MB).
  void reserve(std::uint64_t vertices, std::uint64_t faces)
  {
    if(vertices == 0) return; // finish() reports the missing vertices first
    declared_vertices_ = std::size_t(vertices);
    matrix_.resize(Eigen::Index(vertices), 3);
    faces_.reserve(std::size_t(faces));
  }

  void add_vertex(double x, double y, double z)
  {
    if(declared_vertices_ > 0)
    {
      if(added_ == declared_vertices_) fail("more vertices than the header declares");
      matrix_.row(Eigen::Index(added_++)) << x, y, z;
      return;
    }
    points_.push_back(x);
    points_.push_back(y);
    points_.push_back(z);
  }
  std::size_t vertex_count() const { return declared_vertices_ > 0 ? added_ : points_.size() / 3; }

  void add_face(const std::vector<std::int64_t>& corners, std::size_t face)
  {
    if(corners.size() != 3)
      fail("face " + std::to_string(face) + " has " + std::to_string(corners.size()) +
           " vertices; only triangle meshes are supported");
    faces_.push_back({{int(corners[0]), int(corners[1]), int(corners[2])}});
    if(declared_vertices_ > 0) check_face(faces_.size() - 1, declared_vertices_, "");
    else face_lines_.push_back(line_);
  }

  // Checks every face's indices against the vertex count (OBJ faces may
  // name vertices defined after them) and returns the arrays.
  Indexed_shape finish(const char* index_base_note)
  {
    const std::size_t n = vertex_count();
    if(n == 0) { line_ = 0; fail("no vertex"); }
    Indexed_shape s;
    if(declared_vertices_ > 0)
    {
      if(added_ != declared_vertices_) fail("fewer vertices than the header declares");
      s.points.swap(matrix_);
    }
    else
    {
      for(std::size_t f = 0; f < faces_.size(); ++f)
      {
        line_ = face_lines_[f];
        check_face(f, n, index_base_note);
      }
      s.points.resize(Eigen::Index(n), 3);
      for(std::size_t i = 0; i < n; ++i)
        for(int c = 0; c < 3; ++c) s.points(Eigen::Index(i), c) = points_[3 * i + std::size_t(c)];
    }
    s.triangles = std::move(faces_);
    return s;
  }

  std::size_t& line() { return line_; }
  std::istream& in() { return in_; }
  std::uint64_t size() const { return size_; }

private:
  std::string path_;
  std::istream& in_;
  std::uint64_t size_;
  std::size_t line_ = 0;
  void check_face(std::size_t f, std::size_t n, const char* index_base_note)
  {
    for(int c = 0; c < 3; ++c)
      if(faces_[f][std::size_t(c)] < 0 || std::size_t(faces_[f][std::size_t(c)]) >= n)
        fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(faces_[f][std::size_t(c)]) +
             index_base_note + ", but the file has " + std::to_string(n) + " vertices");
  }

  std::vector<double> points_;             // counts not declared (OBJ)
  Point_matrix matrix_;                    // counts declared: filled in place
  std::size_t declared_vertices_ = 0, added_ = 0;
  std::vector<Triangle> faces_;
  std::vector<std::size_t> face_lines_;    // counts not declared: for the error's line
};

inline Indexed_shape read_off(Mesh_file_reader& r)
{
  std::vector<std::string> w;
  if(!r.next_words(w)) r.fail("empty file");
  // "OFF" (or COFF, NOFF, CNOFF, STOFF...: extra numbers per vertex are skipped), counts on its line or the next.
  std::size_t first = 0;
  const std::string& key = w[0];
  if(key.size() >= 3 && key.compare(key.size() - 3, 3, "OFF") == 0)
  {
    if(key.find("4") != std::string::npos || key.find("n") != std::string::npos)
      r.fail("'" + key + "': only 3D OFF files are supported");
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
  for(std::uint64_t i = 0; i < nv; ++i)
  {
    if(!r.next_words(w)) r.fail("the file ends after " + std::to_string(i) + " of its " + std::to_string(nv) + " vertices");
    if(w.size() < 3) r.fail("vertex " + std::to_string(i) + ": three coordinates expected");
    r.add_vertex(r.coordinate(w[0], "coordinate"), r.coordinate(w[1], "coordinate"), r.coordinate(w[2], "coordinate"));
  }
  std::vector<std::int64_t> corners;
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
  }
  return r.finish(""); // (anything after the faces, such as edges, is not read)
}

inline Indexed_shape read_obj(Mesh_file_reader& r)
{
  std::vector<std::string> w;
  std::vector<std::int64_t> corners;
  std::size_t face = 0;
  while(r.next_words(w))
  {
    if(w[0] == "v")
    {
      if(w.size() < 4) r.fail("vertex " + std::to_string(r.vertex_count()) + ": three coordinates expected");
      r.add_vertex(r.coordinate(w[1], "coordinate"), r.coordinate(w[2], "coordinate"), r.coordinate(w[3], "coordinate"));
    }
    else if(w[0] == "f")
    {
      corners.clear();
      for(std::size_t k = 1; k < w.size(); ++k)
      {
        const std::string index = w[k].substr(0, w[k].find('/')); // "i", "i/t", "i/t/n", "i//n"
        const std::int64_t i = r.signed_integer(index, "vertex index");
        if(i == 0) r.fail("face " + std::to_string(face) + ": vertex index 0 (OBJ counts vertices from 1)");
        // negative: relative to the vertices read so far
        corners.push_back(i > 0 ? i - 1 : std::int64_t(r.vertex_count()) + i);
      }
      r.add_face(corners, face++);
    }
    // vt, vn, g, o, s, usemtl, mtllib, l, p ...: not geometry of a triangle mesh, skipped
  }
  return r.finish(" (counted from 0)");
}

// PLY: ASCII or binary, vertex x y z as any scalar type, faces as a list
// property; other elements and properties are skipped.
inline Indexed_shape read_ply(Mesh_file_reader& r)
{
  struct Property
  {
    std::string name, type, count_type; // count_type set: a list
    // Resolved once from the header, so that the values are read without
    // comparing strings: the type codes of type_code(), and what the
    // property is (0 other, 1 x, 2 y, 3 z, 4 a face's vertex indices).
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
  auto header_line = [&]() {
    if(!std::getline(in, line)) r.fail("the header has no end_header");
    ++r.line();
    if(!line.empty() && line.back() == '\r') line.pop_back();
    Mesh_file_reader::split(line, w);
  };
  header_line();
  if(w.size() != 1 || w[0] != "ply") r.fail("not a PLY file (no 'ply' first line)");
  int format = -1; // 0 ascii, 1 little endian, 2 big endian
  std::vector<Element> elements;
  for(;;)
  {
    header_line();
    if(w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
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
    if(vertex_elements == 1 && face_elements <= 1) r.reserve(nv, nf);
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
      if(!std::getline(in, line)) r.fail(std::string("the file ends inside ") + what + " " + std::to_string(index));
      ++r.line();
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
    for(Property& p : e.properties)
      p.role = is_vertex && p.count_type.empty() && (p.name == "x" || p.name == "y" || p.name == "z") ? 1 + (p.name[0] - 'x')
               : is_face && !p.count_type.empty() && (p.name == "vertex_indices" || p.name == "vertex_index") ? 4
                                                                                                             : 0;
    const char* what = is_vertex ? "vertex" : is_face ? "face" : "element";
    for(std::uint64_t i = 0; i < e.count; ++i)
    {
      double xyz[3] = {0.0, 0.0, 0.0};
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
          continue;
        }
        const std::int64_t k = format == 0 ? r.signed_integer(read_ascii(what, i), "list length")
                                           : integer_value(read_binary(p.count_id, what, i), what, i);
        if(k < 0 || k > 1000000) r.fail(std::string(what) + " " + std::to_string(i) + ": a list of " + std::to_string(k) + " values");
        const bool indices = p.role == 4;
        for(std::int64_t c = 0; c < k; ++c)
        {
          std::int64_t v = 0;
          if(format == 0) v = r.signed_integer(read_ascii(what, i), "vertex index");
          else v = integer_value(read_binary(p.type_id, what, i), what, i);
          if(indices) corners.push_back(v);
        }
        if(indices) has_list = true;
      }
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
  return r.finish("");
}

} // namespace internal

/// \ingroup PkgPoissonMeshEditingIO
/// Reads a triangle mesh in the format `format` (`"off"`, `"obj"` or
/// `"ply"`) from `in`, which holds `size` bytes, strictly (see
/// `read_triangle_mesh_file()`); messages name `name`. For PLY, `in` must
/// be opened in binary mode.
/// \throws Invalid_input naming `name`, the line (binary PLY: the element)
///         and the cause
inline Indexed_shape read_triangle_mesh(std::istream& in, const std::string& format, const std::string& name,
                                        std::uint64_t size)
{
  internal::Mesh_file_reader r(name, in, size);
  if(format == "off") return internal::read_off(r);
  if(format == "obj") return internal::read_obj(r);
  if(format == "ply") return internal::read_ply(r);
  throw Invalid_input(name + ": unsupported format '" + format + "' (use off, obj or ply)");
}

/// \ingroup PkgPoissonMeshEditingIO
/// Reads a triangle mesh file (`.off`, `.obj`, `.ply`, ASCII or binary
/// PLY) into index arrays, strictly: coordinates must be finite numbers,
/// indices integers in range, faces triangles; memory grows with the
/// file's content, and a header count the file cannot hold is refused.
/// Vertex order and face order are the file's.
/// \throws Invalid_input naming the file, the line (binary PLY: the
///         element) and the cause
inline Indexed_shape read_triangle_mesh_file(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? std::string() : path.substr(dot + 1);
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if(ext != "off" && ext != "obj" && ext != "ply")
    throw Invalid_input(path + ": unsupported file type (use .off, .obj or .ply)");
  std::error_code ec;
  if(std::filesystem::is_directory(path, ec)) throw Invalid_input(path + ": is a folder, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Invalid_input(path + ": cannot open the file");
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  in.seekg(0, std::ios::beg);
  if(end < 0 || !in) throw Invalid_input(path + ": cannot read the file (a folder?)");
  return read_triangle_mesh(in, ext, path, std::uint64_t(end));
}

} // namespace Poisson_mesh_editing

#endif // PME_IO_MESH_FILE_H
