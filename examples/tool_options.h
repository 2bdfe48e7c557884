// Command-line parsing shared by the tools that take options
// (Boost.Program_options): named options plus positional input files.
#ifndef PME_TOOL_OPTIONS_H
#define PME_TOOL_OPTIONS_H

#include "tool_support.h"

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

} // namespace pme_tool

#endif
