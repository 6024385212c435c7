// The waist IMU and ground-truth pose, from the waist's link states.
#include "waist_imu.hh"

#include "bullet_conversions.hh"
#include <sot/model/free_flyer.hh>
#include <sot/simulator/simulation.hh>

namespace sot::simulator {

void sampleWaistImu(const RobotBody& body, SensorState& sensors) {
  const Eigen::Isometry3d waist = body.linkPose(0);
  const Eigen::Matrix3d& rotation = waist.linear();
  const auto originVelocity = [&](const LinkState& state) {
    return Eigen::Vector3d(state.velocity +
                           state.angularVelocity.cross(waist.translation() - state.bulletPose.translation()));
  };
  const Eigen::Vector3d acceleration =
      (originVelocity(body.link(0)) - originVelocity(body.previousLink(0))) / Simulation::kPhysicsStep;
  const Eigen::Vector3d rpy = model::rotationToRpy(rotation);
  const Eigen::Vector3d gyro = rotation.transpose() * body.link(0).angularVelocity;
  const Eigen::Vector3d specificForce =
      rotation.transpose() * (acceleration + Eigen::Vector3d(0.0, 0.0, Simulation::kGravity));
  for (int k = 0; k < 3; ++k) {
    sensors.attitude[k] = rpy[k];
    sensors.rateGyro[k] = gyro[k];
    sensors.accelerometer[k] = specificForce[k];
    sensors.basePose[k] = waist.translation()[k];
    sensors.basePose[k + 3] = rpy[k];
  }
}

}  // namespace sot::simulator
