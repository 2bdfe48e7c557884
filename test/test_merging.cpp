// Merging at open boundaries (Yu et al. 2004, 4.2): seam quality, shape
// adaptation, the three correspondence tools, and bad input.
#include "test_support.h"

#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/Poisson_merger.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <catch2/catch.hpp>

#ifdef PME_HAS_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>

// In its own namespace: the tests are compiled as unity batches (test/CMakeLists.txt).
namespace pme_test_merging {

namespace PME = Poisson_mesh_editing;
using PME::Point_matrix;
using PME::Triangle;
using PME::Triangle_soup;

namespace {

Triangle_soup scaled(Triangle_soup s, double f)
{
  for(Eigen::Vector3d& p : s.points) p *= f;
  return s;
}

Triangle_soup open_capped_tube(int around, int along, double r, double z0, double h)
{
  return PME::make_open_tube(around, along, r, z0, h, true);
}

// A bumpy square [-w, w]^2, normals up.
Triangle_soup bumpy_plane(int n, double w, double amplitude)
{
  return PME::make_height_field(n, w, [&](double x, double y) { return amplitude * std::sin(2.0 * x) * std::cos(1.5 * y); });
}

struct Topology
{
  std::size_t borders = 0;
  bool manifold = true;
  std::size_t unused = 0; // vertices on no face (write() leaves them out)
};

// Manifold: each directed edge once, each vertex's faces one fan; borders counted.
Topology topology(std::size_t n, const std::vector<Triangle>& F)
{
  Topology t;
  try
  {
    t.borders = PME::border_cycles(PME::border_successors(n, F, "result")).size();
  }
  catch(const PME::Invalid_input&) { t.manifold = false; return t; }
  std::vector<std::vector<int>> around(n);
  for(std::size_t f = 0; f < F.size(); ++f)
    for(int c = 0; c < 3; ++c) around[std::size_t(F[f][c])].push_back(int(f));
  for(std::size_t v = 0; v < n; ++v)
  {
    const std::vector<int>& fs = around[v];
    if(fs.empty()) { ++t.unused; continue; }
    // faces around v connected through edges at v
    std::vector<char> seen(fs.size(), 0);
    std::vector<std::size_t> stack(1, 0);
    seen[0] = 1;
    std::size_t count = 1;
    while(!stack.empty())
    {
      const std::size_t a = stack.back();
      stack.pop_back();
      for(std::size_t b = 0; b < fs.size(); ++b)
      {
        if(seen[b]) continue;
        int shared = 0;
        for(int x : F[std::size_t(fs[a])])
          for(int y : F[std::size_t(fs[b])])
            if(x == y) ++shared;
        if(shared >= 2) { seen[b] = 1; stack.push_back(b); ++count; }
      }
    }
    if(count != fs.size()) t.manifold = false;
  }
  return t;
}

template <class Mesh>
std::vector<Triangle> triangles_of(const Mesh& m)
{
  return PME::Indexed_mesh<Mesh>(m).triangles();
}

double min_angle(const Point_matrix& X, const Triangle& t)
{
  return PME::smallest_angle(X.row(t[0]), X.row(t[1]), X.row(t[2]));
}

} // namespace

// Mean distance to the origin of each latitude ring of the merged sphere,
// from A's pole (north) to B's pole (south); rings found from the inputs.
template <class Merger>
std::vector<double> radius_profile(const Merger& m, const Point_matrix& X, const Triangle_soup& upper,
                                   const Triangle_soup& lower, double lower_scale, int n_lat)
{
  std::map<long, std::map<int, double>> rings; // ring -> merged vertex -> radius
  const Triangle_soup* parts[2] = {&upper, &lower};
  for(int side = 0; side < 2; ++side)
    for(std::size_t v = 0; v < parts[side]->points.size(); ++v)
    {
      const Eigen::Vector3d p = parts[side]->points[v] / (side == 1 ? lower_scale : 1.0);
      const long ring = std::lround(std::asin(std::clamp(p.z(), -1.0, 1.0)) / (M_PI / n_lat));
      const int w = m.merged_vertex(side, v);
      rings[ring][w] = X.row(w).norm();
    }
  std::vector<double> profile;
  for(auto it = rings.rbegin(); it != rings.rend(); ++it)
  {
    double sum = 0.0;
    for(const auto& e : it->second) sum += e.second;
    profile.push_back(sum / double(it->second.size()));
  }
  return profile;
}

TEMPLATE_TEST_CASE("two sphere halves, one scaled by 1.5: closed, manifold, unflipped, smooth radius profile",
                   "[merging]", PME_TEST_MESH_TYPES)
{
  const Triangle_soup sphere = PME::make_uv_sphere(24, 40);
  const Triangle_soup up = PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0; });
  const Triangle_soup low = scaled(PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() < 0; }), 1.5);
  const TestType upper = pme_test::make_mesh<TestType>(up), lower = pme_test::make_mesh<TestType>(low);
  using H = typename boost::graph_traits<TestType>::halfedge_descriptor;
  const H none = boost::graph_traits<TestType>::null_halfedge();
  PME::Poisson_merger<> merger(upper, none, lower, none);
  TestType out;
  const PME::Merge_report r = merger.write(out);
  const Point_matrix X = pme_test::points_of(out);
  const std::vector<Triangle> F = triangles_of(out);
  CHECK(r.seam_vertices == 40);
  CHECK(r.snapped_pairs == 40);
  CHECK_FALSE(r.reoriented_b);
  CHECK(std::size_t(X.rows()) == sphere.points.size());
  const Topology top = topology(std::size_t(X.rows()), F);
  CHECK(top.manifold);
  CHECK(top.borders == 0); // closed
  // no flipped face: the result is star-shaped about the origin
  std::size_t inward = 0;
  for(const Triangle& t : F)
  {
    const Eigen::Vector3d a = X.row(t[0]), b = X.row(t[1]), c = X.row(t[2]);
    if((b - a).cross(c - a).dot(a + b + c) <= 0.0) ++inward;
  }
  CHECK(inward == 0);
  CHECK(r.flipped_faces == 0);
  // The one-call function gives the same mesh.
  TestType out2;
  PME::merge_at_boundaries(upper, lower, out2);
  CHECK(pme_test::max_row_distance(pme_test::points_of(out2), X) < 1e-12);

  const std::vector<double> profile = radius_profile(merger, merger.compute(), up, low, 1.5, 24);
  REQUIRE(profile.size() == 25);
  // The same tolerance for every mesh type (OpenMesh's Vec3d points are read and written as doubles).
  const double tol = pme_test::exact_tolerance<TestType>();
  CHECK(profile[12] == Approx(1.25).epsilon(tol)); // the seam halfway
  std::vector<double> steps;
  for(std::size_t i = 0; i + 1 < profile.size(); ++i)
  {
    CHECK(profile[i + 1] >= profile[i] - tol); // monotone from A to B
    steps.push_back(profile[i + 1] - profile[i]);
  }
  // smooth: no step (the seam's included) above 2.5 times the median step
  std::vector<double> sorted = steps;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  CHECK(*std::max_element(steps.begin(), steps.end()) < 2.5 * median);
  // both parts adapted: A's pole away from 1, B's from 1.5
  CHECK(profile.front() > 1.05);
  CHECK(profile.back() < 1.45);

  // Naive merging (identity maps) piles the whole change up at the seam.
  PME::Merge_settings naive;
  naive.mode = PME::Editing_mode::Naive;
  PME::Poisson_merger<> plain(upper, none, lower, none, PME::parameters::merge_settings(naive));
  const std::vector<double> pn = radius_profile(plain, plain.compute(), up, low, 1.5, 24);
  double kink = 0.0, kink_naive = 0.0;
  for(std::size_t i = 0; i + 1 < pn.size(); ++i)
  {
    kink = std::max(kink, std::abs(steps[i]));
    kink_naive = std::max(kink_naive, std::abs(pn[i + 1] - pn[i]));
  }
  CHECK(kink < 0.5 * kink_naive);
}

