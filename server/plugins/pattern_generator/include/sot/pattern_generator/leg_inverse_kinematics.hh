// Closed-form inverse kinematics of one HRP-2 leg: hip yaw-roll-pitch, knee pitch, ankle
// pitch-roll, with the hip and ankle axes intersecting and lateral offsets along the pitch axes.
// The geometry is read from the model and checked to be of that kind.
#pragma once

#include <sot/model/model.hh>

#include <string>

namespace sot::pattern_generator {

class LegInverseKinematics {
 public:
  using Angles = Eigen::Matrix<double, 6, 1>;

  // `hipYawJoint` is the first of the six joints ("RLEG_JOINT0"). Throws std::runtime_error
  // naming the joint whose axis or offset does not fit.
  LegInverseKinematics(const model::Model& model, const std::string& hipYawJoint);

  // Angles putting the ankle frame (the body of the sixth joint) at `ankle` for the waist at
  // `waist`. Returns false when the ankle is out of reach: the knee is then stretched (or folded)
  // as far as it goes and the ankle misses.
  bool solve(const Eigen::Isometry3d& waist, const Eigen::Isometry3d& ankle, Angles& angles) const;

  // Coordinate of the hip yaw joint in the state vector; the six follow it.
  int firstStateIndex() const { return firstStateIndex_; }
  // Bodies of the six joints, hip yaw first.
  const int* bodies() const { return bodies_; }

 private:
  int firstStateIndex_ = 0;
  int bodies_[6] = {};
  Eigen::Vector3d hipOffset_;  // hip in the waist frame
  double thigh_ = 0, shank_ = 0;
  double lateral_ = 0;  // y offset from hip to ankle along the pitch axes
};

}  // namespace sot::pattern_generator
