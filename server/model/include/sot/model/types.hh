// Eigen types shared by the model algorithms.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sot::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
// State vectors may be any contiguous storage (VectorXd, a Map, a segment) without a copy.
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;

}  // namespace sot::model
