#include "corba/dynamics_simulator_servant.hh"

#include <cmath>

namespace sot::simulator::corba {
namespace {

template <typename Range> OpenHRP::DblSequence toSequence(const Range& values) {
  OpenHRP::DblSequence sequence;
  sequence.length(static_cast<CORBA::ULong>(std::size(values)));
  CORBA::ULong i = 0;
  for (const double value : values) sequence[i++] = value;
  return sequence;
}

OpenHRP::DblSequence poseSequence(const Eigen::Isometry3d& pose) {
  OpenHRP::DblSequence sequence;
  sequence.length(12);
  for (int k = 0; k < 3; ++k) sequence[k] = pose.translation()[k];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) sequence[3 + 3 * r + c] = pose.linear()(r, c);
  }
  return sequence;
}

}  // namespace

DynamicsSimulatorServant::DynamicsSimulatorServant(Simulation& simulation, std::mutex& mutex)
    : simulation_(simulation), mutex_(mutex) {}

void DynamicsSimulatorServant::checkCharacter(const char* characterName) const {
  if (simulation_.robot().name != characterName) throw OpenHRP::UnknownName(characterName);
}

void DynamicsSimulatorServant::checkFrame(const char* name) const {
  if (simulation_.robot().linkIndex(name) < 0 && !simulation_.robot().frame(name)) {
    throw OpenHRP::UnknownName(name);
  }
}

OpenHRP::StringSequence* DynamicsSimulatorServant::getCharacterSensorNames(const char* characterName) {
  checkCharacter(characterName);
  auto* names = new OpenHRP::StringSequence;
  names->length(static_cast<CORBA::ULong>(kForceSensorNames.size()));
  for (CORBA::ULong i = 0; i < kForceSensorNames.size(); ++i) (*names)[i] = kForceSensorNames[i];
  return names;
}

OpenHRP::StringSequence* DynamicsSimulatorServant::getCharacterJointNames(const char* characterName) {
  checkCharacter(characterName);
  auto* names = new OpenHRP::StringSequence;
  const std::vector<std::string>& joints = simulation_.jointNames();
  names->length(static_cast<CORBA::ULong>(joints.size()));
  for (CORBA::ULong i = 0; i < joints.size(); ++i) (*names)[i] = joints[i].c_str();
  return names;
}

char* DynamicsSimulatorServant::getCharacterModelPath(const char* characterName) {
  checkCharacter(characterName);
  return CORBA::string_dup(simulation_.robot().path.c_str());
}

void DynamicsSimulatorServant::getCharacterSensorState(const char* characterName, OpenHRP::SensorState_out state) {
  checkCharacter(characterName);
  const std::lock_guard lock(mutex_);
  const SensorState& sensors = simulation_.sensors();
  auto* result = new OpenHRP::SensorState;
  result->time = sensors.time;
  result->q = toSequence(sensors.jointPositions);
  result->dq = toSequence(sensors.jointVelocities);
  result->force.length(static_cast<CORBA::ULong>(sensors.forceSensors.size()));
  for (CORBA::ULong s = 0; s < sensors.forceSensors.size(); ++s) result->force[s] = toSequence(sensors.forceSensors[s]);
  result->rateGyro.length(1);
  result->rateGyro[0] = toSequence(sensors.rateGyro);
  result->accel.length(1);
  result->accel[0] = toSequence(sensors.accelerometer);
  result->attitude = toSequence(sensors.attitude);
  state = result;
}

void DynamicsSimulatorServant::getCharacterSensorValues(const char* characterName, const char* sensorName,
                                                        OpenHRP::DblSequence_out values) {
  checkCharacter(characterName);
  const std::lock_guard lock(mutex_);
  const SensorState& sensors = simulation_.sensors();
  for (std::size_t s = 0; s < kForceSensorNames.size(); ++s) {
    if (std::string(kForceSensorNames[s]) == sensorName) {
      values = new OpenHRP::DblSequence(toSequence(sensors.forceSensors[s]));
      return;
    }
  }
  const std::string name(sensorName);
  if (name == "gyrometer") {
    values = new OpenHRP::DblSequence(toSequence(sensors.rateGyro));
  } else if (name == "accelerometer") {
    values = new OpenHRP::DblSequence(toSequence(sensors.accelerometer));
  } else if (name == "attitude") {
    values = new OpenHRP::DblSequence(toSequence(sensors.attitude));
  } else {
    throw OpenHRP::UnknownName(sensorName);
  }
}

void DynamicsSimulatorServant::getCharacterLinkData(const char* characterName, const char* linkName,
                                                    OpenHRP::LinkDataType type, OpenHRP::DblSequence_out data) {
  checkCharacter(characterName);
  const std::lock_guard lock(mutex_);
  if (type == OpenHRP::ABS_TRANSFORM) {
    checkFrame(linkName);
    data = new OpenHRP::DblSequence(poseSequence(simulation_.framePose(linkName)));
    return;
  }
  const int link = simulation_.robot().linkIndex(linkName);
  if (link < 0) throw OpenHRP::UnknownName(linkName);
  const int joint = simulation_.robot().links[link].joint;
  if (joint < 0) throw OpenHRP::InvalidRequest("the root link has no joint");
  const SensorState& sensors = simulation_.sensors();
  const double value = type == OpenHRP::JOINT_VALUE ? sensors.jointPositions[joint] : sensors.jointVelocities[joint];
  data = new OpenHRP::DblSequence(toSequence(std::array<double, 1>{value}));
}

