// Merging at open boundaries, propagated against naive (identity maps: each
// part keeps its gradients, the change stays at the seam), side by side on
// the same parts, correspondence and seam. No peer library merges meshes at
// open boundaries; naive Poisson merging is the paper's own baseline.
// Cases:
//   spheres  two hemispheres of a UV sphere (about 80K vertices), the lower
//            one 1.5 times larger, joined at their equators by arc length
//   tube     a capped tube attached onto a bumpy 300 x 300 height field by
//            projection (the field is cut where the tube's rim lands)
//   bunny    the shared data's bunny cut at 45% of its height, the lower
//            part 1.3 times larger about its own centre (jagged borders of
//            different lengths), joined by arc length
//   camel    the shared data's camel head (open at the neck) cast along its
//            neck's axis onto a bumpy height field
// Printed per method: construction time (borders, correspondence, cut,
// stitching, distances), first compute (propagation, factorization, solve),
// a second compute with another weight (propagation and back-substitution
// only), flipped faces, the smallest angle of a face at the seam, the mean
// and largest angle between the normals of the two faces of a seam edge
// (the crease), and for the spheres the radius profile's largest step over
// its median step (1 = evenly spread; large = piled up at the seam).
//
// Then the seam-quality table (smallest angles at the seam and overall,
// faces under 10 degrees, folded faces; with the exact cut and without) and
// the seam-frames table (a tube cast onto saddles: the crease's spread along
// the seam with frames that follow the surfaces and with curve frames).
// --quality prints these two tables alone.
//
//   merge_benchmark [--repeats K] [--data DIR] [--quality]
#include "benchmark_support.h"

#include <Poisson_mesh_editing/Poisson_merger.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
using PME::Point_matrix;
using PME::Triangle;
using PME::Triangle_soup;

