#include <sot/solver/hierarchical_solver.hh>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "sample_stacks.hh"
#include <sot/solver/reference_solver.hh>

namespace sot::solver {
namespace {

using test::SampleStack;

struct Variant {
  double damping;
  bool weighted;
};

constexpr Variant kVariants[] = {{0.0, false}, {0.0, true}, {0.05, false}, {0.05, true}};

double agreementTolerance(const Eigen::VectorXd& velocity) { return 1e-8 * std::max(1.0, velocity.norm()); }

void expectSameAsReference(const SampleStack& stack, const Variant& variant, const Eigen::MatrixXd* weight) {
  const auto levels = stack.levels();
  HierarchicalSolver fast;
  ReferenceSolver reference;
  fast.reserve(stack.dofCount, 8, 2);
  reference.reserve(stack.dofCount, 8, 2);
  const Eigen::VectorXd& expected = reference.solve(levels, variant.damping, weight);
  const Eigen::VectorXd& actual = fast.solve(levels, variant.damping, weight);
  ASSERT_EQ(actual.size(), stack.dofCount);
  EXPECT_LE((actual - expected).norm(), agreementTolerance(expected))
      << "fast " << actual.transpose() << "\nreference " << expected.transpose();
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const int level = static_cast<int>(i);
    EXPECT_EQ(fast.report().rank(level), reference.report().rank(level)) << "level " << level;
  }
  if (!weight) return;
  // W by its upper factor U (W = U Uᵀ), with garbage below the diagonal, which must not be read.
  Eigen::MatrixXd factor = Eigen::LLT<Eigen::MatrixXd>(Eigen::MatrixXd(weight->reverse())).matrixL();
  factor.reverseInPlace();
  factor.triangularView<Eigen::StrictlyLower>().setConstant(1e6);
  HierarchicalSolver factored;
  factored.reserve(stack.dofCount, 8, 2);
  const Eigen::VectorXd& viaFactor = factored.solveFactored(levels, variant.damping, factor);
  EXPECT_LE((viaFactor - expected).norm(), agreementTolerance(expected))
      << "factored " << viaFactor.transpose() << "\nreference " << expected.transpose();
}

// expectSameAsReference for each variant, the weighted ones by a weight drawn for each.
void expectSameAsReferenceInEveryVariant(const SampleStack& stack, std::mt19937& rng) {
  for (const Variant& variant : kVariants) {
    SCOPED_TRACE(::testing::Message() << "damping " << variant.damping << " weighted " << variant.weighted);
    const Eigen::MatrixXd weight = test::symmetricPositiveDefinite(stack.dofCount, rng);
    expectSameAsReference(stack, variant, variant.weighted ? &weight : nullptr);
  }
}

TEST(HierarchicalSolver, AgreesWithReferenceOnRandomStacks) {
  int rankDeficientLevels = 0;
  for (unsigned seed = 0; seed < 200; ++seed) {
    std::mt19937 rng(seed);
    const int dofCount = std::uniform_int_distribution<int>(2, 20)(rng);
    const int levelCount = std::uniform_int_distribution<int>(1, 6)(rng);
    const SampleStack stack = test::randomStack(dofCount, levelCount, rng);
    const Eigen::MatrixXd weight = test::symmetricPositiveDefinite(dofCount, rng);
    for (const Variant& variant : kVariants) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " damping " << variant.damping << " weighted "
                                        << variant.weighted);
      expectSameAsReference(stack, variant, variant.weighted ? &weight : nullptr);
    }
    ReferenceSolver reference;
    reference.reserve(dofCount, dofCount, levelCount);
    reference.solve(stack.levels(), 0.0);
    for (int i = 0; i < levelCount; ++i)
      if (reference.report().rank(i) < stack.jacobians[i].rows()) ++rankDeficientLevels;
  }
  EXPECT_GT(rankDeficientLevels, 100) << "the sample must exercise rank-deficient levels";
}

