// Normal-driven denoising and smoothing: fixed points, the noisy plane and
// cube, constraints, local regions, anchoring, the factorization reused,
// the real noisy / clean pairs, the comparison measures, and bad input.
#include "test_support.h"

#include <Poisson_mesh_editing/compare_meshes.h>
#include <Poisson_mesh_editing/Iterative_solver_traits.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/normal_filters.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <catch2/catch.hpp>

#include <CGAL/Eigen_solver_traits.h>

#include <filesystem>
#include <map>
#include <random>

// In its own namespace: the tests are compiled as unity batches (test/CMakeLists.txt).
namespace pme_test_denoising {

namespace PME = Poisson_mesh_editing;
using namespace pme_test;

namespace {

constexpr double pi = 3.14159265358979323846;

// Dihedral angles (degrees, 180 = flat) of X across the edges where the
// reference shape R has a crease sharper than 45 degrees.
std::vector<double> crease_angles(const PME::Point_matrix& X, const PME::Point_matrix& R,
                                  const std::vector<PME::Triangle>& F)
{
  const auto nx = PME::face_normals(X, F), nr = PME::face_normals(R, F);
  const auto adj = PME::face_adjacency(F);
  std::vector<double> out;
  for(std::size_t f = 0; f < F.size(); ++f)
    for(int g : adj[f])
      if(std::size_t(g) > f && nr[f].dot(nr[std::size_t(g)]) < std::cos(pi / 4))
        out.push_back(180.0 - std::acos(std::max(-1.0, std::min(1.0, nx[f].dot(nx[std::size_t(g)])))) * 180.0 / pi);
  return out;
}

} // namespace

TEST_CASE("denoising and smoothing at scales 1e-6 and 1e6 and an offset of 1e8 are the scale-1 results placed alike",
          "[denoising][scale]")
{
  using Mesh = pme_test::Surface_mesh;
  const PME::Triangle_soup noisy = PME::with_normal_noise(PME::make_cube(10), 0.2 * 0.1, 3);
  for(int smooth = 0; smooth < 2; ++smooth)
  {
    auto run = [&](const pme_test::Placement& p) {
      Mesh m = make_mesh<Mesh>(pme_test::transformed(noisy, p.scale, p.offset));
      PME::Normal_filter_settings s;
      if(smooth) s.filter = std::make_shared<PME::Gaussian_normal_filter>();
      const PME::Filter_report r = PME::denoise_by_normals(m, PME::parameters::filter_settings(s));
      return std::make_pair(points_of(m), r);
    };
    const auto one = run({1.0, Eigen::Vector3d::Zero()});
    CHECK(!one.second.clean_input);
    for(const pme_test::Placement& p : pme_test::placements())
    {
      INFO((smooth ? "smoothing" : "denoising") << ", scale " << p.scale << ", offset " << p.offset.transpose());
      const auto placed = run(p);
      CHECK(placed.second.iterations == one.second.iterations);
      CHECK(placed.second.clean_input == one.second.clean_input);
      CHECK(pme_test::placed_distance(one.first, placed.first, p) < 1e-6);
    }
  }
}

TEMPLATE_TEST_CASE("a clean plane and a clean cube are fixed points of denoising", "[denoising]", PME_TEST_MESH_TYPES)
{
  for(const PME::Triangle_soup& s : {PME::make_grid(12, 9, 1.2, 0.9), PME::make_cube(8)})
  {
    TestType m = make_mesh<TestType>(s);
    const PME::Point_matrix X0 = points_of(m);
    const PME::Filter_report r = PME::denoise_by_normals(m);
    CHECK(r.clean_input);
    CHECK(r.iterations == 0);
    CHECK(max_row_distance(points_of(m), X0) <= exact_tolerance<TestType>() * bbox_diagonal(X0));
    // With the clean-input test off, the filter itself keeps them (12
    // iterations: the automatic filter takes them as piecewise flat).
    TestType m2 = make_mesh<TestType>(s);
    PME::Normal_filter_settings off;
    off.clean_feature_angle = 0.0;
    const PME::Filter_report r2 = PME::denoise_by_normals(m2, PME::parameters::filter_settings(off));
    CHECK(!r2.clean_input);
    CHECK(r2.iterations == 12);
    CHECK(max_row_distance(points_of(m2), X0) <= exact_tolerance<TestType>() * bbox_diagonal(X0));
  }
}

TEST_CASE("coarse clean solids come back unchanged; noise or smoothing are not clean", "[denoising]")
{
  using Mesh = pme_test::Surface_mesh;
  PME::Triangle_soup octahedron;
  octahedron.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  octahedron.triangles = {{{0, 2, 4}}, {{2, 1, 4}}, {{1, 3, 4}}, {{3, 0, 4}},
                          {{2, 0, 5}}, {{1, 2, 5}}, {{3, 1, 5}}, {{0, 3, 5}}};
  PME::Triangle_soup tetrahedron;
  tetrahedron.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetrahedron.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{1, 2, 3}}, {{0, 3, 2}}};
  // The 8-vertex cube shrank to 2% of its volume and the octahedron to
  // 0.06% before the clean-input test; each comes back within 1e-9 of the
  // diagonal now.
  for(const PME::Triangle_soup& s : {PME::make_cube(1), octahedron, tetrahedron})
  {
    Mesh m = make_mesh<Mesh>(s);
    const PME::Point_matrix X0 = points_of(m);
    const PME::Filter_report r = PME::denoise_by_normals(m);
    CHECK(r.clean_input);
    CHECK(r.flipped_faces == 0);
    CHECK(max_row_distance(points_of(m), X0) <= 1e-9 * bbox_diagonal(X0));
  }
  // Noise far below the mesh size still leaves edges between flat and sharp.
  {
    Mesh m = make_mesh<Mesh>(PME::with_gaussian_noise(PME::make_cube(4), 1e-6, 3));
    CHECK(!PME::denoise_by_normals(m).clean_input);
  }
  // Smoothing is meant to round features: the test does not apply to it.
  {
    Mesh m = make_mesh<Mesh>(PME::make_cube(1));
    const PME::Point_matrix X0 = points_of(m);
    const PME::Filter_report r = PME::smooth_by_normals(m);
    CHECK(!r.clean_input);
    CHECK(max_row_distance(points_of(m), X0) > 1e-3 * bbox_diagonal(X0));
  }
  // A setting out of range is refused.
  PME::Normal_filter_settings bad;
  bad.clean_feature_angle = 4.0;
  Mesh m = make_mesh<Mesh>(PME::make_cube(1));
  CHECK_THROWS_WITH(PME::denoise_by_normals(m, PME::parameters::filter_settings(bad)),
                    Catch::Contains("clean_feature_angle must be in [0, pi], got 4"));
}

