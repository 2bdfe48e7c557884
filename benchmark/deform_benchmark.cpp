// Deformation against CGAL's Surface_mesh_deformation (ARAP), side by side
// on the same mesh, fixed set, handle set and handle transformation:
//   ours      Poisson_deformation, default settings (linear weighting,
//             linear strength, order-independent averaging, Dijkstra)
//   ours-R3   the same with 3 rotation refinements (our addition: each face's
//             rotation re-read from the last solution, solved again)
//   naive     the same with naive Poisson editing (original gradients)
//   SR-ARAP   Surface_mesh_deformation<SPOKES_AND_RIMS>, deform(--arap-iterations, default 5)
//   SRE-ARAP  Surface_mesh_deformation<SRE_ARAP>, deform(--arap-iterations, default 5)
// Cases: CGAL's cactus with its Botsch-Sorkine .sel/.def files (found in
// libcgal-demo's archives, or in --cactus DIR), and a generated square bar
// (about 100K vertices, eight times as long as wide) whose top is turned 90
// degrees about its axis (twist) or about a horizontal axis and moved onto
// the quarter circle (bend); its bottom is fixed.
// Printed per method: preprocess time (construction, conditions,
// factorization), time per edit (best of --repeats; ours: set the
// transformation, propagate, solve, write the mesh; SMD: set the targets,
// deform), the largest handle error (relative to the bounding-box
// diagonal), the distortion (distance of the per-face deformation gradient
// from a rotation: area-weighted mean, root mean square, largest), the
// volume change, the largest distance to the
// analytic twist or bend (bar only), and ratios of SMD's times to ours.
//
// With --write DIR, each case's rest mesh and every method's result are
// written there as OFF files (<case>_rest.off, _ours.off, _naive.off,
// _sr_arap.off, ...), for the figure script.
//
// --arap-iterations N (default 5) sets the ARAP iterations per edit.
//
//   deform_benchmark [--repeats K] [--bar-side N] [--cactus DIR] [--write DIR] [--arap-iterations N]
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

std::string write_dir; // --write: where the result meshes go (empty: nowhere)
int arap_iterations = 5; // --arap-iterations: Surface_mesh_deformation::deform's iteration count

struct Case
{
  std::string name;
  std::string slug;  // file name stem for --write
  PME::Triangle_soup soup;
  std::vector<PME::Selection_status> status;
  Eigen::Matrix4d T;
  PME::Point_matrix exact;  // analytic result, or empty
};

struct Row
{
  double preprocess = 0.0, edit = 0.0, handle_error = 0.0, distortion = 0.0, rms = 0.0, max_distortion = 0.0, volume_change = 0.0, to_exact = -1.0;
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
  r.distortion = dist.mean;
  r.rms = dist.rms;
  r.max_distortion = dist.max;
  r.volume_change = PME::enclosed_volume(X, c.soup.triangles) / PME::enclosed_volume(X0, c.soup.triangles) - 1.0;
  if(c.exact.rows() == X.rows()) r.to_exact = PME::max_vertex_distance(X, c.exact) / diag;
}

Row run_ours(const Case& c, bool naive, int repeats, int refinements = 0)
{
  Mesh m;
  PME::soup_to_mesh(c.soup, m);
  Row r;
  PME::Deformation_settings settings;
  if(naive) settings.mode = PME::Editing_mode::Naive;
  settings.rotation_refinements = refinements;
  std::unique_ptr<PME::Poisson_deformation<Mesh>> d;
  std::vector<std::size_t> handles;
  const double t0 = pme_bench::now_seconds();
  d = std::make_unique<PME::Poisson_deformation<Mesh>>(m, settings);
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
  r.edit = pme_bench::best_time(repeats, [&] {
    for(std::size_t h : handles)
    {
      d->reset(h);
      d->transform(h, c.T);
    }
    d->deform();
  });
  measure(c, points_of(m), r);
  return r;
}

template <CGAL::Deformation_algorithm_tag Tag>
Row run_smd(const Case& c, int repeats)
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
    smd.deform(unsigned(arap_iterations), 0.0);
    best = std::min(best, pme_bench::now_seconds() - t1);
  }
  r.edit = best;
  measure(c, points_of(m), r);
  return r;
}

