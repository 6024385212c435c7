// The free-flyer's roll-pitch-yaw parameterisation: R = Rz(yaw)·Ry(pitch)·Rx(roll).
#pragma once

#include <sot/model/types.hh>

namespace sot::model {

Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d& rpy);
// The rpy angles in (-π, π] × [-π/2, π/2] × (-π, π] of a rotation matrix.
Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& rotation);
// E(rpy) such that the world angular velocity is ω = E·d(rpy)/dt.
Eigen::Matrix3d rpyRatesToAngularVelocity(const Eigen::Vector3d& rpy);
// dE/dt for the rates d(rpy)/dt.
Eigen::Matrix3d rpyRatesToAngularVelocityDerivative(const Eigen::Vector3d& rpy, const Eigen::Vector3d& rpyRates);

}  // namespace sot::model
