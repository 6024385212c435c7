#include <sot/solver/upper_cholesky.hh>

namespace sot::solver {

bool UpperCholesky::compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& upper) {
  reversed_ = A.reverse();
  llt_.compute(reversed_);
  if (llt_.info() != Eigen::Success) return false;
  upper = llt_.matrixL();
  upper.reverseInPlace();
  return true;
}

}  // namespace sot::solver