namespace {

struct Seam_quality
{
  double min_angle = 180.0, crease_mean = 0.0, crease_max = 0.0, crease_min = 180.0, crease_sd = 0.0;
};

Seam_quality seam_quality(const PME::Poisson_merger<>& m, const Point_matrix& X)
{
  Seam_quality q;
  const std::size_t S = m.report().seam_vertices;
  std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> at;
  for(const Triangle& t : m.triangles())
  {
    const Eigen::Vector3d p[3] = {X.row(t[0]), X.row(t[1]), X.row(t[2])};
    const bool on = std::size_t(t[0]) < S || std::size_t(t[1]) < S || std::size_t(t[2]) < S;
    for(int c = 0; c < 3 && on; ++c)
    {
      const Eigen::Vector3d u = (p[(c + 1) % 3] - p[c]).normalized(), v = (p[(c + 2) % 3] - p[c]).normalized();
      q.min_angle = std::min(q.min_angle, std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180.0 / M_PI);
    }
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    for(int c = 0; c < 3; ++c)
    {
      const int a = t[c], b = t[(c + 1) % 3];
      if(std::size_t(a) < S && std::size_t(b) < S) at[{std::min(a, b), std::max(a, b)}].push_back(n);
    }
  }
  int count = 0;
  for(const auto& e : at)
    if(e.second.size() == 2)
    {
      const double a = std::acos(std::clamp(e.second[0].dot(e.second[1]), -1.0, 1.0)) * 180.0 / M_PI;
      q.crease_mean += a;
      q.crease_sd += a * a;
      q.crease_max = std::max(q.crease_max, a);
      q.crease_min = std::min(q.crease_min, a);
      ++count;
    }
  if(count) q.crease_mean /= count;
  if(count) q.crease_sd = std::sqrt(std::max(0.0, q.crease_sd / count - q.crease_mean * q.crease_mean));
  return q;
}

// Largest step of the mean radius per latitude ring over the median step.
double profile_ratio(const PME::Poisson_merger<>& m, const Point_matrix& X, const Triangle_soup& up,
                     const Triangle_soup& low, double scale, int n_lat)
{
  std::map<long, std::map<int, double>> rings;
  const Triangle_soup* parts[2] = {&up, &low};
  for(int side = 0; side < 2; ++side)
    for(std::size_t v = 0; v < parts[side]->points.size(); ++v)
    {
      const Eigen::Vector3d p = parts[side]->points[v] / (side ? scale : 1.0);
      const int w = m.merged_vertex(side, v);
      rings[std::lround(std::asin(std::clamp(p.z(), -1.0, 1.0)) / (M_PI / n_lat))][w] = X.row(w).norm();
    }
  std::vector<double> prof, steps;
  for(const auto& r : rings)
  {
    double s = 0.0;
    for(const auto& e : r.second) s += e.second;
    prof.push_back(s / double(r.second.size()));
  }
  for(std::size_t i = 0; i + 1 < prof.size(); ++i) steps.push_back(std::abs(prof[i + 1] - prof[i]));
  std::vector<double> sorted = steps;
  std::sort(sorted.begin(), sorted.end());
  return *std::max_element(steps.begin(), steps.end()) / sorted[sorted.size() / 2];
}

Mesh to_mesh(const Triangle_soup& s)
{
  Mesh m;
  PME::soup_to_mesh(s, m);
  return m;
}

void run_case(const char* name, const Mesh& a, const Mesh& b, PME::Merge_settings s, int repeats,
              const std::function<double(const PME::Poisson_merger<>&, const Point_matrix&)>& extra = {})
{
  double times[2][3];
  for(int naive = 0; naive < 2; ++naive)
  {
    s.mode = naive ? PME::Editing_mode::Naive : PME::Editing_mode::Propagated;
    std::unique_ptr<PME::Poisson_merger<>> m;
    times[naive][0] = pme_bench::best_time(repeats, [&] {
      m = std::make_unique<PME::Poisson_merger<>>(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
    });
    const double w = m->weight();
    Point_matrix X;
    times[naive][1] = pme_bench::best_time(1, [&] { X = m->compute(); });
    m->set_weight(w > 0.5 ? w - 0.25 : w + 0.25);
    times[naive][2] = pme_bench::best_time(repeats, [&] { m->compute(); });
    m->set_weight(w);
    X = m->compute();
    const PME::Merge_report& r = m->report();
    const Seam_quality q = seam_quality(*m, X);
    std::printf("%-7s %-10s %8zu %6zu %7zu | %8.3f %8.3f %8.4f | %7zu %9.1f %8.1f %8.1f", name,
                naive ? "naive" : "propagated", r.vertices, r.boundary_a_vertices, r.boundary_b_vertices,
                times[naive][0], times[naive][1], times[naive][2], r.flipped_faces, q.min_angle, q.crease_mean,
                q.crease_max);
    if(extra) std::printf(" %10.2f", extra(*m, X));
    std::printf("\n");
  }
  std::printf("%-7s ratios propagated / naive: construction %.2f, first compute %.2f, next compute %.2f\n", name,
              times[0][0] / times[1][0], times[0][1] / times[1][1], times[0][2] / times[1][2]);
}

// Shape of the merged faces: the smallest angle at the seam (faces with a
// seam vertex) and overall, and how many faces at the seam have an angle
// under 10 degrees.
struct Face_shapes
{
  double seam_min = 180.0, all_min = 180.0;
  double part_min[2] = {180.0, 180.0}; // at the seam, faces of A / of B
  std::size_t under_10 = 0;
};

Face_shapes face_shapes(const PME::Poisson_merger<>& m, const Point_matrix& X)
{
  Face_shapes q;
  const std::size_t S = m.report().seam_vertices;
  for(const Triangle& t : m.triangles())
  {
    const double smallest = PME::smallest_angle(X.row(t[0]), X.row(t[1]), X.row(t[2])) * 180.0 / M_PI;
    q.all_min = std::min(q.all_min, smallest);
    if(std::size_t(t[0]) < S || std::size_t(t[1]) < S || std::size_t(t[2]) < S)
    {
      q.seam_min = std::min(q.seam_min, smallest);
      double& pm = q.part_min[m.face_parts()[std::size_t(&t - m.triangles().data())] != 0];
      pm = std::min(pm, smallest);
      q.under_10 += smallest < 10.0; // at the seam: faces the inputs did not have
    }
  }
  return q;
}

// Seam quality of one case at the given weights (negative: the automatic
// weight), propagated mode; the time of the construction and the first compute.
void quality_case(const char* name, const Mesh& a, const Mesh& b, PME::Merge_settings s, const std::vector<double>& weights)
{
  const auto start = std::chrono::steady_clock::now();
  PME::Poisson_merger<> m(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
  for(double w : weights)
  {
    if(w >= 0.0) m.set_weight(w);
    const Point_matrix X = m.compute();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Face_shapes q = face_shapes(m, X);
    const Seam_quality c = seam_quality(m, X);
    std::printf("%-10s %6.2f %8zu %7zu | %9.2f %7.2f %7.2f %9.2f %8zu %8zu | %7.1f %7.1f | %7.3f  %s\n", name, m.weight(),
                m.report().vertices, m.report().seam_vertices, q.seam_min, q.part_min[0], q.part_min[1], q.all_min,
                q.under_10, m.report().flipped_faces, c.crease_mean, c.crease_max, seconds,
                m.report().exact_cut ? "exact cut" : (s.correspondence == PME::Seam_correspondence::Projection ||
                                                      s.correspondence == PME::Seam_correspondence::Cylindrical_mapping
                                                        ? "edges" : ""));
  }
}

// The settings before the exact cut and the seam flips (the rows marked "edges").
PME::Merge_settings before(PME::Merge_settings s)
{
  s.exact_cut = false;
  s.seam_flip_rings = 0;
  return s;
}

// A projection case (along -z), with the exact cut and without.
void projection_quality(const char* name, const Mesh& a, const Mesh& b, double radius)
{
  PME::Merge_settings s;
  s.correspondence = PME::Seam_correspondence::Projection;
  s.propagation.influence_radius = radius;
  quality_case(name, a, b, s, {-1.0});
  quality_case(name, a, b, before(s), {-1.0});
}

// The seam-quality cases, with and without the exact cut and flips: seconds in all.
void quality_table()
{
  std::printf("\n%-10s %6s %8s %7s | %9s %7s %7s %9s %8s %8s | %7s %7s | %7s\n", "case", "weight", "vertices", "seam",
              "seam min", "of A", "of B", "all min", "< 10 deg", "folded", "crease", "crease", "time");
  std::printf("%-10s %6s %8s %7s | %9s %7s %7s %9s %8s %8s | %7s %7s | %7s\n", "", "", "", "", "deg", "deg", "deg", "deg",
              "at seam", "", "mean", "max", "s");
  {
    // the density pairs: an open tube (radius 0.31, capped) cast down onto a
    // bumpy plane, denser than B, coarser than B, and both dense
    auto tube = [](int around, int along) { return to_mesh(PME::make_open_tube(around, along, 0.31, 0.15, 0.6)); };
    auto bumps = [](int n) {
      return to_mesh(PME::make_height_field(n, 1.0, [](double x, double y) { return 0.06 * std::sin(2.2 * x) * std::cos(1.7 * y); }));
    };
    PME::Merge_settings s;
    s.correspondence = PME::Seam_correspondence::Projection;
    s.propagation.influence_radius = 0.5;
    quality_case("120x30/40", tube(120, 30), bumps(40), s, {-1.0});
    quality_case("16x12/160", tube(16, 12), bumps(160), s, {-1.0});
    quality_case("120x30/160", tube(120, 30), bumps(160), s, {-1.0});
  }
  // a 24-gon tube of radius 0.27 cast down onto an 80 x 80 bumpy plane
  projection_quality("tube24", to_mesh(PME::make_open_tube(24, 8, 0.27, 0.15, 0.6)),
                     to_mesh(PME::make_height_field(80, 1.0, [](double x, double y) { return 0.05 * std::sin(2.2 * x) * std::cos(1.7 * y); })),
                     0.5);
  {
    // the chapter's figure: a dome of radius 0.6 facing +x wrapped onto an open cylinder of radius 1
    Triangle_soup dome = PME::select_faces(PME::make_uv_sphere(16, 24, 0.6), [](const Eigen::Vector3d& c) { return c.z() > 0.0; });
    for(Eigen::Vector3d& p : dome.points) p = Eigen::Vector3d(1.4 + p.z(), p.y(), -p.x());
    PME::Merge_settings s;
    s.correspondence = PME::Seam_correspondence::Cylindrical_mapping;
    const Mesh a = to_mesh(dome), b = to_mesh(PME::make_open_tube(40, 16, 1.0, -1.2, 2.4, false));
    quality_case("cylinder", a, b, s, {-1.0});
    quality_case("cylinder", a, b, before(s), {-1.0});
  }
  // the main table's tube on the 300 x 300 field
  projection_quality("tube300", to_mesh(PME::make_open_tube(96, 96, 0.5, 0.2, 1.5)),
                     to_mesh(PME::make_height_field(300, 2.0, [](double x, double y) { return 0.06 * std::sin(2 * x) * std::cos(1.5 * y); })),
                     1.0);
  {
    // jagged: two spheres of different resolution cut along different zigzags
    // (amplitudes 0.12 and 0.08, ring spacings about 0.10 and 0.14), the lower one 1.2 times larger
    const Triangle_soup fine = PME::make_uv_sphere(30, 48), coarse = PME::make_uv_sphere(22, 31);
    auto zig = [](const Eigen::Vector3d& c, double amp, double freq) { return c.z() - amp * std::sin(freq * std::atan2(c.y(), c.x())); };
    const Triangle_soup top = PME::select_faces(fine, [&](const Eigen::Vector3d& c) { return zig(c, 0.12, 7.0) > 0.0; });
    Triangle_soup bottom = PME::select_faces(coarse, [&](const Eigen::Vector3d& c) { return zig(c, 0.08, 5.0) < 0.0; });
    for(Eigen::Vector3d& p : bottom.points) p *= 1.2;
    quality_case("jagged", to_mesh(top), to_mesh(bottom), PME::Merge_settings(), {0.0, 0.25, 0.5, 0.75, 1.0});
  }
}

// Seam frames on non-planar seams, from the surfaces' normals against from
// the curves' mean planes only: a tube (32-gon, radius 0.4) cast down onto
// saddles z = c (x^2 - y^2) (the seam is a saddle-shaped curve: the surface
// leans by up to atan(0.8 c) about it), and the chapter's dome wrapped onto a
// cylinder. A tube upright on a plane meets it at 90 degrees all around; the
// spread of the crease (its standard deviation along the seam) is how far
// the tube failed to lean with the saddle.
void frames_table()
{
  std::printf("\n%-12s %-13s | %8s %8s %8s %8s | %7s %9s\n", "case", "frames", "crease", "min", "max", "sd", "flipped",
              "seam min");
  auto row = [](const char* name, const Mesh& a, const Mesh& b, PME::Merge_settings s) {
    for(int surface = 1; surface >= 0; --surface)
    {
      s.surface_frames = surface != 0;
      PME::Poisson_merger<> m(a, Mesh::null_halfedge(), b, Mesh::null_halfedge(), PME::parameters::merge_settings(s));
      const Point_matrix X = m.compute();
      const Seam_quality q = seam_quality(m, X);
      std::printf("%-12s %-13s | %8.1f %8.1f %8.1f %8.2f | %7zu %9.2f\n", name, surface ? "surfaces" : "curve planes",
                  q.crease_mean, q.crease_min, q.crease_max, q.crease_sd, m.report().flipped_faces, q.min_angle);
    }
  };
  const Mesh tube = to_mesh(PME::make_open_tube(32, 12, 0.4, 0.3, 1.2, true));
  for(double c : {0.0, 0.25, 0.5, 1.0})
  {
    PME::Merge_settings s;
    s.correspondence = PME::Seam_correspondence::Projection;
    const std::string name = "saddle " + std::to_string(c).substr(0, 4);
    row(name.c_str(), tube, to_mesh(PME::make_height_field(60, 1.0, [&](double x, double y) { return c * (x * x - y * y); })), s);
  }
  Triangle_soup dome = PME::select_faces(PME::make_uv_sphere(16, 24, 0.6), [](const Eigen::Vector3d& c) { return c.z() > 0.0; });
  for(Eigen::Vector3d& p : dome.points) p = Eigen::Vector3d(1.4 + p.z(), p.y(), -p.x());
  PME::Merge_settings s;
  s.correspondence = PME::Seam_correspondence::Cylindrical_mapping;
  row("cylinder", to_mesh(dome), to_mesh(PME::make_open_tube(40, 16, 1.0, -1.2, 2.4, false)), s);
}

} // namespace

int main(int argc, char** argv)
{
  int repeats = 3;
  bool quality_only = false;
  std::string data = "../shared/data";
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if(arg == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if(arg == "--quality") quality_only = true;
    else if(arg == "--data" && i + 1 < argc) data = argv[++i];
    else
    {
      std::fprintf(stderr, "usage: merge_benchmark [--repeats K] [--data DIR] [--quality]\n");
      return 1;
    }
  }
  if(quality_only)
  {
    try { quality_table(); frames_table(); }
    catch(const PME::Error& e) { std::fprintf(stderr, "merge_benchmark: %s\n", e.what()); return 1; }
    return 0;
  }
  std::printf("%-7s %-10s %8s %6s %7s | %8s %8s %8s | %7s %9s %8s %8s %10s\n", "case", "method", "vertices", "bd A",
              "bd B", "build s", "first s", "next s", "flipped", "min ang", "crease", "crease", "profile");
  std::printf("%-7s %-10s %8s %6s %7s | %8s %8s %8s | %7s %9s %8s %8s %10s\n", "", "", "", "", "", "", "", "", "",
              "seam deg", "mean deg", "max deg", "max/median");
  try
  {
    {
      const int n_lat = 200;
      const Triangle_soup sphere = PME::make_uv_sphere(n_lat, 400);
      const Triangle_soup up = PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0.0; });
      Triangle_soup low = PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() < 0.0; });
      for(Eigen::Vector3d& p : low.points) p *= 1.5;
      run_case("spheres", to_mesh(up), to_mesh(low), PME::Merge_settings(), repeats,
               [&](const PME::Poisson_merger<>& m, const Point_matrix& X) { return profile_ratio(m, X, up, low, 1.5, n_lat); });
    }
    {
      PME::Merge_settings s;
      s.correspondence = PME::Seam_correspondence::Projection;
      s.propagation.influence_radius = 1.0;
      run_case("tube", to_mesh(PME::make_open_tube(96, 96, 0.5, 0.2, 1.5)),
               to_mesh(PME::make_height_field(300, 2.0, [](double x, double y) { return 0.06 * std::sin(2 * x) * std::cos(1.5 * y); })),
               s, repeats);
    }
    const Triangle_soup bunny = pme_bench::read_soup(data + "/standard/bunny.off");
    if(bunny.points.empty()) std::printf("bunny: %s/standard/bunny.off not found, skipped\n", data.c_str());
    else
    {
      double lo = 1e9, hi = -1e9;
      for(const Eigen::Vector3d& p : bunny.points) { lo = std::min(lo, p.y()); hi = std::max(hi, p.y()); }
      const double cut = lo + 0.45 * (hi - lo);
      const Triangle_soup up = PME::select_faces(bunny, [&](const Eigen::Vector3d& c) { return c.y() > cut; });
      Triangle_soup low = PME::select_faces(bunny, [&](const Eigen::Vector3d& c) { return c.y() <= cut; });
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for(const Eigen::Vector3d& p : low.points) centre += p;
      centre /= double(low.points.size());
      for(Eigen::Vector3d& p : low.points) p = centre + 1.3 * (p - centre);
      run_case("bunny", to_mesh(up), to_mesh(low), PME::Merge_settings(), repeats);
    }
    std::function<void()> camel_quality;
    const Triangle_soup camel = pme_bench::read_soup(data + "/standard/camelhead.off");
    if(camel.points.empty()) std::printf("camel: %s/standard/camelhead.off not found, skipped\n", data.c_str());
    else
    {
      // the neck's border: its centre and mean-plane normal (away from the head)
      Mesh head = to_mesh(camel);
      const PME::Indexed_shape part{PME::soup_points(camel), camel.triangles};
      const std::vector<int> neck = PME::choose_border(camel.points.size(), camel.triangles, -1, -1, "camel");
      Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero(), g = Eigen::Vector3d::Zero();
      for(int v : neck) c += part.points.row(v).transpose();
      c /= double(neck.size());
      for(std::size_t i = 0; i < neck.size(); ++i)
        n += (part.points.row(neck[i]).transpose() - c).cross(part.points.row(neck[(i + 1) % neck.size()]).transpose() - c);
      for(Eigen::Index v = 0; v < part.points.rows(); ++v) g += part.points.row(v).transpose();
      g /= double(part.points.rows());
      n.normalize();
      if(n.dot(c - g) < 0.0) n = -n;
      double size = 0.0;
      for(Eigen::Index v = 0; v < part.points.rows(); ++v) size = std::max(size, (part.points.row(v).transpose() - c).norm());
      // a bumpy field 0.15 * size beyond the neck, perpendicular to n
      const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
      Triangle_soup ground = PME::make_height_field(200, 1.5 * size, [&](double x, double y) {
        return 0.03 * size * std::sin(4.0 * x / size) * std::cos(3.0 * y / size);
      });
      for(Eigen::Vector3d& p : ground.points)
      {
        const Eigen::Vector3d q = p;
        p = c + 0.15 * size * n + q.x() * e1 + q.y() * e2 + q.z() * n;
      }
      // the field's normals must face the head (against n): flip it
      for(Triangle& t : ground.triangles) std::swap(t[1], t[2]);
      PME::Merge_settings s;
      s.correspondence = PME::Seam_correspondence::Projection;
      s.direction = n;
      s.propagation.influence_radius = 0.5 * size;
      run_case("camel", head, to_mesh(ground), s, repeats);
      camel_quality = [=] {
        quality_case("camel", head, to_mesh(ground), s, {-1.0});
        quality_case("camel", head, to_mesh(ground), before(s), {-1.0});
      };
    }
    quality_table();
    if(camel_quality) camel_quality();
    frames_table();
  }
  catch(const PME::Error& e)
  {
    std::fprintf(stderr, "merge_benchmark: %s\n", e.what());
    return 1;
  }
  return 0;
}
