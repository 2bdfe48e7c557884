// Deformation by generalized boundary conditions (Yu et al. 2004, 3.3 and
// 4.1): constraints met, rigid edits reproduced, the bar twist and bend
// against naive Poisson editing, the defining property of every weighting
// scheme and strength field, caching, bad input, and multiresolution
// editing on a mesh pyramid.
#include "test_support.h"

#include <Poisson_mesh_editing/IO/deformation_files.h>
#include <Poisson_mesh_editing/Mesh_pyramid.h>
#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/mesh_checks.h>
#include <Poisson_mesh_editing/shape_generators.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/topology.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <random>
#include <cmath>
#include <vector>

// In its own namespace: the tests are compiled as unity batches (test/CMakeLists.txt).
namespace pme_test_deformation {

namespace PME = Poisson_mesh_editing;
using PME::Point_matrix;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

template <class Mesh>
using Deformation = PME::Poisson_deformation<Mesh>;

template <class Mesh, class Traits>
std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>
descriptors(const PME::Poisson_deformation<Mesh, Traits>& d, const std::vector<int>& ids)
{
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> out;
  for(int i : ids) out.push_back(d.vertex(std::size_t(i)));
  return out;
}

// A square bar along z, n_side segments per side, n_along rings.
struct Bar
{
  int n_side, n_along, ring;
  double width, length;
  PME::Triangle_soup soup;
  Bar(int ns, int na, double w, double l)
    : n_side(ns), n_along(na), ring(4 * ns), width(w), length(l), soup(PME::make_square_bar(ns, na, w, l)) {}
  int bottom_centre() const { return (n_along + 1) * ring; }
  int top_centre() const { return bottom_centre() + 1; }
  std::vector<int> ring_vertices(int r) const
  {
    std::vector<int> v;
    for(int k = 0; k < ring; ++k) v.push_back(r * ring + k);
    return v;
  }
  std::vector<int> bottom() const { auto v = ring_vertices(0); v.push_back(bottom_centre()); return v; }
  std::vector<int> top() const { auto v = ring_vertices(n_along); v.push_back(top_centre()); return v; }
  // The vertices at heights z <= below or z >= above (to 1e-9).
  std::vector<int> at_height(double below, double above) const
  {
    std::vector<int> v;
    for(std::size_t i = 0; i < soup.points.size(); ++i)
    {
      const double z = soup.points[i].z();
      if(z <= below + 1e-9 || z >= above - 1e-9) v.push_back(int(i));
    }
    return v;
  }
};

// The area of the polygon through one ring of X (vector area).
double ring_area(const Point_matrix& X, const Bar& bar, int r)
{
  Vector3d a = Vector3d::Zero();
  for(int k = 0; k < bar.ring; ++k)
    a += Vector3d(X.row(r * bar.ring + k)).cross(Vector3d(X.row(r * bar.ring + (k + 1) % bar.ring)));
  return 0.5 * a.norm();
}

Eigen::Matrix4d similarity(const Matrix3d& R, double s, const Vector3d& t)
{
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = s * R;
  T.topRightCorner<3, 1>() = t;
  return T;
}

double angle_between(const Quaterniond& a, const Quaterniond& b) { return a.angularDistance(b); }

// The usual set-up: the bar's bottom (ring and centre) fixed, its top
// editable; returns the top's handle.
template <class Mesh, class Traits>
std::size_t fix_bottom_grab_top(PME::Poisson_deformation<Mesh, Traits>& d, const Bar& bar)
{
  d.add_fixed(descriptors(d, bar.bottom()));
  return d.add_editable(descriptors(d, bar.top()));
}

} // namespace

TEMPLATE_TEST_CASE("no edit returns the mesh; constrained vertices end at their targets; fixed ones stay",
                   "[deformation]", PME_TEST_MESH_TYPES)
{
  const Bar bar(4, 12, 1.0, 3.0);
  TestType mesh = pme_test::make_mesh<TestType>(bar.soup);
  Deformation<TestType> d(mesh);
  const Point_matrix X0 = d.original_points();
  const double diag = PME::bounding_box_diagonal(X0);
  const auto fixed = d.add_fixed(descriptors(d, bar.bottom()));
  const auto handle = d.add_editable(descriptors(d, bar.top()));
  CHECK(PME::max_vertex_distance(d.compute(), X0) < 1e-9 * diag);

  d.translate(handle, Vector3d(0.3, -0.2, 0.5));
  d.rotate(handle, Eigen::AngleAxisd(0.7, Vector3d(1, 1, 0).normalized()).toRotationMatrix(), Vector3d(0, 0, 3));
  const PME::Deformation_report& report = d.write();
  // The propagated solve, naive editing's (a candidate start), then one per refinement iteration.
  CHECK(report.solves == 2 + report.refinement_iterations);
  CHECK(report.conditions == 2);
  CHECK(report.constrained_vertices == d.size(handle) + d.size(fixed));
  const Point_matrix X = pme_test::points_of(mesh);
  for(std::size_t k = 0; k < d.size(handle); ++k)
    CHECK((Vector3d(X.row(Eigen::Index(d.vertex_index(handle, k)))) - d.position(handle, k)).norm() <=
          pme_test::exact_tolerance<TestType>() * diag);
  for(std::size_t k = 0; k < d.size(fixed); ++k)
  {
    const Eigen::Index i = Eigen::Index(d.vertex_index(fixed, k));
    CHECK((X.row(i) - X0.row(i)).norm() <= 1e-12 * diag);
  }
  CHECK(PME::max_vertex_distance(X, X0) > 0.1);
  d.restore_original();
  CHECK(PME::max_vertex_distance(pme_test::points_of(mesh), X0) == 0.0);
}

TEMPLATE_TEST_CASE("a rigid or similarity edit of a lone condition moves the whole mesh rigidly", "[deformation]",
                   PME_TEST_MESH_TYPES)
{
  const PME::Triangle_soup s = PME::make_uv_sphere(12, 16, 1.0);
  TestType mesh = pme_test::make_mesh<TestType>(s);
  Deformation<TestType> d(mesh);
  const Point_matrix X0 = d.original_points();
  // One ring of the sphere (vertices 1 .. 16 are the first latitude ring).
  std::vector<int> ring;
  for(int k = 1; k <= 16; ++k) ring.push_back(k);
  const auto c = d.add_editable(descriptors(d, ring), PME::Condition_shape::Closed_curve);
  const Matrix3d R = Eigen::AngleAxisd(1.1, Vector3d(0.2, -1, 0.4).normalized()).toRotationMatrix();
  const Vector3d t(0.5, 1.5, -2.0);
  for(double scale : {1.0, 1.7})
  {
    d.reset(c);
    d.transform(c, similarity(R, scale, t));
    const Point_matrix X = d.compute();
    Point_matrix expected = X0;
    for(Eigen::Index i = 0; i < X0.rows(); ++i) expected.row(i) = (scale * R * Vector3d(X0.row(i)) + t).transpose();
    INFO("scale " << scale);
    CHECK(PME::max_vertex_distance(X, expected) < 1e-9);
  }
}

TEMPLATE_TEST_CASE("bar twist and bend: cross-sections keep their area, less distortion than naive Poisson",
                   "[deformation]", PME_TEST_MESH_TYPES)
{
  // A bar eight times as long as it is wide. Rotations alone cannot express
  // the shear of a twist (a side edge becomes a helix, longer than the
  // rotated edge), so the solve trades a little cross-section for it: 3.6%
  // here, 7.6% on a bar five times as long as wide (doc/deformation.md).
  const Bar bar(6, 48, 1.0, 8.0);
  TestType mesh = pme_test::make_mesh<TestType>(bar.soup);
  const std::vector<PME::Triangle>& F = bar.soup.triangles;

  for(int bend = 0; bend < 2; ++bend)
  {
    Point_matrix result[2];
    for(int naive = 0; naive < 2; ++naive)
    {
      PME::Deformation_settings settings;
      settings.mode = naive ? PME::Editing_mode::Naive : PME::Editing_mode::Propagated;
      Deformation<TestType> d(mesh, PME::parameters::deformation_settings(settings));
      const auto top = fix_bottom_grab_top(d, bar);
      const Vector3d centre(0, 0, bar.length);
      if(!bend)
        d.rotate(top, Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix(), centre);
      else
      {
        // A quarter bend of a bar of this length: the top centre moves to (rho, 0, rho).
        const double rho = bar.length / (M_PI / 2);
        d.rotate(top, Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix(), centre);
        d.translate(top, Vector3d(rho, 0, rho) - centre);
      }
      result[naive] = d.compute();
      CHECK(d.report().factorizations == 1);
      CHECK(d.report().unconstrained_components.empty());
    }
    const Point_matrix X0 = PME::soup_points(bar.soup);
    const PME::Distortion ours = PME::deformation_distortion(X0, result[0], F);
    const PME::Distortion naive = PME::deformation_distortion(X0, result[1], F);
    double worst = 0.0;
    for(int r = 1; r < bar.n_along; ++r)
      worst = std::max(worst, std::abs(ring_area(result[0], bar, r) / ring_area(X0, bar, r) - 1.0));
    INFO((bend ? "bend" : "twist") << ": distortion ours " << ours.mean << " naive " << naive.mean
                                   << "; worst cross-section area change " << worst);
    CHECK(worst < 0.05);
    CHECK(ours.mean < naive.mean);
    // No face turned against the analytic twist or bend of the bar.
    const Point_matrix exact = PME::soup_points(bend ? PME::bent_copy(bar.soup, M_PI / 2, bar.length)
                                                     : PME::twisted_copy(bar.soup, M_PI / 2, bar.length));
    CHECK(PME::count_flipped_faces(result[0], F, PME::face_normals(exact, F)) == 0);
  }
}

