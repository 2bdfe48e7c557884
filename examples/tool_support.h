// Shared pieces of the command-line tools: reading a mesh with a clear
// error, writing without leaving partial files, and a progress bar.
#ifndef PME_TOOL_SUPPORT_H
#define PME_TOOL_SUPPORT_H

#include <Poisson_mesh_editing/exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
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

inline bool has_mesh_extension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  if(dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == "off" || ext == "obj" || ext == "ply";
}

// Reads a triangle mesh, keeping the file's vertex and face order (so two
// files with the same face lists give compatible meshes).
inline Mesh read_triangle_mesh(const std::string& path)
{
  if(!has_mesh_extension(path)) throw Tool_error(path + ": unsupported file type (use .off, .obj or .ply)");
  {
    std::ifstream probe(path);
    if(!probe) throw Tool_error(path + ": cannot open the file");
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)) || points.empty())
    throw Tool_error(path + ": not a readable mesh (bad syntax, or a coordinate that is not a number)");
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()) || !std::isfinite(points[i].z()))
      throw Tool_error(path + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    if(polygons[f].size() != 3)
      throw Tool_error(path + ": face " + std::to_string(f) + " has " + std::to_string(polygons[f].size()) +
                       " vertices; only triangle meshes are supported");
    for(std::size_t v : polygons[f])
      if(v >= points.size())
        throw Tool_error(path + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                         ", out of range");
  }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    throw Tool_error(path + ": the faces do not form an oriented manifold mesh");
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
  return m;
}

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

// Writes `m` to `path` (format by extension); on failure removes what was
// written and throws.
inline void write_mesh(const std::string& path, const Mesh& m)
{
  if(!has_mesh_extension(path)) throw Tool_error(path + ": unsupported output type (use .off, .obj or .ply)");
  if(!CGAL::IO::write_polygon_mesh(path, m, CGAL::parameters::stream_precision(17)))
  {
    std::remove(path.c_str());
    throw Tool_error(path + ": cannot write the file");
  }
}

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
