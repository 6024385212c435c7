// Joint-space inertia matrix A(q) (composite rigid bodies), in the state coordinates of
// model.hh: the kinetic energy is ½·q̇ᵀ·A·q̇. Updates the body placements itself
// (data.bodyPlacements, not the frames).
#pragma once

#include <sot/model/data.hh>

#include <vector>

namespace sot::model {

// Fills and returns data.inertia (nv × nv, both triangles). Throws ModelError on a wrong size.
// The reference is to that buffer: the next call overwrites it (copy to keep a result).
const Eigen::MatrixXd& jointSpaceInertia(const Model& model, Data& data, const ConstVectorRef& q);

// The same at the placements that forwardKinematics(model, data, q) left in `data`, with no
// kinematic pass of its own: for a caller that has just run it at that q (Dynamic's kinematics,
// shared by the op points, the CoM and the inertia). The frames it leaves as they were.
const Eigen::MatrixXd& jointSpaceInertiaAfterKinematics(const Model& model, Data& data);
// The same into `A` (resized to nv × nv) instead of data.inertia: for a caller that keeps A in
// its own buffer (Dynamic's inertia signal), which then needs no copy.
void jointSpaceInertiaAfterKinematics(const Model& model, Data& data, Eigen::MatrixXd& A);

// The tree of A's zeros: for each velocity coordinate, the one it hangs from (-1 for the first).
// The free flyer's six form a chain, and each joint hangs from its parent body's joint, or from
// the free flyer's last coordinate. A(i, j) is zero unless one of i and j hangs from the other
// through these: the shape solver::TreeCholesky factors.
std::vector<int> inertiaTree(const Model& model);

}  // namespace sot::model