TEST_CASE("Nearest copies the nearest constrained vertex's change; Uniform gives every vertex the mean",
          "[deformation][weighting]")
{
  using Mesh = pme_test::Surface_mesh;
  const PME::Triangle_soup grid = PME::make_grid(20, 20, 1.0, 1.0);
  Mesh mesh = pme_test::make_mesh<Mesh>(grid);
  // The curve: the bottom row of the grid (vertices 0 .. 20), open.
  std::vector<int> row;
  for(int k = 0; k <= 20; ++k) row.push_back(k);
  for(PME::Weighting_scheme w : {PME::Weighting_scheme::Nearest, PME::Weighting_scheme::Uniform})
  {
    Deformation<Mesh> d(mesh);
    PME::Propagation_settings p;
    p.weighting = w;
    const auto c = d.add_editable(descriptors(d, row), PME::Condition_shape::Open_curve, p);
    d.rotate_normals_about_tangents(c, 1.0, [](double u) { return u; });  // 0 .. 1 radian along the curve
    d.compute();
    const std::vector<Quaterniond>& q = d.vertex_rotations();
    if(w == PME::Weighting_scheme::Nearest)
    {
      // Independent check: distances from each curve vertex.
      PME::Vertex_distances dist(d.original_points(), d.triangles());
      std::vector<std::vector<double>> to(row.size());
      for(std::size_t k = 0; k < row.size(); ++k) to[k] = dist.from({row[k]});
      std::size_t checked = 0;
      for(std::size_t v = 21; v < q.size(); ++v)
      {
        std::size_t best = 0, second = 1;
        for(std::size_t k = 1; k < row.size(); ++k)
          if(to[k][v] < to[best][v]) { second = best; best = k; }
          else if(k != best && to[k][v] < to[second][v]) second = k;
        if(to[second][v] - to[best][v] < 1e-9) continue;  // a tie: either is right
        ++checked;
        CHECK(angle_between(q[v], q[std::size_t(row[best])]) < 1e-12);
      }
      CHECK(checked > 200);
    }
    else
    {
      std::vector<Quaterniond> own;
      for(int k : row) own.push_back(q[std::size_t(k)]);
      const Quaterniond mean = PME::weighted_quaternion_average(own, std::vector<double>(own.size(), 1.0));
      for(std::size_t v = 21; v < q.size(); ++v) CHECK(angle_between(q[v], mean) < 1e-9);
    }
  }
}

TEST_CASE("Vertex_distances: a shortest path is an edge path as long as the distance", "[deformation][distances]")
{
  PME::Triangle_soup a = PME::make_grid(20, 20, 1.0, 1.0), b = PME::make_grid(3, 3, 1.0, 1.0);
  for(Eigen::Vector3d& p : a.points) p.z() = 0.1 * std::sin(5.0 * p.x()) * std::cos(3.0 * p.y());
  // Two components: the bumpy grid, and a small flat one beside it.
  const int na = int(a.points.size());
  for(const Eigen::Vector3d& p : b.points) a.points.push_back(p + Eigen::Vector3d(3.0, 0.0, 0.0));
  for(PME::Triangle t : b.triangles) a.triangles.push_back({t[0] + na, t[1] + na, t[2] + na});
  const PME::Point_matrix X = PME::soup_points(a);
  const PME::Vertex_distances dist(X, a.triangles);
  const std::vector<std::vector<int>> ring = PME::vertex_rings(std::size_t(X.rows()), a.triangles);
  for(int from : {0, 37, 220})
  {
    const std::vector<double> d = dist.from({from});
    for(int to : {0, 5, 199, 440})
    {
      const std::vector<int> path = dist.shortest_path(from, to);
      REQUIRE(!path.empty());
      CHECK(path.front() == from);
      CHECK(path.back() == to);
      double length = 0.0;
      for(std::size_t k = 0; k + 1 < path.size(); ++k)
      {
        const std::vector<int>& r = ring[std::size_t(path[k])];
        CHECK(std::binary_search(r.begin(), r.end(), path[k + 1]));  // an edge
        length += (X.row(path[k]) - X.row(path[k + 1])).norm();
      }
      CHECK(length == Approx(d[std::size_t(to)]).margin(1e-12));
    }
  }
  CHECK(dist.shortest_path(0, na + 1).empty());  // another component
  CHECK_THROWS_AS(dist.shortest_path(0, int(X.rows())), PME::Invalid_input);
}

TEST_CASE("Linear and Gaussian weights follow their formulas; a narrow Gaussian tends to Nearest",
          "[deformation][weighting]")
{
  using Mesh = pme_test::Surface_mesh;
  Mesh mesh = pme_test::make_mesh<Mesh>(PME::make_grid(16, 16, 1.0, 1.0));
  std::vector<int> row;
  for(int k = 0; k <= 16; ++k) row.push_back(k);
  for(double sigma : {0.0, 0.15, 1e-4})
  {
    Deformation<Mesh> d(mesh);
    PME::Propagation_settings p;
    p.weighting = sigma == 0.0 ? PME::Weighting_scheme::Linear : PME::Weighting_scheme::Gaussian;
    p.sigma_d = sigma;
    const auto c = d.add_editable(descriptors(d, row), PME::Condition_shape::Open_curve, p);
    d.rotate_normals_about_tangents(c, 1.2, [](double u) { return std::cos(M_PI * u); });
    d.compute();
    const std::vector<Quaterniond>& q = d.vertex_rotations();
    PME::Vertex_distances dist(d.original_points(), d.triangles());
    std::vector<std::vector<double>> to(row.size());
    for(std::size_t k = 0; k < row.size(); ++k) to[k] = dist.from({row[k]});
    const std::vector<double>& dmin = d.distance(c);
    double worst = 0.0;
    for(std::size_t v = 17; v < q.size(); v += 7)
    {
      std::vector<Quaterniond> qs;
      std::vector<double> w;
      for(std::size_t k = 0; k < row.size(); ++k)
      {
        qs.push_back(q[std::size_t(row[k])]);
        const double x = to[k][v];
        w.push_back(sigma == 0.0 ? 1.0 / x : std::exp(-(x - dmin[v]) * (x - dmin[v]) / (2 * sigma * sigma)));
      }
      worst = std::max(worst, angle_between(q[v], PME::geodesic_quaternion_average(qs, w))); // the default averaging
    }
    INFO("sigma " << sigma);
    CHECK(worst < 1e-5);  // weights are stored in single precision
  }
}

