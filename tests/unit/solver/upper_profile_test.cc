#include <sot/solver/upper_profile.hh>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <limits>
#include <random>
#include <vector>

#include "sample_stacks.hh"
#include <sot/solver/upper_cholesky.hh>

namespace sot::solver {
namespace {

constexpr double kRelativeTolerance = 1e-12;

Eigen::MatrixXd upperFactor(const Eigen::MatrixXd& A) {
  UpperCholesky cholesky;
  Eigen::MatrixXd upper;
  EXPECT_TRUE(cholesky.compute(A, upper));
  return upper;
}

// The profile's solves against Eigen's dense triangular ones, on `rows` (with its zeros) and on
// a dense right-hand side; garbage below the diagonal must not be read.
void expectSameAsDense(Eigen::MatrixXd upper, const Eigen::MatrixXd& rows, std::mt19937& rng) {
  upper.triangularView<Eigen::StrictlyLower>().setConstant(std::numeric_limits<double>::quiet_NaN());
  UpperProfile profile;
  profile.find(upper);
  const auto lowerTriangularFactor = upper.triangularView<Eigen::Upper>().transpose();
  for (const Eigen::MatrixXd& b : {rows, test::gaussianMatrix(rows.rows(), rows.cols(), rng)}) {
    Eigen::MatrixXd expected = b;
    lowerTriangularFactor.solveInPlace<Eigen::OnTheRight>(expected);
    Eigen::MatrixXd actual = b;
    profile.solveTransposedOnTheRight(upper, actual);
    EXPECT_LE((actual - expected).norm(), kRelativeTolerance * expected.norm());
  }
  const Eigen::VectorXd b = test::gaussianVector(upper.rows(), rng);
  Eigen::VectorXd expected = b;
  lowerTriangularFactor.solveInPlace(expected);
  Eigen::VectorXd actual = b;
  profile.solveTransposed(upper, actual);
  EXPECT_LE((actual - expected).norm(), kRelativeTolerance * expected.norm());
}

// Every level of the interaction stack one under the other, as the weighted solver loads them.
Eigen::MatrixXd stackedJacobians(const test::SampleStack& stack) {
  Eigen::Index rows = 0;
  for (const Eigen::MatrixXd& jacobian : stack.jacobians) rows += jacobian.rows();
  Eigen::MatrixXd stacked(rows, stack.dofCount);
  Eigen::Index row = 0;
  for (const Eigen::MatrixXd& jacobian : stack.jacobians) {
    stacked.middleRows(row, jacobian.rows()) = jacobian;
    row += jacobian.rows();
  }
  return stacked;
}

// The sample the tests below rely on: symmetric positive definite, zero exactly between joints
// on different branches of HRP-2's tree (waist 0-5, right leg 6-11, left leg 12-17, chest 18-19,
// head 20-21, right arm 22-28, left arm 29-35), nonzero along a branch.
TEST(SampleStacks, Hrp2ShapedInertiaIsZeroAcrossTheTreesBranches) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd A = test::hrp2ShapedInertia(rng);
  ASSERT_EQ(A.rows(), 36);
  EXPECT_LE((A - A.transpose()).norm(), 1e-12 * A.norm());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(A).info(), Eigen::Success);
  const auto branch = [](int dof) {
    return dof < 6 ? 0 : dof < 12 ? 1 : dof < 18 ? 2 : dof < 20 ? 3 : dof < 22 ? 4 : dof < 29 ? 5 : 6;
  };
  // Whether i carries j or j carries i: same branch, or one of them on the waist, or the chest
  // carrying the head or an arm.
  const auto related = [&](int i, int j) {
    const int a = branch(i), b = branch(j);
    return a == b || a == 0 || b == 0 || (a == 3 && b >= 4) || (b == 3 && a >= 4);
  };
  for (int i = 0; i < 36; ++i) {
    for (int j = 0; j < 36; ++j) {
      if (related(i, j)) {
        EXPECT_NE(A(i, j), 0.0) << i << ", " << j;
      } else {
        EXPECT_EQ(A(i, j), 0.0) << i << ", " << j;
      }
    }
  }
}

// HRP-2's joints are in depth-first order: row i of U is nonzero on i and its descendants,
// contiguous, 301 entries above the diagonal out of 630; a waist row runs to the last arm joint.
TEST(UpperProfile, FollowsHrp2sTree) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd upper = upperFactor(test::hrp2ShapedInertia(rng));
  UpperProfile profile;
  profile.find(upper);
  EXPECT_EQ(profile.offDiagonalCount(), 301);
  EXPECT_EQ(profile.lastColumn(0), 35);   // the free flyer carries everything
  EXPECT_EQ(profile.lastColumn(6), 11);   // the right hip: the right leg
  EXPECT_EQ(profile.lastColumn(18), 35);  // the chest: head and arms
  EXPECT_EQ(profile.lastColumn(20), 21);  // the head
  EXPECT_EQ(profile.lastColumn(35), 35);  // the left wrist: nothing after it
  expectSameAsDense(upper, stackedJacobians(test::hrp2InteractionStack(rng)), rng);
}

TEST(UpperProfile, IsExactOnRandomTrees) {
  for (unsigned seed = 0; seed < 50; ++seed) {
    std::mt19937 rng(seed);
    const int size = std::uniform_int_distribution<int>(1, 40)(rng);
    const int rows = std::uniform_int_distribution<int>(1, 30)(rng);
    Eigen::MatrixXd b = test::gaussianMatrix(rows, size, rng);
    b.rightCols(size / 2).topRows(rows / 2).setZero();  // trailing zeros in some rows only
    expectSameAsDense(upperFactor(test::randomTreeInertia(size, rng)), b, rng);
  }
}

// Without a tree's zeros the profile is the whole triangle, and the solves the dense ones.
TEST(UpperProfile, IsExactOnADenseFactor) {
  std::mt19937 rng(5);
  const Eigen::MatrixXd upper = upperFactor(test::symmetricPositiveDefinite(36, rng));
  UpperProfile profile;
  profile.find(upper);
  EXPECT_EQ(profile.offDiagonalCount(), 36 * 35 / 2);
  expectSameAsDense(upper, stackedJacobians(test::hrp2InteractionStack(rng)), rng);
}

}  // namespace
}  // namespace sot::solver
