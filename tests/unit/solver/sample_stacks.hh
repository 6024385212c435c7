// Random and structured stacks of tasks shared by the solver tests and benchmarks.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <random>
#include <vector>

#include <sot/solver/task_level.hh>

namespace sot::solver::test {

/// A stack of tasks owning its matrices, for the solver tests and benchmarks.
struct SampleStack {
  int dofCount = 0;
  std::vector<Eigen::MatrixXd> jacobians;
  std::vector<Eigen::VectorXd> rates;

  void add(Eigen::MatrixXd jacobian, Eigen::VectorXd rate);
  std::vector<TaskLevel> levels() const;
  /// The first `count` levels only.
  std::vector<TaskLevel> levels(std::size_t count) const;
};

Eigen::MatrixXd gaussianMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng);
Eigen::VectorXd gaussianVector(Eigen::Index size, std::mt19937& rng);
/// A rows × cols matrix of exactly the given rank (product of two Gaussian factors).
Eigen::MatrixXd matrixOfRank(int rows, int cols, int rank, std::mt19937& rng);
/// A well-conditioned symmetric positive definite matrix.
Eigen::MatrixXd symmetricPositiveDefinite(int size, std::mt19937& rng);

/// Random levels of random sizes and ranks (rank-deficient ones included).
SampleStack randomStack(int dofCount, int levelCount, std::mt19937& rng);

/// HRP-2-shaped Jacobians on 36 columns ([waist 6 | RLEG 6 | LLEG 6 | CHEST 2 | HEAD 2 |
/// RARM 7 | LARM 7]), with random values where a real Jacobian is not zero.
Eigen::MatrixXd hrp2FootJacobian(bool right, std::mt19937& rng);
Eigen::MatrixXd hrp2WristJacobian(bool right, std::mt19937& rng);
Eigen::MatrixXd hrp2ComJacobian(std::mt19937& rng);

/// A well-conditioned symmetric positive definite matrix shaped like HRP-2's joint-space inertia:
/// zero where two joints are on different branches of the kinematic tree, so that its upper
/// Cholesky factor (U Uᵀ = A, upper_cholesky.hh) has those zeros too, as dyn.inertiaCholesky's.
Eigen::MatrixXd hrp2ShapedInertia(std::mt19937& rng);
/// A U Uᵀ whose U has a zero wherever i is not an ancestor of j in a random tree over `size`
/// joints (parent(j) < j, children in no particular order: a row's descendants need not be
/// contiguous, so its envelope holds zeros of the tree).
Eigen::MatrixXd randomTreeInertia(int size, std::mt19937& rng);

/// The trees of those two: parent[j] < j, -1 for a root. HRP-2's: the free flyer's six in a
/// chain, the legs and the chest on the waist, the head and the arms on the chest.
std::vector<int> hrp2Tree();
std::vector<int> randomTree(int size, std::mt19937& rng);
/// A U Uᵀ whose U is zero wherever i is not an ancestor of j in the tree `parent`.
Eigen::MatrixXd treeInertia(const std::vector<int>& parent, std::mt19937& rng);
/// Whether `ancestor` is one of the joints `dof` hangs from in the tree `parent`.
bool isAncestor(const std::vector<int>& parent, int ancestor, int dof);

/// U with U Uᵀ = A, U upper triangular with a positive diagonal, by a second algorithm: Eigen's
/// dense LLT of A in the reversed order of its rows and columns. None if A is not positive definite.
std::optional<Eigen::MatrixXd> denseUpperFactor(const Eigen::MatrixXd& A);

/// Case study: both feet (6 rows each), CoM (3), right wrist (6), posture (36).
SampleStack hrp2InteractionStack(std::mt19937& rng);
/// Walking: both feet, CoM, joint posture (36).
SampleStack hrp2WalkingStack(std::mt19937& rng);

}  // namespace sot::solver::test
