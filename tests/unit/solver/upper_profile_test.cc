#include <sot/solver/upper_profile.hh>

#include <gtest/gtest.h>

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

// A U Uᵀ whose U has a zero wherever i is not an ancestor of j in a random tree over the joints
// (parent(j) < j, children in no particular order, so a row's descendants need not be contiguous).
Eigen::MatrixXd randomTreeInertia(int size, std::mt19937& rng) {
  std::vector<int> parent(size, -1);
  for (int j = 1; j < size; ++j) parent[j] = std::uniform_int_distribution<int>(-1, j - 1)(rng);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd factor = Eigen::MatrixXd::Zero(size, size);
  for (int j = 0; j < size; ++j) {
    factor(j, j) = 1 + std::abs(normal(rng));
    for (int ancestor = parent[j]; ancestor >= 0; ancestor = parent[ancestor]) factor(ancestor, j) = normal(rng);
  }
  return factor * factor.transpose();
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
    expectSameAsDense(upperFactor(randomTreeInertia(size, rng)), b, rng);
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
