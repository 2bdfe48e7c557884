// Deformation against CGAL's Surface_mesh_deformation (ARAP), side by side
// on the same mesh, fixed set, handle set and handle transformation:
//   ours      Poisson_deformation, default settings: the propagated solve
//             (linear weighting, inverse-distance strength, geodesic
//             averaging, Dijkstra) then the as-rigid-as-possible refinement
//             (Anderson-accelerated local-global iterations on the kept
//             factorization, anchored to the propagated rotations where the
//             propagation is trusted, stopped at a relative energy decrease
//             of 1e-3)
//   ours-LG   the same refinement without acceleration (plain local-global)
//   paper     the propagated solve alone (refinement off: Yu et al. 2004)
//   naive     naive Poisson editing (original gradients)
//   SR-5, SR-100     Surface_mesh_deformation<SPOKES_AND_RIMS>, deform(5 or
//                    --arap-iterations, default 100; tolerance 0)
//   SRE-5, SRE-100   Surface_mesh_deformation<SRE_ARAP>, the same
// Cases: CGAL's cactus with its Botsch-Sorkine .sel/.def files (found in
// libcgal-demo's archives, or in --cactus DIR); a generated round bar
// (radius 0.5, length 6, 80 vertices around and 320 rings: 25,682 vertices)
// whose top 5% is shifted sideways by 2 with the bottom 5% fixed (shift),
// or whose top ring is turned 90 degrees about its axis (twist) or about a
// horizontal axis and moved onto the quarter circle (bend: the ends come
// closer, a compressed bend) with the bottom ring fixed; a 120 x 120
// bumpy plane (z = 0.05 sin(2.2 x) cos(1.7 y) over [-1, 1]^2) with its border
// fixed and a central disc (radius 0.15) lifted by 0.5, a quarter of the
// width (plane); a thinner tube (radius 0.35, length 5, 80 around: 14,642
// vertices) whose middle 4/5 is bent onto a quarter circle by its top tenth,
// the bottom tenth fixed (quarter; --quarter-angle and --quarter-radius for
// other bends); and the armadillo of the shared data (--data DIR, default
// ../shared/data) with its head nodded 90 degrees, the rest of the body
// fixed (nod) or only the feet (bow).
// Printed per method: preprocess time (construction, conditions,
// factorization), time per edit (best of --repeats; ours: set the
// transformation, propagate, solve, refine, write the mesh; SMD: set the
// targets, deform), refinement iterations (ours), the largest handle error
// (relative to the bounding-box diagonal), the stretch (distance |H - R| of
// the per-face deformation gradient from its rotation: area-weighted mean,
// root mean square, largest), the volume change, folded faces (turned by
// more than 90 degrees from a neighbour), the largest and the mean distance
// to the analytic twist or bend (relative to the diagonal), the middle
// ring's roundness (its smallest over its largest distance from its
// centroid) and its mean radius over the rest radius, and ratios.
//
// With --write DIR, each case's rest mesh and every method's result are
// written there as OFF files (<case>_rest.off, _ours.off, _paper.off,
// _naive.off, _sr_5.off, _sr_100.off, ...), and a tube's middle ring (its
// vertex indices in order, <case>_ring.txt), for the figure script.
//
//   deform_benchmark [--repeats K] [--bar-around N] [--tube-around N] [--cases LIST] [--cactus DIR]
//                    [--data DIR] [--write DIR] [--arap-iterations N] [--quarter-radius R] [--quarter-angle DEG]
// --bar-around N: vertices around the bar (default 80; 4 N rings); --tube-around N: around the thin tube
// (default 80); --cases: comma-separated among cactus, shift, plane, twist, bend, quarter, nod, bow
// (default all).
#include "benchmark_support.h"

#include <Poisson_mesh_editing/IO/deformation_files.h>
#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/shape_generators.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace PME = Poisson_mesh_editing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using vertex_descriptor = Mesh::Vertex_index;

