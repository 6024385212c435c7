// World placements of every body and frame, and the joint axes, for the state q
// (Data::bodyPlacements, framePlacements, worldAxes). The kinematic algorithms
// (frame_jacobian.hh, center_of_mass.hh) read these: call this first.
#pragma once

#include <sot/model/data.hh>

namespace sot::model {

// Throws ModelError if q does not have nq entries.
void forwardKinematics(const Model& model, Data& data, const ConstVectorRef& q);

}  // namespace sot::model