TEST_CASE("merging at scales 1e-6 and 1e6 and an offset of 1e8 is the scale-1 result placed alike", "[merging][scale]")
{
  // Hemispheres of different radii by arc length, and a tube cast onto a
  // bumpy plane by projection (the exact cut and the refinement): the same
  // mesh, placed alike.
  using Mesh = pme_test::Surface_mesh;
  const Triangle_soup sphere = PME::make_uv_sphere(16, 24);
  const Triangle_soup up = PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0; });
  const Triangle_soup low = scaled(PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() < 0; }), 1.5);
  // off the plane's symmetry (a tie there would be decided by rounding)
  const Triangle_soup tube = pme_test::transformed(open_capped_tube(16, 8, 0.5, 0.15, 1.5), 1.0, Eigen::Vector3d(0.0123, 0.0311, 0.0));
  const Triangle_soup plane = bumpy_plane(24, 2.0, 0.05);
  for(int projection = 0; projection < 2; ++projection)
  {
    auto run = [&](const pme_test::Placement& p) {
      const Mesh a = pme_test::make_mesh<Mesh>(pme_test::transformed(projection ? tube : up, p.scale, p.offset));
      const Mesh b = pme_test::make_mesh<Mesh>(pme_test::transformed(projection ? plane : low, p.scale, p.offset));
      PME::Merge_settings s;
      if(projection)
      {
        s.correspondence = PME::Seam_correspondence::Projection;
        s.direction = Eigen::Vector3d(0, 0, -1);
      }
      const auto none = boost::graph_traits<Mesh>::null_halfedge();
      PME::Poisson_merger<> merger(a, none, b, none, PME::parameters::merge_settings(s));
      Mesh out;
      merger.write(out);
      return std::make_pair(pme_test::points_of(out), triangles_of(out));
    };
    const auto one = run({1.0, Eigen::Vector3d::Zero()});
    for(const pme_test::Placement& p : pme_test::placements())
    {
      INFO((projection ? "projection" : "hemispheres") << ", scale " << p.scale << ", offset " << p.offset.transpose());
      const auto placed = run(p);
      REQUIRE(placed.first.rows() == one.first.rows());
      CHECK(placed.second.size() == one.second.size());
      // As point sets (the cut and the seam's refinement may number the
      // vertices they add otherwise): each placed vertex has the scale-1
      // vertex placed alike within 1e-6 of the diagonal, and back.
      Point_matrix expected = p.scale * one.first;
      expected.rowwise() += p.offset.transpose();
      const double diag = p.scale * pme_test::bbox_diagonal(one.first);
      auto farthest = [](const Point_matrix& A, const Point_matrix& B) {
        double worst = 0.0;
        for(Eigen::Index i = 0; i < A.rows(); ++i)
          worst = std::max(worst, (B.rowwise() - A.row(i)).rowwise().norm().minCoeff());
        return worst;
      };
      CHECK(std::max(farthest(placed.first, expected), farthest(expected, placed.first)) < 1e-6 * diag);
    }
  }
}

namespace {

// The soup with its vertices and faces in another order (a fixed
// permutation from `seed`), each face starting at another corner.
Triangle_soup renumbered(const Triangle_soup& s, unsigned seed)
{
  std::vector<int> to(s.points.size());
  for(std::size_t v = 0; v < to.size(); ++v) to[v] = int(v);
  std::mt19937 random(seed);
  std::shuffle(to.begin(), to.end(), random);
  Triangle_soup r;
  r.points.resize(s.points.size());
  for(std::size_t v = 0; v < to.size(); ++v) r.points[std::size_t(to[v])] = s.points[v];
  for(Triangle t : s.triangles)
  {
    for(int& v : t) v = to[std::size_t(v)];
    std::rotate(t.begin(), t.begin() + std::ptrdiff_t(seed % 3), t.end());
    r.triangles.push_back(t);
  }
  std::shuffle(r.triangles.begin(), r.triangles.end(), random);
  return r;
}

// The largest distance from a point of one set to the other set, both ways.
double point_set_distance(const Point_matrix& A, const Point_matrix& B)
{
  double worst = 0.0;
  for(Eigen::Index i = 0; i < A.rows(); ++i) worst = std::max(worst, (B.rowwise() - A.row(i)).rowwise().norm().minCoeff());
  for(Eigen::Index i = 0; i < B.rows(); ++i) worst = std::max(worst, (A.rowwise() - B.row(i)).rowwise().norm().minCoeff());
  return worst;
}

} // namespace

TEST_CASE("the merge does not depend on how the parts are numbered, nor on scale from 1e-30 to 1e30",
          "[merging][scale]")
{
  using Mesh = pme_test::Surface_mesh;
  const Triangle_soup sphere = PME::make_uv_sphere(12, 20);
  const Triangle_soup up = PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0; });
  const Triangle_soup low = scaled(PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() < 0; }), 1.5);
  const Triangle_soup tube = pme_test::transformed(PME::make_open_tube(24, 8, 0.27, 0.15, 0.6), 1.0, Eigen::Vector3d(0.0123, 0.0311, 0.0));
  const Triangle_soup field = PME::make_height_field(40, 1.0, [](double x, double y) { return 0.05 * std::sin(2.2 * x) * std::cos(1.7 * y); });
  for(int projection = 0; projection < 2; ++projection)
  {
    PME::Merge_settings s;
    if(projection)
    {
      s.correspondence = PME::Seam_correspondence::Projection;
      s.propagation.influence_radius = 0.5;
    }
    auto run = [&](const Triangle_soup& a, const Triangle_soup& b) {
      Mesh out;
      PME::merge_at_boundaries(pme_test::make_mesh<Mesh>(a), pme_test::make_mesh<Mesh>(b), out,
                               PME::parameters::merge_settings(s));
      return std::make_pair(pme_test::points_of(out), out.number_of_faces());
    };
    const Triangle_soup& a = projection ? tube : up;
    const Triangle_soup& b = projection ? field : low;
    const auto one = run(a, b);
    const double diag = pme_test::bbox_diagonal(one.first);
    for(unsigned seed : {1u, 2u})
      for(int which = 0; which < 2; ++which)
      {
        INFO((projection ? "projection" : "hemispheres") << ", part " << which << " renumbered, seed " << seed);
        const auto other = which == 0 ? run(renumbered(a, seed), b) : run(a, renumbered(b, seed));
        REQUIRE(other.first.rows() == one.first.rows());
        CHECK(other.second == one.second);
        CHECK(point_set_distance(other.first, one.first) < 1e-9 * diag);
      }
    for(double scale : {1e-30, 1e30})
    {
      INFO((projection ? "projection" : "hemispheres") << ", scale " << scale);
      if(projection) s.propagation.influence_radius = 0.5 * scale; // in mesh units
      const auto placed = run(pme_test::transformed(a, scale, Eigen::Vector3d::Zero()),
                              pme_test::transformed(b, scale, Eigen::Vector3d::Zero()));
      REQUIRE(placed.first.rows() == one.first.rows());
      // The scale-1 result to rounding, the projection's too: its cut B is
      // numbered by position, and the refinement orders equal edge lengths
      // by index at every scale (1e-14 of the diagonal measured from 1e-38
      // to 1e38; 8.2e-4 before, at every scale not a power of 2).
      CHECK(point_set_distance(placed.first / scale, one.first) < 1e-9 * diag);
    }
  }
}