namespace {

std::string write_dir;    // --write: where the result meshes go (empty: nowhere)
int arap_iterations = 100; // --arap-iterations: the long SMD runs' iteration count

struct Case
{
  std::string name;
  std::string slug;  // file name stem for --write
  PME::Triangle_soup soup;
  std::vector<PME::Selection_status> status;
  Eigen::Matrix4d T;
  PME::Point_matrix exact;  // analytic result, or empty
  std::vector<int> mid_ring; // a tube's middle ring (its roundness is measured), or empty
  double rest_radius = 0.0;  // that ring's radius at rest
};

struct Row
{
  double preprocess = 0.0, edit = 0.0, handle_error = 0.0, mean = 0.0, rms = 0.0, max = 0.0, volume_change = 0.0,
         to_exact = -1.0, to_exact_mean = -1.0, roundness = -1.0, ring_radius = -1.0;
  std::size_t folded = 0;
  int iterations = -1;  // refinement iterations (ours), or SMD's
  bool ok = false;
  PME::Point_matrix X;  // the result's positions
};

PME::Point_matrix points_of(const Mesh& m) { return PME::read_indexed_mesh(m).points; }

void measure(const Case& c, const PME::Point_matrix& X, Row& r)
{
  const PME::Point_matrix X0 = PME::soup_points(c.soup);
  const double diag = PME::bounding_box_diagonal(X0);
  r.ok = X.allFinite();
  r.X = X;
  for(std::size_t i = 0; i < c.status.size(); ++i)
    if(c.status[i] == PME::Selection_status::Handle)
    {
      const Eigen::Vector3d target = c.T.topLeftCorner<3, 3>() * Eigen::Vector3d(X0.row(Eigen::Index(i))) +
                                     c.T.topRightCorner<3, 1>();
      r.handle_error = std::max(r.handle_error, (Eigen::Vector3d(X.row(Eigen::Index(i))) - target).norm() / diag);
    }
  const PME::Distortion dist = PME::deformation_distortion(X0, X, c.soup.triangles);
  r.mean = dist.mean;
  r.rms = dist.rms;
  r.max = dist.max;
  r.folded = PME::folded_faces(X0, X, c.soup.triangles);
  const double v0 = PME::enclosed_volume(X0, c.soup.triangles);
  r.volume_change = std::abs(v0) > 1e-12 ? PME::enclosed_volume(X, c.soup.triangles) / v0 - 1.0 : 0.0;
  if(c.exact.rows() == X.rows())
  {
    r.to_exact = PME::max_vertex_distance(X, c.exact) / diag;
    r.to_exact_mean = (X - c.exact).rowwise().norm().mean() / diag;
  }
  if(!c.mid_ring.empty())
  {
    // The middle ring's roundness: its smallest over its largest distance
    // from its centroid, and their mean against the rest radius.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for(int i : c.mid_ring) centre += X.row(i).transpose();
    centre /= double(c.mid_ring.size());
    double lo = 1e300, hi = 0.0, sum = 0.0;
    for(int i : c.mid_ring)
    {
      const double d = (X.row(i).transpose() - centre).norm();
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      sum += d;
    }
    r.roundness = hi > 0.0 ? lo / hi : 0.0;
    r.ring_radius = sum / double(c.mid_ring.size()) / c.rest_radius;
  }
}

enum class Ours { Default, Plain_local_global, Paper, Naive };

Row run_ours(const Case& c, Ours variant, int repeats)
{
  Mesh m;
  PME::soup_to_mesh(c.soup, m);
  Row r;
  PME::Deformation_settings settings;
  if(variant == Ours::Naive) settings.mode = PME::Editing_mode::Naive;
  if(variant == Ours::Paper) settings.refinement.max_iterations = 0;
  if(variant == Ours::Plain_local_global) settings.refinement.acceleration_depth = 0;
  std::unique_ptr<PME::Poisson_deformation<Mesh>> d;
  std::vector<std::size_t> handles;
  const double t0 = pme_bench::now_seconds();
  d = std::make_unique<PME::Poisson_deformation<Mesh>>(m, PME::parameters::deformation_settings(settings));
  std::vector<bool> fixed(c.status.size()), handle(c.status.size());
  for(std::size_t i = 0; i < c.status.size(); ++i)
  {
    fixed[i] = c.status[i] == PME::Selection_status::Fixed;
    handle[i] = c.status[i] == PME::Selection_status::Handle;
  }
  auto as_vertices = [&](const std::vector<int>& g) {
    std::vector<vertex_descriptor> v;
    for(int i : g) v.push_back(d->vertex(std::size_t(i)));
    return v;
  };
  for(const auto& g : PME::connected_vertex_groups(c.soup.triangles, fixed)) d->add_fixed(as_vertices(g));
  for(const auto& g : PME::connected_vertex_groups(c.soup.triangles, handle))
    handles.push_back(d->add_editable(as_vertices(g)));
  d->prepare();
  r.preprocess = pme_bench::now_seconds() - t0;
  PME::Deformation_report report;
  r.edit = pme_bench::best_time(repeats, [&] {
    for(std::size_t h : handles)
    {
      d->reset(h);
      d->transform(h, c.T);
    }
    report = d->write();
  });
  r.iterations = int(report.refinement_iterations);
  measure(c, points_of(m), r);
  return r;
}

template <CGAL::Deformation_algorithm_tag Tag>
Row run_smd(const Case& c, int iterations, int repeats)
{
  Mesh m;
  PME::soup_to_mesh(c.soup, m);
  Row r;
  using SMD = CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, Tag>;
  std::vector<vertex_descriptor> control;
  std::vector<Kernel::Point_3> targets;
  const double t0 = pme_bench::now_seconds();
  SMD smd(m);
  std::vector<vertex_descriptor> all(vertices(m).begin(), vertices(m).end());
  for(std::size_t i = 0; i < c.status.size(); ++i)
  {
    if(c.status[i] == PME::Selection_status::Fixed) continue;
    smd.insert_roi_vertex(all[i]);
    if(c.status[i] == PME::Selection_status::Handle)
    {
      smd.insert_control_vertex(all[i]);
      control.push_back(all[i]);
      const Kernel::Point_3& p = m.point(all[i]);
      const Eigen::Vector3d q = c.T.topLeftCorner<3, 3>() * Eigen::Vector3d(p.x(), p.y(), p.z()) + c.T.topRightCorner<3, 1>();
      targets.emplace_back(q.x(), q.y(), q.z());
    }
  }
  if(!smd.preprocess()) return r;
  r.preprocess = pme_bench::now_seconds() - t0;
  double best = 1e300;
  for(int k = 0; k < repeats; ++k)
  {
    smd.reset();  // from the rest shape each time (not timed)
    const double t1 = pme_bench::now_seconds();
    for(std::size_t j = 0; j < control.size(); ++j) smd.set_target_position(control[j], targets[j]);
    smd.deform(unsigned(iterations), 0.0);
    best = std::min(best, pme_bench::now_seconds() - t1);
  }
  r.edit = best;
  r.iterations = iterations;
  measure(c, points_of(m), r);
  return r;
}

void run_case(const Case& c, int repeats)
{
  std::size_t counts[3] = {0, 0, 0};
  for(PME::Selection_status s : c.status) ++counts[int(s)];
  std::printf("\n== %s: %zu vertices, %zu faces; %zu fixed, %zu deformable, %zu handle\n", c.name.c_str(),
              c.soup.points.size(), c.soup.triangles.size(), counts[0], counts[1], counts[2]);
  std::printf("%-8s %9s %9s %5s %9s %8s %8s %8s %8s %6s", "method", "preproc s", "edit s", "iter", "handle er",
              "str mean", "str rms", "str max", "volume", "folded");
  if(c.exact.rows() > 0) std::printf(" %9s %9s", "exact max", "exact mn");
  if(!c.mid_ring.empty()) std::printf(" %6s %6s", "round", "radius");
  std::printf("\n");
  const int long_repeats = std::min(repeats, 2);
  struct Named { const char* name; const char* slug; Row row; };
  std::vector<Named> rows;
  rows.push_back({"ours", "ours", run_ours(c, Ours::Default, repeats)});
  rows.push_back({"ours-LG", "ours_lg", run_ours(c, Ours::Plain_local_global, repeats)});
  rows.push_back({"paper", "paper", run_ours(c, Ours::Paper, repeats)});
  rows.push_back({"naive", "naive", run_ours(c, Ours::Naive, repeats)});
  const std::string sr_long = "SR-" + std::to_string(arap_iterations), sre_long = "SRE-" + std::to_string(arap_iterations);
  const std::string sr_slug = "sr_" + std::to_string(arap_iterations), sre_slug = "sre_" + std::to_string(arap_iterations);
  rows.push_back({"SR-5", "sr_5", run_smd<CGAL::SPOKES_AND_RIMS>(c, 5, repeats)});
  rows.push_back({sr_long.c_str(), sr_slug.c_str(), run_smd<CGAL::SPOKES_AND_RIMS>(c, arap_iterations, long_repeats)});
  rows.push_back({"SRE-5", "sre_5", run_smd<CGAL::SRE_ARAP>(c, 5, repeats)});
  rows.push_back({sre_long.c_str(), sre_slug.c_str(), run_smd<CGAL::SRE_ARAP>(c, arap_iterations, long_repeats)});
  auto write = [&](const std::string& method, const PME::Point_matrix& X) {
    if(write_dir.empty() || X.rows() == 0) return;
    const std::string path = write_dir + "/" + c.slug + "_" + method + ".off";
    if(!pme_bench::write_off(path, X, c.soup.triangles)) std::fprintf(stderr, "cannot write %s\n", path.c_str());
  };
  write("rest", PME::soup_points(c.soup));
  if(!write_dir.empty() && !c.mid_ring.empty())
  {
    // the middle ring's vertices, in order around it (the figure script draws the cross-sections)
    std::FILE* f = std::fopen((write_dir + "/" + c.slug + "_ring.txt").c_str(), "w");
    if(f)
    {
      for(int i : c.mid_ring) std::fprintf(f, "%d\n", i);
      std::fclose(f);
    }
  }
  for(const Named& n : rows)
  {
    write(n.slug, n.row.X);
    const Row& r = n.row;
    if(!r.ok) { std::printf("%-8s failed\n", n.name); continue; }
    std::printf("%-8s %9.4f %9.5f %5d %9.2e %8.4f %8.4f %8.4f %+7.2f%% %6zu", n.name, r.preprocess, r.edit,
                r.iterations, r.handle_error, r.mean, r.rms, r.max, 100.0 * r.volume_change, r.folded);
    if(r.to_exact >= 0.0) std::printf(" %9.5f %9.5f", r.to_exact, r.to_exact_mean);
    if(r.roundness >= 0.0) std::printf(" %6.3f %6.3f", r.roundness, r.ring_radius);
    std::printf("\n");
  }
  const Row& ours = rows[0].row;
  const Row& sr = rows[5].row;
  const Row& sre = rows[7].row;
  if(ours.ok && sr.ok && sre.ok)
    std::printf("ratios: stretch mean ours/%s %.3f, ours/%s %.3f; edit time %s/ours %.1fx, %s/ours %.1fx, "
                "SR-5/ours %.1fx; refinement iterations %d accelerated, %d plain\n",
                sr_long.c_str(), ours.mean / sr.mean, sre_long.c_str(), ours.mean / sre.mean, sr_long.c_str(),
                sr.edit / ours.edit, sre_long.c_str(), sre.edit / ours.edit, rows[4].row.edit / ours.edit,
                ours.iterations, rows[1].row.iterations);
}

// Fixed and handle status by a predicate on the rest position.
template <class Predicate>
void select(Case& c, PME::Selection_status status, const Predicate& p)
{
  for(std::size_t i = 0; i < c.soup.points.size(); ++i)
    if(p(c.soup.points[i])) c.status[i] = status;
}

// A capped tube along +z (make_capped_tube) with its middle ring marked.
Case tube(int n_around, int n_along, double radius, double length)
{
  Case c;
  c.soup = PME::make_capped_tube(n_around, n_along, radius, length);
  c.status.assign(c.soup.points.size(), PME::Selection_status::Deformable);
  c.T = Eigen::Matrix4d::Identity();
  for(int k = 0; k < n_around; ++k) c.mid_ring.push_back(n_along / 2 * n_around + k);
  c.rest_radius = radius;
  return c;
}

Case round_bar(int n_around) { return tube(n_around, 4 * n_around, 0.5, 6.0); }

// A thin tube (radius 0.35, length 5; --quarter-radius, --quarter-angle)
// whose bottom and top tenths are fixed and moved: the middle part bends
// onto a circular arc of its length (a quarter circle by default), and the
// top part is placed rigidly where that bend puts it.
double quarter_radius = 0.35, quarter_angle = 90.0;
Case quarter_bend_case(int n_around)
{
  const double radius = quarter_radius, length = 5.0, z0 = 0.5, z1 = 4.5;
  Case c = tube(n_around, int(std::lround(n_around * length / (2.0 * M_PI * radius))), radius, length);
  const double eps = 1e-9;
  select(c, PME::Selection_status::Fixed, [&](const Eigen::Vector3d& p) { return p.z() <= z0 + eps; });
  select(c, PME::Selection_status::Handle, [&](const Eigen::Vector3d& p) { return p.z() >= z1 - eps; });
  const double angle = quarter_angle * M_PI / 180.0, rho = (z1 - z0) / angle;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d end(0, 0, z1), moved_end(rho * (1.0 - std::cos(angle)), 0, z0 + rho * std::sin(angle));
  c.T.topLeftCorner<3, 3>() = R;
  c.T.topRightCorner<3, 1>() = moved_end - R * end;
  c.exact = PME::soup_points(PME::bent_copy(c.soup, angle, z0, z1));
  char name[200];
  std::snprintf(name, sizeof name,
                "thin tube (radius %g, length 5, %d around), the middle 4/5 bent by %g deg by its top tenth (generated)",
                radius, n_around, quarter_angle);
  c.name = name;
  c.slug = "tube_bend";
  return c;
}

Case shift_case(int n_around)
{
  Case c = round_bar(n_around);
  const double eps = 1e-9;
  select(c, PME::Selection_status::Fixed, [&](const Eigen::Vector3d& p) { return p.z() <= 0.3 + eps; });
  select(c, PME::Selection_status::Handle, [&](const Eigen::Vector3d& p) { return p.z() >= 5.7 - eps; });
  c.T(0, 3) = 2.0;
  c.name = "round bar, top 5% shifted sideways by 2 (generated, radius 0.5, length 6)";
  c.slug = "bar_shift";
  return c;
}

Case end_ring_case(int n_around, bool bend)
{
  const double length = 6.0;
  Case c = round_bar(n_around);
  const double eps = 1e-9;
  select(c, PME::Selection_status::Fixed, [&](const Eigen::Vector3d& p) { return p.z() <= eps; });
  select(c, PME::Selection_status::Handle, [&](const Eigen::Vector3d& p) { return p.z() >= length - eps; });
  const Eigen::Vector3d top(0, 0, length);
  Eigen::Matrix3d R;
  Eigen::Vector3d moved_top = top;
  if(bend)
  {
    R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const double rho = length / (M_PI / 2);
    moved_top = Eigen::Vector3d(rho, 0, rho);
    c.exact = PME::soup_points(PME::bent_copy(c.soup, M_PI / 2, length));
  }
  else
  {
    R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    c.exact = PME::soup_points(PME::twisted_copy(c.soup, M_PI / 2, length));
  }
  c.T.topLeftCorner<3, 3>() = R;
  c.T.topRightCorner<3, 1>() = moved_top - R * top;
  c.name = std::string("round bar, top ring ") + (bend ? "bent 90 deg onto the quarter circle" : "twisted 90 deg") +
           " (generated)";
  c.slug = bend ? "bar_bend" : "bar_twist";
  return c;
}

Case plane_case()
{
  Case c;
  c.soup = PME::make_height_field(120, 1.0, [](double x, double y) { return 0.05 * std::sin(2.2 * x) * std::cos(1.7 * y); });
  c.status.assign(c.soup.points.size(), PME::Selection_status::Deformable);
  const double eps = 1e-9;
  select(c, PME::Selection_status::Fixed, [&](const Eigen::Vector3d& p) {
    return std::abs(p.x()) >= 1.0 - eps || std::abs(p.y()) >= 1.0 - eps;
  });
  select(c, PME::Selection_status::Handle, [&](const Eigen::Vector3d& p) { return p.x() * p.x() + p.y() * p.y() <= 0.15 * 0.15; });
  c.T = Eigen::Matrix4d::Identity();
  c.T(2, 3) = 0.5;
  c.name = "bumpy plane 120 x 120, border fixed, central disc lifted by a quarter of the width (generated)";
  c.slug = "plane_lift";
  return c;
}

// The cactus files: from DIR (cactus.off, cactus.sel, cactus.def) or
// extracted from libcgal-demo's archives into a temporary folder.
bool cactus_case(const std::string& dir_option, Case& c)
{
  namespace fs = std::filesystem;
  fs::path dir = dir_option;
  if(dir.empty())
  {
    const fs::path doc = "/usr/share/doc/libcgal-dev";
    if(!fs::exists(doc / "data.tar.gz") || !fs::exists(doc / "examples.tar.gz")) return false;
    dir = fs::temp_directory_path() / ("pme_cactus_" + std::to_string(getpid()));
    fs::create_directories(dir);
    const std::string cmd = "tar -xzf " + (doc / "data.tar.gz").string() + " -C " + dir.string() +
                            " --strip-components=2 data/meshes/cactus.off && tar -xzf " +
                            (doc / "examples.tar.gz").string() + " -C " + dir.string() +
                            " --strip-components=3 examples/Surface_mesh_deformation/data/cactus.sel"
                            " examples/Surface_mesh_deformation/data/cactus.def";
    if(std::system(cmd.c_str()) != 0) return false;
  }
  c.soup = pme_bench::read_soup((dir / "cactus.off").string());
  if(c.soup.triangles.empty()) return false;
  c.status = PME::read_selection_file((dir / "cactus.sel").string(), c.soup.points.size());
  c.T = PME::read_transformation_file((dir / "cactus.def").string());
  c.name = "cactus (CGAL's Botsch-Sorkine files)";
  c.slug = "cactus";
  if(dir_option.empty()) fs::remove_all(dir);
  return true;
}

// A real mesh's part turned: the armadillo's head (the vertices within
// 0.12 of its centre) nodded 90 degrees down about the x axis through a
// point under its jaw. "nod": everything farther than 0.25 from the head's
// centre is fixed (the neck between is free); "bow": only the feet (below
// y = -0.5) are fixed, so the whole body bends. From DATA/standard/armadillo.obj.
bool armadillo_case(const std::string& data, bool bow, Case& c)
{
  c.soup = pme_bench::read_soup(data + "/standard/armadillo.obj");
  if(c.soup.triangles.empty()) return false;
  c.status.assign(c.soup.points.size(), PME::Selection_status::Deformable);
  const Eigen::Vector3d centre(0.0, 0.3, 0.2), pivot(0.0, 0.2, 0.15);
  select(c, PME::Selection_status::Fixed,
         [&](const Eigen::Vector3d& p) { return bow ? p.y() < -0.5 : (p - centre).norm() > 0.25; });
  select(c, PME::Selection_status::Handle, [&](const Eigen::Vector3d& p) { return (p - centre).norm() < 0.12; });
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  c.T = Eigen::Matrix4d::Identity();
  c.T.topLeftCorner<3, 3>() = R;
  c.T.topRightCorner<3, 1>() = pivot - R * pivot;
  c.name = bow ? "armadillo (shared data), head nodded 90 deg down, only the feet fixed (the body bows)"
               : "armadillo (shared data), head nodded 90 deg down about a point under the jaw, the body fixed";
  c.slug = bow ? "armadillo_bow" : "armadillo_nod";
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  int repeats = 5, bar_around = 80, tube_around = 80;
  std::string data = "../shared/data", cactus_dir, cases = "cactus,shift,plane,twist,bend,quarter,nod,bow";
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if(a == "--bar-around" && i + 1 < argc) bar_around = std::max(8, std::atoi(argv[++i]));
    else if(a == "--cases" && i + 1 < argc) cases = argv[++i];
    else if(a == "--cactus" && i + 1 < argc) cactus_dir = argv[++i];
    else if(a == "--data" && i + 1 < argc) data = argv[++i];
    else if(a == "--quarter-radius" && i + 1 < argc) quarter_radius = std::atof(argv[++i]);
    else if(a == "--quarter-angle" && i + 1 < argc) quarter_angle = std::atof(argv[++i]);
    else if(a == "--tube-around" && i + 1 < argc) tube_around = std::max(8, std::atoi(argv[++i]));
    else if(a == "--write" && i + 1 < argc) write_dir = argv[++i];
    else if(a == "--arap-iterations" && i + 1 < argc) arap_iterations = std::max(1, std::atoi(argv[++i]));
    else
    {
      std::fprintf(stderr, "usage: deform_benchmark [--repeats K] [--bar-around N] [--tube-around N] [--cases LIST] "
                           "[--cactus DIR] [--data DIR] [--write DIR] [--arap-iterations N] [--quarter-radius R] "
                           "[--quarter-angle DEG]\n");
      return 2;
    }
  }
  if(!(quarter_radius > 0.0 && quarter_radius < 2.0) || !(quarter_angle > 0.0 && quarter_angle <= 180.0))
  {
    std::fprintf(stderr, "deform_benchmark: --quarter-radius must be in (0, 2) and --quarter-angle in (0, 180]\n");
    return 2;
  }
  auto wanted = [&](const std::string& name) { return ("," + cases + ",").find("," + name + ",") != std::string::npos; };
  std::printf("SMD: CGAL Surface_mesh_deformation, ROI = every vertex not fixed, deform(5 and %d iterations, "
              "tolerance 0), from the rest shape each time\n", arap_iterations);
  Case cactus;
  if(wanted("cactus"))
  {
    if(cactus_case(cactus_dir, cactus)) run_case(cactus, repeats);
    else std::printf("cactus files not found (apt-get install libcgal-demo, or --cactus DIR): skipped\n");
  }
  if(wanted("shift")) run_case(shift_case(bar_around), repeats);
  if(wanted("plane")) run_case(plane_case(), repeats);
  if(wanted("twist")) run_case(end_ring_case(bar_around, false), repeats);
  if(wanted("bend")) run_case(end_ring_case(bar_around, true), repeats);
  if(wanted("quarter")) run_case(quarter_bend_case(tube_around), repeats);
  for(const bool bow : {false, true})
    if(wanted(bow ? "bow" : "nod"))
    {
      Case arm;
      if(armadillo_case(data, bow, arm)) run_case(arm, repeats);
      else std::printf("%s/standard/armadillo.obj not found (--data DIR): skipped\n", data.c_str());
    }
  return 0;
}
