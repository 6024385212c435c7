// Command-line arguments of a CORBA process: what goes to ORB_init, what stays for the program.
//
//   --naming HOST:PORT        becomes  -ORBInitRef NameService=corbaname::HOST:PORT
//   --listen ADDRESS[:PORT]   (a server; repeatable) becomes  -ORBendPoint giop:tcp:ADDRESS:PORT,
//                             and the references it publishes carry that address
//   --call-timeout SECONDS    becomes  -ORBclientCallTimeOutPeriod (ms)
//   -ORB<option> VALUE        goes to the ORB unchanged
//
// A server listens on loopback (-ORBendPoint giop:tcp:127.0.0.1:) unless an endpoint is given.
// A server's remote calls give up after kDefaultCallTimeoutSeconds unless told otherwise, so that
// it never hangs on a peer that stopped answering (a dead host, a cut link). A client's calls have
// no limit unless given one: with a limit, omniORB reports a call on a connection its restarted
// server had closed as COMM_FAILURE (completion unknown) instead of sending it again by itself,
// and a command whose fate is unknown is not repeated (CoshellClient).
#pragma once

#include <string>
#include <vector>

namespace sot::coshell {

enum class OrbRole { Client, Server };

inline constexpr double kDefaultCallTimeoutSeconds = 10;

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

// "10.0.0.1:4000" → "giop:tcp:10.0.0.1:4000", "10.0.0.1" → "giop:tcp:10.0.0.1:" (any port);
// throws std::invalid_argument naming what is wrong.
std::string endpointOf(const std::string& listen);

}  // namespace sot::coshell
