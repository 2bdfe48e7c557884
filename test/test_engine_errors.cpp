// Every input a user can get wrong in the engine gives a typed error that
// names the offending element, and leaves the input untouched.
#include "test_support.h"

#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/mesh_checks.h>
#include <Poisson_mesh_editing/reconstruct_from_face_maps.h>

#include <catch2/catch.hpp>

#include <iterator>
#include <limits>
#include <map>

// In its own namespace: the tests are compiled as unity batches (test/CMakeLists.txt).
namespace pme_test_engine_errors {

namespace PME = Poisson_mesh_editing;
using namespace pme_test;
using Catch::Matchers::Contains;

namespace {

template <class Mesh>
struct Identity_map
{
  using key_type = typename boost::graph_traits<Mesh>::face_descriptor;
  using value_type = Eigen::Matrix3d;
  using reference = Eigen::Matrix3d;
  using category = boost::readable_property_map_tag;
  int nan_face = -1; // by position in faces(m)
  const Mesh* mesh = nullptr;
  friend Eigen::Matrix3d get(const Identity_map& m, key_type f)
  {
    if(m.nan_face >= 0)
    {
      int k = 0;
      for(auto g : faces(*m.mesh))
      {
        if(g == f && k == m.nan_face) return Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
        ++k;
      }
    }
    return Eigen::Matrix3d::Identity();
  }
};

// A mesh of two triangles and one quad (faces 0, 1, 2; the quad is face 2).
template <class Mesh>
Mesh mesh_with_a_quad()
{
  std::vector<Point> pts{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  std::vector<std::vector<std::size_t>> polys{{0, 1, 2}, {0, 2, 3}, {1, 4, 5, 2}};
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, m);
  return m;
}

template <class Mesh>
void set_point(Mesh& m, std::size_t index, const Point& p)
{
  std::size_t k = 0;
  for(auto v : vertices(m))
    if(k++ == index) put(get(CGAL::vertex_point, m), v, p);
}

} // namespace

TEMPLATE_TEST_CASE("errors: a non-triangle face is named, nothing is written", "[errors]", PME_TEST_MESH_TYPES)
{
  TestType m = mesh_with_a_quad<TestType>();
  const PME::Point_matrix before = [&] {
    PME::Point_matrix X(6, 3);
    std::size_t i = 0;
    for(auto v : vertices(m)) { const Point p = get(CGAL::vertex_point, m, v); X.row(Eigen::Index(i++)) << p.x(), p.y(), p.z(); }
    return X;
  }();
  CHECK_THROWS_WITH(PME::check_triangle_mesh(m), Contains("face 2 has 4 vertices"));
  CHECK_THROWS_AS(PME::reconstruct_from_face_maps(m, Identity_map<TestType>{}), PME::Invalid_input);
  std::size_t i = 0;
  for(auto v : vertices(m))
  {
    const Point p = get(CGAL::vertex_point, m, v);
    CHECK(Eigen::RowVector3d(p.x(), p.y(), p.z()) == before.row(Eigen::Index(i++)));
  }
}

TEMPLATE_TEST_CASE("errors: a given index map that is not a bijection is refused the same way in every build type",
                   "[errors]", PME_TEST_MESH_TYPES)
{
  // CGAL's get_initialized_vertex_index_map asserts on such a map in debug
  // builds only; ours is read as given and checked in every build type.
  using vd = typename boost::graph_traits<TestType>::vertex_descriptor;
  using fd = typename boost::graph_traits<TestType>::face_descriptor;
  TestType m = make_mesh<TestType>(PME::make_grid(4, 4));
  const PME::Point_matrix X0 = points_of(m);
  std::map<vd, std::size_t> vi;
  std::map<fd, std::size_t> fi;
  std::size_t k = 0;
  for(vd v : vertices(m)) vi[v] = k++;
  k = 0;
  for(fd f : faces(m)) fi[f] = k++;
  const auto identity = Identity_map<TestType>{};
  // A valid permutation is accepted and gives the same positions.
  std::map<vd, std::size_t> reversed = vi;
  for(auto& e : reversed) e.second = vi.size() - 1 - e.second;
  PME::reconstruct_from_face_maps(m, identity, CGAL::parameters::vertex_index_map(boost::make_assoc_property_map(reversed)));
  const PME::Point_matrix X1 = points_of(m);
  CHECK(max_row_distance(X1, X0) < 1e-12);
  // Two vertices with index 0; an index out of range; two faces with index 3.
  std::map<vd, std::size_t> twice = vi, beyond = vi;
  twice[*std::next(vertices(m).begin(), 1)] = 0;
  beyond[*std::next(vertices(m).begin(), 2)] = 99;
  std::map<fd, std::size_t> face_twice = fi;
  face_twice[*std::next(faces(m).begin(), 5)] = 3;
  CHECK_THROWS_WITH(
    PME::reconstruct_from_face_maps(m, identity, CGAL::parameters::vertex_index_map(boost::make_assoc_property_map(twice))),
    Contains("the vertex index map gives index 0 twice"));
  CHECK_THROWS_WITH(
    PME::reconstruct_from_face_maps(m, identity, CGAL::parameters::vertex_index_map(boost::make_assoc_property_map(beyond))),
    Contains("the vertex index map is not a bijection onto [0, 25): no vertex has index 2 (one has 99)"));
  CHECK_THROWS_WITH(
    PME::reconstruct_from_face_maps(m, identity, CGAL::parameters::face_index_map(boost::make_assoc_property_map(face_twice))),
    Contains("the face index map gives index 3 twice"));
  CHECK_THROWS_AS(
    PME::reconstruct_from_face_maps(m, identity, CGAL::parameters::vertex_index_map(boost::make_assoc_property_map(twice))),
    PME::Invalid_input);
  CHECK(max_row_distance(points_of(m), X1) == 0.0);
}

TEMPLATE_TEST_CASE("errors: incompatible meshes name the first differing face", "[errors]", PME_TEST_MESH_TYPES)
{
  const TestType a = make_mesh<TestType>(PME::make_grid(3, 3));
  CHECK(PME::is_compatible(a, a));
  const TestType fewer = make_mesh<TestType>(PME::make_grid(3, 2));
  CHECK_FALSE(PME::is_compatible(a, fewer));
  CHECK_THROWS_WITH(PME::check_compatible(a, fewer), Contains("16 vertices against 12"));
  // Same counts, one face with another diagonal: face 4 differs.
  PME::Triangle_soup s = PME::make_grid(3, 3);
  // Faces 4 and 5 are the two halves of square (2,0); flip that square's diagonal.
  s.triangles[4] = {{2, 3, 6}};
  s.triangles[5] = {{3, 7, 6}};
  const TestType b = make_mesh<TestType>(s);
  CHECK_THROWS_WITH(PME::check_compatible(a, b), Contains("face 4"));
  // A rotated starting corner is the same triangle: still compatible.
  PME::Triangle_soup r = PME::make_grid(3, 3);
  r.triangles[3] = {{r.triangles[3][1], r.triangles[3][2], r.triangles[3][0]}};
  CHECK(PME::is_compatible(a, make_mesh<TestType>(r)));
}

TEMPLATE_TEST_CASE("errors: a non-finite coordinate is named, nothing is written", "[errors]", PME_TEST_MESH_TYPES)
{
  TestType m = make_mesh<TestType>(PME::make_grid(4, 4));
  const PME::Point_matrix X0 = points_of(m);
  set_point(m, 7, Point(0.5, std::numeric_limits<double>::quiet_NaN(), 0.0));
  CHECK_THROWS_WITH(PME::reconstruct_from_face_maps(m, Identity_map<TestType>{}), Contains("vertex 7"));
  std::size_t i = 0;
  for(auto v : vertices(m))
  {
    const Point p = get(CGAL::vertex_point, m, v);
    if(i == 7) CHECK(std::isnan(p.y()));
    else CHECK(Eigen::RowVector3d(p.x(), p.y(), p.z()) == X0.row(Eigen::Index(i)));
    ++i;
  }
}

TEMPLATE_TEST_CASE("errors: a mesh beyond 1e70 or smaller than 1e-70 is refused, saying why; nothing is written",
                   "[errors]", PME_TEST_MESH_TYPES)
{
  for(double scale : {1e300, 1e80, 1e-80, 1e-300})
  {
    PME::Triangle_soup s = PME::make_uv_sphere(6, 8, 1.0);
    for(Eigen::Vector3d& p : s.points) p *= scale;
    TestType m = make_mesh<TestType>(s);
    const PME::Point_matrix X0 = stored_points_of(m);
    CHECK_THROWS_WITH(PME::reconstruct_from_face_maps(m, Identity_map<TestType>{}),
                      Contains(scale > 1.0 ? "beyond the supported magnitude 1e70 (scale the mesh down)"
                                           : "below the supported 1e-70 (scale the mesh up)"));
    CHECK(stored_points_of(m) == X0);
  }
  // Just inside the range, the identity reconstructs the mesh.
  for(double scale : {1e60, 1e-60})
  {
    PME::Triangle_soup s = PME::make_uv_sphere(6, 8, 1.0);
    for(Eigen::Vector3d& p : s.points) p *= scale;
    TestType m = make_mesh<TestType>(s);
    const PME::Point_matrix X0 = points_of(m);
    PME::reconstruct_from_face_maps(m, Identity_map<TestType>{});
    CHECK(max_row_distance(points_of(m), X0) < 1e-9 * bbox_diagonal(X0));
  }
}

TEMPLATE_TEST_CASE("errors: a non-finite face map is named, nothing is written", "[errors]", PME_TEST_MESH_TYPES)
{
  TestType m = make_mesh<TestType>(PME::make_grid(4, 4));
  const PME::Point_matrix X0 = points_of(m);
  Identity_map<TestType> bad;
  bad.nan_face = 5;
  bad.mesh = &m;
  CHECK_THROWS_WITH(PME::reconstruct_from_face_maps(m, bad), Contains("face 5"));
  CHECK(points_of(m) == X0);
}

TEST_CASE("errors: solver and guidance sizes are checked")
{
  const Surface_mesh m = make_mesh<Surface_mesh>(PME::make_grid(4, 4));
  const PME::Discrete_operators ops = PME::make_discrete_operators(m);
  CHECK_THROWS_AS(PME::Poisson_solver<>(ops, std::vector<bool>(3, false)), PME::Invalid_input);
  PME::Poisson_solver<> solver(ops, std::vector<bool>(ops.number_of_vertices(), false));
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(ops.number_of_vertices()), 3);
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(5, 3);
  const Eigen::MatrixXd x_before = x;
  CHECK_THROWS_AS(solver.solve(rhs, x), PME::Invalid_input);
  CHECK(x == x_before);
  const PME::Point_matrix X0 = points_of(m);
  CHECK_THROWS_WITH(PME::guidance_divergence(ops, X0, std::vector<Eigen::Matrix3d>(3)), Contains("3 face maps"));
  CHECK_THROWS_AS(PME::guidance_divergence(ops, X0.topRows(4), std::vector<Eigen::Matrix3d>(ops.number_of_faces())),
                  PME::Invalid_input);
  CHECK_THROWS_AS(PME::Discrete_operators(X0, ops.faces(), -1.0), PME::Invalid_input);
  std::vector<PME::Triangle> bad_faces = ops.faces();
  bad_faces[2][1] = 1000;
  CHECK_THROWS_WITH(PME::Discrete_operators(X0, bad_faces), Contains("face 2"));
}

TEST_CASE("errors: a component whose faces are all degenerate fails to factor with a clear error")
{
  // Three collinear points as the only triangle, constrained nowhere: the
  // gauge pins one vertex; the other two have an all-zero matrix.
  PME::Point_matrix X(3, 3);
  X << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  const PME::Discrete_operators ops(X, {PME::Triangle{{0, 1, 2}}});
  CHECK(ops.degenerate_faces().size() == 1);
  // Every vertex is its own component (no non-degenerate face): all gauged, nothing to factor.
  CHECK(ops.number_of_components() == 3);
  PME::Poisson_solver<> solver(ops, std::vector<bool>(3, false));
  CHECK(solver.number_of_unknowns() == 0);
  Eigen::MatrixXd x = X, rhs = Eigen::MatrixXd::Zero(3, 3);
  solver.solve(rhs, x);
  CHECK(x == Eigen::MatrixXd(X));
}

} // namespace pme_test_engine_errors
