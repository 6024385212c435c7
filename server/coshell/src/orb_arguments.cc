#include <sot/coshell/orb_arguments.hh>

#include <charconv>
#include <cmath>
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

std::string endpointOf(const std::string& listen) {
  const std::size_t colon = listen.rfind(':');
  const std::string address = colon == std::string::npos ? listen : listen.substr(0, colon);
  const std::string port = colon == std::string::npos ? std::string() : listen.substr(colon + 1);
  if (address.empty() || address.find_first_of(" /[]") != std::string::npos)
    throw std::invalid_argument("--listen expects ADDRESS[:PORT], got '" + listen + "'");
  if (!port.empty()) {
    int value = 0;
    const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), value);
    if (error != std::errc() || end != port.data() + port.size() || value < 0 || value > 65535)
      throw std::invalid_argument("--listen expects a port in [0, 65535], got '" + port + "'");
  }
  return "giop:tcp:" + address + ":" + port;
}

OrbArguments splitOrbArguments(const std::vector<std::string>& args, OrbRole role) {
  OrbArguments out;
  const std::string programName = args.empty() ? std::string("sot") : args.front();
  out.orb.push_back(programName);
  out.program.push_back(programName);
  bool endpointGiven = false, timeoutGiven = false;
  // "--name VALUE" or "--name=VALUE" at args[i]; advances i past the value.
  const auto valueOf = [&](const std::string& name, std::size_t& i, const std::string& expected) {
    if (args[i] == name) {
      if (i + 1 == args.size()) throw std::invalid_argument(name + " expects " + expected);
      return args[++i];
    }
    return args[i].substr(name.size() + 1);
  };
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (role == OrbRole::Server && (a == "--listen" || startsWith(a, "--listen="))) {
      out.orb.push_back("-ORBendPoint");
      out.orb.push_back(endpointOf(valueOf("--listen", i, "ADDRESS[:PORT]")));
      endpointGiven = true;
    } else if (a == "--call-timeout" || startsWith(a, "--call-timeout=")) {
      const std::string value = valueOf("--call-timeout", i, "SECONDS");
      double seconds = 0;
      const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), seconds);
      // omniORB takes whole milliseconds, 0 meaning no limit: the least is 1 ms.
      if (error != std::errc() || end != value.data() + value.size() || !(seconds >= 0.001 && seconds <= 3600))
        throw std::invalid_argument("--call-timeout expects seconds in [0.001, 3600], got '" + value + "'");
      out.orb.push_back("-ORBclientCallTimeOutPeriod");
      out.orb.push_back(std::to_string(static_cast<long>(std::ceil(seconds * 1000))));
      timeoutGiven = true;
    } else if (a == "--naming" || startsWith(a, "--naming=")) {
      out.namingService = corbanameOf(valueOf("--naming", i, "HOST:PORT"));
      out.orb.push_back("-ORBInitRef");
      out.orb.push_back("NameService=" + out.namingService);
    } else if (startsWith(a, "-ORB")) {
      if (i + 1 == args.size()) throw std::invalid_argument(a + " expects a value");
      const std::string& value = args[++i];
      // Options that make an endpoint (not -ORBendPointPublish, nor -ORBendPointNoListen).
      if (a == "-ORBendPoint" || a == "-ORBendPointNoPublish") endpointGiven = true;
      if (a == "-ORBclientCallTimeOutPeriod") timeoutGiven = true;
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
  if (role == OrbRole::Server && !timeoutGiven) {
    out.orb.push_back("-ORBclientCallTimeOutPeriod");
    out.orb.push_back(std::to_string(static_cast<long>(kDefaultCallTimeoutSeconds * 1000)));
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
  std::string text;
  if (role == OrbRole::Server)
    text +=
        "  --listen ADDR[:PORT]  where to serve (repeatable; 127.0.0.1, any port, by default); the\n"
        "                        published references carry ADDR, which peers must reach\n";
  text += role == OrbRole::Server ? "  --call-timeout S      a remote call gives up after S seconds (default 10)\n"
                                  : "  --call-timeout S      a remote call gives up after S seconds (default: never)\n";
  return text + "  -ORB<option> VALUE    any omniORB option\n";
}

}  // namespace sot::coshell
