// The engine in one program: per-face maps in, vertex positions out.
//
//   engine_reconstruct [MESH]
//
// Reads MESH (OFF, OBJ, PLY; default: a generated closed tube), then
// reconstructs it three times through reconstruct_from_face_maps(): with
// the identity on every face (the mesh must come back), with one rotation
// on every face (the rotated mesh must come back), and with a twist whose
// angle grows along the mesh's longest axis (a real deformation). Prints
// the errors against the exact answers, relative to the bounding-box
// diagonal, and writes the twisted mesh to engine_twisted.off.
#include <Poisson_mesh_editing/reconstruct_from_face_maps.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

namespace PME = Poisson_mesh_editing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using face_descriptor = Mesh::Face_index;

static double max_error(const Mesh& a, const Mesh& b)
{
  double e = 0.0;
  for(auto v : vertices(a)) e = std::max(e, std::sqrt(CGAL::squared_distance(a.point(v), b.point(v))));
  return e;
}

int main(int argc, char** argv)
{
  Mesh mesh;
  if(argc > 1)
  {
    if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || num_vertices(mesh) == 0)
    {
      std::cerr << "engine_reconstruct: cannot read a mesh from " << argv[1] << "\n";
      return 1;
    }
  }
  else
    PME::soup_to_mesh(PME::make_capped_tube(48, 60, 0.5, 4.0), mesh);

  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));
  std::cout << "mesh: " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";

  try
  {
    // 1. Identity maps.
    auto maps = mesh.add_property_map<face_descriptor, Eigen::Matrix3d>("f:map", Eigen::Matrix3d::Identity()).first;
    Mesh identity = mesh;
    auto maps_identity = identity.property_map<face_descriptor, Eigen::Matrix3d>("f:map").first;
    const PME::Reconstruction_report rep = PME::reconstruct_from_face_maps(identity, maps_identity);
    std::cout << "identity maps:  max error " << max_error(identity, mesh) / diag << " of the diagonal ("
              << rep.unknowns << " unknowns, " << rep.degenerate_faces << " degenerate faces, "
              << rep.gauge_components << " component(s) kept at their barycentre)\n";

    // 2. One rotation on every face: the rotated mesh, about its vertex-mean barycentre.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    for(face_descriptor f : faces(mesh)) maps[f] = R;
    Mesh rotated = mesh;
    PME::reconstruct_from_face_maps(rotated, rotated.property_map<face_descriptor, Eigen::Matrix3d>("f:map").first);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(auto v : vertices(mesh)) c += Eigen::Vector3d(mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z());
    c /= double(num_vertices(mesh));
    Mesh expected = mesh;
    for(auto v : vertices(expected))
    {
      const Eigen::Vector3d p(mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z());
      const Eigen::Vector3d q = R * (p - c) + c;
      expected.point(v) = Kernel::Point_3(q.x(), q.y(), q.z());
    }
    std::cout << "one rotation:   max error " << max_error(rotated, expected) / diag << " of the diagonal\n";

    // 3. A twist of up to 90 degrees along the longest axis of the bounding box.
    int axis = 0;
    double ext[3] = {box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()};
    for(int d = 1; d < 3; ++d) if(ext[d] > ext[axis]) axis = d;
    const double lo = box.min(axis);
    for(face_descriptor f : faces(mesh))
    {
      double s = 0.0;
      for(auto v : vertices_around_face(halfedge(f, mesh), mesh)) s += mesh.point(v)[axis];
      const double u = (s / 3.0 - lo) / ext[axis];
      maps[f] = Eigen::AngleAxisd(0.5 * M_PI * u, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
    }
    Mesh twisted = mesh;
    PME::reconstruct_from_face_maps(twisted, twisted.property_map<face_descriptor, Eigen::Matrix3d>("f:map").first);
    auto twisted_maps = twisted.property_map<face_descriptor, Eigen::Matrix3d>("f:map").first;
    twisted.remove_property_map(twisted_maps);
    if(!CGAL::IO::write_polygon_mesh("engine_twisted.off", twisted, CGAL::parameters::stream_precision(17)))
    {
      std::cerr << "engine_reconstruct: cannot write engine_twisted.off\n";
      return 1;
    }
    std::cout << "twist by 90 degrees along axis " << "xyz"[axis] << ": written to engine_twisted.off\n";
  }
  catch(const PME::Error& e)
  {
    std::cerr << "engine_reconstruct: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
