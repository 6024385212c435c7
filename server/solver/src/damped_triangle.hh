// Damped least squares of a triangular system by Givens rotations (private to the solver).
#pragma once

#include <Eigen/Core>

namespace sot::solver {

/// z = argmin ‖T z − d‖² + λ²‖z‖² for a square triangular T of full rank, by Givens rotations
/// that fold each row of λI into T: about k³ flops, a third of a Householder QR of [T; λI].
class DampedTriangle {
 public:
  void reserve(int maxSize);
  /// Reads only the upper triangle of `upper`.
  void solveUpper(const Eigen::Ref<const Eigen::MatrixXd>& upper, const Eigen::Ref<const Eigen::VectorXd>& target,
                  double damping, Eigen::Ref<Eigen::VectorXd> solution);
  /// Reads only the lower triangle of `lower` (reversing both orders makes it upper).
  void solveLower(const Eigen::Ref<const Eigen::MatrixXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& target,
                  double damping, Eigen::Ref<Eigen::VectorXd> solution);

 private:
  void solveLoaded(Eigen::Index size, double damping);

  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> triangle_;
  Eigen::VectorXd target_;
  Eigen::VectorXd dampingRow_;
};

}  // namespace sot::solver
