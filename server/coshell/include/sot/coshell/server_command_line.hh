// A server's command line: the ORB's options (-ORB..., --naming) split off, the rest parsed with
// the program's own options. Header only, for the programs, which link Boost.program_options
// (sot_orb itself does not).
#pragma once

#include <sot/coshell/orb_arguments.hh>

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace sot::coshell {

// Throws on an unknown or malformed option, ORB's or the program's.
inline OrbArguments parseServerCommandLine(int argc, const char* const* argv,
                                           const boost::program_options::options_description& options,
                                           boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  OrbArguments args = splitOrbArguments(argc, argv, OrbRole::Server);
  po::store(po::command_line_parser(std::vector<std::string>(args.program.begin() + 1, args.program.end()))
                .options(options)
                .run(),
            vm);
  po::notify(vm);
  return args;
}

}  // namespace sot::coshell
