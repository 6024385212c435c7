#include <sot/solver/reference_solver.hh>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <random>

#include "sample_stacks.hh"
#include <sot/solver/hierarchical_solver.hh>

// Both solvers against the equations of the paper, written here a third way: Moore–Penrose
// inverses from a complete orthogonal decomposition (checked against the four Penrose
// conditions), the weighted inverse as W⁻¹Aᵀ(AW⁻¹Aᵀ)⁺, and KKT systems.

namespace sot::solver {
namespace {

using test::SampleStack;

// Directions of `matrix` at or under `tolerance` (an absolute singular-value size) count as
// zero, as the solvers' rank rule does at their own (tenfold larger) scale.
Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& matrix, double tolerance) {
  const double largestColumn = matrix.colwise().norm().maxCoeff();
  if (largestColumn <= tolerance) return Eigen::MatrixXd::Zero(matrix.cols(), matrix.rows());
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition;
  decomposition.setThreshold(tolerance / largestColumn);  // Eigen's threshold is relative
  decomposition.compute(matrix);
  Eigen::MatrixXd inverse = decomposition.pseudoInverse();
  const double scale = std::max(1.0, matrix.norm() * inverse.norm());
  EXPECT_LE((matrix * inverse * matrix - matrix).norm(), 1e-10 * scale * matrix.norm());
  EXPECT_LE((inverse * matrix * inverse - inverse).norm(), 1e-10 * scale * inverse.norm());
  EXPECT_LE(((matrix * inverse).transpose() - matrix * inverse).norm(), 1e-10 * scale);
  EXPECT_LE(((inverse * matrix).transpose() - inverse * matrix).norm(), 1e-10 * scale);
  return inverse;
}

// A^#W = W^-½ (A W^-½)⁺ = W⁻¹Aᵀ(AW⁻¹Aᵀ)⁻¹ (eq. 12) for a full-row-rank A, or the damped
// W⁻¹Aᵀ(AW⁻¹Aᵀ + λ²I)⁻¹. W^-½ is the symmetric root, not the Cholesky factor the solvers use.
Eigen::MatrixXd weightedInverse(const Eigen::MatrixXd& matrix, const Eigen::MatrixXd& weight, double damping,
                                double tolerance) {
  if (damping == 0) {
    const Eigen::MatrixXd inverseRoot = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(weight).operatorInverseSqrt();
    return inverseRoot * pseudoInverse(matrix * inverseRoot, tolerance);
  }
  const Eigen::MatrixXd weightInverseTransposed = weight.llt().solve(matrix.transpose());
  const Eigen::MatrixXd damped =
      matrix * weightInverseTransposed + damping * damping * Eigen::MatrixXd::Identity(matrix.rows(), matrix.rows());
  return weightInverseTransposed * damped.inverse();
}

// Eq. 8–9 exactly as printed (eq. 12 for the inverse), in joint space.
Eigen::VectorXd equationsEightAndNine(const SampleStack& stack, double damping, const Eigen::MatrixXd& weight) {
  const int n = stack.dofCount;
  Eigen::VectorXd velocity = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd projector = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd inverseRoot = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(weight).operatorInverseSqrt();
  for (std::size_t i = 0; i < stack.jacobians.size(); ++i) {
    const double tolerance = 1e-9 * (stack.jacobians[i] * inverseRoot).norm();
    const Eigen::MatrixXd projected = stack.jacobians[i] * projector;
    velocity +=
        weightedInverse(projected, weight, damping, tolerance) * (stack.rates[i] - stack.jacobians[i] * velocity);
    projector -= weightedInverse(projected, weight, 0.0, tolerance) * projected;
  }
  return velocity;
}

template <typename Solver> class SolverEquations : public ::testing::Test {};

using Solvers = ::testing::Types<ReferenceSolver, HierarchicalSolver>;
TYPED_TEST_SUITE(SolverEquations, Solvers);

TYPED_TEST(SolverEquations, MatchEquationsEightAndNine) {
  for (unsigned seed = 0; seed < 100; ++seed) {
    std::mt19937 rng(seed + 1000);
    const int dofCount = std::uniform_int_distribution<int>(2, 16)(rng);
    const int levelCount = std::uniform_int_distribution<int>(1, 5)(rng);
    const SampleStack stack = test::randomStack(dofCount, levelCount, rng);
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(dofCount, dofCount);
    const Eigen::MatrixXd weight = test::symmetricPositiveDefinite(dofCount, rng);
    TypeParam solver;
    solver.reserve(dofCount, dofCount, levelCount);
    for (const double damping : {0.0, 0.05}) {
      for (const bool weighted : {false, true}) {
        SCOPED_TRACE(::testing::Message() << "seed " << seed << " damping " << damping << " weighted " << weighted);
        const Eigen::VectorXd expected = equationsEightAndNine(stack, damping, weighted ? weight : identity);
        const Eigen::VectorXd& actual = solver.solve(stack.levels(), damping, weighted ? &weight : nullptr);
        EXPECT_LE((actual - expected).norm(), 1e-8 * std::max(1.0, expected.norm()));
      }
    }
  }
}

TYPED_TEST(SolverEquations, DampedSingleLevelIsTheDampedLeastSquaresSolution) {
  std::mt19937 rng(5);
  const Eigen::MatrixXd jacobian = test::gaussianMatrix(4, 9, rng);
  const Eigen::VectorXd rate = test::gaussianVector(4, rng);
  const double damping = 0.3;
  // The minimiser of ‖J q̇ − ė‖² + λ²‖q̇‖², from its normal equations.
  const Eigen::MatrixXd normal = jacobian.transpose() * jacobian + damping * damping * Eigen::MatrixXd::Identity(9, 9);
  const Eigen::VectorXd expected = normal.llt().solve(jacobian.transpose() * rate);
  TypeParam solver;
  solver.reserve(9, 4, 1);
  const TaskLevel levels[] = {{jacobian, rate}};
  EXPECT_LE((solver.solve(levels, damping) - expected).norm(), 1e-12 * expected.norm());
}

// Among all q̇ meeting every level exactly, the solver returns the least ‖q̇‖_W:
// min ½ q̇ᵀWq̇ subject to J q̇ = ė, i.e. [W Jᵀ; J 0][q̇; μ] = [0; ė].
TYPED_TEST(SolverEquations, WeightedSolutionIsTheLeastWeightedNormAmongExactOnes) {
  for (unsigned seed = 0; seed < 30; ++seed) {
    std::mt19937 rng(seed + 2000);
    const int n = 14;
    SampleStack stack;
    stack.add(test::gaussianMatrix(3, n, rng), test::gaussianVector(3, rng));
    stack.add(test::gaussianMatrix(5, n, rng), test::gaussianVector(5, rng));
    stack.add(test::gaussianMatrix(2, n, rng), test::gaussianVector(2, rng));
    const int rows = 10;
    Eigen::MatrixXd stacked(rows, n);
    Eigen::VectorXd rates(rows);
    stacked << stack.jacobians[0], stack.jacobians[1], stack.jacobians[2];
    rates << stack.rates[0], stack.rates[1], stack.rates[2];
    const Eigen::MatrixXd weight = test::symmetricPositiveDefinite(n, rng);

    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + rows, n + rows);
    kkt.topLeftCorner(n, n) = weight;
    kkt.topRightCorner(n, rows) = stacked.transpose();
    kkt.bottomLeftCorner(rows, n) = stacked;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + rows);
    rhs.tail(rows) = rates;
    const Eigen::VectorXd expected = kkt.partialPivLu().solve(rhs).head(n);