void run_case(const Case& c, int repeats)
{
  std::size_t counts[3] = {0, 0, 0};
  for(PME::Selection_status s : c.status) ++counts[int(s)];
  std::printf("\n== %s: %zu vertices, %zu faces; %zu fixed, %zu deformable, %zu handle\n", c.name.c_str(),
              c.soup.points.size(), c.soup.triangles.size(), counts[0], counts[1], counts[2]);
  std::printf("%-9s %10s %10s %10s %10s %10s %10s %10s %10s\n", "method", "preproc s", "edit s", "handle err",
              "dist mean", "dist rms", "dist max", "volume chg", "to exact");
  const Row ours = run_ours(c, false, repeats);
  const Row refined = run_ours(c, false, repeats, 3);
  const Row naive = run_ours(c, true, repeats);
  const Row sr = run_smd<CGAL::SPOKES_AND_RIMS>(c, repeats);
  const Row sre = run_smd<CGAL::SRE_ARAP>(c, repeats);
  auto write = [&](const char* method, const PME::Point_matrix& X) {
    if(write_dir.empty() || X.rows() == 0) return;
    const std::string path = write_dir + "/" + c.slug + "_" + method + ".off";
    if(!pme_bench::write_off(path, X, c.soup.triangles)) std::fprintf(stderr, "cannot write %s\n", path.c_str());
  };
  write("rest", PME::soup_points(c.soup));
  write("ours", ours.X);
  write("ours_r3", refined.X);
  write("naive", naive.X);
  write("sr_arap", sr.X);
  write("sre_arap", sre.X);
  auto print = [](const char* name, const Row& r) {
    if(!r.ok) { std::printf("%-9s failed\n", name); return; }
    std::printf("%-9s %10.4f %10.5f %10.2e %10.5f %10.5f %10.4f %+10.4f", name, r.preprocess, r.edit, r.handle_error,
                r.distortion, r.rms, r.max_distortion, r.volume_change);
    if(r.to_exact >= 0.0) std::printf(" %10.5f", r.to_exact);
    std::printf("\n");
  };
  print("ours", ours);
  print("ours-R3", refined);
  print("naive", naive);
  print("SR-ARAP", sr);
  print("SRE-ARAP", sre);
  if(ours.ok && sr.ok && sre.ok)
    std::printf("ratios to ours: edit time SR-ARAP %.1fx, SRE-ARAP %.1fx; preprocess SR-ARAP %.2fx, SRE-ARAP %.2fx; "
                "mean distortion SR-ARAP/ours %.2f, SRE-ARAP/ours %.2f, naive/ours %.2f; rms distortion SR-ARAP/ours %.2f, "
                "SRE-ARAP/ours %.2f, naive/ours %.2f\n",
                sr.edit / ours.edit, sre.edit / ours.edit, sr.preprocess / ours.preprocess,
                sre.preprocess / ours.preprocess, sr.distortion / ours.distortion, sre.distortion / ours.distortion,
                naive.distortion / ours.distortion, sr.rms / ours.rms, sre.rms / ours.rms, naive.rms / ours.rms);
}

Case bar_case(int n_side, bool bend)
{
  const double width = 1.0, length = 8.0;
  const int n_along = 8 * n_side;
  Case c;
  c.soup = PME::make_square_bar(n_side, n_along, width, length);
  const int ring = 4 * n_side;
  c.status.assign(c.soup.points.size(), PME::Selection_status::Deformable);
  for(int k = 0; k < ring; ++k)
  {
    c.status[std::size_t(k)] = PME::Selection_status::Fixed;
    c.status[std::size_t(n_along * ring + k)] = PME::Selection_status::Handle;
  }
  c.status[std::size_t((n_along + 1) * ring)] = PME::Selection_status::Fixed;       // bottom centre
  c.status[std::size_t((n_along + 1) * ring + 1)] = PME::Selection_status::Handle;  // top centre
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
  c.T = Eigen::Matrix4d::Identity();
  c.T.topLeftCorner<3, 3>() = R;
  c.T.topRightCorner<3, 1>() = moved_top - R * top;
  c.name = std::string("bar ") + (bend ? "bend" : "twist") + " 90 deg (generated, 1 x 1 x 8)";
  c.slug = bend ? "bar_bend" : "bar_twist";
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

} // namespace

int main(int argc, char** argv)
{
  int repeats = 5, bar_side = 56;
  std::string cactus_dir;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if(a == "--bar-side" && i + 1 < argc) bar_side = std::max(1, std::atoi(argv[++i]));
    else if(a == "--cactus" && i + 1 < argc) cactus_dir = argv[++i];
    else if(a == "--write" && i + 1 < argc) write_dir = argv[++i];
    else if(a == "--arap-iterations" && i + 1 < argc) arap_iterations = std::max(1, std::atoi(argv[++i]));
    else
    {
      std::fprintf(stderr, "usage: deform_benchmark [--repeats K] [--bar-side N] [--cactus DIR] [--write DIR] [--arap-iterations N]\n");
      return 2;
    }
  }
  std::printf("SMD: CGAL Surface_mesh_deformation, ROI = every vertex not fixed, deform(%d iterations, tolerance 0)\n", arap_iterations);
  Case cactus;
  if(cactus_case(cactus_dir, cactus)) run_case(cactus, repeats);
  else std::printf("cactus files not found (apt-get install libcgal-demo, or --cactus DIR): skipped\n");
  run_case(bar_case(bar_side, false), repeats);
  run_case(bar_case(bar_side, true), repeats);
  return 0;
}
