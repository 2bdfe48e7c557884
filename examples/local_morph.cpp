// Local morphing through the transition-state function h(v, t): only the
// upper half of a tube morphs into the bent target, the lower half keeps
// the source's shape, and an anchor vertex on the bottom keeps it in place.
//
//   local_morph      writes local_000.off ... local_004.off
#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <iostream>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main()
{
  const double length = 4.0;
  const PME::Triangle_soup tube = PME::make_capped_tube(32, 60, 0.3, length);
  Mesh source, target;
  PME::soup_to_mesh(tube, source);
  PME::soup_to_mesh(PME::bent_copy(tube, M_PI, length), target);

  try
  {
    // Vertex 0 lies on the bottom ring: it moves linearly, i.e. stays put.
    PME::Poisson_shape_interpolator<Mesh> psi(source, target, PME::parameters::anchor_vertex(*vertices(source).begin()));
    // The region of interest: the upper half, with a smooth ramp between
    // 40% and 60% of the height so that the seam does not crease.
    psi.set_transition_function([&](Mesh::Vertex_index v, double t) {
      const double u = (source.point(v).z() / length - 0.4) / 0.2;
      const double ramp = u <= 0.0 ? 0.0 : u >= 1.0 ? 1.0 : 0.5 - 0.5 * std::cos(M_PI * u);
      return t * ramp;
    });
    Mesh frame = source;
    for(int i = 0; i < 5; ++i)
    {
      psi.write(i / 4.0, frame);
      char name[32];
      std::snprintf(name, sizeof name, "local_%03d.off", i);
      CGAL::IO::write_OFF(name, frame, CGAL::parameters::stream_precision(17));
      std::cout << "wrote " << name << "\n";
    }
  }
  catch(const PME::Error& e)
  {
    std::cerr << "local_morph: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
