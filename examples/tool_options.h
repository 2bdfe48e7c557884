// Command-line parsing shared by the tools that take options
// (Boost.Program_options): named options plus positional input files.
#ifndef PME_TOOL_OPTIONS_H
#define PME_TOOL_OPTIONS_H

#include "tool_support.h"

#include <Poisson_mesh_editing/Automatic_solver_traits.h>
#ifdef PME_HAS_PETSC
#include <Poisson_mesh_editing/Petsc_solver_traits.h> // registers `petsc`
#endif

#include <boost/program_options.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace pme_tool {

// Parses argv into `vm` with the options `opts`; the remaining arguments
// are the input files. Prints the help and returns false for --help (which
// `opts` must declare). A bad command line is a Tool_error.
inline bool parse_command_line(int argc, char** argv, const boost::program_options::options_description& opts,
                               std::vector<std::string>& inputs, boost::program_options::variables_map& vm)
{
  namespace po = boost::program_options;
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::vector<std::string>>(&inputs));
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("input", -1);
  try
  {
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    po::notify(vm);
  }
  catch(const po::error& e)
  {
    throw Tool_error(std::string(e.what()) + " (see --help)");
  }
  if(vm.count("help"))
  {
    std::cout << opts << "\n";
    return false;
  }
  return true;
}

// The input and output options of the tools that read a mesh and write
// one: --no-repair (refuse a file that needs a repair instead of repairing
// it), --ascii / --binary (PLY and STL output).
struct Io_options
{
  bool no_repair = false, ascii = false, binary = false;
  void add_to(boost::program_options::options_description& opts)
  {
    opts.add_options()("no-repair", boost::program_options::bool_switch(&no_repair),
                       "refuse a mesh that needs a repair (coincident points, degenerate or turned faces, "
                       "non-manifold vertices, polygons) instead of repairing it")(
      "ascii", boost::program_options::bool_switch(&ascii), "write PLY or STL as text")(
      "binary", boost::program_options::bool_switch(&binary),
      "write PLY or STL as binary (the default unless the input was text of the same format)");
  }
  Write_options write_options() const
  {
    if(ascii && binary) throw Tool_error("--ascii and --binary cannot both be given");
    Write_options w;
    w.binary = ascii ? 0 : binary ? 1 : -1;
    return w;
  }
};

// The option --solver NAME of the tools that solve: the default
// (automatic) solver or one named.
inline void add_solver_option(boost::program_options::options_description& opts, std::string& name)
{
  opts.add_options()("solver", boost::program_options::value<std::string>(&name)->default_value("auto"),
                     ("linear solver: " + Poisson_mesh_editing::Automatic_solver_traits::name_list() +
                      " (auto: a factorization when it fits in memory, conjugate gradients otherwise)").c_str());
}

inline Poisson_mesh_editing::Automatic_solver_traits solver_from_option(const std::string& name)
{
  try
  {
    return Poisson_mesh_editing::Automatic_solver_traits(name);
  }
  catch(const Poisson_mesh_editing::Invalid_input& e)
  {
    throw Tool_error(std::string("--solver: ") + e.what());
  }
}

// A line on stderr saying which solver ran, when it was not a
// factorization (conjugate gradients are slower: the user should know why;
// PETSc: how many processes).
inline void tell_solver(const char* tool, const std::string& description)
{
  if(description.rfind("conjugate gradients", 0) == 0 || description.rfind("PETSc", 0) == 0)
    std::cerr << tool << ": solver: " << description << "\n";
}

// Under MPI (`mpirun -np P TOOL ... --solver petsc`) every process runs the
// tool on the same input and gets the same result: only rank 0 writes the
// output and reports; the others end quietly before writing.
inline bool output_process()
{
#ifdef PME_HAS_PETSC
  return Poisson_mesh_editing::Petsc_solver_traits::process_rank() == 0;
#else
  return true;
#endif
}

} // namespace pme_tool

#endif
