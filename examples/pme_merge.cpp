// pme_merge: merging two meshes at open boundaries (Yu et al. 2004, 4.2).
//
//   pme_merge A B -o OUT [--project DX,DY,DZ | --keys FILE | --cylinder PX,PY,PZ,AX,AY,AZ] [--weight W] [options]
//
// Without a correspondence option the two boundaries are matched by arc
// length. --project casts A's boundary onto B along a direction and cuts B
// there; --cylinder wraps it around an axis onto B. Bad input: one line on
// stderr, exit code 1, no output file.
#include "tool_options.h"

#include <Poisson_mesh_editing/IO/key_pairs_file.h>
#include <Poisson_mesh_editing/merge_at_boundaries.h>

#include <boost/program_options.hpp>

#include <chrono>
#include <iostream>
#include <sstream>

namespace PME = Poisson_mesh_editing;
namespace po = boost::program_options;
using pme_tool::Mesh;
using pme_tool::Tool_error;

namespace {

// "x,y,z,..." into exactly n finite numbers.
std::vector<double> numbers(const std::string& option, const std::string& text, std::size_t n)
{
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while(std::getline(in, item, ','))
  {
    std::size_t used = 0;
    double x = 0.0;
    try
    {
      x = std::stod(item, &used);
    }
    catch(const std::exception&)
    {
      used = 0;
    }
    if(used == 0 || used != item.size() || !std::isfinite(x))
      throw Tool_error("--" + option + ": '" + item + "' is not a finite number");
    v.push_back(x);
  }
  if(v.size() != n)
    throw Tool_error("--" + option + " takes " + std::to_string(n) + " comma-separated numbers, got " +
                     std::to_string(v.size()));
  return v;
}

// "u,v": a halfedge of m between vertices u and v (a border edge).
Mesh::Halfedge_index border_edge(const std::string& option, const std::string& text, const Mesh& m)
{
  if(text.empty()) return Mesh::null_halfedge();
  const std::vector<double> uv = numbers(option, text, 2);
  for(double x : uv)
    if(!(x >= 0.0 && x < double(num_vertices(m)) && x == std::floor(x)))
      throw Tool_error("--" + option + ": " + pme_tool::number_text(x) + " is not a vertex index of the mesh");
  const auto h = CGAL::halfedge(Mesh::Vertex_index(Mesh::size_type(uv[0])), Mesh::Vertex_index(Mesh::size_type(uv[1])), m);
  if(!h.second)
    throw Tool_error("--" + option + ": vertices " + text + " do not share an edge");
  return h.first;
}

int run(int argc, char** argv)
{
  std::string solver = "auto";
  std::string out, project, keys, cylinder, border_a, border_b, strength = "linear";
  PME::Merge_settings s;
  po::options_description opts("pme_merge: merging two meshes at open boundaries (Yu et al. 2004)\n\n"
                               "  pme_merge A B -o OUT [--project DX,DY,DZ | --keys FILE | --cylinder PX,PY,PZ,AX,AY,AZ]"
                               " [--weight W]\n\nOptions");
  opts.add_options()("help,h", "show this help")("output,o", po::value<std::string>(&out), "output file (.off, .obj, .ply)")(
    "project", po::value<std::string>(&project), "cast A's boundary onto B along DX,DY,DZ and cut B there")(
    "keys", po::value<std::string>(&keys), "key vertex pairs file: lines 'a b' (vertex of A, vertex of B, from 0)")(
    "cylinder", po::value<std::string>(&cylinder),
    "wrap A's boundary onto B around the axis through PX,PY,PZ along AX,AY,AZ, and cut B there")(
    "weight", po::value<double>(&s.weight)->default_value(s.weight),
    "seam position: 0 on A's boundary, 1 on B's (negative: 1 with --project/--cylinder, else 0.5)")(
    "border-a", po::value<std::string>(&border_a), "U,V: an edge of A's border to merge at (when A has several)")(
    "border-b", po::value<std::string>(&border_b), "U,V: an edge of B's border to merge at (when B has several)")(
    "strength", po::value<std::string>(&strength)->default_value(strength),
    "how far each part adapts: constant, linear or cosine fall-off")(
    "radius", po::value<double>(&s.propagation.influence_radius)->default_value(0.0),
    "influence radius of the seam in mesh units (0: the whole part)")(
    "smooth-seam", po::value<int>(&s.seam_smoothing_rings)->default_value(0),
    "smooth the faces within this many vertex rings of the seam (0: no)")(
    "naive", "keep both parts' gradients (no propagation): the baseline")(
    "edge-cut", "--project / --cylinder: cut B along its own edges (the landing points snapped to vertices) "
                "instead of splitting its faces along the landing curve, and flip no seam edge")(
    "plane-frames", "seam frames from the curves' tangents and mean planes only, not following how the "
                    "surfaces lean along a non-planar seam")(
    "no-reorient", "refuse, instead of reversing B's faces, when the boundaries run the same way");
  pme_tool::add_solver_option(opts, solver);
  std::vector<std::string> inputs;
  po::variables_map vm;
  if(!pme_tool::parse_command_line(argc, argv, opts, inputs, vm)) return 0;
  const PME::Automatic_solver_traits traits = pme_tool::solver_from_option(solver);
  if(inputs.size() != 2) throw Tool_error("expected two input meshes, got " + std::to_string(inputs.size()) + " (see --help)");
  if(out.empty()) throw Tool_error("give the output file with -o OUT");
  if(!pme_tool::has_mesh_extension(out)) throw Tool_error(out + ": unsupported output type (use .off, .obj or .ply)");
  if(int(!project.empty()) + int(!keys.empty()) + int(!cylinder.empty()) > 1)
    throw Tool_error("give at most one of --project, --keys and --cylinder");
  if(!(s.weight <= 1.0)) throw Tool_error("--weight must be at most 1, got " + pme_tool::number_text(s.weight));
  if(s.propagation.influence_radius < 0.0 || !std::isfinite(s.propagation.influence_radius))
    throw Tool_error("--radius must be finite and at least 0");
  if(s.seam_smoothing_rings < 0) throw Tool_error("--smooth-seam must be at least 0");
  using S = PME::Strength_field;
  if(strength == "constant") s.propagation.strength = S::Constant;
  else if(strength == "linear") s.propagation.strength = S::Linear;
  else if(strength == "cosine") s.propagation.strength = S::Cosine;
  else throw Tool_error("--strength must be one of 'constant', 'linear', 'cosine', got '" + strength + "'");
  if(vm.count("naive")) s.mode = PME::Editing_mode::Naive;
  if(vm.count("edge-cut"))
  {
    s.exact_cut = false;
    s.seam_flip_rings = 0;
  }
  if(vm.count("plane-frames")) s.surface_frames = false;
  if(vm.count("no-reorient")) s.reorient = false;
  if(!project.empty())
  {
    const std::vector<double> d = numbers("project", project, 3);
    s.correspondence = PME::Seam_correspondence::Projection;
    s.direction = Eigen::Vector3d(d[0], d[1], d[2]);
    if(!(s.direction.norm() > 0.0)) throw Tool_error("--project: the direction is zero");
  }
  if(!cylinder.empty())
  {
    const std::vector<double> c = numbers("cylinder", cylinder, 6);
    s.correspondence = PME::Seam_correspondence::Cylindrical_mapping;
    s.axis_point = Eigen::Vector3d(c[0], c[1], c[2]);
    s.axis_direction = Eigen::Vector3d(c[3], c[4], c[5]);
    if(!(s.axis_direction.norm() > 0.0)) throw Tool_error("--cylinder: the axis direction is zero");
  }

  const Mesh a = pme_tool::read_triangle_mesh(inputs[0]);
  const Mesh b = pme_tool::read_triangle_mesh(inputs[1]);
  if(!keys.empty())
  {
    s.correspondence = PME::Seam_correspondence::Key_pairs;
    try
    {
      s.key_pairs = PME::read_key_pairs_file(keys, num_vertices(a), num_vertices(b));
    }
    catch(const PME::Invalid_input& e)
    {
      throw Tool_error(e.what());
    }
  }
  const Mesh::Halfedge_index ha = border_edge("border-a", border_a, a), hb = border_edge("border-b", border_b, b);
  try
  {
    const auto t0 = std::chrono::steady_clock::now();
    PME::Poisson_merger<> merger(a, ha, b, hb, s, CGAL::parameters::sparse_linear_solver(traits));
    Mesh result;
    const PME::Merge_report r = merger.write(result);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if(!pme_tool::output_process()) return 0;
    pme_tool::write_mesh(out, result);
    pme_tool::tell_solver("pme_merge", r.solver);
    std::cerr << "pme_merge: wrote " << out << " (" << r.vertices << " vertices, " << r.faces << " faces; seam of "
              << r.seam_vertices << " vertices from boundaries of " << r.boundary_a_vertices << " and "
              << r.boundary_b_vertices << ", weight " << r.weight;
    if(r.cut_faces)
      std::cerr << ", " << r.cut_faces << " faces of B cut out"
                << (r.exact_cut ? " along the landing curve" : " along its edges");
    if(r.reoriented_b) std::cerr << ", B's faces reversed";
    if(r.folded_before_unfolding)
      std::cerr << ", " << r.folded_before_unfolding << " folded faces unfolded (" << r.unfolded_vertices
                << " vertices moved" << (r.seam_ears ? ", " + std::to_string(r.seam_ears) + " seam ears" : std::string()) << ")";
    if(r.flipped_faces) std::cerr << ", WARNING: " << r.flipped_faces << " faces flipped";
    if(r.smoothed_faces) std::cerr << ", " << r.smoothed_faces << " seam faces smoothed";
    std::cerr << ", " << seconds << " s)\n";
  }
  catch(const PME::Invalid_input& e)
  {
    throw Tool_error(inputs[0] + " + " + inputs[1] + ": " + e.what());
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  return pme_tool::run_tool("pme_merge", [&] { return run(argc, argv); });
}
