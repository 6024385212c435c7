#pragma once
// The joint block of the robot's inverse inertia, (M⁻¹)_qq, from sot_model's composite rigid
// bodies on the simulated robot's state, in Bullet's velocity indices: what the converged contact
// solve needs of the servo rows (their Delassus block), for one factorisation of M instead of an
// articulated-body pass per servo and step. The block does not depend on how the base's velocity
// is written, so the model's roll-pitch-yaw coordinates give Bullet's.

#include <Eigen/Core>
#include <vector>

#include "robot_body.hh"
#include <sot/model/data.hh>
#include <sot/model/model.hh>
#include <sot/simulator/robot_description.hh>

namespace sot::simulator {

class JointSpaceInverseInertia {
 public:
  JointSpaceInverseInertia(const RobotDescription& robot, const RobotBody& body);

  // From the body's current link states; no allocation.
  void update(const RobotBody& body);
  // (ndof + 6)², column-major, Bullet's velocity indices; the joint block only (the base's rows
  // and columns are zero).
  const double* data() const { return inverse_.data(); }
  int size() const { return static_cast<int>(inverse_.rows()); }

 private:
  model::Model model_;
  model::Data data_;
  Eigen::VectorXd q_;
  std::vector<int> bulletDof_, bulletLink_;  // per model joint (velocity index - 6)
  Eigen::MatrixXd baseBlock_, coupling_, schur_, schurInverse_;
  Eigen::MatrixXd inverse_;
};

}  // namespace sot::simulator
