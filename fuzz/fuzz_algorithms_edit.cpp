// The algorithms' fuzz target, its second translation unit (see
// fuzz_algorithms.cpp): the deformation and the merge.
#include "fuzz_algorithms_support.h"

#include <Poisson_mesh_editing/Poisson_deformation.h>
#include <Poisson_mesh_editing/merge_at_boundaries.h>

#include <vector>

namespace PME = Poisson_mesh_editing;

void pme_fuzz::deform_and_merge(const Mesh& input, Mesh& m)
{
  m = input;
  attempt(m, [](Mesh& x) {
    const std::vector<Mesh::Vertex_index> fixed{*x.vertices().begin()}, handle{*(--x.vertices().end())};
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T(0, 3) = 0.3;
    PME::deform_by_boundary_conditions(x, fixed, handle, T);
  });
  attempt(m, [&](Mesh& x) {
    Mesh other = input;
    for(Mesh::Vertex_index v : other.vertices()) other.point(v) = other.point(v) + Kernel::Vector_3(0.0, 0.0, 2.0);
    Mesh out;
    PME::merge_at_boundaries(input, other, out);
    check_finite(out);
    x = out;
  });
}
