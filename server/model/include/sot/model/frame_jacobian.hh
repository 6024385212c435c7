// 6 × nv Jacobian J of a frame, [v; ω] = J·q̇, q̇ the derivative of the state (model.hh).
// World: v is the velocity of the frame origin and ω the angular velocity, in world
// coordinates. Local: the same two vectors in the frame's own coordinates.
// Reads the placements of the last forwardKinematics call.
#pragma once

#include <sot/model/data.hh>

namespace sot::model {

enum class ReferenceFrame { World, Local };

// J is resized to 6 × nv if it is not already (then the call allocates). Throws ModelError
// for a frame index out of range.
void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame reference, Matrix6X& J);

}  // namespace sot::model
