#include <sot/solver/solver_input_error.hh>

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include <sot/solver/hierarchical_solver.hh>
#include <sot/solver/reference_solver.hh>

namespace sot::solver {
namespace {

using Reason = SolverInputError::Reason;

template <typename Solver> class SolverInput : public ::testing::Test {
 protected:
  SolverInput() {
    solver.reserve(36, 6, 3);
    for (int i = 0; i < 3; ++i) {
      jacobians.push_back(Eigen::MatrixXd::Random(6, 36));
      rates.push_back(Eigen::VectorXd::Random(6));
    }
    jacobians[2] = Eigen::MatrixXd::Random(6, 35);
  }

  std::vector<TaskLevel> levels() const {
    std::vector<TaskLevel> result;
    for (int i = 0; i < 3; ++i) result.push_back(TaskLevel{jacobians[i], rates[i]});
    return result;
  }

  // Solves, expects a SolverInputError and returns it.
  SolverInputError expectError(double damping = 0.0, const Eigen::MatrixXd* weight = nullptr) {
    try {
      solver.solve(levels(), damping, weight);
    } catch (const SolverInputError& error) {
      return error;
    }
    ADD_FAILURE() << "no SolverInputError";
    return SolverInputError(Reason::WrongSize, -2, "none");
  }

  void makeValid() { jacobians[2] = Eigen::MatrixXd::Random(6, 36); }

  Solver solver;
  std::vector<Eigen::MatrixXd> jacobians;
  std::vector<Eigen::VectorXd> rates;
};

using Solvers = ::testing::Types<ReferenceSolver, HierarchicalSolver>;
TYPED_TEST_SUITE(SolverInput, Solvers);

TYPED_TEST(SolverInput, JacobianOfTheWrongWidthNamesLevelAndBothSizes) {
  const SolverInputError error = this->expectError();
  EXPECT_EQ(error.reason(), Reason::WrongSize);
  EXPECT_EQ(error.level(), 2);
  const std::string message = error.what();
  EXPECT_NE(message.find("level 2"), std::string::npos) << message;
  EXPECT_NE(message.find("6x35"), std::string::npos) << message;
  EXPECT_NE(message.find("6x36"), std::string::npos) << message;
}

TYPED_TEST(SolverInput, RateOfTheWrongSizeNamesLevelAndBothSizes) {
  this->makeValid();
  this->rates[1] = Eigen::VectorXd::Random(5);
  const SolverInputError error = this->expectError();
  EXPECT_EQ(error.reason(), Reason::WrongSize);
  EXPECT_EQ(error.level(), 1);
  const std::string message = error.what();
  EXPECT_NE(message.find("level 1"), std::string::npos) << message;
  EXPECT_NE(message.find("5 entries"), std::string::npos) << message;
  EXPECT_NE(message.find("6 rows"), std::string::npos) << message;
}

TYPED_TEST(SolverInput, NonFiniteValuesNameTheLevel) {
  this->makeValid();
  this->jacobians[1](3, 7) = std::numeric_limits<double>::quiet_NaN();
  SolverInputError error = this->expectError();
  EXPECT_EQ(error.reason(), Reason::NotFinite);
  EXPECT_EQ(error.level(), 1);
  EXPECT_NE(std::string(error.what()).find("level 1: Jacobian"), std::string::npos);

  this->jacobians[1](3, 7) = 0;
  this->rates[2](0) = std::numeric_limits<double>::infinity();
  error = this->expectError();
  EXPECT_EQ(error.reason(), Reason::NotFinite);
  EXPECT_EQ(error.level(), 2);
  EXPECT_NE(std::string(error.what()).find("level 2: desired rate"), std::string::npos);
}

TYPED_TEST(SolverInput, BadWeightIsRefused) {
  this->makeValid();
  const Eigen::MatrixXd small = Eigen::MatrixXd::Identity(35, 35);
  SolverInputError error = this->expectError(0.0, &small);
  EXPECT_EQ(error.reason(), Reason::WrongSize);
  EXPECT_EQ(error.level(), -1);
  EXPECT_NE(std::string(error.what()).find("35x35"), std::string::npos) << error.what();
  EXPECT_NE(std::string(error.what()).find("36x36"), std::string::npos) << error.what();

  Eigen::MatrixXd notSymmetric = Eigen::MatrixXd::Identity(36, 36);
  notSymmetric(0, 1) = 0.5;
  error = this->expectError(0.0, &notSymmetric);
  EXPECT_EQ(error.reason(), Reason::NotPositiveDefinite);
  EXPECT_NE(std::string(error.what()).find("symmetric"), std::string::npos) << error.what();

  Eigen::MatrixXd indefinite = Eigen::MatrixXd::Identity(36, 36);
  indefinite(20, 20) = -1;
  error = this->expectError(0.0, &indefinite);
  EXPECT_EQ(error.reason(), Reason::NotPositiveDefinite);
  EXPECT_NE(std::string(error.what()).find("positive definite"), std::string::npos);

  Eigen::MatrixXd withNan = Eigen::MatrixXd::Identity(36, 36);
  withNan(4, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(this->expectError(0.0, &withNan).reason(), Reason::NotFinite);
}

TYPED_TEST(SolverInput, BadDampingIsRefused) {
  this->makeValid();
  EXPECT_EQ(this->expectError(-0.1).reason(), Reason::NegativeDamping);
  EXPECT_EQ(this->expectError(std::numeric_limits<double>::quiet_NaN()).reason(), Reason::NotFinite);
}

TYPED_TEST(SolverInput, ErrorLeavesThePreviousResult) {
  this->makeValid();
  const Eigen::VectorXd before = this->solver.solve(this->levels(), 0.01);
  this->rates[0](2) = std::numeric_limits<double>::quiet_NaN();
  this->expectError(0.01);
  EXPECT_EQ(this->solver.velocity(), before);
  EXPECT_EQ(this->solver.report().levelCount(), 3);
}

}  // namespace
}  // namespace sot::solver
