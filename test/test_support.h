// Shared helpers of the test programs: the mesh types every template test
// runs on, building meshes from soups and files, and the shared data folder.
#ifndef PME_TEST_SUPPORT_H
#define PME_TEST_SUPPORT_H

#include <Poisson_mesh_editing/Indexed_mesh.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#ifdef PME_TEST_OPENMESH
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <CGAL/boost/graph/properties_TriMesh_ArrayKernelT.h>
#endif

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace pme_test {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface_mesh = CGAL::Surface_mesh<Point>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
#ifdef PME_TEST_OPENMESH
// Double-precision points: OpenMesh's default traits store floats, which
// alone limits any reconstruction to about 1e-7 of the diagonal.
struct OpenMesh_double_traits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using OpenMesh_tri = OpenMesh::TriMesh_ArrayKernelT<OpenMesh_double_traits>;
#define PME_TEST_MESH_TYPES pme_test::Surface_mesh, pme_test::Polyhedron, pme_test::OpenMesh_tri
#else
#define PME_TEST_MESH_TYPES pme_test::Surface_mesh, pme_test::Polyhedron
#endif
#ifdef PME_TEST_ONE_MESH_TYPE
// The sanitizer preset: the mesh-generic tests on Surface_mesh only (the
// index-level cores, where memory errors would be, are the same for every
// mesh type; release runs all of them).
#undef PME_TEST_MESH_TYPES
#define PME_TEST_MESH_TYPES pme_test::Surface_mesh
#endif

// Relative tolerance of an exact reconstruction written through the mesh's
// default point map, the same for every mesh type: CGAL 5.5's OpenMesh
// point map casts to float in put(), but the library reads and writes an
// OpenMesh with Vec3d points at double precision by itself
// (vertex_point_map_of), so the OpenMesh cases meet 1e-9 too.
template <class Mesh> constexpr double exact_tolerance() { return 1e-9; }

// The shared data folder, or "" when it is absent.
inline std::string data_dir()
{
  const char* env = std::getenv("PME_DATA_DIR");
  std::string dir = env ? env : PME_DEFAULT_DATA_DIR;
  std::ifstream probe(dir + "/SOURCES.md");
  return probe ? dir : std::string();
}

// Reads a polygon file into any FaceGraph, keeping the file's vertex and
// face order. Returns false when the file cannot be read.
template <class Mesh>
bool read_mesh(const std::string& path, Mesh& m)
{
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  if(!CGAL::IO::read_polygon_soup(path, pts, polys) || pts.empty()) return false;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, m);
  return num_faces(m) == polys.size();
}

template <class Mesh>
Mesh make_mesh(const Poisson_mesh_editing::Triangle_soup& s)
{
  Mesh m;
  Poisson_mesh_editing::soup_to_mesh(s, m);
  return m;
}

template <class Mesh>
Poisson_mesh_editing::Point_matrix points_of(const Mesh& m)
{
  Poisson_mesh_editing::Indexed_mesh<Mesh> im(m);
  return im.read_points(get(CGAL::vertex_point, m));
}

// The positions as stored, read without the library's checks (for meshes
// the library refuses).
template <class Mesh>
Poisson_mesh_editing::Point_matrix stored_points_of(const Mesh& m)
{
  Poisson_mesh_editing::Point_matrix X(Eigen::Index(num_vertices(m)), 3);
  Eigen::Index i = 0;
  for(auto v : vertices(m))
  {
    const auto& p = get(CGAL::vertex_point, m, v);
    X.row(i++) = Eigen::RowVector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return X;
}

inline double bbox_diagonal(const Poisson_mesh_editing::Point_matrix& X)
{
  return (X.colwise().maxCoeff() - X.colwise().minCoeff()).norm();
}

inline double max_row_distance(const Poisson_mesh_editing::Point_matrix& A,
                               const Poisson_mesh_editing::Point_matrix& B)
{
  return (A - B).rowwise().norm().maxCoeff();
}

// The soup scaled by `s` about the origin, then moved by `offset`.
inline Poisson_mesh_editing::Triangle_soup transformed(Poisson_mesh_editing::Triangle_soup soup, double s,
                                                       const Eigen::Vector3d& offset)
{
  for(Eigen::Vector3d& p : soup.points) p = s * p + offset;
  return soup;
}

// The scales and offsets every algorithm is checked at (the issue's:
// 1e-6, 1e6, and an offset of 1e8 at scale 1).
struct Placement
{
  double scale;
  Eigen::Vector3d offset;
};
inline std::vector<Placement> placements()
{
  return {{1e-6, Eigen::Vector3d::Zero()}, {1e6, Eigen::Vector3d::Zero()}, {1.0, Eigen::Vector3d(1e8, -2e8, 3e8)}};
}

// How far Y (a result computed on the placed input) is from the scale-1
// result X placed the same way, over the placed diagonal.
inline double placed_distance(const Poisson_mesh_editing::Point_matrix& X, const Poisson_mesh_editing::Point_matrix& Y,
                              const Placement& p)
{
  Poisson_mesh_editing::Point_matrix Xp = p.scale * X;
  Xp.rowwise() += p.offset.transpose();
  return max_row_distance(Xp, Y) / (p.scale * bbox_diagonal(X));
}

// Two components in one soup: a sphere and a grid beside it.
inline Poisson_mesh_editing::Triangle_soup two_component_soup()
{
  Poisson_mesh_editing::Triangle_soup a = Poisson_mesh_editing::make_uv_sphere(8, 12);
  const Poisson_mesh_editing::Triangle_soup b = Poisson_mesh_editing::make_grid(6, 5, 2.0, 1.5);
  const int off = int(a.points.size());
  for(const auto& p : b.points) a.points.push_back(p + Eigen::Vector3d(3.0, 0.5, 0.2));
  for(auto t : b.triangles) a.triangles.push_back({{t[0] + off, t[1] + off, t[2] + off}});
  return a;
}

} // namespace pme_test

#endif
