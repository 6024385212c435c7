// The workspace of the algorithms for one Model: every buffer is sized here, so that no
// algorithm allocates afterwards. Results are read from it after the call that fills them.
#pragma once

#include <vector>

#include <sot/model/model.hh>
#include <sot/model/spatial_inertia.hh>

namespace sot::model {

struct Data {
  explicit Data(const Model& model);

  // forwardKinematics
  std::vector<Eigen::Isometry3d> bodyPlacements;   // world placement of each body
  std::vector<Eigen::Isometry3d> framePlacements;  // world placement of each frame
  std::vector<Eigen::Vector3d> worldAxes;          // joint axis of each body, world coordinates
  Eigen::Matrix3d rpyRatesToAngularVelocity;       // E(rpy): ω_world = E·(roll, pitch, yaw)'

  // centerOfMass / centerOfMassJacobian
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Matrix3X comJacobian;
  std::vector<Eigen::Vector3d> subtreeFirstMoments;  // Σ m·c (world) over each body's subtree

  // jointSpaceInertia (A, nv × nv, symmetric) and inverseDynamics / gravityTorques (nv)
  Eigen::MatrixXd inertia;
  Eigen::VectorXd torques;
  std::vector<SpatialInertia> bodyInertias;                 // world frame, per body
  std::vector<SpatialInertia> compositeInertias;            // world frame, per subtree
  std::vector<Vector6d> jointMotions;                       // S_i = [p_i × a_i; a_i] of each joint
  std::vector<Vector6d> velocities, accelerations, forces;  // world spatial, at the origin; forces
                                                            // of whole subtrees after inverseDynamics
  Eigen::VectorXd zeroState;                                // nv zeros, for gravityTorques
};

}  // namespace sot::model
