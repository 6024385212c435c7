#include "corba/remote_robot_io.hh"

#include <stdexcept>

namespace sot::simulator::corba {
namespace {

template <std::size_t N> void copyInto(std::array<double, N>& target, const OpenHRP::DblSequence& source) {
  for (std::size_t k = 0; k < N && k < source.length(); ++k) target[k] = source[static_cast<CORBA::ULong>(k)];
}

}  // namespace

RemoteRobotIo::RemoteRobotIo(std::map<std::string, std::string> options) : options_(std::move(options)) {}

void RemoteRobotIo::attach(OpenHRP::DynamicsSimulator_ptr simulator) {
  simulator_ = OpenHRP::DynamicsSimulator::_duplicate(simulator);
}

void RemoteRobotIo::setCharacter(const std::string& character) {
  if (CORBA::is_nil(simulator_)) throw std::runtime_error("setModelName before setDynamicsSimulator");
  character_ = character;
  OpenHRP::StringSequence_var names = simulator_->getCharacterJointNames(character.c_str());
  constexpr CORBA::ULong kMaxJoints = 1000;
  if (names->length() == 0 || names->length() > kMaxJoints) {
    throw std::runtime_error("the simulator names " + std::to_string(names->length()) + " joints for " + character +
                             ": expected 1 to " + std::to_string(kMaxJoints));
  }
  jointNames_.clear();
  for (CORBA::ULong j = 0; j < names->length(); ++j) jointNames_.emplace_back(names[j].in());
  CORBA::String_var path = simulator_->getCharacterModelPath(character.c_str());
  modelPath_ = path.in();
  fetchSensors();
}

void RemoteRobotIo::fetchSensors() {
  OpenHRP::SensorState_var state;
  simulator_->getCharacterSensorState(character_.c_str(), state.out());
  // The sizes come from another process: checked before anything is copied, and a wrong state
  // leaves the last good one in place.
  const std::size_t joints = jointNames_.size();
  if (state->q.length() != joints || state->dq.length() != joints) {
    throw std::runtime_error("the simulator sent " + std::to_string(state->q.length()) + " joint positions and " +
                             std::to_string(state->dq.length()) + " velocities for a robot of " +
                             std::to_string(joints) + " joints; the sensor state is refused");
  }
  sensors_.time = state->time;
  sensors_.jointPositions.assign(state->q.get_buffer(), state->q.get_buffer() + state->q.length());
  sensors_.jointVelocities.assign(state->dq.get_buffer(), state->dq.get_buffer() + state->dq.length());
  for (CORBA::ULong s = 0; s < state->force.length() && s < sensors_.forceSensors.size(); ++s) {
    copyInto(sensors_.forceSensors[s], state->force[s]);
  }
  if (state->rateGyro.length() > 0) copyInto(sensors_.rateGyro, state->rateGyro[0]);
  if (state->accel.length() > 0) copyInto(sensors_.accelerometer, state->accel[0]);
  copyInto(sensors_.attitude, state->attitude);
}

void RemoteRobotIo::setJointReferences(const std::vector<double>& positions) {
  pending_.length(static_cast<CORBA::ULong>(positions.size()));
  for (CORBA::ULong j = 0; j < positions.size(); ++j) pending_[j] = positions[j];
  hasPending_ = true;
}

void RemoteRobotIo::sendReferences() {
  if (!hasPending_) return;
  simulator_->setCharacterAllLinkData(character_.c_str(), OpenHRP::JOINT_VALUE, pending_);
  hasPending_ = false;
}

}  // namespace sot::simulator::corba
