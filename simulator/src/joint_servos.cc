// The servos of all joints: posture checks, reference interpolation and rate limiting.
#include "joint_servos.hh"

#include <algorithm>
#include <limits>
#include <string>

namespace sot::simulator {
namespace {

ReferenceGuard guardFor(const RobotDescription& robot) {
  std::vector<std::string> names;
  std::vector<double> lower, upper;
  for (const RobotJoint& joint : robot.joints) {
    names.push_back(joint.name);
    lower.push_back(joint.lower);
    upper.push_back(joint.upper);
  }
  return ReferenceGuard(names, lower, upper);
}

int postureLine(const Scene& scene, const std::string& joint) {
  const auto found = scene.postureLines.find(joint);
  return found == scene.postureLines.end() ? 0 : found->second;
}

}  // namespace

void checkPostureJoints(const Scene& scene, const RobotDescription& robot) {
  for (const auto& [name, angle] : scene.posture) {
    if (robot.jointIndex(name) < 0) {
      throw SceneError(scene.path, postureLine(scene, name), "posture: no joint '" + name + "' in " + robot.path);
    }
  }
}

JointServos::JointServos(const RobotDescription& robot, const Scene& scene, btMultiBodyDynamicsWorld& world,
                         RobotBody& body, double physicsStep)
    : robot_(robot),
      world_(world),
      physicsStep_(physicsStep),
      positionGain_(scene.servoPositionGain),
      velocityGain_(scene.servoVelocityGain),
      guard_(guardFor(robot)) {
  references_.assign(robot.joints.size(), 0.0);
  for (const auto& [name, angle] : scene.posture) references_[robot.jointIndex(name)] = angle;
  for (std::size_t j = 0; j < references_.size(); ++j) {
    if (references_[j] < robot.joints[j].lower || references_[j] > robot.joints[j].upper) {
      throw SceneError(scene.path, postureLine(scene, robot.joints[j].name),
                       "posture: " + robot.joints[j].name + " = " + std::to_string(references_[j]) +
                           " is outside the joint's limits");
    }
  }
  previousReferences_ = references_;
  servoTargets_ = references_;
  for (const RobotJoint& joint : robot.joints) {
    auto motor =
        std::make_unique<JointServo>(&body.multiBody(), RobotBody::bulletIndex(joint.link), joint.effort * physicsStep);
    world_.addMultiBodyConstraint(motor.get());
    motors_.push_back(std::move(motor));
  }
}

JointServos::~JointServos() {
  for (auto& motor : motors_) world_.removeMultiBodyConstraint(motor.get());
}

void JointServos::setReferences(const std::vector<double>& positions, double time) {
  guard_.filter(positions, references_, time);
}

// The servo target follows the interpolated reference no faster than the joint's velocity
// limit, like a real motor: a step in the references never makes a torque-limited
// dead-beat servo overshoot.
void JointServos::driveTowards(double fraction) {
  for (std::size_t j = 0; j < motors_.size(); ++j) {
    const double interpolated = previousReferences_[j] + fraction * (references_[j] - previousReferences_[j]);
    const double limit = robot_.joints[j].velocity > 0.0 ? robot_.joints[j].velocity * physicsStep_
                                                         : std::numeric_limits<double>::infinity();
    const double move = std::clamp(interpolated - servoTargets_[j], -limit, limit);
    servoTargets_[j] += move;
    motors_[j]->setTargets(servoTargets_[j], positionGain_, move / physicsStep_, velocityGain_);
  }
}

}  // namespace sot::simulator
