#include <sot/simulator/control_loop.hh>

namespace sot::simulator {

ControlLoop::ControlLoop(Simulation& simulation, std::mutex& simulationMutex, Controller* controller,
                         SimulatedRobotIo* robotIo)
    : simulation_(simulation), mutex_(simulationMutex), controller_(controller), robotIo_(robotIo) {}

void ControlLoop::start() {
  if (!controller_) return;
  controller_->setModelName(simulation_.robot().name);
  controller_->setTimeStep(Simulation::kControlPeriod);
  controller_->initialize();
  controller_->start();
  started_ = true;
}

void ControlLoop::runPeriod() {
  if (controller_) {
    controller_->input();
    controller_->control();
    controller_->output();
  }
  const std::lock_guard lock(mutex_);
  if (robotIo_) robotIo_->commitReferences();
  simulation_.stepControlPeriod();
}

void ControlLoop::stop() {
  if (controller_ && started_) controller_->stop();
  started_ = false;
}

}  // namespace sot::simulator