TEST_CASE("a cylinder attached onto a bumpy plane by projection", "[merging]")
{
  using Mesh = pme_test::Surface_mesh;
  const Triangle_soup tube = open_capped_tube(24, 12, 0.5, 0.15, 1.5);
  const Triangle_soup plane = bumpy_plane(40, 2.0, 0.05);
  const Mesh a = pme_test::make_mesh<Mesh>(tube), b = pme_test::make_mesh<Mesh>(plane);
  PME::Merge_settings s;
  s.correspondence = PME::Seam_correspondence::Projection;
  s.direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  s.propagation.influence_radius = 1.0; // the top 0.5 of the tube and its cap keep their shape
  PME::Poisson_merger<> merger(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
  const PME::Merge_report& built = merger.report();
  CHECK(built.cut_faces > 0);
  CHECK(built.boundary_a_vertices == 24);
  const Point_matrix X = merger.compute();
  const std::vector<Triangle>& F = merger.triangles();
  const Topology top = topology(std::size_t(X.rows()), F);
  CHECK(top.manifold);
  CHECK(top.unused == merger.report().collapsed_vertices + merger.report().pockets_removed);
  CHECK(top.borders == 1); // the plane's outer border only: the seam is closed
  CHECK(merger.report().flipped_faces == 0);
  // weight 1 (automatic for projection): the seam lies on the curve where the
  // rim landed (straight down: radius 0.5, or a chord of the 24-gon), not on
  // the staircase of the cut
  const Point_matrix seam_b = merger.seam_points(1);
  double worst_radius = 0.0;
  for(Eigen::Index i = 0; i < seam_b.rows(); ++i)
  {
    const double r = std::hypot(X(i, 0), X(i, 1));
    CHECK(r <= 0.5 + 1e-9);
    CHECK(r >= 0.5 * std::cos(M_PI / 24) - 1e-9);
    worst_radius = std::max(worst_radius, std::abs(std::hypot(seam_b(i, 0), seam_b(i, 1)) - 0.5));
  }
  CHECK(merger.report().exact_cut);
  CHECK(worst_radius < 0.5 * (1.0 - std::cos(M_PI / 24)) + 1e-9); // B was cut along the landing curve itself
  // The plane keeps its place (its faces' normals point up) and the
  // tube's wall points outward.
  const int cap_centre = merger.merged_vertex(0, tube.points.size() - 1);
  std::size_t wrong = 0, seam_faces = 0;
  double worst_seam_angle = M_PI;
  for(std::size_t f = 0; f < F.size(); ++f)
  {
    const Triangle& t = F[f];
    const Eigen::Vector3d p0 = X.row(t[0]), p1 = X.row(t[1]), p2 = X.row(t[2]);
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0), c = (p0 + p1 + p2) / 3.0;
    if(merger.face_parts()[f] == 1) wrong += n.z() <= 0.0;
    else if(t[0] != cap_centre && t[1] != cap_centre && t[2] != cap_centre) wrong += Eigen::Vector2d(c.x(), c.y()).dot(Eigen::Vector2d(n.x(), n.y())) <= 0.0;
    if(t[0] < int(seam_b.rows()) || t[1] < int(seam_b.rows()) || t[2] < int(seam_b.rows()))
    {
      ++seam_faces;
      worst_seam_angle = std::min(worst_seam_angle, min_angle(X, t));
    }
  }
  CHECK(wrong == 0);
  CHECK(seam_faces > 0);
  CHECK(worst_seam_angle > 1.0 * M_PI / 180.0);
  // The far end (the cap and the top ring) keeps its shape and nearly its place.
  const int top_ring = 12 * 24;
  double shape = 0.0, moved = 0.0;
  const Eigen::Vector3d c0 = tube.points.back();
  const Eigen::Vector3d c1 = X.row(merger.merged_vertex(0, tube.points.size() - 1));
  for(int k = 0; k < 24; ++k)
  {
    const Eigen::Vector3d p0 = tube.points[std::size_t(top_ring + k)];
    const Eigen::Vector3d p1 = X.row(merger.merged_vertex(0, std::size_t(top_ring + k)));
    shape = std::max(shape, ((p1 - c1) - (p0 - c0)).norm());
    moved = std::max(moved, (p1 - p0).norm());
  }
  CHECK(shape < 0.01 * 0.5); // 1% of the radius
  CHECK(moved == Approx(0.15).margin(0.06)); // it sat 0.15 above the plane's mean
  // The tube's bottom ring follows the bumps: every seam vertex is on the
  // plane's surface z = 0.05 sin(2x) cos(1.5y).
  for(Eigen::Index i = 0; i < seam_b.rows(); ++i)
  {
    const Eigen::Vector3d p = X.row(i);
    CHECK(std::abs(p.z() - 0.05 * std::sin(2.0 * p.x()) * std::cos(1.5 * p.y())) < 0.02);
  }
}

namespace {

// Smallest angles of the merged faces with a seam vertex, of A and of B.
std::array<double, 2> seam_angles(const PME::Poisson_merger<>& m, const Point_matrix& X)
{
  std::array<double, 2> worst = {{M_PI, M_PI}};
  const int S = int(m.report().seam_vertices);
  for(std::size_t f = 0; f < m.triangles().size(); ++f)
  {
    const Triangle& t = m.triangles()[f];
    if(std::min({t[0], t[1], t[2]}) >= S) continue;
    double& w = worst[std::size_t(m.face_parts()[f] != 0)];
    w = std::min(w, min_angle(X, t));
  }
  return worst;
}

} // namespace

TEST_CASE("the exact cut splits B's faces along the landing curve: well-shaped faces on B's side, "
          "independent of memory layout",
          "[merging]")
{
  using Mesh = pme_test::Surface_mesh;
  // a 24-gon tube of radius 0.27 cast down onto an 80 x 80 bumpy plane (B 4 times denser than A's rim)
  const Triangle_soup tube = PME::make_open_tube(24, 8, 0.27, 0.15, 0.6);
  auto height = [](double x, double y) { return 0.05 * std::sin(2.2 * x) * std::cos(1.7 * y); };
  const Triangle_soup field = PME::make_height_field(80, 1.0, height);
  const Mesh a = pme_test::make_mesh<Mesh>(tube), b = pme_test::make_mesh<Mesh>(field);
  PME::Merge_settings s;
  s.correspondence = PME::Seam_correspondence::Projection;
  s.propagation.influence_radius = 0.5;
  PME::Merge_settings edges = s;
  edges.exact_cut = false;
  edges.seam_flip_rings = 0;
  edges.reshape_seam = false; // (reshaped after the solve: 24.5 degrees on B's side)
  PME::Poisson_merger<> exact(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
  PME::Poisson_merger<> old(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(edges));
  CHECK(exact.report().exact_cut);
  CHECK_FALSE(old.report().exact_cut);
  CHECK(exact.report().cut_snapped > 0);
  CHECK(exact.report().seam_flips > 0);
  const Point_matrix X = exact.compute(), Y = old.compute();
  const Topology top = topology(std::size_t(X.rows()), exact.triangles());
  CHECK(top.manifold);
  CHECK(top.unused == exact.report().collapsed_vertices + exact.report().pockets_removed);
  CHECK(top.borders == 1);
  CHECK(exact.report().flipped_faces == 0);
  // every seam vertex lies on the field's (piecewise linear) surface and on the
  // vertical prism over the 24-gon, where the rim landed
  for(std::size_t i = 0; i < exact.report().seam_vertices; ++i)
  {
    const Eigen::Vector3d p = X.row(Eigen::Index(i));
    CHECK(std::abs(p.z() - height(p.x(), p.y())) < 2e-3);
    const double r = std::hypot(p.x(), p.y());
    CHECK(r <= 0.27 + 1e-9);
    CHECK(r >= 0.27 * std::cos(M_PI / 24) - 1e-9);
  }
  // B's side of the seam: no sliver (measured 18.7 degrees; 3.7 cut along B's edges);
  // A's side: the coarse rim's faces, split by several crossings each, are
  // refined towards the seam's spacing (measured 25.2 degrees; 7.9 with
  // centre vertices only), after a cut along B's edges too (17.3; 2.6
  // before the refinement ran after that cut)
  const std::array<double, 2> now = seam_angles(exact, X), before = seam_angles(old, Y);
  CHECK(now[1] > 15.0 * M_PI / 180.0);
  CHECK(now[1] > 3.0 * before[1]);
  CHECK(now[0] > 15.0 * M_PI / 180.0);
  CHECK(before[0] > 15.0 * M_PI / 180.0);
  CHECK(exact.report().refined_vertices > 0);
  // no face under 10 degrees anywhere (the tube's own cap fan has 15)
  double smallest = M_PI;
  for(const Triangle& t : exact.triangles()) smallest = std::min(smallest, PME::smallest_angle(X.row(t[0]), X.row(t[1]), X.row(t[2])));
  CHECK(smallest > 14.9 * M_PI / 180.0);
  // the vertices added in A's faces (refinement, centres) lie on A's rest
  // surface, the 24-gon prism, and those added in B's faces on the field:
  // the refinement keeps both parts' shapes
  std::vector<char> from_input(std::size_t(X.rows()), 0);
  for(std::size_t v = 0; v < tube.points.size(); ++v) from_input[std::size_t(exact.merged_vertex(0, v))] = 1;
  for(std::size_t v = 0; v < field.points.size(); ++v)
    if(exact.merged_vertex(1, v) >= 0) from_input[std::size_t(exact.merged_vertex(1, v))] = 1;
  std::vector<int> part_of(std::size_t(X.rows()), -1);
  for(std::size_t f = 0; f < exact.triangles().size(); ++f)
    for(int c = 0; c < 3; ++c) part_of[std::size_t(exact.triangles()[f][c])] = exact.face_parts()[f];
  std::size_t added = 0, added_b = 0;
  for(std::size_t v = exact.report().seam_vertices; v < from_input.size(); ++v)
  {
    if(from_input[v]) continue;
    ++added;
    const Eigen::Vector3d p = exact.rest_points().row(Eigen::Index(v));
    if(part_of[v] == 1)
    {
      ++added_b;
      CHECK(std::abs(p.z() - height(p.x(), p.y())) < 2e-3); // the field's faces are 0.025 wide
      CHECK(std::hypot(p.x(), p.y()) > 0.27 * std::cos(M_PI / 24) - 1e-9); // outside the tube's footprint
      continue;
    }
    const double r = std::hypot(p.x(), p.y());
    CHECK(r <= 0.27 + 1e-9);
    CHECK(r >= 0.27 * std::cos(M_PI / 24) - 1e-9);
    // on its facet's plane (facet k between the vertices at angles k and k + 1 times 15 degrees)
    const double step = 2.0 * M_PI / 24, k = std::floor(std::atan2(p.y(), p.x()) / step);
    const Eigen::Vector3d n(std::cos((k + 0.5) * step), std::sin((k + 0.5) * step), 0.0);
    CHECK(p.dot(n) == Approx(0.27 * std::cos(M_PI / 24)).margin(1e-9));
    CHECK(p.z() >= 0.15 - 1e-9);
  }
  CHECK(added == exact.report().refined_vertices + exact.report().centre_vertices);
  CHECK(added_b > 0); // B's faces are refined too where the seam is denser than B
  // CGAL's corefinement numbers its new vertices by memory address: the result must not depend on it
  std::vector<std::vector<double>> noise;
  for(int k = 0; k < 100; ++k) noise.emplace_back(std::size_t(17 * k + 1), 1.0);
  PME::Poisson_merger<> again(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
  const Point_matrix Z = again.compute();
  REQUIRE(Z.rows() == X.rows());
  CHECK((Z - X).cwiseAbs().maxCoeff() == 0.0);
  CHECK(again.triangles() == exact.triangles());
  // nor on the number of threads: the same output bytes with one thread
  // (the merged mesh has more faces than a parallel loop's threshold)
  auto written = [&](const Mesh& ma, const Mesh& mb) {
    Mesh out;
    PME::merge_at_boundaries(ma, mb, out, PME::parameters::merge_settings(s));
    std::ostringstream text;
    CGAL::IO::write_OFF(text, out, CGAL::parameters::stream_precision(17));
    return text.str();
  };
  const std::string many = written(a, b);
  CHECK(exact.triangles().size() > PME::internal::parallel_threshold);
#ifdef PME_HAS_TBB
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    CHECK(written(a, b) == many);
  }
#endif
  noise.emplace_back(std::size_t(4099), 2.0); // the heap moved again
  CHECK(written(a, b) == many);
}

namespace {

// Mean and standard deviation along the seam of the angle between the
// normals of the two faces of each seam edge (the crease), in degrees.
std::array<double, 2> crease_spread(const PME::Poisson_merger<>& m, const Point_matrix& X)
{
  const int S = int(m.report().seam_vertices);
  std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> at;
  for(const Triangle& t : m.triangles())
  {
    const Eigen::Vector3d p0 = X.row(t[0]), p1 = X.row(t[1]), p2 = X.row(t[2]);
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0).normalized();
    for(int c = 0; c < 3; ++c)
      if(t[c] < S && t[(c + 1) % 3] < S) at[{std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3])}].push_back(n);
  }
  double sum = 0.0, sq = 0.0;
  int count = 0;
  for(const auto& e : at)
    if(e.second.size() == 2)
    {
      const double a = std::acos(std::clamp(e.second[0].dot(e.second[1]), -1.0, 1.0)) * 180.0 / M_PI;
      sum += a;
      sq += a * a;
      ++count;
    }
  REQUIRE(count > 0);
  const double mean = sum / count;
  return {{mean, std::sqrt(std::max(0.0, sq / count - mean * mean))}};
}

} // namespace

