// Shared pieces of the command-line tools: reading a mesh with a clear
// error, writing atomically (a complete new file or none: never a partial
// one, never the loss of a file that was there), and a progress bar.
#ifndef PME_TOOL_SUPPORT_H
#define PME_TOOL_SUPPORT_H

#include <Poisson_mesh_editing/IO/mesh_file.h>
#include <Poisson_mesh_editing/IO/write_mesh_file.h>
#include <Poisson_mesh_editing/exceptions.h>
#include <Poisson_mesh_editing/prepare_mesh.h>
#include <Poisson_mesh_editing/types.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <limits>
#include <utility>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace pme_tool {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// An error the tool reports as one line on stderr, exit code 1.
struct Tool_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// A number as the tools print it (up to 12 significant digits: 1.0000000001
// stays itself, where std::to_string would print 1.000000).
inline std::string number_text(double x)
{
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

inline bool has_mesh_extension(const std::string& path)
{
  return !Poisson_mesh_editing::internal::mesh_format_of(path).empty();
}

// Whether triangles over n vertices form an oriented manifold mesh (as
// CGAL's is_polygon_soup_a_polygon_mesh decides: every oriented edge used
// once, so an edge has at most two faces, of opposite orientations; the
// faces around each vertex one fan), by sorting instead of a std::set of
// edges: a 10M-vertex mesh has 60M oriented edges, 2.9 GB in a set.
// Returns the first offending vertex, or -1.
inline long first_non_manifold_vertex(const std::vector<Poisson_mesh_editing::Triangle>& faces, std::size_t n)
{
  // Around each vertex v, per face (v, a, b): the pair (a, b). A fan is
  // walked from face to face: the next face around v has a == this b.
  std::vector<std::size_t> start(n + 1, 0);
  for(const auto& t : faces)
    for(int c = 0; c < 3; ++c) ++start[std::size_t(t[c]) + 1];
  for(std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<std::pair<int, int>> around(start[n]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for(const auto& t : faces)
      for(int c = 0; c < 3; ++c) around[fill[std::size_t(t[c])]++] = {t[(c + 1) % 3], t[(c + 2) % 3]};
  }
  std::vector<char> seen;
  for(std::size_t v = 0; v < n; ++v)
  {
    const auto first = around.begin() + std::ptrdiff_t(start[v]), last = around.begin() + std::ptrdiff_t(start[v + 1]);
    if(first == last) continue;
    std::sort(first, last);
    // the oriented edge (v, a) once: no two faces with the same a
    for(auto it = first; it + 1 != last; ++it)
      if(it->first == (it + 1)->first) return long(v);
    const std::size_t k = std::size_t(last - first);
    seen.assign(k, 0);
    auto find = [&](int a) -> std::ptrdiff_t {
      const auto it = std::lower_bound(first, last, std::make_pair(a, std::numeric_limits<int>::min()));
      return it != last && it->first == a ? it - first : -1;
    };
    // forward from the first face, then backward (the face whose b is this a)
    std::size_t reached = 0;
    for(std::ptrdiff_t f = 0; f >= 0 && !seen[std::size_t(f)]; f = find(first[f].second))
    {
      seen[std::size_t(f)] = 1;
      ++reached;
    }
    if(reached < k)
    {
      std::vector<std::ptrdiff_t> by_b(k);
      for(std::size_t q = 0; q < k; ++q) by_b[q] = std::ptrdiff_t(q);
      std::sort(by_b.begin(), by_b.end(), [&](std::ptrdiff_t x, std::ptrdiff_t y) { return first[x].second < first[y].second; });
      auto find_b = [&](int a) -> std::ptrdiff_t {
        const auto it = std::lower_bound(by_b.begin(), by_b.end(), a,
                                         [&](std::ptrdiff_t x, int value) { return first[x].second < value; });
        return it != by_b.end() && first[*it].second == a ? *it : -1;
      };
      for(std::ptrdiff_t f = find_b(first[0].first); f >= 0 && !seen[std::size_t(f)]; f = find_b(first[f].first))
      {
        seen[std::size_t(f)] = 1;
        ++reached;
      }
      if(reached < k) return long(v); // two fans (or more) at v
    }
  }
  return -1;
}

// A mesh as a tool reads it: the triangle mesh the algorithm gets and the
// repaired file it came from, into which the result is written back (its
// own polygons, vertices and attributes).
struct Input_mesh
{
  std::string path;
  Mesh mesh;
  Poisson_mesh_editing::Prepared_mesh prepared;
};

// The Surface_mesh of index arrays, vertex i the i-th (the order the
// algorithms' results come back in).
inline Mesh mesh_of(const Poisson_mesh_editing::Indexed_shape& s, const std::string& path)
{
  std::vector<Point> points;
  points.reserve(std::size_t(s.points.rows()));
  for(Eigen::Index i = 0; i < s.points.rows(); ++i) points.emplace_back(s.points(i, 0), s.points(i, 1), s.points(i, 2));
  // Fixed-size polygons: no allocation per face (a 10M-vertex mesh has 20M faces).
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(s.triangles.size());
  for(const auto& t : s.triangles) polygons.push_back({{std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])}});
  const long bad = first_non_manifold_vertex(s.triangles, points.size());
  if(bad >= 0)
    throw Tool_error(path + ": the faces do not form an oriented manifold mesh at vertex " + std::to_string(bad) +
                     " (please report this: the repairs should have made one)");
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
  return m;
}

