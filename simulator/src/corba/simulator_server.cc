#include <sot/simulator/corba/simulator_server.hh>

#include "corba/corba_context.hh"
#include "corba/dynamics_simulator_servant.hh"
#include "corba/remote_controller.hh"

#include <sot/coshell/name_keeper.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb_arguments.hh>

#include <iostream>

namespace sot::simulator::corba {

// The servant outlives the ORB: the context (declared after it) shuts the ORB down first, once
// the keeper (declared after the context) has stopped.
struct SimulatorServer::Impl {
  DynamicsSimulatorServant servant;
  CorbaContext context;
  coshell::NameKeeper keeper;
  PortableServer::ObjectId_var id;
  OpenHRP::DynamicsSimulator_var reference;

  Impl(Simulation& simulation, std::mutex& mutex, const std::string& naming, const std::vector<std::string>& endpoints)
      : servant(simulation, mutex), context(naming, endpoints), keeper(context.orb(), "corbaname::" + naming) {}
};

std::vector<std::string> endpointsOf(const std::vector<std::string>& listen, const std::string& endpoint) {
  if (listen.empty()) return {endpoint};
  std::vector<std::string> endpoints;
  for (const std::string& address : listen) endpoints.push_back(coshell::endpointOf(address));
  return endpoints;
}

SimulatorServer::SimulatorServer(Simulation& simulation, std::mutex& simulationMutex, const std::string& naming,
                                 const std::vector<std::string>& endpoints, const std::string& registeredName)
    : impl_(std::make_unique<Impl>(simulation, simulationMutex, naming, endpoints)) {
  try {
    impl_->id = impl_->context.poa()->activate_object(&impl_->servant);
    impl_->reference = impl_->servant._this();
  } catch (const CORBA::Exception& error) {
    throw std::runtime_error("cannot serve the DynamicsSimulator: " + describe(error));
  }
  impl_->context.bind(registeredName, impl_->reference.in());
  impl_->keeper.keep(coshell::parseNamePath(registeredName), impl_->reference.in());
  impl_->keeper.start();
}

SimulatorServer::~SimulatorServer() {
  impl_->keeper.stop();  // before the context unbinds the name
  impl_->reference = OpenHRP::DynamicsSimulator::_nil();
  try {
    impl_->context.poa()->deactivate_object(impl_->id.in());
  } catch (const CORBA::Exception& error) {
    std::cerr << "sot-simulator: deactivating the DynamicsSimulator: " << describe(error) << "\n";
  }
}

std::unique_ptr<Controller> SimulatorServer::remoteController(const std::string& name) {
  CORBA::Object_var object = impl_->context.resolve(name);
  OpenHRP::Controller_var remote;
  try {
    remote = OpenHRP::Controller::_narrow(object.in());
  } catch (const CORBA::Exception& error) {
    throw std::runtime_error("remote controller " + name + " unreachable: " + describe(error));
  }
  if (CORBA::is_nil(remote)) throw std::runtime_error(name + " in the naming service is not an OpenHRP::Controller");
  return std::make_unique<RemoteController>(name, remote.in(), impl_->reference.in());
}

}  // namespace sot::simulator::corba
