#pragma once
// Conversions between Eigen's and Bullet's vectors and rigid transforms, and the simulator's
// roll-pitch-yaw angles (R = Rz(yaw)·Ry(pitch)·Rx(roll)).

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>
#include <cmath>

namespace sot::simulator {

inline btVector3 toBullet(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btTransform toBullet(const Eigen::Isometry3d& transform) {
  const Eigen::Quaterniond q(transform.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), toBullet(transform.translation()));
}

inline Eigen::Isometry3d toEigen(const btTransform& transform) {
  const btQuaternion q = transform.getRotation();
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  result.translation() = toEigen(transform.getOrigin());
  return result;
}

// The same convention as sot::model::rpyToRotation / rotationToRpy, but not their arithmetic
// (a quaternion product here, pitch from the third row here, no gimbal-lock branch): they
// differ in the last bits, and the simulation's poses and IMU must stay bitwise as they were.
inline Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2))),
          std::atan2(r(1, 0), r(0, 0))};
}

}  // namespace sot::simulator
