// pme_deform: deformation by generalized boundary conditions (Yu et al.
// 2004) driven by the Botsch-Sorkine benchmark files CGAL's own
// deformation example reads.
//
//   pme_deform MESH --sel FILE.sel --def FILE.def [--def FILE2.def ...] -o OUT [options]
//
// Status 0 vertices become fixed conditions, status 2 vertices editable
// conditions that receive the .def transformation (rotation and uniform
// scale included); each connected group of either is one condition.
// Several --def make a sequence of edits on one factorization (each
// transformation from the original pose, as the .def files of CGAL's
// deformation benchmark are); each prints `edit N: S s`, and the output
// is the mesh after the last. --multires [N] edits on a mesh pyramid's
// coarsest level of N vertices (0 or none: automatic).
// Bad input: one line on stderr, exit code 1, no output file.
#include "tool_options.h"

#include <Poisson_mesh_editing/IO/deformation_files.h>
#include <Poisson_mesh_editing/Poisson_deformation.h>

#include <boost/program_options.hpp>

#include <chrono>
#include <iostream>

namespace PME = Poisson_mesh_editing;
namespace po = boost::program_options;
using pme_tool::Mesh;
using pme_tool::Tool_error;

namespace {

template <class Enum>
Enum choose(const std::string& option, const std::string& value, const std::vector<std::pair<std::string, Enum>>& names)
{
  std::string list;
  for(const auto& n : names)
  {
    if(n.first == value) return n.second;
    list += (list.empty() ? "'" : ", '") + n.first + "'";
  }
  throw Tool_error("--" + option + " must be one of " + list + ", got '" + value + "'");
}

int run(int argc, char** argv)
{
  std::string solver = "auto";
  std::string out, sel, weighting = "linear", strength = "inverse", averaging = "geodesic",
              distances = "dijkstra";
  PME::Propagation_settings prop;
  PME::Deformation_settings settings;
  std::vector<std::string> defs;
  std::size_t coarse = 0;
  po::options_description opts("pme_deform: deformation by generalized boundary conditions (Yu et al. 2004)\n\n"
                               "  pme_deform MESH --sel FILE.sel --def FILE.def -o OUT [options]\n\n"
                               "Options");
  opts.add_options()("help,h", "show this help")("output,o", po::value<std::string>(&out), "output file (.off, .obj, .ply)")(
    "sel", po::value<std::string>(&sel), "vertex statuses: 0 fixed, 1 deformable, 2 handle")(
    "def", po::value<std::vector<std::string>>(&defs)->composing(),
    "4x4 handle transformation (rotation, uniform scale, translation); several: a sequence of edits")(
    "weighting", po::value<std::string>(&weighting)->default_value(weighting), "nearest, uniform, linear or gaussian")(
    "sigma-d", po::value<double>(&prop.sigma_d)->default_value(prop.sigma_d),
    "Gaussian width in mesh units (0: five mean edge lengths)")(
    "strength", po::value<std::string>(&strength)->default_value(strength),
    "inverse (inverse distance: between two conditions, shares by distance), constant, linear or cosine")(
    "radius", po::value<double>(&prop.influence_radius)->default_value(prop.influence_radius),
    "influence radius in mesh units (0: automatic: none for 'inverse', else just beyond the farthest vertex)")(
    "averaging", po::value<std::string>(&averaging)->default_value(averaging),
    "quaternion average: 'geodesic' (the Karcher mean), 'eigen' (order-independent eigenvector) or 'slerp' "
    "(the paper's sequence)")(
    "distances", po::value<std::string>(&distances)->default_value(distances), "'dijkstra' (edge graph) or 'heat' (heat method)")(
    "naive", "naive Poisson editing: move the handles, keep the original gradients")(
    "refine", po::value<int>(&settings.refinement.max_iterations)->default_value(settings.refinement.max_iterations),
    "most as-rigid-as-possible refinement iterations after the propagated solve (0: off, the paper's method)")(
    "refine-tolerance", po::value<double>(&settings.refinement.tolerance)->default_value(settings.refinement.tolerance),
    "stop refining when an iteration lowers the rigidity energy by less than this fraction")(
    "acceleration", po::value<int>(&settings.refinement.acceleration_depth)->default_value(settings.refinement.acceleration_depth),
    "past steps combined by Anderson acceleration (0: plain local-global iterations)")(
    "anchoring", po::value<double>(&settings.refinement.rotation_anchoring)->default_value(settings.refinement.rotation_anchoring),
    "how strongly the refinement keeps the propagated rotations where the propagation is trusted (0: plain ARAP)")(
    "allow-folds", "let the refinement fold faces (by default it stops before the first fold)")(
    "multires", po::value<std::size_t>(&coarse)->implicit_value(0),
    "edit on a mesh pyramid's coarsest level of N vertices (0 or no value: 3,000), details added back")(
    "levels", po::value<int>(&settings.multiresolution.levels)->default_value(settings.multiresolution.levels),
    "coarser levels of the pyramid (with --multires)")(
    "rigid", "require a rigid transformation (refuse a scale)");
  pme_tool::add_solver_option(opts, solver);
  std::vector<std::string> inputs;
  po::variables_map vm;
  if(!pme_tool::parse_command_line(argc, argv, opts, inputs, vm)) return 0;
  const PME::Automatic_solver_traits traits = pme_tool::solver_from_option(solver);
  if(inputs.size() != 1) throw Tool_error("expected one input mesh, got " + std::to_string(inputs.size()) + " (see --help)");
  if(sel.empty() || defs.empty()) throw Tool_error("give the vertex statuses with --sel and the transformation with --def");
  if(out.empty()) throw Tool_error("give the output file with -o OUT");
  if(!pme_tool::has_mesh_extension(out)) throw Tool_error(out + ": unsupported output type (use .off, .obj or .ply)");
  using W = PME::Weighting_scheme;
  using S = PME::Strength_field;
  prop.weighting = choose<W>("weighting", weighting,
                             {{"nearest", W::Nearest}, {"uniform", W::Uniform}, {"linear", W::Linear}, {"gaussian", W::Gaussian}});
  prop.strength = choose<S>("strength", strength,
                            {{"inverse", S::Inverse_distance}, {"constant", S::Constant}, {"linear", S::Linear},
                             {"cosine", S::Cosine}});
  if(vm.count("allow-folds")) settings.refinement.stop_before_folding = false;
  settings.averaging = choose<PME::Quaternion_averaging>(
    "averaging", averaging,
    {{"geodesic", PME::Quaternion_averaging::Geodesic}, {"eigen", PME::Quaternion_averaging::Order_independent},
     {"slerp", PME::Quaternion_averaging::Sequential_slerp}});
  settings.distances = choose<PME::Distance_method>(
    "distances", distances, {{"dijkstra", PME::Distance_method::Dijkstra}, {"heat", PME::Distance_method::Heat_method}});
  if(vm.count("naive")) settings.mode = PME::Editing_mode::Naive;
  if(vm.count("multires"))
  {
    settings.multiresolution.enabled = true;
    settings.multiresolution.coarse_vertices = coarse;
  }
  // Options are checked before the mesh is read, so that a bad option is
  // not reported as a fault of the mesh file.
  try
  {
    PME::check_propagation_settings(prop);
    PME::check_deformation_settings(settings);
  }
  catch(const PME::Invalid_input& e)
  {
    throw Tool_error(e.what());
  }

  Mesh mesh = pme_tool::read_triangle_mesh(inputs[0]);
  std::vector<PME::Selection_status> status;
  std::vector<Eigen::Matrix4d> transformations;
  try
  {
    status = PME::read_selection_file(sel, num_vertices(mesh));
    for(const std::string& def : defs) transformations.push_back(PME::read_transformation_file(def));
  }
  catch(const PME::Invalid_input& e)
  {
    throw Tool_error(e.what());
  }
  if(vm.count("rigid"))
    for(std::size_t k = 0; k < defs.size(); ++k)
    {
      const double det = transformations[k].topLeftCorner<3, 3>().determinant();
      if(!(std::abs(det - 1.0) <= 1e-4))
        throw Tool_error(defs[k] + ": --rigid: the matrix scales volumes by " + pme_tool::number_text(det) +
                         ", it is not rigid");
    }
  pme_tool::Progress_bar bar("pme_deform: pyramid");
  settings.multiresolution.progress = [&bar](std::size_t done, std::size_t total) { bar(done, total); };
  std::size_t conditions[2] = {0, 0};
  try
  {
    const auto t0 = std::chrono::steady_clock::now();
    PME::Poisson_deformation<Mesh> deformation(mesh, settings, CGAL::parameters::sparse_linear_solver(traits));
    std::vector<bool> is_fixed(status.size()), is_handle(status.size());
    for(std::size_t i = 0; i < status.size(); ++i)
    {
      is_fixed[i] = status[i] == PME::Selection_status::Fixed;
      is_handle[i] = status[i] == PME::Selection_status::Handle;
    }
    const auto handles = PME::connected_vertex_groups(deformation.triangles(), is_handle);
    if(handles.empty()) throw Tool_error(sel + ": no handle vertex (status 2)");
    auto as_vertices = [&](const std::vector<int>& group) {
      std::vector<Mesh::Vertex_index> v;
      for(int i : group) v.push_back(deformation.vertex(std::size_t(i)));
      return v;
    };
    for(const auto& group : PME::connected_vertex_groups(deformation.triangles(), is_fixed))
    {
      deformation.add_fixed(as_vertices(group), PME::Condition_shape::Region, prop);
      ++conditions[0];
    }
    std::vector<PME::Poisson_deformation<Mesh>::Condition> editable;
    for(const auto& group : handles)
    {
      editable.push_back(deformation.add_editable(as_vertices(group), PME::Condition_shape::Region, prop));
      ++conditions[1];
    }
    // The factorization (and the pyramid) before the first edit, so that
    // each edit's time is the edit alone.
    deformation.prepare();
    std::vector<double> edit_seconds; // printed once the output is written (bad input: one line only)
    for(std::size_t k = 0; k < transformations.size(); ++k)
    {
      const auto e0 = std::chrono::steady_clock::now();
      for(const auto c : editable)
      {
        deformation.reset(c);
        try
        {
          deformation.transform(c, transformations[k]);
        }
        catch(const PME::Invalid_input& e)
        {
          throw Tool_error(defs[k] + ": " + e.what());
        }
      }
      deformation.deform();
      edit_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - e0).count());
    }
    const PME::Deformation_report& report = deformation.report();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if(!pme_tool::output_process()) return 0;
    pme_tool::write_mesh(out, mesh);
    for(std::size_t k = 0; k < edit_seconds.size(); ++k)
      std::cerr << "pme_deform: edit " << k + 1 << ": " << edit_seconds[k] << " s\n";
    if(report.level == PME::Solve_level::Coarse_level)
      std::cerr << "pme_deform: multiresolution: solved on " << report.solve_vertices << " of " << num_vertices(mesh)
                << " vertices (" << settings.multiresolution.levels << " coarser level"
                << (settings.multiresolution.levels > 1 ? "s" : "") << ")\n";
    else if(report.level == PME::Solve_level::Mesh_too_small)
      std::cerr << "pme_deform: multiresolution: the mesh is too small for the coarse size; solved at full "
                   "resolution\n";
    pme_tool::tell_solver("pme_deform", report.solver);
    if(report.refinement_stop != PME::Refinement_stop::Not_run)
    {
      static const char* const why[] = {"not run", "converged", "iteration limit", "stopped before a fold"};
      std::cerr << "pme_deform: refinement: " << report.refinement_iterations << " iterations ("
                << why[int(report.refinement_stop)] << "), rigidity energy " << report.initial_energy << " -> "
                << report.energy << ", ";
      if(report.level == PME::Solve_level::Coarse_level) // the report's count is the coarse level's
        std::cerr << PME::folded_faces(deformation.original_points(), PME::read_indexed_mesh(mesh).points,
                                       deformation.triangles())
                  << " folded faces in the written mesh (" << report.folded_faces << " on the coarse level)";
      else
        std::cerr << report.folded_faces << " folded faces";
      if(report.rotation_anchoring > 0.0)
        std::cerr << ", rotations anchored to the propagation (weight " << report.rotation_anchoring << ")";
      std::cerr << "\n";
    }
    std::cerr << "pme_deform: wrote " << out << " (" << num_vertices(mesh) << " vertices, " << conditions[0]
              << " fixed and " << conditions[1] << " handle conditions, "
              << (settings.mode == PME::Editing_mode::Naive ? "naive" : "propagated") << ", " << seconds << " s";
    if(!deformation.report().unconstrained_components.empty())
      std::cerr << ", " << deformation.report().unconstrained_components.size()
                << " components without a condition left in place";
    std::cerr << ")\n";
  }
  catch(const PME::Invalid_input& e)
  {
    throw Tool_error(inputs[0] + ": " + e.what());
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  return pme_tool::run_tool("pme_deform", [&] { return run(argc, argv); });
}
