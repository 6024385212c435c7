#include "corba/controller_servant.hh"

#include <iostream>

#include "corba/corba_context.hh"

namespace sot::simulator::corba {

template <typename Call> void ControllerServant::guarded(const char* operation, Call&& call) {
  try {
    call();
  } catch (const CORBA::Exception& error) {
    std::cerr << "controller " << operation << ": simulator call failed: " << describe(error) << "\n";
    throw CORBA::UNKNOWN();
  } catch (const std::exception& error) {
    std::cerr << "controller " << operation << ": " << error.what() << "\n";
    throw CORBA::UNKNOWN();
  } catch (...) {
    std::cerr << "controller " << operation << ": an exception that is not a std::exception\n";
    throw CORBA::UNKNOWN();
  }
}

void ControllerServant::setDynamicsSimulator(OpenHRP::DynamicsSimulator_ptr simulator) {
  guarded("setDynamicsSimulator", [&] { io_.attach(simulator); });
}

void ControllerServant::setModelName(const char* name) {
  guarded("setModelName", [&] {
    io_.setCharacter(name);
    controller_->setModelName(name);
  });
}

void ControllerServant::setTimeStep(CORBA::Double seconds) {
  guarded("setTimeStep", [&] { controller_->setTimeStep(seconds); });
}

void ControllerServant::initialize() {
  guarded("initialize", [&] { controller_->initialize(); });
}

void ControllerServant::start() {
  guarded("start", [&] {
    io_.fetchSensors();
    controller_->start();
  });
}

void ControllerServant::input() {
  guarded("input", [&] {
    io_.fetchSensors();
    controller_->input();
  });
}

void ControllerServant::control() {
  guarded("control", [&] { controller_->control(); });
}

void ControllerServant::output() {
  guarded("output", [&] {
    controller_->output();
    io_.sendReferences();
  });
}

void ControllerServant::stop() {
  guarded("stop", [&] { controller_->stop(); });
}

}  // namespace sot::simulator::corba
