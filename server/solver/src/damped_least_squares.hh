// Damped least squares by a QR of the stacked system (private to the solver).
#pragma once

#include <Eigen/Core>

namespace sot::solver {

/// y = argmin ‖L y − c‖² + λ²‖y‖² = (LᵀL + λ²I)⁻¹ Lᵀ c, by a Householder QR of [L; λI]
/// (never the normal equations). L must have full column rank when λ = 0.
class DampedLeastSquares {
 public:
  void reserve(int maxRows, int maxCols);
  void solve(const Eigen::Ref<const Eigen::MatrixXd>& matrix, const Eigen::Ref<const Eigen::VectorXd>& target,
             double damping, Eigen::Ref<Eigen::VectorXd> solution);

 private:
  Eigen::MatrixXd stacked_;
  Eigen::VectorXd stackedTarget_;
};

}  // namespace sot::solver
