#include <sot/model/free_flyer.hh>

#include <cmath>

namespace sot::model {

Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy.x()), sr = std::sin(rpy.x());
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Eigen::Matrix3d R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::abs(std::cos(pitch)) < 1e-12) {
    // Gimbal lock: only roll − yaw (or roll + yaw) is defined; report it as a roll.
    return {std::atan2(-R(1, 2), R(1, 1)), pitch, 0.0};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Matrix3d rpyRatesToAngularVelocity(const Eigen::Vector3d& rpy) {
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Eigen::Matrix3d E;
  E << cy * cp, -sy, 0,  //
      sy * cp, cy, 0,    //
      -sp, 0, 1;
  return E;
}

Eigen::Matrix3d rpyRatesToAngularVelocityDerivative(const Eigen::Vector3d& rpy, const Eigen::Vector3d& rates) {
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  const double dp = rates.y(), dy = rates.z();
  Eigen::Matrix3d dE;
  dE << -sy * dy * cp - cy * sp * dp, -cy * dy, 0,  //
      cy * dy * cp - sy * sp * dp, -sy * dy, 0,     //
      -cp * dp, 0, 0;
  return dE;
}

}  // namespace sot::model
