// A real file through the library, as the tools take it: read strictly
// (any of OFF, OBJ, PLY, STL, with its attributes), repaired for the
// algorithms (a soup welded, polygons cut into triangles, turned faces
// turned back, non-manifold vertices split), denoised, written back in the
// file's own vertices and polygons with its attributes, and measured
// against the input by the surfaces (the two need not share faces).
//
//   real_files [IN [OUT]]
// Without arguments it makes its own input: a noisy box of quads in which
// every face has its own four corners and its own texture coordinates (as
// an exporter writes a box for texturing), written to noisy_box.obj; the
// result goes to denoised_box.obj (or OUT, whose extension names the format).
#include <Poisson_mesh_editing/IO/mesh_file.h>
#include <Poisson_mesh_editing/IO/write_mesh_file.h>
#include <Poisson_mesh_editing/compare_surfaces.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/prepare_mesh.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <string>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

// The unit box, each side an n x n grid of quads; each side has its own
// vertices (its edges are coincident points, as in a textured export) and
// its own texture coordinates; noise of `sigma` along the normals.
PME::Mesh_file noisy_box(int n, double sigma)
{
  PME::Mesh_file f;
  f.format = "obj";
  std::vector<Eigen::Vector3d> points;
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, sigma);
  for(int side = 0; side < 6; ++side)
  {
    const int axis = side / 2;
    const double w = side % 2 ? 0.5 : -0.5;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int first = int(points.size());
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i)
      {
        Eigen::Vector3d p;
        p[axis] = w;
        p[u] = -0.5 + double(i) / n;
        p[v] = -0.5 + double(j) / n;
        points.push_back(p);
        f.texcoords.push_back({{double(i) / n, double(j) / n, 0.0}});
      }
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
      {
        const int a = first + j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
        const int quad[4] = {a, b, c, d};
        for(int k = 0; k < 4; ++k)
        {
          // outward: counter-clockwise seen from outside
          const int corner = side % 2 ? quad[k] : quad[3 - k];
          f.corners.push_back(corner);
          f.corner_texcoords.push_back(corner);
        }
        f.face_start.push_back(std::uint32_t(f.corners.size()));
      }
  }
  // The same noise at coincident points, so that the box stays closed.
  std::map<std::array<double, 3>, Eigen::Vector3d> moved;
  f.points.resize(Eigen::Index(points.size()), 3);
  for(std::size_t k = 0; k < points.size(); ++k)
  {
    const std::array<double, 3> key{{points[k].x(), points[k].y(), points[k].z()}};
    auto it = moved.find(key);
    if(it == moved.end())
      it = moved.emplace(key, points[k] + Eigen::Vector3d(noise(random), noise(random), noise(random))).first;
    f.points.row(Eigen::Index(k)) = it->second.transpose();
  }
  return f;
}

void write(const std::string& path, const PME::Mesh_file& f)
{
  std::ofstream out(path, std::ios::binary);
  const PME::Mesh_write_report r = PME::write_mesh(out, f, PME::internal::mesh_format_of(path));
  for(const std::string& line : r.dropped) std::cerr << path << ": " << line << "\n";
  if(!out) throw PME::Invalid_input(path + ": cannot write the file");
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    std::string in = argc >= 2 ? argv[1] : "noisy_box.obj", out = argc >= 3 ? argv[2] : "denoised_box.obj";
    if(argc < 2) write(in, noisy_box(8, 0.02));

    // 1. Read strictly: every oddity is read right or refused with its line.
    const PME::Mesh_file file = PME::read_mesh_file(in);
    PME::check_coordinates(file.points, in);
    std::cout << in << ": " << file.number_of_vertices() << " vertices, " << file.number_of_faces() << " polygons\n";

    // 2. Repair for the algorithms, each repair by CGAL's own functions.
    const PME::Prepared_mesh prepared = PME::prepare_mesh(file, PME::Mesh_preparation_settings(), in);
    for(const std::string& line : prepared.report.lines()) std::cout << "repaired: " << line << "\n";

    // 3. Any algorithm on the triangle mesh.
    Mesh mesh;
    {
      PME::Triangle_soup soup;
      for(Eigen::Index v = 0; v < prepared.mesh.points.rows(); ++v) soup.points.push_back(prepared.mesh.points.row(v).transpose());
      soup.triangles = prepared.mesh.triangles;
      PME::soup_to_mesh(soup, mesh);
    }
    const PME::Filter_report r = PME::denoise_by_normals(mesh);
    std::cout << "denoised: " << r.iterations << " iterations, " << r.flipped_faces << " folded faces\n";

    // 4. Written back in the file's own vertices and polygons, with its
    //    texture coordinates, colours, groups and properties.
    const PME::Indexed_shape result = PME::read_indexed_mesh(mesh);
    const PME::Mesh_file written = prepared.written(result.points);
    write(out, written);
    std::cout << "wrote " << out << ": " << written.number_of_vertices() << " vertices, " << written.number_of_faces()
              << " polygons\n";

    // 5. Measured by the surfaces: the input's polygons against the result's.
    const PME::Prepared_mesh back = PME::prepare_mesh(PME::read_mesh_file(out), PME::Mesh_preparation_settings(), out);
    const PME::Surface_comparison c = PME::compare_surfaces(back.mesh.points, back.mesh.triangles,
                                                            prepared.mesh.points, prepared.mesh.triangles);
    std::cout << "moved from the input: mean " << c.mean_distance << ", Hausdorff " << c.hausdorff_distance
              << " (diagonal " << c.bounding_box_diagonal << ")\n";
    return 0;
  }
  catch(const PME::Invalid_input& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
