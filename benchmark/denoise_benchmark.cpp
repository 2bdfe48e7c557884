// Denoising against the peers, on every noisy / ground-truth pair of the
// data folder (denoise/<name>/clean.obj + noisy_<level>.obj) and on a
// generated noisy cube, Gaussian and impulsive:
//   ours      denoise_by_normals, default settings (screened anchoring)
//   ours-C    the same with constrained anchoring (nothing constrained: the
//             barycentre is kept), for the anchoring comparison
//   ours-R    the same filter with the paper's face maps (minimal rotations)
//   ours-O    the paper's range weight (own normals: Bilateral_normal_filter)
//             at its best setting: sigma_r 0.1 pi, sigma_s 1.5, 10 iterations
//   SDF-it    MeshSDFilter, MeshNormalDenoising, its default parameters,
//             iterative vertex update (as its own denoising program: the
//             mesh normalized to a unit bounding-box diagonal, then restored)
//   SDF-P     the same with its Poisson vertex update
//   SDFo-it, SDFo-P  the same with its denoising program's options as
//             AliceVision ships them (lambda 2, eta 1.5, mu 1.5, nu 0.3)
//   BNF, GNF, L0  the Guided Denoising code (bilateral normal filtering,
//             guided mesh normal filtering, L0 minimization) at its default
//             parameters, L0's alpha and lambda from the unsigned mean
//             dihedral angle (guided_denoising_peer.cpp), when configured
//             with PME_GUIDED_DENOISING_SOURCE
//   smooth    CGAL smooth_shape with a direct solver (SimplicialLDLT), the
//             best of a few time steps (in mean edge length squared)
// For each: mean normal error (degrees), mean vertex distance (mean edge
// lengths), flipped faces, time, peak memory (each method runs in its own
// process); then ratios to ours.
//
// Then noisy spheres of the sizes given (vertices; default 100000) for
// the scaling (one run each; smooth_shape at 0.25 edge^2, 1 iteration):
// cube spheres (make_cube_sphere: faces of one size), or UV spheres with
// --mesh uv (their poles' rings of tiny faces put up to thousands of faces
// in one face's neighbourhood, more as the mesh grows).
//
// Beyond --peers-up-to vertices (default 200000) only ours and smooth_shape
// run; beyond --smooth-up-to vertices (default: no limit) ours alone (its
// direct solver's factor grows past this machine's memory at 10M).
//
// With --write DIR, every case's noisy, clean and result meshes are written
// there as OFF files (<case>_noisy.off, _clean.off, _ours.off, _sdf_it.off,
// _sdf_p.off, _sdfo_it.off, _sdfo_p.off, _bnf.off, _gnf.off, _l0.off, _smooth.off), for the figure
// script; --sizes "" runs no sphere.
//
//   denoise_benchmark [--data DIR] [--repeats K] [--sizes N1,N2,...] [--peers-up-to N] [--smooth-up-to N]
//                     [--write DIR] [--mesh cube|uv]

#include "benchmark_support.h"

#include <Poisson_mesh_editing/compare_meshes.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/shape_generators.h>
#include <Poisson_mesh_editing/shape_measures.h>
#include <Poisson_mesh_editing/normal_filters/Bilateral_normal_filter.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>
#include <CGAL/Surface_mesh.h>

#ifdef PME_HAVE_MESHSDFILTER
#include <MeshSDFilter/MeshNormalDenoising.h>
#endif
#ifdef PME_HAVE_GUIDED_DENOISING
#include "guided_denoising_peer.h"
#endif

#include <Eigen/SparseCholesky>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace PME = Poisson_mesh_editing;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

std::string write_dir; // --write: where the result meshes go (empty: nowhere)

struct Result
{
  PME::Point_matrix X;  // the result's positions
  PME::Mesh_comparison c;
  double seconds = 0.0;
  bool ok = false;
  double peak = -1.0;   // MiB, of the process that ran it (isolated())
  double step = 0.0;    // smooth_shape: the time step and iterations chosen
  int iterations = 0;
  std::string solver;   // ours: the solver the report names
};