// Reads a mesh file with the library's strict reader (every error names
// the file, the line or element and the cause), then repairs it
// (prepare_mesh(): coincident points merged, degenerate faces removed,
// faces oriented, non-manifold vertices split, polygons triangulated),
// saying each repair on stderr as "TOOL: repaired: ...". Without `repair`
// (--no-repair) a file that needs one is refused, naming the fault and the
// option. The mesh keeps the file's vertex and face order where nothing was
// repaired (two files with the same face lists give compatible meshes).
inline Poisson_mesh_editing::Mesh_file read_file(const std::string& path)
{
  if(!has_mesh_extension(path)) throw Tool_error(path + ": unsupported file type (use .off, .obj, .ply or .stl)");
  try
  {
    Poisson_mesh_editing::Mesh_file file = Poisson_mesh_editing::read_mesh_file(path);
    Poisson_mesh_editing::check_coordinates(file.points, path);
    return file;
  }
  catch(const Poisson_mesh_editing::Invalid_input& e)
  {
    throw Tool_error(e.what());
  }
}

// A file read (read_file()) prepared as read_input_mesh() does.
inline Input_mesh prepare_input(Poisson_mesh_editing::Mesh_file file, const std::string& path, const char* tool,
                                bool repair = true)
{
  Input_mesh in;
  in.path = path;
  try
  {
    Poisson_mesh_editing::Mesh_preparation_settings settings;
    if(!repair) settings = {false, false, false, false};
    in.prepared = Poisson_mesh_editing::prepare_mesh(std::move(file), settings, path);
  }
  catch(const Poisson_mesh_editing::Invalid_input& e)
  {
    throw Tool_error(std::string(e.what()) + (repair ? "" : " (repaired without --no-repair)"));
  }
  for(const std::string& line : in.prepared.report.lines())
    std::cerr << tool << ": repaired " << path << ": " << line << "\n";
  in.mesh = mesh_of(in.prepared.mesh, path);
  Poisson_mesh_editing::Point_matrix().swap(in.prepared.mesh.points); // the Surface_mesh holds them now
  return in;
}

inline Input_mesh read_input_mesh(const std::string& path, const char* tool, bool repair = true)
{
  return prepare_input(read_file(path), path, tool, repair);
}

// Whether two files have the same vertex count and the same polygons,
// corner for corner (two poses of one mesh).
inline bool same_polygons(const Poisson_mesh_editing::Mesh_file& a, const Poisson_mesh_editing::Mesh_file& b)
{
  return a.number_of_vertices() == b.number_of_vertices() && a.face_start == b.face_start && a.corners == b.corners;
}