TEST_CASE("the report counts the folds a run makes, not the faces it turns back", "[denoising]")
{
  using Mesh = pme_test::Surface_mesh;
  auto facing_down = [](const PME::Point_matrix& X, const std::vector<PME::Triangle>& F) {
    std::size_t n = 0;
    for(const Eigen::Vector3d& v : PME::face_normals(X, F)) n += v.z() < 0.0 ? 1 : 0;
    return n;
  };
  // A plane with one inner vertex pushed sideways past its neighbour: the
  // faces it turns over face down, and they are exactly the faces that
  // disagree with their filtered normals. They are the noise's folds, not
  // the run's: the report counts none of them, whether the run turned
  // them back or not.
  PME::Triangle_soup plane = PME::make_grid(8, 8, 1.0, 1.0);
  plane.points[std::size_t(4 * 9 + 4)].x() += 0.2; // spacing 0.125
  Mesh p = make_mesh<Mesh>(plane);
  const PME::Point_matrix P0 = points_of(p);
  const std::size_t down_before = facing_down(P0, plane.triangles);
  REQUIRE(down_before > 0);
  const PME::Normal_driven_filter<Mesh> filter(p);
  {
    const std::vector<char> d = filter.disagreeing_faces(P0);
    const auto n = PME::face_normals(P0, plane.triangles);
    for(std::size_t f = 0; f < n.size(); ++f) CHECK(bool(d[f]) == (n[f].z() < 0.0));
  }
  CHECK(filter.flipped_faces(P0) == 0);
  const PME::Filter_report rp = filter.write(p);
  INFO("faces facing down: " << down_before << " before, " << facing_down(points_of(p), plane.triangles) << " after");
  CHECK(rp.flipped_faces == 0);
  // A fold the report must see: a shape with faces turned over elsewhere.
  PME::Point_matrix folded = P0;
  folded(4 * 9 + 4, 0) -= 0.2; // the pushed vertex back in place
  folded(2 * 9 + 2, 1) += 0.2; // another one pushed past its neighbour
  CHECK(facing_down(folded, plane.triangles) > 0);
  CHECK(filter.flipped_faces(folded) == facing_down(folded, plane.triangles));
  // A flat plane has none.
  CHECK(filter.flipped_faces(points_of(make_mesh<Mesh>(PME::make_grid(8, 8, 1.0, 1.0)))) == 0);
  // The shared data's noisy block: the noise turns faces over, a run of
  // the guided filter at 0.2 pi with rotations makes no fold of its own,
  // and the sharp right-angled edges are none (576 faces there under a
  // rule comparing neighbour angles before and after the run). (The
  // defaults make one fold there, a face at a corner 131 degrees from the
  // clean mesh's: doc/denoising.md.)
  const std::string dir = data_dir();
  if(dir.empty()) return;
  Mesh block;
  if(!read_mesh(dir + "/denoise/block/noisy_0.4.obj", block)) return;
  PME::Normal_filter_settings st;
  PME::Guided_normal_filter::Parameters gp;
  gp.sigma_r = 0.2 * M_PI;
  st.filter = std::make_shared<PME::Guided_normal_filter>(gp);
  st.face_map = PME::Face_map::Rotation;
  const PME::Normal_driven_filter<Mesh> fb(block, PME::parameters::filter_settings(st));
  const std::vector<char> turned = fb.disagreeing_faces(points_of(block));
  const PME::Filter_report rb = fb.write(block);
  INFO("faces the noise turned " << std::count(turned.begin(), turned.end(), char(1)) << ", folds of the run "
                                 << rb.flipped_faces);
  CHECK(std::count(turned.begin(), turned.end(), char(1)) > 0);
  CHECK(rb.flipped_faces == 0);
}

TEMPLATE_TEST_CASE("a noisy plane becomes flat", "[denoising]", PME_TEST_MESH_TYPES)
{
  const PME::Triangle_soup clean = PME::make_grid(24, 24, 1.0, 1.0);
  PME::Triangle_soup noisy = clean;
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 0.3 / 24.0);
  for(Eigen::Vector3d& p : noisy.points) p.z() += g(rng);
  const double noisy_error = PME::compare_shapes(PME::soup_points(noisy), PME::soup_points(clean), clean.triangles).mean_normal_angle;

  for(bool bilateral : {true, false})
  {
    TestType m = make_mesh<TestType>(noisy);
    if(bilateral) PME::denoise_by_normals(m, CGAL::parameters::number_of_iterations(10));
    else PME::smooth_by_normals(m, CGAL::parameters::number_of_iterations(10));
    // Flat: every face normal near +z.
    const auto n = PME::face_normals(points_of(m), clean.triangles);
    double worst = 0.0, mean = 0.0;
    for(const auto& v : n)
    {
      const double a = std::acos(std::min(1.0, v.z())) * 180.0 / pi;
      worst = std::max(worst, a);
      mean += a / double(n.size());
    }
    INFO("bilateral " << bilateral << ": noisy " << noisy_error << " deg, mean " << mean << ", worst " << worst);
    CHECK(noisy_error > 20.0);
    CHECK(mean < 1.0);
    CHECK(worst < 5.0);
  }
}

