// Mistakes a user can make that must not compile, each with one message of
// ours (test/compile_errors.sh builds each case and checks the message).
// (each case includes only what it uses: a failed instantiation still
// compiles everything else it pulls in)
#if defined(PME_CASE_solver_not_a_model)
#include <Poisson_mesh_editing/reconstruct_from_face_maps.h>
#elif defined(PME_CASE_filter_settings_as_argument)
#include <Poisson_mesh_editing/denoise_by_normals.h>
#elif defined(PME_CASE_merge_settings_as_argument)
#include <Poisson_mesh_editing/merge_at_boundaries.h>
#else
#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#include <Poisson_mesh_editing/Eigen_simplicial_ldlt_traits.h>
#include <Poisson_mesh_editing/Poisson_deformation.h>
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

struct Not_a_solver
{
  int factor(int) { return 0; }
};

void mistake(Mesh& m)
{
#if defined(PME_CASE_settings_as_argument)
  // the settings as the constructor's second argument (the earlier form)
  PME::Poisson_deformation<Mesh> d(m, PME::Deformation_settings());
#elif defined(PME_CASE_filter_settings_as_argument)
  // the same for the normal filter
  PME::Normal_driven_filter<Mesh> f(m, PME::Normal_filter_settings());
#elif defined(PME_CASE_merge_settings_as_argument)
  // the same for the merger
  PME::Poisson_merger<> merger(m, Mesh::null_halfedge(), m, Mesh::null_halfedge(), PME::Merge_settings());
#elif defined(PME_CASE_solver_not_a_model)
  // a solver that models neither concept
  auto maps = m.add_property_map<Mesh::Face_index, Eigen::Matrix3d>("f:map", Eigen::Matrix3d::Identity()).first;
  PME::reconstruct_from_face_maps(m, maps, CGAL::parameters::sparse_linear_solver(Not_a_solver()));
#elif defined(PME_CASE_solver_type_mismatch)
  // a class's SolverTraits and the named parameter's type disagree
  PME::Poisson_deformation<Mesh, PME::Eigen_simplicial_ldlt_traits> d(
    m, CGAL::parameters::sparse_linear_solver(PME::Automatic_solver_traits()));
#else
  (void)m;
#endif
}