// `run` in a child process, so that its peak memory is its own; the
// result comes back whole through a pipe.
Result isolated(const std::function<Result()>& run)
{
  static_assert(std::is_trivially_copyable<PME::Mesh_comparison>::value, "sent as bytes");
  std::string bytes;
  const double peak = pme_bench::run_isolated_returning([&] {
    const Result r = run();
    std::string b;
    auto put = [&](const void* p, std::size_t n) { b.append(static_cast<const char*>(p), n); };
    const Eigen::Index rows = r.X.rows();
    put(&r.c, sizeof r.c);
    put(&r.seconds, sizeof r.seconds);
    put(&r.ok, sizeof r.ok);
    put(&r.step, sizeof r.step);
    put(&r.iterations, sizeof r.iterations);
    const std::size_t length = r.solver.size();
    put(&length, sizeof length);
    put(r.solver.data(), length);
    put(&rows, sizeof rows);
    put(r.X.data(), sizeof(double) * std::size_t(3 * rows));
    return b;
  }, bytes);
  Result r;
  std::size_t at = 0;
  auto get = [&](void* p, std::size_t n) {
    if(at + n > bytes.size()) return false;
    std::memcpy(p, bytes.data() + at, n);
    at += n;
    return true;
  };
  Eigen::Index rows = 0;
  std::size_t length = 0;
  if(peak < 0.0 || !get(&r.c, sizeof r.c) || !get(&r.seconds, sizeof r.seconds) || !get(&r.ok, sizeof r.ok) ||
     !get(&r.step, sizeof r.step) || !get(&r.iterations, sizeof r.iterations) || !get(&length, sizeof length) ||
     length > bytes.size() - at)
    return Result(); // failed: ok is false
  r.solver.assign(bytes.data() + at, length);
  at += length;
  if(!get(&rows, sizeof rows) || rows < 0 || bytes.size() - at != sizeof(double) * std::size_t(3 * rows))
    return Result();
  r.X.resize(rows, 3);
  get(r.X.data(), sizeof(double) * std::size_t(3 * rows));
  r.peak = peak;
  return r;
}

// Best time of `filter(mesh)` on fresh copies of the noisy mesh, and the
// result's figures against the clean shape.
template <class Filter>
Result time_on_copies(const PME::Triangle_soup& noisy, const PME::Point_matrix& clean, int repeats, const Filter& filter)
{
  Mesh m;
  PME::soup_to_mesh(noisy, m);
  PME::Point_matrix X;
  Result r;
  r.seconds = pme_bench::best_time(repeats, [&] {
    Mesh work = m;
    filter(work);
    X = PME::read_indexed_mesh(work).points;
  });
  r.c = PME::compare_shapes(X, clean, noisy.triangles);
  r.ok = X.allFinite();
  r.X = X;
  return r;
}

Result run_ours(const PME::Triangle_soup& noisy, const PME::Point_matrix& clean, const PME::Normal_filter_settings& st,
                int repeats)
{
  std::string solver;
  Result r = time_on_copies(noisy, clean, repeats,
                            [&](Mesh& m) {
                              const PME::Filter_report rep = PME::denoise_by_normals(m, PME::parameters::filter_settings(st));
                              solver = rep.filter + "; " + rep.solver;
                            });
  r.solver = solver;
  return r;
}

