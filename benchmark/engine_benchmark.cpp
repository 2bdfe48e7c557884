// The engine's costs on generated closed spheres of about 10K, 100K and 1M
// vertices (cube spheres; --mesh uv: UV spheres, whose poles of valence
// 2 sqrt(n/2) make the factor and the filters grow faster than the mesh),
// for every available solver model (--solvers: ldlt, cholmod, cg, amg,
// auto; cg is the Jacobi-preconditioned conjugate-gradient model at its
// default tolerance, amg the same with the multigrid preconditioner, both
// warm-started from the sphere itself; auto the default solver, which
// chooses by the factor's estimated memory and names its choice): factor time, time per
// 3-coordinate solve through Poisson_solver::solve(), the factorization's
// bare back-substitution of the same right-hand side, their ratio, the
// guidance assembly, and peak memory (each case in its own process).
//
//   engine_benchmark [--sizes 10000,100000,1000000] [--repeats N] [--mesh cube|uv] [--solvers ldlt,cholmod,cg,amg,auto]
//
// The 4M and 10M rows: --sizes 4000000,10000000 --solvers auto --repeats 1.
#include "benchmark_support.h"

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#ifdef PME_HAS_CHOLMOD
#include <Poisson_mesh_editing/Cholmod_supernodal_traits.h>
#endif
#include <Poisson_mesh_editing/Discrete_operators.h>
#include <Poisson_mesh_editing/Iterative_solver_traits.h>
#include <Poisson_mesh_editing/Poisson_solver.h>
#include <Poisson_mesh_editing/face_map_guidance.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace PME = Poisson_mesh_editing;

// A closed sphere of about n vertices.
PME::Triangle_soup sphere(long n, bool uv)
{
  if(uv)
  {
    const int n_lat = std::max(3, int(std::lround(std::sqrt(double(n) / 2.0))));
    return PME::make_uv_sphere(n_lat, 2 * n_lat);
  }
  return PME::make_cube_sphere(std::max(1, int(std::lround(std::sqrt(double(n) / 6.0)))));
}

// The conjugate-gradient model with the multigrid preconditioner, default-constructible.
struct Multigrid_cg_traits : PME::Conjugate_gradient_traits
{
  Multigrid_cg_traits() : PME::Conjugate_gradient_traits(1e-8, 20000, PME::Cg_preconditioner::Multigrid) {}
};

#ifdef PME_HAS_CHOLMOD
// The `cholmod` row: CHOLMOD with its own ordering choice and supernodes
// (`auto` runs it with AMD and larger supernodes).
struct Cholmod_own_choice : PME::Cholmod_supernodal_traits
{
  Cholmod_own_choice() : PME::Cholmod_supernodal_traits(PME::Cholmod_ordering::Cholmod_default) {}
};
#endif

template <class Traits>
void measure(long n, bool uv, int repeats)
{
  const PME::Triangle_soup soup = sphere(n, uv);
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

  const std::string name = std::string(std::is_same<Traits, PME::Automatic_solver_traits>::value ? "auto: " : "") +
                           std::string(solver.factorization().name());
  std::printf("%9zu  %-38s  %9.3f  %9.4f  %9.4f  %6.2f  %9.4f  %9.4f", ops.number_of_vertices(), name.c_str(),
              t_factor, t_solve, t_bare, t_solve / t_bare, t_batch, t_guidance);
}

int main(int argc, char** argv)
{
  std::vector<long> sizes{10000, 100000, 1000000};
  int repeats = 3;
  bool uv = false;
  std::string solvers = "ldlt,cholmod";
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--sizes" && i + 1 < argc) sizes = pme_bench::parse_sizes(argv[++i]);
    else if(a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if(a == "--mesh" && i + 1 < argc && (std::string(argv[i + 1]) == "uv" || std::string(argv[i + 1]) == "cube"))
      uv = std::string(argv[++i]) == "uv";
    else if(a == "--solvers" && i + 1 < argc) solvers = argv[++i];
    else
    {
      std::fprintf(stderr, "usage: engine_benchmark [--sizes N,N,...] [--repeats N] [--mesh cube|uv] [--solvers ldlt,cholmod,cg,amg,auto]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  {
    std::stringstream list(solvers);
    for(std::string name; std::getline(list, name, ',');)
      if(name != "ldlt" && name != "cholmod" && name != "cg" && name != "amg" && name != "auto")
      {
        std::fprintf(stderr, "engine_benchmark: unknown solver '%s' in --solvers (ldlt, cholmod, cg, amg, auto)\n", name.c_str());
        return 2;
      }
  }
  std::printf("Poisson engine on %s spheres (no constraint: one gauge vertex). Times in seconds, best of %d.\n"
              "solve = Poisson_solver::solve for x,y,z; bare = factorization's back-substitution alone;\n"
              "batch = per shape when 10 shapes are solved at once; guidance = right-hand side from face maps.\n\n",
              uv ? "UV" : "cube", repeats);
  std::printf("%9s  %-38s  %9s  %9s  %9s  %6s  %9s  %9s  %8s\n", "vertices", "solver", "factor", "solve", "bare",
              "ratio", "batch", "guidance", "peak MiB");
  auto wanted = [&](const std::string& name) { return ("," + solvers + ",").find("," + name + ",") != std::string::npos; };
  for(long n : sizes)
  {
    if(wanted("ldlt"))
      std::printf("  %8.0f\n", pme_bench::run_isolated([&] { measure<PME::Eigen_simplicial_ldlt_traits>(n, uv, repeats); }));
#ifdef PME_HAS_CHOLMOD
    if(wanted("cholmod"))
      std::printf("  %8.0f\n", pme_bench::run_isolated([&] { measure<Cholmod_own_choice>(n, uv, repeats); }));
#endif
    if(wanted("cg"))
      std::printf("  %8.0f\n", pme_bench::run_isolated([&] { measure<PME::Conjugate_gradient_traits>(n, uv, repeats); }));
    if(wanted("amg"))
      std::printf("  %8.0f\n", pme_bench::run_isolated([&] { measure<Multigrid_cg_traits>(n, uv, repeats); }));
    if(wanted("auto"))
      std::printf("  %8.0f\n", pme_bench::run_isolated([&] { measure<PME::Automatic_solver_traits>(n, uv, repeats); }));
  }
  return 0;
}