// Weighted by a dense W and by one shaped like HRP-2's inertia, whose factor has the tree's zeros.
TEST(HierarchicalSolver, AgreesWithReferenceOnHrp2Stacks) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed);
    const Eigen::MatrixXd denseWeight = test::symmetricPositiveDefinite(36, rng);
    const Eigen::MatrixXd inertia = test::hrp2ShapedInertia(rng);
    for (const SampleStack& stack : {test::hrp2InteractionStack(rng), test::hrp2WalkingStack(rng)})
      for (const Variant& variant : kVariants)
        for (const Eigen::MatrixXd* weight : {&denseWeight, &inertia}) {
          SCOPED_TRACE(::testing::Message() << "seed " << seed << " levels " << stack.jacobians.size() << " damping "
                                            << variant.damping << " weighted " << variant.weighted << " by the "
                                            << (weight == &inertia ? "inertia" : "dense W"));
          expectSameAsReference(stack, variant, variant.weighted ? weight : nullptr);
        }
  }
}

TEST(HierarchicalSolver, Hrp2StacksHaveTheExpectedRanks) {
  std::mt19937 rng(7);
  HierarchicalSolver solver;
  solver.reserve(36, 36, 5);
  solver.solve(test::hrp2InteractionStack(rng).levels(), 0.0);
  const int expected[] = {6, 6, 3, 6, 15};
  for (int level = 0; level < 5; ++level) EXPECT_EQ(solver.report().rank(level), expected[level]);
}

// A level with at least as many rows as free columns takes a shortcut when it has full rank
// there; rank-deficient, it must fall back to the general reduction. Levels after one that
// took every freedom get rank 0.
TEST(HierarchicalSolver, TallLevelsAgreeWithReferenceWhateverTheirRank) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed + 500);
    const int n = 10;
    for (const int tallRank : {2, 6, 8}) {
      SampleStack stack;
      stack.add(test::matrixOfRank(4, n, 4, rng), test::gaussianVector(4, rng));
      stack.add(test::matrixOfRank(8, n, tallRank, rng), test::gaussianVector(8, rng));
      stack.add(test::matrixOfRank(3, n, 3, rng), test::gaussianVector(3, rng));
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " tall rank " << tallRank);
      expectSameAsReferenceInEveryVariant(stack, rng);
      HierarchicalSolver solver;
      solver.reserve(n, 8, 3);
      solver.solve(stack.levels(), 0.0);
      EXPECT_EQ(solver.report().rank(1), std::min(tallRank, n - 4));
      EXPECT_EQ(solver.report().rank(2), tallRank >= n - 4 ? 0 : std::min(3, n - 4 - tallRank));
    }
  }
}

// A tall last level (the posture task's place): full column rank over the free columns, it takes
// the shortcut; rank-deficient there, the general reduction. Both against the reference, after a
// level that leaves it few or many free columns.
TEST(HierarchicalSolver, ATallLastLevelAgreesWithReferenceWhateverItsRank) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed + 700);
    const int n = 10;
    for (const int aboveRank : {1, 4, 8}) {
      for (const int tallRank : {2, 6, 9}) {
        SampleStack stack;
        stack.add(test::matrixOfRank(aboveRank, n, aboveRank, rng), test::gaussianVector(aboveRank, rng));
        stack.add(test::matrixOfRank(9, n, tallRank, rng), test::gaussianVector(9, rng));
        SCOPED_TRACE(::testing::Message() << "seed " << seed << " above " << aboveRank << " tall rank " << tallRank);
        expectSameAsReferenceInEveryVariant(stack, rng);
      }
    }
  }
}

