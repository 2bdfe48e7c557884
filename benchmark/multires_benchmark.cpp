// multires_benchmark: multiresolution editing (Yu et al. 2004, 4.1.1)
// against full-resolution editing, side by side on the same generated
// input: a bumpy plane (a long wave plus small bumps, the details) with its
// border fixed and a central disc lifted and turned a little more at each
// edit. Per size: the set-up (pyramid and factorization), the time per
// edit, the peak memory of each run (in its own process), the distance of
// the multiresolution result from the full-resolution one (mean and max,
// relative to the diagonal) and how much of the bumps' size survives near
// the handle (mean umbrella-vector length, over the original's).
//
//   multires_benchmark [--sizes 100000,1000000] [--coarse 0 (automatic)] [--levels 1]
//                      [--edits 3] [--refine 30] [--full 0: multiresolution only]
#include "benchmark_support.h"

#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/shape_generators.h>
#include <Poisson_mesh_editing/topology.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;

namespace {

struct Options
{
  std::vector<long> sizes{100000, 1000000};
  std::size_t coarse = 0; // the library's automatic size
  int levels = 1, edits = 3, refine = 30;
  bool full = true; // --full 0: the multiresolution runs alone (for profiling)
};

PME::Triangle_soup bumpy_plane(int n)
{
  const double k = n / 6.0; // bumps about 19 grid edges wide
  return PME::make_height_field(n, 1.0, [k](double x, double y) {
    return 0.05 * std::sin(2.2 * x) * std::cos(1.7 * y) + 0.01 * std::sin(k * x) * std::sin(k * y);
  });
}

struct Run
{
  double setup = 0.0, edit_mean = 0.0, edit_max = 0.0, peak = 0.0;
  std::size_t solve_vertices = 0;
};

// One run in its own process: the edits, the result into `path`, the
// timings into `path`.txt.
void run(const PME::Triangle_soup& soup, const Options& o, bool multires, const std::string& path)
{
  Mesh mesh;
  PME::soup_to_mesh(soup, mesh);
  PME::Deformation_settings s;
  s.refinement.max_iterations = o.refine;
  s.multiresolution.enabled = multires;
  s.multiresolution.coarse_vertices = o.coarse;
  s.multiresolution.levels = o.levels;
  const double t0 = pme_bench::now_seconds();
  PME::Poisson_deformation<Mesh> d(mesh, PME::parameters::deformation_settings(s));
  std::vector<Mesh::Vertex_index> border, disc;
  for(Mesh::Vertex_index v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    if(std::max(std::abs(p.x()), std::abs(p.y())) > 1.0 - 1e-9) border.push_back(v);
    else if(p.x() * p.x() + p.y() * p.y() < 0.15 * 0.15) disc.push_back(v);
  }
  d.add_fixed(border);
  const auto h = d.add_editable(disc);
  d.prepare();
  Run r;
  r.setup = pme_bench::now_seconds() - t0;
  for(int e = 1; e <= o.edits; ++e)
  {
    d.reset(h);
    d.translate(h, Eigen::Vector3d(0, 0, 0.1 * e));
    d.rotate(h, Eigen::AngleAxisd(0.15 * e, Eigen::Vector3d::UnitX()).toRotationMatrix(),
             Eigen::Vector3d(0, 0, 0.1 * e));
    const double a = pme_bench::now_seconds();
    d.write();
    const double t = pme_bench::now_seconds() - a;
    r.edit_mean += t / o.edits;
    r.edit_max = std::max(r.edit_max, t);
  }
  r.solve_vertices = d.report().solve_vertices;
  PME::Point_matrix X(Eigen::Index(num_vertices(mesh)), 3);
  for(Mesh::Vertex_index v : mesh.vertices())
    for(int c = 0; c < 3; ++c) X(Eigen::Index(v.idx()), c) = mesh.point(v)[c];
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(X.data()), std::streamsize(sizeof(double) * std::size_t(X.size())));
  std::ofstream txt(path + ".txt");
  txt.precision(17);
  txt << r.setup << ' ' << r.edit_mean << ' ' << r.edit_max << ' ' << r.solve_vertices << '\n';
}

