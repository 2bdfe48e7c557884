// Poisson shape interpolation on Surface_mesh and Polyhedron_3: end points,
// identity, volume of a 180-degree bend, a 270-degree twist, symmetry,
// several key shapes, local morphing, blended deformation, the anchor, real
// pairs, and bad input.
#include "test_support.h"

#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <catch2/catch.hpp>

#include <limits>

// In its own namespace: the tests are compiled as unity batches (test/CMakeLists.txt).
namespace pme_test_interpolation {

namespace PME = Poisson_mesh_editing;
using namespace pme_test;
using Catch::Matchers::Contains;

namespace {

constexpr int kAround = 24, kAlong = 40;
constexpr double kRadius = 0.25, kLength = 4.0;

PME::Triangle_soup straight_tube() { return PME::make_capped_tube(kAround, kAlong, kRadius, kLength); }

// Roundness of ring r: (max - min) / mean of the distances to its centroid.
double ring_roundness(const PME::Point_matrix& X, int r)
{
  const auto ring = X.middleRows(r * kAround, kAround);
  const Eigen::RowVector3d c = ring.colwise().mean();
  const Eigen::VectorXd d = (ring.rowwise() - c).rowwise().norm();
  return (d.maxCoeff() - d.minCoeff()) / d.mean();
}

// The end-point property: t = 0 and t = 1 give the key shapes to 1e-8 of the diagonal.
template <class Interpolator>
void check_end_points(const Interpolator& psi)
{
  const PME::Point_matrix& A = psi.key_shapes()[0];
  const PME::Point_matrix& B = psi.key_shapes()[1];
  const double diag = PME::bounding_box_diagonal(A);
  CHECK(PME::max_vertex_distance(psi.compute(0.0), A) < 1e-8 * diag);
  CHECK(PME::max_vertex_distance(psi.compute(1.0), B) < 1e-8 * diag);
}

double ring_radius(const PME::Point_matrix& X, int r)
{
  const auto ring = X.middleRows(r * kAround, kAround);
  const Eigen::RowVector3d c = ring.colwise().mean();
  return (ring.rowwise() - c).rowwise().norm().mean();
}

} // namespace

TEMPLATE_TEST_CASE("interpolation: end points reproduce source and target", "[interpolation]", pme_test::Surface_mesh,
                   pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(straight_tube());
  const TestType b = make_mesh<TestType>(PME::bent_copy(straight_tube(), 0.75 * M_PI, kLength));
  const PME::Poisson_shape_interpolator<TestType> psi(a, b);
  check_end_points(psi);
  const PME::Point_matrix& B = psi.key_shapes()[1];
  const double diag = PME::bounding_box_diagonal(B);
  // Through an output mesh as well.
  TestType out = a;
  psi.write(1.0, out);
  CHECK(PME::max_vertex_distance(PME::read_indexed_mesh(out).points, B) < 1e-8 * diag);
  // The one-call function.
  TestType out2 = a;
  PME::interpolate_shapes(a, b, 1.0, out2);
  CHECK(PME::max_vertex_distance(PME::read_indexed_mesh(out2).points, B) < 1e-8 * diag);
  // ... into a mesh of another type, through the output's own point map.
  pme_test::Polyhedron poly_out = make_mesh<pme_test::Polyhedron>(straight_tube());
  auto poly_points = get(CGAL::vertex_point, poly_out);
  PME::interpolate_shapes(a, b, 1.0, poly_out, CGAL::parameters::default_values(), CGAL::parameters::default_values(),
                          CGAL::parameters::vertex_point_map(poly_points));
  CHECK(PME::max_vertex_distance(PME::read_indexed_mesh(poly_out).points, B) < 1e-8 * diag);
}

TEST_CASE("interpolation at scales 1e-6 and 1e6 and an offset of 1e8 is the scale-1 result placed alike",
          "[interpolation][scale]")
{
  using Mesh = pme_test::Surface_mesh;
  const PME::Triangle_soup a = straight_tube(), b = PME::bent_copy(straight_tube(), 0.75 * M_PI, kLength);
  auto run = [&](const pme_test::Placement& p) {
    const Mesh ma = make_mesh<Mesh>(pme_test::transformed(a, p.scale, p.offset));
    const Mesh mb = make_mesh<Mesh>(pme_test::transformed(b, p.scale, p.offset));
    const PME::Poisson_shape_interpolator<Mesh> psi(ma, mb);
    return psi.compute(0.4);
  };
  const PME::Point_matrix one = run({1.0, Eigen::Vector3d::Zero()});
  for(const pme_test::Placement& p : pme_test::placements())
  {
    INFO("scale " << p.scale << ", offset " << p.offset.transpose());
    CHECK(pme_test::placed_distance(one, run(p), p) < 1e-6);
  }
}

TEMPLATE_TEST_CASE("interpolation: identical key shapes give the source at every t", "[interpolation]",
                   pme_test::Surface_mesh, pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(PME::make_uv_sphere(12, 20));
  const PME::Poisson_shape_interpolator<TestType> psi(a, a);
  const PME::Point_matrix& A = psi.key_shapes()[0];
  for(double t : {0.0, 0.2, 0.5, 0.9, 1.0})
    CHECK(PME::max_vertex_distance(psi.compute(t), A) < 1e-10 * PME::bounding_box_diagonal(A));
  CHECK(psi.report().max_rotation_angle < 1e-6);
}

TEMPLATE_TEST_CASE("interpolation: a tube bent by 180 degrees keeps its volume, linear blending does not",
                   "[interpolation]", pme_test::Surface_mesh, pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(straight_tube());
  const TestType b = make_mesh<TestType>(PME::bent_copy(straight_tube(), M_PI, kLength));
  const PME::Poisson_shape_interpolator<TestType> psi(a, b);
  const auto& F = psi.triangles();
  const double v0 = PME::enclosed_volume(psi.key_shapes()[0], F);
  const double v1 = PME::enclosed_volume(psi.key_shapes()[1], F);
  const double vmid = PME::enclosed_volume(psi.compute(0.5), F);
  const double vlin = PME::enclosed_volume(PME::linear_interpolation(psi.key_shapes()[0], psi.key_shapes()[1], 0.5), F);
  INFO("volumes: source " << v0 << ", target " << v1 << ", Poisson mid " << vmid << ", linear mid " << vlin);
  CHECK(std::abs(vmid - v0) < 0.02 * v0);
  CHECK(std::abs(vmid - v1) < 0.02 * v1);
  CHECK(vlin < 0.7 * std::min(v0, v1));
}

TEMPLATE_TEST_CASE("interpolation: a bar twisted by 270 degrees morphs without flips, sections stay round",
                   "[interpolation]", pme_test::Surface_mesh, pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(straight_tube());
  const TestType b = make_mesh<TestType>(PME::twisted_copy(straight_tube(), 1.5 * M_PI, kLength));
  const PME::Poisson_shape_interpolator<TestType> psi(a, b);
  CHECK(psi.report().faces_beyond_half_turn > 0);                      // the branch logic was needed
  CHECK(psi.report().max_rotation_angle == Approx(1.5 * M_PI).margin(0.05));
  const auto& F = psi.triangles();
  std::vector<double> times;
  for(int i = 0; i < 20; ++i) times.push_back(i / 19.0);
  PME::Point_matrix previous = psi.key_shapes()[0];
  const double r0 = ring_radius(previous, kAlong / 2);
  std::size_t flips = 0, flips_between_frames = 0;
  double worst_roundness = 0.0, worst_radius_change = 0.0;
  std::vector<std::pair<std::size_t, std::size_t>> progress_calls;
  psi.compute_sequence(times, [&](std::size_t i, const PME::Point_matrix& X) {
    flips += psi.count_flipped_faces(X, times[i]);
    flips_between_frames += PME::count_flipped_faces(X, F, PME::face_normals(previous, F));
    for(int r : {kAlong / 4, kAlong / 2, 3 * kAlong / 4})
    {
      worst_roundness = std::max(worst_roundness, ring_roundness(X, r));
      worst_radius_change = std::max(worst_radius_change, std::abs(ring_radius(X, r) / r0 - 1.0));
    }
    previous = X;
  }, [&](std::size_t done, std::size_t total) { progress_calls.emplace_back(done, total); }, 4);
  // Batches of 4 frames: progress after frames 4, 8, 12, 16, 20 of 20.
  CHECK(progress_calls == std::vector<std::pair<std::size_t, std::size_t>>{{4, 20}, {8, 20}, {12, 20}, {16, 20}, {20, 20}});
  INFO("worst roundness " << worst_roundness << ", worst radius change " << worst_radius_change);
  CHECK(flips == 0);
  CHECK(flips_between_frames == 0);
  CHECK(worst_roundness < 0.01);
  CHECK(worst_radius_change < 0.02);
  // Linear blending of the same pair collapses the mid sections (chords of a 135-degree turn).
  const PME::Point_matrix lin = PME::linear_interpolation(psi.key_shapes()[0], psi.key_shapes()[1], 0.5);
  CHECK(ring_radius(lin, 3 * kAlong / 4) < 0.6 * r0);
}

TEMPLATE_TEST_CASE("interpolation: A to B at t matches B to A at 1 - t", "[interpolation]", pme_test::Surface_mesh,
                   pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(straight_tube());
  const TestType b = make_mesh<TestType>(PME::bent_copy(straight_tube(), 0.5 * M_PI, kLength));
  const PME::Poisson_shape_interpolator<TestType> ab(a, b), ba(b, a);
  const double diag = PME::bounding_box_diagonal(ab.key_shapes()[0]);
  double worst = 0.0;
  for(double t : {0.25, 0.5, 0.75})
    worst = std::max(worst, PME::max_vertex_distance(ab.compute(t), ba.compute(1.0 - t)) / diag);
  INFO("asymmetry " << worst << " of the diagonal");
  // Measured 1.7e-6 of the diagonal for this 90-degree bend: the two
  // directions solve on different domains (source A or B), so they agree
  // to discretization error, not to rounding.
  CHECK(worst < 1e-5);
  CHECK(worst > 0.0);
}

TEMPLATE_TEST_CASE("interpolation: several key shapes, reducing exactly to two", "[interpolation]",
                   pme_test::Surface_mesh, pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(straight_tube());
  const TestType b = make_mesh<TestType>(PME::bent_copy(straight_tube(), 0.6 * M_PI, kLength));
  const TestType c = make_mesh<TestType>(PME::twisted_copy(straight_tube(), 0.8 * M_PI, kLength));
  const PME::Poisson_shape_interpolator<TestType> two(a, b);
  using Keys = std::vector<std::reference_wrapper<const TestType>>;
  const PME::Poisson_shape_interpolator<TestType> two_as_list(Keys{std::cref(a), std::cref(b)});
  for(double t : {0.0, 0.3, 0.7, 1.0})
  {
    CHECK(two.compute_weights({1.0 - t, t}) == two.compute(t));
    CHECK(two_as_list.compute_weights({1.0 - t, t}) == two.compute(t));
  }
  const PME::Poisson_shape_interpolator<TestType> three(Keys{std::cref(a), std::cref(b), std::cref(c)});
  const double diag = PME::bounding_box_diagonal(three.key_shapes()[0]);
  for(std::size_t k = 0; k < 3; ++k)
  {
    std::vector<double> w(3, 0.0);
    w[k] = 1.0;
    CHECK(PME::max_vertex_distance(three.compute_weights(w), three.key_shapes()[k]) < 1e-8 * diag);
  }
  // A blend of all three keeps the tube's volume.
  const double v0 = PME::enclosed_volume(three.key_shapes()[0], three.triangles());
  CHECK(PME::enclosed_volume(three.compute_weights({0.2, 0.4, 0.4}), three.triangles()) == Approx(v0).epsilon(0.02));
  CHECK_THROWS_AS(three.compute_weights({0.5, 0.5}), PME::Invalid_input);
  CHECK_THROWS_AS(three.compute_weights({0.5, 0.6, -0.1}), PME::Invalid_input);
  CHECK_THROWS_WITH(three.compute_weights({0.5, 0.6, 0.1}), Contains("sum"));
  CHECK_THROWS_AS(three.compute(0.5), PME::Invalid_input);
}

TEMPLATE_TEST_CASE("interpolation: local morphing through the transition function, and the anchor",
                   "[interpolation]", pme_test::Surface_mesh, pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(straight_tube());
  const TestType b = make_mesh<TestType>(PME::bent_copy(straight_tube(), M_PI, kLength));
  using vd = typename boost::graph_traits<TestType>::vertex_descriptor;
  const vd bottom_vertex = *vertices(a).begin(); // vertex 0, on the bottom ring
  PME::Poisson_shape_interpolator<TestType> psi(a, b, PME::parameters::anchor_vertex(bottom_vertex));
  const PME::Point_matrix& A = psi.key_shapes()[0];
  const PME::Point_matrix& B = psi.key_shapes()[1];
  const double diag = PME::bounding_box_diagonal(A);
  // The anchor moves linearly.
  for(double t : {0.0, 0.4, 1.0})
    CHECK((psi.compute(t).row(0) - ((1 - t) * A.row(0) + t * B.row(0))).norm() < 1e-12 * diag);
  // Local: only the upper half morphs. Height is read from the source.
  std::map<vd, double> height;
  for(vd v : vertices(a)) height[v] = get(CGAL::vertex_point, a, v).z();
  psi.set_transition_function([&](vd v, double t) { return height[v] > 0.5 * kLength ? t : 0.0; });
  const PME::Point_matrix X = psi.compute(1.0);
  double lower_motion = 0.0, upper_motion = 0.0;
  for(Eigen::Index i = 0; i < A.rows(); ++i)
  {
    const double d = (X.row(i) - A.row(i)).norm();
    if(A(i, 2) < 0.25 * kLength) lower_motion = std::max(lower_motion, d);
    if(A(i, 2) > 0.9 * kLength) upper_motion = std::max(upper_motion, d);
  }
  INFO("lower quarter moved " << lower_motion / diag << ", top moved " << upper_motion / diag << " of the diagonal");
  CHECK(lower_motion < 1e-3 * diag);
  CHECK(upper_motion > 0.1 * diag);
  CHECK(psi.count_flipped_faces(X, 1.0) == 0);
  CHECK_THROWS_WITH(psi.set_transition_function([](vd, double t) { return 0.5 + 0.5 * t; }), Contains("must be 0"));
  psi.set_transition_function([](vd, double t) { return 2.0 * t; });
  CHECK_THROWS_WITH(psi.compute(0.75), Contains("not in [0, 1]"));
}

TEMPLATE_TEST_CASE("interpolation: region_transition morphs a vertex region with a smooth ramp", "[interpolation]",
                   pme_test::Surface_mesh, pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(straight_tube());
  const TestType b = make_mesh<TestType>(PME::bent_copy(straight_tube(), M_PI, kLength));
  using vd = typename boost::graph_traits<TestType>::vertex_descriptor;
  std::vector<vd> top;
  std::map<vd, double> height;
  for(vd v : vertices(a))
  {
    height[v] = get(CGAL::vertex_point, a, v).z();
    if(height[v] > 0.75 * kLength) top.push_back(v);
  }
  const auto h = PME::region_transition(a, top, 0.5);
  for(vd v : vertices(a))
  {
    const double d = 0.75 * kLength - height[v];  // at least the distance to the region along the tube
    if(height[v] > 0.75 * kLength) CHECK(h(v, 0.6) == Approx(0.6));
    else if(d > 0.5 + 1e-9) CHECK(h(v, 1.0) == 0.0);
    CHECK(h(v, 0.0) == 0.0);
    CHECK(h(v, 1.0) >= 0.0);
    CHECK(h(v, 1.0) <= 1.0);
  }
  PME::Poisson_shape_interpolator<TestType> psi(a, b, PME::parameters::anchor_vertex(*vertices(a).begin()));
  psi.set_transition_function(h);
  const PME::Point_matrix X = psi.compute(1.0);
  const PME::Point_matrix& A = psi.key_shapes()[0];
  const double diag = PME::bounding_box_diagonal(A);
  // The half away from the region stays within 1% of the diagonal (the
  // solve spreads the ramp's residual); the region turns over.
  double lower_motion = 0.0, top_motion = 0.0;
  for(Eigen::Index i = 0; i < A.rows(); ++i)
  {
    const double d = (X.row(i) - A.row(i)).norm();
    if(A(i, 2) < 0.5 * kLength) lower_motion = std::max(lower_motion, d);
    if(A(i, 2) > 0.9 * kLength) top_motion = std::max(top_motion, d);
  }
  INFO("lower half moved " << lower_motion / diag << ", top " << top_motion / diag << " of the diagonal");
  CHECK(lower_motion < 1e-2 * diag);
  CHECK(top_motion > 0.1 * diag);
  CHECK(psi.count_flipped_faces(X, 1.0) == 0);
  CHECK_THROWS_WITH(PME::region_transition(a, std::vector<vd>(), 0.5), Contains("no vertex"));
  CHECK_THROWS_WITH(PME::region_transition(a, top, 0.0), Contains("not positive"));
}

TEMPLATE_TEST_CASE("interpolation: a deformation blended into the morph", "[interpolation]", pme_test::Surface_mesh,
                   pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(straight_tube());
  const TestType b = make_mesh<TestType>(PME::bent_copy(straight_tube(), 0.5 * M_PI, kLength));
  PME::Triangle_soup fat = straight_tube();
  for(auto& p : fat.points) p = Eigen::Vector3d(1.5 * p.x(), 1.5 * p.y(), p.z()); // thicker tube
  const TestType edited = make_mesh<TestType>(fat);
  PME::Poisson_shape_interpolator<TestType> psi(a, b);
  const PME::Point_matrix plain = psi.compute(0.5);
  psi.set_deformation(edited, 1.0);
  const PME::Point_matrix X0 = psi.compute(0.0);
  // At t = 0 and full weight: the edited shape, placed at the source's barycentre.
  const PME::Point_matrix E = PME::soup_points(fat);
  const Eigen::RowVector3d shift = psi.key_shapes()[0].colwise().mean() - E.colwise().mean();
  CHECK(PME::max_vertex_distance(X0, E.rowwise() + shift) < 1e-8 * PME::bounding_box_diagonal(E));
  // Mid-morph, the sections are 1.5 times as wide as without the deformation.
  CHECK(ring_radius(psi.compute(0.5), kAlong / 2) == Approx(1.5 * ring_radius(plain, kAlong / 2)).epsilon(0.02));
  psi.clear_deformation();
  CHECK(psi.compute(0.5) == plain);
  CHECK_THROWS_AS(psi.set_deformation(edited, 1.5), PME::Invalid_input);
}

TEMPLATE_TEST_CASE("interpolation: real compatible pairs", "[interpolation][data]", pme_test::Surface_mesh,
                   pme_test::Polyhedron)
{
  const std::string dir = data_dir();
  if(dir.empty())
  {
    WARN("shared data folder not found: real pairs skipped");
    return;
  }
  const std::vector<std::pair<std::string, std::string>> pairs{
    {"/compatible/sumner_cat/cat-reference.obj", "/compatible/sumner_cat/cat-02.obj"},
    {"/compatible/sumner_horse/horse_ref.obj", "/compatible/sumner_horse/horse-03.obj"},
    {"/compatible/tosca_wolf/wolf0.off", "/compatible/tosca_wolf/wolf2.off"},
    {"/compatible/smpl_body/human_man.obj", "/compatible/smpl_body/human_woman.obj"}};
  for(const auto& p : pairs)
  {
    INFO(p.first << " -> " << p.second);
    TestType a, b;
    REQUIRE(read_mesh(dir + p.first, a));
    REQUIRE(read_mesh(dir + p.second, b));
    const PME::Poisson_shape_interpolator<TestType> psi(a, b);
    check_end_points(psi);
    const PME::Point_matrix& A = psi.key_shapes()[0];
    const PME::Point_matrix& B = psi.key_shapes()[1];
    const double v0 = std::abs(PME::enclosed_volume(A, psi.triangles()));
    const double v1 = std::abs(PME::enclosed_volume(B, psi.triangles()));
    std::size_t flips = 0, linear_flips = 0;
    double vmin = 1e300, vmax = 0.0;
    psi.compute_sequence({0.25, 0.5, 0.75}, [&](std::size_t i, const PME::Point_matrix& X) {
      const double t = 0.25 * double(i + 1);
      const double v = std::abs(PME::enclosed_volume(X, psi.triangles()));
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
      flips += psi.count_flipped_faces(X, t);
      linear_flips += psi.count_flipped_faces(PME::linear_interpolation(A, B, t), t);
    });
    INFO("volumes: ends " << v0 << " " << v1 << ", in-betweens in [" << vmin << ", " << vmax << "]; flipped faces "
                          << flips << " (linear " << linear_flips << ") over 3 frames");
    CHECK(vmin > 0.95 * std::min(v0, v1));
    CHECK(vmax < 1.05 * std::max(v0, v1));
    // Measured: cat 2 faces of 14410 (in thin features whose rotation
    // differs from their neighbours' by close to a half turn), horse, wolf
    // and SMPL bodies 0. A flip counts a face more than 90 degrees from the
    // normal its guidance asked for.
    CHECK(flips <= psi.triangles().size() / 2000);
    CHECK(flips <= linear_flips);
  }
}

TEMPLATE_TEST_CASE("interpolation: bad input is rejected and nothing is written", "[interpolation][errors]",
                   pme_test::Surface_mesh, pme_test::Polyhedron)
{
  const TestType a = make_mesh<TestType>(straight_tube());
  const TestType fewer = make_mesh<TestType>(PME::make_capped_tube(kAround, kAlong - 1, kRadius, kLength));
  CHECK_THROWS_WITH((PME::Poisson_shape_interpolator<TestType>(a, fewer)), Contains("not compatible"));
  TestType diag_flipped;
  {
    PME::Triangle_soup q = straight_tube();
    // Square (ring 0, k = 5) with its other diagonal.
    const int a0 = 5, a1 = 6, b0 = kAround + 5, b1 = kAround + 6;
    q.triangles[10] = {{a0, a1, b0}};
    q.triangles[11] = {{a1, b1, b0}};
    diag_flipped = make_mesh<TestType>(q);
  }
  CHECK_THROWS_WITH((PME::Poisson_shape_interpolator<TestType>(a, diag_flipped)), Contains("face 10"));

  {
    // A quad: the mesh is not a triangle mesh.
    std::vector<Point> pts{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<std::vector<std::size_t>> polys{{0, 1, 2, 3}};
    TestType q1, q2;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, q1);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, q2);
    CHECK_THROWS_WITH((PME::Poisson_shape_interpolator<TestType>(q1, q2)), Contains("face 0 has 4 vertices"));
  }

