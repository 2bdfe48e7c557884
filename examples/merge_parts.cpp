// Merging at open boundaries: first the one-call function (two hemispheres
// of radii 1 and 1.5 joined at their equators: both parts adapt, the seam
// halfway), then the class, which keeps its factorization while the seam
// weight changes, and a tube attached onto a bumpy plane by projection
// (the plane is cut where the tube's rim lands), with and without seam
// smoothing.
//
//   merge_parts
// Writes sphere.off, seam_on_a.off, seam_on_b.off, attached.off and
// attached_smoothed.off.
#include <Poisson_mesh_editing/Poisson_merger.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <cmath>
#include <iostream>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main()
{
  auto write = [](const char* name, const Mesh& m) {
    CGAL::IO::write_OFF(name, m, CGAL::parameters::stream_precision(17));
  };
  try
  {
    // Two hemispheres cut from one UV sphere; the lower one 1.5 times larger.
    const PME::Triangle_soup sphere = PME::make_uv_sphere(32, 48);
    PME::Triangle_soup lower = PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() < 0.0; });
    for(Eigen::Vector3d& p : lower.points) p *= 1.5;
    Mesh a, b, merged;
    PME::soup_to_mesh(PME::select_faces(sphere, [](const Eigen::Vector3d& c) { return c.z() > 0.0; }), a);
    PME::soup_to_mesh(lower, b);

    // One call: each mesh has one border, matched by arc length; the seam
    // goes halfway (weight 0.5) and both parts' frames turn and scale to it.
    const PME::Merge_report r = PME::merge_at_boundaries(a, b, merged);
    write("sphere.off", merged);
    double top = 0.0, bottom = 0.0;
    for(auto v : vertices(merged))
    {
      top = std::max(top, merged.point(v).z());
      bottom = std::min(bottom, merged.point(v).z());
    }
    std::cout << "sphere.off: " << r.vertices << " vertices, seam of " << r.seam_vertices << " vertices, "
              << r.flipped_faces << " flipped faces; poles at z = " << top << " (was 1) and " << bottom
              << " (was -1.5)\n";

    // The class: the seam on A's boundary, then on B's, one factorization.
    PME::Poisson_merger<> merger(a, Mesh::null_halfedge(), b, Mesh::null_halfedge());
    for(double w : {0.0, 1.0})
    {
      merger.set_weight(w);
      Mesh out;
      merger.write(out);
      write(w == 0.0 ? "seam_on_a.off" : "seam_on_b.off", out);
      std::cout << "weight " << w << ": seam radius " << merger.compute().row(0).norm() << "\n";
    }
    std::cout << "factorizations: " << merger.report().factorizations << "\n";

    // Projection: the tube's open rim is cast straight down onto a bumpy
    // plane, the disc it encloses is cut out, and the tube is joined to the
    // hole (weight 1: the seam on the plane). Only the lower part of the
    // tube adapts (influence radius 1).
    Mesh tube, plane;
    PME::soup_to_mesh(PME::make_open_tube(32, 16, 0.5, 0.2, 1.5), tube);
    PME::soup_to_mesh(PME::make_height_field(48, 2.0, [](double x, double y) {
                        return 0.06 * std::sin(2.0 * x) * std::cos(1.5 * y);
                      }), plane);
    PME::Merge_settings s;
    s.correspondence = PME::Seam_correspondence::Projection;
    s.direction = Eigen::Vector3d(0.0, 0.0, -1.0);
    s.propagation.influence_radius = 1.0;
    Mesh attached;
    const PME::Merge_report p = PME::merge_at_boundaries(tube, plane, attached, PME::parameters::merge_settings(s));
    write("attached.off", attached);
    std::cout << "attached.off: " << p.cut_faces << " plane faces cut out, seam of " << p.seam_vertices
              << " vertices, " << p.flipped_faces << " flipped faces\n";
    s.seam_smoothing_rings = 3;
    Mesh smoothed;
    const PME::Merge_report q = PME::merge_at_boundaries(tube, plane, smoothed, PME::parameters::merge_settings(s));
    write("attached_smoothed.off", smoothed);
    std::cout << "attached_smoothed.off: " << q.smoothed_faces << " faces near the seam smoothed\n";
  }
  catch(const PME::Error& e)
  {
    std::cerr << "merge_parts: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
