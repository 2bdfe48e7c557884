// pme_deform: deformation by generalized boundary conditions (Yu et al.
// 2004) driven by the Botsch-Sorkine benchmark files CGAL's own
// deformation example reads.
//
//   pme_deform MESH --sel FILE.sel --def FILE.def [--def FILE2.def ...] -o OUT [options]
//   pme_deform MESH --fixed REGION --handle REGION --def FILE.def -o OUT [options]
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

#include <algorithm>
#include <chrono>
#include <sstream>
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


// A region of space for --fixed / --handle.
struct Region
{
  enum Kind { Box, Sphere, Height } kind = Box;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero(); // box corners, sphere centre
  double radius = 0.0;                                                       // sphere
  int axis = 0;                                                              // height
  double from = 0.0, to = 0.0;                                               // height fractions
};

Region parse_region(const std::string& option, const std::string& text)
{
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon), rest = colon == std::string::npos ? std::string() : text.substr(colon + 1);
  auto numbers = [&](std::size_t n, std::size_t first) {
    std::vector<double> v;
    std::stringstream in(rest);
    std::string item;
    std::size_t k = 0;
    while(std::getline(in, item, ','))
    {
      if(k++ < first) continue;
      std::size_t used = 0;
      double x = 0.0;
      try { x = std::stod(item, &used); } catch(const std::exception&) { used = 0; }
      if(used == 0 || used != item.size() || !std::isfinite(x))
        throw Tool_error("--" + option + " " + text + ": '" + item + "' is not a finite number");
      v.push_back(x);
    }
    if(v.size() != n)
      throw Tool_error("--" + option + " " + text + ": " + kind + " takes " + std::to_string(n + first) +
                       " comma-separated values");
    return v;
  };
  Region r;
  if(kind == "box")
  {
    const std::vector<double> v = numbers(6, 0);
    r.kind = Region::Box;
    r.a = Eigen::Vector3d(v[0], v[1], v[2]).cwiseMin(Eigen::Vector3d(v[3], v[4], v[5]));
    r.b = Eigen::Vector3d(v[0], v[1], v[2]).cwiseMax(Eigen::Vector3d(v[3], v[4], v[5]));
  }
  else if(kind == "sphere")
  {
    const std::vector<double> v = numbers(4, 0);
    r.kind = Region::Sphere;
    r.a = Eigen::Vector3d(v[0], v[1], v[2]);
    r.radius = v[3];
    if(!(r.radius > 0.0)) throw Tool_error("--" + option + " " + text + ": the radius must be positive");
  }
  else if(kind == "height")
  {
    const std::string axis = rest.substr(0, rest.find(','));
    if(axis != "x" && axis != "y" && axis != "z")
      throw Tool_error("--" + option + " " + text + ": height takes AXIS,FROM,TO with AXIS x, y or z");
    const std::vector<double> v = numbers(2, 1);
    r.kind = Region::Height;
    r.axis = axis[0] - 'x';
    r.from = std::min(v[0], v[1]);
    r.to = std::max(v[0], v[1]);
  }
  else
    throw Tool_error("--" + option + " " + text + ": a region is box:X0,Y0,Z0,X1,Y1,Z1, sphere:X,Y,Z,R or height:AXIS,FROM,TO");
  return r;
}

// The statuses of the file's vertices from the regions: handle where in a
// handle region, else fixed where in a fixed region, else free. A region
// with no vertex is refused, naming it.
std::vector<PME::Selection_status> region_statuses(const pme_tool::Input_mesh& in, const std::vector<Region>& fixed,
                                                   const std::vector<std::string>& fixed_text,
                                                   const std::vector<Region>& handle,
                                                   const std::vector<std::string>& handle_text)
{
  const PME::Point_matrix& X = in.prepared.file.points;
  const Eigen::Vector3d lo = X.colwise().minCoeff().transpose(), hi = X.colwise().maxCoeff().transpose();
  auto inside = [&](const Region& r, const Eigen::Vector3d& p) {
    switch(r.kind)
    {
    case Region::Box: return (p.array() >= r.a.array()).all() && (p.array() <= r.b.array()).all();
    case Region::Sphere: return (p - r.a).norm() <= r.radius;
    case Region::Height:
    {
      const double extent = hi[r.axis] - lo[r.axis];
      const double t = extent > 0.0 ? (p[r.axis] - lo[r.axis]) / extent : 0.0;
      return t >= r.from && t <= r.to;
    }
    }
    return false;
  };
  const std::size_t n = in.prepared.merged_vertex_of.size();
  std::vector<PME::Selection_status> status(n, PME::Selection_status(1));
  auto mark = [&](const std::vector<Region>& regions, const std::vector<std::string>& text, const char* option, int value) {
    for(std::size_t k = 0; k < regions.size(); ++k)
    {
      std::size_t count = 0;
      for(std::size_t i = 0; i < n; ++i)
      {
        const Eigen::Vector3d p = X.row(in.prepared.merged_vertex_of[i]).transpose();
        if(inside(regions[k], p))
        {
          status[i] = PME::Selection_status(value);
          ++count;
        }
      }
      if(count == 0)
        throw Tool_error("--" + std::string(option) + " " + text[k] + ": no vertex of " + in.path +
                         " is in the region (the mesh spans " + pme_tool::number_text(lo.x()) + "," +
                         pme_tool::number_text(lo.y()) + "," + pme_tool::number_text(lo.z()) + " to " +
                         pme_tool::number_text(hi.x()) + "," + pme_tool::number_text(hi.y()) + "," +
                         pme_tool::number_text(hi.z()) + ")");
    }
  };
  mark(fixed, fixed_text, "fixed", 0);
  mark(handle, handle_text, "handle", 2);
  return status;
}

