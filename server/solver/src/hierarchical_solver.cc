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

// Rows [first, first + Height) of column ← Σ_k entries[k] · (those rows of the column columns[k]
// of the column-major matrix at `matrix`), the sum held in registers.
template <int Height> void combineColumnsOfRows(const double* matrix, Eigen::Index outerStride, Eigen::Index first,
                                                const int* columns, const double* entries, int count, double* column) {
  using Segment = Eigen::Matrix<double, Height, 1>;
  Segment sum = Segment::Zero();
  for (int k = 0; k < count; ++k)
    sum += entries[k] * Eigen::Map<const Segment>(matrix + first + columns[k] * outerStride);
  Eigen::Map<Segment>(column + first) = sum;
}

// column (height entries) ← Σ_k entries[k] · matrix.col(columns[k]).
void combineColumns(const double* matrix, Eigen::Index outerStride, int height, const int* columns,
                    const double* entries, int count, double* column) {
  int first = 0;
  for (; first + 8 <= height; first += 8)
    combineColumnsOfRows<8>(matrix, outerStride, first, columns, entries, count, column);
  if (first + 4 <= height)
    combineColumnsOfRows<4>(matrix, outerStride, first, columns, entries, count, column), first += 4;
  if (first + 2 <= height)
    combineColumnsOfRows<2>(matrix, outerStride, first, columns, entries, count, column), first += 2;
  if (first < height) combineColumnsOfRows<1>(matrix, outerStride, first, columns, entries, count, column);
}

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
  // For the last level's tall solve (solveLastLevelTall). Rows j < f: (Q e_{used + j})ᵀ, Q the
  // product of the reflectors, f the free columns; row f: (Q [u; 0])ᵀ.
  Eigen::MatrixXd freeBasis;
  Eigen::MatrixXd lastLevelProducts;  // freeBasis's rows times the last level's, J̃_last: (f + 1) × m
  Eigen::MatrixXd lastLevelFree;      // J̃_last Q's free columns
  Eigen::VectorXi nonzeroColumns;     // of one of J̃_last's rows
  Eigen::VectorXd nonzeroEntries;
  Eigen::VectorXd lastLevelStep;  // its least-squares solution
  Eigen::VectorXd residual;
  Eigen::VectorXd rowNorms;           // squared, over the free columns, of the level's rows
  Eigen::VectorXd referenceRowNorms;  // the last exactly computed value of each
  double householderWorkspace = 0;    // applyHouseholderOnTheLeft's, for the one column of u
  Eigen::VectorXd velocity;
  SolveReport report;
  bool reportsRates = true;
  int maxRowsPerLevel = 0;
  int maxLevels = 0;

  void reserve(int dofCount, int rowsPerLevel, int levels);
  void ensureCapacity(std::span<const TaskLevel> levels);
  int reduceLevel(int level, int firstFreeColumn);
  void applyToRowsBelow(int level, int firstFreeColumn, int rank);
  void applyReflectors(int firstRow, int rowCount, int firstColumn, int endColumn);
  void applyBasis(Eigen::VectorXd& vector, int reflectorCount);
  bool solveLastLevelTall(int level, int reflectorCount, double damping);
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
  freeBasis.resize(dofCount, dofCount);
  lastLevelFree.resize(maxRowsPerLevel, dofCount);
  lastLevelProducts.resize(dofCount, maxRowsPerLevel);
  nonzeroColumns.resize(dofCount);
  nonzeroEntries.resize(dofCount);
  lastLevelStep.resize(dofCount);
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

// The reflectors of the columns [firstColumn, endColumn) applied in order to the stack's rows
// [firstRow, firstRow + rowCount).
void HierarchicalSolver::Workspace::applyReflectors(int firstRow, int rowCount, int firstColumn, int endColumn) {
  for (int column = firstColumn; column < endColumn && rowCount > 0; ++column)
    kernels::reflectColumns(stack.jacobians().block(firstRow, column, rowCount, reflectorLengths[column]),
                            reflectors.col(column).data() + column + 1, reflectorCoefficients[column]);
}

// The level's new reflectors applied to the rows of the levels below, but the last level's: those
// take every reflector at once, when they need them.
void HierarchicalSolver::Workspace::applyToRowsBelow(int level, int firstFreeColumn, int rank) {
  const int below = stack.rowOffset(level) + stack.rowCount(level);
  applyReflectors(below, stack.rowOffset(stack.levelCount() - 1) - below, firstFreeColumn, firstFreeColumn + rank);
}

// vector ← Q vector, Q the product of the reflectors of the columns [0, reflectorCount).
void HierarchicalSolver::Workspace::applyBasis(Eigen::VectorXd& vector, int reflectorCount) {
  for (int column = reflectorCount - 1; column >= 0; --column) {
    const int length = reflectorLengths[column];
    vector.segment(column, length)
        .applyHouseholderOnTheLeft(reflectors.col(column).segment(column + 1, length - 1),
                                   reflectorCoefficients[column], &householderWorkspace);
  }
}

