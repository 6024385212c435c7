// Command-line arguments of a CORBA process: what goes to ORB_init, what stays for the program.
//
//   --naming HOST:PORT   becomes  -ORBInitRef NameService=corbaname::HOST:PORT
//   -ORB<option> VALUE   goes to the ORB unchanged
//
// A server listens on loopback (-ORBendPoint giop:tcp:127.0.0.1:) unless an endpoint is given.
#pragma once

#include <string>
#include <vector>

namespace sot::coshell {

enum class OrbRole { Client, Server };

struct OrbArguments {
  std::vector<std::string> orb;      // for ORB_init, the program name first
  std::vector<std::string> program;  // everything else, the program name first
  std::string namingService;         // where NameService will be looked for, for messages
};

// Throws std::invalid_argument on a malformed --naming or an -ORB option without its value.
OrbArguments splitOrbArguments(const std::vector<std::string>& args, OrbRole role);
OrbArguments splitOrbArguments(int argc, const char* const* argv, OrbRole role);

// The --help line for the -ORB options, the same in every program; a server says its default endpoint.
std::string orbOptionsHelp(OrbRole role);

// Makes a server's ORB also listen on the Unix socket `path`, first (so local clients take it),
// created with mode 0600. A stale socket left there by a server that died is removed; anything
// else at `path` is an error (std::runtime_error).
void addOperatorSocket(OrbArguments& args, const std::string& path);

// "HOST:PORT" → "corbaname::HOST:PORT"; throws std::invalid_argument when it is not HOST:PORT.
std::string corbanameOf(const std::string& hostPort);

}  // namespace sot::coshell
