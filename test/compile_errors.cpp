// Mistakes a user can make that must not compile, each with one message of
// ours: test/compile_errors.sh compiles this file and expects exactly one
// error per mistake, each ours (one file: a failed instantiation still
// compiles everything it pulls in, so separate files cost a compile each).
#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Eigen_simplicial_ldlt_traits.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/Poisson_merger.h>
#include <Poisson_mesh_editing/reconstruct_from_face_maps.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

struct Not_a_solver
{
  int factor(int) { return 0; }
};

// the settings as the constructor's second argument (the earlier form)
void settings_as_argument(Mesh& m) { PME::Poisson_deformation<Mesh> d(m, PME::Deformation_settings()); }

// the same for the normal filter
void filter_settings_as_argument(const Mesh& m) { PME::Normal_driven_filter<Mesh> f(m, PME::Normal_filter_settings()); }

// the same for the merger
void merge_settings_as_argument(const Mesh& m)
{
  PME::Poisson_merger<> merger(m, Mesh::null_halfedge(), m, Mesh::null_halfedge(), PME::Merge_settings());
}

// a solver that models neither concept
void solver_not_a_model(Mesh& m)
{
  auto maps = m.add_property_map<Mesh::Face_index, Eigen::Matrix3d>("f:map", Eigen::Matrix3d::Identity()).first;
  PME::reconstruct_from_face_maps(m, maps, CGAL::parameters::sparse_linear_solver(Not_a_solver()));
}

// a class's SolverTraits and the named parameter's type disagree
void solver_type_mismatch(Mesh& m)
{
  PME::Poisson_deformation<Mesh, PME::Eigen_simplicial_ldlt_traits> d(
    m, CGAL::parameters::sparse_linear_solver(PME::Automatic_solver_traits()));
}
