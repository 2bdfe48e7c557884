// Poisson shape interpolation: time per frame against the bare
// back-substitution of the same factor (target: at most 1.5 times) and
// against the paper's per-frame conjugate-gradient solve to 1e-6 (target:
// at least 50 times faster), frames per second over a 100-frame sequence,
// and peak memory, on a real pair (when ../shared/data is present) and on
// generated tubes bending by 180 degrees of about 100K and 1M vertices.
//
//   morph_benchmark [--sizes 100000,1000000] [--data DIR] [--no-cg]
#include "benchmark_support.h"

#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/IterativeLinearSolvers>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace PME = Poisson_mesh_editing;
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

static bool read_mesh(const std::string& path, Mesh& m)
{
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  if(!CGAL::IO::read_polygon_soup(path, pts, polys) || pts.empty()) return false;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, m);
  return true;
}

static void measure(const std::string& name, const Mesh& a, const Mesh& b, bool run_cg)
{
  const double t0 = pme_bench::now_seconds();
  const PME::Poisson_shape_interpolator<Mesh> psi(a, b);
  const double t_setup = pme_bench::now_seconds() - t0;
  const auto& solver = psi.solver();

  const int reps = 3;
  PME::Point_matrix X;
  const double t_frame = pme_bench::best_time(reps, [&] { X = psi.compute(0.37); });
  Eigen::MatrixXd rhs, x;
  psi.frame_system(0.37, rhs, x);
  const Eigen::MatrixXd b3 = solver.reduced_rhs(rhs, x);
  Eigen::MatrixXd y;
  const double t_bare = pme_bench::best_time(reps, [&] { solver.factorization().solve(b3, y); });

  double t_cg = std::nan("");
  int cg_iterations = 0;
  if(run_cg)
  {
    // The paper's method: a conjugate-gradient solve per frame (Jacobi
    // preconditioner, relative residual 1e-6, from zero), same system.
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(1e-6);
    cg.compute(solver.reduced_matrix());
    Eigen::MatrixXd z(b3.rows(), 3);
    t_cg = pme_bench::best_time(1, [&] {
      psi.frame_system(0.37, rhs, x);
      const Eigen::MatrixXd bb = solver.reduced_rhs(rhs, x);
      for(int c = 0; c < 3; ++c)
      {
        z.col(c) = cg.solve(bb.col(c));
        cg_iterations += int(cg.iterations());
      }
    });
  }

  std::vector<double> times;
  for(int i = 0; i < 100; ++i) times.push_back(i / 99.0);
  double sink = 0.0;
  const double t_seq1 = pme_bench::best_time(1, [&] {
    psi.compute_sequence(times, [&](std::size_t, const PME::Point_matrix& F) { sink += F(0, 0); }, {}, 1);
  });
  const double t_seq4 = pme_bench::best_time(1, [&] {
    psi.compute_sequence(times, [&](std::size_t, const PME::Point_matrix& F) { sink += F(0, 0); }, {}, 4);
  });
  std::printf("%-26s %9zu  %8.3f  %9.4f  %9.4f  %5.2f  %9.3f  %6.0f (%5d it)  %6.1f  %6.1f", name.c_str(),
              solver.number_of_vertices(), t_setup, t_frame, t_bare, t_frame / t_bare, t_cg, t_cg / t_frame,
              cg_iterations, 100.0 / t_seq1, 100.0 / t_seq4);
  if(sink == 12345.678) std::printf("!");
}

int main(int argc, char** argv)
{
  std::vector<long> sizes{100000, 1000000};
  std::string data = "../shared/data";
  bool run_cg = true;
  for(int i = 1; i < argc; ++i)
  {
    const std::string s = argv[i];
    if(s == "--sizes" && i + 1 < argc) sizes = pme_bench::parse_sizes(argv[++i]);
    else if(s == "--data" && i + 1 < argc) data = argv[++i];
    else if(s == "--no-cg") run_cg = false;
    else
    {
      std::fprintf(stderr, "usage: morph_benchmark [--sizes N,...] [--data DIR] [--no-cg]\n");
      return s == "--help" ? 0 : 2;
    }
  }
  std::printf("Poisson shape interpolation, the default solver (automatic: CHOLMOD where it fits). Times in seconds.\n"
              "setup = polar factors + factorization; frame = compute(t): guidance + solve;\n"
              "bare = back-substitution alone (3 columns); CG = per-frame conjugate gradients to 1e-6;\n"
              "fps = frames per second over 100 frames, batch 1 and batch 4.\n\n");
  std::printf("%-26s %9s  %8s  %9s  %9s  %5s  %9s  %18s  %6s  %6s  %8s\n", "case", "vertices", "setup", "frame", "bare",
              "ratio", "CG", "CG/frame", "fps1", "fps4", "peak MiB");
  const std::string cat = data + "/compatible/sumner_cat/";
  if(std::ifstream(cat + "cat-reference.obj"))
  {
    const double mem = pme_bench::run_isolated([&] {
      Mesh a, b;
      if(read_mesh(cat + "cat-reference.obj", a) && read_mesh(cat + "cat-02.obj", b)) measure("sumner cat ref -> 02", a, b, run_cg);
    });
    std::printf("  %8.0f\n", mem);
  }
  else
    std::printf("(real pair skipped: %s not found)\n", cat.c_str());
  for(long n : sizes)
  {
    // A capped tube with about n vertices, 2.5 times as long as round.
    const int around = std::max(8, int(std::lround(std::sqrt(double(n) / 2.5))));
    const int along = std::max(2, int(std::lround(double(n) / around)));
    const double mem = pme_bench::run_isolated([&] {
      const PME::Triangle_soup tube = PME::make_capped_tube(around, along, 0.5, 10.0);
      Mesh a, b;
      PME::soup_to_mesh(tube, a);
      PME::soup_to_mesh(PME::bent_copy(tube, M_PI, 10.0), b);
      measure("tube bent 180 deg", a, b, run_cg);
    });
    std::printf("  %8.0f\n", mem);
  }
  return 0;
}
