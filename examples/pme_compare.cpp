// pme_compare: measures between two compatible meshes (same face lists),
// on one machine-readable line of `name value` pairs:
//
//   pme_compare A B [--face-angles FILE]
//   mean_normal_angle_deg 2.91 max_normal_angle_deg 41.2 mean_vertex_distance 0.0012 ... volume_ratio 0.998
//
// volume_ratio is A's enclosed volume over B's (meaningful for closed
// meshes). --face-angles writes the angle of every face (degrees, one line
// per face in A's order; nan where a face is degenerate), e.g. to colour a
// mesh by its error.
// B is the reference (ground truth): flipped faces are faces of A more than
// 90 degrees from B's, relative distances divide by B's bounding-box
// diagonal. Bad input: one line on stderr, exit code 1.
#include "tool_support.h"

#include <Poisson_mesh_editing/compare_meshes.h>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace PME = Poisson_mesh_editing;

int main(int argc, char** argv)
{
  try
  {
    if(argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))
    {
      std::cout << "pme_compare A B [--face-angles FILE]: normal angles, vertex distances, flipped faces and volume "
                   "ratio of A against B; FILE gets one normal angle (degrees) per face\n";
      return 0;
    }
    std::string angles_file;
    if(argc == 5 && std::string(argv[3]) == "--face-angles") angles_file = argv[4];
    else if(argc != 3) throw pme_tool::Tool_error("expected two meshes A B [--face-angles FILE] (see --help)");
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
    const PME::Indexed_shape sa = PME::read_indexed_mesh(a), sb = PME::read_indexed_mesh(b);
    const double vb = PME::enclosed_volume(sb.points, sb.triangles);
    const double volume_ratio = vb != 0.0 ? PME::enclosed_volume(sa.points, sa.triangles) / vb : 0.0;
    if(!angles_file.empty())
    {
      const std::vector<double> angles = PME::normal_angles(sa.points, sb.points, sa.triangles);
      pme_tool::Staged_file out(angles_file);
      out.stream().precision(9);
      for(double x : angles) out.stream() << x << "\n";
      out.finish();
      out.publish();
    }
    std::printf("mean_normal_angle_deg %.6g max_normal_angle_deg %.6g mean_vertex_distance %.6g "
                "max_vertex_distance %.6g mean_vertex_distance_rel_diag %.6g mean_vertex_distance_rel_edge %.6g "
                "flipped_faces %zu faces %zu vertices %zu volume_ratio %.9g\n",
                c.mean_normal_angle, c.max_normal_angle, c.mean_vertex_distance, c.max_vertex_distance,
                c.bounding_box_diagonal > 0 ? c.mean_vertex_distance / c.bounding_box_diagonal : 0.0,
                c.mean_edge_length > 0 ? c.mean_vertex_distance / c.mean_edge_length : 0.0, c.flipped_faces,
                std::size_t(num_faces(a)), std::size_t(num_vertices(a)), volume_ratio);
    return 0;
  }
  catch(const std::exception& e)
  {
    std::cerr << "pme_compare: " << e.what() << "\n";
  }
  return 1;
}