    TypeParam solver;
    solver.reserve(n, 5, 3);
    const Eigen::VectorXd& actual = solver.solve(stack.levels(), 0.0, &weight);
    EXPECT_LE((actual - expected).norm(), 1e-8 * std::max(1.0, expected.norm())) << "seed " << seed;
    EXPECT_LE((stacked * actual - rates).norm(), 1e-9);
    // Unweighted, the minimiser differs: the weight is really used.
    EXPECT_GT((solver.solve(stack.levels(), 0.0) - expected).norm(), 1e-3);
  }
}

// When the bottom level takes every remaining degree of freedom, the result is the
// constrained least squares min ‖J₂q̇ − ė₂‖ s.t. J₁q̇ = ė₁, whatever the weight.
TYPED_TEST(SolverEquations, ConflictingBottomLevelIsTheConstrainedLeastSquares) {
  for (unsigned seed = 0; seed < 30; ++seed) {
    std::mt19937 rng(seed + 3000);
    const int n = 10;
    SampleStack stack;
    stack.add(test::gaussianMatrix(4, n, rng), test::gaussianVector(4, rng));
    stack.add(test::gaussianMatrix(n, n, rng), test::gaussianVector(n, rng));
    const Eigen::MatrixXd& top = stack.jacobians[0];
    const Eigen::MatrixXd& bottom = stack.jacobians[1];
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + 4, n + 4);
    kkt.topLeftCorner(n, n) = bottom.transpose() * bottom;
    kkt.topRightCorner(n, 4) = top.transpose();
    kkt.bottomLeftCorner(4, n) = top;
    Eigen::VectorXd rhs(n + 4);
    rhs << bottom.transpose() * stack.rates[1], stack.rates[0];
    const Eigen::VectorXd expected = kkt.partialPivLu().solve(rhs).head(n);
    const Eigen::MatrixXd weight = test::symmetricPositiveDefinite(n, rng);

    TypeParam solver;
    solver.reserve(n, n, 2);
    for (const Eigen::MatrixXd* w : {static_cast<const Eigen::MatrixXd*>(nullptr), &weight}) {
      const Eigen::VectorXd& actual = solver.solve(stack.levels(), 0.0, w);
      EXPECT_LE((actual - expected).norm(), 1e-8 * std::max(1.0, expected.norm()))
          << "seed " << seed << (w ? " weighted" : "");
      EXPECT_GT(solver.report().residualNorm(1), 1e-3);
    }
  }
}

}  // namespace
}  // namespace sot::solver
