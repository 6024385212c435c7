#pragma once

#include <Eigen/Core>

namespace sot::solver {

/// The shortcut for a level that can take every remaining degree of freedom (a posture at the
/// bottom of the stack): when M (m × r, m ≥ r) has full column rank under τ, its null space is
/// empty, so one column-pivoted Householder QR, M Π = Q R, gives y = argmin ‖M y − c‖² + λ²‖y‖²
/// without the null-space reflectors of the general path.
class FullColumnRankLeastSquares {
 public:
  void reserve(int maxRows, int maxCols);
  /// False, with `solution` untouched, when a pivot is at or under `threshold`.
  bool solve(const Eigen::Ref<const Eigen::MatrixXd>& matrix,
             const Eigen::Ref<const Eigen::VectorXd>& target, double threshold, double damping,
             Eigen::Ref<Eigen::VectorXd> solution);

 private:
  /// min ‖R z − d‖² + λ²‖z‖² for the upper triangular R of triangle_, by Givens rotations
  /// that fold each row of λI into R (R and d are overwritten).
  void solveDampedTriangle(Eigen::Index size, double damping, Eigen::Ref<Eigen::VectorXd> rhs,
                           Eigen::Ref<Eigen::VectorXd> solution);

  Eigen::MatrixXd factor_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> triangle_;
  Eigen::VectorXd dampingRow_;
  Eigen::VectorXd target_;
  Eigen::VectorXd columnNorms_;
  Eigen::VectorXi permutation_;
  Eigen::VectorXd permuted_;
};

}  // namespace sot::solver
