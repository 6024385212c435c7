// Pieces shared by the dynamics algorithms (private to sot_model). All spatial quantities are
// world-frame vectors at the world origin (spatial_inertia.hh); the free-flyer's standard
// velocity is the base's spatial velocity, mapped from the rpy-rate state by
// S(q) = [[I, [p]× E], [0, E]].
#pragma once

#include <sot/model/data.hh>

namespace sot::model::detail {

// forwardKinematics without the frames: body placements, world axes and E(rpy).
void bodyKinematics(const Model& model, Data& data, const ConstVectorRef& q);

// data.bodyInertias and data.jointMotions from the placements of forwardKinematics.
void updateBodyInertiasAndMotions(const Model& model, Data& data);

// Runs bodyKinematics, then fills data.velocities, accelerations (gravity included as a
// base acceleration) and data.forces, each body's force summed over its subtree.
void newtonEulerPasses(const Model& model, Data& data, const ConstVectorRef& q, const ConstVectorRef& velocity,
                       const ConstVectorRef& acceleration);

// Sᵀ·f for the free-flyer: the force, and the rpy-rate components of the moment about the base.
Vector6d baseGeneralisedForce(const Data& data, const Vector6d& force);

}  // namespace sot::model::detail