// A joint-limit level: as many rows as the robot has joints, zero but for the joints near their
// limits. With fewer nonzero rows than free columns the tall shortcut is not even tried; with as
// many or more, it is. Either way the same velocity and ranks as the reference, first level or
// below another.
TEST(HierarchicalSolver, TallLevelsOfMostlyZeroRowsAgreeWithReference) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed + 900);
    const int n = 12;
    for (const int nonzeroRows : {0, 1, 3, 8, 12}) {
      for (const bool first : {true, false}) {
        Eigen::MatrixXd limits = Eigen::MatrixXd::Zero(n, n);
        Eigen::VectorXd limitRates = Eigen::VectorXd::Zero(n);
        for (int k = 0; k < nonzeroRows; ++k) {
          const int row = (k * 5 + static_cast<int>(seed)) % n;
          limits.row(row) = test::gaussianMatrix(1, n, rng);
          limitRates[row] = test::gaussianVector(1, rng)[0];
        }
        SampleStack stack;
        if (!first) stack.add(test::matrixOfRank(4, n, 4, rng), test::gaussianVector(4, rng));
        stack.add(limits, limitRates);
        stack.add(test::matrixOfRank(n, n, n, rng), test::gaussianVector(n, rng));
        SCOPED_TRACE(::testing::Message() << "seed " << seed << " nonzero rows " << nonzeroRows << " first " << first);
        expectSameAsReferenceInEveryVariant(stack, rng);
      }
    }
  }
}

// The last level, whose rows take the reflectors of the levels above only when it is not solved
// by the tall shortcut on the basis's free columns, which it is when they are few: mostly zero
// rows (too few nonzero ones to be tried, or just enough, full rank or not), and rows of the
// identity (a posture, whose J̃ keeps the zeros of the weight's factor), after levels that leave
// it few or many free columns.
TEST(HierarchicalSolver, ALastLevelOfSparseRowsAgreesWithReference) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed + 1100);
    const int n = 10;
    for (const int aboveRank : {2, 8}) {
      for (const int nonzeroRows : {0, 1, 3, 8}) {
        Eigen::MatrixXd last = Eigen::MatrixXd::Zero(n, n);
        for (int k = 0; k < nonzeroRows; ++k)
          last.row((k * 3 + static_cast<int>(seed)) % n) = test::gaussianMatrix(1, n, rng);
        SampleStack stack;
        stack.add(test::matrixOfRank(aboveRank, n, aboveRank, rng), test::gaussianVector(aboveRank, rng));
        stack.add(last, test::gaussianVector(n, rng));
        SCOPED_TRACE(::testing::Message()
                     << "seed " << seed << " above " << aboveRank << " nonzero rows " << nonzeroRows);
        expectSameAsReferenceInEveryVariant(stack, rng);
      }
      SampleStack posture;
      posture.add(test::matrixOfRank(aboveRank, n, aboveRank, rng), test::gaussianVector(aboveRank, rng));
      posture.add(Eigen::MatrixXd::Identity(n, n).bottomRows(n - 1), test::gaussianVector(n - 1, rng));
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " above " << aboveRank << " posture");
      expectSameAsReferenceInEveryVariant(posture, rng);
    }
  }
}

TEST(HierarchicalSolver, EmptyStackGivesZero) {
  HierarchicalSolver solver;
  solver.reserve(7, 3, 2);
  const Eigen::VectorXd& velocity = solver.solve({}, 0.1);
  ASSERT_EQ(velocity.size(), 7);
  EXPECT_TRUE(velocity.isZero(0.0));
  EXPECT_EQ(solver.report().levelCount(), 0);
}

TEST(HierarchicalSolver, StackLargerThanReservedStillSolves) {
  std::mt19937 rng(3);
  const SampleStack stack = test::hrp2InteractionStack(rng);
  HierarchicalSolver fast;
  fast.reserve(36, 2, 1);
  ReferenceSolver reference;
  reference.reserve(36, 2, 1);
  const Eigen::VectorXd& expected = reference.solve(stack.levels(), 0.01);
  EXPECT_LE((fast.solve(stack.levels(), 0.01) - expected).norm(), agreementTolerance(expected));
}

