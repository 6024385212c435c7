// The waist's pose as a real robot can know it: its orientation from the IMU's attitude, its
// position from the foot that carries the robot, kept where it stands (leg odometry). When the
// other foot takes more of the weight (its ankle sensor's fz over the supporting one's by a
// margin), it becomes the support, anchored where the kinematics put it at that moment. Nothing
// here reads the simulator's truth: only the attitude, the encoders and the ankle forces.
#pragma once

#include <sot/graph/types.hh>
#include <sot/model/model.hh>

#include <array>
#include <string>

namespace sot::openhrp {

class LegOdometry {
 public:
  enum Foot { kRight = 0, kLeft = 1 };
  // A support change needs the other foot's fz over the support's by this share of both (10 %).
  static constexpr double kSwitchMargin = 0.1;

  // The feet are the model's frames `rightFoot` and `leftFoot` (e.g. the ankle sensor frames);
  // throws model::ModelError if one is missing.
  LegOdometry(model::Model model, const std::string& rightFoot, const std::string& leftFoot);

  // Anchors both feet where the state q (free flyer, then joints) puts them; the right foot
  // supports until the left one takes the weight.
  void reset(const graph::Vector& q);
  // The waist's [x y z roll pitch yaw] into `pose` (6 entries) from the attitude (roll, pitch,
  // yaw), the encoders and the ankles' vertical forces. No allocation.
  void update(const Eigen::Vector3d& attitude, const graph::Vector& encoders, double rightFz, double leftFz,
              graph::Vector& pose);
  Foot support() const { return support_; }

 private:
  // Where each foot is from the waist, in world axes, for the attitude and the encoders.
  void footOffsets(const Eigen::Vector3d& attitude, const graph::Vector& encoders);

  model::Model model_;
  std::array<int, 2> frames_;
  graph::Vector q_;
  std::array<Eigen::Vector3d, 2> anchors_;  // world positions of the feet frames' origins
  std::array<Eigen::Vector3d, 2> offsets_;
  Foot support_ = kRight;
};

}  // namespace sot::openhrp