TEST_CASE("seam frames from the surfaces' normals make a tube lean with a saddle-shaped seam", "[merging]")
{
  using Mesh = pme_test::Surface_mesh;
  // a 32-gon tube of radius 0.4 cast down onto the saddle z = 0.5 (x^2 - y^2):
  // the landing curve rises and falls twice, and the saddle leans by up to
  // atan(0.4) = 22 degrees about it, inward and outward in turn
  const Mesh tube = pme_test::make_mesh<Mesh>(PME::make_open_tube(32, 12, 0.4, 0.3, 1.2, true));
  PME::Merge_settings s;
  s.correspondence = PME::Seam_correspondence::Projection;
  PME::Merge_settings flat = s;
  flat.surface_frames = false;
  // the smallest angle of the faces with a seam corner
  auto seam_angle = [](const PME::Poisson_merger<>& m, const Point_matrix& X) {
    double a = 180.0;
    for(const Triangle& t : m.triangles())
      if(std::size_t(std::min({t[0], t[1], t[2]})) < m.report().seam_vertices) a = std::min(a, min_angle(X, t) * 180.0 / M_PI);
    return a;
  };
  for(double c : {0.0, 0.5, 1.0})
  {
    INFO("saddle c = " << c);
    const Mesh saddle =
      pme_test::make_mesh<Mesh>(PME::make_height_field(60, 1.0, [&](double x, double y) { return c * (x * x - y * y); }));
    PME::Poisson_merger<> leaning(tube, Mesh::null_halfedge(), saddle, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
    const Point_matrix X = leaning.compute();
    // B's faces curve by about 4 degrees per edge at c = 1: the refinement's
    // flips and merges for curved parts keep the seam well shaped (measured
    // 15.0, 22.6 and 22.3 degrees at c = 0, 0.5, 1; 12.2 and 10.6 at c = 0.5
    // and 1 with the rules for flat parts alone)
    CHECK(seam_angle(leaning, X) > (c == 0.0 ? 14.9 : 20.0));
    if(c == 1.0) continue;
    PME::Poisson_merger<> upright(tube, Mesh::null_halfedge(), saddle, Mesh::null_halfedge(), PME::parameters::merge_settings(flat));
    const Point_matrix Y = upright.compute();
    CHECK(leaning.report().flipped_faces == 0);
    const Topology top = topology(std::size_t(X.rows()), leaning.triangles());
    CHECK(top.manifold);
    CHECK(top.unused == leaning.report().collapsed_vertices + leaning.report().pockets_removed);
    CHECK(top.borders == 1);
    REQUIRE(X.rows() == Y.rows());
    const std::array<double, 2> lean = crease_spread(leaning, X), stiff = crease_spread(upright, Y);
    CHECK(lean[0] == Approx(90.0).margin(2.0)); // the tube still stands at a right angle on average
    if(c == 0.0)
    {
      // on a plane the surfaces meet the same way all around: nothing to follow, the same result
      CHECK(pme_test::max_row_distance(X, Y) < 1e-9);
      // (0.06 degrees before the exact cut moved crossings onto B's vertices:
      // four of its 106 seam vertices stay off the landing curve by a tenth
      // of an edge, where moving them back would flatten a face)
      CHECK(lean[1] < 1.0);
    }
    else
    {
      // curve-plane frames turn the tube about the seam's tangent only where the
      // curve tilts: its wall stays upright while the saddle leans (measured
      // spread 14.2 degrees); following the surfaces takes a third of it away (9.6)
      CHECK(stiff[1] > 10.0);
      CHECK(lean[1] < 0.8 * stiff[1]);
    }
  }
}

namespace {
// The merge benchmark's jagged case: zigzags of amplitude 0.12 and 0.08 (7 and
// 5 periods) on spheres of ring spacing about 0.10 and 0.14, the lower one 1.2 times larger.
std::pair<pme_test::Surface_mesh, pme_test::Surface_mesh> jagged_parts()
{
  using Mesh = pme_test::Surface_mesh;
  const Triangle_soup fine = PME::make_uv_sphere(30, 48), coarse = PME::make_uv_sphere(22, 31);
  auto zig = [](const Eigen::Vector3d& c, double amp, double freq) { return c.z() - amp * std::sin(freq * std::atan2(c.y(), c.x())); };
  Triangle_soup bottom = PME::select_faces(coarse, [&](const Eigen::Vector3d& c) { return zig(c, 0.08, 5.0) < 0.0; });
  for(Eigen::Vector3d& p : bottom.points) p *= 1.2;
  return {pme_test::make_mesh<Mesh>(PME::select_faces(fine, [&](const Eigen::Vector3d& c) { return zig(c, 0.12, 7.0) > 0.0; })),
          pme_test::make_mesh<Mesh>(bottom)};
}

// The smallest angle (degrees) of the faces with a seam corner.
double seam_smallest_angle(const PME::Poisson_merger<>& m, const Point_matrix& X)
{
  double least = 180.0;
  for(const Triangle& t : m.triangles())
    if(std::size_t(std::min({t[0], t[1], t[2]})) < m.report().seam_vertices)
      least = std::min(least, PME::smallest_angle(X.row(t[0]), X.row(t[1]), X.row(t[2])) * 180.0 / M_PI);
  return least;
}
} // namespace

TEST_CASE("very different jagged borders: no face folds, at any weight", "[merging]")
{
  using Mesh = pme_test::Surface_mesh;
  const auto [a, b] = jagged_parts();
  PME::Merge_settings kept;
  kept.unfold = false;
  PME::Poisson_merger<> merger(a, Mesh::null_halfedge(), b, Mesh::null_halfedge()), plain(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(kept));
  CHECK(merger.report().seam_flips > 0); // the ears that the seam turns over were flipped away
  const int S = int(merger.report().seam_vertices);
  const std::size_t faces = merger.triangles().size();
  std::size_t solve_folds = 0, ears = 0;
  for(double w : {0.0, 0.25, 0.5, 0.75, 1.0})
  {
    INFO("weight " << w);
    merger.set_weight(w);
    plain.set_weight(w);
    const Point_matrix X = merger.compute(), Y = plain.compute();
    // the merged surface is two spheres joined: faces face away from the
    // centre, but for up to three the placed seam's frames turn by about 90
    // degrees (their maps turn them alike; 2, 0, 2, 0, 1 faces at these
    // weights before the merge ran on normalized coordinates, 0, 2, 3, 0, 1
    // since: near-ties of this case decided by the unfolding's tolerances)
    std::size_t inward = 0;
    for(const Triangle& t : merger.triangles())
    {
      const Eigen::Vector3d p0 = X.row(t[0]), p1 = X.row(t[1]), p2 = X.row(t[2]);
      inward += (p1 - p0).cross(p2 - p0).dot(p0 + p1 + p2) <= 0.0;
    }
    CHECK(inward <= 3);
    CHECK(merger.report().flipped_faces == 0);
    CHECK(merger.report().folded_before_unfolding == plain.report().flipped_faces);
    // ears and the reshaping's flips keep the faces; each collapse takes two
    CHECK(merger.triangles().size() + 2 * merger.report().collapsed_vertices == faces);
    solve_folds += plain.report().flipped_faces;
    ears += merger.report().seam_ears;
    // the seam stays where the weight puts it; without new ears, only the
    // unfolded vertices move
    CHECK((X.topRows(S) - Y.topRows(S)).cwiseAbs().maxCoeff() == 0.0);
    if(merger.report().seam_ears == 0)
    {
      std::size_t moved = 0;
      for(Eigen::Index v = S; v < X.rows(); ++v) moved += (X.row(v) - Y.row(v)).norm() > 0.0;
      CHECK(moved == merger.report().unfolded_vertices);
      CHECK(moved <= 4 * plain.report().flipped_faces);
    }
  }
  // without the unfolding the solve leaves 13, 9, 10, 14 and 26 folded faces
  CHECK(solve_folds >= 50);
  // (the seam turned back on itself at some weights, taken by ears, with the
  // caller's numbering; numbered by position it does not: no ear is needed)
  CHECK(ears <= 5);
  merger.set_weight(0.0);
  Mesh out;
  merger.write(out); // a manifold mesh with the weight's ears
  CHECK(CGAL::is_valid_polygon_mesh(out));
}

TEST_CASE("jagged borders: the seam's faces reshaped in the merged positions, no sliver, no vertex moved", "[merging]")
{
  using Mesh = pme_test::Surface_mesh;
  const auto [a, b] = jagged_parts();
  PME::Merge_settings fixed;
  fixed.reshape_seam = false;
  PME::Poisson_merger<> merger(a, Mesh::null_halfedge(), b, Mesh::null_halfedge()),
    plain(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(fixed));
  std::vector<Triangle> at_half; // the faces of weight 0.5, after weight 0.25
  for(double w : {0.25, 0.5, 0.75})
  {
    INFO("weight " << w);
    merger.set_weight(w);
    plain.set_weight(w);
    const Point_matrix X = merger.compute(), Y = plain.compute();
    // the same solve: the reshaping moves no vertex
    CHECK((X - Y).cwiseAbs().maxCoeff() == 0.0);
    // measured: 11.7, 14.8, 13.2 degrees reshaped; 1.9, 0.7, 0.6 as solved
    CHECK(seam_smallest_angle(plain, Y) < 3.0);
    CHECK(seam_smallest_angle(merger, X) > 10.0);
    CHECK(merger.report().reshape_flips > 100);
    CHECK(plain.report().reshape_flips == 0);
    CHECK(plain.triangles().size() == plain.report().faces);
    CHECK(merger.triangles().size() == merger.report().faces);
    // a collapsed vertex is on no face, and the vertices of both parts map to one that is
    std::vector<char> used(std::size_t(X.rows()), 0);
    for(const Triangle& t : merger.triangles())
      for(int v : t) used[std::size_t(v)] = 1;
    CHECK(std::size_t(std::count(used.begin(), used.end(), 1)) == merger.report().vertices);
    CHECK(merger.report().vertices + merger.report().collapsed_vertices == plain.report().vertices);
    for(const Mesh* part : {&a, &b})
      for(std::size_t v = 0; v < num_vertices(*part); ++v)
      {
        const int m = merger.merged_vertex(part == &b, v);
        CHECK((m < 0 || used[std::size_t(m)]));
      }
    Mesh out;
    merger.write(out);
    CHECK(CGAL::is_valid_polygon_mesh(out));
    CHECK(num_vertices(out) == merger.report().vertices);
    // the reshaped faces of the last compute() are the ones written
    CHECK(num_faces(out) == merger.triangles().size());
    if(w == 0.5) at_half = merger.triangles();
  }
  // A compute's faces depend on its weight only, not on the computes before
  // (the reshaping starts each time from the system's faces and its band):
  // weight 0.5 again after 0.75 gives the faces it gave after 0.25.
  merger.set_weight(0.5);
  merger.compute();
  CHECK(merger.triangles() == at_half);
  CHECK(merger.report().reshape_flips > 100);
}

TEST_CASE("jagged boundaries with different vertex counts merge by arc length and by key pairs", "[merging]")
{
  using Mesh = pme_test::Polyhedron;
  // two spheres of different resolution, cut along two different zigzags
  const Triangle_soup fine = PME::make_uv_sphere(30, 48), coarse = PME::make_uv_sphere(22, 31);
  auto zig = [](const Eigen::Vector3d& c, double amp, double freq) {
    return c.z() - amp * std::sin(freq * std::atan2(c.y(), c.x()));
  };
  const Triangle_soup top = PME::select_faces(fine, [&](const Eigen::Vector3d& c) { return zig(c, 0.06, 7.0) > 0.0; });
  const Triangle_soup bottom = scaled(PME::select_faces(coarse, [&](const Eigen::Vector3d& c) { return zig(c, 0.04, 5.0) < 0.0; }), 1.2);
  const Mesh a = pme_test::make_mesh<Mesh>(top), b = pme_test::make_mesh<Mesh>(bottom);
  for(int variant = 0; variant < 2; ++variant)
  {
    PME::Merge_settings s;
    if(variant == 1)
    {
      // keys: the boundary vertices of A and B nearest to four directions
      s.correspondence = PME::Seam_correspondence::Key_pairs;
      const Point_matrix pa = PME::soup_points(top), pb = PME::soup_points(bottom);
      const std::vector<int> la = PME::choose_border(top.points.size(), top.triangles, -1, -1),
                             lb = PME::choose_border(bottom.points.size(), bottom.triangles, -1, -1);
      for(int q = 0; q < 4; ++q)
      {
        const Eigen::Vector2d d(std::cos(q * M_PI / 2 + 0.3), std::sin(q * M_PI / 2 + 0.3));
        auto nearest = [&](const Point_matrix& X, const std::vector<int>& L) {
          int best = L[0];
          for(int v : L)
            if(Eigen::Vector2d(X(v, 0), X(v, 1)).normalized().dot(d) >
               Eigen::Vector2d(X(best, 0), X(best, 1)).normalized().dot(d))
              best = v;
          return std::size_t(best);
        };
        s.key_pairs.emplace_back(nearest(pa, la), nearest(pb, lb));
      }
      std::swap(s.key_pairs[1], s.key_pairs[3]); // any order is accepted
    }
    Mesh out;
    const PME::Merge_report r = PME::merge_at_boundaries(a, b, out, PME::parameters::merge_settings(s));
    const Point_matrix X = pme_test::points_of(out);
    const std::vector<Triangle> F = triangles_of(out);
    INFO("variant " << variant);
    CHECK(r.boundary_a_vertices != r.boundary_b_vertices);
    CHECK(r.seam_vertices >= std::max(r.boundary_a_vertices, r.boundary_b_vertices));
    CHECK(r.seam_vertices <= r.boundary_a_vertices + r.boundary_b_vertices);
    const Topology t = topology(std::size_t(X.rows()), F);
    CHECK(t.manifold);
    CHECK(t.borders == 0);
    CHECK(r.flipped_faces == 0);
    std::size_t inward = 0;
    double worst = M_PI;
    for(const Triangle& f : F)
    {
      const Eigen::Vector3d p0 = X.row(f[0]), p1 = X.row(f[1]), p2 = X.row(f[2]);
      if((p1 - p0).cross(p2 - p0).dot(p0 + p1 + p2) <= 0.0) ++inward;
      worst = std::min(worst, min_angle(X, f));
    }
    CHECK(inward == 0);
    CHECK(worst > 0.5 * M_PI / 180.0);
    CHECK(X.rows() == Eigen::Index(top.points.size() + bottom.points.size() + r.centre_vertices) -
                        Eigen::Index(r.boundary_a_vertices + r.boundary_b_vertices - r.seam_vertices) -
                        Eigen::Index(r.collapsed_vertices));
  }
}

TEST_CASE("cylindrical mapping wraps a patch's boundary around a cylinder", "[merging]")
{
  using Mesh = pme_test::Surface_mesh;
  // the cylinder: radius 1, axis z, from z = -2 to 2, open at both ends
  Triangle_soup cyl;
  const int around = 64, along = 32;
  for(int i = 0; i <= along; ++i)
    for(int k = 0; k < around; ++k)
    {
      const double a = 2.0 * M_PI * k / around;
      cyl.points.emplace_back(std::cos(a), std::sin(a), -2.0 + 4.0 * i / along);
    }
  for(int i = 0; i < along; ++i)
    for(int k = 0; k < around; ++k)
    {
      const int p = i * around + k, q = i * around + (k + 1) % around;
      cyl.triangles.push_back({{p, q, q + around}});
      cyl.triangles.push_back({{p, q + around, p + around}});
    }
  // the patch: a dome over the disc of radius 0.6 in the plane x = 1.4, facing +x
  Triangle_soup dome = PME::select_faces(PME::make_uv_sphere(16, 32, 0.6), [](const Eigen::Vector3d& c) { return c.z() > 0; });
  for(Eigen::Vector3d& p : dome.points) p = Eigen::Vector3d(1.4 + p.z(), p.x(), p.y());
  const Mesh a = pme_test::make_mesh<Mesh>(dome), b = pme_test::make_mesh<Mesh>(cyl);
  PME::Merge_settings s;
  s.correspondence = PME::Seam_correspondence::Cylindrical_mapping;
  s.axis_point = Eigen::Vector3d::Zero();
  s.axis_direction = Eigen::Vector3d::UnitZ();
  PME::Poisson_merger<> merger(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
  const Point_matrix X = merger.compute();
  const Topology t = topology(std::size_t(X.rows()), merger.triangles());
  CHECK(t.manifold);
  CHECK(t.unused == merger.report().collapsed_vertices + merger.report().pockets_removed);
  CHECK(t.borders == 2); // the cylinder's two ends
  CHECK(merger.report().cut_faces > 0);
  CHECK(merger.report().flipped_faces == 0);
  // the seam is on the cylinder, and spans about the dome's width around it:
  // arc length preserved by the wrapping (1.2 wide: 1.2 rad of a unit cylinder)
  double lo = 1e9, hi = -1e9;
  for(std::size_t i = 0; i < merger.report().seam_vertices; ++i)
  {
    const Eigen::Vector3d p = X.row(Eigen::Index(i));
    CHECK(std::hypot(p.x(), p.y()) == Approx(1.0).epsilon(0.01));
    const double ang = std::atan2(p.y(), p.x());
    lo = std::min(lo, ang);
    hi = std::max(hi, ang);
  }
  CHECK(hi - lo == Approx(1.2).margin(0.15));
  // the dome's top stays above the cylinder, facing +x
  const Eigen::Vector3d apex = X.row(merger.merged_vertex(0, dome.points.size() - 1));
  CHECK(apex.x() > 1.3);
}

TEST_CASE("the chapter's dome wrapped onto a coarse cylinder: no seam face under 15 degrees", "[merging]")
{
  using Mesh = pme_test::Surface_mesh;
  // a dome of radius 0.6 facing +x onto an open cylinder of radius 1 as coarse as its rim (the chapter's figure)
  Triangle_soup dome = PME::select_faces(PME::make_uv_sphere(16, 24, 0.6), [](const Eigen::Vector3d& c) { return c.z() > 0.0; });
  for(Eigen::Vector3d& p : dome.points) p = Eigen::Vector3d(1.4 + p.z(), p.y(), -p.x());
  const Mesh a = pme_test::make_mesh<Mesh>(dome), b = pme_test::make_mesh<Mesh>(PME::make_open_tube(40, 16, 1.0, -1.2, 2.4, false));
  PME::Merge_settings s;
  s.correspondence = PME::Seam_correspondence::Cylindrical_mapping;
  PME::Merge_settings edges = s;
  edges.exact_cut = false;
  edges.seam_flip_rings = 0;
  edges.reshape_seam = false; // (reshaped after the solve: 24.5 degrees on B's side)
  PME::Poisson_merger<> exact(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
  PME::Poisson_merger<> old(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(edges));
  const Point_matrix X = exact.compute(), Y = old.compute();
  REQUIRE(exact.report().exact_cut);
  CHECK(exact.report().flipped_faces == 0);
  CHECK(topology(std::size_t(X.rows()), exact.triangles()).borders == 2);
  // measured: A's side 24.2, B's 15.4 degrees (cut along B's edges: 25.5 and
  // 15.4, A's side refined after that cut too; 10.6 before it was); a
  // crossing next to a landing, the base of a thin face of B, is merged into it
  const std::array<double, 2> now = seam_angles(exact, X), before = seam_angles(old, Y);
  CHECK(now[0] > 15.0 * M_PI / 180.0);
  CHECK(now[1] > 15.0 * M_PI / 180.0);
  CHECK(before[0] > 15.0 * M_PI / 180.0);
  CHECK(before[1] > 15.0 * M_PI / 180.0);
}

TEST_CASE("the class: weights 0 and 1 put the seam on A or B with one factorization; reversed B is reoriented",
          "[merging]")
{
  using Mesh = pme_test::Surface_mesh;
  const Triangle_soup sphere = PME::make_uv_sphere(16, 24);
  Triangle_soup low = scaled(PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() < 0; }), 1.5);
  for(Triangle& t : low.triangles) std::swap(t[1], t[2]); // inward normals
  const Mesh a = pme_test::make_mesh<Mesh>(PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0; }));
  const Mesh b = pme_test::make_mesh<Mesh>(low);
  PME::Poisson_merger<> merger(a, Mesh::null_halfedge(), b, Mesh::null_halfedge());
  CHECK(merger.report().reoriented_b);
  for(double w : {0.0, 1.0, 0.5})
  {
    merger.set_weight(w);
    const Point_matrix X = merger.compute();
    const double expect = 1.0 + 0.5 * w;
    for(std::size_t i = 0; i < merger.report().seam_vertices; ++i)
      CHECK(X.row(Eigen::Index(i)).norm() == Approx(expect).epsilon(1e-9));
    std::size_t inward = 0;
    for(const Triangle& f : merger.triangles())
    {
      const Eigen::Vector3d p0 = X.row(f[0]), p1 = X.row(f[1]), p2 = X.row(f[2]);
      if((p1 - p0).cross(p2 - p0).dot(p0 + p1 + p2) <= 0.0) ++inward;
    }
    CHECK(inward == 0);
  }
  CHECK(merger.report().factorizations == 1);
  // with reorientation off, the same input is an orientation mismatch
  PME::Merge_settings s;
  s.reorient = false;
  CHECK_THROWS_WITH((PME::Poisson_merger<>(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s))),
                    Catch::Contains("orientation mismatch"));
}