TEST_CASE("strength fields: their profiles, zero beyond the radius, and the blend of two conditions",
          "[deformation][strength]")
{
  using Mesh = pme_test::Surface_mesh;
  const Bar bar(3, 30, 1.0, 6.0);
  Mesh mesh = pme_test::make_mesh<Mesh>(bar.soup);
  const double r = 3.0;
  for(PME::Strength_field f : {PME::Strength_field::Constant, PME::Strength_field::Linear, PME::Strength_field::Cosine})
  {
    Deformation<Mesh> d(mesh);
    PME::Propagation_settings p;
    p.strength = f;
    p.influence_radius = r;
    const auto c = d.add_editable(descriptors(d, bar.bottom()), PME::Condition_shape::Region, p);
    const std::vector<double>& s = d.strength(c);
    const std::vector<double>& x = d.distance(c);
    std::size_t beyond = 0;
    for(std::size_t v = 0; v < s.size(); ++v)
    {
      const double expected = x[v] > r ? 0.0
                              : f == PME::Strength_field::Constant ? 1.0
                              : f == PME::Strength_field::Linear   ? 1.0 - x[v] / r
                                                                   : 0.5 * (1.0 + std::cos(M_PI * x[v] / r));
      CHECK(s[v] == Approx(expected).margin(1e-12));
      if(x[v] > r) ++beyond;
    }
    CHECK(beyond > 100);
    // Beyond the radius a lone condition has no influence: identity maps.
    d.rotate(c, Eigen::AngleAxisd(0.5, Vector3d::UnitX()).toRotationMatrix(), Vector3d::Zero());
    d.compute();
    for(std::size_t v = 0; v < s.size(); ++v)
      if(x[v] > r) CHECK(angle_between(d.vertex_rotations()[v], Quaterniond::Identity()) == 0.0);
      else if(s[v] > 0.0) CHECK(angle_between(d.vertex_rotations()[v], d.vertex_rotations()[0]) < 1e-12);
  }

  // Two conditions: a fixed bottom and a top turned by 1 radian and scaled by
  // 2, linear strengths over the whole bar: where both strengths are equal a
  // vertex gets half the turn and the geometric mean scale sqrt(2).
  for(PME::Quaternion_averaging avg : {PME::Quaternion_averaging::Order_independent,
                                       PME::Quaternion_averaging::Sequential_slerp})
  {
    PME::Deformation_settings settings;
    settings.averaging = avg;
    Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(settings));
    const auto bottom = d.add_fixed(descriptors(d, bar.bottom()));
    const auto top = d.add_editable(descriptors(d, bar.top()));
    d.rotate(top, Eigen::AngleAxisd(1.0, Vector3d::UnitZ()).toRotationMatrix(), Vector3d(0, 0, bar.length));
    d.scale(top, 2.0, Vector3d(0, 0, bar.length));
    d.compute();
    const std::vector<double>& sb = d.strength(bottom);
    const std::vector<double>& st = d.strength(top);
    std::size_t checked = 0;
    for(std::size_t v = 0; v < sb.size(); ++v)
    {
      if(std::abs(sb[v] - st[v]) > 1e-9 || sb[v] == 0.0) continue;
      ++checked;
      CHECK(angle_between(d.vertex_rotations()[v], Quaterniond::Identity()) == Approx(0.5).margin(1e-9));
      CHECK(d.vertex_scales()[v] == Approx(std::sqrt(2.0)).margin(1e-9));
    }
    CHECK(checked >= std::size_t(bar.ring));  // the middle ring
  }

  // The default, inverse-distance strength: min(1, e / d), no radius; with
  // the geodesic average, between a fixed bottom and a top turned by 1.2
  // radians and scaled by 2 every free vertex turns by its share of the
  // strengths (its distance to the bottom over the sum of both distances,
  // away from the conditions' first ring), and scales geometrically so.
  {
    Deformation<Mesh> d(mesh);
    const auto bottom = d.add_fixed(descriptors(d, bar.bottom()));
    const auto top = d.add_editable(descriptors(d, bar.top()));
    CHECK(d.settings().averaging == PME::Quaternion_averaging::Geodesic);
    d.rotate(top, Eigen::AngleAxisd(1.2, Vector3d::UnitZ()).toRotationMatrix(), Vector3d(0, 0, bar.length));
    d.scale(top, 2.0, Vector3d(0, 0, bar.length));
    d.compute();
    const double e = PME::mean_edge_length(d.original_points(), d.triangles());
    const std::vector<double>& sb = d.strength(bottom);
    const std::vector<double>& st = d.strength(top);
    const std::vector<double>& xb = d.distance(bottom);
    const std::vector<double>& xt = d.distance(top);
    std::size_t checked = 0;
    double worst_share = 0.0;
    for(std::size_t v = 0; v < sb.size(); ++v)
    {
      CHECK(sb[v] == Approx(xb[v] == 0.0 ? 1.0 : std::min(1.0, e / xb[v])).margin(1e-12));
      if(xb[v] < e || xt[v] < e) continue;
      ++checked;
      const double share = st[v] / (sb[v] + st[v]);
      worst_share = std::max(worst_share, std::abs(share - xb[v] / (xb[v] + xt[v])));
      CHECK(angle_between(d.vertex_rotations()[v], Quaterniond::Identity()) == Approx(1.2 * share).margin(1e-9));
      CHECK(d.vertex_scales()[v] == Approx(std::pow(2.0, share)).margin(1e-9));
    }
    CHECK(worst_share < 1e-12);
    CHECK(checked > 25 * std::size_t(bar.ring));
  }
}

TEST_CASE("naive Poisson editing keeps the original gradients", "[deformation]")
{
  using Mesh = pme_test::Surface_mesh;
  const Bar bar(4, 20, 1.0, 4.0);
  Mesh mesh = pme_test::make_mesh<Mesh>(bar.soup);
  PME::Deformation_settings settings;
  settings.mode = PME::Editing_mode::Naive;
  Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(settings));
  const auto top = fix_bottom_grab_top(d, bar);
  d.translate(top, Vector3d(0, 0, 1.0));
  const Point_matrix X = d.compute();
  for(const Quaterniond& q : d.vertex_rotations()) CHECK(q.coeffs() == Quaterniond::Identity().coeffs());
  // A pure translation of the handle: naive editing is the harmonic
  // stretch, z of every ring moves by a fraction of the pull, monotonic.
  double last = -1.0;
  for(int r = 0; r <= bar.n_along; ++r)
  {
    const double dz = X(r * bar.ring, 2) - d.original_points()(r * bar.ring, 2);
    CHECK(dz >= last - 1e-12);
    last = dz;
  }
  CHECK(last == Approx(1.0).margin(1e-12));
}

TEST_CASE("the factorization and distances are kept across edits; adding a condition refactors",
          "[deformation]")
{
  using Mesh = pme_test::Surface_mesh;
  const Bar bar(4, 20, 1.0, 4.0);
  Mesh mesh = pme_test::make_mesh<Mesh>(bar.soup);
  Deformation<Mesh> d(mesh);
  const auto top = fix_bottom_grab_top(d, bar);
  const std::vector<double> dist_before = d.distance(top);
  Point_matrix last;
  for(int k = 1; k <= 4; ++k)
  {
    d.reset(top);
    d.rotate(top, Eigen::AngleAxisd(0.3 * k, Vector3d::UnitZ()).toRotationMatrix(), Vector3d(0, 0, 4));
    const Point_matrix X = d.compute();
    CHECK(d.report().factorizations == 1);
    CHECK(d.report().solves == 2 + d.report().refinement_iterations);
    if(k > 1) CHECK(PME::max_vertex_distance(X, last) > 1e-3);
    last = X;
  }
  CHECK(d.distance(top) == dist_before);
  const auto mid = d.add_fixed(descriptors(d, bar.ring_vertices(10)), PME::Condition_shape::Closed_curve);
  d.compute();
  CHECK(d.report().factorizations == 2);
  d.remove(mid);
  const Point_matrix again = d.compute();
  CHECK(d.report().factorizations == 3);
  CHECK(PME::max_vertex_distance(again, last) < 1e-9);
}

TEST_CASE("a vertex moved on its own reaches its target; its rotation comes from an intermediate solve",
          "[deformation]")
{
  using Mesh = pme_test::Surface_mesh;
  Mesh mesh = pme_test::make_mesh<Mesh>(PME::make_grid(20, 20, 1.0, 1.0));
  Deformation<Mesh> d(mesh);
  std::vector<int> boundary;
  for(int k = 0; k <= 20; ++k) boundary.push_back(k);
  d.add_fixed(descriptors(d, boundary), PME::Condition_shape::Open_curve);
  const int centre = 10 * 21 + 10;
  const auto handle = d.add_editable(descriptors(d, {centre}), PME::Condition_shape::Vertex);
  const Vector3d target = Vector3d(d.original_points().row(centre)) + Vector3d(0.1, 0, 0.2);
  d.move_vertex(handle, d.vertex(centre), target);
  const Point_matrix X = d.compute();
  CHECK((Vector3d(X.row(centre)) - target).norm() < 1e-12);
  // The intermediate solve, the propagated one, naive editing's, the refinement's.
  CHECK(d.report().solves == 3 + d.report().refinement_iterations);
  CHECK(angle_between(d.vertex_rotations()[std::size_t(centre)], Quaterniond::Identity()) > 0.05);
}

TEST_CASE("heat-method distances approximate the graph distances and deform alike", "[deformation]")
{
  using Mesh = pme_test::Surface_mesh;
  const Bar bar(4, 24, 1.0, 4.0);
  Mesh mesh = pme_test::make_mesh<Mesh>(bar.soup);
  Point_matrix X[2];
  std::vector<double> dist[2];
  for(int heat = 0; heat < 2; ++heat)
  {
    PME::Deformation_settings s;
    s.distances = heat ? PME::Distance_method::Heat_method : PME::Distance_method::Dijkstra;
    Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(s));
    const auto top = fix_bottom_grab_top(d, bar);
    d.rotate(top, Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix(), Vector3d(0, 0, 4));
    X[heat] = d.compute();
    dist[heat] = d.distance(top);
  }
  // Along the bar both measure the height below the top (within 10%, plus a
  // fraction of the ring spacing next to the top, where heat diffusion blurs).
  for(int r = 0; r < bar.n_along; ++r)
  {
    const std::size_t v = std::size_t(r * bar.ring);
    CHECK(std::abs(dist[1][v] - dist[0][v]) <= 0.1 * dist[0][v] + 0.05);
  }
  CHECK(PME::max_vertex_distance(X[0], X[1]) < 0.1);
}

// A factorization that counts its factor() calls (in a counter it shares
// with its copies): which solves reach the user's solver.
struct Counting_ldlt
{
  std::shared_ptr<int> factors = std::make_shared<int>(0);
  PME::Eigen_simplicial_ldlt_traits ldlt;
  bool factor(const Eigen::SparseMatrix<double>& A) { ++*factors; return ldlt.factor(A); }
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const { return ldlt.solve(B, X); }
  static const char* name() { return "counting LDLT"; }
};

TEST_CASE("the user's solver reaches the heat method's distances too", "[deformation]")
{
  using Mesh = pme_test::Surface_mesh;
  const Bar bar(4, 24, 1.0, 4.0);
  Mesh mesh = pme_test::make_mesh<Mesh>(bar.soup);
  int factors[2] = {0, 0};
  Point_matrix X[2];
  for(int heat = 0; heat < 2; ++heat)
  {
    PME::Deformation_settings s;
    s.distances = heat ? PME::Distance_method::Heat_method : PME::Distance_method::Dijkstra;
    Counting_ldlt traits;
    PME::Poisson_deformation<Mesh, Counting_ldlt> d(mesh, PME::parameters::deformation_settings(s, CGAL::parameters::sparse_linear_solver(traits)));
    const auto top = fix_bottom_grab_top(d, bar);
    d.rotate(top, Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix(), Vector3d(0, 0, 4));
    X[heat] = d.compute();
    factors[heat] = *traits.factors;
  }
  CHECK(factors[0] >= 1);
  // the heat method's two systems (heat flow, Poisson step) on top
  CHECK(factors[1] == factors[0] + 2);
  CHECK(PME::max_vertex_distance(X[0], X[1]) < 0.1);
}

