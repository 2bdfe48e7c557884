// The shared engine on every supported mesh type: operator invariants,
// exact, rigid and scaled reconstruction, constraints, gauge, degenerate
// faces, and real meshes from the shared data folder.
#include "test_support.h"

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Iterative_solver_traits.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/Solver_registry.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/internal/solvers/sparse_products.h>
#include <Poisson_mesh_editing/mesh_checks.h>
#include <Poisson_mesh_editing/reconstruct_from_face_maps.h>

#include <catch2/catch.hpp>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Dual.h>
#include <boost/property_map/vector_property_map.hpp>

#include <map>
#include <random>

// In its own namespace: the tests are compiled as unity batches (test/CMakeLists.txt).
namespace pme_test_engine {

namespace PME = Poisson_mesh_editing;
using namespace pme_test;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// A face map property map that gives every face the same matrix.
template <class Mesh>
struct Constant_face_map
{
  using key_type = typename boost::graph_traits<Mesh>::face_descriptor;
  using value_type = Matrix3d;
  using reference = Matrix3d;
  using category = boost::readable_property_map_tag;
  Matrix3d M;
  friend Matrix3d get(const Constant_face_map& m, key_type) { return m.M; }
};

// The cotangent Laplacian from angles, independently of the hat gradients.
Eigen::MatrixXd cotangent_laplacian_from_angles(const PME::Point_matrix& X,
                                                const std::vector<PME::Triangle>& faces)
{
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(X.rows(), X.rows());
  for(const PME::Triangle& t : faces)
    for(int c = 0; c < 3; ++c)
    {
      const int i = t[c], j = t[(c + 1) % 3], k = t[(c + 2) % 3];
      const Vector3d a = X.row(j) - X.row(k), b = X.row(i) - X.row(k); // angle at k faces edge ij
      const double cot = a.dot(b) / a.cross(b).norm();
      L(i, j) -= 0.5 * cot;
      L(j, i) -= 0.5 * cot;
      L(i, i) += 0.5 * cot;
      L(j, j) += 0.5 * cot;
    }
  return L;
}

template <class Mesh>
void check_operator_invariants(const Mesh& m)
{
  const PME::Discrete_operators ops = PME::make_discrete_operators(m);
  const PME::Point_matrix X = points_of(m);
  const Eigen::SparseMatrix<double>& L = ops.cotangent_laplacian();
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::VectorXd u(X.rows());
  for(Eigen::Index i = 0; i < u.size(); ++i) u[i] = g(rng);

  // L == Div o grad, applied to a random field and as matrices.
  const Eigen::VectorXd Lu = L * u;
  const Eigen::VectorXd DGu = ops.divergence(ops.gradient(u));
  CHECK((Lu - DGu).norm() <= 1e-12 * (1.0 + Lu.norm()));
  Eigen::SparseMatrix<double> G = ops.gradient_matrix();
  Eigen::VectorXd area3(3 * Eigen::Index(ops.number_of_faces()));
  for(std::size_t f = 0; f < ops.number_of_faces(); ++f) area3.segment<3>(3 * Eigen::Index(f)).setConstant(ops.area(f));
  const Eigen::SparseMatrix<double> GtAG = G.transpose() * area3.asDiagonal() * G;
  CHECK((Eigen::MatrixXd(GtAG) - Eigen::MatrixXd(L)).norm() <= 1e-10 * Eigen::MatrixXd(L).norm());

  // The cotangent formula, and positive semidefiniteness with constants in the kernel.
  const Eigen::MatrixXd Lcot = cotangent_laplacian_from_angles(X, ops.faces());
  CHECK((Lcot - Eigen::MatrixXd(L)).norm() <= 1e-10 * Lcot.norm());
  CHECK((L * Eigen::VectorXd::Ones(X.rows())).norm() <= 1e-10 * Lcot.norm());
  const double energy = u.dot(Lu);
  double face_energy = 0.0;
  const auto gu = ops.gradient(u);
  for(std::size_t f = 0; f < ops.number_of_faces(); ++f) face_energy += ops.area(f) * gu.row(Eigen::Index(f)).squaredNorm();
  CHECK(energy == Approx(face_energy).epsilon(1e-12));
  CHECK(energy > 0.0);
  // The gradient of a linear field x.a is a projected into each face's plane.
  const Vector3d a(0.3, -1.2, 2.0);
  const Eigen::VectorXd lin = X * a;
  const auto glin = ops.gradient(lin);
  double worst = 0.0;
  for(std::size_t f = 0; f < ops.number_of_faces(); ++f)
  {
    const Vector3d n = ops.normal(f);
    worst = std::max(worst, (glin.row(Eigen::Index(f)).transpose() - (a - a.dot(n) * n)).norm());
  }
  CHECK(worst < 1e-9 * a.norm());
}

} // namespace

TEMPLATE_TEST_CASE("operators: L equals Div grad and the cotangent formula", "[engine]", PME_TEST_MESH_TYPES)
{
  SECTION("closed tube") { check_operator_invariants(make_mesh<TestType>(PME::make_capped_tube(12, 6, 0.7, 2.0))); }
  SECTION("open grid") { check_operator_invariants(make_mesh<TestType>(PME::make_grid(7, 5, 2.0, 1.0))); }
  SECTION("two components") { check_operator_invariants(make_mesh<TestType>(two_component_soup())); }
}

TEMPLATE_TEST_CASE("engine: identity maps reproduce the mesh", "[engine]", PME_TEST_MESH_TYPES)
{
  for(const PME::Triangle_soup& soup :
      {PME::make_capped_tube(16, 10, 0.5, 3.0), PME::make_uv_sphere(10, 14, 2.0), two_component_soup()})
  {
    TestType m = make_mesh<TestType>(soup);
    const PME::Point_matrix X0 = points_of(m);
    const PME::Reconstruction_report rep = PME::reconstruct_from_face_maps(m, Constant_face_map<TestType>{Matrix3d::Identity()});
    CHECK(max_row_distance(points_of(m), X0) < exact_tolerance<TestType>() * bbox_diagonal(X0));
    CHECK(rep.degenerate_faces == 0);
    CHECK(rep.gauge_components == PME::make_discrete_operators(m).number_of_components());
  }
}

// geom_traits whose point construction counts its calls.
struct Counting_traits
{
  struct Construct
  {
    int* calls;
    Point operator()(double x, double y, double z) const
    {
      ++*calls;
      return Point(x, y, z);
    }
  };
  int* calls;
  Construct construct_point_3_object() const { return Construct{calls}; }
};

TEST_CASE("engine: written points are built by the geom_traits given", "[engine]")
{
  Surface_mesh m = make_mesh<Surface_mesh>(PME::make_uv_sphere(8, 12, 1.0));
  const PME::Point_matrix X0 = points_of(m);
  int calls = 0;
  PME::reconstruct_from_face_maps(m, Constant_face_map<Surface_mesh>{2.0 * Matrix3d::Identity()},
                                  CGAL::parameters::geom_traits(Counting_traits{&calls}));
  CHECK(calls == int(num_vertices(m)));  // every written point, and only those
  CHECK(bbox_diagonal(points_of(m)) == Approx(2.0 * bbox_diagonal(X0)).epsilon(1e-9));
}