TEST_CASE("seam smoothing softens the crease between a tube and a plane", "[merging]")
{
  using Mesh = pme_test::Surface_mesh;
  const Mesh a = pme_test::make_mesh<Mesh>(open_capped_tube(24, 12, 0.5, 0.0, 1.5));
  const Mesh b = pme_test::make_mesh<Mesh>(bumpy_plane(32, 2.0, 0.0));
  auto crease = [](const PME::Poisson_merger<>& m, const Point_matrix& X) {
    // mean angle between the normals of the two faces at each seam edge
    std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> at;
    const std::size_t S = m.report().seam_vertices;
    for(const Triangle& t : m.triangles())
      for(int c = 0; c < 3; ++c)
      {
        const int u = t[c], v = t[(c + 1) % 3];
        if(std::size_t(u) < S && std::size_t(v) < S)
        {
          const Eigen::Vector3d p0 = X.row(t[0]), p1 = X.row(t[1]), p2 = X.row(t[2]);
          at[{std::min(u, v), std::max(u, v)}].push_back((p1 - p0).cross(p2 - p0).normalized());
        }
      }
    double sum = 0.0;
    int count = 0;
    for(const auto& e : at)
      if(e.second.size() == 2) { sum += std::acos(std::clamp(e.second[0].dot(e.second[1]), -1.0, 1.0)); ++count; }
    return count ? sum / count : 0.0;
  };
  PME::Merge_settings s;
  s.correspondence = PME::Seam_correspondence::Projection;
  PME::Poisson_merger<> sharp(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
  s.seam_smoothing_rings = 3;
  PME::Poisson_merger<> smooth(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
  const double before = crease(sharp, sharp.compute()), after = crease(smooth, smooth.compute());
  CHECK(smooth.report().smoothed_faces > 0);
  CHECK(before > 1.2);          // about 90 degrees
  CHECK(after < 0.4 * before); // measured 91 -> 22 degrees
}

TEMPLATE_TEST_CASE("bad merge input is refused, naming the culprit; the output stays as it was", "[merging]",
                   PME_TEST_MESH_TYPES)
{
  const Triangle_soup sphere = PME::make_uv_sphere(12, 16);
  const TestType closed = pme_test::make_mesh<TestType>(sphere);
  const TestType upper = pme_test::make_mesh<TestType>(PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0; }));
  const TestType lower = pme_test::make_mesh<TestType>(PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() < 0; }));
  const TestType band =
    pme_test::make_mesh<TestType>(PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return std::abs(c.z()) < 0.5; }));
  TestType out = pme_test::make_mesh<TestType>(PME::make_cube(1));
  const Point_matrix out_before = pme_test::points_of(out);
  auto fails = [&](auto&& call, const std::string& text) {
    CHECK_THROWS_WITH(call(), Catch::Contains(text));
    CHECK(pme_test::points_of(out) == out_before);
  };
  auto with = [&](const PME::Merge_settings& s) { return PME::parameters::merge_settings(s); };
  fails([&] { PME::merge_at_boundaries(closed, lower, out); }, "mesh A: the mesh has no border");
  fails([&] { PME::merge_at_boundaries(upper, closed, out); }, "mesh B: the mesh has no border");
  fails([&] { PME::merge_at_boundaries(band, lower, out); }, "mesh A: the mesh has 2 borders");
  {
    // a halfedge that is not on a border
    typename boost::graph_traits<TestType>::halfedge_descriptor h = *halfedges(upper).begin();
    while(CGAL::is_border_edge(h, upper)) h = next(h, upper);
    fails([&] { PME::merge_at_boundaries(upper, h, lower, boost::graph_traits<TestType>::null_halfedge(), out); },
          "is not on a border");
  }
  PME::Merge_settings s;
  s.weight = 1.5;
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); }, "weight must be in [0, 1]");
  s = PME::Merge_settings();
  s.weight = std::nan("");
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); }, "weight must be in [0, 1]");
  s = PME::Merge_settings();
  s.cut_snap = 0.7;
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); }, "cut_snap must be in [0, 0.5], got 0.7");
  s = PME::Merge_settings();
  s.correspondence = PME::Seam_correspondence::Key_pairs;
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); }, "without key pairs");
  // the public check (a tool's, before it reads a mesh) refuses the same, and the propagation's settings
  s = PME::Merge_settings();
  s.cut_snap = 0.7;
  CHECK_THROWS_WITH(PME::check_merge_settings(s), Catch::Contains("cut_snap must be in [0, 0.5]"));
  s = PME::Merge_settings();
  s.propagation.sigma_d = -1.0;
  CHECK_THROWS_WITH(PME::check_merge_settings(s), Catch::Contains("sigma_d"));
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); }, "sigma_d");
  CHECK_NOTHROW(PME::check_merge_settings(PME::Merge_settings()));
  s = PME::Merge_settings();
  s.correspondence = PME::Seam_correspondence::Key_pairs;
  // key pairs: not on the boundary, out of range, out of order, twice
  const std::vector<int> la = PME::choose_border(num_vertices(upper), triangles_of(upper), -1, -1),
                         lb = PME::choose_border(num_vertices(lower), triangles_of(lower), -1, -1);
  std::size_t interior = 0;
  while(std::find(la.begin(), la.end(), int(interior)) != la.end()) ++interior;
  s.key_pairs = {{interior, std::size_t(lb[0])}};
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); },
        "vertex " + std::to_string(interior) + " of mesh A is not on boundary A");
  s.key_pairs = {{std::size_t(la[0]), 100000}};
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); }, "vertex 100000 is not a vertex of mesh B");
  s.key_pairs = {{std::size_t(la[0]), std::size_t(lb[0])}, {std::size_t(la[4]), std::size_t(lb[8])},
                 {std::size_t(la[8]), std::size_t(lb[4])}, {std::size_t(la[12]), std::size_t(lb[12])}};
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); }, "key pairs out of order");
  s.key_pairs = {{std::size_t(la[0]), std::size_t(lb[0])}, {std::size_t(la[4]), std::size_t(lb[0])}};
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); }, "of mesh B is in two pairs");
  // projection that misses, zero direction
  s = PME::Merge_settings();
  s.correspondence = PME::Seam_correspondence::Projection;
  s.direction = Eigen::Vector3d::Zero();
  fails([&] { PME::merge_at_boundaries(upper, lower, out, with(s)); }, "projection direction must be finite and non-zero");
  {
    Triangle_soup far = PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0; });
    for(Eigen::Vector3d& p : far.points) p += Eigen::Vector3d(10.0, 0.0, 0.0);
    const TestType shifted = pme_test::make_mesh<TestType>(far);
    s.direction = Eigen::Vector3d(0.0, 0.0, -1.0);
    fails([&] { PME::merge_at_boundaries(shifted, lower, out, with(s)); }, "of mesh A misses mesh B");
  }
  // a quad face, a non-finite vertex, a second component
  {
    TestType quad;
    auto v0 = add_vertex(quad), v1 = add_vertex(quad), v2 = add_vertex(quad), v3 = add_vertex(quad);
    put(get(CGAL::vertex_point, quad), v0, pme_test::Point(0, 0, 0));
    put(get(CGAL::vertex_point, quad), v1, pme_test::Point(1, 0, 0));
    put(get(CGAL::vertex_point, quad), v2, pme_test::Point(1, 1, 0));
    put(get(CGAL::vertex_point, quad), v3, pme_test::Point(0, 1, 0));
    CGAL::Euler::add_face(std::vector<decltype(v0)>{v0, v1, v2, v3}, quad);
    fails([&] { PME::merge_at_boundaries(quad, lower, out); }, "mesh A: face 0 has 4");
  }
  {
    Triangle_soup bad = PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() < 0; });
    bad.points[3].x() = std::nan("");
    const TestType nan_mesh = pme_test::make_mesh<TestType>(bad);
    fails([&] { PME::merge_at_boundaries(upper, nan_mesh, out); }, "mesh B: vertex 3 has a non-finite coordinate");
  }
  // Coordinates whose squares overflow (the single triangles of a hostile
  // user: this crashed before the range check), and two single triangles,
  // which leave nothing once stitched.
  {
    Triangle_soup t1, t2;
    t1.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    t1.triangles = {{{0, 1, 2}}};
    t2 = t1;
    for(Eigen::Vector3d& p : t2.points) p = 1e300 * p + Eigen::Vector3d(0, 0, 1e300);
    const TestType small = pme_test::make_mesh<TestType>(t1), huge = pme_test::make_mesh<TestType>(t2);
    fails([&] { PME::merge_at_boundaries(small, huge, out); }, "beyond the supported magnitude 1e70");
    for(Eigen::Vector3d& p : t2.points) p = 1e-300 * p + Eigen::Vector3d(0, 0, 1);
    const TestType lifted = pme_test::make_mesh<TestType>(t2);
    fails([&] { PME::merge_at_boundaries(small, lifted, out); }, "nothing to merge");
  }
  {
    Triangle_soup two = PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0; });
    const std::size_t base = two.points.size();
    two.points.emplace_back(5, 0, 0);
    two.points.emplace_back(6, 0, 0);
    two.points.emplace_back(5, 1, 0);
    two.points.emplace_back(5, 0, 1);
    const int b0 = int(base);
    two.triangles.push_back({{b0, b0 + 2, b0 + 1}});
    two.triangles.push_back({{b0, b0 + 1, b0 + 3}});
    two.triangles.push_back({{b0, b0 + 3, b0 + 2}});
    two.triangles.push_back({{b0 + 1, b0 + 2, b0 + 3}});
    const TestType with_extra = pme_test::make_mesh<TestType>(two);
    fails([&] { PME::merge_at_boundaries(with_extra, lower, out); },
          "mesh A: vertex " + std::to_string(base) + " is not connected to the chosen border");
  }
}

