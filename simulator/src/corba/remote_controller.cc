#include "corba/remote_controller.hh"

#include <stdexcept>

#include "corba/corba_context.hh"

namespace sot::simulator::corba {

RemoteController::RemoteController(std::string name, OpenHRP::Controller_ptr remote,
                                   OpenHRP::DynamicsSimulator_ptr simulator)
    : name_(std::move(name)), remote_(OpenHRP::Controller::_duplicate(remote)) {
  invoke("setDynamicsSimulator", [&] { remote_->setDynamicsSimulator(simulator); });
}

template <typename Call> void RemoteController::invoke(const char* operation, Call&& call) {
  try {
    call();
  } catch (const CORBA::Exception& error) {
    throw std::runtime_error("remote controller " + name_ + ": " + operation + " failed: " + describe(error));
  }
}

void RemoteController::setModelName(const std::string& name) {
  invoke("setModelName", [&] { remote_->setModelName(name.c_str()); });
}
void RemoteController::setTimeStep(double seconds) {
  invoke("setTimeStep", [&] { remote_->setTimeStep(seconds); });
}
void RemoteController::initialize() {
  invoke("initialize", [&] { remote_->initialize(); });
}
void RemoteController::start() {
  invoke("start", [&] { remote_->start(); });
}
void RemoteController::input() {
  invoke("input", [&] { remote_->input(); });
}
void RemoteController::control() {
  invoke("control", [&] { remote_->control(); });
}
void RemoteController::output() {
  invoke("output", [&] { remote_->output(); });
}
void RemoteController::stop() {
  invoke("stop", [&] { remote_->stop(); });
}

}  // namespace sot::simulator::corba
