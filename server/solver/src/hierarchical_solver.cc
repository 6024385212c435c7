#include "sot/solver/hierarchical_solver.hh"

#include <Eigen/Householder>
#include <algorithm>
#include <cmath>

#include "damped_least_squares.hh"
#include "weighted_stack.hh"

namespace sot::solver {

struct HierarchicalSolver::Workspace {
  WeightedStack stack;
  DampedLeastSquares leastSquares;
  // Column c holds the essential part of the c-th reflector (rows c+1..n-1); the product of
  // the reflectors is the orthonormal basis whose trailing columns span Z_i.
  Eigen::MatrixXd reflectors;
  Eigen::VectorXd reflectorCoefficients;
  Eigen::VectorXd coordinates;  // u in the basis of the reflectors
  Eigen::VectorXd residual;
  Eigen::VectorXd householderWorkspace;
  Eigen::VectorXd velocity;
  SolveReport report;
  int maxRowsPerLevel = 0;
  int maxLevels = 0;

  void reserve(int dofCount, int rowsPerLevel, int levels);
  void ensureCapacity(std::span<const TaskLevel> levels);
  int reduceLevel(int level, int firstFreeColumn);
};

void HierarchicalSolver::Workspace::reserve(int dofCount, int rowsPerLevel, int levels) {
  maxRowsPerLevel = std::max(maxRowsPerLevel, rowsPerLevel);
  maxLevels = std::max(maxLevels, levels);
  stack.reserve(dofCount, maxRowsPerLevel, maxLevels);
  leastSquares.reserve(maxRowsPerLevel, dofCount);
  reflectors.resize(dofCount, dofCount);
  reflectorCoefficients.resize(dofCount);
  coordinates.resize(dofCount);
  residual.resize(maxRowsPerLevel);
  householderWorkspace.resize(std::max(dofCount, maxRowsPerLevel * maxLevels));
  velocity = Eigen::VectorXd::Zero(dofCount);
  report.reserve(maxRowsPerLevel, maxLevels);
}

void HierarchicalSolver::Workspace::ensureCapacity(std::span<const TaskLevel> levels) {
  Eigen::Index rows = 0;
  for (const TaskLevel& level : levels) rows = std::max(rows, level.jacobian.rows());
  if (rows > maxRowsPerLevel || static_cast<int>(levels.size()) > maxLevels)
    reserve(stack.dofCount(), static_cast<int>(rows), static_cast<int>(levels.size()));
}

// Row-pivoted Householder reduction of J̃_i Z_{i-1} (the columns from `firstFreeColumn` on):
// each pivot row is rotated onto one new column, the reflector is applied to every row
// below, and the reduction stops at the first pivot whose norm is at or under τ_i.
// Returns the rank; the level's rows then hold L (m × rank) in those new columns.
int HierarchicalSolver::Workspace::reduceLevel(int level, int firstFreeColumn) {
  Eigen::MatrixXd& jacobians = stack.jacobians();
  Eigen::VectorXd& rates = stack.rates();
  const int n = stack.dofCount();
  const int first = stack.rowOffset(level);
  const int rows = stack.rowCount(level);
  const int end = stack.totalRows();
  const double threshold = stack.rankThreshold(level);
  int rank = 0;
  while (rank < rows && firstFreeColumn + rank < n) {
    const int column = firstFreeColumn + rank;
    const int width = n - column;
    Eigen::Index pivot = 0;
    const double pivotNorm = std::sqrt(jacobians.block(first + rank, column, rows - rank, width)
                                           .rowwise()
                                           .squaredNorm()
                                           .maxCoeff(&pivot));
    if (pivotNorm <= threshold) break;
    const int pivotRow = first + rank;
    if (pivot != 0) {
      jacobians.row(pivotRow).swap(jacobians.row(pivotRow + pivot));
      std::swap(rates[pivotRow], rates[pivotRow + pivot]);
    }
    auto reflector = reflectors.col(column).tail(width);
    reflector = jacobians.row(pivotRow).tail(width).transpose();
    double beta = 0;
    reflector.makeHouseholderInPlace(reflectorCoefficients[column], beta);
    jacobians.row(pivotRow).tail(width).setZero();
    jacobians(pivotRow, column) = beta;
    if (pivotRow + 1 < end)
      jacobians.block(pivotRow + 1, column, end - pivotRow - 1, width)
          .applyHouseholderOnTheRight(reflector.tail(width - 1), reflectorCoefficients[column],
                                      householderWorkspace.data());
    ++rank;
  }
  return rank;
}

HierarchicalSolver::HierarchicalSolver() : workspace_(std::make_unique<Workspace>()) {}
HierarchicalSolver::~HierarchicalSolver() = default;
HierarchicalSolver::HierarchicalSolver(HierarchicalSolver&&) noexcept = default;
HierarchicalSolver& HierarchicalSolver::operator=(HierarchicalSolver&&) noexcept = default;

void HierarchicalSolver::reserve(int dofCount, int maxRowsPerLevel, int maxLevels) {
  workspace_->reserve(dofCount, maxRowsPerLevel, maxLevels);
}

int HierarchicalSolver::dofCount() const { return workspace_->stack.dofCount(); }
const Eigen::VectorXd& HierarchicalSolver::velocity() const { return workspace_->velocity; }
const SolveReport& HierarchicalSolver::report() const { return workspace_->report; }

const Eigen::VectorXd& HierarchicalSolver::solve(std::span<const TaskLevel> levels,
                                                 double damping,
                                                 const Eigen::MatrixXd* weight) {
  Workspace& ws = *workspace_;
  ws.ensureCapacity(levels);
  ws.stack.load(levels, damping, weight);
  ws.report.begin(levels);

  const Eigen::MatrixXd& jacobians = ws.stack.jacobians();
  const Eigen::VectorXd& rates = ws.stack.rates();
  const int n = ws.stack.dofCount();
  auto& coordinates = ws.coordinates;
  coordinates.setZero();
  int usedColumns = 0;
  for (int level = 0; level < ws.stack.levelCount(); ++level) {
    const int first = ws.stack.rowOffset(level);
    const int rows = ws.stack.rowCount(level);
    const int rank = ws.reduceLevel(level, usedColumns);
    ws.report.setRank(level, rank);
    if (rank == 0) continue;
    auto residual = ws.residual.head(rows);
    residual = rates.segment(first, rows);
    residual.noalias() -=
        jacobians.block(first, 0, rows, usedColumns) * coordinates.head(usedColumns);
    ws.leastSquares.solve(jacobians.block(first, usedColumns, rows, rank), residual, damping,
                          coordinates.segment(usedColumns, rank));
    usedColumns += rank;
  }
  for (int column = usedColumns - 1; column >= 0; --column)
    coordinates.tail(n - column)
        .applyHouseholderOnTheLeft(ws.reflectors.col(column).tail(n - column - 1),
                                   ws.reflectorCoefficients[column],
                                   ws.householderWorkspace.data());
  ws.stack.toJointVelocity(coordinates);
  ws.velocity = coordinates;
  ws.report.finish(levels, ws.velocity);
  return ws.velocity;
}

}  // namespace sot::solver
