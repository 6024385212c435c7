#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include <sot/solver/hierarchical_solver.hh>
#include <sot/solver/reference_solver.hh>

// A planar two-link arm (unit links) near full stretch, its hand asked to go further out:
// the undamped inverse blows up as the elbow straightens, the damped one stays bounded by
// ‖ė‖ / (2λ), the largest gain σ / (σ² + λ²) can reach.

namespace sot::solver {
namespace {

Eigen::MatrixXd handJacobian(double shoulder, double elbow) {
  Eigen::MatrixXd jacobian(2, 2);
  jacobian << -std::sin(shoulder) - std::sin(shoulder + elbow), -std::sin(shoulder + elbow),
      std::cos(shoulder) + std::cos(shoulder + elbow), std::cos(shoulder + elbow);
  return jacobian;
}

template <typename Solver> class SolverDamping : public ::testing::Test {};

using Solvers = ::testing::Types<ReferenceSolver, HierarchicalSolver>;
TYPED_TEST_SUITE(SolverDamping, Solvers);

// With the shoulder at 0 the arm lies along x: "further out" is +x.
const Eigen::Vector2d kOutward(1.0, 0.0);
const Eigen::Vector2d kOutwardAndSideways(1.0, 0.5);

TYPED_TEST(SolverDamping, StretchedArmStaysBoundedWhenDamped) {
  const double damping = 0.1;
  TypeParam solver;
  solver.reserve(2, 2, 1);
  for (const double elbow : {0.0, 1e-12, 1e-9, 1e-6, 1e-3, 0.1}) {
    const Eigen::MatrixXd jacobian = handJacobian(0.0, elbow);
    for (const Eigen::Vector2d& rate : {kOutward, kOutwardAndSideways}) {
      const Eigen::VectorXd desired = rate;
      const TaskLevel levels[] = {{jacobian, desired}};
      const Eigen::VectorXd velocity = solver.solve(levels, damping);
      EXPECT_TRUE(velocity.allFinite());
      EXPECT_LE(velocity.norm(), desired.norm() / (2 * damping) + 1e-12) << "elbow " << elbow;
    }
  }
}

TYPED_TEST(SolverDamping, UndampedArmNearStretchIsHugeAndExactlyStretchedLosesARank) {
  TypeParam solver;
  solver.reserve(2, 2, 1);
  const Eigen::VectorXd desired = kOutwardAndSideways;
  const Eigen::MatrixXd nearlyStretched = handJacobian(0.0, 1e-6);
  const TaskLevel near[] = {{nearlyStretched, desired}};
  EXPECT_GT(solver.solve(near, 0.0).norm(), 1e5);
  EXPECT_EQ(solver.report().rank(0), 2);

  const Eigen::MatrixXd stretched = handJacobian(0.0, 0.0);
  const TaskLevel singular[] = {{stretched, desired}};
  const Eigen::VectorXd& velocity = solver.solve(singular, 0.0);
  EXPECT_EQ(solver.report().rank(0), 1);
  // Only the sideways part is reachable; it is met exactly by the least-norm motion.
  EXPECT_NEAR((stretched * velocity)(1), desired(1), 1e-12);
  EXPECT_LT(velocity.norm(), 1.0);
}

// Conflicting levels: a lower 2-row task fights the singular upper one; still bounded.
TYPED_TEST(SolverDamping, ConflictingLevelsStayBoundedWhenDamped) {
  const double damping = 0.05;
  TypeParam solver;
  solver.reserve(2, 2, 2);
  const Eigen::MatrixXd jacobian = handJacobian(0.0, 1e-7);
  const Eigen::VectorXd desired = kOutward;
  const Eigen::MatrixXd posture = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd postureRate = Eigen::Vector2d(3.0, -3.0);
  const TaskLevel levels[] = {{jacobian, desired}, {posture, postureRate}};
  const Eigen::VectorXd velocity = solver.solve(levels, damping);
  // Level 1 adds at most ‖residual‖ / (2λ), with its residual ≤ ‖ė₁‖ + ‖J₁‖‖q̇ after level 0‖.
  const double afterFirst = desired.norm() / (2 * damping);
  const double bound = afterFirst + (postureRate.norm() + afterFirst) / (2 * damping);
  EXPECT_TRUE(velocity.allFinite());
  EXPECT_LE(velocity.norm(), bound);
}

}  // namespace
}  // namespace sot::solver
