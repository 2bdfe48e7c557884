// Normal-driven denoising: first the one-call function, then the class that
// keeps its factorization (more iterations on the same mesh without
// refactoring), then local smoothing of a region, and the measures.
//
//   denoise_mesh [NOISY [CLEAN]]
// Without arguments it uses a generated cube with Gaussian noise of 0.3
// mean edge lengths, and compares with the clean cube. Writes denoised.off,
// denoised_more.off and smoothed_region.off.
#include <Poisson_mesh_editing/compare_meshes.h>
#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/normal_filters/Bilateral_normal_filter.h>
#include <Poisson_mesh_editing/shape_generators.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <vector>

namespace PME = Poisson_mesh_editing;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

int main(int argc, char** argv)
{
  Mesh noisy, clean;
  bool have_clean = true;
  if(argc >= 2)
  {
    if(!CGAL::IO::read_polygon_mesh(argv[1], noisy) || (argc >= 3 && !CGAL::IO::read_polygon_mesh(argv[2], clean)))
    {
      std::cerr << "cannot read the input meshes\n";
      return 1;
    }
    have_clean = argc >= 3;
  }
  else
  {
    const PME::Triangle_soup cube = PME::make_cube(20);
    PME::soup_to_mesh(cube, clean);
    PME::soup_to_mesh(PME::with_gaussian_noise(cube, 0.3 / 20.0, 42), noisy);
  }

  try
  {
    auto report = [&](const char* what, const Mesh& m) {
      if(!have_clean) return;
      const PME::Mesh_comparison c = PME::compare_meshes(m, clean);
      std::cout << what << ": mean normal error " << c.mean_normal_angle << " degrees, mean vertex distance "
                << c.mean_vertex_distance / c.mean_edge_length << " edge lengths, " << c.flipped_faces
                << " flipped faces\n";
    };
    report("noisy", noisy);

    // One call, the defaults: the automatic filter decides from the input
    // (this cube is piecewise flat) and the report says what it chose.
    Mesh denoised = noisy;
    const PME::Filter_report chosen = PME::denoise_by_normals(denoised);
    CGAL::IO::write_polygon_mesh("denoised.off", denoised, CGAL::parameters::stream_precision(17));
    std::cout << "filter: " << chosen.filter << "\n";
    report("denoised (defaults)", denoised);

    // Another filter by named parameter: the paper's bilateral filter (its
    // range weight on the faces' own normals), 10 iterations.
    Mesh bilateral = noisy;
    PME::Bilateral_normal_filter::Parameters bp;
    bp.sigma_r = 0.1 * M_PI;
    PME::denoise_by_normals(bilateral, PME::parameters::normal_filter(PME::Bilateral_normal_filter(bp),
                                                                      CGAL::parameters::number_of_iterations(10)));
    report("denoised (bilateral, sigma_r 0.1 pi, 10 iterations)", bilateral);

    // The class: factored once; the settings that are not in the matrix can
    // change between runs without refactoring.
    PME::Normal_driven_filter<Mesh> filter(noisy);
    PME::Normal_filter_settings settings = filter.settings();
    settings.iterations = 20;
    filter.set_settings(settings);
    Mesh more = noisy;
    filter.write(more, CGAL::parameters::default_values(),
                 [](std::size_t done, std::size_t total) { std::cerr << "\riteration " << done << "/" << total; });
    std::cerr << "\n";
    CGAL::IO::write_polygon_mesh("denoised_more.off", more, CGAL::parameters::stream_precision(17));
    report("denoised (20 iterations, same factorization)", more);

    // Local smoothing: only the faces whose centroid has x < 0; the other
    // vertices do not move.
    std::vector<Mesh::Face_index> region;
    for(Mesh::Face_index f : faces(noisy))
    {
      double x = 0.0;
      for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, noisy), noisy)) x += noisy.point(v).x() / 3.0;
      if(x < 0.0) region.push_back(f);
    }
    Mesh local = noisy;
    const PME::Filter_report r = PME::smooth_by_normals(region, local);
    CGAL::IO::write_polygon_mesh("smoothed_region.off", local, CGAL::parameters::stream_precision(17));
    std::cout << "smoothed " << region.size() << " faces locally; " << r.moved_vertices << " of "
              << num_vertices(local) << " vertices were free to move\n";
  }
  catch(const PME::Error& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