TEST_CASE("a component without a condition stays and is reported", "[deformation]")
{
  using Mesh = pme_test::Surface_mesh;
  Mesh mesh = pme_test::make_mesh<Mesh>(pme_test::two_component_soup());
  Deformation<Mesh> d(mesh);
  const Point_matrix X0 = d.original_points();
  const std::vector<int> comp = PME::vertex_components(mesh);
  int first = -1;
  std::vector<int> other;
  for(std::size_t i = 0; i < comp.size(); ++i)
    if(comp[i] == comp[0]) { if(first < 0) first = int(i); }
    else other.push_back(int(i));
  REQUIRE(!other.empty());
  const auto c = d.add_editable(descriptors(d, {first}), PME::Condition_shape::Vertex);
  d.translate(c, Vector3d(1, 2, 3));
  const Point_matrix X = d.compute();
  REQUIRE(d.report().unconstrained_components.size() == 1);
  CHECK(comp[d.report().unconstrained_components[0]] != comp[0]);
  for(int v : other) CHECK((X.row(v) - X0.row(v)).norm() < 1e-12);
  CHECK((Vector3d(X.row(first)) - Vector3d(X0.row(first)) - Vector3d(1, 2, 3)).norm() < 1e-12);
}

TEMPLATE_TEST_CASE("the one-call function equals the class", "[deformation]", PME_TEST_MESH_TYPES)
{
  const Bar bar(4, 20, 1.0, 4.0);
  TestType a = pme_test::make_mesh<TestType>(bar.soup), b = a;
  const Eigen::Matrix4d T = similarity(Eigen::AngleAxisd(0.8, Vector3d::UnitZ()).toRotationMatrix(), 1.2,
                                       Vector3d(0.1, 0.2, 0.3));
  Deformation<TestType> d(a);
  const auto top = fix_bottom_grab_top(d, bar);
  d.transform(top, T);
  d.write();
  const Point_matrix Xa = pme_test::points_of(a);
  const Point_matrix X0 = PME::soup_points(bar.soup);
  std::vector<typename boost::graph_traits<TestType>::vertex_descriptor> fixed, handle;
  for(int v : bar.bottom()) fixed.push_back(d.vertex(std::size_t(v)));
  std::vector<typename boost::graph_traits<TestType>::vertex_descriptor> all(vertices(b).begin(), vertices(b).end());
  fixed.clear();
  for(int v : bar.bottom()) fixed.push_back(all[std::size_t(v)]);
  for(int v : bar.top()) handle.push_back(all[std::size_t(v)]);
  const PME::Deformation_report r = PME::deform_by_boundary_conditions(b, fixed, handle, T);
  CHECK(r.conditions == 2);
  CHECK(PME::max_vertex_distance(pme_test::points_of(b), Xa) < 1e-12);
  CHECK(PME::max_vertex_distance(Xa, X0) > 0.1);
  // CGAL's number_of_iterations is the refinement's max_iterations (as
  // CGAL's deform(iterations)): 0 is the settings' max_iterations = 0
  TestType c = pme_test::make_mesh<TestType>(bar.soup), e = pme_test::make_mesh<TestType>(bar.soup);
  auto region = [](const TestType& m, const std::vector<int>& ids) {
    const std::vector<typename boost::graph_traits<TestType>::vertex_descriptor> vs(vertices(m).begin(), vertices(m).end());
    std::vector<typename boost::graph_traits<TestType>::vertex_descriptor> out;
    for(int v : ids) out.push_back(vs[std::size_t(v)]);
    return out;
  };
  auto fixed_of = [&](const TestType& m, const Bar& s) { return region(m, s.bottom()); };
  auto top_of = [&](const TestType& m, const Bar& s) { return region(m, s.top()); };
  const PME::Deformation_report r0 =
    PME::deform_by_boundary_conditions(c, fixed_of(c, bar), top_of(c, bar), T, CGAL::parameters::number_of_iterations(0));
  PME::Deformation_settings none;
  none.refinement.max_iterations = 0;
  PME::deform_by_boundary_conditions(e, fixed_of(e, bar), top_of(e, bar), T, PME::parameters::deformation_settings(none));
  CHECK(r0.refinement_iterations == 0);
  CHECK(PME::max_vertex_distance(pme_test::points_of(c), pme_test::points_of(e)) < 1e-12);
  CHECK(PME::max_vertex_distance(pme_test::points_of(c), Xa) > 1e-6); // the refinement ran by default
  CHECK_THROWS_WITH(PME::deform_by_boundary_conditions(c, fixed_of(c, bar), top_of(c, bar), T,
                                                       CGAL::parameters::number_of_iterations(2.7)),
                    Catch::Contains("number_of_iterations must be a whole number"));
}

TEMPLATE_TEST_CASE("bad boundary conditions and edits are refused, naming the culprit; nothing is written",
                   "[deformation][errors]", PME_TEST_MESH_TYPES)
{
  const Bar bar(4, 10, 1.0, 2.0);
  TestType mesh = pme_test::make_mesh<TestType>(bar.soup);
  const Point_matrix X0 = pme_test::points_of(mesh);
  Deformation<TestType> d(mesh);
  auto msg = [](const auto& f) {
    try { f(); } catch(const PME::Invalid_input& e) { return std::string(e.what()); }
    return std::string("no error");
  };
  auto has = [](const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; };

  CHECK(has(msg([&] { d.write(); }), "no boundary condition"));
  CHECK(has(msg([&] { d.add_fixed(descriptors(d, {})); }), "no vertex"));
  CHECK(has(msg([&] { d.add_fixed(descriptors(d, {3, 5, 3})); }), "vertex 3 is given twice"));
  if constexpr(std::is_same<TestType, pme_test::Surface_mesh>::value)
  {
    const std::vector<typename TestType::Vertex_index> outside = {typename TestType::Vertex_index(99999)};
    CHECK(has(msg([&] { d.add_fixed(outside); }), "vertex index 99999 is out of range"));
  }
  CHECK(has(msg([&] { d.add_fixed(descriptors(d, {0, 1, 3}), PME::Condition_shape::Open_curve); }),
            "vertices 1 and 3 do not share an edge"));
  CHECK(has(msg([&] { d.add_fixed(descriptors(d, {0, 1, 2}), PME::Condition_shape::Closed_curve); }),
            "last vertex 2 and first vertex 0"));
  CHECK(has(msg([&] { d.add_fixed(descriptors(d, {0, 1, 40}), PME::Condition_shape::Region); }),
            "region vertex 40 is not connected"));
  CHECK(has(msg([&] { d.add_fixed(descriptors(d, {0, 1}), PME::Condition_shape::Vertex); }), "one vertex"));
  PME::Propagation_settings bad;
  bad.sigma_d = -1.0;
  CHECK(has(msg([&] { d.add_fixed(descriptors(d, {0}), PME::Condition_shape::Vertex, bad); }), "sigma_d"));
  bad = PME::Propagation_settings();
  bad.strength = PME::Strength_field::Linear; // an infinite radius is for constant and inverse-distance strengths
  bad.influence_radius = std::numeric_limits<double>::infinity();
  CHECK(has(msg([&] { d.add_fixed(descriptors(d, {0}), PME::Condition_shape::Vertex, bad); }), "radius"));

  const auto fixed = d.add_fixed(descriptors(d, bar.bottom()));
  CHECK(has(msg([&] { d.add_editable(descriptors(d, {2})); }), "vertex 2 is already in condition 0"));
  const auto top = d.add_editable(descriptors(d, bar.top()));
  CHECK(has(msg([&] { d.translate(fixed, Vector3d(1, 0, 0)); }), "condition 0 is fixed"));
  CHECK(has(msg([&] { d.translate(top, Vector3d(NAN, 0, 0)); }), "not finite"));
  Matrix3d shear = Matrix3d::Identity();
  shear(0, 1) = 0.5;
  CHECK(has(msg([&] { d.rotate(top, shear, Vector3d::Zero()); }), "not a rotation"));
  CHECK(has(msg([&] { d.rotate(top, -Matrix3d::Identity(), Vector3d::Zero()); }), "not a rotation"));
  CHECK(has(msg([&] { d.scale(top, 0.0, Vector3d::Zero()); }), "positive"));
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T(0, 0) = 0.0;
  CHECK(has(msg([&] { d.transform(top, T); }), "singular"));
  T = Eigen::Matrix4d::Identity();
  T(0, 0) = 2.0;
  CHECK(has(msg([&] { d.transform(top, T); }), "not a rotation times a uniform scale"));
  T = Eigen::Matrix4d::Identity();
  T(3, 0) = 1.0;
  CHECK(has(msg([&] { d.transform(top, T); }), "last row"));
  CHECK(has(msg([&] { d.rotate_normals_about_tangents(top, 0.5); }), "is not a curve"));
  CHECK(has(msg([&] { d.move_vertex(top, d.vertex(5), Vector3d::Zero()); }), "vertex 5 is not in condition 1"));
  CHECK(has(msg([&] { d.translate(7, Vector3d::Zero()); }), "condition 7 does not exist"));
  d.remove(fixed);
  CHECK(has(msg([&] { d.translate(fixed, Vector3d::Zero()); }), "condition 0 does not exist"));
  CHECK(PME::max_vertex_distance(pme_test::points_of(mesh), X0) == 0.0);

  // A quad face is refused at construction.
  pme_test::Surface_mesh quad;
  auto v0 = quad.add_vertex(pme_test::Point(0, 0, 0)), v1 = quad.add_vertex(pme_test::Point(1, 0, 0));
  auto v2 = quad.add_vertex(pme_test::Point(1, 1, 0)), v3 = quad.add_vertex(pme_test::Point(0, 1, 0));
  quad.add_face(v0, v1, v2, v3);
  CHECK_THROWS_WITH(PME::Poisson_deformation<pme_test::Surface_mesh>(quad), Catch::Contains("face 0 has 4 vertices"));
}

