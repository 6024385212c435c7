#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>

#include "sot/solver/solve_report.hh"
#include "sot/solver/task_level.hh"

namespace sot::solver {

/// The Stack of Tasks control law (eq. 8–9 of Mansard et al., eq. 12 when weighted), computed
/// the fast way: instead of n×n projectors P_i, an orthonormal basis Z_i of their range is kept
/// as a product of Householder reflectors. Level i decomposes J_i Z_{i-1} by a rank-revealing
/// (row-pivoted) complete orthogonal decomposition; the reflectors that annihilate its row
/// space give Z_i and are applied to the levels below. Since P = Z Zᵀ, (J P)^+λ = Z (J Z)^+λ,
/// the result equals ReferenceSolver's (see that class for the exact semantics).
///
/// Once `reserve` has been called for the sizes, `solve` allocates no heap memory.
class HierarchicalSolver {
 public:
  HierarchicalSolver();
  ~HierarchicalSolver();
  HierarchicalSolver(HierarchicalSolver&&) noexcept;
  HierarchicalSolver& operator=(HierarchicalSolver&&) noexcept;

  /// Sets the number n of degrees of freedom (the width of every Jacobian) and preallocates
  /// for up to `maxLevels` levels of at most `maxRowsPerLevel` rows. Larger stacks still
  /// work, at the price of an allocation in the first `solve` that needs them.
  void reserve(int dofCount, int maxRowsPerLevel, int maxLevels);
  int dofCount() const;

  /// q̇ for `levels` (index 0 = highest priority). `damping` is λ ≥ 0 of the damped
  /// pseudo-inverse; `weight`, if given, is the n×n symmetric positive definite W whose norm
  /// ‖q̇‖_W is minimised at each level. Throws SolverInputError on bad input; the previous
  /// result is then left untouched. An empty stack gives q̇ = 0.
  const Eigen::VectorXd& solve(std::span<const TaskLevel> levels, double damping,
                               const Eigen::MatrixXd* weight = nullptr);

  /// The result of the last successful `solve`.
  const Eigen::VectorXd& velocity() const;
  const SolveReport& report() const;

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace sot::solver
