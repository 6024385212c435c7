#include "damped_least_squares.hh"

#include <Eigen/Householder>
#include <algorithm>

#include "reflector_kernels.hh"

namespace sot::solver {

void DampedLeastSquares::reserve(int maxRows, int maxCols) {
  if (stacked_.rows() < maxRows + maxCols || stacked_.cols() < maxCols) {
    stacked_.resize(std::max<Eigen::Index>(stacked_.rows(), maxRows + maxCols),
                    std::max<Eigen::Index>(stacked_.cols(), maxCols));
    stackedTarget_.resize(stacked_.rows());
  }
}

void DampedLeastSquares::solve(const Eigen::Ref<const Eigen::MatrixXd>& matrix,
                               const Eigen::Ref<const Eigen::VectorXd>& target, double damping,
                               Eigen::Ref<Eigen::VectorXd> solution) {
  const Eigen::Index rows = matrix.rows();
  const Eigen::Index cols = matrix.cols();
  if (cols == 0) return;
  const Eigen::Index stackedRows = damping > 0 ? rows + cols : rows;
  reserve(static_cast<int>(rows), static_cast<int>(cols));

  auto system = stacked_.topLeftCorner(stackedRows, cols);
  auto rhs = stackedTarget_.head(stackedRows);
  system.topRows(rows) = matrix;
  rhs.head(rows) = target;
  if (damping > 0) {
    system.bottomRows(cols).setZero();
    system.bottomRows(cols).diagonal().setConstant(damping);
    rhs.tail(cols).setZero();
  }
  for (Eigen::Index j = 0; j < cols; ++j) {
    auto column = system.col(j).tail(stackedRows - j);
    double tau = 0;
    double beta = 0;
    column.makeHouseholderInPlace(tau, beta);
    const auto essential = column.tail(stackedRows - j - 1);
    kernels::reflectRows(system.bottomRightCorner(stackedRows - j, cols - j - 1), essential.data(), tau);
    kernels::reflectRows(rhs.tail(stackedRows - j), essential.data(), tau);
    column(0) = beta;
  }
  solution = rhs.head(cols);
  system.topRows(cols).triangularView<Eigen::Upper>().solveInPlace(solution);
}

}  // namespace sot::solver