// The tall shortcut for the stack's last level, whose rows the reflectors have not touched: its
// matrix J̃ Q's free columns is J̃ (Q E_f), and Q E_f (the f free columns of the basis) takes the
// reflectors on f columns instead of on the level's m rows: a posture's 30 rows against the 8 or
// 9 columns left to it. Q [u; 0] takes them with those columns; J̃ times it gives the residual,
// and q̇'s coordinates Q [u; y] are Q [u; 0] + Q E_f y. The products with J̃ skip its zeros: a
// posture's J̃ = S M⁻ᵀ is zero but for each joint's ancestors in the tree.
// On success `coordinates` holds Q [u; y], to which the caller applies no reflector; on failure
// (rank deficiency, or too few nonzero rows) nothing has changed.
bool HierarchicalSolver::Workspace::solveLastLevelTall(int level, int reflectorCount, double damping) {
  const Eigen::MatrixXd& jacobians = stack.jacobians();
  const int n = stack.dofCount();
  const int first = stack.rowOffset(level);
  const int rows = stack.rowCount(level);
  const int free = n - reflectorCount;
  // A row that is zero in J̃ is zero in J̃ Q: with too few nonzero rows the level is not tall.
  if (stack.nonzeroRowCount(level) < free) return false;

  auto basis = freeBasis.topRows(free + 1);
  basis.setZero();
  for (int j = 0; j < free; ++j) basis(j, reflectorCount + j) = 1;
  basis.row(free).head(reflectorCount) = coordinates.head(reflectorCount).transpose();
  for (int column = reflectorCount - 1; column >= 0; --column)
    kernels::reflectColumns(basis.middleCols(column, reflectorLengths[column]),
                            reflectors.col(column).data() + column + 1, reflectorCoefficients[column]);
  auto products = lastLevelProducts.topLeftCorner(free + 1, rows);
  int* columns = nonzeroColumns.data();
  double* entries = nonzeroEntries.data();
  for (int r = 0; r < rows; ++r) {
    const double* entry = &jacobians(first + r, 0);
    int count = 0;
    // Without a branch: the zeros have no pattern to predict.
    for (int column = 0; column < n; ++column, entry += jacobians.outerStride()) {
      columns[count] = column;
      entries[count] = *entry;
      count += *entry != 0;
    }
    combineColumns(basis.data(), basis.outerStride(), free + 1, columns, entries, count, products.col(r).data());
  }
  auto matrix = lastLevelFree.topLeftCorner(rows, free);
  matrix = products.topRows(free).transpose();
  auto residual = this->residual.head(rows);
  residual = stack.rates().segment(first, rows) - products.row(free).transpose();
  auto step = lastLevelStep.head(free);
  if (!tallLeastSquares.solve(matrix, residual, stack.rankThreshold(level), damping, step)) return false;
  coordinates = basis.row(free).transpose();
  coordinates.noalias() += basis.topRows(free).transpose() * step;
  return true;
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
void HierarchicalSolver::setReportsRates(bool on) { workspace_->reportsRates = on; }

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
    bool mayBeTall = usedColumns < n && rows >= n - usedColumns;
    // The last level's rows still lack the reflectors of the columns used above. Reflecting the
    // basis's free columns (and Q [u; 0]) instead pays when they are at most a third of the
    // level's rows: the products with J̃ cost about what reflecting another third would. Measured:
    // the case study's posture (30 rows, 8 or 9 free columns) gains; HRP-2-shaped stacks that leave
    // the posture 15 free columns of 36 lose.
    if (level + 1 == ws.stack.levelCount() && usedColumns > 0 && usedColumns < n) {
      if (mayBeTall && 3 * (n - usedColumns + 1) <= rows) {
        if (ws.solveLastLevelTall(level, usedColumns, damping)) {
          ws.report.setRank(level, n - usedColumns);
          reflectorCount = 0;  // coordinates already holds Q u
          break;
        }
        mayBeTall = false;  // rank-deficient, or too few nonzero rows
      }
      ws.applyReflectors(first, rows, 0, usedColumns);
    }
    ws.computeRowNorms(level, usedColumns);
    if (mayBeTall && ws.mayHaveFullColumnRank(level, usedColumns)) {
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
  ws.applyBasis(coordinates, reflectorCount);
  ws.stack.toJointVelocity(coordinates);
  ws.velocity = coordinates;
  if (ws.reportsRates)
    ws.report.finish(levels, ws.velocity);
  else
    ws.report.finishWithoutRates();
  return ws.velocity;
}

}  // namespace sot::solver
