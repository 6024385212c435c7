#pragma once
// The simulator on CORBA: serves a Simulation as OpenHRP::DynamicsSimulator, registered in
// the naming service, and reaches remote OpenHRP::Controller objects by name.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <sot/simulator/controller.hh>
#include <sot/simulator/simulation.hh>

namespace sot::simulator::corba {

inline constexpr const char* kDynamicsSimulatorName = "sot/DynamicsSimulator";

// The endpoints of --listen ADDRESS[:PORT] options, or `endpoint` (--endpoint) when there are none;
// throws std::invalid_argument on a malformed address.
std::vector<std::string> endpointsOf(const std::vector<std::string>& listen, const std::string& endpoint);

class SimulatorServer {
 public:
  // naming: "HOST:PORT" of the naming service; endpoints: where this process listens
  // (loopback by default). Throws std::runtime_error if the naming service is unreachable.
  SimulatorServer(Simulation& simulation, std::mutex& simulationMutex, const std::string& naming,
                  const std::vector<std::string>& endpoints = {"giop:tcp:127.0.0.1:"},
                  const std::string& registeredName = kDynamicsSimulatorName);
  // Unregisters the name and shuts the ORB down.
  ~SimulatorServer();
  SimulatorServer(const SimulatorServer&) = delete;
  SimulatorServer& operator=(const SimulatorServer&) = delete;

  // The remote OpenHRP::Controller registered as `name` (e.g. "sot/sot-controller"),
  // already given this DynamicsSimulator. Throws std::runtime_error if it is not there.
  std::unique_ptr<Controller> remoteController(const std::string& name);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sot::simulator::corba
