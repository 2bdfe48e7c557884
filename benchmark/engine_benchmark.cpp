// The engine's costs on generated closed spheres of about 10K, 100K and 1M
// vertices, for every available factorization: factor time, time per
// 3-coordinate solve through Poisson_solver::solve(), the factorization's
// bare back-substitution of the same right-hand side, their ratio, the
// guidance assembly, and peak memory (each case in its own process).
//
//   engine_benchmark [--sizes 10000,100000,1000000] [--repeats N]
#include "benchmark_support.h"

#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace PME = Poisson_mesh_editing;

template <class Traits>
void measure(int n_lat, int repeats)
{
  const PME::Triangle_soup soup = PME::make_uv_sphere(n_lat, 2 * n_lat);
  const PME::Point_matrix X = PME::soup_points(soup);
  const PME::Discrete_operators ops(X, soup.triangles);

  const double t0 = pme_bench::now_seconds();
  PME::Poisson_solver<Traits> solver(ops, std::vector<bool>(ops.number_of_vertices(), false));
  const double t_factor = pme_bench::now_seconds() - t0;

  const std::vector<Eigen::Matrix3d> maps(ops.number_of_faces(),
                                          Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix());
  Eigen::MatrixXd rhs;
  const double t_guidance = pme_bench::best_time(repeats, [&] { rhs = PME::guidance_divergence(ops, X, maps); });

  Eigen::MatrixXd x;
  const double t_solve = pme_bench::best_time(repeats, [&] { x = X; solver.solve(rhs, x); });

  // The bare back-substitution on a right-hand side of the reduced size.
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(Eigen::Index(solver.number_of_unknowns()), 3);
  Eigen::MatrixXd y;
  const double t_bare = pme_bench::best_time(repeats, [&] { solver.factorization().solve(b, y); });

  // Ten shapes at once: time per shape.
  Eigen::MatrixXd rhs10 = rhs.replicate(1, 10), x10;
  const double t_batch = pme_bench::best_time(repeats, [&] { x10 = X.replicate(1, 10); solver.solve(rhs10, x10); }) / 10.0;

  std::printf("%9zu  %-20s  %9.3f  %9.4f  %9.4f  %6.2f  %9.4f  %9.4f", ops.number_of_vertices(), Traits::name(),
              t_factor, t_solve, t_bare, t_solve / t_bare, t_batch, t_guidance);
}

int main(int argc, char** argv)
{
  std::vector<long> sizes{10000, 100000, 1000000};
  int repeats = 3;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--sizes" && i + 1 < argc) sizes = pme_bench::parse_sizes(argv[++i]);
    else if(a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else
    {
      std::fprintf(stderr, "usage: engine_benchmark [--sizes N,N,...] [--repeats N]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  std::printf("Poisson engine on UV spheres (no constraint: one gauge vertex). Times in seconds, best of %d.\n"
              "solve = Poisson_solver::solve for x,y,z; bare = factorization's back-substitution alone;\n"
              "batch = per shape when 10 shapes are solved at once; guidance = right-hand side from face maps.\n\n",
              repeats);
  std::printf("%9s  %-20s  %9s  %9s  %9s  %6s  %9s  %9s  %8s\n", "vertices", "solver", "factor", "solve", "bare",
              "ratio", "batch", "guidance", "peak MiB");
  for(long n : sizes)
  {
    const int n_lat = std::max(3, int(std::lround(std::sqrt(double(n) / 2.0))));
    double mem = pme_bench::run_isolated([&] { measure<PME::Eigen_simplicial_ldlt_traits>(n_lat, repeats); });
    std::printf("  %8.0f\n", mem);
#ifdef PME_HAS_CHOLMOD
    mem = pme_bench::run_isolated([&] { measure<PME::Cholmod_supernodal_traits>(n_lat, repeats); });
    std::printf("  %8.0f\n", mem);
#endif
  }
  return 0;
}
