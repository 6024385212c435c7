// FeaturePoint6dRelative: the pose of one operational point in the frame of another, e.g. one
// foot relative to the other (paper §III-B.7).
//
//   s = Mref⁻¹·M = (R_rel, p_rel), with M from `position`, Mref from `positionRef`;
//   s* = the pose of the desired feature (for a FeaturePoint6dRelative, its relative pose).
//   e = [p_rel − p*; rotation vector of R*ᵀR_rel]
//   Jq and JqRef are the local-frame (or world-frame, `frame world`) Jacobians of both points.
#pragma once

#include <sot/core/feature/feature_point6d.hh>

namespace sot::core {

class FeaturePoint6dRelative : public FeaturePoint6d {
 public:
  explicit FeaturePoint6dRelative(const std::string& name);
  const Homogeneous& pose(Time t) override;

  Input<Homogeneous> positionRef{this, "positionRef", "pose of the reference point (world)"};
  Input<Matrix> JqRef{this, "JqRef", "its 6×n Jacobian [v; ω], in the same frame convention as Jq"};

 protected:
  void computeError(Vector& fullError, Time t) override;
  void computeJacobian(Matrix& fullJacobian, Time t) override;

 private:
  Homogeneous relative_ = Homogeneous::Identity();
  Matrix localRef_;
};

}  // namespace sot::core
