#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <random>

#include "allocation_counter.hh"
#include "sample_stacks.hh"
#include <sot/solver/hierarchical_solver.hh>
#include <sot/solver/reference_solver.hh>

namespace sot::solver {
namespace {

// Under the sanitizers the counter sees operator new only, not Eigen's mallocs.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCountsMalloc = false;
#else
constexpr bool kCountsMalloc = true;
#endif

TEST(SolverAllocation, CounterSeesAllocations) {
  if (!kCountsMalloc) GTEST_SKIP() << "the sanitizers own malloc";
  const sot::test::AllocationScope scope;
  const Eigen::VectorXd vector = Eigen::VectorXd::Zero(100);
  const auto* number = new int(3);
  EXPECT_GE(scope.allocations(), 2) << vector.size() << *number;
  delete number;
}

// The reference solver sizes each level's matrices in the first solve that meets the level:
// proof that allocations made inside the solver library are seen.
TEST(SolverAllocation, CounterSeesTheLibrarysAllocations) {
  if (!kCountsMalloc) GTEST_SKIP() << "the sanitizers own malloc";
  std::mt19937 rng(1);
  const test::SampleStack stack = test::hrp2WalkingStack(rng);
  const auto levels = stack.levels();
  ReferenceSolver solver;
  solver.reserve(36, 36, 4);
  const sot::test::AllocationScope scope;
  solver.solve(levels, 0.0);
  EXPECT_GT(scope.allocations(), 4);
}

TEST(SolverAllocation, ReservedSolveAllocatesNothing) {
  std::mt19937 rng(1);
  const test::SampleStack interaction = test::hrp2InteractionStack(rng);
  const test::SampleStack walking = test::hrp2WalkingStack(rng);
  const auto interactionLevels = interaction.levels();
  const auto walkingLevels = walking.levels();
  const Eigen::MatrixXd weight = test::symmetricPositiveDefinite(36, rng);
  HierarchicalSolver solver;
  solver.reserve(36, 36, 5);
  for (const double damping : {0.0, 1e-3}) {
    for (const Eigen::MatrixXd* w : {static_cast<const Eigen::MatrixXd*>(nullptr), &weight}) {
      for (const auto* levels : {&interactionLevels, &walkingLevels}) {
        const sot::test::AllocationScope scope;
        const Eigen::VectorXd& velocity = solver.solve(*levels, damping, w);
        const long allocations = scope.allocations();
        EXPECT_EQ(allocations, 0) << "damping " << damping << (w ? " weighted" : "");
        EXPECT_TRUE(velocity.allFinite());
      }
    }
  }
  // W given by its upper factor (what the SOT's weightCholesky passes), dense or with the zeros
  // of HRP-2's tree (whose profile the solve finds each time).
  const auto upperFactor = [](const Eigen::MatrixXd& w) {
    Eigen::MatrixXd factor = Eigen::LLT<Eigen::MatrixXd>(Eigen::MatrixXd(w.reverse())).matrixL();
    factor.reverseInPlace();
    return factor;
  };
  const Eigen::MatrixXd denseFactor = upperFactor(weight);
  const Eigen::MatrixXd inertiaFactor = upperFactor(test::hrp2ShapedInertia(rng));
  for (const Eigen::MatrixXd* factor : {&denseFactor, &inertiaFactor}) {
    for (const auto* levels : {&interactionLevels, &walkingLevels}) {
      const sot::test::AllocationScope scope;
      const Eigen::VectorXd& velocity = solver.solveFactored(*levels, 1e-3, *factor);
      EXPECT_EQ(scope.allocations(), 0) << (factor == &inertiaFactor ? "factored inertia" : "factored");
      EXPECT_TRUE(velocity.allFinite());
    }
  }
}

// Once a first solve has sized its levels for the stack's shape, eq. 8-9 run with no heap
// allocation, whatever the damping and the weight.
TEST(SolverAllocation, ReferenceSolverAllocatesNothingOnceItHasSeenTheStack) {
  std::mt19937 rng(1);
  const test::SampleStack interaction = test::hrp2InteractionStack(rng);
  const test::SampleStack walking = test::hrp2WalkingStack(rng);
  const Eigen::MatrixXd weight = test::symmetricPositiveDefinite(36, rng);
  for (const test::SampleStack* stack : {&interaction, &walking}) {
    const auto levels = stack->levels();
    ReferenceSolver solver;
    solver.reserve(36, 36, static_cast<int>(levels.size()));
    solver.solve(levels, 0.0);
    for (const double damping : {0.0, 1e-3}) {
      for (const Eigen::MatrixXd* w : {static_cast<const Eigen::MatrixXd*>(nullptr), &weight}) {
        const sot::test::AllocationScope scope;
        const Eigen::VectorXd& velocity = solver.solve(levels, damping, w);
        const long allocations = scope.allocations();
        EXPECT_EQ(allocations, 0) << stack->jacobians.size() << " levels, damping " << damping
                                  << (w ? " weighted" : "");
        EXPECT_TRUE(velocity.allFinite());
      }
    }
  }
}

}  // namespace
}  // namespace sot::solver