// ---- the mesh states CGAL users have: removed, not collected elements ----

namespace {

using SM = pme_test::Surface_mesh;

// The soup as a Surface_mesh whose first vertices and faces are garbage: a
// separate triangle and a fan added before the soup, then removed and not
// collected. Its live elements, in index order, are the soup's.
SM mesh_with_garbage(const Triangle_soup& s)
{
  SM m;
  std::vector<SM::Vertex_index> junk;
  for(int k = 0; k < 5; ++k) junk.push_back(m.add_vertex(pme_test::Point(10.0 + k, 0.0, k % 2)));
  std::vector<SM::Face_index> junk_faces{m.add_face(junk[0], junk[1], junk[2]), m.add_face(junk[2], junk[1], junk[3])};
  std::vector<SM::Vertex_index> vs;
  for(const Eigen::Vector3d& p : s.points) vs.push_back(m.add_vertex(pme_test::Point(p.x(), p.y(), p.z())));
  for(const Triangle& t : s.triangles) m.add_face(vs[std::size_t(t[0])], vs[std::size_t(t[1])], vs[std::size_t(t[2])]);
  for(SM::Face_index f : junk_faces) CGAL::Euler::remove_face(m.halfedge(f), m);
  for(SM::Vertex_index v : junk)
    if(!m.is_removed(v)) m.remove_vertex(v);
  REQUIRE(m.has_garbage());
  REQUIRE(m.number_of_vertices() == s.points.size());
  REQUIRE(m.num_vertices() > s.points.size()); // the slots of the removed ones are still there
  return m;
}

Point_matrix live_points(const SM& m) { return PME::read_indexed_mesh(m).points; }

} // namespace

