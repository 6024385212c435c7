#include <sot/coshell/orb_arguments.hh>

#include <charconv>
#include <filesystem>
#include <stdexcept>

namespace sot::coshell {
namespace {

constexpr const char* kLoopbackEndpoint = "giop:tcp:127.0.0.1:";

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

}  // namespace

std::string corbanameOf(const std::string& hostPort) {
  const std::size_t colon = hostPort.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == hostPort.size()) {
    throw std::invalid_argument("--naming expects HOST:PORT, got '" + hostPort + "'");
  }
  const std::string port = hostPort.substr(colon + 1);
  int value = 0;
  const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (error != std::errc() || end != port.data() + port.size() || value < 1 || value > 65535) {
    throw std::invalid_argument("--naming expects a port in [1, 65535], got '" + port + "'");
  }
  return "corbaname::" + hostPort;
}

OrbArguments splitOrbArguments(const std::vector<std::string>& args, OrbRole role) {
  OrbArguments out;
  const std::string programName = args.empty() ? std::string("sot") : args.front();
  out.orb.push_back(programName);
  out.program.push_back(programName);
  bool endpointGiven = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--naming" || startsWith(a, "--naming=")) {
      std::string value;
      if (a == "--naming") {
        if (i + 1 == args.size()) throw std::invalid_argument("--naming expects HOST:PORT");
        value = args[++i];
      } else {
        value = a.substr(std::string("--naming=").size());
      }
      out.namingService = corbanameOf(value);
      out.orb.push_back("-ORBInitRef");
      out.orb.push_back("NameService=" + out.namingService);
    } else if (startsWith(a, "-ORB")) {
      if (i + 1 == args.size()) throw std::invalid_argument(a + " expects a value");
      const std::string& value = args[++i];
      if (startsWith(a, "-ORBendPoint")) endpointGiven = true;
      if (a == "-ORBInitRef" && startsWith(value, "NameService=")) {
        out.namingService = value.substr(std::string("NameService=").size());
      }
      if (a == "-ORBDefaultInitRef" && out.namingService.empty()) out.namingService = value + "/NameService";
      out.orb.push_back(a);
      out.orb.push_back(value);
    } else {
      out.program.push_back(a);
    }
  }
  if (role == OrbRole::Server && !endpointGiven) {
    out.orb.push_back("-ORBendPoint");
    out.orb.push_back(kLoopbackEndpoint);
  }
  if (out.namingService.empty())
    out.namingService = "the NameService of omniORB's configuration ($OMNIORB_CONFIG or /etc/omniORB.cfg)";
  return out;
}

OrbArguments splitOrbArguments(int argc, const char* const* argv, OrbRole role) {
  return splitOrbArguments(std::vector<std::string>(argv, argv + argc), role);
}

void addOperatorSocket(OrbArguments& args, const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::symlink_status(path, error);
  if (std::filesystem::is_socket(status)) {
    std::filesystem::remove(path, error);
  } else if (std::filesystem::exists(status)) {
    throw std::runtime_error("--operator-socket " + path + ": the path exists and is not a socket");
  }
  const std::vector<std::string> unix{"-ORBendPoint", "giop:unix:" + path, "-ORBunixTransportPermission", "0600"};
  args.orb.insert(args.orb.begin() + 1, unix.begin(), unix.end());
}

std::string orbOptionsHelp(OrbRole role) {
  return std::string("  -ORB<option> VALUE    any omniORB option") +
         (role == OrbRole::Server ? " (endpoint: giop:tcp:127.0.0.1: by default)\n" : "\n");
}

}  // namespace sot::coshell
