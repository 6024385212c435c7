// Joint-space inertia matrix A(q) (composite rigid bodies), in the state coordinates of
// model.hh: the kinetic energy is ½·q̇ᵀ·A·q̇. Updates the body placements itself
// (data.bodyPlacements, not the frames).
#pragma once

#include <sot/model/data.hh>

namespace sot::model {

// Fills and returns data.inertia (nv × nv, both triangles). Throws ModelError on a wrong size.
// The reference is to that buffer: the next call overwrites it (copy to keep a result).
const Eigen::MatrixXd& jointSpaceInertia(const Model& model, Data& data, const ConstVectorRef& q);

// The same at the placements that forwardKinematics(model, data, q) left in `data`, with no
// kinematic pass of its own: for a caller that has just run it at that q (Dynamic's kinematics,
// shared by the op points, the CoM and the inertia). The frames it leaves as they were.
const Eigen::MatrixXd& jointSpaceInertiaAfterKinematics(const Model& model, Data& data);

}  // namespace sot::model
