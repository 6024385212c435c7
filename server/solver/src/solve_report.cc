#include <sot/solver/solve_report.hh>

#include <algorithm>
#include <limits>

namespace sot::solver {

void SolveReport::reserve(int maxRowsPerLevel, int maxLevels) {
  const auto levels = static_cast<std::size_t>(maxLevels);
  if (ranks_.size() < levels) {
    ranks_.resize(levels, 0);
    offsets_.resize(levels + 1, 0);
    residualNorms_.conservativeResize(maxLevels);
  }
  const Eigen::Index rows = Eigen::Index{maxRowsPerLevel} * maxLevels;
  if (achievedRates_.size() < rows) achievedRates_.conservativeResize(rows);
}

void SolveReport::begin(std::span<const TaskLevel> levels) {
  Eigen::Index totalRows = 0;
  Eigen::Index maxRows = 0;  // reserve(maxRows, levelCount) always covers totalRows
  for (const TaskLevel& level : levels) {
    totalRows += level.jacobian.rows();
    maxRows = std::max(maxRows, level.jacobian.rows());
  }
  const auto levelCount = static_cast<int>(levels.size());
  if (static_cast<int>(ranks_.size()) < levelCount || achievedRates_.size() < totalRows)
    reserve(static_cast<int>(maxRows), levelCount);
  levelCount_ = levelCount;
  for (int i = 0; i < levelCount; ++i) {
    ranks_[i] = 0;
    offsets_[i + 1] = offsets_[i] + static_cast<int>(levels[i].jacobian.rows());
  }
}

void SolveReport::finish(std::span<const TaskLevel> levels, const Eigen::VectorXd& velocity) {
  for (int i = 0; i < levelCount_; ++i) {
    const TaskLevel& level = levels[i];
    auto achieved = achievedRates_.segment(offsets_[i], offsets_[i + 1] - offsets_[i]);
    achieved.noalias() = level.jacobian * velocity;
    residualNorms_[i] = (level.desiredRate - achieved).norm();
  }
}

void SolveReport::finishWithoutRates() {
  achievedRates_.head(offsets_[levelCount_]).setConstant(std::numeric_limits<double>::quiet_NaN());
  residualNorms_.head(levelCount_).setConstant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace sot::solver
