#include <sot/solver/hierarchical_solver.hh>

#include <Eigen/Householder>
#include <algorithm>
#include <cmath>
#include <utility>

#include "damped_least_squares.hh"
#include "damped_triangle.hh"
#include "full_column_rank_least_squares.hh"
#include "reflector_kernels.hh"
#include "row_norms.hh"
#include "weighted_stack.hh"

namespace sot::solver {
namespace {

// A downdated squared norm is recomputed once it has fallen under this share of its
// reference: from there on, rounding in the subtraction could matter.
constexpr double kNormRecomputeRatio = 1e-4;

}  // namespace

struct HierarchicalSolver::Workspace {
  WeightedStack stack;
  DampedLeastSquares leastSquares;
  FullColumnRankLeastSquares tallLeastSquares;
  DampedTriangle triangle;
  // Column c holds the essential part of the c-th reflector (rows c+1 .. c+length-1); the
  // product of the reflectors is an orthonormal basis whose trailing columns span Z_i.
  Eigen::MatrixXd reflectors;
  Eigen::VectorXd reflectorCoefficients;
  Eigen::VectorXi reflectorLengths;  // the c-th reflector acts on entries [c, c + length)
  Eigen::VectorXd coordinates;       // u in the basis of the reflectors
  Eigen::VectorXd residual;
  Eigen::VectorXd rowNorms;           // squared, over the free columns, of the level's rows
  Eigen::VectorXd referenceRowNorms;  // the last exactly computed value of each
  double householderWorkspace = 0;    // applyHouseholderOnTheLeft's, for the one column of u
  Eigen::VectorXd velocity;
  SolveReport report;
  int maxRowsPerLevel = 0;
  int maxLevels = 0;