TEMPLATE_TEST_CASE("a noisy cube: normal error below 3 degrees, edges stay sharp", "[denoising]", PME_TEST_MESH_TYPES)
{
  const PME::Triangle_soup clean = PME::make_cube(20);
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(clean, 0.3 / 20.0, 42); // sigma 0.3 edge lengths
  const PME::Point_matrix C = PME::soup_points(clean);
  TestType m = make_mesh<TestType>(noisy);
  // The defaults with 10 iterations (5 leave 2.5 degrees here).
  const PME::Filter_report r = PME::denoise_by_normals(m, CGAL::parameters::number_of_iterations(10));
  CHECK(r.iterations == 10);
  const PME::Point_matrix X = points_of(m);
  const PME::Mesh_comparison before = PME::compare_shapes(PME::soup_points(noisy), C, clean.triangles);
  const PME::Mesh_comparison after = PME::compare_shapes(X, C, clean.triangles);
  INFO("normal error " << before.mean_normal_angle << " -> " << after.mean_normal_angle << " degrees");
  CHECK(before.mean_normal_angle > 30.0);
  CHECK(after.mean_normal_angle < 3.0);

  const std::vector<double> noisy_creases = crease_angles(PME::soup_points(noisy), C, clean.triangles);
  const std::vector<double> creases = crease_angles(X, C, clean.triangles);
  REQUIRE(creases.size() == 12 * 20); // two faces meet across each of the 12 x 20 edge segments
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::size_t near = 0;
  for(double a : creases)
    if(std::abs(a - 90.0) < 10.0) ++near;
  INFO("crease angles: median " << median(creases) << " (noisy " << median(noisy_creases) << "), within 10 degrees of 90: "
                                << near << " of " << creases.size());
  CHECK(std::abs(median(creases) - 90.0) < 2.0);
  CHECK(double(near) > 0.85 * double(creases.size()));
  // Smoothing rounds the same edges off.
  TestType s = make_mesh<TestType>(noisy);
  PME::smooth_by_normals(s, CGAL::parameters::number_of_iterations(10));
  const double smoothed = median(crease_angles(points_of(s), C, clean.triangles));
  INFO("smoothed: median crease angle " << smoothed);
  CHECK(smoothed > 110.0);
}

TEMPLATE_TEST_CASE("constrained vertices do not move; face normals are written", "[denoising]", PME_TEST_MESH_TYPES)
{
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(PME::make_uv_sphere(16, 24), 0.01, 3);
  TestType m = make_mesh<TestType>(noisy);
  const PME::Point_matrix X0 = points_of(m);
  using vd = typename boost::graph_traits<TestType>::vertex_descriptor;
  using fd = typename boost::graph_traits<TestType>::face_descriptor;
  std::map<vd, bool> fixed;
  std::size_t k = 0;
  std::vector<std::size_t> fixed_index;
  PME::Indexed_mesh<TestType> im(m);
  for(std::size_t i = 0; i < im.number_of_vertices(); ++i)
    if(i % 7 == 0)
    {
      fixed[im.vertex(i)] = true;
      fixed_index.push_back(i);
      ++k;
    }
  std::map<fd, Kernel::Vector_3> normals;
  PME::denoise_by_normals(m, CGAL::parameters::vertex_is_constrained_map(boost::make_assoc_property_map(fixed))
                               .face_normal_map(boost::make_assoc_property_map(normals)));
  const PME::Point_matrix X = points_of(m);
  for(std::size_t i : fixed_index) CHECK(X.row(Eigen::Index(i)) == X0.row(Eigen::Index(i)));
  CHECK(max_row_distance(X, X0) > 1e-3); // the others did move
  // The written normals are the unit normals of the result.
  const auto n = PME::face_normals(X, im.triangles());
  REQUIRE(normals.size() == n.size());
  for(std::size_t f = 0; f < n.size(); ++f)
  {
    const Kernel::Vector_3& w = normals.at(im.face(f));
    CHECK((Eigen::Vector3d(w.x(), w.y(), w.z()) - n[f]).norm() < 10.0 * exact_tolerance<TestType>());
  }
  CHECK(k > 10);
}

