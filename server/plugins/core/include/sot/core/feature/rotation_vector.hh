// The rotation vector φ = θu of a rotation and the Jacobian that turns angular velocity into φ̇.
#pragma once

#include <Eigen/Core>

namespace sot::core {

// φ = θu with θ in [0, π], so that R = exp([φ]×).
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& rotation);

// Jr⁻¹(φ): for R = exp([φ]×) turning at ω expressed in its own frame (Ṙ = R[ω]×), φ̇ = Jr⁻¹(φ)·ω.
Eigen::Matrix3d inverseRightJacobian(const Eigen::Vector3d& phi);

// [v]×, the matrix of v × ·.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

}  // namespace sot::core
