#pragma once
// Serves any in-process Controller as a remote OpenHRP::Controller (the OpenHRP way: the
// simulator calls input/control/output; the controller's RobotIo reads the sensors and
// writes the references through the simulator's OpenHRP::DynamicsSimulator).
//
//   int main() {
//     sot::simulator::corba::ControllerServerOptions options;
//     options.naming = "127.0.0.1:2809";
//     options.name = "sot/sot-controller";
//     return sot::simulator::corba::serveController(options, [](sot::simulator::RobotIo& io) {
//       return std::make_unique<MyController>(io);
//     });
//   }

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <sot/simulator/controller.hh>

namespace sot::simulator::corba {

struct ControllerServerOptions {
  std::string naming = "127.0.0.1:2809";                      // HOST:PORT of the naming service
  std::string name = "sot/sot-controller";                    // where to register the controller
  std::vector<std::string> endpoints{"giop:tcp:127.0.0.1:"};  // where to listen (loopback by default)
  std::map<std::string, std::string> options;                 // RobotIo::options()
};

using ControllerMaker = std::function<std::unique_ptr<Controller>(RobotIo& io)>;

// Registers the controller and serves it until SIGINT or SIGTERM, then unregisters it.
// Call it from main() before any other thread starts (it blocks both signals in the
// calling thread so that every ORB thread inherits the mask). Returns the exit status.
int serveController(const ControllerServerOptions& options, const ControllerMaker& make);

}  // namespace sot::simulator::corba
