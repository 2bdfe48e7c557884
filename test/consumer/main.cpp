// Built against the installed package: reconstructs a rotated sphere and
// fails unless the result is the rotated sphere. Built with the package's
// PETSc component (PME_HAS_PETSC, from Poisson_mesh_editing::PETSc), it is
// also run with `petsc 2` under mpiexec -np 2: each process must find the
// rotated sphere with PETSc's solver.
#include <Poisson_mesh_editing/reconstruct_from_face_maps.h>
#include <Poisson_mesh_editing/shape_generators.h>
#ifdef PME_HAS_PETSC
#include <Poisson_mesh_editing/Petsc_solver_traits.h>
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main(int argc, char** argv)
{
  // pme_consumer [petsc PROCESSES]: the default solver, or PETSc's on that many processes
  const bool petsc = argc > 1 && std::string(argv[1]) == "petsc";
  Mesh m;
  PME::soup_to_mesh(PME::make_uv_sphere(12, 16), m);
  const Mesh original = m;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  auto maps = m.add_property_map<Mesh::Face_index, Eigen::Matrix3d>("f:map", R).first;
  // the name `petsc` is registered by Petsc_solver_traits.h
  const PME::Reconstruction_report report = PME::reconstruct_from_face_maps(
    m, maps, CGAL::parameters::sparse_linear_solver(PME::Automatic_solver_traits(petsc ? "petsc" : "auto")));
#ifdef PME_HAS_PETSC
  const int processes = PME::Petsc_solver_traits::processes(), rank = PME::Petsc_solver_traits::process_rank();
#else
  const int processes = 1, rank = 0;
#endif
  const double tolerance = petsc ? 1e-6 : 1e-9; // the iterations' tolerance, or a factorization's rounding
  double err = 0.0; // the sphere's vertex mean is the origin
  for(auto v : vertices(m))
  {
    const auto& p = original.point(v);
    const Eigen::Vector3d q = R * Eigen::Vector3d(p.x(), p.y(), p.z());
    err = std::max(err, (q - Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z())).norm());
  }
  const int expected_processes = petsc && argc > 2 ? std::stoi(argv[2]) : 1;
  if(rank == 0)
    std::cout << "consumer: installed package works, " << report.solver << ", max error " << err << "\n";
  return err < tolerance && processes == expected_processes ? 0 : 1;
}