#ifdef PME_TEST_OPENMESH
TEST_CASE("engine: an OpenMesh with Vec3d points is read and written at double precision", "[engine]")
{
  // 1 + 1e-12 is not a float: a write through CGAL's OpenMesh point map
  // (which casts to float) would round it to 1.
  OpenMesh_tri m = make_mesh<OpenMesh_tri>(PME::make_uv_sphere(8, 12, 1.0 + 1e-12));
  const PME::Point_matrix X0 = points_of(m);
  CHECK(X0.rowwise().norm().maxCoeff() > 1.0 + 0.5e-12);
  PME::reconstruct_from_face_maps(m, Constant_face_map<OpenMesh_tri>{Matrix3d::Identity()});
  const PME::Point_matrix X1 = points_of(m);
  CHECK(max_row_distance(X1, X0) < 1e-13);
  CHECK(X1.rowwise().norm().maxCoeff() > 1.0 + 0.5e-12);
}

TEST_CASE("engine: geom_traits is taken on an OpenMesh as on CGAL's meshes", "[engine]")
{
  // The default OpenMesh map writes a geom_traits' Point_3 at double
  // precision too (before: no put() for it, a compile error).
  OpenMesh_tri a = make_mesh<OpenMesh_tri>(PME::make_capped_tube(12, 8, 0.5, 2.0)), b = a;
  const Matrix3d R = Eigen::AngleAxisd(0.7, Vector3d(0.2, 1.0, 0.4).normalized()).toRotationMatrix();
  PME::reconstruct_from_face_maps(a, Constant_face_map<OpenMesh_tri>{R});
  PME::reconstruct_from_face_maps(b, Constant_face_map<OpenMesh_tri>{R},
                                  CGAL::parameters::geom_traits(CGAL::Simple_cartesian<double>()));
  CHECK(max_row_distance(points_of(a), points_of(b)) == 0.0);
  CHECK(max_row_distance(points_of(a), points_of(make_mesh<OpenMesh_tri>(PME::make_capped_tube(12, 8, 0.5, 2.0)))) > 0.1);
}
#endif

