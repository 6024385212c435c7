// The full-column-rank shortcut for a level that takes every remaining degree of freedom.
#pragma once

#include <Eigen/Core>

#include "damped_triangle.hh"

namespace sot::solver {

/// The shortcut for a level that can take every remaining degree of freedom (a posture at the
/// bottom of the stack): when M (m × r, m ≥ r) has full column rank under τ, its null space is
/// empty, so one column-pivoted Householder QR, M Π = Q R, gives y = argmin ‖M y − c‖² + λ²‖y‖²
/// without the null-space reflectors of the general path.
class FullColumnRankLeastSquares {
 public:
  void reserve(int maxRows, int maxCols);
  /// False, with `solution` untouched, when a pivot is at or under `threshold`.
  bool solve(const Eigen::Ref<const Eigen::MatrixXd>& matrix, const Eigen::Ref<const Eigen::VectorXd>& target,
             double threshold, double damping, Eigen::Ref<Eigen::VectorXd> solution);

 private:
  Eigen::MatrixXd factor_;
  DampedTriangle triangle_;
  Eigen::VectorXd target_;
  Eigen::VectorXd columnNorms_;
  Eigen::VectorXi permutation_;
  Eigen::VectorXd permuted_;
};

}  // namespace sot::solver