TEST_CASE("the geodesic average of two rotations is their slerp; it is order and sign independent",
          "[deformation][rotations]")
{
  const Quaterniond id = Quaterniond::Identity();
  for(double angle : {0.3, 2.356, 3.1})
  {
    const Quaterniond b(Eigen::AngleAxisd(angle, Vector3d(1, 2, 3).normalized()));
    for(double t : {0.1, 0.25, 0.5, 0.9})
    {
      const Quaterniond g = PME::geodesic_quaternion_average({id, b}, {1.0 - t, t});
      CHECK(g.angularDistance(PME::slerp(id, b, t)) < 1e-10);
      CHECK(angle_between(g, id) == Approx(t * angle).margin(1e-10));
    }
  }
  // The eigenvector average leans toward the heavier rotation: 135 degrees
  // apart with weights 3/4 and 1/4, it turns 17.1 degrees, not 33.75.
  const Quaterniond b(Eigen::AngleAxisd(2.356194490192345, Vector3d::UnitZ()));
  CHECK(angle_between(PME::weighted_quaternion_average({id, b}, {0.75, 0.25}), id) == Approx(0.2991).margin(1e-3));
  CHECK(angle_between(PME::geodesic_quaternion_average({id, b}, {0.75, 0.25}), id) == Approx(0.589).margin(1e-3));
  const Quaterniond a(Eigen::AngleAxisd(1.2, Vector3d::UnitX())), c(Eigen::AngleAxisd(0.9, Vector3d::UnitZ()));
  Quaterniond minus_b = b;
  minus_b.coeffs() = -b.coeffs();
  const Quaterniond g1 = PME::geodesic_quaternion_average({a, b, c}, {1.0, 2.0, 3.0});
  const Quaterniond g2 = PME::geodesic_quaternion_average({c, minus_b, a}, {3.0, 2.0, 1.0});
  CHECK(g1.angularDistance(g2) < 1e-12);
  // The mean's defining property: the weighted logarithms sum to zero.
  Vector3d sum = Vector3d::Zero();
  const Quaterniond q[3] = {a, b, c};
  const double w[3] = {1.0, 2.0, 3.0};
  for(int i = 0; i < 3; ++i)
  {
    Quaterniond d = g1.conjugate() * q[i];
    if(d.w() < 0.0) d.coeffs() = -d.coeffs();
    const Eigen::AngleAxisd aa(d);
    sum += w[i] * aa.angle() * aa.axis();
  }
  CHECK(sum.norm() < 1e-10);
  CHECK_THROWS_AS(PME::geodesic_quaternion_average({a, b}, {1.0}), PME::Invalid_input);
}

TEST_CASE("sequential slerp depends on the order, the eigenvector average does not", "[deformation][rotations]")
{
  const Quaterniond a(Eigen::AngleAxisd(1.2, Vector3d::UnitX()));
  const Quaterniond b(Eigen::AngleAxisd(1.0, Vector3d::UnitY()));
  const Quaterniond c(Eigen::AngleAxisd(0.9, Vector3d::UnitZ()));
  const std::vector<double> w = {1.0, 2.0, 3.0};
  const Quaterniond s1 = PME::sequential_slerp_average({a, b, c}, w);
  const Quaterniond s2 = PME::sequential_slerp_average({c, b, a}, {3.0, 2.0, 1.0});
  const Quaterniond e1 = PME::weighted_quaternion_average({a, b, c}, w);
  const Quaterniond e2 = PME::weighted_quaternion_average({c, b, a}, {3.0, 2.0, 1.0});
  CHECK(s1.angularDistance(s2) > 1e-3);
  CHECK(e1.angularDistance(e2) < 1e-12);
  // With two inputs the paper's rule is one slerp.
  CHECK(PME::sequential_slerp_average({a, b}, {1.0, 3.0}).angularDistance(PME::slerp(a, b, 0.75)) < 1e-12);
  CHECK_THROWS_AS(PME::sequential_slerp_average({a, b}, {0.0, 0.0}), PME::Invalid_input);
}

TEST_CASE("rotation refinements adapt rotations that disagree with the handle's motion", "[deformation]")
{
  using Mesh = pme_test::Surface_mesh;
  const Bar bar(4, 32, 1.0, 8.0);
  Mesh mesh = pme_test::make_mesh<Mesh>(bar.soup);
  // The top turns 45 degrees toward +x but is moved toward -x: no monotone
  // rotation field fits (the cactus benchmark has this kind of edit).
  double mean[2] = {0, 0};
  for(int refine = 0; refine < 2; ++refine)
  {
    PME::Deformation_settings s;
    s.rotation_refinements = refine ? 3 : 0;
    s.refinement.max_iterations = 0; // the older fixed passes against none
    Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(s));
    const auto top = fix_bottom_grab_top(d, bar);
    d.prepare();
    CHECK(d.report().factorizations == 1);
    d.rotate(top, Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitY()).toRotationMatrix(), Vector3d(0, 0, 8));
    d.translate(top, Vector3d(-2.0, 0, -1.0));
    const Point_matrix X = d.compute();
    CHECK(d.report().factorizations == 1);
    CHECK(d.report().solves == std::size_t(1 + s.rotation_refinements));
    for(std::size_t k = 0; k < d.size(top); ++k)
      CHECK((Vector3d(X.row(Eigen::Index(d.vertex_index(top, k)))) - d.position(top, k)).norm() < 1e-9);
    mean[refine] = PME::deformation_distortion(d.original_points(), X, d.triangles()).mean;
  }
  INFO("mean distortion without refinement " << mean[0] << ", with 3 " << mean[1]);
  CHECK(mean[1] < 0.8 * mean[0]);
  PME::Deformation_settings bad;
  bad.rotation_refinements = -1;
  CHECK_THROWS_WITH(Deformation<Mesh>(mesh, PME::parameters::deformation_settings(bad)), Catch::Contains("rotation_refinements"));
}

// A bar whose top 10% is shifted sideways by `shift` with the bottom 10%
// fixed: the propagation sees no rotation to spread (naive Poisson editing,
// a shear); the refinement must turn the faces.
struct Shifted_bar_result
{
  Point_matrix X;
  PME::Deformation_report report;
  double mean_stretch = 0.0;
};

Shifted_bar_result shift_bar(const PME::Refinement_settings& r, double shift = 1.0)
{
  using Mesh = pme_test::Surface_mesh;
  const Bar bar(3, 40, 0.5, 4.0);
  Mesh mesh = pme_test::make_mesh<Mesh>(bar.soup);
  PME::Deformation_settings s;
  s.refinement = r;
  Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(s));
  const std::vector<int> bottom = bar.at_height(0.4, 1e300), top = bar.at_height(-1e300, 3.6);
  d.add_fixed(descriptors(d, bottom));
  const auto h = d.add_editable(descriptors(d, top));
  d.translate(h, Vector3d(shift, 0, 0));
  Shifted_bar_result out;
  out.X = d.compute();
  out.report = d.report();
  for(std::size_t k = 0; k < top.size(); ++k)
    CHECK((Vector3d(out.X.row(top[k])) - Vector3d(bar.soup.points[std::size_t(top[k])]) - Vector3d(shift, 0, 0)).norm() <
          1e-9);
  for(int i : bottom) CHECK((Vector3d(out.X.row(i)) - Vector3d(bar.soup.points[std::size_t(i)])).norm() < 1e-9);
  out.mean_stretch = PME::deformation_distortion(d.original_points(), out.X, d.triangles()).mean;
  return out;
}

