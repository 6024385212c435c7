// UpperCholesky, computed within A's envelope, against Eigen's dense LLT of A in the reversed
// order (the Cholesky factor with a positive diagonal is unique, so both must give the same U).
#include <sot/solver/upper_cholesky.hh>

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "sample_stacks.hh"

namespace sot::solver {
namespace {

using test::denseUpperFactor;

// The same U as the dense factor, U Uᵀ = A, zeros below the diagonal; A's lower triangle unread.
void expectFactorOf(const Eigen::MatrixXd& A) {
  Eigen::MatrixXd onlyUpper = A;
  onlyUpper.triangularView<Eigen::StrictlyLower>().setConstant(std::numeric_limits<double>::quiet_NaN());
  UpperCholesky cholesky;
  Eigen::MatrixXd upper;
  ASSERT_TRUE(cholesky.compute(onlyUpper, upper));
  const double scale = A.cwiseAbs().maxCoeff();
  const std::optional<Eigen::MatrixXd> dense = denseUpperFactor(A);
  ASSERT_TRUE(dense) << "the dense factor of a positive definite A";
  EXPECT_LE((upper - *dense).cwiseAbs().maxCoeff(), 1e-10 * std::sqrt(scale));
  EXPECT_LE((upper * upper.transpose() - A).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_TRUE(upper.triangularView<Eigen::StrictlyLower>().toDenseMatrix().isZero(0));
}

TEST(UpperCholesky, IsTheDenseFactorOnHrp2sInertia) {
  std::mt19937 rng(3);
  for (int i = 0; i < 5; ++i) expectFactorOf(test::hrp2ShapedInertia(rng));
}

TEST(UpperCholesky, IsTheDenseFactorOnRandomTrees) {
  for (unsigned seed = 0; seed < 100; ++seed) {
    std::mt19937 rng(seed);
    expectFactorOf(test::randomTreeInertia(std::uniform_int_distribution<int>(1, 40)(rng), rng));
  }
}

TEST(UpperCholesky, IsTheDenseFactorOnADenseMatrix) {
  std::mt19937 rng(5);
  for (const int size : {1, 2, 7, 36, 50}) expectFactorOf(test::symmetricPositiveDefinite(size, rng));
}

// A matrix of one size, then of another, with the same object: the envelope is found again.
TEST(UpperCholesky, TakesMatricesOfAnySizeInTurn) {
  std::mt19937 rng(7);
  UpperCholesky cholesky;
  Eigen::MatrixXd upper;
  for (const int size : {36, 5, 36, 40}) {
    const Eigen::MatrixXd A = test::randomTreeInertia(size, rng);
    ASSERT_TRUE(cholesky.compute(A, upper));
    const std::optional<Eigen::MatrixXd> dense = denseUpperFactor(A);
    ASSERT_TRUE(dense) << "the dense factor of a positive definite A";
    EXPECT_LE((upper - *dense).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(UpperCholesky, RefusesWhatIsNotPositiveDefinite) {
  std::mt19937 rng(11);
  UpperCholesky cholesky;
  Eigen::MatrixXd upper;
  const Eigen::MatrixXd A = test::hrp2ShapedInertia(rng);
  Eigen::MatrixXd indefinite = A;
  indefinite(20, 20) = -1;
  EXPECT_FALSE(cholesky.compute(indefinite, upper));
  Eigen::MatrixXd singular = Eigen::MatrixXd::Zero(36, 36);
  EXPECT_FALSE(cholesky.compute(singular, upper));
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (const auto& [row, column] : {std::pair{0, 35}, std::pair{6, 7}, std::pair{35, 35}}) {
      Eigen::MatrixXd broken = A;
      broken(row, column) = bad;
      EXPECT_FALSE(cholesky.compute(broken, upper)) << "A(" << row << ", " << column << ") = " << bad;
    }
  }
  EXPECT_TRUE(cholesky.compute(A, upper)) << "a refusal leaves nothing behind";
}

}  // namespace
}  // namespace sot::solver
