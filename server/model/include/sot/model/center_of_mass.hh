// Centre of mass of the whole robot (world) and its 3 × nv Jacobian, ċ = Jcom·q̇.
// Both read the placements of the last forwardKinematics call.
#pragma once

#include <sot/model/data.hh>

namespace sot::model {

// Fills and returns data.com.
// The reference is to that buffer: the next call overwrites it (copy to keep a result).
const Eigen::Vector3d& centerOfMass(const Model& model, Data& data);
// Fills data.com and data.comJacobian; returns the Jacobian.
const Matrix3X& centerOfMassJacobian(const Model& model, Data& data);

}  // namespace sot::model