TEST_CASE("the rigidity refinement turns the faces of a moved handle and lowers the energy", "[deformation][refinement]")
{
  PME::Refinement_settings off;
  off.max_iterations = 0;
  const Shifted_bar_result paper = shift_bar(off);
  CHECK(paper.report.refinement_stop == PME::Refinement_stop::Not_run);
  CHECK(paper.report.solves == 1);
  CHECK(paper.report.energy == paper.report.initial_energy);
  CHECK(paper.report.energy > 0.0);
  // Without the measurement (an interactive preview): the same positions, no energy.
  PME::Refinement_settings preview = off;
  preview.measure = false;
  const Shifted_bar_result unmeasured = shift_bar(preview);
  CHECK((unmeasured.X - paper.X).cwiseAbs().maxCoeff() == 0.0);
  CHECK(unmeasured.report.energy == 0.0);
  CHECK(unmeasured.report.solves == 1);

  const Shifted_bar_result ours = shift_bar(PME::Refinement_settings());
  INFO("stretch: paper " << paper.mean_stretch << ", refined " << ours.mean_stretch << " in "
                          << ours.report.refinement_iterations << " iterations; energy "
                          << ours.report.initial_energy << " -> " << ours.report.energy);
  CHECK(ours.report.refinement_stop == PME::Refinement_stop::Converged);
  CHECK(ours.report.initial_energy == Approx(paper.report.energy).epsilon(1e-9));
  CHECK(ours.report.energy < 0.5 * ours.report.initial_energy);
  CHECK(ours.mean_stretch < 0.6 * paper.mean_stretch);
  CHECK(ours.report.folded_faces == 0);
  CHECK(ours.report.solves == 2 + ours.report.refinement_iterations); // with naive editing's, a candidate start
  CHECK(ours.report.factorizations == 1);

  // Plain local-global iterations reach the same energy, in more steps.
  PME::Refinement_settings plain;
  plain.acceleration_depth = 0;
  plain.max_iterations = 2000;
  plain.tolerance = 1e-6;
  PME::Refinement_settings tight;
  tight.tolerance = 1e-6;
  const Shifted_bar_result slow = shift_bar(plain), fast = shift_bar(tight);
  INFO("iterations to a 1e-6 decrease: plain " << slow.report.refinement_iterations << ", accelerated "
                                               << fast.report.refinement_iterations);
  CHECK(fast.report.energy == Approx(slow.report.energy).epsilon(0.01));
  CHECK(2 * fast.report.refinement_iterations < slow.report.refinement_iterations);

  // A moved handle gives the propagation nothing to trust (its solve is
  // naive editing's): no anchor, the same result as without one.
  CHECK(ours.report.rotation_anchoring == 0.0);
  PME::Refinement_settings unanchored;
  unanchored.rotation_anchoring = 0.0;
  CHECK((shift_bar(unanchored).X - ours.X).cwiseAbs().maxCoeff() == 0.0);

  // The iteration cap is honoured and said.
  PME::Refinement_settings capped;
  capped.max_iterations = 2;
  const Shifted_bar_result two = shift_bar(capped);
  CHECK(two.report.refinement_stop == PME::Refinement_stop::Iteration_limit);
  CHECK(two.report.refinement_iterations == 2);
  CHECK(two.report.energy < two.report.initial_energy);
}

// The middle ring's smallest over its largest distance from its centroid.
double roundness(const Point_matrix& X, int first, int count)
{
  Vector3d c = Vector3d::Zero();
  for(int k = 0; k < count; ++k) c += Vector3d(X.row(first + k));
  c /= double(count);
  double lo = 1e300, hi = 0.0;
  for(int k = 0; k < count; ++k)
  {
    const double d = (Vector3d(X.row(first + k)) - c).norm();
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return lo / hi;
}

TEST_CASE("a tube bent by its end keeps round sections and its volume, near the analytic bend; plain ARAP flattens it",
          "[deformation][refinement]")
{
  // deform_benchmark's quarter bend, coarser: a tube of radius 0.35 and
  // length 5, its bottom tenth fixed, its top tenth placed where bending
  // the middle onto a quarter circle puts it.
  using Mesh = pme_test::Surface_mesh;
  const int around = 32, along = int(std::lround(around * 5.0 / (2.0 * M_PI * 0.35)));
  const PME::Triangle_soup tube = PME::make_capped_tube(around, along, 0.35, 5.0);
  const double z0 = 0.5, z1 = 4.5, rho = (z1 - z0) / (M_PI / 2);
  const Point_matrix X0 = PME::soup_points(tube);
  const Point_matrix exact = PME::soup_points(PME::bent_copy(tube, M_PI / 2, z0, z1));
  const double diag = PME::bounding_box_diagonal(X0), volume = PME::enclosed_volume(X0, tube.triangles);
  struct Result
  {
    Point_matrix X;
    PME::Deformation_report report;
  };
  auto bend = [&](double anchoring) {
    Mesh mesh = pme_test::make_mesh<Mesh>(tube);
    PME::Deformation_settings s;
    s.refinement.rotation_anchoring = anchoring;
    Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(s));
    std::vector<int> bottom, top;
    for(std::size_t i = 0; i < tube.points.size(); ++i)
    {
      if(tube.points[i].z() <= z0 + 1e-9) bottom.push_back(int(i));
      if(tube.points[i].z() >= z1 - 1e-9) top.push_back(int(i));
    }
    d.add_fixed(descriptors(d, bottom));
    const auto h = d.add_editable(descriptors(d, top));
    d.rotate(h, Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix(), Vector3d(0, 0, z1));
    d.translate(h, Vector3d(rho, 0, z0 + rho) - Vector3d(0, 0, z1));
    Result r{d.compute(), d.report()};
    return r;
  };
  const int mid = along / 2 * around;
  const Result ours = bend(PME::Refinement_settings().rotation_anchoring), plain = bend(0.0);
  const double mean_distance = (ours.X - exact).rowwise().norm().mean() / diag;
  const double ours_volume = PME::enclosed_volume(ours.X, tube.triangles) / volume - 1.0;
  const double plain_volume = PME::enclosed_volume(plain.X, tube.triangles) / volume - 1.0;
  INFO("roundness ours " << roundness(ours.X, mid, around) << " (anchoring " << ours.report.rotation_anchoring
                         << ", " << ours.report.refinement_iterations << " iterations), plain "
                         << roundness(plain.X, mid, around) << "; volume " << ours_volume << ", plain " << plain_volume
                         << "; mean distance to the analytic bend " << mean_distance);
  // The targets for this case (deform_benchmark measures the finer tube).
  CHECK(ours.report.rotation_anchoring > 0.8 * PME::Refinement_settings().rotation_anchoring);
  CHECK(roundness(ours.X, mid, around) >= 0.95);
  CHECK(std::abs(ours_volume) <= 0.03);
  CHECK(mean_distance <= 0.008);
  CHECK(ours.report.folded_faces == 0);
  CHECK(ours.report.refinement_iterations <= 5);
  // A surface rigidity energy alone lets the section flatten and the volume go.
  CHECK(roundness(plain.X, mid, around) < 0.8);
  CHECK(plain_volume < -0.025);
}

TEST_CASE("deformation at scales 1e-6 and 1e6 and an offset of 1e8 is the scale-1 result placed alike",
          "[deformation][refinement][scale]")
{
  // A move (the refinement iterates) and a turn (the anchor holds), with
  // the default settings and with multiresolution: every tolerance of the
  // propagation, the refinement and the solve is relative to the mesh.
  using Mesh = pme_test::Surface_mesh;
  const Bar bar(3, 40, 0.5, 4.0);
  for(int edit = 0; edit < 2; ++edit)
  {
    auto run = [&](const pme_test::Placement& p) {
      Mesh mesh = pme_test::make_mesh<Mesh>(pme_test::transformed(bar.soup, p.scale, p.offset));
      Deformation<Mesh> d(mesh);
      const std::vector<int> bottom = bar.at_height(0.4, 1e300), top = bar.at_height(-1e300, 3.6);
      d.add_fixed(descriptors(d, bottom));
      const auto h = d.add_editable(descriptors(d, top));
      if(edit == 0)
        d.translate(h, p.scale * Vector3d(1.0, 0, 0));
      else
      {
        const double rho = 3.2 / (M_PI / 2);
        const Vector3d end = p.scale * Vector3d(0, 0, 3.6) + p.offset;
        d.rotate(h, Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix(), end);
        d.translate(h, p.scale * (Vector3d(rho, 0, 0.4 + rho) - Vector3d(0, 0, 3.6)));
      }
      Point_matrix X = d.compute();
      return std::make_pair(X, d.report());
    };
    const auto one = run({1.0, Vector3d::Zero()});
    INFO((edit ? "bend" : "shift") << ": " << one.second.refinement_iterations << " refinement iterations at scale 1");
    CHECK(one.second.refinement_iterations >= (edit ? 1u : 5u));
    for(const pme_test::Placement& p : pme_test::placements())
    {
      const auto placed = run(p);
      INFO("scale " << p.scale << ", offset " << p.offset.transpose() << ": " << placed.second.refinement_iterations
                    << " iterations, anchor " << placed.second.rotation_anchoring);
      CHECK(placed.second.refinement_iterations == one.second.refinement_iterations);
      CHECK(placed.second.refinement_stop == one.second.refinement_stop);
      CHECK(pme_test::placed_distance(one.first, placed.first, p) < 1e-6);
    }
  }
}