TEMPLATE_TEST_CASE("local smoothing leaves the outside untouched and the seam continuous", "[denoising]",
                   PME_TEST_MESH_TYPES)
{
  const PME::Triangle_soup clean = PME::make_grid(30, 20, 1.5, 1.0);
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(clean, 0.3 / 20.0, 11);
  TestType m = make_mesh<TestType>(noisy);
  const PME::Point_matrix X0 = points_of(m);
  PME::Indexed_mesh<TestType> im(m);
  using fd = typename boost::graph_traits<TestType>::face_descriptor;
  std::vector<fd> region;
  std::vector<char> on_region(im.number_of_vertices(), 0);
  for(std::size_t f = 0; f < im.number_of_faces(); ++f)
  {
    const PME::Triangle& t = im.triangles()[f];
    const double cx = (X0(t[0], 0) + X0(t[1], 0) + X0(t[2], 0)) / 3.0;
    if(cx < 0.75) // the left half
    {
      region.push_back(im.face(f));
      for(int c = 0; c < 3; ++c) on_region[std::size_t(t[c])] = 1;
    }
  }
  PME::smooth_by_normals(region, m, CGAL::parameters::number_of_iterations(8));
  const PME::Point_matrix X = points_of(m);
  std::size_t outside = 0;
  for(std::size_t i = 0; i < on_region.size(); ++i)
    if(!on_region[i])
    {
      ++outside;
      CHECK(X.row(Eigen::Index(i)) == X0.row(Eigen::Index(i)));
    }
  CHECK(outside > 200);
  // Inside: flatter than before, and no face flipped. On the seam (faces
  // with corners on both sides): no more flipped faces than the noise made.
  const auto n0 = PME::face_normals(X0, im.triangles()), n = PME::face_normals(X, im.triangles());
  double before = 0.0, after = 0.0;
  std::size_t inside_flipped = 0, seam_flipped_before = 0, seam_flipped_after = 0, seam = 0;
  for(std::size_t f = 0; f < n.size(); ++f)
  {
    const PME::Triangle& t = im.triangles()[f];
    const int corners_on = on_region[std::size_t(t[0])] + on_region[std::size_t(t[1])] + on_region[std::size_t(t[2])];
    if(corners_on == 3)
    {
      before += std::acos(std::min(1.0, n0[f].z()));
      after += std::acos(std::min(1.0, n[f].z()));
      if(n[f].z() <= 0.0) ++inside_flipped;
    }
    else if(corners_on > 0)
    {
      ++seam;
      if(n0[f].z() <= 0.0) ++seam_flipped_before;
      if(n[f].z() <= 0.0) ++seam_flipped_after;
    }
  }
  CHECK(after < 0.3 * before);
  CHECK(inside_flipped == 0);
  CHECK(seam > 20);
  CHECK(seam_flipped_after <= seam_flipped_before);
}

TEMPLATE_TEST_CASE("constrained anchoring keeps each component's barycentre; several components",
                   "[denoising]", PME_TEST_MESH_TYPES)
{
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(two_component_soup(), 0.02, 5);
  TestType m = make_mesh<TestType>(noisy);
  const PME::Point_matrix X0 = points_of(m);
  PME::Normal_filter_settings st;
  st.anchoring = PME::Anchoring::Constrained;
  const PME::Normal_driven_filter<TestType> filter(m, PME::parameters::filter_settings(st));
  CHECK(filter.report().components == 2);
  const PME::Point_matrix X = filter.compute();
  const std::vector<int> comp = PME::vertex_components(m);
  for(int c = 0; c < 2; ++c)
  {
    Eigen::RowVector3d b0 = Eigen::RowVector3d::Zero(), b = Eigen::RowVector3d::Zero();
    double count = 0;
    for(Eigen::Index i = 0; i < X0.rows(); ++i)
      if(comp[std::size_t(i)] == c)
      {
        b0 += X0.row(i);
        b += X.row(i);
        ++count;
      }
    CHECK((b - b0).norm() / count < 1e-9);
  }
  CHECK(max_row_distance(X, X0) > 1e-3);
}

