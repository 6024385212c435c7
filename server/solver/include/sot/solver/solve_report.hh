// What a solve achieved at each priority level: rank, residual, damping.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include <sot/solver/task_level.hh>

namespace sot::solver {

/// What the last `solve` achieved, level by level (0 = highest priority).
class SolveReport {
 public:
  /// Capacity for `maxLevels` levels of at most `maxRowsPerLevel` rows each; `record` does
  /// not allocate within it.
  void reserve(int maxRowsPerLevel, int maxLevels);

  int levelCount() const { return levelCount_; }
  /// Rank of J_i P_{i-1} (after the change of variable by the weight), see rank_threshold.hh.
  int rank(int level) const { return ranks_[level]; }
  /// J_i q̇ for the returned q̇: the rate this task actually gets.
  Eigen::VectorXd::ConstSegmentReturnType achievedRate(int level) const {
    return achievedRates_.segment(offsets_[level], offsets_[level + 1] - offsets_[level]);
  }
  /// ‖ė*_i − J_i q̇‖.
  double residualNorm(int level) const { return residualNorms_[level]; }

  /// Used by the solvers: start a report for `levelCount` levels.
  void begin(std::span<const TaskLevel> levels);
  void setRank(int level, int rank) { ranks_[level] = rank; }
  /// Used by the solvers once q̇ is known.
  void finish(std::span<const TaskLevel> levels, const Eigen::VectorXd& velocity);
  /// Instead of `finish`: the achieved rates and residuals are NaN.
  void finishWithoutRates();

 private:
  int levelCount_ = 0;
  std::vector<int> ranks_;
  std::vector<int> offsets_{0};
  Eigen::VectorXd achievedRates_;
  Eigen::VectorXd residualNorms_;
};

}  // namespace sot::solver
