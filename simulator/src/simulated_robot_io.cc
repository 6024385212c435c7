#include <sot/simulator/simulated_robot_io.hh>

namespace sot::simulator {

SimulatedRobotIo::SimulatedRobotIo(Simulation& simulation, std::map<std::string, std::string> options)
    : simulation_(simulation), options_(std::move(options)) {}

const SensorState& SimulatedRobotIo::sensors() const { return simulation_.sensors(); }

void SimulatedRobotIo::setJointReferences(const std::vector<double>& positions) {
  pending_ = positions;
  hasPending_ = true;
}

const std::vector<std::string>& SimulatedRobotIo::jointNames() const { return simulation_.jointNames(); }
std::string SimulatedRobotIo::modelPath() const { return simulation_.robot().path; }
const std::map<std::string, std::string>& SimulatedRobotIo::options() const { return options_; }

void SimulatedRobotIo::commitReferences() {
  if (!hasPending_) return;
  simulation_.setJointReferences(pending_);
  hasPending_ = false;
}

}  // namespace sot::simulator
