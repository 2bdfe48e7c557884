// pme_compare: measures between two meshes, on one machine-readable line
// of `name value` pairs:
//
//   pme_compare A B [--surface] [--face-angles FILE] [--no-repair]
//   mean_normal_angle_deg 2.91 max_normal_angle_deg 41.2 mean_vertex_distance 0.0012 ... volume_ratio 0.998
//
// B is the reference (ground truth). Two meshes with the same faces (the
// same vertices, the same triangles after the same repairs) are compared
// vertex by vertex and face by face. Meshes with other faces (a repaired,
// remeshed or merged result), or with --surface any two, by nearest
// points on the other surface: mean and Hausdorff distances both ways and
// each face's normal against the nearest face of the other mesh.
// volume_ratio is A's enclosed volume over B's (meaningful for closed
// meshes). --face-angles writes the angle of every face (degrees, one
// line per face in A's order; nan where a face is degenerate), e.g. to
// colour a mesh by its error. Flipped faces are faces of A more than 90
// degrees from B's; relative distances divide by B's bounding-box
// diagonal. Bad input: one line on stderr, exit code 1.
#include "tool_support.h"

#include <Poisson_mesh_editing/compare_meshes.h>
#include <Poisson_mesh_editing/compare_surfaces.h>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace PME = Poisson_mesh_editing;

int main(int argc, char** argv)
{
  return pme_tool::run_tool("pme_compare", [&] {
    std::vector<std::string> args(argv + 1, argv + argc), inputs;
    std::string angles_file;
    bool surface = false, repair = true;
    for(std::size_t i = 0; i < args.size(); ++i)
    {
      if(args[i] == "-h" || args[i] == "--help")
      {
        std::cout << "pme_compare A B [--surface] [--face-angles FILE] [--no-repair]: A against the reference B.\n"
                     "  Meshes with the same faces: normal angles, vertex distances, flipped faces, volume ratio.\n"
                     "  Meshes with other faces, or --surface: mean and Hausdorff distances by nearest point both\n"
                     "  ways, normal angles against the nearest face, flipped faces, volume ratio.\n"
                     "  --face-angles FILE: one normal angle (degrees) per face of A.\n"
                     "  --no-repair: refuse a mesh that needs a repair instead of repairing it.\n";
        return 0;
      }
      if(args[i] == "--face-angles")
      {
        if(i + 1 == args.size()) throw pme_tool::Tool_error("--face-angles needs a file name");
        angles_file = args[++i];
      }
      else if(args[i] == "--surface") surface = true;
      else if(args[i] == "--no-repair") repair = false;
      else if(!args[i].empty() && args[i][0] == '-') throw pme_tool::Tool_error("unknown option '" + args[i] + "' (see --help)");
      else inputs.push_back(args[i]);
    }
    if(inputs.size() != 2) throw pme_tool::Tool_error("expected two meshes A B (see --help)");
    // Two files with the same polygons are prepared the same way (the same
    // triangles even where a polygon's triangulation depends on its shape).
    PME::Mesh_file file_a = pme_tool::read_file(inputs[0]);
    PME::Mesh_file file_b = pme_tool::read_file(inputs[1]);
    const bool same_polygons = pme_tool::same_polygons(file_a, file_b);
    const pme_tool::Input_mesh a = pme_tool::prepare_input(std::move(file_a), inputs[0], "pme_compare", repair);
    pme_tool::Input_mesh b;
    if(same_polygons) b.mesh = pme_tool::with_positions_of(a, file_b, inputs[1], repair);
    else b = pme_tool::prepare_input(std::move(file_b), inputs[1], "pme_compare", repair);
    const PME::Indexed_shape sa = PME::read_indexed_mesh(a.mesh), sb = PME::read_indexed_mesh(b.mesh);
    const double vb = PME::enclosed_volume(sb.points, sb.triangles);
    const double volume_ratio = vb != 0.0 ? PME::enclosed_volume(sa.points, sa.triangles) / vb : 0.0;
    const bool same_faces = sa.points.rows() == sb.points.rows() && sa.triangles == sb.triangles;
    std::vector<double> angles;
    char line[1024];
    if(same_faces && !surface)
    {
      PME::Mesh_comparison c;
      try
      {
        c = PME::compare_meshes(a.mesh, b.mesh);
      }
      catch(const PME::Invalid_input& e)
      {
        throw pme_tool::Tool_error(inputs[0] + ", " + inputs[1] + ": " + e.what());
      }
      if(!angles_file.empty()) angles = PME::normal_angles(sa.points, sb.points, sa.triangles);
      std::snprintf(line, sizeof line, "mean_normal_angle_deg %.6g max_normal_angle_deg %.6g mean_vertex_distance %.6g "
                  "max_vertex_distance %.6g mean_vertex_distance_rel_diag %.6g mean_vertex_distance_rel_edge %.6g "
                  "flipped_faces %zu faces %zu vertices %zu volume_ratio %.9g\n",
                  c.mean_normal_angle, c.max_normal_angle, c.mean_vertex_distance, c.max_vertex_distance,
                  c.bounding_box_diagonal > 0 ? c.mean_vertex_distance / c.bounding_box_diagonal : 0.0,
                  c.mean_edge_length > 0 ? c.mean_vertex_distance / c.mean_edge_length : 0.0, c.flipped_faces,
                  std::size_t(num_faces(a.mesh)), std::size_t(num_vertices(a.mesh)), volume_ratio);
    }
    else
    {
      PME::Surface_comparison c;
      try
      {
        c = PME::compare_surfaces(sa.points, sa.triangles, sb.points, sb.triangles);
      }
      catch(const PME::Invalid_input& e)
      {
        throw pme_tool::Tool_error(inputs[0] + ", " + inputs[1] + ": " + e.what());
      }
      angles = std::move(c.face_normal_angles);
      const double d = c.bounding_box_diagonal > 0 ? c.bounding_box_diagonal : 1.0;
      std::snprintf(line, sizeof line, "mean_surface_distance %.6g hausdorff_distance %.6g mean_surface_distance_rel_diag %.6g "
                  "hausdorff_distance_rel_diag %.6g mean_distance_a_to_b %.6g mean_distance_b_to_a %.6g "
                  "max_distance_a_to_b %.6g max_distance_b_to_a %.6g mean_normal_angle_deg %.6g "
                  "max_normal_angle_deg %.6g flipped_faces %zu faces %zu vertices %zu volume_ratio %.9g\n",
                  c.mean_distance, c.hausdorff_distance, c.mean_distance / d, c.hausdorff_distance / d,
                  c.mean_distance_a_to_b, c.mean_distance_b_to_a, c.max_distance_a_to_b, c.max_distance_b_to_a,
                  c.mean_normal_angle, c.max_normal_angle, c.flipped_faces, std::size_t(num_faces(a.mesh)),
                  std::size_t(num_vertices(a.mesh)), volume_ratio);
    }
    if(!angles_file.empty())
    {
      pme_tool::Staged_file out(angles_file);
      out.stream().precision(9);
      for(double x : angles) out.stream() << x << "\n";
      out.finish();
      out.publish();
    }
    std::fputs(line, stdout);
    return 0;
  });
}
