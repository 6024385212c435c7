#pragma once
// The robot's position servos: the guarded joint references of a control period, their linear
// interpolation over its physics steps, the rate-limited servo targets, and one JointServo per
// joint in the world.

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <memory>
#include <vector>

#include "joint_servo.hh"
#include "robot_body.hh"
#include <sot/simulator/reference_guard.hh>
#include <sot/simulator/robot_description.hh>
#include <sot/simulator/scene.hh>

namespace sot::simulator {

// Throws a SceneError if the scene's posture names a joint the robot does not have.
void checkPostureJoints(const Scene& scene, const RobotDescription& robot);

class JointServos {
 public:
  // The references start at the scene's posture; throws if it is outside the joint limits.
  JointServos(const RobotDescription& robot, const Scene& scene, btMultiBodyDynamicsWorld& world, RobotBody& body,
              double physicsStep);
  ~JointServos();
  JointServos(const JointServos&) = delete;
  JointServos& operator=(const JointServos&) = delete;

  // The references to reach at the end of the control period, through the guard.
  void setReferences(const std::vector<double>& positions, double time);
  const std::vector<double>& references() const { return references_; }
  const ReferenceGuard& guard() const { return guard_; }

  // Before the physics step at `fraction` of the control period: the servo targets.
  void driveTowards(double fraction);
  // See JointServo::setResponseComputed.
  void setResponsesComputed(bool computed) {
    for (auto& motor : motors_) motor->setResponseComputed(computed);
  }
  // At the end of a control period: its references are where the next one starts.
  void endControlPeriod() { previousReferences_ = references_; }

 private:
  const RobotDescription& robot_;
  btMultiBodyDynamicsWorld& world_;
  double physicsStep_;
  double positionGain_, velocityGain_;
  ReferenceGuard guard_;
  std::vector<double> previousReferences_, references_;
  std::vector<double> servoTargets_;                 // what the motors were last told, rate-limited
  std::vector<std::unique_ptr<JointServo>> motors_;  // per joint
};

}  // namespace sot::simulator
