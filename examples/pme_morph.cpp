// pme_morph: Poisson shape interpolation between two meshes with the same
// connectivity, from the command line.
//
//   pme_morph SOURCE TARGET -t T -o OUT            one in-between
//   pme_morph SOURCE TARGET --frames N --out-dir DIR
//                                                  frame_000.off ... at t = i/(N-1)
//   pme_morph                                      a built-in pair (a tube bending
//                                                  by 180 degrees and twisting by 270)
// Options: --linear (linear vertex blending, for comparison), --anchor V
// (vertex V moves linearly; default: the barycentre does). Reads and writes
// OFF, OBJ and PLY. Bad input: one line on stderr, exit code 1, nothing written.
#include "tool_options.h"

#include <Poisson_mesh_editing/Poisson_shape_interpolator.h>
#include <Poisson_mesh_editing/shape_generators.h>
#include <Poisson_mesh_editing/shape_measures.h>

#include <boost/program_options.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace PME = Poisson_mesh_editing;
namespace po = boost::program_options;
namespace fs = std::filesystem;
using pme_tool::Mesh;
using pme_tool::Tool_error;

namespace {

void set_points(Mesh& m, const PME::Point_matrix& X)
{
  for(auto v : vertices(m))
    m.point(v) = pme_tool::Point(X(Eigen::Index(v.idx()), 0), X(Eigen::Index(v.idx()), 1), X(Eigen::Index(v.idx()), 2));
}

std::string frame_name(std::size_t i, std::size_t n, const std::string& format)
{
  std::ostringstream s;
  s << "frame_" << std::setw(std::max<int>(3, int(std::to_string(n - 1).size()))) << std::setfill('0') << i << "."
    << format;
  return s.str();
}

// SOURCE and TARGET read and repaired the same way: the repairs are made
// on the source (and said), and the target, which must have the same faces
// in the file, takes the same ones (its merged points must coincide too).
void read_pair(const std::string& a, const std::string& b, bool repair, pme_tool::Input_mesh& source, Mesh& target)
{
  PME::Mesh_file first = pme_tool::read_file(a);
  const PME::Mesh_file other = pme_tool::read_file(b);
  if(other.number_of_vertices() != first.number_of_vertices())
    throw Tool_error(a + ", " + b + ": the meshes are not compatible: " + std::to_string(first.number_of_vertices()) +
                     " and " + std::to_string(other.number_of_vertices()) + " vertices");
  if(!pme_tool::same_polygons(first, other))
  {
    std::size_t f = 0;
    while(f + 1 < first.face_start.size() && f + 1 < other.face_start.size() && first.face_start[f + 1] == other.face_start[f + 1] &&
          std::equal(first.corners.begin() + first.face_start[f], first.corners.begin() + first.face_start[f + 1],
                     other.corners.begin() + other.face_start[f]))
      ++f;
    throw Tool_error(a + ", " + b + ": the meshes are not compatible: face " + std::to_string(f) +
                     " differs (a morph needs the same faces, with the same corners in the same order)");
  }
  source = pme_tool::prepare_input(std::move(first), a, "pme_morph", repair);
  target = pme_tool::with_positions_of(source, other, b, repair);
}

int run(int argc, char** argv)
{
  po::options_description opts("pme_morph: Poisson shape interpolation (Xu et al. 2005)\n\n"
                               "  pme_morph SOURCE TARGET -t T -o OUT\n"
                               "  pme_morph SOURCE TARGET --frames N --out-dir DIR\n"
                               "  pme_morph            (built-in tube pair, frames in pme_morph_frames/)\n\n"
                               "Options");
  double t = -1.0;
  int frames = 0;
  long anchor = -1;
  std::string out, out_dir, solver = "auto", format;
  pme_tool::Io_options io;
  opts.add_options()("help,h", "show this help")("time,t", po::value<double>(&t), "one in-between at T in [0, 1]")(
    "output,o", po::value<std::string>(&out), "output file for -t (.off, .obj, .ply, .stl)")(
    "frames", po::value<int>(&frames), "write N >= 2 frames at t = i/(N-1)")(
    "out-dir", po::value<std::string>(&out_dir), "folder for --frames (created if missing)")(
    "format", po::value<std::string>(&format), "the frames' format: off, obj, ply or stl (default: the source's)")(
    "linear", "linear vertex interpolation instead (for comparison)")(
    "anchor", po::value<long>(&anchor), "vertex index that moves linearly (default: the barycentre does)");
  io.add_to(opts);
  pme_tool::add_solver_option(opts, solver);
  std::vector<std::string> inputs;
  po::variables_map vm;
  if(!pme_tool::parse_command_line(argc, argv, opts, inputs, vm)) return 0;
  const PME::Automatic_solver_traits traits = pme_tool::solver_from_option(solver);
  const bool linear = vm.count("linear") > 0;
  const pme_tool::Write_options write = io.write_options();
  if(vm.count("format") && PME::internal::mesh_format_of("x." + format).empty())
    throw Tool_error("--format must be off, obj, ply or stl, got '" + format + "'");
  if(vm.count("format") && vm.count("frames") == 0) throw Tool_error("--format is for --frames (with -t, name the format by -o's extension)");

  pme_tool::Input_mesh input;
  Mesh& source = input.mesh;
  Mesh target;
  bool builtin = false;
  bool want_time = vm.count("time") > 0, want_frames = vm.count("frames") > 0;
  if(inputs.empty())
  {
    builtin = true;
    const PME::Triangle_soup tube = PME::make_capped_tube(32, 80, 0.25, 4.0);
    PME::soup_to_mesh(tube, source);
    PME::soup_to_mesh(PME::bent_copy(PME::twisted_copy(tube, 1.5 * M_PI, 4.0), M_PI, 4.0), target);
    // as a file of its own faces, for the writer
    input.prepared.file = pme_tool::file_of(source);
    input.prepared.file.format = "off";
    for(std::size_t v = 0; v < num_vertices(source); ++v) input.prepared.vertex_of.push_back(int(v));
    input.prepared.merged_vertex_of = input.prepared.vertex_of;
    if(!want_time && !want_frames)
    {
      frames = 11;
      want_frames = true;
    }
    if(out_dir.empty() && out.empty()) out_dir = "pme_morph_frames";
  }
  else if(inputs.size() == 2)
  {
    read_pair(inputs[0], inputs[1], !io.no_repair, input, target);
  }
  else
    throw Tool_error("expected SOURCE and TARGET, got " + std::to_string(inputs.size()) + " file(s) (see --help)");

  // Check every option before any work, so that nothing is written on error.
  if(want_time == want_frames) throw Tool_error("give exactly one of -t T and --frames N");
  if(want_time)
  {
    if(!(t >= 0.0 && t <= 1.0)) throw Tool_error("-t must be in [0, 1], got " + pme_tool::number_text(t));
    if(out.empty()) throw Tool_error("-t needs -o OUT");
    if(!pme_tool::has_mesh_extension(out)) throw Tool_error(out + ": unsupported output type (use .off, .obj, .ply or .stl)");
  }
  else
  {
    if(frames < 2) throw Tool_error("--frames must be at least 2, got " + std::to_string(frames));
    if(frames > 100000) throw Tool_error("--frames must be at most 100000, got " + std::to_string(frames));
    if(out_dir.empty()) throw Tool_error("--frames needs --out-dir DIR");
  }
  if(anchor >= 0 && std::size_t(anchor) >= num_vertices(source))
    throw Tool_error("--anchor " + std::to_string(anchor) + ": the source has " + std::to_string(num_vertices(source)) +
                     " vertices");
  if(vm.count("anchor") && anchor < 0) throw Tool_error("--anchor must be a vertex index >= 0");

  std::unique_ptr<PME::Poisson_shape_interpolator<Mesh>> psi;
  PME::Point_matrix A, B;
  try
  {
    if(anchor >= 0)
      psi = std::make_unique<PME::Poisson_shape_interpolator<Mesh>>(
        source, target,
        PME::parameters::anchor_vertex(Mesh::Vertex_index(Mesh::size_type(anchor))).sparse_linear_solver(traits));
    else
      psi = std::make_unique<PME::Poisson_shape_interpolator<Mesh>>(source, target,
                                                                    CGAL::parameters::sparse_linear_solver(traits));
  }
  catch(const PME::Invalid_input& e)
  {
    throw Tool_error(builtin ? e.what() : inputs[0] + ", " + inputs[1] + ": " + e.what());
  }
  A = psi->key_shapes()[0];
  B = psi->key_shapes()[1];
  auto shape_at = [&](double s) { return linear ? PME::linear_interpolation(A, B, s) : psi->compute(s); };

  if(want_time)
  {
    Mesh result = source;
    set_points(result, shape_at(t));
    if(!pme_tool::output_process()) return 0;
    pme_tool::write_result(out, input, result, write, "pme_morph");
    pme_tool::tell_solver("pme_morph", psi->report().solver);
    std::cerr << "pme_morph: wrote " << out << " (t = " << t << (linear ? ", linear" : "") << ")\n";
    return 0;
  }

  // All frames or none: each is staged beside its target and finished
  // (flushed, checked) before the first replaces anything; a folder this
  // run created is removed again if it fails.
  std::error_code ec;
  const bool existed = fs::exists(out_dir, ec);
  if(existed && !fs::is_directory(out_dir, ec)) throw Tool_error(out_dir + ": exists and is not a folder");
  if(!existed)
  {
    fs::create_directories(out_dir, ec);
    if(ec || !fs::is_directory(out_dir)) throw Tool_error(out_dir + ": cannot create the folder");
  }
  std::vector<double> times;
  for(int i = 0; i < frames; ++i) times.push_back(double(i) / double(frames - 1));
  pme_tool::Progress_bar bar("pme_morph");
  const double v0 = PME::enclosed_volume(A, psi->triangles());
  if(format.empty()) format = input.prepared.file.format.empty() ? "off" : input.prepared.file.format;
  const PME::Mesh_write_options frame_options = write.for_file("frame." + format, input.prepared.file);
  try
  {
    pme_tool::Staged_meshes staged;
    Mesh result = source;
    auto write_frame = [&](std::size_t i, const PME::Point_matrix& X) {
      set_points(result, X);
      if(pme_tool::output_process())
        staged.add((fs::path(out_dir) / frame_name(i, times.size(), format)).string(),
                   pme_tool::written_file(input, result), frame_options, "pme_morph");
    };
    if(linear)
      for(std::size_t i = 0; i < times.size(); ++i)
      {
        write_frame(i, shape_at(times[i]));
        bar(i + 1, times.size());
      }
    else
      psi->compute_sequence(times, write_frame, std::ref(bar));
    if(!pme_tool::output_process()) return 0;
    staged.publish();
  }
  catch(...)
  {
    if(!existed) fs::remove(out_dir, ec); // only if empty
    throw;
  }
  const double vmid = PME::enclosed_volume(shape_at(0.5), psi->triangles());
  pme_tool::tell_solver("pme_morph", psi->report().solver);
  std::cerr << "pme_morph: wrote " << frames << " frames to " << out_dir << "/ (" << (linear ? "linear" : "Poisson")
            << (builtin ? ", built-in tube pair" : "") << "); mid-frame volume " << vmid / v0
            << " of the source's; " << psi->report().faces_beyond_half_turn << " faces turn by more than 180 degrees\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  return pme_tool::run_tool("pme_morph", [&] { return run(argc, argv); });
}
