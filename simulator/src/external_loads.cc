// External wrenches and persons: their forces on the links before each physics step.
#include "external_loads.hh"

#include "bullet_conversions.hh"

namespace sot::simulator {
namespace {

LinkPoint locateInScene(const RobotDescription& robot, const Scene& scene, const std::string& name, int line,
                        const char* setting) {
  if (robot.linkIndex(name) < 0 && !robot.frame(name)) {
    throw SceneError(scene.path, line, std::string(setting) + ": no link or frame '" + name + "' in " + robot.path);
  }
  const auto [link, offset] = locateFrame(robot, name);
  return {link, offset.translation()};
}

}  // namespace

ExternalLoads::ExternalLoads(const RobotDescription& robot, const Scene& scene)
    : robot_(robot),
      appliedForce_(robot.links.size(), Eigen::Vector3d::Zero()),
      appliedTorque_(robot.links.size(), Eigen::Vector3d::Zero()) {
  for (const ScenePerson& config : scene.persons) {
    persons_.push_back({PersonSpring(config), locateInScene(robot, scene, config.frame, config.line, "person")});
  }
  for (const SceneWrench& wrench : scene.wrenches) {
    wrenches_.push_back({locateInScene(robot, scene, wrench.frame, wrench.line, "wrench"), wrench.force, wrench.torque,
                         wrench.start, wrench.start + wrench.duration});
  }
}

void ExternalLoads::addWrench(const std::string& frame, const Eigen::Vector3d& force, const Eigen::Vector3d& torque,
                              double start, double duration) {
  const auto [link, offset] = locateFrame(robot_, frame);
  wrenches_.push_back({{link, offset.translation()}, force, torque, start, start + duration});
}

PersonSpring& ExternalLoads::personHolding(const std::string& frame, double stiffness, double damping, double time) {
  for (Person& person : persons_) {
    if (person.spring.frame() == frame) return person.spring;
  }
  const auto [link, offset] = locateFrame(robot_, frame);
  ScenePerson config;
  config.frame = frame;
  config.stiffness = stiffness;
  config.damping = damping;
  config.start = time;
  persons_.push_back({PersonSpring(config), {link, offset.translation()}});
  return persons_.back().spring;
}

const ExternalLoads::Person* ExternalLoads::findPerson(const std::string& frame) const {
  for (const Person& person : persons_) {
    if (person.spring.frame() == frame) return &person;
  }
  return nullptr;
}

Eigen::Vector3d ExternalLoads::personForce(const std::string& frame) const {
  const Person* person = findPerson(frame);
  return person ? person->lastForce : Eigen::Vector3d::Zero();
}

std::optional<double> ExternalLoads::personHoldStart(const std::string& frame) const {
  const Person* person = findPerson(frame);
  return person ? person->spring.holdStart() : std::nullopt;
}

std::optional<Eigen::Vector3d> ExternalLoads::personHand(std::size_t i) const {
  const PersonSpring& spring = persons_[i].spring;
  return spring.enabled() ? spring.anchor() : std::nullopt;
}

void ExternalLoads::apply(RobotBody& body, double time) {
  btMultiBody& multiBody = body.multiBody();
  multiBody.clearForcesAndTorques();
  for (std::size_t i = 0; i < appliedForce_.size(); ++i) {
    appliedForce_[i].setZero();
    appliedTorque_[i].setZero();
  }
  const auto push = [&](const LinkPoint& at, const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
    const Eigen::Vector3d lever = body.linkPose(at.link) * at.point - body.link(at.link).bulletPose.translation();
    appliedForce_[at.link] += force;
    appliedTorque_[at.link] += torque + lever.cross(force);
  };
  for (const TimedWrench& wrench : wrenches_) {
    if (time >= wrench.start && time < wrench.end) push(wrench.at, wrench.force, wrench.torque);
  }
  std::erase_if(wrenches_, [&](const TimedWrench& wrench) { return time >= wrench.end; });
  for (Person& person : persons_) {
    const LinkState& state = body.link(person.at.link);
    const Eigen::Vector3d position = body.linkPose(person.at.link) * person.at.point;
    const Eigen::Vector3d velocity =
        state.velocity + state.angularVelocity.cross(position - state.bulletPose.translation());
    person.lastForce = person.spring.force(time, position, velocity);
    push(person.at, person.lastForce, Eigen::Vector3d::Zero());
  }
  for (std::size_t i = 0; i < appliedForce_.size(); ++i) {
    if (appliedForce_[i].isZero() && appliedTorque_[i].isZero()) continue;
    const int link = static_cast<int>(i);
    if (link == 0) {
      multiBody.addBaseForce(toBullet(appliedForce_[i]));
      multiBody.addBaseTorque(toBullet(appliedTorque_[i]));
    } else {
      multiBody.addLinkForce(RobotBody::bulletIndex(link), toBullet(appliedForce_[i]));
      multiBody.addLinkTorque(RobotBody::bulletIndex(link), toBullet(appliedTorque_[i]));
    }
  }
}

}  // namespace sot::simulator
