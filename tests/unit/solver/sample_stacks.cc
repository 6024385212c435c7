#include "sample_stacks.hh"

#include <Eigen/Cholesky>
#include <cmath>
#include <optional>

namespace sot::solver::test {

void SampleStack::add(Eigen::MatrixXd jacobian, Eigen::VectorXd rate) {
  dofCount = static_cast<int>(jacobian.cols());
  jacobians.push_back(std::move(jacobian));
  rates.push_back(std::move(rate));
}

std::vector<TaskLevel> SampleStack::levels() const { return levels(jacobians.size()); }

std::vector<TaskLevel> SampleStack::levels(std::size_t count) const {
  std::vector<TaskLevel> result;
  for (std::size_t i = 0; i < count; ++i) result.push_back(TaskLevel{jacobians[i], rates[i]});
  return result;
}

Eigen::MatrixXd gaussianMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
}

Eigen::VectorXd gaussianVector(Eigen::Index size, std::mt19937& rng) { return gaussianMatrix(size, 1, rng); }

Eigen::MatrixXd matrixOfRank(int rows, int cols, int rank, std::mt19937& rng) {
  if (rank == 0) return Eigen::MatrixXd::Zero(rows, cols);
  return gaussianMatrix(rows, rank, rng) * gaussianMatrix(rank, cols, rng);
}

Eigen::MatrixXd symmetricPositiveDefinite(int size, std::mt19937& rng) {
  const Eigen::MatrixXd factor = gaussianMatrix(size, size, rng);
  return factor * factor.transpose() / size + Eigen::MatrixXd::Identity(size, size);
}

SampleStack randomStack(int dofCount, int levelCount, std::mt19937& rng) {
  SampleStack stack;
  stack.dofCount = dofCount;
  std::uniform_int_distribution<int> rowsOf(1, dofCount);
  for (int i = 0; i < levelCount; ++i) {
    const int rows = rowsOf(rng);
    const int rank = std::uniform_int_distribution<int>(0, rows)(rng);
    stack.add(matrixOfRank(rows, dofCount, rank, rng), gaussianVector(rows, rng));
  }
  return stack;
}

namespace {

constexpr int kHrp2Dofs = 36;
constexpr int kWaist = 0;
constexpr int kRightLeg = 6;
constexpr int kLeftLeg = 12;
constexpr int kChest = 18;
constexpr int kHead = 20;
constexpr int kRightArm = 22;
constexpr int kLeftArm = 29;

// The joint that carries `dof` in HRP-2's tree (-1 for the root): the free flyer's six
// coordinates in a chain, the legs and the chest on the waist, the head and the arms on the chest.
int hrp2Parent(int dof) {
  switch (dof) {
    case kWaist: return -1;
    case kRightLeg:
    case kLeftLeg:
    case kChest: return kWaist + 5;
    case kHead:
    case kRightArm:
    case kLeftArm: return kChest + 1;
    default: return dof - 1;
  }
}

}  // namespace

bool isAncestor(const std::vector<int>& parent, int ancestor, int dof) {
  for (int joint = parent[dof]; joint >= 0; joint = parent[joint])
    if (joint == ancestor) return true;
  return false;
}

// U(i, j) != 0 only for i an ancestor of j: then A(i, j) != 0 only for i and j on one branch,
// and U is A's upper factor.
Eigen::MatrixXd treeInertia(const std::vector<int>& parent, std::mt19937& rng) {
  const auto size = static_cast<int>(parent.size());
  std::uniform_real_distribution<double> diagonal(1.0, 2.0);
  std::normal_distribution<double> normal(0.0, 1.0 / std::sqrt(size));
  Eigen::MatrixXd factor = Eigen::MatrixXd::Zero(size, size);
  for (int j = 0; j < size; ++j) {
    factor(j, j) = diagonal(rng);
    for (int i = 0; i < j; ++i)
      if (isAncestor(parent, i, j)) factor(i, j) = normal(rng);
  }
  return factor * factor.transpose();
}

std::vector<int> randomTree(int size, std::mt19937& rng) {
  std::vector<int> parent(size, -1);
  for (int j = 1; j < size; ++j) parent[j] = std::uniform_int_distribution<int>(-1, j - 1)(rng);
  return parent;
}

Eigen::MatrixXd randomTreeInertia(int size, std::mt19937& rng) { return treeInertia(randomTree(size, rng), rng); }

std::vector<int> hrp2Tree() {
  std::vector<int> parent(kHrp2Dofs);
  for (int j = 0; j < kHrp2Dofs; ++j) parent[j] = hrp2Parent(j);
  return parent;
}

Eigen::MatrixXd hrp2ShapedInertia(std::mt19937& rng) { return treeInertia(hrp2Tree(), rng); }

std::optional<Eigen::MatrixXd> denseUpperFactor(const Eigen::MatrixXd& A) {
  const Eigen::LLT<Eigen::MatrixXd> llt(A.reverse());
  if (llt.info() != Eigen::Success) return std::nullopt;
  Eigen::MatrixXd upper = llt.matrixL();
  upper.reverseInPlace();
  return upper;
}

Eigen::MatrixXd hrp2FootJacobian(bool right, std::mt19937& rng) {
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(6, kHrp2Dofs);
  jacobian.middleCols(kWaist, 6) = gaussianMatrix(6, 6, rng);
  jacobian.middleCols(right ? kRightLeg : kLeftLeg, 6) = gaussianMatrix(6, 6, rng);
  return jacobian;
}

Eigen::MatrixXd hrp2WristJacobian(bool right, std::mt19937& rng) {
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(6, kHrp2Dofs);
  jacobian.middleCols(kWaist, 6) = gaussianMatrix(6, 6, rng);
  jacobian.middleCols(kChest, 2) = gaussianMatrix(6, 2, rng);
  jacobian.middleCols(right ? kRightArm : kLeftArm, 7) = gaussianMatrix(6, 7, rng);
  return jacobian;
}

Eigen::MatrixXd hrp2ComJacobian(std::mt19937& rng) { return gaussianMatrix(3, kHrp2Dofs, rng); }

SampleStack hrp2WalkingStack(std::mt19937& rng) {
  SampleStack stack;
  stack.add(hrp2FootJacobian(true, rng), gaussianVector(6, rng));
  stack.add(hrp2FootJacobian(false, rng), gaussianVector(6, rng));
  stack.add(hrp2ComJacobian(rng), gaussianVector(3, rng));
  stack.add(Eigen::MatrixXd::Identity(kHrp2Dofs, kHrp2Dofs), gaussianVector(kHrp2Dofs, rng));
  return stack;
}

SampleStack hrp2InteractionStack(std::mt19937& rng) {
  SampleStack stack;
  stack.add(hrp2FootJacobian(true, rng), gaussianVector(6, rng));
  stack.add(hrp2FootJacobian(false, rng), gaussianVector(6, rng));
  stack.add(hrp2ComJacobian(rng), gaussianVector(3, rng));
  stack.add(hrp2WristJacobian(true, rng), gaussianVector(6, rng));
  stack.add(Eigen::MatrixXd::Identity(kHrp2Dofs, kHrp2Dofs), gaussianVector(kHrp2Dofs, rng));
  return stack;
}

}  // namespace sot::solver::test
