#include "weighted_stack.hh"

#include "row_norms.hh"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <sot/solver/all_finite.hh>
#include <sot/solver/copy_rows.hh>
#include <sot/solver/rank_threshold.hh>
#include <sot/solver/solver_input_error.hh>

namespace sot::solver {
namespace {

using Reason = SolverInputError::Reason;

std::string sizeText(Eigen::Index rows, Eigen::Index cols) { return std::to_string(rows) + "x" + std::to_string(cols); }

// A weight built by a model is symmetric up to rounding; anything more is a caller's bug.
constexpr double kSymmetryTolerance = 1e-9;

}  // namespace

void WeightedStack::reserve(int dofCount, int maxRowsPerLevel, int maxLevels) {
  dofCount_ = dofCount;
  const Eigen::Index rows = Eigen::Index{maxRowsPerLevel} * maxLevels;
  if (jacobians_.rows() < rows || jacobians_.cols() != dofCount) {
    jacobians_.resize(std::max(rows, jacobians_.rows()), dofCount);
    rates_.resize(jacobians_.rows());
    rowNorms_.resize(jacobians_.rows());
  }
  if (thresholds_.size() < static_cast<std::size_t>(maxLevels)) {
    thresholds_.resize(maxLevels);
    nonzeroRows_.resize(maxLevels);
    offsets_.resize(maxLevels + 1, 0);
  }
  if (weightFactor_.rows() != dofCount) {
    cholesky_.compute(Eigen::MatrixXd::Identity(dofCount, dofCount), weightFactor_);  // sizes its storage now
  }
  factorProfile_.reserve(dofCount);
}

void WeightedStack::checkLevel(int index, const TaskLevel& level) const {
  const auto& jacobian = level.jacobian;
  if (jacobian.cols() != dofCount_)
    throw SolverInputError(Reason::WrongSize, index,
                           "Jacobian is " + sizeText(jacobian.rows(), jacobian.cols()) + " but the solver has " +
                               std::to_string(dofCount_) + " degrees of freedom (expected " +
                               sizeText(jacobian.rows(), dofCount_) + ")");
  if (level.desiredRate.size() != jacobian.rows())
    throw SolverInputError(Reason::WrongSize, index,
                           "desired rate has " + std::to_string(level.desiredRate.size()) +
                               " entries but the Jacobian has " + std::to_string(jacobian.rows()) + " rows");
  if (!level.desiredRate.allFinite())
    throw SolverInputError(Reason::NotFinite, index, "desired rate has a NaN or infinite entry");
}

void WeightedStack::checkSquare(const Eigen::MatrixXd& matrix, const char* what) const {
  if (matrix.rows() != dofCount_ || matrix.cols() != dofCount_)
    throw SolverInputError(Reason::WrongSize, -1,
                           std::string(what) + " is " + sizeText(matrix.rows(), matrix.cols()) +
                               " but the solver has " + std::to_string(dofCount_) + " degrees of freedom (expected " +
                               sizeText(dofCount_, dofCount_) + ")");
  if (!allFinite(matrix))
    throw SolverInputError(Reason::NotFinite, -1, std::string(what) + " has a NaN or infinite entry");
}

void WeightedStack::factorWeight(const Eigen::MatrixXd& weight) {
  checkSquare(weight, "weight");
  const double scale = weight.cwiseAbs().maxCoeff();
  if ((weight - weight.transpose()).cwiseAbs().maxCoeff() > kSymmetryTolerance * scale)
    throw SolverInputError(Reason::NotPositiveDefinite, -1, "weight is not symmetric");
  if (!cholesky_.compute(weight, weightFactor_))
    throw SolverInputError(Reason::NotPositiveDefinite, -1, "weight is not positive definite");
}

void WeightedStack::checkWeightFactor(const Eigen::MatrixXd& factor) const {
  checkSquare(factor, "weight factor");
  if (!(factor.diagonal().array() > 0).all())
    throw SolverInputError(Reason::NotPositiveDefinite, -1,
                           "weight factor is not a Cholesky factor (a diagonal entry is not positive)");
}

void WeightedStack::grow(std::span<const TaskLevel> levels) {
  Eigen::Index maxRows = 0;
  for (const TaskLevel& level : levels) maxRows = std::max(maxRows, level.jacobian.rows());
  reserve(dofCount_, static_cast<int>(maxRows), static_cast<int>(levels.size()));
}

void WeightedStack::load(std::span<const TaskLevel> levels, double damping, const Eigen::MatrixXd* weight,
                         const Eigen::MatrixXd* weightFactor) {
  if (!std::isfinite(damping)) throw SolverInputError(Reason::NotFinite, -1, "damping is not finite");
  if (damping < 0)
    throw SolverInputError(Reason::NegativeDamping, -1, "damping must be >= 0, got " + std::to_string(damping));
  Eigen::Index totalRows = 0;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    checkLevel(static_cast<int>(i), levels[i]);
    totalRows += levels[i].jacobian.rows();
  }
  factor_ = nullptr;
  if (weightFactor) {
    checkWeightFactor(*weightFactor);
    factor_ = weightFactor;
  } else if (weight) {
    factorWeight(*weight);
    factor_ = &weightFactor_;
  }

  if (totalRows > jacobians_.rows() || levels.size() > thresholds_.size()) grow(levels);
  levelCount_ = static_cast<int>(levels.size());
  for (int i = 0; i < levelCount_; ++i) {
    const TaskLevel& level = levels[i];
    const auto rows = static_cast<int>(level.jacobian.rows());
    offsets_[i + 1] = offsets_[i] + rows;
    copyRows(level.jacobian, 0, jacobians_, offsets_[i], rows);
    rates_.segment(offsets_[i], rows) = level.desiredRate;
  }
  if (factor_) {
    factorProfile_.find(*factor_);
    factorProfile_.solveTransposedOnTheRight(*factor_, jacobians_.topRows(totalRows));  // J̃ Mᵀ = J
  }
  for (int i = 0; i < levelCount_; ++i) {
    // The norm is needed anyway; only when it is not finite is the input searched for a NaN.
    const auto rows = std::as_const(jacobians_).middleRows(offsets_[i], rowCount(i));
    kernels::squaredRowNorms(rows, rowNorms_.data());
    const double squaredNorm = rowNorms_.head(rows.rows()).sum();
    if (!std::isfinite(squaredNorm) && !levels[i].jacobian.allFinite())
      throw SolverInputError(Reason::NotFinite, i, "Jacobian has a NaN or infinite entry");
    thresholds_[i] = kRelativeRankThreshold * std::sqrt(squaredNorm);
    nonzeroRows_[i] = static_cast<int>((rowNorms_.head(rows.rows()).array() > 0).count());
  }
}

void WeightedStack::toJointVelocity(Eigen::VectorXd& velocity) const {
  if (factor_) factorProfile_.solveTransposed(*factor_, velocity);
}

}  // namespace sot::solver
