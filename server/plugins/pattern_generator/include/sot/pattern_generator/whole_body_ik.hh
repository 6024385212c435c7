// Whole-body IK for walking: the waist upright with a given yaw, the upper body held in a
// posture, both legs solved in closed form for the ankle references, and the waist position
// found (quasi-Newton, Broyden updates) so that the whole robot's CoM is where it is wanted.
// The CoM is computed here from the leg chains and a rigid upper body, without a full
// forward kinematics pass.
#pragma once

#include <sot/pattern_generator/leg_inverse_kinematics.hh>

#include <array>

namespace sot::pattern_generator {

class WholeBodyIk {
 public:
  struct Result {
    double comError = 0;  // |CoM − target| at the end, m
    int iterations = 0;
    bool reachable = true;  // both ankles reached
  };

  // Legs from RLEG_JOINT0 and LLEG_JOINT0. Throws std::runtime_error if they do not fit.
  explicit WholeBodyIk(const model::Model& model);

  // Holds the upper body (every joint but the legs) as in `q` (nq entries).
  void setPosture(const Eigen::VectorXd& q);

  // Fills q (nq): waist position and yaw (roll = pitch = 0), the legs; other joints from the
  // posture. The waist position in q on entry is the starting guess.
  Result solve(const Eigen::Vector3d& com, double waistYaw, const Eigen::Isometry3d& rightAnkle,
               const Eigen::Isometry3d& leftAnkle, Eigen::VectorXd& q);

  // CoM for the waist pose and the leg angles in q (the posture's upper body).
  Eigen::Vector3d centerOfMass(const Eigen::Isometry3d& waist, const Eigen::VectorXd& q) const;

  double tolerance = 1e-9;  // on the CoM, m
  int maxIterations = 50;

 private:
  struct LegBody {
    double mass;
    Eigen::Vector3d com, translation;
    Eigen::Vector3d axis;
    model::AxisKind axisKind;
  };
  Eigen::Vector3d legMoment(int leg, const Eigen::Isometry3d& waist, const Eigen::VectorXd& q) const;

  const model::Model& model_;
  LegInverseKinematics legs_[2];
  std::array<LegBody, 6> legBodies_[2];
  double upperMass_ = 0;
  Eigen::Vector3d upperCom_ = Eigen::Vector3d::Zero();  // waist frame
  Eigen::VectorXd posture_;
  Eigen::Matrix3d jacobian_ = Eigen::Matrix3d::Identity();  // d CoM / d waist position, legs re-solved
  bool jacobianKnown_ = false;
};

}  // namespace sot::pattern_generator
