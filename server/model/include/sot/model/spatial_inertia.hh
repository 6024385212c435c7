// Inertia of a rigid body about the world origin, in world coordinates, in the compact form
// (mass, first moment m·c, rotational inertia about the origin). Spatial vectors are
// [linear; angular]: motions [v_O; ω], forces [f; n_O], both at the world origin.
#pragma once

#include <sot/model/types.hh>

namespace sot::model {

struct SpatialInertia {
  double mass = 0;
  Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();

  // A body of `mass` with its CoM at `com` (world) and `inertiaAboutCom` in world axes.
  static SpatialInertia fromCom(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertiaAboutCom) {
    SpatialInertia I;
    I.mass = mass;
    I.firstMoment = mass * com;
    I.rotational = inertiaAboutCom + mass * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose());
    return I;
  }

  // Momentum [m·v − h×ω; h×v + I_O·ω] of the body moving with `motion`.
  [[gnu::always_inline]] Vector6d operator*(const Vector6d& motion) const {
    const auto v = motion.head<3>();
    const auto w = motion.tail<3>();
    Vector6d momentum;
    momentum.head<3>() = mass * v - firstMoment.cross(w);
    momentum.tail<3>() = firstMoment.cross(v) + rotational * w;
    return momentum;
  }

  SpatialInertia& operator+=(const SpatialInertia& other) {
    mass += other.mass;
    firstMoment += other.firstMoment;
    rotational += other.rotational;
    return *this;
  }

  Matrix6d matrix() const {
    Matrix6d M;
    const Eigen::Matrix3d h = skew(firstMoment);
    M << mass * Eigen::Matrix3d::Identity(), -h, h, rotational;
    return M;
  }

  static Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return S;
  }
};

// Motion cross product v ×ₘ m (the rate of change of m carried by a body moving with v).
[[gnu::always_inline]] inline Vector6d crossMotion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>());
  out.tail<3>() = v.tail<3>().cross(m.tail<3>());
  return out;
}

// Force cross product v ×* f.
[[gnu::always_inline]] inline Vector6d crossForce(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.tail<3>().cross(f.head<3>());
  out.tail<3>() = v.tail<3>().cross(f.tail<3>()) + v.head<3>().cross(f.head<3>());
  return out;
}

}  // namespace sot::model