void DynamicsSimulatorServant::getCharacterAllLinkData(const char* characterName, OpenHRP::LinkDataType type,
                                                       OpenHRP::DblSequence_out data) {
  checkCharacter(characterName);
  const std::lock_guard lock(mutex_);
  const SensorState& sensors = simulation_.sensors();
  switch (type) {
    case OpenHRP::JOINT_VALUE: data = new OpenHRP::DblSequence(toSequence(sensors.jointPositions)); return;
    case OpenHRP::JOINT_VELOCITY: data = new OpenHRP::DblSequence(toSequence(sensors.jointVelocities)); return;
    default: throw OpenHRP::InvalidRequest("getCharacterAllLinkData supports JOINT_VALUE and JOINT_VELOCITY");
  }
}

void DynamicsSimulatorServant::setCharacterAllLinkData(const char* characterName, OpenHRP::LinkDataType type,
                                                       const OpenHRP::DblSequence& data) {
  checkCharacter(characterName);
  if (type != OpenHRP::JOINT_VALUE) throw OpenHRP::InvalidRequest("only JOINT_VALUE references can be set");
  const std::lock_guard lock(mutex_);
  if (data.length() != simulation_.jointNames().size()) {
    throw OpenHRP::InvalidRequest(("expected " + std::to_string(simulation_.jointNames().size()) +
                                   " joint references, got " + std::to_string(data.length()))
                                      .c_str());
  }
  std::vector<double> references(data.length());
  for (CORBA::ULong j = 0; j < data.length(); ++j) references[j] = data[j];
  simulation_.setJointReferences(references);
}

void DynamicsSimulatorServant::stepSimulation() {
  const std::lock_guard lock(mutex_);
  simulation_.stepControlPeriod();
}

CORBA::Double DynamicsSimulatorServant::currentTime() {
  const std::lock_guard lock(mutex_);
  return simulation_.time();
}

void DynamicsSimulatorServant::getWorldState(OpenHRP::WorldState_out state) {
  const std::lock_guard lock(mutex_);
  auto* world = new OpenHRP::WorldState;
  world->time = simulation_.time();
  world->characterPositions.length(1);
  OpenHRP::CharacterPosition& character = world->characterPositions[0];
  character.characterName = simulation_.robot().name.c_str();
  const std::vector<RobotLink>& links = simulation_.robot().links;
  character.linkNames.length(static_cast<CORBA::ULong>(links.size()));
  character.linkPositions.length(static_cast<CORBA::ULong>(links.size()));
  for (CORBA::ULong i = 0; i < links.size(); ++i) {
    character.linkNames[i] = links[i].name.c_str();
    const Eigen::Isometry3d pose = simulation_.framePose(links[i].name);
    for (int k = 0; k < 3; ++k) character.linkPositions[i].p[k] = pose.translation()[k];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) character.linkPositions[i].R[3 * r + c] = pose.linear()(r, c);
    }
  }
  state = world;
}

void DynamicsSimulatorServant::setExternalWrench(const char* characterName, const char* linkName,
                                                 const OpenHRP::DblSequence& wrench, CORBA::Double duration) {
  checkCharacter(characterName);
  checkFrame(linkName);
  if (wrench.length() != 6) throw OpenHRP::InvalidRequest("a wrench has 6 components");
  if (!(duration > 0.0)) throw OpenHRP::InvalidRequest("the duration must be positive");
  for (CORBA::ULong k = 0; k < 6; ++k) {
    if (!std::isfinite(wrench[k])) throw OpenHRP::InvalidRequest("the wrench must be finite");
  }
  const std::lock_guard lock(mutex_);
  simulation_.applyExternalWrench(linkName, Eigen::Vector3d(wrench[0], wrench[1], wrench[2]),
                                  Eigen::Vector3d(wrench[3], wrench[4], wrench[5]), duration);
}

void DynamicsSimulatorServant::setPersonEnabled(const char* frameName, CORBA::Boolean enabled) {
  checkFrame(frameName);
  const std::lock_guard lock(mutex_);
  simulation_.setPersonEnabled(frameName, enabled);
}

void DynamicsSimulatorServant::setPersonTarget(const char* frameName, const OpenHRP::DblArray3 anchor) {
  checkFrame(frameName);
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(anchor[k])) throw OpenHRP::InvalidRequest("the anchor must be finite");
  }
  const std::lock_guard lock(mutex_);
  simulation_.setPersonTarget(frameName, Eigen::Vector3d(anchor[0], anchor[1], anchor[2]));
}

OpenHRP::PersonStateSequence* DynamicsSimulatorServant::getPersons() {
  std::vector<Simulation::PersonReading> readings;
  {
    const std::lock_guard lock(mutex_);
    simulation_.persons(readings);
  }
  auto* persons = new OpenHRP::PersonStateSequence;
  persons->length(static_cast<CORBA::ULong>(readings.size()));
  for (CORBA::ULong i = 0; i < readings.size(); ++i) {
    const Simulation::PersonReading& reading = readings[i];
    OpenHRP::PersonState& person = (*persons)[i];
    person.frame = reading.frame.c_str();
    person.holding = reading.hand.has_value();
    const Eigen::Vector3d hand = reading.hand.value_or(reading.held);
    for (int k = 0; k < 3; ++k) {
      person.hand[k] = hand[k];
      person.held[k] = reading.held[k];
      person.force[k] = reading.force[k];
    }
  }
  return persons;
}

}  // namespace sot::simulator::corba
