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
  const graph::Homogeneous& pose(graph::Time t) override;

  graph::Input<graph::Homogeneous> positionRef{this, "positionRef", "pose of the reference point (world)"};
  graph::Input<graph::Matrix> JqRef{this, "JqRef", "its 6×n Jacobian [v; ω], in the same frame convention as Jq"};

 protected:
  void computeError(graph::Vector& fullError, graph::Time t) override;
  void computeJacobian(graph::Matrix& fullJacobian, graph::Time t) override;

 private:
  graph::Homogeneous relative_ = graph::Homogeneous::Identity();
  graph::Matrix localRef_;
};

}  // namespace sot::core
