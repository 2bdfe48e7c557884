// Built against the installed package: reconstructs a rotated sphere and
// fails unless the result is the rotated sphere. Built a second time with
// the package's PETSc component (PME_HAS_PETSC, from
// Poisson_mesh_editing::PETSc), it solves with PETSc and is run on two
// processes (mpiexec -np 2): each must find the rotated sphere.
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
  Mesh m;
  PME::soup_to_mesh(PME::make_uv_sphere(12, 16), m);
  const Mesh original = m;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  auto maps = m.add_property_map<Mesh::Face_index, Eigen::Matrix3d>("f:map", R).first;
#ifdef PME_HAS_PETSC
  // the name `petsc` is registered by Petsc_solver_traits.h
  const PME::Reconstruction_report report = PME::reconstruct_from_face_maps(
    m, maps, CGAL::parameters::sparse_linear_solver(PME::Automatic_solver_traits("petsc")));
  const int processes = PME::Petsc_solver_traits::processes(), rank = PME::Petsc_solver_traits::process_rank();
  const double tolerance = 1e-6; // the iterations' tolerance, not a factorization's rounding
#else
  const PME::Reconstruction_report report = PME::reconstruct_from_face_maps(m, maps);
  const int processes = 1, rank = 0;
  const double tolerance = 1e-9;
#endif
  double err = 0.0; // the sphere's vertex mean is the origin
  for(auto v : vertices(m))
  {
    const auto& p = original.point(v);
    const Eigen::Vector3d q = R * Eigen::Vector3d(p.x(), p.y(), p.z());
    err = std::max(err, (q - Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z())).norm());
  }
  const int expected_processes = argc > 1 ? std::stoi(argv[1]) : processes;
  if(rank == 0)
    std::cout << "consumer: installed package works, " << report.solver << ", max error " << err << "\n";
  return err < tolerance && processes == expected_processes ? 0 : 1;
}
