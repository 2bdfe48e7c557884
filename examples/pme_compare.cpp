// pme_compare: measures between two compatible meshes (same face lists),
// on one machine-readable line of `name value` pairs:
//
//   pme_compare A B
//   mean_normal_angle_deg 2.91 max_normal_angle_deg 41.2 mean_vertex_distance 0.0012 ...
//
// B is the reference (ground truth): flipped faces are faces of A more than
// 90 degrees from B's, relative distances divide by B's bounding-box
// diagonal. Bad input: one line on stderr, exit code 1.
#include "tool_support.h"

#include <Poisson_mesh_editing/compare_meshes.h>

#include <cstdio>
#include <iostream>

namespace PME = Poisson_mesh_editing;

int main(int argc, char** argv)
{
  try
  {
    if(argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))
    {
      std::cout << "pme_compare A B: normal angles, vertex distances and flipped faces of A against B\n";
      return 0;
    }
    if(argc != 3) throw pme_tool::Tool_error("expected two meshes A B (see --help)");
    const pme_tool::Mesh a = pme_tool::read_triangle_mesh(argv[1]);
    const pme_tool::Mesh b = pme_tool::read_triangle_mesh(argv[2]);
    PME::Mesh_comparison c;
    try
    {
      c = PME::compare_meshes(a, b);
    }
    catch(const PME::Invalid_input& e)
    {
      throw pme_tool::Tool_error(std::string(argv[1]) + ", " + argv[2] + ": " + e.what());
    }
    std::printf("mean_normal_angle_deg %.6g max_normal_angle_deg %.6g mean_vertex_distance %.6g "
                "max_vertex_distance %.6g mean_vertex_distance_rel_diag %.6g mean_vertex_distance_rel_edge %.6g "
                "flipped_faces %zu faces %zu vertices %zu\n",
                c.mean_normal_angle, c.max_normal_angle, c.mean_vertex_distance, c.max_vertex_distance,
                c.bounding_box_diagonal > 0 ? c.mean_vertex_distance / c.bounding_box_diagonal : 0.0,
                c.mean_edge_length > 0 ? c.mean_vertex_distance / c.mean_edge_length : 0.0, c.flipped_faces,
                std::size_t(num_faces(a)), std::size_t(num_vertices(a)));
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << "pme_compare: " << e.what() << "\n";
  }
  return 1;
}
