// sot-remote-controller: serves a controller plugin as a remote OpenHRP::Controller.
#include <boost/program_options.hpp>

#include <iostream>

#include <sot/simulator/controller_library.hh>
#include <sot/simulator/corba/controller_server.hh>
#include <sot/simulator/corba/simulator_server.hh>

namespace po = boost::program_options;

int main(int argc, char** argv) {
  po::options_description description(
      "sot-remote-controller: serves a controller plugin as a remote OpenHRP::Controller until SIGINT/SIGTERM\n"
      "Options");
  description.add_options()("help,h", "print this help")("controller", po::value<std::string>()->required(),
                                                         "controller plugin (shared library)")(
      "name", po::value<std::string>()->default_value("sot/sot-controller"), "name in the naming service")(
      "naming", po::value<std::string>()->default_value("127.0.0.1:2809"), "HOST:PORT of the naming service")(
      "endpoint", po::value<std::string>()->default_value("giop:tcp:127.0.0.1:"), "CORBA endpoint to listen on")(
      "listen", po::value<std::vector<std::string>>()->default_value({}, "")->composing(),
      "ADDRESS[:PORT] to serve on instead (repeatable); the published references carry ADDRESS")(
      "controller-option", po::value<std::vector<std::string>>()->default_value({}, "")->composing(),
      "KEY=VALUE handed to the controller (repeatable)");
  po::variables_map arguments;
  sot::simulator::corba::ControllerServerOptions options;
  try {
    po::store(po::parse_command_line(argc, argv, description), arguments);
    if (arguments.count("help")) {
      std::cout << description << "\n";
      return 0;
    }
    po::notify(arguments);
    options.naming = arguments["naming"].as<std::string>();
    options.name = arguments["name"].as<std::string>();
    options.endpoints = sot::simulator::corba::endpointsOf(arguments["listen"].as<std::vector<std::string>>(),
                                                           arguments["endpoint"].as<std::string>());
    for (const std::string& pair : arguments["controller-option"].as<std::vector<std::string>>()) {
      const auto equals = pair.find('=');
      if (equals == std::string::npos || equals == 0) throw po::error("--controller-option expects KEY=VALUE");
      options.options[pair.substr(0, equals)] = pair.substr(equals + 1);
    }
  } catch (const std::exception& error) {
    std::cerr << "sot-remote-controller: " << error.what() << "\n" << description << "\n";
    return 2;
  }
  try {
    const sot::simulator::ControllerLibrary library(arguments["controller"].as<std::string>());
    return sot::simulator::corba::serveController(options,
                                                  [&](sot::simulator::RobotIo& io) { return library.create(io); });
  } catch (const std::exception& error) {
    std::cerr << "sot-remote-controller: " << error.what() << "\n";
    return 1;
  }
}
