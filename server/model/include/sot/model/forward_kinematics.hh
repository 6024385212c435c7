// World placements of every body and frame, and the joint axes, for the state q
// (Data::bodyPlacements, framePlacements, worldAxes). The kinematic algorithms
// (frame_jacobian.hh, center_of_mass.hh) read these: call this first.
#pragma once

#include <sot/model/data.hh>

namespace sot::model {

// Throws ModelError if q does not have nq entries.
void forwardKinematics(const Model& model, Data& data, const ConstVectorRef& q);

// The world placement of one frame for the state q, computed down its chain from the root only:
// the same arithmetic, and so the same value, as forwardKinematics' framePlacements[frame], at
// the cost of the chain's joints instead of the whole tree's. Uses no Data; no allocation.
// Throws ModelError if q does not have nq entries or the frame index is out of range.
Eigen::Isometry3d framePlacement(const Model& model, const ConstVectorRef& q, int frame);

}  // namespace sot::model