TEST_CASE("a Surface_mesh with removed, not collected elements gives the collected mesh's result",
          "[mesh states][deformation][denoising][merging]")
{
  const Triangle_soup bar = PME::make_square_bar(3, 12, 1.0, 4.0);
  const SM clean = pme_test::make_mesh<SM>(bar);
  const SM dirty = mesh_with_garbage(bar);
  const PME::Indexed_shape a = PME::read_indexed_mesh(clean), b = PME::read_indexed_mesh(dirty);
  REQUIRE(a.triangles == b.triangles);
  REQUIRE(pme_test::max_row_distance(a.points, b.points) == 0.0);
  const double tol = 1e-9 * pme_test::bbox_diagonal(a.points);

  SECTION("deformation, and descriptors map to the collected numbering")
  {
    auto run = [&](SM m) {
      PME::Poisson_deformation<SM> d(m);
      std::vector<SM::Vertex_index> bottom, top;
      const Point_matrix X = d.original_points();
      for(std::size_t i = 0; i < std::size_t(X.rows()); ++i)
      {
        if(X(Eigen::Index(i), 2) < 1e-9) bottom.push_back(d.vertex(i));
        if(X(Eigen::Index(i), 2) > 4.0 - 1e-9) top.push_back(d.vertex(i));
        CHECK(d.index(d.vertex(i)) == i);
      }
      d.add_fixed(bottom);
      const auto h = d.add_editable(top);
      d.rotate(h, Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d(0.5, 0.5, 4.0));
      const PME::Deformation_report& r = d.write();
      CHECK(r.solves == 2 + r.refinement_iterations);
      return live_points(m);
    };
    const Point_matrix Xc = run(clean), Xd = run(dirty);
    CHECK(pme_test::max_row_distance(Xc, Xd) <= tol);
    CHECK(pme_test::max_row_distance(Xc, a.points) > 0.1); // it did deform
  }
  SECTION("denoising")
  {
    SM c = pme_test::make_mesh<SM>(PME::with_gaussian_noise(bar, 0.02, 7)), d = mesh_with_garbage(PME::with_gaussian_noise(bar, 0.02, 7));
    PME::denoise_by_normals(c);
    PME::denoise_by_normals(d);
    CHECK(pme_test::max_row_distance(live_points(c), live_points(d)) <= tol);
  }
  SECTION("merging, with the garbage in either input")
  {
    const Triangle_soup upper = PME::select_faces(PME::make_uv_sphere(10, 16), [](const Eigen::Vector3d& c) { return c.z() > 0.0; });
    const Triangle_soup lower = scaled(PME::select_faces(PME::make_uv_sphere(10, 16), [](const Eigen::Vector3d& c) { return c.z() < 0.0; }), 1.3);
    SM out_clean, out_dirty;
    PME::merge_at_boundaries(pme_test::make_mesh<SM>(upper), pme_test::make_mesh<SM>(lower), out_clean);
    PME::merge_at_boundaries(mesh_with_garbage(upper), mesh_with_garbage(lower), out_dirty);
    REQUIRE(out_clean.number_of_vertices() == out_dirty.number_of_vertices());
    CHECK(pme_test::max_row_distance(live_points(out_clean), live_points(out_dirty)) <= 1e-9 * 3.0);
  }
  SECTION("a descriptor of a removed vertex is refused by name")
  {
    SM m = mesh_with_garbage(bar);
    PME::Poisson_deformation<SM> d(m);
    const std::vector<SM::Vertex_index> removed{SM::Vertex_index(0)};
    CHECK_THROWS_WITH(d.add_fixed(removed), Catch::Contains("not a vertex of the mesh"));
  }
}

