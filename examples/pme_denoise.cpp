// pme_denoise: feature-preserving denoising (or smoothing) of a triangle
// mesh by normal filtering and Poisson reconstruction (Yu et al. 2004, 4.3).
//
//   pme_denoise IN -o OUT [--filter NAME] [--sigma-f X] [--sigma-g Y] [--iterations K] [--smooth] [--solver NAME]
//
// Reads and writes OFF, OBJ and PLY. Bad input: one line on stderr, exit
// code 1, no output file.
#include "tool_options.h"

#include <Poisson_mesh_editing/Normal_driven_filter.h>
#include <Poisson_mesh_editing/normal_filters.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <iostream>

namespace PME = Poisson_mesh_editing;
namespace po = boost::program_options;
using pme_tool::Mesh;
using pme_tool::Tool_error;

namespace {

int run(int argc, char** argv)
{
  PME::Normal_filter_settings st;
  double sigma_f = std::nan(""), sigma_g_pi = std::nan("");
  int passes = 0, rings = -1;
  std::string out, anchoring = "screened", filter_name = "auto", face_map = "projection", solver = "auto";
  std::string filter_help = "the normal filter:";
  for(const PME::Normal_filter_entry& e : PME::normal_filter_list()) filter_help += "\n  " + e.name + ": " + e.help;
  po::options_description opts("pme_denoise: normal-driven denoising and smoothing (Yu et al. 2004)\n\n"
                               "  pme_denoise IN -o OUT [options]\n\n"
                               "Options");
  pme_tool::Io_options io;
  opts.add_options()("help,h", "show this help")("output,o", po::value<std::string>(&out), "output file (.off, .obj, .ply, .stl)")(
    "filter", po::value<std::string>(&filter_name)->default_value(filter_name), filter_help.c_str())(
    "sigma-f", po::value<double>(&sigma_f), "spatial sigma, in mean edge lengths (default 1)")(
    "sigma-g", po::value<double>(&sigma_g_pi), "range (normal-angle) sigma, in units of pi (guided 0.15, bilateral 0.2)")(
    "iterations", po::value<int>(&st.iterations)->default_value(st.iterations), "Poisson solves (0: the filter's choice)")(
    "normal-passes", po::value<int>(&passes), "normal-filter passes per solve (default 1)")(
    "rings", po::value<int>(&rings), "neighbourhood of K edge-rings (0, the default: by distance, 2 sigma-f)")(
    "face-map", po::value<std::string>(&face_map)->default_value(face_map),
    "each face's map: 'projection' onto its filtered normal's plane, or the paper's 'rotation'")(
    "anchoring", po::value<std::string>(&anchoring)->default_value(anchoring), "'screened' or 'constrained'")(
    "screening-weight", po::value<double>(&st.screening_weight)->default_value(st.screening_weight),
    "pull toward the previous positions (screened anchoring)")(
    "smooth", "the same as --filter gaussian (rounds sharp features off)");
  io.add_to(opts);
  pme_tool::add_solver_option(opts, solver);
  std::vector<std::string> inputs;
  po::variables_map vm;
  if(!pme_tool::parse_command_line(argc, argv, opts, inputs, vm)) return 0;
  if(inputs.size() != 1) throw Tool_error("expected one input mesh, got " + std::to_string(inputs.size()) + " (see --help)");
  if(out.empty()) throw Tool_error("give the output file with -o OUT");
  if(!pme_tool::has_mesh_extension(out)) throw Tool_error(out + ": unsupported output type (use .off, .obj, .ply or .stl)");
  const pme_tool::Write_options write = io.write_options();
  if(vm.count("smooth"))
  {
    if(!vm["filter"].defaulted() && filter_name != "gaussian")
      throw Tool_error("--smooth is --filter gaussian; it cannot be given with --filter " + filter_name);
    filter_name = "gaussian";
  }
  // Bounds on the work a command line can ask for (each iteration is a
  // normal filter and a Poisson solve; a progress bar shows on a terminal).
  if(st.iterations > 10000) throw Tool_error("--iterations must be at most 10000, got " + std::to_string(st.iterations));
  if(st.iterations < 0) throw Tool_error("--iterations must be at least 1 (or 0: the filter's choice), got " + std::to_string(st.iterations));
  if(vm.count("normal-passes") && (passes < 1 || passes > 1000))
    throw Tool_error("--normal-passes must be 1 to 1000, got " + std::to_string(passes));
  if(vm.count("rings") && rings < 0) throw Tool_error("--rings must be 0 (by distance) or positive, got " + std::to_string(rings));
  if(vm.count("sigma-f") && !(sigma_f > 0.0 && std::isfinite(sigma_f)))
    throw Tool_error("--sigma-f must be positive (in mean edge lengths), got " + pme_tool::number_text(sigma_f));
  if(vm.count("sigma-g") && !(sigma_g_pi > 0.0 && std::isfinite(sigma_g_pi)))
    throw Tool_error("--sigma-g must be positive (in units of pi), got " + pme_tool::number_text(sigma_g_pi));
  if(anchoring == "screened") st.anchoring = PME::Anchoring::Screened;
  else if(anchoring == "constrained") st.anchoring = PME::Anchoring::Constrained;
  else throw Tool_error("--anchoring must be 'screened' or 'constrained', got '" + anchoring + "'");
  if(face_map == "projection") st.face_map = PME::Face_map::Projection;
  else if(face_map == "rotation") st.face_map = PME::Face_map::Rotation;
  else throw Tool_error("--face-map must be 'projection' or 'rotation', got '" + face_map + "'");
  PME::Normal_filter_options fo;
  if(vm.count("sigma-f")) fo.sigma_s = sigma_f;
  if(vm.count("sigma-g")) fo.sigma_r = sigma_g_pi * M_PI;
  if(vm.count("normal-passes")) fo.passes = passes;
  if(vm.count("rings")) fo.rings = rings;
  try
  {
    st.filter = PME::make_normal_filter(filter_name, fo);
    PME::Normal_driven_filter<Mesh>::check_settings(st);
  }
  catch(const PME::Invalid_input& e)
  {
    std::string m = e.what();
    if(m.find("automatic filter") != std::string::npos) m += " (use --filter guided, bilateral or gaussian)";
    throw Tool_error(m + " (option --filter)");
  }

  const PME::Automatic_solver_traits traits = pme_tool::solver_from_option(solver);

  pme_tool::Input_mesh input = pme_tool::read_input_mesh(inputs[0], "pme_denoise", !io.no_repair);
  Mesh& mesh = input.mesh;
  PME::Filter_report report;
  try
  {
    const PME::Normal_driven_filter<Mesh> filter(mesh, PME::parameters::filter_settings(st).sparse_linear_solver(traits));
    pme_tool::Progress_bar bar("pme_denoise");
    report = filter.write(mesh, CGAL::parameters::default_values(), std::ref(bar));
  }
  catch(const PME::Invalid_input& e)
  {
    throw Tool_error(inputs[0] + ": " + e.what());
  }
  if(!pme_tool::output_process()) return 0;
  pme_tool::write_result(out, input, mesh, write, "pme_denoise");
  pme_tool::tell_solver("pme_denoise", report.solver);
  std::cerr << "pme_denoise: filter " << report.filter << "\n";
  std::cerr << "pme_denoise: wrote " << out << " (" << (filter_name == "gaussian" ? "smoothed" : "denoised") << ", "
            << report.iterations << (report.iterations == 1 ? " iteration, " : " iterations, ")
            << input.prepared.file.number_of_vertices() << " vertices";
  if(report.degenerate_faces)
    std::cerr << ", " << report.degenerate_faces << (report.degenerate_faces == 1 ? " degenerate face left as it was" : " degenerate faces left as they were");
  if(report.clean_input) std::cerr << ", clean piecewise-planar input: returned unchanged";
  if(report.flipped_faces)
    std::cerr << "; warning: " << report.flipped_faces << (report.flipped_faces == 1 ? " face" : " faces")
              << " folded by the filter (turned against a neighbour; try fewer iterations or a smaller sigma-f)";
  std::cerr << ")\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  return pme_tool::run_tool("pme_denoise", [&] { return run(argc, argv); });
}
