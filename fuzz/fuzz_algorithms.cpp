// libFuzzer target: the one-call functions on tiny meshes. The input is an
// OFF file (read by the strict reader; at most 64 vertices), turned into a
// Surface_mesh when its faces form a manifold, then denoised, smoothed,
// reconstructed, interpolated, deformed and merged with a copy of itself.
// Refusals (Poisson_mesh_editing::Error) are expected; any other exception,
// a crash, a sanitizer report, a hang or a non-finite result written into
// the mesh is a bug. Compiled into the sanitizer preset's test program
// (test/CMakeLists.txt) and run by scripts/fuzz.sh.
// (Two sources: this one, the reader and the first five calls;
// fuzz_algorithms_merge.cpp, the merge, in the other unity batch.)
#include "fuzz_algorithms_support.h"

#include <Poisson_mesh_editing/IO/mesh_file.h>
#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/reconstruct_from_face_maps.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace pme_fuzz {

namespace PME = Poisson_mesh_editing;

struct Identity_maps
{
  using key_type = Mesh::Face_index;
  using value_type = Eigen::Matrix3d;
  using reference = Eigen::Matrix3d;
  using category = boost::readable_property_map_tag;
  friend Eigen::Matrix3d get(const Identity_maps&, Mesh::Face_index) { return Eigen::Matrix3d::Identity(); }
};

int algorithms(const std::uint8_t* data, std::size_t size)
{
  const std::string body(reinterpret_cast<const char*>(data), size);
  std::istringstream in(body, std::ios::binary);
  PME::Indexed_shape s;
  try
  {
    s = PME::read_triangle_mesh(in, "off", "input", body.size());
  }
  catch(const PME::Invalid_input&)
  {
    return 0;
  }
  if(s.points.rows() > 64 || s.triangles.size() > 128 || s.triangles.empty()) return 0;
  std::vector<Kernel::Point_3> points;
  for(Eigen::Index i = 0; i < s.points.rows(); ++i) points.emplace_back(s.points(i, 0), s.points(i, 1), s.points(i, 2));
  std::vector<std::vector<std::size_t>> polygons;
  for(const PME::Triangle& t : s.triangles) polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons)) return 0;
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  const Mesh input = mesh;

  Mesh m = input;
  attempt(m, [](Mesh& x) { PME::denoise_by_normals(x, CGAL::parameters::number_of_iterations(2)); });
  m = input;
  attempt(m, [](Mesh& x) { PME::smooth_by_normals(x, CGAL::parameters::number_of_iterations(2)); });
  m = input;
  attempt(m, [](Mesh& x) { PME::reconstruct_from_face_maps(x, Identity_maps{}); });
  m = input;
  attempt(m, [&](Mesh& x) {
    Mesh target = input;
    for(Mesh::Vertex_index v : target.vertices())
      target.point(v) = target.point(v) + Kernel::Vector_3(0.0, 0.0, 1.0) + (target.point(v) - CGAL::ORIGIN) * 0.5;
    PME::interpolate_shapes(input, target, 0.5, x);
  });
  m = input;
  attempt(m, [](Mesh& x) {
    const std::vector<Mesh::Vertex_index> fixed{*x.vertices().begin()}, handle{*(--x.vertices().end())};
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T(0, 3) = 0.3;
    PME::deform_by_boundary_conditions(x, fixed, handle, T);
  });
  pme_fuzz::merge_with_copy(input, m);
  return 0;
}

} // namespace pme_fuzz

int pme_fuzz_algorithms(const std::uint8_t* data, std::size_t size) { return pme_fuzz::algorithms(data, size); }
