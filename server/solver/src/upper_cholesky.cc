#include <sot/solver/upper_cholesky.hh>

#include <algorithm>
#include <cmath>

namespace sot::solver {
namespace {

// Σ a[i] b[i]: four products at a time in one vector sum, with none of the set-up of Eigen's
// reduction, which costs more than the arithmetic on a branch's few joints.
double dot(const double* a, const double* b, int n) {
  Eigen::Vector4d sums = Eigen::Vector4d::Zero();
  int i = 0;
  for (; i + 4 <= n; i += 4)
    sums += Eigen::Map<const Eigen::Vector4d>(a + i).cwiseProduct(Eigen::Map<const Eigen::Vector4d>(b + i));
  double sum = sums.sum();
  for (; i < n; ++i) sum += a[i] * b[i];
  return sum;
}

}  // namespace

bool UpperCholesky::compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& upper) {
  const auto n = static_cast<int>(A.rows());
  envelope_.find(A);
  // Only the envelope's entries are written and read below; the rest of transposed_ is never used.
  if (transposed_.rows() != n) {
    transposed_.resize(n, n);
    inverseDiagonal_.resize(n);
  }
  // Row by row from the last: U(r, c) = (A(r, c) − Σ_{k > c} U(r, k) U(c, k)) / U(c, c), from the
  // row's last column back to its diagonal, rows below r already known.
  for (int row = n - 1; row >= 0; --row) {
    const int last = envelope_.lastColumn(row);
    double* rowOfU = transposed_.col(row).data();
    for (int column = last; column > row; --column) {
      const int overlap = std::min(last, envelope_.lastColumn(column)) - column;
      const double value =
          A(row, column) - dot(rowOfU + column + 1, transposed_.col(column).data() + column + 1, overlap);
      rowOfU[column] = value * inverseDiagonal_[column];
    }
    const double pivot = A(row, row) - dot(rowOfU + row + 1, rowOfU + row + 1, last - row);
    // Also false for a NaN anywhere it reached: the comparison fails.
    if (!(pivot > 0) || !std::isfinite(pivot)) return false;
    rowOfU[row] = std::sqrt(pivot);
    inverseDiagonal_[row] = 1 / rowOfU[row];
  }
  upper.setZero(n, n);
  for (int row = 0; row < n; ++row) {
    for (int column = row; column <= envelope_.lastColumn(row); ++column) upper(row, column) = transposed_(column, row);
  }
  return true;
}

}  // namespace sot::solver