int run(int argc, char** argv)
{
  std::string solver = "auto";
  std::string out, sel, weighting = "linear", strength = "inverse", averaging = "geodesic",
              distances = "dijkstra";
  PME::Propagation_settings prop;
  PME::Deformation_settings settings;
  std::vector<std::string> defs, fixed_regions, handle_regions;
  std::size_t coarse = 0;
  po::options_description opts("pme_deform: deformation by generalized boundary conditions (Yu et al. 2004)\n\n"
                               "  pme_deform MESH --sel FILE.sel --def FILE.def -o OUT [options]\n"
                               "  pme_deform MESH --fixed REGION --handle REGION --def FILE.def -o OUT [options]\n\n"
                               "Options");
  pme_tool::Io_options io;
  opts.add_options()("help,h", "show this help")("output,o", po::value<std::string>(&out), "output file (.off, .obj, .ply, .stl)")(
    "sel", po::value<std::string>(&sel), "vertex statuses: 0 fixed, 1 deformable, 2 handle")(
    "fixed", po::value<std::vector<std::string>>(&fixed_regions)->composing(),
    "instead of --sel: the vertices in REGION are fixed (box:X0,Y0,Z0,X1,Y1,Z1, sphere:X,Y,Z,R or "
    "height:AXIS,FROM,TO with FROM and TO fractions of the bounding box along the axis x, y or z); repeatable")(
    "handle", po::value<std::vector<std::string>>(&handle_regions)->composing(),
    "instead of --sel: the vertices in REGION are handles (moved by --def); repeatable")(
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
  io.add_to(opts);
  pme_tool::add_solver_option(opts, solver);
  std::vector<std::string> inputs;
  po::variables_map vm;
  if(!pme_tool::parse_command_line(argc, argv, opts, inputs, vm)) return 0;
  const PME::Automatic_solver_traits traits = pme_tool::solver_from_option(solver);
  if(inputs.size() != 1) throw Tool_error("expected one input mesh, got " + std::to_string(inputs.size()) + " (see --help)");
  const bool regions = !fixed_regions.empty() || !handle_regions.empty();
  if(!sel.empty() && regions) throw Tool_error("give the vertex statuses either with --sel or with --fixed/--handle, not both");
  if(sel.empty() && !regions)
    throw Tool_error("give the vertex statuses with --sel FILE (or --fixed REGION and --handle REGION)");
  if(regions && handle_regions.empty()) throw Tool_error("--fixed: give the vertices to move with --handle REGION");
  if(defs.empty()) throw Tool_error("give the handle's transformation with --def FILE");
  if(!vm["levels"].defaulted() && !vm.count("multires"))
    throw Tool_error("--levels: only with --multires (the pyramid it sets the depth of)");
  std::vector<Region> fixed_shapes, handle_shapes;
  for(const std::string& r : fixed_regions) fixed_shapes.push_back(parse_region("fixed", r));
  for(const std::string& r : handle_regions) handle_shapes.push_back(parse_region("handle", r));
  if(out.empty()) throw Tool_error("give the output file with -o OUT");
  if(!pme_tool::has_mesh_extension(out)) throw Tool_error(out + ": unsupported output type (use .off, .obj, .ply or .stl)");
  const pme_tool::Write_options write = io.write_options();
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

  pme_tool::Input_mesh input = pme_tool::read_input_mesh(inputs[0], "pme_deform", !io.no_repair);
  Mesh& mesh = input.mesh;
  std::vector<PME::Selection_status> status;
  std::vector<Eigen::Matrix4d> transformations;
  try
  {
    // One status per vertex of the file; the repaired mesh's vertices take
    // their file vertex's (merged points must agree).
    const std::vector<PME::Selection_status> file_status =
      regions ? region_statuses(input, fixed_shapes, fixed_regions, handle_shapes, handle_regions)
              : PME::read_selection_file(sel, input.prepared.merged_vertex_of.size());
    std::vector<int> of_file(input.prepared.file.number_of_vertices(), -1);
    for(std::size_t i = 0; i < file_status.size(); ++i)
    {
      int& s = of_file[std::size_t(input.prepared.merged_vertex_of[i])];
      if(s < 0) s = int(file_status[i]);
      else if(s != int(file_status[i]))
        throw Tool_error(sel + ": vertices at the same position have statuses " + std::to_string(s) + " and " +
                         std::to_string(int(file_status[i])) + " (vertex " + std::to_string(i) +
                         "); the mesh merges them: give them one status, or use --no-repair");
    }
    for(int v : input.prepared.vertex_of) status.push_back(PME::Selection_status(of_file[std::size_t(v)]));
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
    PME::Poisson_deformation<Mesh> deformation(
      mesh, PME::parameters::deformation_settings(settings, CGAL::parameters::sparse_linear_solver(traits)));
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
      deformation.write();
      edit_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - e0).count());
    }
    const PME::Deformation_report& report = deformation.report();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if(!pme_tool::output_process()) return 0;
    pme_tool::write_result(out, input, mesh, write, "pme_deform");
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
      std::cerr << "pme_deform: refinement: " << report.refinement_iterations
                << (report.refinement_iterations == 1 ? " iteration (" : " iterations (")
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