TEST_CASE("the refinement stops before folding a sheet pushed past its fixed edge, unless allowed",
          "[deformation][refinement]")
{
  using Mesh = pme_test::Surface_mesh;
  // A slightly bumpy square of side 2 whose right edge is moved 2.6 to the
  // left, past its fixed left edge: naive editing's start mirrors every
  // face alike (no neighbours turned apart); turning the faces back folds
  // the sheet on the way to a smooth U-turn.
  const PME::Triangle_soup sheet = PME::make_height_field(30, 1.0, [](double x, double y) {
    return 0.02 * std::sin(3.0 * x) * std::cos(2.0 * y);
  });
  PME::Deformation_report reports[2];
  for(int allow = 0; allow < 2; ++allow)
  {
    Mesh mesh = pme_test::make_mesh<Mesh>(sheet);
    PME::Deformation_settings s;
    s.refinement.stop_before_folding = allow == 0;
    s.refinement.max_iterations = 200;
    Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(s));
    std::vector<int> left, right;
    for(std::size_t i = 0; i < sheet.points.size(); ++i)
    {
      if(sheet.points[i].x() <= -1.0 + 1e-9) left.push_back(int(i));
      if(sheet.points[i].x() >= 1.0 - 1e-9) right.push_back(int(i));
    }
    d.add_fixed(descriptors(d, left));
    const auto h = d.add_editable(descriptors(d, right));
    d.translate(h, Vector3d(-2.6, 0, 0));
    const Point_matrix X = d.compute();
    reports[allow] = d.report();
    CHECK(reports[allow].folded_faces == PME::folded_faces(d.original_points(), X, d.triangles()));
  }
  INFO("guarded: " << reports[0].refinement_iterations << " iterations, energy " << reports[0].energy
                   << "; allowed: " << reports[1].refinement_iterations << " iterations, energy " << reports[1].energy);
  CHECK(reports[0].refinement_stop == PME::Refinement_stop::Folding);
  CHECK(reports[0].folded_faces == 0);
  CHECK(reports[0].energy < reports[0].initial_energy);
  CHECK(reports[1].refinement_stop == PME::Refinement_stop::Converged);
  CHECK(reports[1].energy < 0.5 * reports[0].energy);
}

TEST_CASE("refinement settings out of range are refused, naming the setting", "[deformation][refinement]")
{
  using Mesh = pme_test::Surface_mesh;
  Mesh mesh = pme_test::make_mesh<Mesh>(PME::make_grid(2, 2));
  PME::Deformation_settings s;
  s.refinement.max_iterations = -1;
  CHECK_THROWS_WITH(Deformation<Mesh>(mesh, PME::parameters::deformation_settings(s)), Catch::Contains("refinement.max_iterations"));
  s = PME::Deformation_settings();
  s.refinement.tolerance = 1.0;
  CHECK_THROWS_WITH(Deformation<Mesh>(mesh, PME::parameters::deformation_settings(s)), Catch::Contains("refinement.tolerance"));
  s.refinement.tolerance = std::nan("");
  CHECK_THROWS_WITH(Deformation<Mesh>(mesh, PME::parameters::deformation_settings(s)), Catch::Contains("refinement.tolerance"));
  s = PME::Deformation_settings();
  s.refinement.acceleration_depth = 51;
  CHECK_THROWS_WITH(Deformation<Mesh>(mesh, PME::parameters::deformation_settings(s)), Catch::Contains("refinement.acceleration_depth"));
}

TEST_CASE("folded faces: a crease folded flat counts the faces along it, a smooth bend none",
          "[deformation][refinement]")
{
  const PME::Triangle_soup grid = PME::make_grid(10, 4, 1.0, 0.4);  // 11 x 5 vertices, x in [0, 1]
  const Point_matrix X0 = PME::soup_points(grid);
  Point_matrix folded = X0, bent = X0;
  for(Eigen::Index i = 0; i < X0.rows(); ++i)
  {
    const double x = X0(i, 0);
    if(x > 0.5 + 1e-9) { folded(i, 0) = 1.0 - x; folded(i, 2) = 0.01; }  // folded back over the left half
    const double a = 0.5 * x;  // a gentle arc, 0.5 rad in all
    bent(i, 0) = std::sin(a) / 0.5;
    bent(i, 2) = (1.0 - std::cos(a)) / 0.5;
  }
  CHECK(PME::folded_faces(X0, bent, grid.triangles) == 0);
  CHECK(PME::folded_faces(X0, X0, grid.triangles) == 0);
  // The crease at x = 0.5: on each side, the triangle of each of the 4
  // squares that has an edge on it.
  CHECK(PME::folded_faces(X0, folded, grid.triangles) == 8);
}

TEST_CASE("selection groups: one condition per connected group of flagged vertices", "[deformation][io]")
{
  const PME::Triangle_soup grid = PME::make_grid(6, 6, 1.0, 1.0);  // 7 x 7 vertices
  std::vector<bool> flag(49, false);
  for(int i : {0, 1, 7, 8}) flag[std::size_t(i)] = true;     // a corner block
  for(int i : {47, 48, 40}) flag[std::size_t(i)] = true;     // the opposite corner
  flag[24] = true;                                           // alone in the middle
  const auto groups = PME::connected_vertex_groups(grid.triangles, flag);
  REQUIRE(groups.size() == 3);
  CHECK(groups[0] == std::vector<int>{0, 1, 7, 8});
  CHECK(groups[1] == std::vector<int>{24});
  CHECK(groups[2] == std::vector<int>{40, 47, 48});
}


// ---- multiresolution (Yu et al. 2004, 4.1.1) ----

namespace {

// A wavy plane with small bumps (the details, about 9 grid edges wide),
// half width 1.
PME::Triangle_soup bumpy_plane(int n)
{
  const double k = n / 3.0;
  return PME::make_height_field(n, 1.0, [k](double x, double y) {
    return 0.05 * std::sin(2.2 * x) * std::cos(1.7 * y) + 0.02 * std::sin(k * x) * std::sin(k * y);
  });
}

// Mean length of the umbrella vector (a vertex minus the mean of its
// neighbours) over the vertices flagged: how much detail there is.
double detail_size(const Point_matrix& X, const std::vector<std::vector<int>>& rings, const std::vector<char>& use)
{
  double sum = 0.0;
  std::size_t count = 0;
  for(std::size_t v = 0; v < rings.size(); ++v)
  {
    if(!use[v] || rings[v].empty()) continue;
    Vector3d mean = Vector3d::Zero();
    for(int w : rings[v]) mean += X.row(w).transpose();
    sum += (X.row(Eigen::Index(v)).transpose() - mean / double(rings[v].size())).norm();
    ++count;
  }
  return count ? sum / double(count) : 0.0;
}

} // namespace

TEST_CASE("mesh pyramid: nested levels keep pinned vertices and regions; unedited or rigidly moved, it collapses "
          "to the mesh",
          "[deformation][multiresolution]")
{
  const PME::Triangle_soup soup = bumpy_plane(60);
  const Point_matrix X = PME::soup_points(soup);
  const std::size_t n = std::size_t(X.rows());
  std::vector<int> group(n, -1);
  std::vector<char> pinned(n, 0);
  for(std::size_t v = 0; v < n; ++v)
  {
    const double r = X.row(Eigen::Index(v)).head<2>().norm();
    if(r < 0.3) group[v] = 0;          // a region: merges within itself
    if(std::abs(X(Eigen::Index(v), 0) - 0.5) < 1e-9) pinned[v] = 1; // a line of pinned vertices
  }
  std::size_t reported = 0;
  const PME::Mesh_pyramid P(X, soup.triangles, 300, 2, group, pinned, [&](std::size_t done, std::size_t total) {
    CHECK(total == 2);
    reported = done;
  });
  CHECK(reported == 2);
  REQUIRE(P.number_of_levels() == 3);
  const std::size_t pinned_count = std::size_t(std::count(pinned.begin(), pinned.end(), 1));
  CHECK(P.coarsest().vertices.size() >= 300);
  CHECK(P.coarsest().vertices.size() <= 300 + pinned_count);
  for(std::size_t k = 1; k < P.number_of_levels(); ++k)
  {
    const auto& fine = P.level(k - 1).vertices;
    for(int v : P.level(k).vertices) CHECK(std::binary_search(fine.begin(), fine.end(), v));
    // a plane stays a disc: V - E + F = 1, and no face turns over
    const auto& L = P.level(k);
    CHECK(PME::vertex_components(L.vertices.size(), L.faces).count == 1);
    for(const PME::Triangle& t : L.faces)
    {
      const Vector3d a = X.row(L.vertices[std::size_t(t[0])]), b = X.row(L.vertices[std::size_t(t[1])]),
                     c = X.row(L.vertices[std::size_t(t[2])]);
      CHECK((b - a).cross(c - a).z() > 0.0);
    }
  }
  const auto& top = P.coarsest();
  std::vector<char> kept(n, 0);
  for(int v : top.vertices) kept[std::size_t(v)] = 1;
  for(std::size_t v = 0; v < n; ++v)
    if(pinned[v]) CHECK(kept[v]);
  // the four corners stay (a border vertex moves along the border only)
  for(int corner : {0, 60, 60 * 61, 61 * 61 - 1}) CHECK(kept[std::size_t(corner)]);

  Point_matrix Y(Eigen::Index(top.vertices.size()), 3);
  for(std::size_t i = 0; i < top.vertices.size(); ++i) Y.row(Eigen::Index(i)) = X.row(top.vertices[i]);
  Point_matrix Z;
  P.collapse(Y, std::vector<Matrix3d>(top.vertices.size(), Matrix3d::Identity()), Z);
  CHECK(PME::max_vertex_distance(Z, X) < 1e-6);
  // a similarity of the coarsest level, maps s R: the mesh moved by it
  const Matrix3d R = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Vector3d t(0.3, -1.0, 2.0);
  const double s = 1.5;
  const Point_matrix Ys = ((s * Y * R.transpose()).rowwise() + t.transpose()).eval();
  P.collapse(Ys, std::vector<Matrix3d>(top.vertices.size(), s * R), Z);
  const Point_matrix Xs = ((s * X * R.transpose()).rowwise() + t.transpose()).eval();
  CHECK(PME::max_vertex_distance(Z, Xs) < 1e-6);
  CHECK_THROWS_WITH(PME::Mesh_pyramid(X, soup.triangles, 2), Catch::Contains("coarse size must be at least 4"));
}