  PME::Triangle_soup nan_soup = straight_tube();
  nan_soup.points[17].y() = std::numeric_limits<double>::quiet_NaN();
  const TestType nan_mesh = make_mesh<TestType>(nan_soup);
  CHECK_THROWS_WITH((PME::Poisson_shape_interpolator<TestType>(a, nan_mesh)), Contains("vertex 17"));

  const TestType b = make_mesh<TestType>(PME::bent_copy(straight_tube(), 1.0, kLength));
  const PME::Poisson_shape_interpolator<TestType> psi(a, b);
  CHECK_THROWS_AS(psi.compute(1.5), PME::Invalid_input);
  CHECK_THROWS_AS(psi.compute(std::numeric_limits<double>::quiet_NaN()), PME::Invalid_input);
  int frames = 0;
  CHECK_THROWS_AS(psi.compute_sequence({0.0, 0.5, -0.1}, [&](std::size_t, const PME::Point_matrix&) { ++frames; }),
                  PME::Invalid_input);
  CHECK(frames == 0);
  // An incompatible output is left as it was.
  TestType out = fewer;
  const PME::Point_matrix before = PME::read_indexed_mesh(out).points;
  CHECK_THROWS_AS(psi.write(0.5, out), PME::Invalid_input);
  CHECK(PME::read_indexed_mesh(out).points == before);
  CHECK_THROWS_AS(PME::interpolate_shapes(a, fewer, 0.5, out), PME::Invalid_input);
  CHECK(PME::read_indexed_mesh(out).points == before);
}