TEMPLATE_TEST_CASE("engine: one rotation or scale for all faces gives the moved mesh", "[engine]", PME_TEST_MESH_TYPES)
{
  const Matrix3d R = Eigen::AngleAxisd(2.1, Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  for(const Matrix3d& M : {Matrix3d(R), Matrix3d(1.7 * Matrix3d::Identity()), Matrix3d(0.4 * R)})
  {
    TestType m = make_mesh<TestType>(PME::make_capped_tube(16, 10, 0.5, 3.0));
    const PME::Point_matrix X0 = points_of(m);
    PME::reconstruct_from_face_maps(m, Constant_face_map<TestType>{M});
    // No constraint: the barycentre (vertex mean) stays.
    const Eigen::RowVector3d c = X0.colwise().mean();
    const PME::Point_matrix expected = ((X0.rowwise() - c) * M.transpose()).rowwise() + c;
    CHECK(max_row_distance(points_of(m), expected) < exact_tolerance<TestType>() * bbox_diagonal(X0));
  }
}

TEMPLATE_TEST_CASE("solver: Dirichlet values are met and the rigid motion they imply follows", "[engine]", PME_TEST_MESH_TYPES)
{
  TestType m = make_mesh<TestType>(PME::make_capped_tube(20, 12, 0.5, 3.0));
  const PME::Point_matrix X0 = points_of(m);
  const PME::Discrete_operators ops = PME::make_discrete_operators(m);
  const Matrix3d R = Eigen::AngleAxisd(0.8, Vector3d::UnitX()).toRotationMatrix();
  const Vector3d shift(0.3, -0.2, 1.0);
  const PME::Point_matrix moved = (X0 * R.transpose()).rowwise() + shift.transpose();
  // Constrain the bottom ring, at its moved positions; guide with R.
  std::vector<bool> fixed(ops.number_of_vertices(), false);
  for(int k = 0; k < 20; ++k) fixed[std::size_t(k)] = true;
  PME::Poisson_solver<> solver(ops, fixed);
  CHECK(solver.gauge_vertices().empty());
  CHECK(solver.number_of_unknowns() == ops.number_of_vertices() - 20);
  const Eigen::MatrixXd rhs = PME::guidance_divergence(ops, X0, std::vector<Matrix3d>(ops.number_of_faces(), R));
  Eigen::MatrixXd X = X0;
  for(int k = 0; k < 20; ++k) X.row(k) = moved.row(k);
  solver.solve(rhs, X);
  CHECK(max_row_distance(X, moved) < exact_tolerance<TestType>() * bbox_diagonal(X0));
  for(int k = 0; k < 20; ++k) CHECK(X.row(k) == moved.row(k)); // exactly, not approximately

  // Batches: several shapes in one solve equal the shapes solved one by one.
  Eigen::MatrixXd rhs2(rhs.rows(), 6), X2(rhs.rows(), 6);
  rhs2 << rhs, PME::guidance_divergence(ops, X0, std::vector<Matrix3d>(ops.number_of_faces(), Matrix3d::Identity()));
  X2 << X, X0;
  solver.solve(rhs2, X2);
  CHECK(max_row_distance(X2.leftCols(3), moved) < exact_tolerance<TestType>() * bbox_diagonal(X0));
  CHECK(max_row_distance(X2.rightCols(3), X0) < exact_tolerance<TestType>() * bbox_diagonal(X0));
}

TEST_CASE("solver: values far from the origin lose no digits; the engine at every scale", "[engine][scale]")
{
  // Dirichlet and screening values moved by 1e8: the solution is the one at
  // the origin moved alike, to the rounding of the values themselves (the
  // system is solved for x - t, t the values' mean), where solving for x
  // directly loses the digits of b_F - L_FC x_C (1e-5 of the diagonal here).
  using Mesh = pme_test::Surface_mesh;
  const Mesh m = make_mesh<Mesh>(PME::make_capped_tube(20, 12, 0.5, 3.0));
  const PME::Point_matrix X0 = points_of(m);
  const PME::Discrete_operators ops = PME::make_discrete_operators(m);
  const Matrix3d R = Eigen::AngleAxisd(0.8, Vector3d::UnitX()).toRotationMatrix();
  const Eigen::MatrixXd rhs = PME::guidance_divergence(ops, X0, std::vector<Matrix3d>(ops.number_of_faces(), R));
  std::vector<bool> fixed(ops.number_of_vertices(), false);
  for(int k = 0; k < 20; ++k) fixed[std::size_t(k)] = true;
  const Eigen::RowVector3d far(1e8, -2e8, 3e8);
  for(int screened = 0; screened < 2; ++screened)
  {
    const std::vector<double> weights(screened ? ops.number_of_vertices() : 0, 0.05);
    PME::Poisson_solver<> solver(ops, fixed, weights);
    Eigen::MatrixXd near = X0, moved = X0.rowwise() + far;
    solver.solve(rhs, near);
    solver.solve(rhs, moved);
    INFO((screened ? "screened" : "Dirichlet") << ": " << max_row_distance(moved.rowwise() - far, near));
    CHECK(max_row_distance(moved.rowwise() - far, near) < 1e-7 * bbox_diagonal(X0));
  }
  // The one-call engine at the scales and offset.
  auto run = [&](const pme_test::Placement& p) {
    Mesh placed = make_mesh<Mesh>(pme_test::transformed(PME::make_capped_tube(20, 12, 0.5, 3.0), p.scale, p.offset));
    auto maps = placed.add_property_map<Mesh::Face_index, Matrix3d>("f:map", R).first;
    PME::reconstruct_from_face_maps(placed, maps);
    return points_of(placed);
  };
  const PME::Point_matrix one = run({1.0, Vector3d::Zero()});
  for(const pme_test::Placement& p : pme_test::placements())
  {
    INFO("scale " << p.scale << ", offset " << p.offset.transpose());
    CHECK(pme_test::placed_distance(one, run(p), p) < 1e-6);
  }
}

TEMPLATE_TEST_CASE("solver: components without constraint keep the requested barycentre", "[engine]", PME_TEST_MESH_TYPES)
{
  TestType m = make_mesh<TestType>(two_component_soup());
  const PME::Discrete_operators ops = PME::make_discrete_operators(m);
  REQUIRE(ops.number_of_components() == 2);
  const PME::Point_matrix X0 = points_of(m);
  const std::vector<int>& comp = ops.vertex_components();
  // Constrain one vertex of component 0 only; component 1 is gauged.
  std::vector<bool> fixed(ops.number_of_vertices(), false);
  fixed[0] = true;
  PME::Poisson_solver<> solver(ops, fixed);
  REQUIRE(solver.gauge_vertices().size() == 1);
  CHECK(comp[std::size_t(solver.gauge_vertices()[0])] == 1);
  const Matrix3d S = 1.5 * Matrix3d::Identity();
  const Eigen::MatrixXd rhs = PME::guidance_divergence(ops, X0, std::vector<Matrix3d>(ops.number_of_faces(), S));
  // Request the second component's barycentre at a new place.
  const Eigen::RowVector3d offset(0.0, 2.0, -1.0);
  Eigen::MatrixXd X = X0;
  Eigen::RowVector3d c1 = Eigen::RowVector3d::Zero();
  int n1 = 0;
  for(Eigen::Index i = 0; i < X.rows(); ++i)
    if(comp[std::size_t(i)] == 1) { X.row(i) += offset; c1 += X0.row(i); ++n1; }
  c1 /= n1;
  solver.solve(rhs, X);
  for(Eigen::Index i = 0; i < X.rows(); ++i)
  {
    const Eigen::RowVector3d expected =
      comp[std::size_t(i)] == 0 ? Eigen::RowVector3d(1.5 * (X0.row(i) - X0.row(0)) + X0.row(0))
                                : Eigen::RowVector3d(1.5 * (X0.row(i) - c1) + c1 + offset);
    CHECK((X.row(i) - expected).norm() < exact_tolerance<TestType>() * bbox_diagonal(X0));
  }
}

TEMPLATE_TEST_CASE("engine: degenerate faces get zero weight and are reported", "[engine]", PME_TEST_MESH_TYPES)
{
  PME::Triangle_soup s = PME::make_grid(6, 6);
  // Vertex (1,0) onto the segment from (0,0) to (1,1): face 0 becomes a sliver of zero area.
  s.points[1] = 0.5 * (s.points[0] + s.points[8]);
  TestType m = make_mesh<TestType>(s);
  const std::vector<int> degenerate = PME::degenerate_faces(m);
  REQUIRE(degenerate.size() == 1);
  CHECK(degenerate[0] == 0);
  const PME::Discrete_operators ops = PME::make_discrete_operators(m);
  CHECK(ops.area(0) == 0.0);
  CHECK(ops.hat_gradients(0).isZero(0.0));
  const PME::Point_matrix X0 = points_of(m);
  const PME::Reconstruction_report rep = PME::reconstruct_from_face_maps(m, Constant_face_map<TestType>{Matrix3d::Identity()});
  CHECK(rep.degenerate_faces == 1);
  CHECK(points_of(m).allFinite());
  CHECK(max_row_distance(points_of(m), X0) < exact_tolerance<TestType>() * bbox_diagonal(X0));
}

TEMPLATE_TEST_CASE("engine: constrained vertices in the one-call function stay put", "[engine]", PME_TEST_MESH_TYPES)
{
  TestType m = make_mesh<TestType>(PME::make_grid(10, 10));
  const PME::Point_matrix X0 = points_of(m);
  using vd = typename boost::graph_traits<TestType>::vertex_descriptor;
  PME::Indexed_mesh<TestType> im(m);
  std::map<vd, bool> flags;
  for(std::size_t i = 0; i < im.number_of_vertices(); ++i) flags[im.vertex(i)] = (i % 11 == 0); // the diagonal
  const Matrix3d R = Eigen::AngleAxisd(0.5, Vector3d::UnitZ()).toRotationMatrix();
  const PME::Reconstruction_report rep = PME::reconstruct_from_face_maps(
    m, Constant_face_map<TestType>{R},
    CGAL::parameters::vertex_is_constrained_map(boost::make_assoc_property_map(flags)));
  CHECK(rep.gauge_components == 0);
  const PME::Point_matrix X = points_of(m);
  for(Eigen::Index i = 0; i < X.rows(); ++i)
    if(i % 11 == 0) CHECK(X.row(i) == X0.row(i));
  CHECK(max_row_distance(X, X0) > 0.05); // the rest did move
}

TEMPLATE_TEST_CASE("engine: real meshes reconstruct exactly", "[engine][data]", PME_TEST_MESH_TYPES)
{
  const std::string dir = data_dir();
  if(dir.empty())
  {
    WARN("shared data folder not found: real-mesh reconstruction skipped");
    return;
  }
  const Matrix3d R = Eigen::AngleAxisd(1.0, Vector3d(0.2, 1.0, -0.4).normalized()).toRotationMatrix();
  for(const char* name : {"/compatible/sumner_cat/cat-reference.obj", "/standard/elephant.obj",
                          "/compatible/sumner_horse/horse_ref.obj", "/standard/camelhead.off"})
  {
    INFO(name);
    TestType m;
    REQUIRE(read_mesh(dir + name, m));
    const PME::Point_matrix X0 = points_of(m);
    const double diag = bbox_diagonal(X0);
    PME::reconstruct_from_face_maps(m, Constant_face_map<TestType>{Matrix3d::Identity()});
    CHECK(max_row_distance(points_of(m), X0) < exact_tolerance<TestType>() * diag);
    TestType r;
    REQUIRE(read_mesh(dir + name, r));
    PME::reconstruct_from_face_maps(r, Constant_face_map<TestType>{R});
    const Eigen::RowVector3d c = X0.colwise().mean();
    const PME::Point_matrix expected = ((X0.rowwise() - c) * R.transpose()).rowwise() + c;
    CHECK(max_row_distance(points_of(r), expected) < exact_tolerance<TestType>() * diag);
  }
}

TEMPLATE_TEST_CASE("solver: a screened solve is the least-squares fit with a pull toward given values", "[engine]",
                   PME_TEST_MESH_TYPES)
{
  TestType m = make_mesh<TestType>(PME::make_uv_sphere(8, 12));
  const PME::Discrete_operators ops = PME::make_discrete_operators(m);
  const PME::Point_matrix X0 = points_of(m);
  const std::size_t n = ops.number_of_vertices();
  std::vector<double> s(n);
  for(std::size_t i = 0; i < n; ++i) s[i] = 0.1 + 0.05 * double(i % 7);
  std::vector<bool> fixed(n, false);
  fixed[3] = true;
  PME::Poisson_solver<> solver(ops, fixed, s);
  CHECK(solver.gauge_vertices().empty()); // screening holds the component
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Vector3d::UnitY()).toRotationMatrix();
  const Eigen::MatrixXd rhs = PME::guidance_divergence(ops, X0, std::vector<Matrix3d>(ops.number_of_faces(), R));
  Eigen::MatrixXd x = X0;
  solver.solve(rhs, x);
  // The same system solved densely: (L + S)_FF x_F = b_F - L_FC x_C + S_F x0_F.
  Eigen::MatrixXd L = Eigen::MatrixXd(ops.cotangent_laplacian());
  for(std::size_t i = 0; i < n; ++i) L(Eigen::Index(i), Eigen::Index(i)) += s[i];
  Eigen::MatrixXd b = rhs;
  for(std::size_t i = 0; i < n; ++i) b.row(Eigen::Index(i)) += s[i] * X0.row(Eigen::Index(i));
  b -= L.col(3) * X0.row(3);
  std::vector<int> free_rows;
  for(int i = 0; i < int(n); ++i) if(i != 3) free_rows.push_back(i);
  const Eigen::MatrixXd Aff = L(free_rows, free_rows);
  const Eigen::MatrixXd dense = Aff.ldlt().solve(Eigen::MatrixXd(b(free_rows, Eigen::all)));
  CHECK((Eigen::MatrixXd(x(free_rows, Eigen::all)) - dense).norm() < 1e-10 * dense.norm());
  CHECK(x.row(3) == X0.row(3));
  // Identity guidance and the pull toward the mesh itself: the mesh comes back.
  Eigen::MatrixXd y = X0;
  const Eigen::MatrixXd identity_rhs =
    PME::guidance_divergence(ops, X0, std::vector<Matrix3d>(ops.number_of_faces(), Matrix3d::Identity()));
  solver.solve(identity_rhs, y);
  CHECK(max_row_distance(y, X0) < 1e-12 * bbox_diagonal(X0));
  // With buffers kept from solve to solve (whatever they held before, here
  // another size): the same solutions, bit for bit.
  PME::Poisson_solver<>::Solve_buffers buffers;
  buffers.xf = Eigen::MatrixXd::Constant(2, 5, 7.0);
  Eigen::MatrixXd x2 = X0, y2 = X0;
  solver.solve(rhs, x2, buffers);
  solver.solve(identity_rhs, y2, buffers);
  CHECK(x2 == x);
  CHECK(y2 == y);
  // Bad weights are named.
  s[5] = -1.0;
  CHECK_THROWS_WITH(PME::Poisson_solver<>(ops, fixed, s), Catch::Matchers::Contains("vertex 5"));
  CHECK_THROWS_AS(PME::Poisson_solver<>(ops, fixed, std::vector<double>(2, 1.0)), PME::Invalid_input);
}

