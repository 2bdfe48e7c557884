// Poisson shape interpolation between two meshes with the same connectivity:
// first the one-call function, then the class that keeps its factorization
// for a whole sequence of frames.
//
//   interpolate_two_shapes [SOURCE TARGET]
// Without arguments it uses a generated tube and the same tube bent by 180
// degrees. Writes middle.off and frames_*.off, and prints the volume of each
// frame beside that of linear vertex blending.
#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/shape_generators.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main(int argc, char** argv)
{
  Mesh source, target;
  if(argc == 3)
  {
    if(!CGAL::IO::read_polygon_mesh(argv[1], source) || !CGAL::IO::read_polygon_mesh(argv[2], target))
    {
      std::cerr << "cannot read " << argv[1] << " or " << argv[2] << "\n";
      return 1;
    }
  }
  else
  {
    const PME::Triangle_soup tube = PME::make_capped_tube(32, 60, 0.3, 4.0);
    PME::soup_to_mesh(tube, source);
    PME::soup_to_mesh(PME::bent_copy(tube, M_PI, 4.0), target);
  }

  try
  {
    // One call: the in-between at t = 0.5, written into a copy of the source.
    Mesh middle = source;
    PME::interpolate_shapes(source, target, 0.5, middle);
    CGAL::IO::write_polygon_mesh("middle.off", middle, CGAL::parameters::stream_precision(17));

    // The reusable object: polar factors and factorization computed once.
    const PME::Poisson_shape_interpolator<Mesh> psi(source, target);
    const PME::Point_matrix& A = psi.key_shapes()[0];
    const PME::Point_matrix& B = psi.key_shapes()[1];
    std::vector<double> times;
    for(int i = 0; i <= 10; ++i) times.push_back(i / 10.0);
    Mesh frame = source;
    std::cout << "   t   volume (Poisson)   volume (linear)\n";
    psi.compute_sequence(times, [&](std::size_t i, const PME::Point_matrix& X) {
      for(auto v : vertices(frame)) // Surface_mesh: vertex index == v.idx()
        frame.point(v) = {X(v.idx(), 0), X(v.idx(), 1), X(v.idx(), 2)};
      CGAL::IO::write_polygon_mesh("frames_" + std::to_string(i) + ".off", frame,
                                   CGAL::parameters::stream_precision(17));
      std::printf("%5.2f   %16.5f   %15.5f\n", times[i], PME::enclosed_volume(X, psi.triangles()),
                  PME::enclosed_volume(PME::linear_interpolation(A, B, times[i]), psi.triangles()));
    });
  }
  catch(const PME::Error& e)
  {
    std::cerr << "interpolate_two_shapes: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