TEMPLATE_TEST_CASE("the filter object reuses its factorization and leaves its input alone", "[denoising]",
                   PME_TEST_MESH_TYPES)
{
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(PME::make_cube(10), 0.3 / 10.0, 9);
  TestType m = make_mesh<TestType>(noisy);
  const PME::Point_matrix X0 = points_of(m);
  PME::Normal_driven_filter<TestType> filter(m);
  const PME::Point_matrix A = filter.compute();
  const PME::Point_matrix B = filter.compute();
  CHECK(A == B);
  CHECK(points_of(m) == X0);
  // More iterations: the first five are the same as before.
  std::vector<std::size_t> seen;
  PME::Normal_filter_settings st = filter.settings();
  st.iterations = 8;
  filter.set_settings(st);
  const PME::Point_matrix C = filter.compute([&](std::size_t done, std::size_t total) {
    seen.push_back(done);
    CHECK(total == 8);
  });
  CHECK(seen == std::vector<std::size_t>{1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(max_row_distance(C, A) > 0.0);
  // write() writes what compute() returns.
  filter.write(m);
  CHECK(max_row_distance(points_of(m), C) <= exact_tolerance<TestType>() * bbox_diagonal(C));
  // What is factored cannot change without a new object.
  st.screening_weight = 0.5;
  CHECK_THROWS_AS(filter.set_settings(st), PME::Invalid_input);
}

TEST_CASE("a large filter prepares its first iteration while it factors: the same result as compute() alone",
          "[denoising]")
{
  // Above the size (65,536 faces) from which the constructor computes the
  // first iteration's right-hand side on another thread beside the
  // factorization, for the first compute() to take.
  const PME::Triangle_soup clean = PME::make_cube_sphere(75);
  REQUIRE(clean.triangles.size() >= 65536);
  const double edge = PME::mean_edge_length(PME::soup_points(clean), clean.triangles);
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(clean, 0.3 * edge, 5);
  const Surface_mesh m = make_mesh<Surface_mesh>(noisy);
  PME::Normal_filter_settings st;
  st.iterations = 2;
  PME::Normal_driven_filter<Surface_mesh> filter(m, PME::parameters::filter_settings(st));
  const PME::Point_matrix A = filter.compute(); // the first iteration from the constructor's right-hand side
  const PME::Point_matrix B = filter.compute(); // every iteration computed by compute()
  CHECK(A == B);
  CHECK(max_row_distance(A, PME::soup_points(noisy)) > 0.1 * edge);
  // Settings changed between the constructor and the first run: the
  // constructor's right-hand side is not used.
  PME::Normal_driven_filter<Surface_mesh> changed(m, PME::parameters::filter_settings(st));
  st.filter = std::make_shared<PME::Gaussian_normal_filter>();
  changed.set_settings(st);
  const PME::Point_matrix C = changed.compute();
  const PME::Normal_driven_filter<Surface_mesh> fresh(m, PME::parameters::filter_settings(st));
  CHECK(C == fresh.compute());
  CHECK(max_row_distance(C, A) > 1e-3 * edge);
}

TEST_CASE("the neighbourhood: k edge-rings, or within 2 sigma_f along the surface", "[denoising]")
{
  // A flat grid with one face tilted (its vertex 5 lifted): which filtered
  // normals does the tilted face reach?
  PME::Triangle_soup g = PME::make_grid(20, 20, 1.0, 1.0);
  const PME::Triangle_soup flat = g;
  const int lifted = 10 * 21 + 10; // the centre vertex
  g.points[std::size_t(lifted)].z() += 0.02;
  const Surface_mesh m = make_mesh<Surface_mesh>(g);
  const auto adj = PME::face_adjacency(g.triangles);
  // Edge-ring distance of every face from the faces around the lifted vertex.
  std::vector<int> ring(g.triangles.size(), -1);
  std::vector<std::size_t> frontier;
  for(std::size_t f = 0; f < g.triangles.size(); ++f)
    for(int c = 0; c < 3; ++c)
      if(g.triangles[f][c] == lifted) { ring[f] = 0; frontier.push_back(f); }
  for(int r = 1; !frontier.empty(); ++r)
  {
    std::vector<std::size_t> next;
    for(std::size_t f : frontier)
      for(int h : adj[f])
        if(ring[std::size_t(h)] < 0) { ring[std::size_t(h)] = r; next.push_back(std::size_t(h)); }
    frontier.swap(next);
  }
  const auto n0 = PME::face_normals(PME::soup_points(g), g.triangles);
  auto changed = [&](const PME::Normal_filter_settings& st) {
    const PME::Normal_driven_filter<Surface_mesh> filter(m, PME::parameters::filter_settings(st));
    const auto n = filter.filter_normals(PME::soup_points(g));
    std::vector<int> out;
    for(std::size_t f = 0; f < n.size(); ++f)
      if((n[f] - n0[f]).norm() > 1e-12) out.push_back(ring[f]);
    return out;
  };
  PME::Normal_filter_settings st;
  PME::Gaussian_normal_filter::Parameters gp; // no range weight: the reach is the neighbourhood alone
  for(int k : {1, 2})
  {
    gp.rings = k;
    st.filter = std::make_shared<PME::Gaussian_normal_filter>(gp);
    const std::vector<int> reached = changed(st);
    INFO(k << " rings");
    REQUIRE(!reached.empty());
    CHECK(*std::max_element(reached.begin(), reached.end()) == k); // the tilted faces are ring 0
  }
  // By distance: faces whose centroid is beyond 2 sigma_f of every tilted
  // face's centroid keep their normal; nearer ones change.
  gp.rings = 0;
  gp.sigma_s = 1.0;
  st.filter = std::make_shared<PME::Gaussian_normal_filter>(gp);
  const PME::Normal_driven_filter<Surface_mesh> filter(m, PME::parameters::filter_settings(st));
  const double radius = 2.0 * filter.report().mean_edge_length;
  const auto n = filter.filter_normals(PME::soup_points(g));
  std::size_t near_changed = 0, far_changed = 0;
  for(std::size_t f = 0; f < n.size(); ++f)
  {
    const PME::Triangle& t = flat.triangles[f];
    const Eigen::Vector3d c = (flat.points[t[0]] + flat.points[t[1]] + flat.points[t[2]]) / 3.0;
    double nearest = 1e9;
    for(std::size_t h = 0; h < n.size(); ++h)
      if(ring[h] == 0)
      {
        const PME::Triangle& u = flat.triangles[h];
        nearest = std::min(nearest, (c - (flat.points[u[0]] + flat.points[u[1]] + flat.points[u[2]]) / 3.0).norm());
      }
    const bool moved = (n[f] - n0[f]).norm() > 1e-12;
    if(nearest > radius * 1.01 && moved) ++far_changed;
    if(nearest < radius * 0.9 && ring[f] > 0 && moved) ++near_changed;
  }
  CHECK(far_changed == 0);
  CHECK(near_changed > 6);
}

TEST_CASE("the filtered normals are the bilateral formula's (the weight tables agree with acos and exp)", "[denoising]")
{
  // The filter takes its spatial and range weights from interpolated
  // tables; here they are computed with std::acos and std::exp, the
  // neighbourhood grown over shared edges within 2 sigma_f, for both kinds
  // of range guidance' reference normals (own normals: exactly the paper's).
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(PME::make_grid(16, 16, 1.0, 1.0), 0.02, 5);
  const Surface_mesh m = make_mesh<Surface_mesh>(noisy);
  const PME::Point_matrix X = PME::soup_points(noisy);
  const auto& F = noisy.triangles;
  const auto adj = PME::face_adjacency(F);
  const auto nrm = PME::face_normals(X, F);
  PME::Normal_filter_settings st;
  const PME::Bilateral_normal_filter::Parameters bp;
  st.filter = std::make_shared<PME::Bilateral_normal_filter>(bp);
  const PME::Normal_driven_filter<Surface_mesh> filter(m, PME::parameters::filter_settings(st));
  const double sf = bp.sigma_s * filter.report().mean_edge_length;
  std::vector<Eigen::Vector3d> c(F.size());
  std::vector<double> area(F.size());
  for(std::size_t f = 0; f < F.size(); ++f)
  {
    c[f] = (X.row(F[f][0]) + X.row(F[f][1]) + X.row(F[f][2])).transpose() / 3.0;
    area[f] = 0.5 * (X.row(F[f][1]) - X.row(F[f][0])).cross(X.row(F[f][2]) - X.row(F[f][0])).norm();
  }
  const auto got = filter.filter_normals(X);
  double worst = 0.0;
  for(std::size_t i = 0; i < F.size(); ++i)
  {
    std::vector<char> seen(F.size(), 0);
    std::vector<std::size_t> queue{i};
    seen[i] = 1;
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    for(std::size_t q = 0; q < queue.size(); ++q)
    {
      const std::size_t j = queue[q];
      const double a = std::acos(std::max(-1.0, std::min(1.0, nrm[i].dot(nrm[j]))));
      acc += area[j] *
             std::exp(-(c[i] - c[j]).squaredNorm() / (2 * sf * sf) - a * a / (2 * bp.sigma_r * bp.sigma_r)) * nrm[j];
      for(int h : adj[j])
        if(!seen[std::size_t(h)])
        {
          seen[std::size_t(h)] = 1;
          if((c[std::size_t(h)] - c[i]).norm() <= 2 * sf) queue.push_back(std::size_t(h));
        }
    }
    worst = std::max(worst, (acc.normalized() - got[i]).norm());
  }
  CHECK(worst < 1e-7);
}

TEST_CASE("denoising with the conjugate-gradient model gives the factorization's result", "[denoising][solvers]")
{
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(PME::make_cube(8), 0.3 / 8.0, 13);
  Surface_mesh a = make_mesh<Surface_mesh>(noisy), b = make_mesh<Surface_mesh>(noisy);
  PME::denoise_by_normals(a);
  PME::denoise_by_normals(b, CGAL::parameters::sparse_linear_solver(PME::Conjugate_gradient_traits(1e-12)));
  const PME::Point_matrix A = points_of(a), B = points_of(b);
  CHECK(max_row_distance(A, B) <= 1e-8 * bbox_diagonal(A));
  CHECK(max_row_distance(A, PME::soup_points(noisy)) > 1e-3);
}

TEST_CASE("a solver chosen by named parameter gives the same result", "[denoising]")
{
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(PME::make_cube(8), 0.3 / 8.0, 13);
  Surface_mesh a = make_mesh<Surface_mesh>(noisy), b = make_mesh<Surface_mesh>(noisy);
  PME::denoise_by_normals(a);
  PME::denoise_by_normals(b, CGAL::parameters::sparse_linear_solver(PME::Eigen_simplicial_ldlt_traits()));
  const PME::Point_matrix A = points_of(a), B = points_of(b);
  CHECK(max_row_distance(A, B) <= 1e-9 * bbox_diagonal(A));
  CHECK(max_row_distance(A, PME::soup_points(noisy)) > 1e-3);
  // CGAL's own solver traits, as CGAL's functions take them (adapted inside).
  Surface_mesh c = make_mesh<Surface_mesh>(noisy);
  using Cgal_ldlt = CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>;
  PME::denoise_by_normals(c, CGAL::parameters::sparse_linear_solver(Cgal_ldlt()));
  CHECK(max_row_distance(A, points_of(c)) <= 1e-9 * bbox_diagonal(A));
}

TEST_CASE("anchoring and guidance options behave as documented", "[denoising]")
{
  const PME::Triangle_soup clean = PME::make_cube(16);
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(clean, 0.3 / 16.0, 21);
  const PME::Point_matrix C = PME::soup_points(clean);
  auto error_with = [&](PME::Normal_filter_settings st) {
    Surface_mesh m = make_mesh<Surface_mesh>(noisy);
    PME::denoise_by_normals(m, PME::parameters::filter_settings(st));
    return PME::compare_shapes(points_of(m), C, clean.triangles);
  };
  PME::Normal_filter_settings st;
  const PME::Mesh_comparison screened = error_with(st);
  st.anchoring = PME::Anchoring::Constrained;
  const PME::Mesh_comparison constrained = error_with(st);
  st = PME::Normal_filter_settings();
  st.filter = std::make_shared<PME::Bilateral_normal_filter>();
  const PME::Mesh_comparison own = error_with(st);
  INFO("screened " << screened.mean_normal_angle << " deg " << screened.mean_vertex_distance << ", constrained "
                   << constrained.mean_normal_angle << " deg " << constrained.mean_vertex_distance << ", own normals "
                   << own.mean_normal_angle << " deg");
  // The defaults were chosen by these measurements (doc/denoising.md).
  CHECK(screened.mean_vertex_distance < constrained.mean_vertex_distance);
  CHECK(screened.mean_normal_angle < own.mean_normal_angle);
}

TEST_CASE("real noisy meshes, the defaults: ahead of the best peer, no drift, volume kept", "[denoising][data]")
{
  const std::string dir = data_dir();
  if(dir.empty())
  {
    WARN("no shared data folder: skipped");
    return;
  }
  // The best of bilateral normal filtering, guided normal filtering and L0
  // minimization on each pair, measured with the authors' code
  // (GuidedDenoising, its defaults; doc/denoising.md), and whether the
  // automatic filter must take it as piecewise flat.
  struct Pair
  {
    const char* group;
    const char* noisy;
    double best_peer;
    bool piecewise_flat;
  };
  const Pair pairs[] = {{"block", "noisy_0.4.obj", 4.09, true},       {"bunny", "noisy_0.2.obj", 6.64, false},
                        {"fandisk", "noisy_0.3.obj", 2.20, true},     {"fandisk", "noisy_0.7.obj", 8.41, true},
                        {"sharpsphere", "noisy_0.3.obj", 8.17, false}, {"twelve", "noisy_0.5impulsive.obj", 3.72, true}};
  namespace fs = std::filesystem;
  for(const Pair& p : pairs)
  {
    const fs::path group = fs::path(dir) / "denoise" / p.group;
    Surface_mesh clean, noisy;
    if(!read_mesh((group / "clean.obj").string(), clean) || !read_mesh((group / p.noisy).string(), noisy))
    {
      WARN(group.string() << ": pair missing, skipped");
      continue;
    }
    const Surface_mesh input = noisy;
    const PME::Filter_report r = PME::denoise_by_normals(noisy);
    const PME::Mesh_comparison before = PME::compare_meshes(input, clean), after = PME::compare_meshes(noisy, clean);
    const PME::Point_matrix C = points_of(clean);
    const auto F = PME::read_indexed_mesh(clean).triangles;
    const double volume_change = PME::enclosed_volume(points_of(noisy), F) / PME::enclosed_volume(C, F) - 1.0;
    INFO(p.group << " " << p.noisy << ": " << before.mean_normal_angle << " -> " << after.mean_normal_angle
                 << " degrees (best peer " << p.best_peer << "), distance " << before.mean_vertex_distance << " -> "
                 << after.mean_vertex_distance << ", volume " << 100 * volume_change << "%, " << r.filter);
    CHECK(after.mean_normal_angle <= p.best_peer);
    CHECK(after.mean_vertex_distance < before.mean_vertex_distance);
    CHECK(std::abs(volume_change) < 0.01); // 0.76% at most measured (fandisk 0.7)
    CHECK((r.filter.find("piecewise flat") != std::string::npos) == p.piecewise_flat);
  }
}

TEST_CASE("the normal filter is a strategy: a user's filter, the list by name, the automatic choice", "[denoising]")
{
  // A user's filter that leaves every normal as it is: with projection face
  // maps each face's map projects it onto its own plane, so the update
  // reconstructs the input (the screened solve pulls to it as well).
  struct Identity_filter : PME::Normal_filter
  {
    std::string description() const override { return "identity"; }
    void filter(const PME::Normal_filter_domain&, const PME::Face_geometry&, std::vector<Eigen::Vector3d>&,
                PME::Normal_filter_workspace&) const override
    {}
  };
  const PME::Triangle_soup noisy = PME::with_normal_noise(PME::make_uv_sphere(24, 32), 0.01, 4);
  Surface_mesh m = make_mesh<Surface_mesh>(noisy);
  const PME::Point_matrix X0 = points_of(m);
  const PME::Filter_report r = PME::denoise_by_normals(m, PME::parameters::normal_filter(Identity_filter()));
  CHECK(r.filter == "identity");
  CHECK(r.iterations == 5); // the concept's preferred_iterations()
  CHECK(max_row_distance(points_of(m), X0) < 1e-9);

  // The class honours the one-call functions' parameters too; a fractional
  // count is refused, not truncated.
  {
    const Surface_mesh n = make_mesh<Surface_mesh>(noisy);
    const PME::Normal_driven_filter<Surface_mesh> by_np(
      n, PME::parameters::normal_filter(Identity_filter(), CGAL::parameters::number_of_iterations(3)));
    CHECK(by_np.report().iterations == 3);
    CHECK(by_np.report().filter == "identity");
    const PME::Normal_driven_filter<Surface_mesh> guided(n, PME::parameters::sigma_g(0.1));
    CHECK(guided.report().filter.find("guided (sigma_s 1, sigma_r 0.0318") == 0);
    CHECK_THROWS_WITH(PME::Normal_driven_filter<Surface_mesh>(n, CGAL::parameters::number_of_iterations(2.7)),
                      Catch::Contains("whole number"));
    Surface_mesh w = n;
    CHECK_THROWS_WITH(PME::denoise_by_normals(w, CGAL::parameters::number_of_iterations(2.7)),
                      Catch::Contains("whole number of at least 1, got 2.7"));
  }

  // The list: every name makes its filter; an unknown one is refused with the names.
  for(const PME::Normal_filter_entry& e : PME::normal_filter_list()) CHECK(PME::make_normal_filter(e.name) != nullptr);
  CHECK_THROWS_WITH(PME::make_normal_filter("l1"), Catch::Contains("auto, guided, bilateral, gaussian"));
  PME::Normal_filter_options o;
  o.sigma_r = 0.1;
  CHECK_THROWS_WITH(PME::make_normal_filter("auto", o), Catch::Contains("chooses its own parameters"));
  CHECK_THROWS_WITH(PME::make_normal_filter("gaussian", o), Catch::Contains("no range sigma"));
  o.sigma_r = -1.0;
  CHECK_THROWS_WITH(PME::make_normal_filter("guided", o), Catch::Contains("sigma_r"));

  // The automatic choice: a noisy cube is piecewise flat, a noisy sphere curved.
  auto chosen = [](const PME::Triangle_soup& s) {
    Surface_mesh mesh = make_mesh<Surface_mesh>(s);
    return PME::denoise_by_normals(mesh).filter;
  };
  const std::string cube = chosen(PME::with_normal_noise(PME::make_cube(16), 0.3 / 16, 7));
  const std::string sphere = chosen(PME::with_normal_noise(PME::make_uv_sphere(40, 60), 0.004, 7));
  INFO(cube << " / " << sphere);
  CHECK(cube.find("piecewise flat") != std::string::npos);
  CHECK(sphere.find("curved") != std::string::npos);
}

TEST_CASE("projection face maps keep a noisy sphere's volume; rotations inflate it", "[denoising]")
{
  const PME::Triangle_soup clean = PME::make_uv_sphere(40, 60);
  const PME::Triangle_soup noisy = PME::with_normal_noise(clean, 0.01, 9);
  const PME::Point_matrix C = PME::soup_points(clean);
  const double v0 = PME::enclosed_volume(C, clean.triangles);
  auto change = [&](PME::Face_map map) {
    Surface_mesh m = make_mesh<Surface_mesh>(noisy);
    PME::Normal_filter_settings st;
    st.face_map = map;
    PME::denoise_by_normals(m, PME::parameters::filter_settings(st));
    return PME::enclosed_volume(points_of(m), clean.triangles) / v0 - 1.0;
  };
  const double projection = change(PME::Face_map::Projection), rotation = change(PME::Face_map::Rotation);
  INFO("volume change: projection " << 100 * projection << "%, rotation " << 100 * rotation << "%");
  CHECK(std::abs(projection) < 0.5 * std::abs(rotation));
  CHECK(rotation > 0.0); // the noisy faces' areas kept: the surface grows
}

TEST_CASE("compare_meshes: known figures, and incompatible meshes rejected", "[denoising][measures]")
{
  const PME::Triangle_soup s = PME::make_uv_sphere(8, 12);
  PME::Triangle_soup moved = s;
  for(Eigen::Vector3d& p : moved.points) p += Eigen::Vector3d(0.3, 0.0, 0.4);
  const Surface_mesh a = make_mesh<Surface_mesh>(moved), b = make_mesh<Surface_mesh>(s);
  const PME::Mesh_comparison c = PME::compare_meshes(a, b);
  CHECK(c.mean_normal_angle < 1e-6);
  CHECK(c.mean_vertex_distance == Approx(0.5));
  CHECK(c.max_vertex_distance == Approx(0.5));
  CHECK(c.flipped_faces == 0);
  // A plane turned by 30 and by 180 degrees about the x axis: every normal
  // turns by as much.
  const PME::Triangle_soup grid = PME::make_grid(6, 4);
  const Surface_mesh flat = make_mesh<Surface_mesh>(grid);
  for(double degrees : {30.0, 180.0})
  {
    const double a = degrees * pi / 180.0;
    PME::Triangle_soup turned = grid;
    for(Eigen::Vector3d& p : turned.points) p = Eigen::Vector3d(p.x(), std::cos(a) * p.y() - std::sin(a) * p.z(),
                                                                std::sin(a) * p.y() + std::cos(a) * p.z());
    const PME::Mesh_comparison d = PME::compare_meshes(make_mesh<Surface_mesh>(turned), flat);
    CHECK(d.mean_normal_angle == Approx(degrees));
    CHECK(d.max_normal_angle == Approx(degrees));
    CHECK(d.flipped_faces == (degrees > 90.0 ? d.compared_faces : 0));
    CHECK(d.compared_faces == grid.triangles.size());
  }
  const Surface_mesh other = make_mesh<Surface_mesh>(PME::make_uv_sphere(8, 10));
  CHECK_THROWS_WITH(PME::compare_meshes(a, other), Catch::Contains("not compatible"));
}

TEMPLATE_TEST_CASE("denoising: bad input throws a clear error and changes nothing", "[denoising][errors]",
                   PME_TEST_MESH_TYPES)
{
  const PME::Triangle_soup noisy = PME::with_gaussian_noise(PME::make_cube(6), 0.02, 1);
  TestType m = make_mesh<TestType>(noisy);
  const PME::Point_matrix X0 = points_of(m);
  CHECK_THROWS_WITH(PME::denoise_by_normals(m, PME::parameters::sigma_f(0.0)), Catch::Contains("sigma_f"));
  CHECK_THROWS_WITH(PME::denoise_by_normals(m, PME::parameters::sigma_f(std::nan(""))), Catch::Contains("sigma_f"));
  CHECK_THROWS_WITH(PME::denoise_by_normals(m, PME::parameters::sigma_g(-1.0)), Catch::Contains("sigma_g"));
  CHECK_THROWS_WITH(PME::denoise_by_normals(m, CGAL::parameters::number_of_iterations(0)),
                    Catch::Contains("number_of_iterations"));
  CHECK_THROWS_WITH(PME::smooth_by_normals(m, PME::parameters::neighborhood_rings(-2)), Catch::Contains("rings"));
  PME::Normal_filter_settings st;
  st.screening_weight = 0.0;
  CHECK_THROWS_WITH(PME::denoise_by_normals(m, PME::parameters::filter_settings(st)), Catch::Contains("screening_weight"));
  using fd = typename boost::graph_traits<TestType>::face_descriptor;
  CHECK_THROWS_WITH(PME::denoise_by_normals(std::vector<fd>(), m), Catch::Contains("no face"));
  const fd f0 = *faces(m).begin();
  CHECK_THROWS_WITH(PME::denoise_by_normals(std::vector<fd>{f0, f0}, m), Catch::Contains("given twice"));
  CHECK(points_of(m) == X0);

  // A non-finite coordinate, named.
  PME::Triangle_soup bad = noisy;
  bad.points[5].y() = std::nan("");
  TestType nan_mesh = make_mesh<TestType>(bad);
  CHECK_THROWS_WITH(PME::denoise_by_normals(nan_mesh), Catch::Contains("vertex 5"));
}

TEST_CASE("denoising: quad faces are rejected; degenerate faces are kept and reported", "[denoising][errors]")
{
  Surface_mesh quad;
  auto v0 = quad.add_vertex(Point(0, 0, 0)), v1 = quad.add_vertex(Point(1, 0, 0)), v2 = quad.add_vertex(Point(1, 1, 0)),
       v3 = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(v0, v1, v2, v3);
  CHECK_THROWS_WITH(PME::denoise_by_normals(quad), Catch::Contains("face 0 has 4 vertices"));
  CHECK(quad.point(v2) == Point(1, 1, 0));

  // A grid with one vertex moved onto its neighbour's position: two faces
  // lose their area. They get the identity map and no weight; the rest is
  // filtered and the result is finite.
  PME::Triangle_soup g = PME::with_gaussian_noise(PME::make_grid(10, 10), 0.005, 4);
  g.points[12] = g.points[13];
  Surface_mesh m = make_mesh<Surface_mesh>(g);
  const PME::Filter_report r = PME::denoise_by_normals(m);
  CHECK(r.degenerate_faces >= 1);
  CHECK(points_of(m).allFinite());
}

} // namespace pme_test_denoising
