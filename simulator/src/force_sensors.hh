#pragma once
// The robot's force/torque sensors: an ankle sensor (on a foot link) sums the contact impulses
// of the foot's collider in the last physics step; a wrist sensor (on any other link) reads the
// wrench the links beyond it exert on the arm, from their Newton-Euler equations.

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>

#include <Eigen/Geometry>
#include <vector>

#include "external_loads.hh"
#include "robot_body.hh"
#include <sot/simulator/controller.hh>
#include <sot/simulator/robot_description.hh>

namespace sot::simulator {

class ForceSensors {
 public:
  // The sensors of kForceSensorNames; throws if the robot lacks one of their frames.
  ForceSensors(const RobotDescription& robot, const RobotBody& body);

  // Each sensor's wrench (fx fy fz tx ty tz, sensor frame) after the last physics step.
  void measure(const RobotBody& body, const ExternalLoads& loads, const btCollisionDispatcher& dispatcher,
               SensorState& sensors) const;

 private:
  using Wrench = Eigen::Matrix<double, 6, 1>;
  struct Sensor {
    int link;
    Eigen::Isometry3d offset;  // link URDF frame -> sensor frame
    bool onFoot;
    std::vector<int> subtree;  // links beyond a wrist sensor
  };

  Wrench contactWrench(const Sensor& sensor, const Eigen::Isometry3d& sensorPose, const RobotBody& body,
                       const btCollisionDispatcher& dispatcher) const;
  Wrench subtreeWrench(const Sensor& sensor, const Eigen::Isometry3d& sensorPose, const RobotBody& body,
                       const ExternalLoads& loads) const;

  const RobotDescription& robot_;
  std::vector<Sensor> sensors_;
};

}  // namespace sot::simulator
