// TreeCholesky, from the leaves to the root, against Eigen's dense LLT of A in the reversed order
// (the factor with a positive diagonal is unique) and against UpperCholesky's envelope.
#include <sot/solver/tree_cholesky.hh>

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include <sot/solver/upper_cholesky.hh>

#include "sample_stacks.hh"

namespace sot::solver {
namespace {

using test::denseUpperFactor;
using test::isAncestor;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool onTree(const std::vector<int>& tree, int row, int column) {
  return row == column || isAncestor(tree, row, column);
}

// The same U as the dense factor and as UpperCholesky's, U Uᵀ = A, zero below the diagonal and
// off the tree; from A with NaN in every entry the factor must not read.
void expectFactorOf(const std::vector<int>& tree, const Eigen::MatrixXd& A) {
  const auto n = static_cast<int>(A.rows());
  Eigen::MatrixXd onlyTree = A;
  for (int row = 0; row < n; ++row)
    for (int column = 0; column < n; ++column)
      if (row > column || !onTree(tree, row, column)) onlyTree(row, column) = kNaN;
  TreeCholesky cholesky;
  cholesky.setTree(tree);
  ASSERT_EQ(cholesky.size(), n);
  Eigen::MatrixXd upper;
  ASSERT_TRUE(cholesky.compute(onlyTree, upper));
  const double scale = A.cwiseAbs().maxCoeff();
  const std::optional<Eigen::MatrixXd> dense = denseUpperFactor(A);
  ASSERT_TRUE(dense) << "the dense factor of a positive definite A";
  EXPECT_LE((upper - *dense).cwiseAbs().maxCoeff(), 1e-10 * std::sqrt(scale));
  EXPECT_LE((upper * upper.transpose() - A).cwiseAbs().maxCoeff(), 1e-12 * scale);
  UpperCholesky envelope;
  Eigen::MatrixXd envelopeFactor;
  ASSERT_TRUE(envelope.compute(A, envelopeFactor));
  EXPECT_LE((upper - envelopeFactor).cwiseAbs().maxCoeff(), 1e-12 * std::sqrt(scale));
  for (int row = 0; row < n; ++row) {
    for (int column = 0; column < n; ++column) {
      if (!onTree(tree, row, column)) {
        EXPECT_EQ(upper(row, column), 0) << row << ", " << column;
      }
    }
  }
}

TEST(TreeCholesky, IsTheDenseFactorOnHrp2sInertia) {
  std::mt19937 rng(3);
  for (int i = 0; i < 5; ++i) expectFactorOf(test::hrp2Tree(), test::treeInertia(test::hrp2Tree(), rng));
}

TEST(TreeCholesky, IsTheDenseFactorOnRandomTrees) {
  for (unsigned seed = 0; seed < 100; ++seed) {
    std::mt19937 rng(seed);
    const std::vector<int> tree = test::randomTree(std::uniform_int_distribution<int>(1, 40)(rng), rng);
    expectFactorOf(tree, test::treeInertia(tree, rng));
  }
}

// A chain is a dense matrix: every coordinate hangs from all those before it.
TEST(TreeCholesky, IsTheDenseFactorOfADenseMatrixOnAChain) {
  std::mt19937 rng(5);
  for (const int size : {1, 2, 7, 36}) {
    std::vector<int> chain(size);
    for (int k = 0; k < size; ++k) chain[k] = k - 1;
    expectFactorOf(chain, test::symmetricPositiveDefinite(size, rng));
  }
}

TEST(TreeCholesky, TakesTreesOfAnySizeInTurn) {
  std::mt19937 rng(7);
  TreeCholesky cholesky;
  Eigen::MatrixXd upper;
  for (const int size : {36, 5, 36, 40}) {
    const std::vector<int> tree = test::randomTree(size, rng);
    const Eigen::MatrixXd A = test::treeInertia(tree, rng);
    cholesky.setTree(tree);
    ASSERT_TRUE(cholesky.compute(A, upper));
    ASSERT_EQ(upper.rows(), size);
    const std::optional<Eigen::MatrixXd> dense = denseUpperFactor(A);
    ASSERT_TRUE(dense) << "the dense factor of a positive definite A";
    EXPECT_LE((upper - *dense).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(TreeCholesky, RefusesWhatIsNotPositiveDefinite) {
  std::mt19937 rng(11);
  TreeCholesky cholesky;
  cholesky.setTree(test::hrp2Tree());
  Eigen::MatrixXd upper;
  const Eigen::MatrixXd A = test::treeInertia(test::hrp2Tree(), rng);
  Eigen::MatrixXd indefinite = A;
  indefinite(20, 20) = -1;
  EXPECT_FALSE(cholesky.compute(indefinite, upper));
  EXPECT_FALSE(cholesky.compute(Eigen::MatrixXd::Zero(36, 36), upper));
  // (0, 35): the root and a hand; (6, 7): along a leg; (35, 35): a leaf's diagonal.
  for (const double bad : {kNaN, std::numeric_limits<double>::infinity()}) {
    for (const auto& [row, column] : {std::pair{0, 35}, std::pair{6, 7}, std::pair{35, 35}}) {
      Eigen::MatrixXd broken = A;
      broken(row, column) = bad;
      EXPECT_FALSE(cholesky.compute(broken, upper)) << "A(" << row << ", " << column << ") = " << bad;
    }
  }
  EXPECT_TRUE(cholesky.compute(A, upper)) << "a refusal leaves nothing behind";
  EXPECT_THROW(cholesky.compute(Eigen::MatrixXd::Identity(35, 35), upper), std::invalid_argument);
  EXPECT_THROW(cholesky.compute(Eigen::MatrixXd::Identity(36, 37), upper), std::invalid_argument);
}

TEST(TreeCholesky, RefusesATreeWhoseParentDoesNotComeFirst) {
  TreeCholesky cholesky;
  cholesky.setTree(std::vector<int>{-1, 0, 1});
  for (const std::vector<int>& bad : {std::vector<int>{-1, 1}, std::vector<int>{-1, 2, 0}, std::vector<int>{-2}}) {
    EXPECT_THROW(cholesky.setTree(bad), std::invalid_argument);
  }
  EXPECT_EQ(cholesky.size(), 3) << "a refused tree leaves the previous one";
}

}  // namespace
}  // namespace sot::solver