Result run_smooth_shape(const PME::Triangle_soup& noisy, const PME::Point_matrix& clean, double mean_edge, int repeats,
                        bool sweep)
{
  using LDLT = CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>;
  Result best;
  const std::vector<double> steps = sweep ? std::vector<double>{0.25, 1.0, 4.0} : std::vector<double>{0.25};
  const std::vector<int> counts = sweep ? std::vector<int>{1, 3} : std::vector<int>{1};
  for(double step : steps)
    for(int iterations : counts)
    {
      Result r = time_on_copies(noisy, clean, repeats, [&](Mesh& m) {
        PMP::smooth_shape(m, step * mean_edge * mean_edge,
                          CGAL::parameters::number_of_iterations(unsigned(iterations)).sparse_linear_solver(LDLT()));
      });
      r.step = step;
      r.iterations = iterations;
      if(r.ok && (!best.ok || r.c.mean_normal_angle < best.c.mean_normal_angle)) best = r;
    }
  return best;
}

#ifdef PME_HAVE_MESHSDFILTER
Result run_sdfilter(const PME::Triangle_soup& noisy, const PME::Point_matrix& clean, bool poisson, bool program_options,
                    int repeats)
{
  using ::TriMesh; // MeshSDFilter declares its mesh type globally
  TriMesh input;
  std::vector<TriMesh::VertexHandle> vh;
  for(const Eigen::Vector3d& p : noisy.points) vh.push_back(input.add_vertex(TriMesh::Point(p.x(), p.y(), p.z())));
  for(const PME::Triangle& t : noisy.triangles) input.add_face(vh[t[0]], vh[t[1]], vh[t[2]]);

  SDFilter::MeshDenoisingParameters param; // the class's defaults: lambda 10, eta 1, mu 1, nu 1
  if(program_options)
  {
    // The denoising program's options as AliceVision ships MeshSDFilter
    // (its meshDenoising node): lambda 2, eta 1.5, mu 1.5, nu 0.3.
    param.lambda = 2.0;
    param.eta = 1.5;
    param.mu = 1.5;
    param.nu = 0.3;
  }
  if(poisson) param.mesh_update_method = SDFilter::MeshFilterParameters::POISSON_UPDATE;
  PME::Point_matrix X(Eigen::Index(noisy.points.size()), 3);
  Result r;
  std::ostringstream sink; // MeshSDFilter reports on std::cout
  std::streambuf* saved = std::cout.rdbuf(sink.rdbuf());
  r.ok = true;
  r.seconds = pme_bench::best_time(repeats, [&] {
    TriMesh mesh = input, output;
    Eigen::Vector3d centre;
    double scale = 1.0;
    SDFilter::normalize_mesh(mesh, centre, scale);
    SDFilter::MeshNormalDenoising denoiser(mesh);
    if(!denoiser.denoise(param, output)) r.ok = false;
    SDFilter::restore_mesh(output, centre, scale);
    for(std::size_t i = 0; i < noisy.points.size(); ++i)
    {
      const TriMesh::Point p = output.point(TriMesh::VertexHandle(int(i)));
      X.row(Eigen::Index(i)) << p[0], p[1], p[2];
    }
  });
  std::cout.rdbuf(saved);
  r.c = PME::compare_shapes(X, clean, noisy.triangles);
  r.X = X;
  return r;
}
#endif

