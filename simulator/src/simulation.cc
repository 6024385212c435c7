// The simulation as a whole: it puts together the world, the robot's body, the environment, the
// servos, the external loads and the sensors, and steps them: each physics step drives the
// servos, applies the loads, steps Bullet and reads the links back; after each control period
// the sensors are sampled. A physics step whose result diverged ends the stepping for good.
#include <sot/simulator/simulation.hh>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "divergence_check.hh"
#include "external_loads.hh"
#include "force_sensors.hh"
#include "joint_servos.hh"
#include "joint_space_inverse_inertia.hh"
#include "physics_world.hh"
#include "robot_body.hh"
#include "sensor_model.hh"
#include "waist_imu.hh"

namespace sot::simulator {
namespace {

// A misnamed posture joint is the first error of a scene to report, before the robot is built.
Scene withKnownPostureJoints(const Scene& scene, const RobotDescription& robot) {
  checkPostureJoints(scene, robot);
  return scene;
}

std::vector<std::string> jointNamesOf(const RobotDescription& robot) {
  std::vector<std::string> names;
  for (const RobotJoint& joint : robot.joints) names.push_back(joint.name);
  return names;
}

}  // namespace

// The members are built in declaration order, which is the order their objects enter the
// Bullet world (and so the order of the solver's rows) and the order of the scene's errors.
struct Simulation::Impl {
  RobotDescription robot;
  Scene scene;
  std::vector<std::string> jointNames;
  PhysicsWorld physics;
  RobotBody body;
  StaticEnvironment environment;
  JointServos servos;
  ForceSensors forceSensors;
  ExternalLoads loads;
  std::optional<JointSpaceInverseInertia> inverseInertia;  // with the lcp solver
  SensorModel sensorModel;
  SensorState sensors, everyStep;  // everyStep: the force sensors read after each physics step
  ContactSolveStatistics contactSolve;
  ResidualHistogram residuals;
  std::size_t unconverged = 0;
  double time = 0.0;
  std::optional<std::string> divergence;  // PhysicsDiverged's message, once the physics diverged

  explicit Impl(const Scene& sceneIn);
  // False when the step diverged.
  bool physicsStep(double fraction);
  void sample();
};

Simulation::Impl::Impl(const Scene& sceneIn)
    : robot(loadRobotDescription(sceneIn.robot)),
      scene(withKnownPostureJoints(sceneIn, robot)),
      jointNames(jointNamesOf(robot)),
      physics(scene, kGravity),
      body(robot, scene, physics.world()),
      environment(physics, scene),
      servos(robot, scene, physics.world(), body, kPhysicsStep),
      forceSensors(robot, body),
      loads(robot, scene),
      sensorModel(scene.sensorModel, kPhysicsStep) {
  body.place(servos.references(), scene.basePosition, scene.baseRpy);
  if (MultiBodyLcpSolver* lcp = physics.lcpSolver()) {
    inverseInertia.emplace(robot, body);
    lcp->setJointSpaceInverseInertia(&body.multiBody(), inverseInertia->data());
    servos.setResponsesComputed(false);
  }
  sensors.jointPositions.resize(robot.joints.size());
  sensors.jointVelocities.resize(robot.joints.size());
  sample();
}

bool Simulation::Impl::physicsStep(double fraction) {
  servos.driveTowards(fraction);
  loads.apply(body, time);
  if (inverseInertia) inverseInertia->update(body);
  physics.world().stepSimulation(kPhysicsStep, 0, kPhysicsStep);
  time += kPhysicsStep;
  if (const ContactSolveReport* solve = physics.lastContactSolve()) {
    contactSolve.residual = std::max(contactSolve.residual, solve->residual);
    contactSolve.complementarity = std::max(contactSolve.complementarity, solve->complementarity);
    contactSolve.factorisations = std::max(contactSolve.factorisations, solve->factorisations);
    if (!solve->converged) ++contactSolve.unconverged, ++unconverged;
    if (solve->rows > 0) residuals.add(solve->residual);
  }
  if (const std::optional<std::string> what = findDivergence(body.multiBody(), robot)) {
    char when[64];
    std::snprintf(when, sizeof when, "the physics diverged at t=%.3f s: ", time);
    divergence = when + *what;
    return false;
  }
  body.advanceLinkStates();
  if (sensorModel.readsEveryStep()) {
    forceSensors.measure(body, loads, physics.dispatcher(), everyStep);
    sensorModel.filterStep(everyStep.forceSensors);
  }
  return true;
}

void Simulation::Impl::sample() {
  sensors.time = time;
  const btMultiBody& multiBody = body.multiBody();
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    sensors.jointPositions[j] = multiBody.getJointPos(RobotBody::bulletIndex(robot.joints[j].link));
    sensors.jointVelocities[j] = multiBody.getJointVel(RobotBody::bulletIndex(robot.joints[j].link));
  }
  forceSensors.measure(body, loads, physics.dispatcher(), sensors);
  sampleWaistImu(body, sensors);
  sensorModel.finish(sensors);
}

Simulation::Simulation(const Scene& scene) : impl_(std::make_unique<Impl>(scene)) {}
Simulation::~Simulation() = default;

const RobotDescription& Simulation::robot() const { return impl_->robot; }
const std::vector<std::string>& Simulation::jointNames() const { return impl_->jointNames; }
double Simulation::time() const { return impl_->time; }

void Simulation::setJointReferences(const std::vector<double>& positions) {
  impl_->servos.setReferences(positions, impl_->time);
}

