// sot-controller: the SoT controller served as a remote OpenHRP::Controller. sot-simulator
// drives it with --remote-controller NAME; it reads sensors and writes references through
// the simulator's OpenHRP::DynamicsSimulator, and serves the coshell like the in-process one.
#include <sot/openhrp/sot_controller.hh>
#include <sot/simulator/corba/controller_server.hh>
#include <sot/simulator/corba/simulator_server.hh>

#include <boost/program_options.hpp>

#include <iostream>

namespace po = boost::program_options;

int main(int argc, char** argv) {
  po::options_description description(
      "sot-controller: the Stack of Tasks as a remote OpenHRP controller\n"
      "usage: sot-controller [--naming HOST:PORT] [--name CTX/NAME] [--script FILE] [--no-coshell]\n");
  sot::simulator::corba::ControllerServerOptions server;
  std::string script;
  std::string coshellName;
  description.add_options()("help,h", "this help")("naming", po::value(&server.naming)->default_value(server.naming),
                                                   "naming service HOST:PORT")(
      "name", po::value(&server.name)->default_value(server.name), "where the controller is registered")(
      "endpoint", po::value<std::string>()->default_value(server.endpoints.front()), "where this process listens")(
      "listen", po::value<std::vector<std::string>>()->default_value({}, "")->composing(),
      "ADDRESS[:PORT] to serve on instead of --endpoint (repeatable); the published references carry ADDRESS")(
      "script", po::value(&script), "init script run at initialize (e.g. scripts/hrp2-init.sot)")(
      "coshell", po::value(&coshellName)->default_value("sot/coshell"), "where the coshell is registered")(
      "no-coshell", "do not serve the coshell")("allow-read", po::value<std::string>(),
                                                "DIR[:DIR...] clients may read besides the working directory")(
      "allow-write", po::value<std::string>(), "DIR[:DIR...] clients may write besides the working directory's out/")(
      "allow-plugin-path", po::value<std::string>(), "DIR[:DIR...] clients may load plugins from by path");
  po::variables_map options;
  try {
    po::store(po::parse_command_line(argc, argv, description), options);
    po::notify(options);
    server.endpoints = sot::simulator::corba::endpointsOf(options["listen"].as<std::vector<std::string>>(),
                                                          options["endpoint"].as<std::string>());
  } catch (const std::exception& error) {
    std::cerr << "sot-controller: " << error.what() << "\n" << description;
    return 2;
  }
  if (options.count("help")) {
    std::cout << description;
    return 0;
  }
  if (!script.empty()) server.options["script"] = script;
  for (const char* key : {"allow-read", "allow-write", "allow-plugin-path"}) {
    if (options.count(key)) server.options[key] = options[key].as<std::string>();
  }
  if (!options.count("no-coshell")) {
    server.options["naming"] = server.naming;
    server.options["coshell"] = coshellName;
  }
  return sot::simulator::corba::serveController(
      server, [](sot::simulator::RobotIo& io) { return std::make_unique<sot::openhrp::SotController>(io); });
}
