#pragma once
// Conversions between Eigen's and Bullet's vectors and rigid transforms. Roll-pitch-yaw angles
// (scenes' base_rpy and box rpy, the IMU's attitude) are the model library's
// (sot/model/free_flyer.hh), the convention the controller reads them with.

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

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

}  // namespace sot::simulator
