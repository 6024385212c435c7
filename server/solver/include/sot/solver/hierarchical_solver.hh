// The fast prioritised solver: the Stack of Tasks control law, one complete orthogonal
// decomposition per level, preallocated so that solve() does not allocate.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>

#include <sot/solver/solve_report.hh>
#include <sot/solver/task_level.hh>

namespace sot::solver {

/// The Stack of Tasks control law (eq. 8–9 of Mansard et al., eq. 12 when weighted), computed
/// the fast way, as in equality-only hierarchical QP: instead of n×n projectors P_i, an
/// orthonormal basis Z_i of their range is kept as a product of Householder reflectors.
/// Level i decomposes J_i Z_{i-1} by a row-pivoted (rank-revealing) complete orthogonal
/// decomposition, J_i Z_{i-1} = L Yᵀ with L lower trapezoidal; the reflectors of Y that
/// annihilate its row space give Z_i and are applied to the levels below, and the level's step
/// is the damped least-squares solution on L. A level that can fill every remaining freedom
/// with full rank (a posture at the bottom) is solved by one column-pivoted QR instead. The last
/// level's rows take no reflector while the levels above are solved: if it is such a level, the
/// reflectors go to the few free columns of the basis instead, J̃ Q's free columns being
/// J̃ (Q's free columns).
/// Since P = Z Zᵀ, (J P)^+λ = Z (J Z)^+λ: the result is ReferenceSolver's (see that class for
/// the exact damping and rank semantics) up to rounding: measured under 1e-14 relative on
/// HRP-2-shaped stacks, under 1e-12 on random rank-deficient ones.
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
  /// The same with W given by its factor: `weightFactor` is the n×n upper triangular U with
  /// W = U Uᵀ (the Cholesky factor of W in the reversed order of its rows and columns, as
  /// Dynamic's inertiaCholesky gives it), so that W is not factored again. Only its upper
  /// triangle is read.
  const Eigen::VectorXd& solveFactored(std::span<const TaskLevel> levels, double damping,
                                       const Eigen::MatrixXd& weightFactor);

  /// The result of the last successful `solve`.
  const Eigen::VectorXd& velocity() const;
  const SolveReport& report() const;
  /// Whether the solves fill the report's achieved rates and residuals (J_i q̇ for every level,
  /// a product as large as the stack; on by default). Off, those are NaN and only the ranks are
  /// reported: for a caller that reads nothing else, as the SOT entity.
  void setReportsRates(bool on);

 private:
  // The solve once the stack is loaded.
  const Eigen::VectorXd& solveLoaded(std::span<const TaskLevel> levels, double damping);
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace sot::solver
