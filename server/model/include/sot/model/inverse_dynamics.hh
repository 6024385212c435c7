// Inverse dynamics (recursive Newton–Euler) in the state coordinates of model.hh:
// τ = A(q)·q̈ + b(q, q̇) + g(q). The first six entries are the generalised forces on the
// free-flyer coordinates (force on x y z, moments on the roll pitch yaw angles), i.e. what
// the environment must exert for the base to move as asked. Updates the body placements itself
// (data.bodyPlacements, not the frames).
#pragma once

#include <sot/model/data.hh>

namespace sot::model {

// Fills and returns data.torques. Throws ModelError if a vector does not have nq entries.
// The reference is to that buffer: the next call overwrites it (copy to keep a result).
const Eigen::VectorXd& inverseDynamics(const Model& model, Data& data, const ConstVectorRef& q,
                                       const ConstVectorRef& velocity, const ConstVectorRef& acceleration);
// g(q) = inverseDynamics(q, 0, 0).
const Eigen::VectorXd& gravityTorques(const Model& model, Data& data, const ConstVectorRef& q);

}  // namespace sot::model