TEST_CASE("CGAL's form: (mesh, np) with the settings as a named parameter equals the settings form",
          "[named parameters][deformation][denoising][merging]")
{
  const Triangle_soup bar = PME::make_square_bar(3, 10, 1.0, 3.0);
  SECTION("deformation: the settings alone, and chained with CGAL's tags")
  {
    PME::Deformation_settings s;
    s.mode = PME::Editing_mode::Naive;
    SM a = pme_test::make_mesh<SM>(bar), b = a;
    auto run = [&](PME::Poisson_deformation<SM>& d) {
      std::vector<SM::Vertex_index> top;
      for(Eigen::Index i = 0; i < d.original_points().rows(); ++i)
        if(d.original_points()(i, 2) > 3.0 - 1e-9) top.push_back(d.vertex(std::size_t(i)));
      const auto h = d.add_editable(top);
      d.translate(h, Eigen::Vector3d(0.5, 0.0, 0.0));
      return d.compute();
    };
    PME::Poisson_deformation<SM> by_settings(a, PME::parameters::deformation_settings(s));
    PME::Poisson_deformation<SM> by_np(b, PME::parameters::deformation_settings(s, CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, b))));
    CHECK(by_np.settings().mode == PME::Editing_mode::Naive);
    CHECK(pme_test::max_row_distance(run(by_settings), run(by_np)) == 0.0);
  }
  SECTION("the normal filter, on a region given by descriptors of a mesh with removed faces")
  {
    PME::Normal_filter_settings s;
    s.iterations = 2;
    const SM clean = pme_test::make_mesh<SM>(PME::with_gaussian_noise(bar, 0.02, 3));
    const SM dirty = mesh_with_garbage(PME::with_gaussian_noise(bar, 0.02, 3));
    std::vector<SM::Face_index> rc, rd;
    for(SM::Face_index f : faces(clean)) if(rc.size() < 40) rc.push_back(f);
    for(SM::Face_index f : faces(dirty)) if(rd.size() < 40) rd.push_back(f);
    const PME::Normal_driven_filter<SM> a(rc, clean, PME::parameters::filter_settings(s)),
      b(rd, dirty, PME::parameters::filter_settings(s));
    CHECK(b.report().iterations == 2);
    const Point_matrix Xa = a.compute(), Xb = b.compute();
    CHECK(pme_test::max_row_distance(Xa, Xb) <= 1e-9);
    CHECK(pme_test::max_row_distance(Xa, live_points(clean)) > 0.0);
  }
  SECTION("merging: a pack per mesh, the settings in the first")
  {
    const Triangle_soup upper = PME::select_faces(PME::make_uv_sphere(8, 12), [](const Eigen::Vector3d& c) { return c.z() > 0.0; });
    const Triangle_soup lower = scaled(PME::select_faces(PME::make_uv_sphere(8, 12), [](const Eigen::Vector3d& c) { return c.z() < 0.0; }), 1.2);
    const SM a = pme_test::make_mesh<SM>(upper), b = pme_test::make_mesh<SM>(lower);
    PME::Merge_settings s;
    s.weight = 0.25;
    SM o1, o2;
    PME::merge_at_boundaries(a, b, o1, PME::parameters::merge_settings(s), CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, b)));
    const auto none = boost::graph_traits<SM>::null_halfedge();
    PME::Poisson_merger<> m(a, none, b, none, PME::parameters::merge_settings(s));
    CHECK(m.weight() == 0.25);
    m.write(o2);
    REQUIRE(o1.number_of_vertices() == o2.number_of_vertices());
    CHECK(pme_test::max_row_distance(live_points(o1), live_points(o2)) == 0.0);
    // The output's own maps: a point map of the output mesh itself, in
    // write() and in the one-call function (a segfault when the result
    // was built in a temporary and moved in), into a mesh that was not
    // empty (emptied with its maps kept).
    using P = SM::Point;
    for(int one_call = 0; one_call < 2; ++one_call)
    {
      SM o3 = a;
      auto other = o3.add_property_map<SM::Vertex_index, P>("v:other", P(9, 9, 9)).first;
      if(one_call)
        PME::merge_at_boundaries(a, b, o3, PME::parameters::merge_settings(s), CGAL::parameters::default_values(),
                                 CGAL::parameters::vertex_point_map(other));
      else
        m.write(o3, CGAL::parameters::vertex_point_map(other));
      REQUIRE(o3.number_of_vertices() == o2.number_of_vertices());
      REQUIRE(o3.property_map<SM::Vertex_index, P>("v:other").second);
      double d = 0.0;
      for(SM::Vertex_index v : o2.vertices())
        d = std::max(d, std::sqrt(CGAL::squared_distance(other[SM::Vertex_index(v.idx())], o2.point(v))));
      CHECK(d == 0.0);
    }
  }
}

} // namespace pme_test_merging
