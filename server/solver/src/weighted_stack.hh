// The validated stack after the change of variable by the weight (private to the solver).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include <sot/solver/task_level.hh>
#include <sot/solver/upper_cholesky.hh>
#include <sot/solver/upper_profile.hh>

namespace sot::solver {

/// The stack after validation and the change of variable u = Mᵀq̇, W = M Mᵀ: the Jacobians
/// J̃_i = J_i M⁻ᵀ one under the other, so that minimising ‖u‖ minimises ‖q̇‖_W.
/// M is W's upper Cholesky factor (upper_cholesky.hh): M⁻ᵀ is lower triangular and J̃_i keeps
/// the trailing zeros of J_i, which the hierarchical solver's reflectors skip. The solves by Mᵀ
/// follow M's profile (upper_profile.hh): for a robot's inertia they skip the tree's zeros.
class WeightedStack {
 public:
  void reserve(int dofCount, int maxRowsPerLevel, int maxLevels);
  int dofCount() const { return dofCount_; }

  /// Checks every size and value (throws SolverInputError), then fills the stack. W is given
  /// by `weight`, or by its upper factor M (`weightFactor`, W = M Mᵀ), or is the identity.
  void load(std::span<const TaskLevel> levels, double damping, const Eigen::MatrixXd* weight,
            const Eigen::MatrixXd* weightFactor = nullptr);

  int levelCount() const { return levelCount_; }
  int rowOffset(int level) const { return offsets_[level]; }
  int rowCount(int level) const { return offsets_[level + 1] - offsets_[level]; }
  int totalRows() const { return offsets_[levelCount_]; }
  /// τ_i of rank_threshold.hh.
  double rankThreshold(int level) const { return thresholds_[level]; }
  /// The rows of J̃_i that are not zero.
  int nonzeroRowCount(int level) const { return nonzeroRows_[level]; }

  /// Rows [rowOffset(i), rowOffset(i) + rowCount(i)) hold J̃_i; the solvers may work in place.
  Eigen::MatrixXd& jacobians() { return jacobians_; }
  Eigen::VectorXd& rates() { return rates_; }

  /// q̇ = M⁻ᵀ u, in place.
  void toJointVelocity(Eigen::VectorXd& velocity) const;

 private:
  void checkLevel(int index, const TaskLevel& level) const;
  // Checks that `matrix` (named `what` in the errors) is n x n and finite.
  void checkSquare(const Eigen::MatrixXd& matrix, const char* what) const;
  void factorWeight(const Eigen::MatrixXd& weight);
  void checkWeightFactor(const Eigen::MatrixXd& factor) const;
  void grow(std::span<const TaskLevel> levels);

  int dofCount_ = 0;
  int levelCount_ = 0;
  UpperCholesky cholesky_;
  Eigen::MatrixXd weightFactor_;             // M, when the caller gave W
  const Eigen::MatrixXd* factor_ = nullptr;  // M during a solve: the caller's or weightFactor_; none: W = I
  UpperProfile factorProfile_;               // of *factor_
  Eigen::MatrixXd jacobians_;
  Eigen::VectorXd rates_;
  Eigen::VectorXd rowNorms_;  // load's scratch: a level's squared row norms, for its threshold
  std::vector<int> offsets_{0};
  std::vector<double> thresholds_;
  std::vector<int> nonzeroRows_;
};

}  // namespace sot::solver