// `in.mesh` with the positions of `other` (a file with the same polygons,
// same_polygons()): the repairs made on `in` made on `other` the same way,
// so that the two meshes have the same triangles.
inline Mesh with_positions_of(const Input_mesh& in, const Poisson_mesh_editing::Mesh_file& other, const std::string& path,
                              bool repair)
{
  Poisson_mesh_editing::Point_matrix X;
  try
  {
    X = Poisson_mesh_editing::prepared_positions(in.prepared, other, path);
  }
  catch(const Poisson_mesh_editing::Invalid_input& e)
  {
    throw Tool_error(std::string(e.what()) + (repair ? "" : " (repaired without --no-repair)"));
  }
  Mesh m = in.mesh;
  for(Mesh::Vertex_index v : m.vertices())
    m.point(v) = Point(X(Eigen::Index(v.idx()), 0), X(Eigen::Index(v.idx()), 1), X(Eigen::Index(v.idx()), 2));
  return m;
}

// The vertex of `in.mesh` that vertex `k` of the file read became (its
// first copy if it was split), or -1 if it is on no face.
inline long mesh_vertex(const Input_mesh& in, std::size_t k)
{
  const std::vector<int>& merged = in.prepared.merged_vertex_of;
  if(k >= merged.size()) return -1;
  const std::vector<int>& of = in.prepared.vertex_of;
  const auto it = std::find(of.begin(), of.end(), merged[k]);
  return it == of.end() ? -1 : long(it - of.begin());
}

// The positions of a mesh, in vertex order.
inline Poisson_mesh_editing::Point_matrix points_of(const Mesh& m)
{
  Poisson_mesh_editing::Point_matrix X(Eigen::Index(m.number_of_vertices()), 3);
  Eigen::Index i = 0;
  for(Mesh::Vertex_index v : m.vertices())
  {
    const Point& p = m.point(v);
    X.row(i++) = Eigen::RowVector3d(p.x(), p.y(), p.z());
  }
  return X;
}

// A mesh as a file with no attributes (the tools' results that have no
// input file's connectivity: a merge, a generated shape).
inline Poisson_mesh_editing::Mesh_file file_of(const Mesh& m)
{
  Poisson_mesh_editing::Mesh_file f;
  f.points = points_of(m);
  for(Mesh::Face_index face : m.faces())
  {
    for(Mesh::Vertex_index v : vertices_around_face(m.halfedge(face), m)) f.corners.push_back(int(v.idx()));
    f.face_start.push_back(std::uint32_t(f.corners.size()));
  }
  return f;
}

// How a tool writes its output: --ascii / --binary for PLY and STL (by
// default the input's encoding when it was of the same format, else binary).
struct Write_options
{
  int binary = -1; // -1: as the input (or binary), 0: ASCII, 1: binary
  Poisson_mesh_editing::Mesh_write_options for_file(const std::string& path, const Poisson_mesh_editing::Mesh_file& input) const
  {
    Poisson_mesh_editing::Mesh_write_options o;
    const std::string format = Poisson_mesh_editing::internal::mesh_format_of(path);
    o.binary = binary >= 0 ? binary == 1 : (input.format == format ? input.binary || (format != "ply" && format != "stl") : true);
    return o;
  }
};

// A tool's main: runs `body` and turns any exception into one line on
// stderr, "NAME: message", and exit code 1.
template <class Body>
int run_tool(const char* name, Body&& body)
{
  try
  {
    return body();
  }
  catch(const std::exception& e)
  {
    std::cerr << name << ": " << e.what() << "\n";
  }
  return 1;
}