#ifdef PME_HAVE_GUIDED_DENOISING
// The Guided Denoising code's method at its defaults (guided_denoising_peer.cpp).
Result run_guided_denoising(const PME::Triangle_soup& noisy, const PME::Point_matrix& clean,
                            pme_peer::Guided_denoising_method method, int repeats)
{
  std::vector<double> xyz;
  std::vector<int> tri;
  for(const Eigen::Vector3d& p : noisy.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  for(const PME::Triangle& t : noisy.triangles) tri.insert(tri.end(), {t[0], t[1], t[2]});
  std::vector<double> out;
  Result r;
  r.seconds = pme_bench::best_time(repeats, [&] { out = pme_peer::guided_denoising(xyz, tri, method); });
  if(out.size() != xyz.size()) return r;
  PME::Point_matrix X(Eigen::Index(noisy.points.size()), 3);
  for(Eigen::Index i = 0; i < X.rows(); ++i) X.row(i) << out[std::size_t(3 * i)], out[std::size_t(3 * i + 1)], out[std::size_t(3 * i + 2)];
  r.c = PME::compare_shapes(X, clean, noisy.triangles);
  r.ok = X.allFinite();
  r.X = X;
  return r;
}
#endif

// The case being printed: the volume column compares with its clean shape.
const PME::Triangle_soup* case_soup = nullptr;
const PME::Point_matrix* case_clean = nullptr;

// The volume change from the clean shape, percent (0 for an open mesh).
double volume_change(const PME::Point_matrix& X)
{
  const double v = PME::enclosed_volume(*case_clean, case_soup->triangles);
  return v == 0.0 || X.rows() != case_clean->rows() ? 0.0 : 100.0 * (PME::enclosed_volume(X, case_soup->triangles) / v - 1.0);
}

void print_row(const char* who, const Result& r, const Result& ours, double edge)
{
  if(!r.ok) { std::printf("  %-8s failed\n", who); return; }
  std::printf("  %-8s %8.2f %9.3f %+7.2f %7zu %8.3f %9.0f   %6.2f %6.2f %6.2f\n", who, r.c.mean_normal_angle,
              r.c.mean_vertex_distance / edge, volume_change(r.X), r.c.flipped_faces, r.seconds, r.peak,
              r.c.mean_normal_angle / ours.c.mean_normal_angle, r.c.mean_vertex_distance / ours.c.mean_vertex_distance,
              r.seconds / ours.seconds);
}

void write_result(const std::string& name, const char* method, const PME::Point_matrix& X,
                  const PME::Triangle_soup& soup)
{
  if(write_dir.empty() || X.rows() == 0) return;
  const std::string path = write_dir + "/" + pme_bench::file_slug(name) + "_" + method + ".off";
  if(!pme_bench::write_off(path, X, soup.triangles)) std::fprintf(stderr, "cannot write %s\n", path.c_str());
}

void run_case(const std::string& name, const PME::Triangle_soup& noisy, const PME::Point_matrix& clean, int repeats,
              bool sweep = true, bool variants = true, bool smooth_too = true)
{
  write_result(name, "noisy", PME::soup_points(noisy), noisy);
  write_result(name, "clean", clean, noisy);
  case_soup = &noisy;
  case_clean = &clean;
  const PME::Point_matrix N = PME::soup_points(noisy);
  const PME::Mesh_comparison start = PME::compare_shapes(N, clean, noisy.triangles);
  const double edge = start.mean_edge_length;
  std::printf("%s: %zu vertices, %zu faces; noisy: normal error %.2f deg, distance %.3f edges, volume %+.2f%%\n",
              name.c_str(), noisy.points.size(), noisy.triangles.size(), start.mean_normal_angle,
              start.mean_vertex_distance / edge, volume_change(N));
  std::printf("  %-8s %8s %9s %7s %7s %8s %9s   %6s %6s %6s\n", "method", "err deg", "dist edge", "vol %", "flipped", "time s",
              "peak MiB", "err/us", "dst/us", "t/us");
  const Result ours = isolated([&] { return run_ours(noisy, clean, PME::Normal_filter_settings(), repeats); });
  print_row("ours", ours, ours, edge);
  if(!ours.solver.empty()) std::printf("           (ours: %s)\n", ours.solver.c_str());
  write_result(name, "ours", ours.X, noisy);
  if(!variants)
  {
    if(smooth_too)
      print_row("smooth", isolated([&] { return run_smooth_shape(noisy, clean, edge, repeats, false); }), ours, edge);
    std::printf("           (beyond --peers-up-to vertices: our variants and MeshSDFilter left out%s)\n",
                smooth_too ? "" : "; beyond --smooth-up-to: smooth_shape too");
    std::fflush(stdout);
    return;
  }
  PME::Normal_filter_settings constrained;
  constrained.anchoring = PME::Anchoring::Constrained;
  print_row("ours-C", isolated([&] { return run_ours(noisy, clean, constrained, repeats); }), ours, edge);
  PME::Normal_filter_settings rotation; // the paper's face maps, the same filter
  rotation.face_map = PME::Face_map::Rotation;
  print_row("ours-R", isolated([&] { return run_ours(noisy, clean, rotation, repeats); }), ours, edge);
  PME::Normal_filter_settings own; // the paper's range weight (bilateral, own normals), at its best setting
  PME::Bilateral_normal_filter::Parameters bp;
  bp.sigma_r = 0.1 * 3.14159265358979323846;
  bp.sigma_s = 1.5;
  own.filter = std::make_shared<PME::Bilateral_normal_filter>(bp);
  own.iterations = 10;
  print_row("ours-O", isolated([&] { return run_ours(noisy, clean, own, repeats); }), ours, edge);
#ifdef PME_HAVE_MESHSDFILTER
  const char* sdf_names[4][2] = {{"SDF-it", "sdf_it"}, {"SDF-P", "sdf_p"}, {"SDFo-it", "sdfo_it"}, {"SDFo-P", "sdfo_p"}};
  for(int k = 0; k < 4; ++k)
  {
    const Result sdf = isolated([&] { return run_sdfilter(noisy, clean, (k & 1) != 0, k >= 2, repeats); });
    print_row(sdf_names[k][0], sdf, ours, edge);
    write_result(name, sdf_names[k][1], sdf.X, noisy);
  }
#endif
#ifdef PME_HAVE_GUIDED_DENOISING
  const pme_peer::Guided_denoising_method gd_method[3] = {pme_peer::Guided_denoising_method::Bilateral,
                                                          pme_peer::Guided_denoising_method::Guided,
                                                          pme_peer::Guided_denoising_method::L0};
  const char* gd_names[3][2] = {{"BNF", "bnf"}, {"GNF", "gnf"}, {"L0", "l0"}};
  for(int k = 0; k < 3; ++k)
  {
    const Result peer = isolated([&] { return run_guided_denoising(noisy, clean, gd_method[k], repeats); });
    print_row(gd_names[k][0], peer, ours, edge);
    write_result(name, gd_names[k][1], peer.X, noisy);
  }
#endif
  const Result smooth = isolated([&] { return run_smooth_shape(noisy, clean, edge, repeats, sweep); });
  print_row("smooth", smooth, ours, edge);
  write_result(name, "smooth", smooth.X, noisy);
  if(smooth.ok)
    std::printf("           (smooth_shape: time step %.2f edge^2, %d iterations)\n", smooth.step, smooth.iterations);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = "../shared/data";
  int repeats = 1;
  std::vector<long> sizes{100000};
  long peers_up_to = 200000, smooth_up_to = -1;
  bool uv = false;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--data" && i + 1 < argc) data = argv[++i];
    else if(a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if(a == "--sizes" && i + 1 < argc) sizes = pme_bench::parse_sizes(argv[++i]);
    else if(a == "--peers-up-to" && i + 1 < argc) peers_up_to = std::atol(argv[++i]);
    else if(a == "--smooth-up-to" && i + 1 < argc) smooth_up_to = std::atol(argv[++i]);
    else if(a == "--write" && i + 1 < argc) write_dir = argv[++i];
    else if(a == "--mesh" && i + 1 < argc && (std::string(argv[i + 1]) == "uv" || std::string(argv[i + 1]) == "cube"))
      uv = std::string(argv[++i]) == "uv";
    else
    {
      std::fprintf(stderr, "usage: denoise_benchmark [--data DIR] [--repeats K] [--sizes N1,N2,...] [--peers-up-to N] "
                           "[--smooth-up-to N] [--write DIR] [--mesh cube|uv]\n");
      return 2;
    }
  }
  PME::Normal_filter_settings st;
  std::printf("ours: the automatic filter (guided, its range sigma and solves chosen per mesh: the chosen filter is "
              "printed per case), projection face maps, screening weight %.2f\n", st.screening_weight);
#ifndef PME_HAVE_MESHSDFILTER
  std::printf("(MeshSDFilter not found at configure time: its rows are left out)\n");
#endif
#ifndef PME_HAVE_GUIDED_DENOISING
  std::printf("(the Guided Denoising code not given at configure time, PME_GUIDED_DENOISING_SOURCE: "
              "the BNF, GNF and L0 rows are left out)\n");
#endif

  {
    const PME::Triangle_soup clean = PME::make_cube(20);
    const PME::Triangle_soup noisy = PME::with_gaussian_noise(clean, 0.3 / 20.0, 42);
    run_case("cube (generated, sigma 0.3 edge)", noisy, PME::soup_points(clean), repeats);
  }
  {
    // Impulsive noise: 30% of the vertices, chosen by std::mt19937(8) in
    // order, moved along their normals by a Gaussian of 0.8 edge lengths.
    const PME::Triangle_soup clean = PME::make_cube(20);
    const PME::Triangle_soup moved = PME::with_normal_noise(clean, 0.8 / 20.0, 7);
    PME::Triangle_soup noisy = clean;
    std::mt19937 pick(8);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for(std::size_t i = 0; i < noisy.points.size(); ++i)
      if(u(pick) < 0.3) noisy.points[i] = moved.points[i];
    run_case("cube-impulsive (generated, 30% of the vertices, sigma 0.8 edge)", noisy, PME::soup_points(clean), repeats);
  }

  namespace fs = std::filesystem;
  const fs::path root = fs::path(data) / "denoise";
  if(!fs::is_directory(root)) std::printf("no %s: the real pairs are skipped\n", root.string().c_str());
  std::vector<fs::path> dirs;
  if(fs::is_directory(root))
    for(const auto& e : fs::directory_iterator(root))
      if(e.is_directory()) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  for(const fs::path& dir : dirs)
  {
    const PME::Triangle_soup clean = pme_bench::read_soup((dir / "clean.obj").string());
    if(clean.triangles.empty()) continue;
    std::vector<fs::path> noisy_files;
    for(const auto& e : fs::directory_iterator(dir))
      if(e.path().filename().string().rfind("noisy_", 0) == 0) noisy_files.push_back(e.path());
    std::sort(noisy_files.begin(), noisy_files.end());
    for(const fs::path& nf : noisy_files)
    {
      const PME::Triangle_soup noisy = pme_bench::read_soup(nf.string());
      if(noisy.points.size() != clean.points.size() || noisy.triangles != clean.triangles)
      {
        std::printf("%s: not compatible with clean.obj, skipped\n", nf.string().c_str());
        continue;
      }
      run_case(dir.filename().string() + "/" + nf.filename().string(), noisy, PME::soup_points(clean), repeats);
    }
  }

  for(long n : sizes)
  {
    const int lat = std::max(3, int(std::lround(std::sqrt(double(n) / 2.0))));
    const PME::Triangle_soup clean = uv ? PME::make_uv_sphere(lat, 2 * lat)
                                        : PME::make_cube_sphere(std::max(1, int(std::lround(std::sqrt(double(n) / 6.0)))));
    const double edge = PME::mean_edge_length(PME::soup_points(clean), clean.triangles);
    const PME::Triangle_soup noisy = PME::with_gaussian_noise(clean, 0.3 * edge, 7);
    // Large: one run each, and smooth_shape at the time step that won on the pairs.
    run_case(uv ? "UV sphere (generated, sigma 0.3 edge)" : "cube sphere (generated, sigma 0.3 edge)", noisy, PME::soup_points(clean), 1, false,
             long(noisy.points.size()) <= peers_up_to, smooth_up_to < 0 || long(noisy.points.size()) <= smooth_up_to);
  }
  return 0;
}
