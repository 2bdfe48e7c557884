// Mesh files as users have them: the readers never guess (byte order marks,
// line continuations, Windows line ends, numbers at the ends of double
// precision), prepare_mesh() repairs what keeps the geometry (soups,
// turned faces, non-manifold vertices, polygons, degenerate faces) and
// writes the result back in the file's own connectivity, and the writers
// keep every attribute a format can hold.
#include "test_support.h"

#include <Poisson_mesh_editing/IO/mesh_file.h>
#include <Poisson_mesh_editing/IO/write_mesh_file.h>
#include <Poisson_mesh_editing/compare_surfaces.h>
#include <Poisson_mesh_editing/prepare_mesh.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <catch2/catch.hpp>

#include <sstream>

// In its own namespace: the tests are compiled as unity batches (test/CMakeLists.txt).
namespace pme_test_files {

namespace PME = Poisson_mesh_editing;
using namespace pme_test;
using Catch::Matchers::Contains;

namespace {

PME::Mesh_file read_text(const std::string& text, const std::string& format, const std::string& name = "input")
{
  std::istringstream in(text);
  return PME::read_mesh(in, format, name, text.size());
}

std::string written(const PME::Mesh_file& f, const std::string& format, bool binary = false,
                    PME::Mesh_write_report* report = nullptr)
{
  std::ostringstream os(std::ios::binary);
  PME::Mesh_write_options o;
  o.binary = binary;
  const PME::Mesh_write_report r = PME::write_mesh(os, f, format, o);
  if(report) *report = r;
  return os.str();
}

// A soup's triangles as a Mesh_file (each face its own vertices when `soup`).
PME::Mesh_file file_of(const PME::Triangle_soup& s, bool soup)
{
  PME::Mesh_file f;
  f.format = "off";
  const std::size_t n = soup ? 3 * s.triangles.size() : s.points.size();
  f.points.resize(Eigen::Index(n), 3);
  if(!soup)
    for(std::size_t i = 0; i < n; ++i) f.points.row(Eigen::Index(i)) = s.points[i].transpose();
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
    for(int c = 0; c < 3; ++c)
    {
      const int v = soup ? int(3 * t) + c : s.triangles[t][c];
      if(soup) f.points.row(v) = s.points[std::size_t(s.triangles[t][c])].transpose();
      f.corners.push_back(v);
      if(c == 2) f.face_start.push_back(std::uint32_t(f.corners.size()));
    }
  return f;
}

double volume(const PME::Prepared_mesh& p) { return PME::enclosed_volume(p.mesh.points, p.mesh.triangles); }

} // namespace

TEST_CASE("files: a byte order mark, Windows line ends and OBJ line continuations are read right", "[files]")
{
  const std::string obj = "\xEF\xBB\xBFv 0 0 0\r\nv 1 0 0\r\nv 0 \\\r\n 1 0\r\nv 0 0 1\r\n"
                          "f 1 3 2\r\nf 1 2 4\r\nf 1 4 \\\n3\r\nf 2 3 4\r\n";
  const PME::Mesh_file f = read_text(obj, "obj");
  REQUIRE(f.number_of_vertices() == 4);
  REQUIRE(f.number_of_faces() == 4);
  CHECK(f.points.row(0).norm() == 0.0); // the first vertex is not lost to the mark
  CHECK(f.points.row(2) == Eigen::RowVector3d(0, 1, 0));
  CHECK(f.corners[8] == 2); // "f 1 4 \ 3": the continued face
  const PME::Prepared_mesh p = PME::prepare_mesh(f, PME::Mesh_preparation_settings(), "input");
  CHECK_FALSE(p.report.changed());
  CHECK(volume(p) == Approx(1.0 / 6.0));
  // a mark in OFF and PLY too
  const PME::Mesh_file off = read_text("\xEF\xBB\xBFOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "off");
  CHECK(off.number_of_faces() == 1);
}

TEST_CASE("files: oddities are refused with the line and the cause, never guessed", "[files]")
{
  CHECK_THROWS_WITH(read_text("v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", "obj"), Contains("input:2"));
  // a continuation at the end of the file continues with nothing: the face is whole
  CHECK(read_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 \\\n", "obj").number_of_faces() == 1);
  CHECK_THROWS_WITH(read_text("v 0 0 0\nv 1e400 0 0\nv 0 1 0\nf 1 2 3\n", "obj"), Contains("largest double"));
  // a subnormal coordinate is finite: read (check_coordinates() judges the scale)
  const PME::Mesh_file tiny = read_text("v 0 0 0\nv 1e-320 0 0\nv 0 1 0\nf 1 2 3\n", "obj");
  CHECK(tiny.points(1, 0) > 0.0);
  CHECK_THROWS_WITH(read_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", "off"), Contains("vertex 5"));
}

TEST_CASE("files: a triangle soup is welded into a closed mesh, and written back as it came", "[files]")
{
  const PME::Triangle_soup cube = PME::make_cube(2);
  const PME::Mesh_file soup = file_of(cube, true);
  REQUIRE(soup.number_of_vertices() == 3 * cube.triangles.size());
  const PME::Prepared_mesh p = PME::prepare_mesh(soup, PME::Mesh_preparation_settings(), "soup");
  CHECK(p.mesh.points.rows() == Eigen::Index(cube.points.size()));
  CHECK(p.report.merged_points == soup.number_of_vertices() - cube.points.size());
  REQUIRE(p.report.lines().size() == 1);
  CHECK_THAT(p.report.lines()[0], Contains("welded 144 points into 26 vertices"));
  CHECK(volume(p) == Approx(1.0));
  // a closed mesh touching itself (two cubes sharing a corner's position)
  // keeps its connectivity: only border points are merged
  {
    PME::Triangle_soup two = cube;
    for(const Eigen::Vector3d& q : cube.points) two.points.push_back(q + Eigen::Vector3d(1.0, 1.0, 1.0));
    for(const PME::Triangle& t : cube.triangles)
      two.triangles.push_back({{t[0] + int(cube.points.size()), t[1] + int(cube.points.size()), t[2] + int(cube.points.size())}});
    const PME::Prepared_mesh q = PME::prepare_mesh(file_of(two, false), PME::Mesh_preparation_settings(), "touching");
    CHECK_FALSE(q.report.changed());
    CHECK(q.mesh.points.rows() == Eigen::Index(two.points.size()));
    CHECK(q.mesh.triangles.size() == two.triangles.size());
  }
  // a soup is refused without the merge, saying so
  PME::Mesh_preparation_settings none{false, false, false, false};
  CHECK_THROWS_WITH(PME::prepare_mesh(soup, none, "soup"), Contains("soup"));
  // the written file is the soup as it came, each corner moved with its vertex
  const PME::Point_matrix moved = (p.mesh.points.array() + 1.0).matrix();
  const PME::Mesh_file w = p.written(moved);
  CHECK(w.number_of_vertices() == soup.number_of_vertices());
  CHECK(w.corners == soup.corners);
  CHECK(((w.points.array() - soup.points.array()).abs() - 1.0).abs().maxCoeff() < 1e-12);
}

TEST_CASE("files: a turned face is turned back, a non-manifold vertex split and joined again on writing", "[files]")
{
  // two tetrahedra sharing vertex 0, one face of the second turned
  PME::Mesh_file f = read_text("OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                               "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
                               "3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 5 6\n", // the last two agree; "0 4 5" is turned
                               "off");
  const PME::Prepared_mesh p = PME::prepare_mesh(f, PME::Mesh_preparation_settings(), "bowtie");
  CHECK(p.report.split_vertices == 1);
  CHECK(p.mesh.points.rows() == 8);
  CHECK(p.report.reversed_faces == 1);
  CHECK(volume(p) == Approx(2.0 / 6.0)); // both outward
  const PME::Mesh_file w = p.written(p.mesh.points);
  CHECK(w.number_of_vertices() == 7);
  CHECK(w.points == f.points);
  // refused without the repairs, naming what was found
  PME::Mesh_preparation_settings none{false, false, false, false};
  CHECK_THROWS_WITH(PME::prepare_mesh(f, none, "bowtie"), Contains("bowtie") && Contains("orient"));
}

TEST_CASE("files: polygons are triangulated in place and kept as polygons in the file written", "[files]")
{
  // the unit cube of six quads, one repeated corner and one degenerate face
  const std::string off = "OFF\n8 7 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                          "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n5 1 2 6 6 5\n4 2 3 7 6\n4 3 0 4 7\n3 0 0 1\n";
  const PME::Prepared_mesh p = PME::prepare_mesh(read_text(off, "off"), PME::Mesh_preparation_settings(), "cube");
  CHECK(p.report.triangulated_faces == 6);
  CHECK(p.report.removed_faces == 1);
  CHECK(p.report.dropped_corners == 1);
  CHECK(p.mesh.triangles.size() == 12);
  CHECK(volume(p) == Approx(1.0));
  for(std::size_t t = 0; t < p.mesh.triangles.size(); ++t)
    for(int c = 0; c < 3; ++c)
    {
      const std::array<int, 4>& o = p.triangle_origin[t];
      CHECK(p.vertex_of[std::size_t(p.mesh.triangles[t][c])] ==
            p.merged_vertex_of[p.file.corners[p.file.face_start[std::size_t(o[0])] + std::uint32_t(o[std::size_t(1 + c)])]]);
    }
  const PME::Mesh_file w = p.written(p.mesh.points);
  CHECK(w.number_of_faces() == 6);
  CHECK(w.degree(0) == 4);
  CHECK(w.degree(3) == 4); // the face whose repeated corner was dropped
  PME::Mesh_preparation_settings no_triangles;
  no_triangles.triangulate = false;
  CHECK_THROWS_WITH(PME::prepare_mesh(read_text(off, "off"), no_triangles, "cube"), Contains("face 0 has 4 vertices"));
}

TEST_CASE("files: every attribute survives a write and a read, in every format that holds it", "[files]")
{
  const std::string obj = "mtllib box.mtl\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 0 0 1 1 1 1\n"
                          "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\ng front\nusemtl red\nf 1/1/1 3/3/1 2/2/1\n"
                          "f 1/1/1 2/2/1 4/3/1\ng back\nusemtl blue\ns 1\nf 1/1/1 4/2/1 3/3/1\nf 2/1/1 3/2/1 4/3/1\n";
  const PME::Mesh_file f = read_text(obj, "obj");
  REQUIRE(f.vertex_colors.size() == 4);
  REQUIRE(f.texcoords.size() == 3);
  REQUIRE(f.styles.size() == 2);
  CHECK(f.had_normals);
  const PME::Mesh_file again = read_text(written(f, "obj"), "obj");
  CHECK(again.points == f.points);
  CHECK(again.corners == f.corners);
  CHECK(again.corner_texcoords == f.corner_texcoords);
  CHECK(again.texcoords == f.texcoords);
  CHECK(again.styles == f.styles);
  CHECK(again.face_styles == f.face_styles);
  CHECK(again.material_libraries == f.material_libraries);
  CHECK(again.vertex_colors == f.vertex_colors);
  // PLY, text and binary: colours, normals, a kept property and a comment
  const std::string ply = "ply\nformat ascii 1.0\ncomment scanned\nelement vertex 4\nproperty float x\nproperty float y\n"
                          "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                          "property float confidence\nelement face 4\nproperty list uchar int vertex_indices\n"
                          "property int label\nend_header\n0 0 0 255 0 0 0.5\n1 0 0 0 255 0 0.25\n0 1 0 0 0 255 1\n"
                          "0 0 1 10 20 30 0\n3 0 2 1 7\n3 0 1 3 8\n3 0 3 2 9\n3 1 2 3 10\n";
  const PME::Mesh_file g = read_text(ply, "ply");
  REQUIRE(g.vertex_properties.size() == 1);
  REQUIRE(g.face_properties.size() == 1);
  for(bool binary : {false, true})
  {
    const PME::Mesh_file h = read_text(written(g, "ply", binary), "ply");
    CHECK(h.binary == binary);
    CHECK(h.points == g.points);
    CHECK(h.corners == g.corners);
    CHECK(h.vertex_colors == g.vertex_colors);
    CHECK(h.vertex_values == g.vertex_values);
    CHECK(h.face_values == g.face_values);
    CHECK(h.comments == g.comments);
  }
  // OFF keeps colours; what it cannot hold is said
  PME::Mesh_write_report report;
  const PME::Mesh_file o = read_text(written(f, "off", false, &report), "off");
  CHECK(o.vertex_colors.size() == 4);
  CHECK(o.corners == f.corners);
  CHECK_FALSE(report.dropped.empty());
  // STL: a soup of the faces, in text and binary; welded back to the mesh
  for(bool binary : {false, true})
  {
    const PME::Mesh_file s = read_text(written(g, "stl", binary), "stl");
    CHECK(s.number_of_faces() == 4);
    const PME::Prepared_mesh p = PME::prepare_mesh(s, PME::Mesh_preparation_settings(), "stl");
    CHECK(p.mesh.points.rows() == 4);
    CHECK(PME::enclosed_volume(p.mesh.points, p.mesh.triangles) == Approx(1.0 / 6.0).epsilon(1e-6));
  }
}

TEST_CASE("files: a second pose is prepared the way the first was, or refused with the reason", "[files]")
{
  const PME::Triangle_soup cube = PME::make_cube(1);
  const PME::Mesh_file a = file_of(cube, true);
  const PME::Prepared_mesh p = PME::prepare_mesh(a, PME::Mesh_preparation_settings(), "a");
  PME::Mesh_file b = a;
  b.points *= 2.0;
  const PME::Point_matrix X = PME::prepared_positions(p, b, "b");
  CHECK(X.isApprox(2.0 * p.mesh.points));
  b.points(0, 0) += 0.5; // corner 0 leaves the others at its point
  CHECK_THROWS_WITH(PME::prepared_positions(p, b, "b"), Contains("b: vertices") && Contains("merged"));
}

TEST_CASE("files: surfaces of different connectivity are compared by nearest points", "[files]")
{
  const auto flat = [](double, double) { return 0.0; };
  const PME::Triangle_soup fine = PME::make_height_field(12, 1.0, flat), coarse = PME::make_height_field(3, 1.0, flat);
  PME::Point_matrix A(Eigen::Index(fine.points.size()), 3), B(Eigen::Index(coarse.points.size()), 3);
  for(std::size_t i = 0; i < fine.points.size(); ++i) A.row(Eigen::Index(i)) = fine.points[i].transpose();
  for(std::size_t i = 0; i < coarse.points.size(); ++i) B.row(Eigen::Index(i)) = coarse.points[i].transpose();
  A.col(2).array() += 0.1;
  const PME::Surface_comparison c = PME::compare_surfaces(A, fine.triangles, B, coarse.triangles);
  CHECK(c.mean_distance == Approx(0.1));
  CHECK(c.hausdorff_distance == Approx(0.1));
  CHECK(c.mean_normal_angle == Approx(0.0).margin(1e-9));
  CHECK(c.flipped_faces == 0);
  // one fine face turned over is one flipped face at 180 degrees
  std::vector<PME::Triangle> turned = fine.triangles;
  std::swap(turned[5][0], turned[5][1]);
  const PME::Surface_comparison d = PME::compare_surfaces(A, turned, B, coarse.triangles);
  CHECK(d.flipped_faces == 1);
  CHECK(d.max_normal_angle == Approx(180.0));
  CHECK(d.face_normal_angles[5] == Approx(180.0));
}

} // namespace pme_test_files