// An output file staged beside its target: written to a new file in the
// target's folder, flushed, checked and synced (finish()), then renamed
// over the target (publish()). On any failure the staged file is removed
// and the target is as it was; a file that was there is never truncated or
// deleted. A target that exists and is not a regular file (a device, a
// pipe) is written in place, never removed nor replaced.
class Staged_file
{
public:
  explicit Staged_file(std::string target) : target_(std::move(target))
  {
    struct stat st;
    const bool exists = ::stat(target_.c_str(), &st) == 0;
    if(exists && S_ISDIR(st.st_mode)) throw Tool_error(target_ + ": is a folder, not a file");
    if(exists && !S_ISREG(st.st_mode))
    {
      direct_ = true;
      stream_.open(target_, std::ios::binary);
      if(!stream_) fail("cannot open the file");
      return;
    }
    // Follow a symbolic link, so that the file it names is replaced, not the link.
    std::string real = target_;
    if(char* r = ::realpath(target_.c_str(), nullptr)) { real = r; std::free(r); }
    final_ = real;
    const std::size_t slash = real.find_last_of('/');
    const std::string dir = slash == std::string::npos ? std::string(".") : real.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? real : real.substr(slash + 1);
    std::string pattern = (slash == std::string::npos ? std::string() : dir) + "." + base + ".pme-XXXXXX";
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    const int fd = ::mkstemp(buf.data());
    if(fd < 0) fail("cannot create a file in its folder");
    staged_ = buf.data();
    // The permissions the target has, or a new file's.
    mode_t mode = 0;
    if(exists) mode = st.st_mode & 07777;
    else
    {
      const mode_t mask = ::umask(0);
      ::umask(mask);
      mode = 0666 & ~mask;
    }
    ::fchmod(fd, mode);
    ::close(fd);
    stream_.open(staged_, std::ios::binary | std::ios::trunc);
    if(!stream_) fail("cannot write the file");
  }

  Staged_file(const Staged_file&) = delete;
  Staged_file& operator=(const Staged_file&) = delete;

  ~Staged_file()
  {
    if(!staged_.empty() && !published_) std::remove(staged_.c_str());
  }

  std::ostream& stream() { return stream_; }
  const std::string& target() const { return target_; }

  // Flushes, checks and syncs what was written; throws (and removes the
  // staged file) if anything failed, e.g. on a full disk.
  void finish()
  {
    errno = 0;
    stream_.flush();
    const bool good = stream_.good();
    stream_.close();
    if(!good || stream_.fail()) fail("cannot write the file");
    if(direct_) return;
    const int fd = ::open(staged_.c_str(), O_RDONLY);
    if(fd < 0 || ::fsync(fd) != 0)
    {
      if(fd >= 0) ::close(fd);
      fail("cannot write the file");
    }
    ::close(fd);
  }

  // Moves the finished file over the target.
  void publish()
  {
    if(direct_) return;
    errno = 0;
    if(std::rename(staged_.c_str(), final_.c_str()) != 0) fail("cannot replace the file");
    published_ = true;
  }

private:
  [[noreturn]] void fail(const std::string& what)
  {
    const int e = errno;
    if(stream_.is_open()) stream_.close();
    if(!staged_.empty()) { std::remove(staged_.c_str()); staged_.clear(); }
    throw Tool_error(target_ + ": " + what + (e != 0 ? std::string(" (") + std::strerror(e) + ")" : std::string()));
  }

  std::string target_, final_, staged_;
  std::ofstream stream_;
  bool direct_ = false, published_ = false;
};

inline std::string lower_extension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? std::string() : path.substr(dot + 1);
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// A result with a coordinate that is not finite, or beyond what the tools
// read back, is refused before anything is written; so is an empty one.
inline void check_finite_result(const std::string& path, const Poisson_mesh_editing::Mesh_file& f)
{
  try
  {
    Poisson_mesh_editing::check_coordinates(f.points, path + ": the result");
  }
  catch(const Poisson_mesh_editing::Invalid_input& e)
  {
    throw Tool_error(std::string(e.what()) + "; nothing written");
  }
  if(f.number_of_faces() == 0) throw Tool_error(path + ": the result has no face; nothing written");
}