TEST_CASE("named parameters of our own chain with CGAL's")
{
  const Surface_mesh a = make_mesh<Surface_mesh>(straight_tube());
  const Surface_mesh b = make_mesh<Surface_mesh>(PME::bent_copy(straight_tube(), 1.0, kLength));
  const Surface_mesh::Vertex_index v(kAround * 3);
  const auto np = PME::parameters::anchor_vertex(v, CGAL::parameters::vertex_point_map(a.points()));
  const PME::Poisson_shape_interpolator<Surface_mesh> psi(a, b, np);
  const PME::Point_matrix X = psi.compute(0.5);
  const Eigen::RowVector3d expect = 0.5 * (psi.key_shapes()[0].row(3 * kAround) + psi.key_shapes()[1].row(3 * kAround));
  CHECK((X.row(3 * kAround) - expect).norm() < 1e-12);
  // A CGAL tag after ours, with a dot: both read.
  const auto dotted = PME::parameters::anchor_vertex(v).vertex_point_map(a.points());
  const PME::Poisson_shape_interpolator<Surface_mesh> psi_dotted(a, b, dotted);
  CHECK((psi_dotted.compute(0.5).row(3 * kAround) - expect).norm() < 1e-12);
  // Without the anchor, the vertex is elsewhere: the parameter was read.
  const PME::Poisson_shape_interpolator<Surface_mesh> free_psi(a, b);
  CHECK((free_psi.compute(0.5).row(3 * kAround) - expect).norm() > 1e-4);
  // A vertex that is not the source's.
  CHECK_THROWS_WITH((PME::Poisson_shape_interpolator<Surface_mesh>(a, b, PME::parameters::anchor_vertex(
                       Surface_mesh::Vertex_index(1000000)))),
                    Contains("anchor_vertex"));
}

} // namespace pme_test_interpolation