bool load(const std::string& path, std::size_t n, PME::Point_matrix& X, Run& r)
{
  X.resize(Eigen::Index(n), 3);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(X.data()), std::streamsize(sizeof(double) * 3 * n));
  std::ifstream txt(path + ".txt");
  return bool(in) && bool(txt >> r.setup >> r.edit_mean >> r.edit_max >> r.solve_vertices);
}

double detail_size(const PME::Point_matrix& X, const PME::Point_matrix& X0, const std::vector<std::vector<int>>& rings)
{
  double sum = 0.0;
  std::size_t count = 0;
  for(std::size_t v = 0; v < rings.size(); ++v)
  {
    const double r = X0.row(Eigen::Index(v)).head<2>().norm();
    if(r < 0.2 || r > 0.5 || rings[v].empty()) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for(int w : rings[v]) mean += X.row(w).transpose();
    sum += (X.row(Eigen::Index(v)).transpose() - mean / double(rings[v].size())).norm();
    ++count;
  }
  return count ? sum / double(count) : 0.0;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  for(int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i], v = argv[i + 1];
    if(a == "--sizes") o.sizes = pme_bench::parse_sizes(v);
    else if(a == "--coarse") o.coarse = std::size_t(std::atol(v.c_str()));
    else if(a == "--levels") o.levels = std::atoi(v.c_str());
    else if(a == "--edits") o.edits = std::atoi(v.c_str());
    else if(a == "--refine") o.refine = std::atoi(v.c_str());
    else if(a == "--full") o.full = std::atoi(v.c_str()) != 0;
    else { std::cerr << "multires_benchmark: unknown option " << a << "\n"; return 1; }
  }
  std::printf("multires_benchmark: bumpy plane, border fixed, disc r 0.15 lifted and turned; %d edits, refinement %d, "
              "coarse %zu, levels %d\n",
              o.edits, o.refine, o.coarse, o.levels);
  std::printf("%10s %-6s %9s %10s %10s %9s %8s\n", "vertices", "mode", "setup s", "edit s", "max edit", "peak MiB",
              "solved");
  for(long size : o.sizes)
  {
    const int n = std::max(2, int(std::lround(std::sqrt(double(size)))) - 1);
    const PME::Triangle_soup soup = bumpy_plane(n);
    const std::size_t nv = soup.points.size();
    const std::string base = (std::filesystem::temp_directory_path() / ("pme_multires_" + std::to_string(getpid()))).string();
    Run runs[2];
    PME::Point_matrix X[2];
    bool ok = true;
    for(int m = o.full ? 0 : 1; m < 2; ++m)
    {
      const std::string path = base + (m ? ".multi" : ".full");
      runs[m].peak = pme_bench::run_isolated([&] { run(soup, o, m == 1, path); });
      const double peak = runs[m].peak;
      ok = ok && peak > 0.0 && load(path, nv, X[m], runs[m]);
      runs[m].peak = peak;
      std::remove(path.c_str());
      std::remove((path + ".txt").c_str());
      if(!ok) break;
      std::printf("%10zu %-6s %9.3f %10.4f %10.4f %9.0f %8zu\n", nv, m ? "multi" : "full", runs[m].setup,
                  runs[m].edit_mean, runs[m].edit_max, runs[m].peak, runs[m].solve_vertices);
      std::fflush(stdout);
    }
    if(!ok) { std::printf("%10zu a run failed\n", nv); continue; }
    if(!o.full) continue;
    const PME::Point_matrix X0 = PME::soup_points(soup);
    const double diag = 2.0 * std::sqrt(2.0);
    const Eigen::VectorXd dist = (X[1] - X[0]).rowwise().norm();
    const auto rings = PME::vertex_rings(nv, soup.triangles);
    const double d0 = detail_size(X0, X0, rings), df = detail_size(X[0], X0, rings), dm = detail_size(X[1], X0, rings);
    std::printf("%10zu ratios: edit full/multi %.1f, setup full/multi %.2f; distance mean %.3f%% max %.3f%% of the "
                "diagonal; bumps near the handle: multi %.3f, full %.3f of the original's\n",
                nv, runs[0].edit_mean / runs[1].edit_mean, runs[0].setup / runs[1].setup, 100.0 * dist.mean() / diag,
                100.0 * dist.maxCoeff() / diag, dm / d0, df / d0);
  }
  return 0;
}
