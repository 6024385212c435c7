// FeaturePoint6d: the 6D pose (position and orientation) of an operational point.
//
//   s = M = (R, p), read from `position`; s* = the `position` of the desired FeaturePoint6d
//   (none: the identity).
//   e = [p − p*; φ],  φ = rotation vector of R*ᵀR (the rotation from the desired frame to
//   the current one, in the desired frame).
//   J = [R·Jv; Jr⁻¹(φ)·Jω] with Jq = [Jv; Jω] the velocity of the point's origin and its
//   angular velocity, both in the point's own frame ("local", the default, as dynamic-graph's
//   operational points), or both in world coordinates after `frame world`.
#pragma once

#include <sot/core/feature/feature.hh>
#include <sot/core/feature/jacobian_frame.hh>

namespace sot::core {

class FeaturePoint6d : public Feature {
 public:
  using JacobianFrame = core::JacobianFrame;

  explicit FeaturePoint6d(const std::string& name);
  // The pose this feature stands for; what a feature naming this one as `sdes` aims at.
  virtual const graph::Homogeneous& pose(graph::Time t) { return position(t); }
  JacobianFrame jacobianFrame() const { return frame_; }
  void setJacobianFrame(JacobianFrame frame);

  graph::Input<graph::Homogeneous> position{this, "position", "pose of the operational point (world)"};
  graph::Input<graph::Matrix> Jq{this, "Jq", "its 6×n Jacobian [v; ω], local frame (see the frame command)"};

 protected:
  void computeError(graph::Vector& fullError, graph::Time t) override;
  void computeJacobian(graph::Matrix& fullJacobian, graph::Time t) override;
  // The desired pose (identity when sdes is none).
  const graph::Homogeneous& desiredPose(graph::Time t);
  // `jacobian` in the frame of the point, converted from the world frame if need be.
  const graph::Matrix& localJacobian(const graph::Matrix& jacobian, const Eigen::Matrix3d& rotation,
                                     const char* signal);

 private:
  JacobianFrame frame_ = JacobianFrame::Local;
  graph::Matrix localBuffer_;
  graph::Homogeneous identity_ = graph::Homogeneous::Identity();
};

}  // namespace sot::core
