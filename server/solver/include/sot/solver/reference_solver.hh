// The reference solver: the paper's equations taken literally (projectors and an SVD per level),
// the independent check of the fast one in tests and benchmarks.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>

#include <sot/solver/solve_report.hh>
#include <sot/solver/task_level.hh>

namespace sot::solver {

/// Eq. 8–9 of Mansard et al. taken literally, with n×n projectors and an SVD per level:
///
///     q̇_0 = 0,  P_0 = I
///     q̇_i = q̇_{i-1} + (J_i P_{i-1})^+λ (ė*_i − J_i q̇_{i-1})
///     P_i = P_{i-1} − (J_i P_{i-1})^+ (J_i P_{i-1})
///
/// With A = J_i P_{i-1} = Σ σ_k u_k v_kᵀ, only the σ_k above τ_i (rank_threshold.hh) count:
///     A^+λ = Σ v_k σ_k / (σ_k² + λ²) u_kᵀ   (= Aᵀ(AAᵀ + λ²I)⁻¹ on those directions)
///     A^+  = Σ v_k / σ_k u_kᵀ               (exact, so that P_i stays a projector)
/// With a weight W = M Mᵀ (M a triangular Cholesky factor), all of it runs on J̃_i = J_i M⁻ᵀ
/// and q̇ = M⁻ᵀ u, which gives J^#W = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹ (eq. 12) and the least ‖q̇‖_W at each
/// level; damping then applies to u: ‖J̃ u − ė‖² + λ²‖u‖² = ‖J q̇ − ė‖² + λ²‖q̇‖²_W.
///
/// It is the yardstick of HierarchicalSolver. Each level keeps its own matrices, sized by the
/// first `solve` that meets the level with its number of rows: as long as the stack keeps its
/// shape, `solve` allocates no heap memory, so that timing it beside HierarchicalSolver
/// measures the algorithm rather than the allocator.
class ReferenceSolver {
 public:
  ReferenceSolver();
  ~ReferenceSolver();
  ReferenceSolver(ReferenceSolver&&) noexcept;
  ReferenceSolver& operator=(ReferenceSolver&&) noexcept;

  /// Same meaning as HierarchicalSolver::reserve.
  void reserve(int dofCount, int maxRowsPerLevel, int maxLevels);
  int dofCount() const;

  /// Same contract as HierarchicalSolver::solve.
  const Eigen::VectorXd& solve(std::span<const TaskLevel> levels, double damping,
                               const Eigen::MatrixXd* weight = nullptr);

  const Eigen::VectorXd& velocity() const;
  const SolveReport& report() const;

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace sot::solver