TEST(HierarchicalSolver, ReportGivesAchievedRatesAndResiduals) {
  std::mt19937 rng(11);
  const SampleStack stack = test::hrp2InteractionStack(rng);
  HierarchicalSolver solver;
  solver.reserve(36, 36, 5);
  const Eigen::VectorXd& velocity = solver.solve(stack.levels(), 0.0);
  const SolveReport& report = solver.report();
  ASSERT_EQ(report.levelCount(), 5);
  for (int level = 0; level < 5; ++level) {
    const Eigen::VectorXd achieved = stack.jacobians[level] * velocity;
    EXPECT_TRUE(report.achievedRate(level).isApprox(achieved, 1e-12)) << "level " << level;
    EXPECT_NEAR(report.residualNorm(level), (stack.rates[level] - achieved).norm(), 1e-12);
  }
  // The four constraints above the posture are independent and fit in 36 DoF: all met.
  for (int level = 0; level < 4; ++level) EXPECT_LT(report.residualNorm(level), 1e-9);
  EXPECT_GT(report.residualNorm(4), 1e-3);
}

TEST(HierarchicalSolver, WithoutRatesTheReportHasTheRanksOnly) {
  std::mt19937 rng(11);
  const SampleStack stack = test::hrp2InteractionStack(rng);
  HierarchicalSolver withRates;
  HierarchicalSolver withoutRates;
  withRates.reserve(36, 36, 5);
  withoutRates.reserve(36, 36, 5);
  withoutRates.setReportsRates(false);
  const Eigen::VectorXd expected = withRates.solve(stack.levels(), 0.01);
  const Eigen::VectorXd& velocity = withoutRates.solve(stack.levels(), 0.01);
  EXPECT_EQ(velocity, expected);
  const SolveReport& report = withoutRates.report();
  ASSERT_EQ(report.levelCount(), 5);
  for (int level = 0; level < 5; ++level) {
    EXPECT_EQ(report.rank(level), withRates.report().rank(level)) << "level " << level;
    EXPECT_TRUE(report.achievedRate(level).array().isNaN().all()) << "level " << level;
    EXPECT_TRUE(std::isnan(report.residualNorm(level))) << "level " << level;
  }
  withoutRates.setReportsRates(true);
  withoutRates.solve(stack.levels(), 0.01);
  EXPECT_NEAR(withoutRates.report().residualNorm(4), withRates.report().residualNorm(4), 1e-12);
}

// Adding a lower level must leave every feasible higher level exactly as it was.
template <typename Solver> void expectLowerLevelsDoNotDisturbHigherOnes(double damping, bool weighted) {
  for (unsigned seed = 0; seed < 30; ++seed) {
    std::mt19937 rng(seed + 100);
    const int dofCount = 12;
    SampleStack stack;
    stack.add(test::matrixOfRank(3, dofCount, 3, rng), test::gaussianVector(3, rng));
    stack.add(test::matrixOfRank(4, dofCount, 2, rng), test::gaussianVector(4, rng));
    stack.add(test::matrixOfRank(8, dofCount, 8, rng), test::gaussianVector(8, rng));
    stack.add(test::matrixOfRank(12, dofCount, 12, rng), test::gaussianVector(12, rng));
    const Eigen::MatrixXd weight = test::symmetricPositiveDefinite(dofCount, rng);
    Solver solver;
    solver.reserve(dofCount, 12, 4);
    Eigen::VectorXd previous = Eigen::VectorXd::Zero(dofCount);
    for (std::size_t count = 1; count <= stack.jacobians.size(); ++count) {
      const Eigen::VectorXd velocity = solver.solve(stack.levels(count), damping, weighted ? &weight : nullptr);
      for (std::size_t higher = 0; higher + 1 < count; ++higher)
        EXPECT_LE((stack.jacobians[higher] * (velocity - previous)).norm(), 1e-9)
            << "seed " << seed << ": level " << count - 1 << " moved level " << higher;
      previous = velocity;
    }
  }
}

TEST(HierarchicalSolver, LowerLevelsDoNotDisturbHigherOnes) {
  for (const Variant& variant : kVariants)
    expectLowerLevelsDoNotDisturbHigherOnes<HierarchicalSolver>(variant.damping, variant.weighted);
}

TEST(ReferenceSolver, LowerLevelsDoNotDisturbHigherOnes) {
  for (const Variant& variant : kVariants)
    expectLowerLevelsDoNotDisturbHigherOnes<ReferenceSolver>(variant.damping, variant.weighted);
}

}  // namespace
}  // namespace sot::solver