const std::vector<double>& Simulation::jointReferences() const { return impl_->servos.references(); }
const ReferenceGuard& Simulation::referenceGuard() const { return impl_->servos.guard(); }

void Simulation::stepControlPeriod() {
  if (impl_->divergence) throw PhysicsDiverged(*impl_->divergence);
  impl_->contactSolve = ContactSolveStatistics{};
  for (int k = 1; k <= kStepsPerControlPeriod; ++k) {
    if (!impl_->physicsStep(static_cast<double>(k) / kStepsPerControlPeriod)) {
      throw PhysicsDiverged(*impl_->divergence);
    }
  }
  impl_->servos.endControlPeriod();
  impl_->sample();
}

const SensorState& Simulation::sensors() const { return impl_->sensors; }
const ContactSolveStatistics& Simulation::contactSolve() const { return impl_->contactSolve; }
const ResidualHistogram& Simulation::contactSolveResiduals() const { return impl_->residuals; }
std::size_t Simulation::unconvergedContactSolves() const { return impl_->unconverged; }

void ResidualHistogram::add(double residual) {
  const double decades = std::log10(std::max(residual, 1e-18)) - kLowestDecade;
  const int bin = std::clamp(static_cast<int>(decades * kBinsPerDecade), 0, static_cast<int>(bins_.size()) - 1);
  ++bins_[bin];
  ++count_;
}

double ResidualHistogram::quantile(double q) const {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::size_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::size_t seen = 0;
  for (std::size_t bin = 0; bin < bins_.size(); ++bin) {
    seen += bins_[bin];
    if (seen >= std::max<std::size_t>(rank, 1)) {
      return std::pow(10.0, kLowestDecade + (static_cast<double>(bin) + 0.5) / kBinsPerDecade);
    }
  }
  return std::pow(10.0, kLowestDecade + kDecades);
}

Eigen::Isometry3d Simulation::framePose(const std::string& name) const {
  const auto [link, offset] = locateFrame(impl_->robot, name);
  return impl_->body.linkPose(link) * offset;
}

Eigen::Vector3d Simulation::centerOfMass() const {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < impl_->body.linkCount(); ++i) {
    weighted += impl_->robot.links[i].mass * impl_->body.link(static_cast<int>(i)).bulletPose.translation();
  }
  return weighted / impl_->robot.totalMass();
}

std::vector<double> Simulation::footLowestCornerHeights() const {
  const RobotBody& body = impl_->body;
  std::vector<double> heights;
  for (std::size_t f = 0; f < body.feet().size(); ++f) {
    const SceneFoot& foot = body.feet()[f];
    const Eigen::Isometry3d pose = body.linkPose(body.footLinks()[f]);
    double lowest = std::numeric_limits<double>::infinity();
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
      lowest = std::min(lowest, (pose * (foot.center + 0.5 * foot.size.cwiseProduct(sign))).z());
    }
    heights.push_back(lowest);
  }
  return heights;
}

void Simulation::applyExternalWrench(const std::string& frame, const Eigen::Vector3d& force,
                                     const Eigen::Vector3d& torque, double duration) {
  impl_->loads.addWrench(frame, force, torque, impl_->time, duration);
}

void Simulation::setPersonEnabled(const std::string& frame, bool enabled) {
  impl_->loads.personHolding(frame, kDefaultPersonStiffness, kDefaultPersonDamping, impl_->time).setEnabled(enabled);
}

void Simulation::setPersonTarget(const std::string& frame, const Eigen::Vector3d& anchor) {
  impl_->loads.personHolding(frame, kDefaultPersonStiffness, kDefaultPersonDamping, impl_->time).setTarget(anchor);
}

Eigen::Vector3d Simulation::personForce(const std::string& frame) const { return impl_->loads.personForce(frame); }

std::optional<double> Simulation::personHoldStart(const std::string& frame) const {
  return impl_->loads.personHoldStart(frame);
}

void Simulation::persons(std::vector<PersonReading>& out) const {
  const ExternalLoads& loads = impl_->loads;
  out.resize(loads.personCount());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].frame = loads.personFrame(i);
    out[i].hand = loads.personHand(i);
    out[i].held = framePose(out[i].frame).translation();
    out[i].force = loads.personLastForce(i);
  }
}

double waistTilt(const SensorState& sensors) {
  return std::acos(std::clamp(std::cos(sensors.basePose[3]) * std::cos(sensors.basePose[4]), -1.0, 1.0));
}

bool hasFallen(const SensorState& sensors) { return sensors.basePose[2] < 0.45 || waistTilt(sensors) > 0.5; }

AnkleLoad ankleLoad(const Simulation& simulation) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int sensor = 0; sensor < 2; ++sensor) {
    const Eigen::Isometry3d pose = simulation.framePose(kForceSensorNames[sensor]);
    const auto& w = simulation.sensors().forceSensors[sensor];
    const Eigen::Vector3d f = pose.linear() * Eigen::Vector3d(w[0], w[1], w[2]);
    force += f;
    moment += pose.linear() * Eigen::Vector3d(w[3], w[4], w[5]) + pose.translation().cross(f);
  }
  AnkleLoad load;
  load.verticalForce = force.z();
  if (force.z() > 1.0) load.centreOfPressure = Eigen::Vector2d(-moment.y() / force.z(), moment.x() / force.z());
  return load;
}

}  // namespace sot::simulator
