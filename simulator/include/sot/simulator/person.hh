#pragma once
// A person holding a point of the robot through a spring-damper. The person takes hold at the
// scene's start time, or, with `reach`, once the point has come to rest near the person's hand.
// The anchor starts where the point is when the person takes hold and then follows the scene's
// waypoints (displacements from that grip point, linearly interpolated, the last one held),
// unless a target set from the outside overrides it.

#include <Eigen/Core>
#include <optional>

#include <sot/simulator/scene.hh>

namespace sot::simulator {

class PersonSpring {
 public:
  explicit PersonSpring(ScenePerson config);

  const std::string& frame() const { return config_.frame; }
  // Force on the held point (world), given its position and velocity.
  Eigen::Vector3d force(double time, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity);

  void setEnabled(bool enabled) { enabled_ = enabled; }
  bool enabled() const { return enabled_; }
  void setTarget(const Eigen::Vector3d& anchor) { target_ = anchor; }
  // The anchor of the last force() call, if the person was holding then.
  const std::optional<Eigen::Vector3d>& anchor() const { return anchor_; }
  // When the person took hold (scene time), once it has.
  const std::optional<double>& holdStart() const { return holdStart_; }

 private:
  Eigen::Vector3d displacementAt(double elapsed) const;
  bool holding(double time, const Eigen::Vector3d& position);

  ScenePerson config_;
  bool enabled_ = true;
  std::optional<Eigen::Vector3d> grip_;
  std::optional<double> holdStart_;
  std::optional<double> stillSince_;                     // with `reach`: since when the point rests near the hand,
  Eigen::Vector3d restPoint_ = Eigen::Vector3d::Zero();  // and where
  std::optional<Eigen::Vector3d> target_;
  std::optional<Eigen::Vector3d> anchor_;
};

}  // namespace sot::simulator
