// Force/torque sensors: contact manifolds at the ankles, Newton-Euler beyond the wrists.
#include "force_sensors.hh"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "bullet_conversions.hh"
#include <sot/simulator/simulation.hh>

namespace sot::simulator {

ForceSensors::ForceSensors(const RobotDescription& robot, const RobotBody& body) : robot_(robot) {
  const std::vector<int>& footLinks = body.footLinks();
  const int linkCount = static_cast<int>(robot.links.size());
  for (const char* name : kForceSensorNames) {
    const RobotFrame* frame = robot.frame(name);
    if (!frame) throw std::runtime_error(robot.path + ": no force sensor frame '" + std::string(name) + "'");
    Sensor sensor{frame->link, frame->offset, false, {}};
    if (std::find(footLinks.begin(), footLinks.end(), frame->link) != footLinks.end()) {
      sensor.onFoot = true;
    } else {
      for (int i = 0; i < linkCount; ++i) {
        for (int ancestor = i; ancestor >= 0; ancestor = robot.links[ancestor].parent) {
          if (ancestor == frame->link) {
            sensor.subtree.push_back(i);
            break;
          }
        }
      }
    }
    sensors_.push_back(sensor);
  }
}

void ForceSensors::measure(const RobotBody& body, const ExternalLoads& loads, const btCollisionDispatcher& dispatcher,
                           SensorState& sensors) const {
  for (std::size_t s = 0; s < sensors_.size(); ++s) {
    const Sensor& sensor = sensors_[s];
    const Eigen::Isometry3d pose = body.linkPose(sensor.link) * sensor.offset;
    const Wrench wrench =
        sensor.onFoot ? contactWrench(sensor, pose, body, dispatcher) : subtreeWrench(sensor, pose, body, loads);
    for (int k = 0; k < 6; ++k) sensors.forceSensors[s][k] = wrench[k];
  }
}

// f = (n·impulse + t1·impulse1 + t2·impulse2)/h per contact point, its sign flipped when the
// foot is the manifold's second body.
ForceSensors::Wrench ForceSensors::contactWrench(const Sensor& sensor, const Eigen::Isometry3d& sensorPose,
                                                 const RobotBody& body, const btCollisionDispatcher& dispatcher) const {
  const btCollisionObject* foot = &body.collider(sensor.link);
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool footIsA = manifold->getBody0() == foot;
    if (!footIsA && manifold->getBody1() != foot) continue;
    const double sign = footIsA ? 1.0 : -1.0;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      const btVector3 impulse = point.m_normalWorldOnB * point.getAppliedImpulse() +
                                point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                                point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2;
      const Eigen::Vector3d f = sign * toEigen(impulse) / Simulation::kPhysicsStep;
      const Eigen::Vector3d at = toEigen(footIsA ? point.getPositionWorldOnA() : point.getPositionWorldOnB());
      force += f;
      moment += (at - sensorPose.translation()).cross(f);
    }
  }
  Wrench wrench;
  wrench << sensorPose.linear().transpose() * force, sensorPose.linear().transpose() * moment;
  return wrench;
}

// Newton-Euler on the links beyond the sensor: what they exert on the sensor is the
// external load on them minus the rate of change of their momentum (weight included).
ForceSensors::Wrench ForceSensors::subtreeWrench(const Sensor& sensor, const Eigen::Isometry3d& sensorPose,
                                                 const RobotBody& body, const ExternalLoads& loads) const {
  const Eigen::Vector3d gravity(0.0, 0.0, -Simulation::kGravity);
  const Eigen::Vector3d origin = sensorPose.translation();
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (const int i : sensor.subtree) {
    const LinkState& now = body.link(i);
    const LinkState& before = body.previousLink(i);
    const Eigen::Vector3d com = now.bulletPose.translation();
    const Eigen::Vector3d acceleration = (now.velocity - before.velocity) / Simulation::kPhysicsStep;
    const Eigen::Vector3d momentumRate = robot_.links[i].mass * (acceleration - gravity);
    const Eigen::Vector3d angularMomentumRate =
        (now.angularMomentum - before.angularMomentum) / Simulation::kPhysicsStep;
    force += loads.appliedForce(i) - momentumRate;
    moment += loads.appliedTorque(i) + (com - origin).cross(loads.appliedForce(i) - momentumRate) - angularMomentumRate;
  }
  Wrench wrench;
  wrench << sensorPose.linear().transpose() * force, sensorPose.linear().transpose() * moment;
  return wrench;
}

}  // namespace sot::simulator