// Writes `f` into a staged file in the format of the target's extension,
// saying on stderr what the format cannot hold; finish() is the caller's.
inline void write_file_to(Staged_file& file, const Poisson_mesh_editing::Mesh_file& f,
                          const Poisson_mesh_editing::Mesh_write_options& options, const char* tool)
{
  Poisson_mesh_editing::Mesh_write_report report;
  try
  {
    report = Poisson_mesh_editing::write_mesh(file.stream(), f, lower_extension(file.target()), options);
  }
  catch(const Poisson_mesh_editing::Invalid_input& e)
  {
    throw Tool_error(file.target() + ": " + e.what());
  }
  if(!file.stream())
  {
    file.finish(); // throws with the stream's failure
    throw Tool_error(file.target() + ": cannot write the file");
  }
  static std::vector<std::string> said; // once per run (a morph writes many frames)
  for(const std::string& line : report.dropped)
    if(std::find(said.begin(), said.end(), line) == said.end())
    {
      said.push_back(line);
      std::cerr << tool << ": " << line << "\n";
    }
}

// Writes `f` to `path` (format by extension), atomically: the file at
// `path` is either the whole new mesh or what it was before.
inline void write_file(const std::string& path, const Poisson_mesh_editing::Mesh_file& f,
                       const Poisson_mesh_editing::Mesh_write_options& options, const char* tool)
{
  if(!has_mesh_extension(path)) throw Tool_error(path + ": unsupported output type (use .off, .obj, .ply or .stl)");
  check_finite_result(path, f);
  Staged_file file(path);
  write_file_to(file, f, options, tool);
  file.finish();
  file.publish();
}

// The result of a tool that keeps its input's connectivity (morph, deform,
// denoise), written back into the input's file: its polygons, vertices and
// attributes, the positions of `result` (whose vertices are `in.mesh`'s).
inline Poisson_mesh_editing::Mesh_file written_file(const Input_mesh& in, const Mesh& result)
{
  try
  {
    return in.prepared.written(points_of(result));
  }
  catch(const Poisson_mesh_editing::Invalid_input& e)
  {
    throw Tool_error(in.path + ": " + e.what());
  }
}

inline void write_result(const std::string& path, const Input_mesh& in, const Mesh& result, const Write_options& w,
                         const char* tool)
{
  const Poisson_mesh_editing::Mesh_file f = written_file(in, result);
  write_file(path, f, w.for_file(path, in.prepared.file), tool);
}

// A mesh without an input file (a merge, a generated shape).
inline void write_mesh(const std::string& path, const Mesh& m, const Write_options& w = Write_options(),
                       const char* tool = "")
{
  write_file(path, file_of(m), w.for_file(path, Poisson_mesh_editing::Mesh_file()), tool);
}

// Several meshes written all or nothing: every file is staged and finished
// before the first is published.
class Staged_meshes
{
public:
  void add(const std::string& path, const Poisson_mesh_editing::Mesh_file& f,
           const Poisson_mesh_editing::Mesh_write_options& options, const char* tool)
  {
    if(!has_mesh_extension(path)) throw Tool_error(path + ": unsupported output type (use .off, .obj, .ply or .stl)");
    check_finite_result(path, f);
    files_.push_back(std::make_unique<Staged_file>(path));
    write_file_to(*files_.back(), f, options, tool);
    files_.back()->finish();
  }
  // Publishes all; if a rename fails, says which files were replaced.
  void publish()
  {
    for(std::size_t i = 0; i < files_.size(); ++i)
    {
      try
      {
        files_[i]->publish();
      }
      catch(const Tool_error& e)
      {
        throw Tool_error(std::string(e.what()) + "; " + std::to_string(i) + " of " + std::to_string(files_.size()) +
                         " files were written before it, the others are as they were");
      }
    }
  }
  std::size_t size() const { return files_.size(); }

private:
  std::vector<std::unique_ptr<Staged_file>> files_;
};

// A progress bar on stderr, drawn only when stderr is a terminal.
class Progress_bar
{
public:
  explicit Progress_bar(std::string label) : label_(std::move(label)), active_(isatty(STDERR_FILENO) == 1) {}
  void operator()(std::size_t done, std::size_t total)
  {
    if(!active_ || total == 0) return;
    const int width = 40, filled = int(width * done / total);
    std::fprintf(stderr, "\r%s [%s%s] %zu/%zu", label_.c_str(), std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(width - filled), ' ').c_str(), done, total);
    if(done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

private:
  std::string label_;
  bool active_;
};

} // namespace pme_tool

#endif