TEST_CASE("multiresolution results do not depend on the vertex numbering", "[deformation][multiresolution]")
{
  // The same bumpy plane with its vertices in the generator's order and
  // shuffled: the pyramid, the coarse solve and the details are the same
  // (every order is geometric), to 1e-9 of the diagonal.
  using Mesh = pme_test::Surface_mesh;
  const PME::Triangle_soup soup = bumpy_plane(70);
  const std::size_t n = soup.points.size();
  std::vector<int> order(n); // order[new] = old
  for(std::size_t i = 0; i < n; ++i) order[i] = int(i);
  std::mt19937 random(5);
  std::shuffle(order.begin(), order.end(), random);
  std::vector<int> position(n); // position[old] = new
  for(std::size_t i = 0; i < n; ++i) position[std::size_t(order[i])] = int(i);
  PME::Triangle_soup shuffled;
  for(int old : order) shuffled.points.push_back(soup.points[std::size_t(old)]);
  for(const PME::Triangle& t : soup.triangles)
    shuffled.triangles.push_back({{position[std::size_t(t[0])], position[std::size_t(t[1])], position[std::size_t(t[2])]}});
  Point_matrix result[2];
  for(int pass = 0; pass < 2; ++pass)
  {
    const PME::Triangle_soup& input = pass ? shuffled : soup;
    Mesh mesh = pme_test::make_mesh<Mesh>(input);
    PME::Deformation_settings s;
    s.multiresolution.enabled = true;
    s.multiresolution.coarse_vertices = 600;
    Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(s));
    std::vector<int> border, disc;
    for(std::size_t v = 0; v < n; ++v)
    {
      const Eigen::Vector3d& p = input.points[v];
      if(std::max(std::abs(p.x()), std::abs(p.y())) > 0.999) border.push_back(int(v));
      else if(p.head<2>().norm() < 0.2) disc.push_back(int(v));
    }
    d.add_fixed(descriptors(d, border));
    const auto h = d.add_editable(descriptors(d, disc));
    d.translate(h, Vector3d(0, 0, 0.3));
    d.rotate(h, Eigen::AngleAxisd(0.4, Vector3d::UnitX()).toRotationMatrix(), Vector3d(0, 0, 0.3));
    CHECK(d.write().level == PME::Solve_level::Coarse_level);
    const Point_matrix X = pme_test::points_of(mesh);
    result[pass].resize(Eigen::Index(n), 3);
    for(std::size_t v = 0; v < n; ++v) // back into the generator's order
      result[pass].row(Eigen::Index(pass ? std::size_t(order[v]) : v)) = X.row(Eigen::Index(v));
  }
  const double diag = PME::bounding_box_diagonal(PME::soup_points(soup));
  CHECK(PME::max_vertex_distance(result[0], result[1]) / diag < 1e-9);
}

TEST_CASE("multiresolution deformation: targets met exactly, near the full-resolution solve, details kept; the "
          "pyramid is rebuilt with the constrained set",
          "[deformation][multiresolution]")
{
  using Mesh = pme_test::Surface_mesh;
  Mesh mesh = pme_test::make_mesh<Mesh>(bumpy_plane(120));
  PME::Deformation_settings s;
  s.multiresolution.enabled = true;
  s.multiresolution.coarse_vertices = 1500;
  Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(s));
  const Point_matrix X0 = d.original_points();
  std::vector<int> border, disc;
  for(int v = 0; v < int(X0.rows()); ++v)
  {
    if(X0.row(v).head<2>().cwiseAbs().maxCoeff() > 0.999) border.push_back(v);
    else if(X0.row(v).head<2>().norm() < 0.15) disc.push_back(v);
  }
  d.add_fixed(descriptors(d, border));
  const auto h = d.add_editable(descriptors(d, disc));
  d.translate(h, Vector3d(0, 0, 0.3));
  d.rotate(h, Eigen::AngleAxisd(0.4, Vector3d::UnitX()).toRotationMatrix(), Vector3d(0, 0, 0.3));
  const PME::Deformation_report& r = d.write();
  CHECK(r.level == PME::Solve_level::Coarse_level);
  CHECK(r.pyramids == 1);
  REQUIRE(d.pyramid() != nullptr);
  CHECK(r.solve_vertices == d.pyramid()->coarsest().vertices.size());
  CHECK(r.solve_vertices < 1500 + border.size());
  const Point_matrix Xm = pme_test::points_of(mesh);
  for(std::size_t k = 0; k < disc.size(); ++k)
    CHECK((Xm.row(disc[k]).transpose() - d.position(h, k)).norm() < 1e-12);
  for(int v : border) CHECK((Xm.row(v) - X0.row(v)).norm() < 1e-12);

  const Point_matrix Xf = d.compute_full_resolution();
  CHECK(d.report().level == PME::Solve_level::Full_resolution);
  const double diag = 2.0 * std::sqrt(2.0);
  const double mean = (Xm - Xf).rowwise().norm().mean() / diag;
  INFO("mean distance from the full-resolution result: " << mean << " of the diagonal");
  CHECK(mean < 0.004);
  CHECK(mean > 0.0); // a different solve, not the same one
  // the details: the bumps around the handle keep their size (the umbrella
  // vectors' mean length; the bumps' curvature is ten times the bend's)
  const auto rings = PME::vertex_rings(std::size_t(X0.rows()), d.triangles());
  std::vector<char> near(std::size_t(X0.rows()), 0);
  for(int v = 0; v < int(X0.rows()); ++v)
  {
    const double rr = X0.row(v).head<2>().norm();
    near[std::size_t(v)] = rr > 0.2 && rr < 0.5;
  }
  const double dm = detail_size(Xm, rings, near), df = detail_size(Xf, rings, near), d0 = detail_size(X0, rings, near);
  INFO("detail size " << dm << " (multiresolution), " << df << " (full resolution), " << d0 << " (original)");
  CHECK(std::abs(dm - d0) < 0.05 * d0);
  // a coarse solve again: the pyramid and the coarse factorization are kept
  d.translate(h, Vector3d(0, 0, 0.05));
  d.write();
  CHECK(d.report().pyramids == 1);
  CHECK(d.report().factorizations == 2); // the coarse level's and the full mesh's
  // a new condition: a new pyramid, with its vertex on the coarse level
  const auto pin = d.add_fixed(descriptors(d, {int(X0.rows()) / 2 + 30}), PME::Condition_shape::Vertex);
  d.write();
  CHECK(d.report().pyramids == 2);
  CHECK(d.report().level == PME::Solve_level::Coarse_level);
  const auto& top = d.pyramid()->coarsest().vertices;
  CHECK(std::find(top.begin(), top.end(), int(d.vertex_index(pin, 0))) != top.end());
}

TEST_CASE("multiresolution on a small mesh solves at full resolution and says so; its settings are checked",
          "[deformation][multiresolution]")
{
  using Mesh = pme_test::Surface_mesh;
  const Bar bar(4, 20, 1.0, 4.0);
  Mesh mesh = pme_test::make_mesh<Mesh>(bar.soup);
  Mesh plain = mesh;
  PME::Deformation_settings s;
  s.multiresolution.enabled = true; // the automatic 3,000 coarse vertices: too many for this bar
  Deformation<Mesh> d(mesh, PME::parameters::deformation_settings(s)), e(plain);
  for(Deformation<Mesh>* x : {&d, &e})
  {
    const auto top = fix_bottom_grab_top(*x, bar);
    x->rotate(top, Eigen::AngleAxisd(0.5, Vector3d::UnitZ()).toRotationMatrix(), Vector3d(0, 0, 4));
    x->write();
  }
  CHECK(d.report().level == PME::Solve_level::Mesh_too_small);
  CHECK(d.pyramid() == nullptr);
  CHECK(PME::max_vertex_distance(pme_test::points_of(mesh), pme_test::points_of(plain)) == 0.0);

  PME::Deformation_settings bad;
  bad.multiresolution.coarse_vertices = 3;
  CHECK_THROWS_WITH(Deformation<Mesh>(mesh, PME::parameters::deformation_settings(bad)), Catch::Contains("multiresolution.coarse_vertices"));
  bad = PME::Deformation_settings();
  bad.multiresolution.coarse_fraction = 0.7;
  CHECK_THROWS_WITH(Deformation<Mesh>(mesh, PME::parameters::deformation_settings(bad)), Catch::Contains("multiresolution.coarse_fraction"));
  bad = PME::Deformation_settings();
  bad.multiresolution.levels = 0;
  CHECK_THROWS_WITH(Deformation<Mesh>(mesh, PME::parameters::deformation_settings(bad)), Catch::Contains("multiresolution.levels"));
}

} // namespace pme_test_deformation