  void reserve(int dofCount, int rowsPerLevel, int levels);
  void ensureCapacity(std::span<const TaskLevel> levels);
  int reduceLevel(int level, int firstFreeColumn);
  void applyToRowsBelow(int level, int firstFreeColumn, int rank);
  bool mayHaveFullColumnRank(int level, int firstFreeColumn);
  void computeRowNorms(int level, int firstFreeColumn);
};

void HierarchicalSolver::Workspace::reserve(int dofCount, int rowsPerLevel, int levels) {
  maxRowsPerLevel = std::max(maxRowsPerLevel, rowsPerLevel);
  maxLevels = std::max(maxLevels, levels);
  stack.reserve(dofCount, maxRowsPerLevel, maxLevels);
  leastSquares.reserve(maxRowsPerLevel, dofCount);
  tallLeastSquares.reserve(maxRowsPerLevel, dofCount);
  triangle.reserve(std::min(maxRowsPerLevel, dofCount));
  reflectors.resize(dofCount, dofCount);
  reflectorCoefficients.resize(dofCount);
  reflectorLengths.resize(dofCount);
  coordinates.resize(dofCount);
  residual.resize(maxRowsPerLevel);
  rowNorms.resize(maxRowsPerLevel);
  referenceRowNorms.resize(maxRowsPerLevel);
  if (velocity.size() != dofCount) velocity = Eigen::VectorXd::Zero(dofCount);
  report.reserve(maxRowsPerLevel, maxLevels);
}

void HierarchicalSolver::Workspace::ensureCapacity(std::span<const TaskLevel> levels) {
  Eigen::Index rows = 0;
  for (const TaskLevel& level : levels) rows = std::max(rows, level.jacobian.rows());
  if (rows > maxRowsPerLevel || static_cast<int>(levels.size()) > maxLevels)
    reserve(stack.dofCount(), static_cast<int>(rows), static_cast<int>(levels.size()));
}

// Row-pivoted Householder reduction of J̃_i Z_{i-1} (the columns from `firstFreeColumn` on):
// each pivot row is rotated onto one new column, the reflector is applied to the level's
// remaining rows, and the reduction stops at the first pivot whose norm is at or under τ_i.
// Starts from the row norms of computeRowNorms. Returns the rank; the level's rows then hold
// L (m × rank) in those new columns.
// A reflector only spans its row up to the last nonzero entry, which keeps the sparsity of
// real Jacobians (a foot does not move the arms) out of the arithmetic.
int HierarchicalSolver::Workspace::reduceLevel(int level, int firstFreeColumn) {
  Eigen::MatrixXd& jacobians = stack.jacobians();
  Eigen::VectorXd& rates = stack.rates();
  const int n = stack.dofCount();
  const int first = stack.rowOffset(level);
  const int rows = stack.rowCount(level);
  const double threshold = stack.rankThreshold(level);
  referenceRowNorms.head(rows) = rowNorms.head(rows);
  int rank = 0;
  while (rank < rows && firstFreeColumn + rank < n) {
    const int column = firstFreeColumn + rank;
    const int width = n - column;
    Eigen::Index pivot = 0;
    if (std::sqrt(rowNorms.segment(rank, rows - rank).maxCoeff(&pivot)) <= threshold) break;
    const int pivotRow = first + rank;
    if (pivot != 0) {
      jacobians.row(pivotRow).swap(jacobians.row(pivotRow + pivot));
      std::swap(rates[pivotRow], rates[pivotRow + pivot]);
      std::swap(rowNorms[rank], rowNorms[rank + pivot]);
      std::swap(referenceRowNorms[rank], referenceRowNorms[rank + pivot]);
    }
    auto pivotTail = jacobians.row(pivotRow).tail(width);
    int length = width;
    while (length > 1 && pivotTail(length - 1) == 0) --length;
    reflectorLengths[column] = length;
    auto reflector = reflectors.col(column).segment(column, length);
    reflector = pivotTail.head(length).transpose();
    double beta = 0;
    reflector.makeHouseholderInPlace(reflectorCoefficients[column], beta);
    pivotTail.head(length).setZero();
    pivotTail(0) = beta;
    const int remaining = rows - rank - 1;
    if (remaining > 0)
      kernels::reflectColumns(jacobians.block(pivotRow + 1, column, remaining, length), reflector.data() + 1,
                              reflectorCoefficients[column]);
    // The reflector keeps each row's norm over [column, n); dropping `column` downdates it.
    // Once most of a norm has cancelled, the downdate is no longer accurate: recompute.
    for (int r = rank + 1; r < rows; ++r) {
      const double leaving = jacobians(first + r, column);
      rowNorms[r] -= leaving * leaving;
      if (rowNorms[r] < kNormRecomputeRatio * referenceRowNorms[r]) {
        rowNorms[r] = jacobians.row(first + r).tail(width - 1).squaredNorm();
        referenceRowNorms[r] = rowNorms[r];
      }
    }
    ++rank;
  }
  return rank;
}

// A level with fewer nonzero rows than free columns cannot have full column rank: the tall solve
// would find that out only after factoring part of it. A joint-limit level is such a level: its
// rows are exactly zero for every joint far from its limits. Reads the row norms of
// computeRowNorms (a row whose squared norm underflows to zero counts as zero: it is under any
// rank threshold).
bool HierarchicalSolver::Workspace::mayHaveFullColumnRank(int level, int firstFreeColumn) {
  const int rows = stack.rowCount(level);
  return (rowNorms.head(rows).array() > 0).count() >= stack.dofCount() - firstFreeColumn;
}

// rowNorms ← the squared norms of the level's rows over the free columns.
void HierarchicalSolver::Workspace::computeRowNorms(int level, int firstFreeColumn) {
  const int rows = stack.rowCount(level);
  const Eigen::Block<const Eigen::MatrixXd> block =
      std::as_const(stack.jacobians())
          .block(stack.rowOffset(level), firstFreeColumn, rows, stack.dofCount() - firstFreeColumn);
  kernels::squaredRowNorms(block, rowNorms.data());
}

void HierarchicalSolver::Workspace::applyToRowsBelow(int level, int firstFreeColumn, int rank) {
  const int below = stack.rowOffset(level) + stack.rowCount(level);
  const int belowCount = stack.totalRows() - below;
  for (int column = firstFreeColumn; column < firstFreeColumn + rank && belowCount > 0; ++column)
    kernels::reflectColumns(stack.jacobians().block(below, column, belowCount, reflectorLengths[column]),
                            reflectors.col(column).data() + column + 1, reflectorCoefficients[column]);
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

const Eigen::VectorXd& HierarchicalSolver::solve(std::span<const TaskLevel> levels, double damping,
                                                 const Eigen::MatrixXd* weight) {
  Workspace& ws = *workspace_;
  ws.ensureCapacity(levels);
  ws.stack.load(levels, damping, weight);
  return solveLoaded(levels, damping);
}

const Eigen::VectorXd& HierarchicalSolver::solveFactored(std::span<const TaskLevel> levels, double damping,
                                                         const Eigen::MatrixXd& weightFactor) {
  Workspace& ws = *workspace_;
  ws.ensureCapacity(levels);
  ws.stack.load(levels, damping, nullptr, &weightFactor);
  return solveLoaded(levels, damping);
}

const Eigen::VectorXd& HierarchicalSolver::solveLoaded(std::span<const TaskLevel> levels, double damping) {
  Workspace& ws = *workspace_;
  ws.report.begin(levels);

  const Eigen::MatrixXd& jacobians = ws.stack.jacobians();
  const Eigen::VectorXd& rates = ws.stack.rates();
  auto& coordinates = ws.coordinates;
  coordinates.setZero();
  const int n = ws.stack.dofCount();
  int usedColumns = 0;
  int reflectorCount = 0;
  for (int level = 0; level < ws.stack.levelCount(); ++level) {
    const int first = ws.stack.rowOffset(level);
    const int rows = ws.stack.rowCount(level);
    auto residual = ws.residual.head(rows);
    const auto computeResidual = [&] {
      residual = rates.segment(first, rows);
      residual.noalias() -= jacobians.block(first, 0, rows, usedColumns) * coordinates.head(usedColumns);
    };
    ws.computeRowNorms(level, usedColumns);
    if (usedColumns < n && rows >= n - usedColumns && ws.mayHaveFullColumnRank(level, usedColumns)) {
      computeResidual();
      if (ws.tallLeastSquares.solve(jacobians.block(first, usedColumns, rows, n - usedColumns), residual,
                                    ws.stack.rankThreshold(level), damping, coordinates.tail(n - usedColumns))) {
        ws.report.setRank(level, n - usedColumns);
        usedColumns = n;
        continue;
      }
    }
    const int rank = ws.reduceLevel(level, usedColumns);
    ws.applyToRowsBelow(level, usedColumns, rank);
    ws.report.setRank(level, rank);
    if (rank == 0) continue;
    computeResidual();
    // In pivot order a full-row-rank level's L is square lower triangular.
    if (rank == rows)
      ws.triangle.solveLower(jacobians.block(first, usedColumns, rows, rank), residual, damping,
                             coordinates.segment(usedColumns, rank));
    else
      ws.leastSquares.solve(jacobians.block(first, usedColumns, rows, rank), residual, damping,
                            coordinates.segment(usedColumns, rank));
    usedColumns += rank;
    reflectorCount = usedColumns;
  }
  for (int column = reflectorCount - 1; column >= 0; --column) {
    const int length = ws.reflectorLengths[column];
    coordinates.segment(column, length)
        .applyHouseholderOnTheLeft(ws.reflectors.col(column).segment(column + 1, length - 1),
                                   ws.reflectorCoefficients[column], &ws.householderWorkspace);
  }
  ws.stack.toJointVelocity(coordinates);
  ws.velocity = coordinates;
  ws.report.finish(levels, ws.velocity);
  return ws.velocity;
}

}  // namespace sot::solver
