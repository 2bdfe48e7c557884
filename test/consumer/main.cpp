// Built against the installed package: reconstructs a rotated sphere and
// fails unless the result is the rotated sphere.
#include <Poisson_mesh_editing/reconstruct_from_face_maps.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main()
{
  Mesh m;
  PME::soup_to_mesh(PME::make_uv_sphere(12, 16), m);
  const Mesh original = m;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  auto maps = m.add_property_map<Mesh::Face_index, Eigen::Matrix3d>("f:map", R).first;
  const PME::Reconstruction_report report = PME::reconstruct_from_face_maps(m, maps);
  double err = 0.0; // the sphere's vertex mean is the origin
  for(auto v : vertices(m))
  {
    const auto& p = original.point(v);
    const Eigen::Vector3d q = R * Eigen::Vector3d(p.x(), p.y(), p.z());
    err = std::max(err, (q - Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z())).norm());
  }
  std::cout << "consumer: installed package works, " << report.solver
            << ", max error " << err << "\n";
  return err < 1e-9 ? 0 : 1;
}
