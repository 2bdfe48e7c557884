// pme_denoise: feature-preserving denoising (or smoothing) of a triangle
// mesh by normal filtering and Poisson reconstruction (Yu et al. 2004, 4.3).
//
//   pme_denoise IN -o OUT [--sigma-f X] [--sigma-g Y] [--iterations K] [--smooth] [--solver NAME]
//
// Reads and writes OFF, OBJ and PLY. Bad input: one line on stderr, exit
// code 1, no output file.
#include "tool_options.h"

#include <Poisson_mesh_editing/denoise_by_normals.h>

#include <boost/program_options.hpp>

#include <iostream>

namespace PME = Poisson_mesh_editing;
namespace po = boost::program_options;
using pme_tool::Mesh;
using pme_tool::Tool_error;

namespace {

int run(int argc, char** argv)
{
  PME::Normal_filter_settings st;
  double sigma_g_pi = st.sigma_g / M_PI;
  std::string out, anchoring = "screened", guidance = "patch", solver = "auto";
  po::options_description opts("pme_denoise: normal-driven denoising and smoothing (Yu et al. 2004)\n\n"
                               "  pme_denoise IN -o OUT [options]\n\n"
                               "Options");
  pme_tool::Io_options io;
  opts.add_options()("help,h", "show this help")("output,o", po::value<std::string>(&out), "output file (.off, .obj, .ply, .stl)")(
    "sigma-f", po::value<double>(&st.sigma_f)->default_value(st.sigma_f), "spatial sigma, in mean edge lengths")(
    "sigma-g", po::value<double>(&sigma_g_pi)->default_value(sigma_g_pi), "normal-angle sigma, in units of pi")(
    "iterations", po::value<int>(&st.iterations)->default_value(st.iterations), "Poisson solves")(
    "normal-passes", po::value<int>(&st.normal_iterations)->default_value(st.normal_iterations),
    "normal-filter passes per solve")(
    "rings", po::value<int>(&st.rings)->default_value(st.rings), "neighbourhood of K edge-rings (0: by distance, 2 sigma-f)")(
    "guidance", po::value<std::string>(&guidance)->default_value(guidance),
    "range weight on 'patch' guidance normals or the faces' 'own' normals (the paper)")(
    "anchoring", po::value<std::string>(&anchoring)->default_value(anchoring), "'screened' or 'constrained'")(
    "screening-weight", po::value<double>(&st.screening_weight)->default_value(st.screening_weight),
    "pull toward the previous positions (screened anchoring)")(
    "smooth", "Gaussian on distance only (rounds sharp features off)");
  io.add_to(opts);
  pme_tool::add_solver_option(opts, solver);
  std::vector<std::string> inputs;
  po::variables_map vm;
  if(!pme_tool::parse_command_line(argc, argv, opts, inputs, vm)) return 0;
  if(inputs.size() != 1) throw Tool_error("expected one input mesh, got " + std::to_string(inputs.size()) + " (see --help)");
  if(out.empty()) throw Tool_error("give the output file with -o OUT");
  if(!pme_tool::has_mesh_extension(out)) throw Tool_error(out + ": unsupported output type (use .off, .obj, .ply or .stl)");
  const pme_tool::Write_options write = io.write_options();
  st.bilateral = vm.count("smooth") == 0;
  // Bounds on the work a command line can ask for (each iteration is a
  // normal filter and a Poisson solve; a progress bar shows on a terminal).
  if(st.iterations > 10000) throw Tool_error("--iterations must be at most 10000, got " + std::to_string(st.iterations));
  if(st.normal_iterations > 1000)
    throw Tool_error("--normal-passes must be at most 1000, got " + std::to_string(st.normal_iterations));
  if(!(sigma_g_pi > 0.0 && std::isfinite(sigma_g_pi)))
    throw Tool_error("--sigma-g must be positive (in units of pi), got " + pme_tool::number_text(sigma_g_pi));
  st.sigma_g = sigma_g_pi * M_PI;
  if(anchoring == "screened") st.anchoring = PME::Anchoring::Screened;
  else if(anchoring == "constrained") st.anchoring = PME::Anchoring::Constrained;
  else throw Tool_error("--anchoring must be 'screened' or 'constrained', got '" + anchoring + "'");
  if(guidance == "patch") st.guidance = PME::Range_guidance::Patch_normals;
  else if(guidance == "own") st.guidance = PME::Range_guidance::Own_normals;
  else throw Tool_error("--guidance must be 'patch' or 'own', got '" + guidance + "'");
  try
  {
    PME::Normal_driven_filter<Mesh>::check_settings(st);
  }
  catch(const PME::Invalid_input& e)
  {
    throw Tool_error(e.what());
  }

  const PME::Automatic_solver_traits traits = pme_tool::solver_from_option(solver);

  pme_tool::Input_mesh input = pme_tool::read_input_mesh(inputs[0], "pme_denoise", !io.no_repair);
  Mesh& mesh = input.mesh;
  PME::Filter_report report;
  try
  {
    const PME::Normal_driven_filter<Mesh> filter(mesh, st, CGAL::parameters::sparse_linear_solver(traits));
    pme_tool::Progress_bar bar("pme_denoise");
    report = filter.apply(mesh, CGAL::parameters::default_values(), std::ref(bar));
  }
  catch(const PME::Invalid_input& e)
  {
    throw Tool_error(inputs[0] + ": " + e.what());
  }
  if(!pme_tool::output_process()) return 0;
  pme_tool::write_result(out, input, mesh, write, "pme_denoise");
  pme_tool::tell_solver("pme_denoise", report.solver);
  std::cerr << "pme_denoise: wrote " << out << " (" << (st.bilateral ? "denoised" : "smoothed") << ", "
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
