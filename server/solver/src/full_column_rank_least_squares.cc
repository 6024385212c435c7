#include "full_column_rank_least_squares.hh"

#include <Eigen/Householder>
#include <algorithm>
#include <cmath>

#include "reflector_kernels.hh"

namespace sot::solver {

void FullColumnRankLeastSquares::reserve(int maxRows, int maxCols) {
  if (factor_.rows() < maxRows || factor_.cols() < maxCols) {
    factor_.resize(std::max<Eigen::Index>(factor_.rows(), maxRows), std::max<Eigen::Index>(factor_.cols(), maxCols));
    triangle_.reserve(static_cast<int>(factor_.cols()));
    target_.resize(factor_.rows());
    columnNorms_.resize(factor_.cols());
    permutation_.resize(factor_.cols());
    permuted_.resize(factor_.cols());
  }
}

bool FullColumnRankLeastSquares::solve(const Eigen::Ref<const Eigen::MatrixXd>& matrix,
                                       const Eigen::Ref<const Eigen::VectorXd>& target, double threshold,
                                       double damping, Eigen::Ref<Eigen::VectorXd> solution) {
  const Eigen::Index rows = matrix.rows();
  const Eigen::Index cols = matrix.cols();
  reserve(static_cast<int>(rows), static_cast<int>(cols));
  auto factor = factor_.topLeftCorner(rows, cols);
  auto rhs = target_.head(rows);
  factor = matrix;
  rhs = target;
  for (Eigen::Index j = 0; j < cols; ++j) permutation_[j] = static_cast<int>(j);
  for (Eigen::Index j = 0; j < cols; ++j) {
    auto norms = columnNorms_.head(cols - j);
    norms.noalias() = factor.bottomRightCorner(rows - j, cols - j).colwise().squaredNorm().transpose();
    Eigen::Index pivot = 0;
    if (std::sqrt(norms.maxCoeff(&pivot)) <= threshold) return false;
    if (pivot != 0) {
      factor.col(j).swap(factor.col(j + pivot));
      std::swap(permutation_[j], permutation_[j + pivot]);
    }
    auto column = factor.col(j).tail(rows - j);
    double tau = 0;
    double beta = 0;
    column.makeHouseholderInPlace(tau, beta);
    const auto essential = column.tail(rows - j - 1);
    kernels::reflectRows(factor.bottomRightCorner(rows - j, cols - j - 1), essential.data(), tau);
    kernels::reflectRows(rhs.tail(rows - j), essential.data(), tau);
    column(0) = beta;
  }
  auto permuted = permuted_.head(cols);
  triangle_.solveUpper(factor.topRows(cols), rhs.head(cols), damping, permuted);
  for (Eigen::Index j = 0; j < cols; ++j) solution[permutation_[j]] = permuted[j];
  return true;
}

}  // namespace sot::solver
