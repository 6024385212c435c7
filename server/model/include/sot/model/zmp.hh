// Multibody zero-moment point on flat ground (z = 0): the point of the ground where the
// moment of gravity and inertial forces has no horizontal component, from the total rate of
// change of momentum. Updates the body placements itself
// (data.bodyPlacements, not the frames).
#pragma once

#include <sot/model/data.hh>

namespace sot::model {

// (x, y, 0). Throws ModelError if a vector has the wrong size, or if the vertical ground
// reaction would not be positive (falling robot: no ZMP).
Eigen::Vector3d zmp(const Model& model, Data& data, const ConstVectorRef& q, const ConstVectorRef& velocity,
                    const ConstVectorRef& acceleration);

}  // namespace sot::model