// The cotangent Laplacian and the reduced matrix as triplet lists in face
// order give them: the references of the column-by-column assembly.
Eigen::SparseMatrix<double> laplacian_by_triplets(const PME::Discrete_operators& ops)
{
  std::vector<Eigen::Triplet<double>> t;
  for(std::size_t f = 0; f < ops.number_of_faces(); ++f)
  {
    if(ops.area(f) == 0.0) continue;
    const Matrix3d K = ops.area(f) * ops.hat_gradients(f).transpose() * ops.hat_gradients(f);
    for(int a = 0; a < 3; ++a)
      for(int b = 0; b < 3; ++b) t.emplace_back(ops.faces()[f][a], ops.faces()[f][b], K(a, b));
  }
  Eigen::SparseMatrix<double> L(Eigen::Index(ops.number_of_vertices()), Eigen::Index(ops.number_of_vertices()));
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

// Entry for entry, pattern included.
bool same_sparse(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b)
{
  if(a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  for(Eigen::Index k = 0; k < a.outerSize(); ++k)
  {
    Eigen::SparseMatrix<double>::InnerIterator i(a, k), j(b, k);
    for(; i && j; ++i, ++j)
      if(i.row() != j.row() || i.value() != j.value()) return false;
    if(i || j) return false;
  }
  return true;
}

TEST_CASE("solver: the parallel sparse product sums its terms in a fixed order; the symmetrization is exact",
          "[engine][solvers]")
{
  // A symmetric (random pattern and values, its diagonal stored), B with
  // 3,000 columns (three blocks of the product, in parallel), an entry of
  // value 0 (its terms are stored, as zeros), a column of B with no entry.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_int_distribution<int> row(0, 1999);
  std::vector<Eigen::Triplet<double>> ta, tb;
  for(int i = 0; i < 2000; ++i) ta.emplace_back(i, i, 4.0);
  for(int k = 0; k < 6000; ++k)
  {
    const int i = row(random), j = row(random);
    const double v = value(random);
    ta.emplace_back(i, j, v);
    ta.emplace_back(j, i, v);
  }
  for(int j = 0; j < 3000; ++j)
    if(j != 17)
      for(int k = 0; k < 3; ++k) tb.emplace_back(row(random), j, value(random));
  Eigen::SparseMatrix<double> A(2000, 2000), B(2000, 3000);
  A.setFromTriplets(ta.begin(), ta.end());
  tb.emplace_back(1, 5, 0.0);
  B.setFromTriplets(tb.begin(), tb.end());
  A.makeCompressed();
  B.makeCompressed();
  // the reference: the terms as triplets in the product's order (B's
  // entries in storage order, then A's), summed by setFromTriplets in that order
  std::vector<Eigen::Triplet<double>> terms;
  for(Eigen::Index j = 0; j < B.cols(); ++j)
    for(Eigen::SparseMatrix<double>::InnerIterator bk(B, j); bk; ++bk)
      for(Eigen::SparseMatrix<double>::InnerIterator ai(A, bk.row()); ai; ++ai)
        terms.emplace_back(int(ai.row()), int(j), ai.value() * bk.value());
  Eigen::SparseMatrix<double> expected(2000, 3000);
  expected.setFromTriplets(terms.begin(), terms.end());
  const Eigen::SparseMatrix<double> C = PME::internal::sparse_product(A, B);
  CHECK(same_sparse(C, expected));
  CHECK(C.col(17).nonZeros() == 0);
  CHECK((Eigen::MatrixXd(C) - Eigen::MatrixXd(A) * Eigen::MatrixXd(B)).cwiseAbs().maxCoeff() < 1e-12);

  // B^T A B: structurally symmetric, not to the last bit
  const Eigen::SparseMatrix<double> Bt = B.transpose();
  Eigen::SparseMatrix<double> G = PME::internal::sparse_product(Bt, PME::internal::sparse_product(A, B));
  const Eigen::SparseMatrix<double> Gt = G.transpose();
  const Eigen::SparseMatrix<double> mean = 0.5 * (G + Gt);
  CHECK(Eigen::SparseMatrix<double>(G - Gt).coeffs().cwiseAbs().maxCoeff() > 0.0);
  PME::internal::symmetrize(G);
  CHECK(same_sparse(G, mean));
  CHECK(Eigen::SparseMatrix<double>(G - Eigen::SparseMatrix<double>(G.transpose())).coeffs().cwiseAbs().maxCoeff() == 0.0);

  // the rows of M^T X, three columns and one
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(2000, 3);
  Eigen::MatrixXd Y;
  PME::internal::transpose_product(B, X, Y);
  CHECK((Y - Eigen::MatrixXd(B.transpose()) * X).cwiseAbs().maxCoeff() < 1e-12);
  PME::internal::transpose_product(A, X.col(1), Y);
  CHECK((Y - A * X.col(1)).cwiseAbs().maxCoeff() < 1e-12);
  const Eigen::MatrixXd X5 = Eigen::MatrixXd::Random(2000, 5);
  PME::internal::transpose_product(A, X5, Y);
  CHECK((Y - A * X5).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("operators and solver: the column-by-column assembly equals the triplet sums, entry for entry", "[engine]")
{
  // A grid large enough for the parallel loops, with a sliver (zero area),
  // a face naming a vertex twice and a vertex on no face.
  PME::Triangle_soup s = PME::make_grid(60, 50);
  s.points[1] = 0.5 * (s.points[0] + s.points[62]);
  s.triangles.push_back({{5, 5, 6}});
  s.points.push_back(Vector3d(3.0, 3.0, 1.0));
  const PME::Point_matrix X = PME::soup_points(s);
  const PME::Discrete_operators ops(X, s.triangles);
  REQUIRE(ops.number_of_faces() > PME::internal::parallel_threshold);
  REQUIRE(ops.degenerate_faces().size() == 2);
  const Eigen::SparseMatrix<double>& L = ops.cotangent_laplacian();
  CHECK(same_sparse(L, laplacian_by_triplets(ops)));
  const Eigen::Index lone = X.rows() - 1;
  CHECK(L.col(lone).nonZeros() == 0);

  // The reduced matrix: the free rows and columns, the screening added on
  // the diagonal after L's entry (or alone, at the vertex on no face).
  const std::size_t n = ops.number_of_vertices();
  std::vector<bool> fixed(n, false);
  fixed[3] = fixed[200] = fixed[n - 2] = true;
  std::vector<double> weight(n, 0.0);
  for(std::size_t i = 0; i < n; ++i) weight[i] = i % 5 == 0 ? 0.0 : 0.01 * double(1 + i % 3);
  weight[std::size_t(lone)] = 0.5;
  for(bool screened : {false, true})
  {
    // Without screening the vertex on no face is a component of its own
    // with no constraint: the solver pins it (its gauge).
    std::vector<int> free_index(n, -1);
    int m = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(!fixed[i] && (screened || Eigen::Index(i) != lone)) free_index[i] = m++;
    std::vector<Eigen::Triplet<double>> t;
    for(Eigen::Index c = 0; c < L.outerSize(); ++c)
      for(Eigen::SparseMatrix<double>::InnerIterator it(L, c); it; ++it)
        if(free_index[std::size_t(it.row())] >= 0 && free_index[std::size_t(c)] >= 0)
          t.emplace_back(free_index[std::size_t(it.row())], free_index[std::size_t(c)], it.value());
    if(screened)
      for(std::size_t i = 0; i < n; ++i)
        if(free_index[i] >= 0 && weight[i] > 0.0) t.emplace_back(free_index[i], free_index[i], weight[i]);
    Eigen::SparseMatrix<double> reference(m, m);
    reference.setFromTriplets(t.begin(), t.end());
    const PME::Poisson_solver<> solver(ops, fixed, screened ? weight : std::vector<double>());
    CHECK(solver.gauge_vertices().size() == (screened ? 0u : 1u));
    CHECK(solver.number_of_unknowns() == std::size_t(m));
    CHECK(same_sparse(solver.reduced_matrix(), reference));
    if(screened) CHECK(solver.reduced_matrix().coeff(m - 1, m - 1) == 0.5);
  }
}

TEST_CASE("engine: the domain as its own guidance source equals the general form, block by block", "[engine]")
{
  // More faces than one block of the parallel scatter (65,536), so that
  // the blocks' seams are crossed.
  const PME::Triangle_soup s = PME::make_uv_sphere(160, 240);
  REQUIRE(s.triangles.size() > 70000);
  const PME::Point_matrix X = PME::soup_points(s);
  const PME::Discrete_operators ops(X, s.triangles);
  std::vector<Eigen::Matrix3d> maps(s.triangles.size());
  for(std::size_t f = 0; f < maps.size(); ++f)
    maps[f] = (1.0 + 0.3 * std::sin(0.01 * double(f))) *
              Eigen::AngleAxisd(0.002 * double(f), Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  auto map = [&](std::size_t f) { return maps[f]; };
  Eigen::MatrixXd general = Eigen::MatrixXd::Zero(X.rows(), 3), own = general, one_call = general;
  PME::Face_map_guidance(ops, X).add_divergence(map, general);
  PME::Face_map_guidance(ops).add_divergence(map, own);
  PME::add_guidance_divergence(ops, X, map, one_call);
  // The serial sum in face order, which the blocks must reproduce exactly.
  Eigen::MatrixXd serial = Eigen::MatrixXd::Zero(X.rows(), 3);
  for(std::size_t f = 0; f < s.triangles.size(); ++f)
  {
    if(ops.area(f) == 0.0) continue;
    Eigen::Matrix3d P;
    for(int c = 0; c < 3; ++c) P.row(c) = X.row(s.triangles[f][c]);
    const Eigen::Matrix3d m = PME::Face_map_guidance::constant_part(ops, f, P) * maps[f].transpose();
    for(int c = 0; c < 3; ++c) serial.row(s.triangles[f][c]) += m.row(c);
  }
  CHECK((one_call - serial).cwiseAbs().maxCoeff() == 0.0);
  const double scale = general.cwiseAbs().maxCoeff();
  REQUIRE(scale > 0.0);
  CHECK((own - general).cwiseAbs().maxCoeff() < 1e-12 * scale);
  // A solve with the domain's own guidance and identity maps returns the domain.
  std::vector<bool> constrained(std::size_t(X.rows()), false);
  constrained[0] = true;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(X.rows(), 3), x = X;
  PME::Face_map_guidance(ops).add_divergence([](std::size_t) { return Eigen::Matrix3d::Identity(); }, rhs);
  PME::Poisson_solver<>(ops, constrained).solve(rhs, x);
  CHECK((x - X).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("engine: a metric given face by face equals the shared one, and joins pieces placed apart", "[engine]")
{
  const PME::Triangle_soup s = PME::make_uv_sphere(8, 12);
  const PME::Point_matrix X = PME::soup_points(s);
  std::vector<Eigen::Matrix3d> corners;
  for(const PME::Triangle& t : s.triangles)
  {
    Eigen::Matrix3d P;
    for(int c = 0; c < 3; ++c) P.row(c) = X.row(t[c]);
    corners.push_back(P);
  }
  const PME::Discrete_operators shared(X, s.triangles), per_face(std::size_t(X.rows()), s.triangles, corners);
  CHECK((Eigen::MatrixXd(shared.cotangent_laplacian()) - Eigen::MatrixXd(per_face.cotangent_laplacian())).norm() <
        1e-12);
  const std::vector<Eigen::Matrix3d> maps(s.triangles.size(), Eigen::Matrix3d::Identity());
  Eigen::MatrixXd r1 = Eigen::MatrixXd::Zero(X.rows(), 3), r2 = r1;
  PME::Face_map_guidance(shared, X).add_divergence([&](std::size_t f) { return maps[f]; }, r1);
  PME::Face_map_guidance(per_face, corners).add_divergence([&](std::size_t f) { return maps[f]; }, r2);
  CHECK((r1 - r2).norm() < 1e-12);
  // The upper half's faces moved 5 units away: solving with the equator
  // held on the sphere still gives the sphere (each face's own rest shape).
  std::vector<Eigen::Matrix3d> apart = corners;
  std::vector<bool> constrained(std::size_t(X.rows()), false);
  for(std::size_t f = 0; f < s.triangles.size(); ++f)
    if(corners[f].col(2).sum() > 0.0) apart[f].rowwise() += Eigen::RowVector3d(5.0, 0.0, 0.0);
  for(Eigen::Index v = 0; v < X.rows(); ++v)
    if(std::abs(X(v, 2)) < 0.2) constrained[std::size_t(v)] = true;
  const PME::Discrete_operators joined(std::size_t(X.rows()), s.triangles, apart);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(X.rows(), 3), x = X;
  PME::Face_map_guidance(joined, apart).add_divergence([&](std::size_t f) { return maps[f]; }, rhs);
  PME::Poisson_solver<> solver(joined, constrained);
  solver.solve(rhs, x);
  CHECK((x - X).cwiseAbs().maxCoeff() < 1e-9);
  // wrong sizes and non-finite corners are refused
  CHECK_THROWS_WITH(PME::Discrete_operators(std::size_t(X.rows()), s.triangles, std::vector<Eigen::Matrix3d>(3)),
                    Catch::Contains("face corner sets for"));
  apart[4](1, 1) = std::nan("");
  CHECK_THROWS_WITH(PME::Discrete_operators(std::size_t(X.rows()), s.triangles, apart),
                    Catch::Contains("face 4 has a non-finite corner"));
}

TEST_CASE("solver: CGAL's solver traits, adapted, give the default factorization's solution", "[engine][solvers]")
{
  using Cgal_ldlt = CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>;
  using Adapted = PME::Cgal_factorization_traits<Cgal_ldlt>;
  static_assert(std::is_same<PME::Poisson_solver<Cgal_ldlt>::Factorization, Adapted>::value,
                "CGAL's traits are adapted by the solver itself");
  pme_test::Surface_mesh a = make_mesh<pme_test::Surface_mesh>(PME::make_capped_tube(12, 8, 0.5, 2.0)), b = a, c = a;
  const PME::Point_matrix X0 = points_of(a);
  const Matrix3d R = Eigen::AngleAxisd(0.8, Vector3d(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
  PME::reconstruct_from_face_maps(a, Constant_face_map<pme_test::Surface_mesh>{R});
  PME::reconstruct_from_face_maps(b, Constant_face_map<pme_test::Surface_mesh>{R},
                                  CGAL::parameters::sparse_linear_solver(Adapted()));
  // As CGAL's own functions take it: the traits object itself.
  PME::reconstruct_from_face_maps(c, Constant_face_map<pme_test::Surface_mesh>{R},
                                  CGAL::parameters::sparse_linear_solver(Cgal_ldlt()));
  CHECK(max_row_distance(points_of(a), points_of(b)) < 1e-9 * bbox_diagonal(X0));
  CHECK(max_row_distance(points_of(b), points_of(c)) == 0.0);
  CHECK(max_row_distance(points_of(a), X0) > 0.1);

  // Through the solver class: Dirichlet values met, as with the default.
  const PME::Discrete_operators ops = PME::make_discrete_operators(b);
  std::vector<bool> fixed(ops.number_of_vertices(), false);
  fixed[0] = fixed[5] = true;
  const PME::Poisson_solver<Adapted> adapted(ops, fixed);
  const PME::Poisson_solver<> plain(ops, fixed);
  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(Eigen::Index(ops.number_of_vertices()), 3);
  Eigen::MatrixXd x1 = X0, x2 = X0;
  adapted.solve(rhs, x1);
  plain.solve(rhs, x2);
  CHECK((x1 - x2).norm() < 1e-9 * (1.0 + x2.norm()));
  CHECK((x1.row(5) - X0.row(5)).norm() == 0.0);
}

// A closed tube with two constrained vertices: a Dirichlet system for the
// solver models to agree on.
struct Tube_system
{
  pme_test::Surface_mesh m = make_mesh<pme_test::Surface_mesh>(PME::make_capped_tube(12, 8, 0.5, 2.0));
  PME::Point_matrix X0 = points_of(m);
  PME::Discrete_operators ops = PME::make_discrete_operators(m);
  std::vector<bool> fixed = constrained(ops.number_of_vertices());
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(Eigen::Index(ops.number_of_vertices()), 3);

  static std::vector<bool> constrained(std::size_t n)
  {
    std::vector<bool> f(n, false);
    f[0] = f[5] = true;
    return f;
  }
};

TEST_CASE("solver: the conjugate-gradient model reaches the factorization's solution and starts from the values given",
          "[engine][solvers]")
{
  Tube_system t;
  const PME::Point_matrix& X0 = t.X0;
  const PME::Discrete_operators& ops = t.ops;
  const std::vector<bool>& fixed = t.fixed;
  const Eigen::MatrixXd& rhs = t.rhs;
  const PME::Poisson_solver<PME::Conjugate_gradient_traits> cg(ops, fixed, PME::Conjugate_gradient_traits(1e-12));
  const PME::Poisson_solver<> plain(ops, fixed);
  Eigen::MatrixXd x1 = X0, x2 = X0;
  cg.solve(rhs, x1);
  plain.solve(rhs, x2);
  CHECK((x1 - x2).norm() < 1e-8 * (1.0 + x2.norm()));
  CHECK((x1.row(5) - X0.row(5)).norm() == 0.0);
  const int cold = cg.factorization().last_iterations();
  CHECK(cold > 5);
  // From the solution itself: no iteration.
  Eigen::MatrixXd x3 = x1;
  cg.solve(rhs, x3);
  CHECK(cg.factorization().last_iterations() < cold / 4);
  CHECK((x3 - x2).norm() < 1e-8 * (1.0 + x2.norm()));

  // Too few iterations: a Solver_failure, x left as it was.
  const PME::Poisson_solver<PME::Conjugate_gradient_traits> short_cg(ops, fixed, PME::Conjugate_gradient_traits(1e-12, 2));
  Eigen::MatrixXd x4 = X0;
  CHECK_THROWS_AS(short_cg.solve(rhs, x4), PME::Solver_failure);
  CHECK(x4 == X0);
  // Settings out of range are named.
  CHECK_THROWS_WITH(PME::Conjugate_gradient_traits(0.0), Catch::Contains("tolerance must be in (0, 1), got 0"));
  CHECK_THROWS_WITH(PME::Conjugate_gradient_traits(1e-8, 0), Catch::Contains("max_iterations must be at least 1, got 0"));
}

TEST_CASE("solver: multigrid-preconditioned conjugate gradients reach the factorization's solution in tens of iterations",
          "[engine][solvers]")
{
  // a 64 x 96 tube held at two vertices: a Dirichlet system, where the diagonal needs hundreds of iterations
  const pme_test::Surface_mesh m = make_mesh<pme_test::Surface_mesh>(PME::make_capped_tube(64, 96, 0.5, 3.0));
  const PME::Discrete_operators ops = PME::make_discrete_operators(m);
  std::vector<bool> fixed(ops.number_of_vertices(), false);
  fixed[0] = fixed[ops.number_of_vertices() / 2] = true;
  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(Eigen::Index(ops.number_of_vertices()), 3);
  const PME::Point_matrix X0 = points_of(m);
  const PME::Poisson_solver<> exact(ops, fixed);
  const PME::Poisson_solver<PME::Conjugate_gradient_traits> jacobi(ops, fixed, PME::Conjugate_gradient_traits(1e-10));
  const PME::Poisson_solver<PME::Conjugate_gradient_traits> multigrid(
    ops, fixed, PME::Conjugate_gradient_traits(1e-10, 20000, PME::Cg_preconditioner::Multigrid));
  Eigen::MatrixXd x_exact = X0, x_jacobi = X0, x_multigrid = X0;
  exact.solve(rhs, x_exact);
  jacobi.solve(rhs, x_jacobi);
  multigrid.solve(rhs, x_multigrid);
  CHECK((x_multigrid - x_exact).norm() < 1e-7 * (1.0 + x_exact.norm()));
  CHECK((x_jacobi - x_exact).norm() < 1e-7 * (1.0 + x_exact.norm()));
  CHECK(multigrid.factorization().multigrid_levels() >= 2);
  CHECK(multigrid.factorization().last_iterations() <= 30);
  CHECK(jacobi.factorization().last_iterations() > 5 * multigrid.factorization().last_iterations());
  CHECK(std::string(multigrid.factorization().name()) == "conjugate gradients (multigrid)");
  // from the solution: at most one iteration
  Eigen::MatrixXd again = x_multigrid;
  multigrid.solve(rhs, again);
  CHECK(multigrid.factorization().last_iterations() <= 1);

  // A batch (three shapes and two more columns) iterates three columns at
  // a time: each part is the same, bit for bit, as when solved alone, and
  // the batch reports the slowest part's iterations.
  const Eigen::Index n = rhs.rows();
  const Eigen::MatrixXd batch_rhs = Eigen::MatrixXd::Random(n, 11);
  Eigen::MatrixXd batch_start(n, 11);
  for(Eigen::Index c = 0; c < 11; ++c) batch_start.col(c) = X0.col(c % 3);
  for(const auto* solver : {&jacobi, &multigrid})
  {
    Eigen::MatrixXd batch = batch_start;
    solver->solve(batch_rhs, batch);
    const int batch_iterations = solver->factorization().last_iterations();
    int slowest = 0;
    for(Eigen::Index first = 0; first < 11; first += 3)
    {
      const Eigen::Index width = std::min<Eigen::Index>(3, 11 - first);
      Eigen::MatrixXd part = batch_start.middleCols(first, width);
      solver->solve(batch_rhs.middleCols(first, width), part);
      slowest = std::max(slowest, solver->factorization().last_iterations());
      CHECK(part == batch.middleCols(first, width));
    }
    CHECK(batch_iterations == slowest);
    CHECK(slowest > 1);
  }
}

TEST_CASE("solver: the automatic model factors when the estimate fits the budget, runs conjugate gradients otherwise",
          "[engine][solvers]")
{
  Tube_system t;
  pme_test::Surface_mesh& m = t.m;
  const PME::Point_matrix& X0 = t.X0;
  const PME::Discrete_operators& ops = t.ops;
  const std::vector<bool>& fixed = t.fixed;
  const Eigen::MatrixXd& rhs = t.rhs;
  const PME::Poisson_solver<PME::Eigen_simplicial_ldlt_traits> reference(ops, fixed);
  Eigen::MatrixXd expected = X0;
  reference.solve(rhs, expected);
  const PME::Conjugate_gradient_traits tight(1e-12);
  auto solution = [&](const PME::Poisson_solver<PME::Automatic_solver_traits>& s) {
    Eigen::MatrixXd x = X0;
    s.solve(rhs, x);
    return x;
  };
  // The factor of L_FF has at least the nonzeros of its lower triangle.
  const Eigen::SparseMatrix<double>& A = reference.reduced_matrix();
  const double lower = double(A.nonZeros() + A.rows()) / 2.0;

  const PME::Poisson_solver<PME::Automatic_solver_traits> roomy(
    ops, fixed, PME::Automatic_solver_traits("auto", 1e12, tight));
#ifdef PME_HAS_CHOLMOD
  CHECK(roomy.factorization().chosen() == "cholmod");
  CHECK(roomy.factorization().estimated_factor_bytes() >= 1.6 * 8.0 * lower);
#else
  CHECK(roomy.factorization().chosen() == "ldlt");
  CHECK(roomy.factorization().estimated_factor_bytes() >= 12.0 * lower);
#endif
  CHECK(roomy.factorization().memory_budget_bytes() == 1e12);
  CHECK_THAT(roomy.solver_description(), Catch::StartsWith(roomy.factorization().name() + " (automatic: factor about"));
  CHECK((solution(roomy) - expected).norm() < 1e-9 * (1.0 + expected.norm()));

  // A budget below the estimate: conjugate gradients, the same solution within their tolerance.
  const PME::Poisson_solver<PME::Automatic_solver_traits> tight_budget(
    ops, fixed, PME::Automatic_solver_traits("auto", 1000.0, tight));
  // (held at two vertices: not screened, so multigrid-preconditioned)
  CHECK(tight_budget.factorization().chosen() == "amg");
  CHECK_THAT(tight_budget.solver_description(),
             Catch::StartsWith("conjugate gradients (multigrid) (automatic: a ") && Catch::Contains("more than the budget of 0.00 GB"));
  CHECK((solution(tight_budget) - expected).norm() < 1e-8 * (1.0 + expected.norm()));
  CHECK(tight_budget.factorization().last_iterations() >= 1); // (this small, the hierarchy is its factored coarsest level)
  // screened and over the budget: Jacobi
  const PME::Poisson_solver<PME::Automatic_solver_traits> screened_tight(
    ops, std::vector<bool>(ops.number_of_vertices(), false), std::vector<double>(ops.number_of_vertices(), 0.01),
    PME::Automatic_solver_traits("auto", 1000.0, tight));
  CHECK(screened_tight.factorization().chosen() == "cg");
  CHECK_THAT(screened_tight.solver_description(), Catch::StartsWith("conjugate gradients (Jacobi) (automatic: a "));

  // The default budget is a share of this machine's memory: a small mesh factors.
  const PME::Poisson_solver<> by_default(ops, fixed);
  CHECK(by_default.factorization().chosen() != "cg");
  CHECK(by_default.factorization().memory_budget_bytes() > by_default.factorization().estimated_factor_bytes());
  // Held at two vertices only, the rows away from them sum to zero: not screened.
  CHECK_FALSE(by_default.factorization().screened());
  const PME::Poisson_solver<> screened(ops, std::vector<bool>(ops.number_of_vertices(), false),
                                       std::vector<double>(ops.number_of_vertices(), 0.01));
  CHECK(screened.factorization().screened());
  // A few weakly screened rows (on a noisy mesh, the corners of
  // near-degenerate faces, whose cotangent weights are large) keep the
  // matrix screened; a row without screening, or too many weak ones, do not.
  REQUIRE(ops.number_of_vertices() >= 100);
  const std::vector<bool> none(ops.number_of_vertices(), false);
  std::vector<double> weak(ops.number_of_vertices(), 0.01);
  weak[0] = 1e-6;
  CHECK(PME::Poisson_solver<>(ops, none, weak).factorization().screened());
  weak[0] = 0.0;
  CHECK_FALSE(PME::Poisson_solver<>(ops, none, weak).factorization().screened());
  for(std::size_t i = 0; i < weak.size() / 50; ++i) weak[i] = 1e-6;
  CHECK_FALSE(PME::Poisson_solver<>(ops, none, weak).factorization().screened());

  // Named solvers run what they name, without an estimate for conjugate gradients.
  for(const std::string& name : PME::Automatic_solver_traits::names())
  {
    const PME::Poisson_solver<PME::Automatic_solver_traits> named(ops, fixed, PME::Automatic_solver_traits(name, 0.0, tight));
    if(name != "auto")
    {
      CHECK(named.factorization().chosen() == name);
      CHECK(named.solver_description() == named.factorization().name());
      CHECK(named.factorization().memory_budget_bytes() < 0.0); // no comparison made
    }
    CHECK((solution(named) - expected).norm() < 1e-8 * (1.0 + expected.norm()));
  }
  CHECK_THROWS_WITH(PME::Automatic_solver_traits("superlu"),
                    Catch::StartsWith("unknown solver 'superlu' (the solvers: auto, ") && Catch::Contains("ldlt, cg, amg"));
  CHECK_THROWS_WITH(PME::Automatic_solver_traits("auto", -1.0),
                    Catch::Contains("memory budget must be 0 (automatic) or a positive number of bytes, got -1"));

  // The algorithms copy the description into their reports.
  auto maps = m.add_property_map<pme_test::Surface_mesh::Face_index, Eigen::Matrix3d>("f:id", Eigen::Matrix3d::Identity()).first;
  const PME::Reconstruction_report r = PME::reconstruct_from_face_maps(
    m, maps, CGAL::parameters::sparse_linear_solver(PME::Automatic_solver_traits("auto", 1000.0)));
  CHECK_THAT(r.solver, Catch::StartsWith("conjugate gradients (multigrid) (automatic:"));
  CHECK((points_of(m) - X0).norm() < 1e-6 * X0.norm());
}

// A backend of the test's own, registered as a program would register
// one: a plain PoissonFactorizationTraits model (no split form), counting
// its factorizations.
struct Counting_ldlt
{
  static int& factorizations()
  {
    static int n = 0;
    return n;
  }
  bool factor(const Eigen::SparseMatrix<double>& A)
  {
    ++factorizations();
    return ldlt.factor(A);
  }
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const { return ldlt.solve(B, X); }
  static const char* name() { return "test counting LDLT"; }
  PME::Eigen_simplicial_ldlt_traits ldlt;
};
PME::Solver_backend counting_backend(const std::string& name)
{
  return {name, 0, [](const PME::Conjugate_gradient_traits&) -> std::unique_ptr<PME::Runtime_factorization> {
            return std::make_unique<PME::Runtime_model<Counting_ldlt>>();
          }};
}
const bool counting_registered = PME::Solver_registry::add(counting_backend("test-ldlt"));

TEST_CASE("solver registry: a program's own backend is named like the library's, in a fixed order", "[engine][solvers]")
{
  CHECK(counting_registered);
  // a name is registered once; an entry without a name or a factory is refused
  CHECK_FALSE(PME::Solver_registry::add(counting_backend("test-ldlt")));
  CHECK_FALSE(PME::Solver_registry::add(counting_backend("ldlt")));
  CHECK_FALSE(PME::Solver_registry::add(counting_backend("")));
  CHECK_FALSE(PME::Solver_registry::add(PME::Solver_backend{"no-factory", 0, nullptr}));

  // the automatic model's own, then the registered (by rank, then by name, whatever the registration order)
  const std::vector<std::string> names = PME::Automatic_solver_traits::names();
  std::vector<std::string> expected = {"auto"};
#ifdef PME_HAS_CHOLMOD
  expected.push_back("cholmod");
#endif
  for(const char* n : {"ldlt", "cg", "amg", "test-ldlt"}) expected.push_back(n);
  CHECK(names == expected);
  CHECK_FALSE(PME::Solver_registry::add(counting_backend("auto")));
  CHECK_FALSE(PME::Solver_registry::add(counting_backend("cg")));

  Tube_system t;
  const PME::Poisson_solver<PME::Eigen_simplicial_ldlt_traits> reference(t.ops, t.fixed);
  Eigen::MatrixXd expected_x = t.X0;
  reference.solve(t.rhs, expected_x);
  const int before = Counting_ldlt::factorizations();
  const PME::Poisson_solver<PME::Automatic_solver_traits> mine(t.ops, t.fixed, PME::Automatic_solver_traits("test-ldlt"));
  CHECK(Counting_ldlt::factorizations() == before + 1);
  CHECK(mine.factorization().chosen() == "test-ldlt");
  CHECK(mine.solver_description() == "test counting LDLT");
  CHECK(mine.factorization().estimated_factor_bytes() == 0.0); // no split form: no estimate
  Eigen::MatrixXd x = t.X0;
  mine.solve(t.rhs, x);
  CHECK((x - expected_x).norm() <= 1e-12 * (1.0 + expected_x.norm()));
}

} // namespace pme_test_engine
