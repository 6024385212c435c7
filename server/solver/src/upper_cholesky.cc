#include <sot/solver/upper_cholesky.hh>

#include <algorithm>
#include <cmath>

namespace sot::solver {

bool UpperCholesky::compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& upper) {
  const auto n = static_cast<int>(A.rows());
  envelope_.find(A);
  transposed_.setZero(n, n);
  // Row by row from the last: U(r, c) = (A(r, c) − Σ_{k > c} U(r, k) U(c, k)) / U(c, c), from the
  // row's last column back to its diagonal, rows below r already known.
  for (int row = n - 1; row >= 0; --row) {
    const int last = envelope_.lastColumn(row);
    auto rowOfU = transposed_.col(row);
    for (int column = last; column > row; --column) {
      const int overlap = std::min(last, envelope_.lastColumn(column)) - column;
      double value = A(row, column);
      if (overlap > 0)
        value -= rowOfU.segment(column + 1, overlap).dot(transposed_.col(column).segment(column + 1, overlap));
      rowOfU[column] = value / transposed_(column, column);
    }
    double pivot = A(row, row);
    if (last > row) pivot -= rowOfU.segment(row + 1, last - row).squaredNorm();
    // Also false for a NaN anywhere it reached: the comparison fails.
    if (!(pivot > 0) || !std::isfinite(pivot)) return false;
    rowOfU[row] = std::sqrt(pivot);
  }
  upper = transposed_.transpose();
  return true;
}

}  // namespace sot::solver
