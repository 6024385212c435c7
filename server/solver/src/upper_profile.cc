#include <sot/solver/upper_profile.hh>

#include "avx2_kernels.hh"

#include <algorithm>

namespace sot::solver {

void UpperProfile::reserve(int size) {
  if (lastColumns_.size() != size) {
    lastColumns_.resize(size);
    inverseDiagonal_.resize(size);
    solvedColumns_.resize(size);
  }
}

void UpperProfile::find(const Eigen::MatrixXd& upper) {
  const auto n = static_cast<int>(upper.rows());
  reserve(n);
  for (int row = 0; row < n; ++row) {
    int last = n - 1;
    while (last > row && upper(row, last) == 0) --last;
    lastColumns_[row] = last;
    inverseDiagonal_[row] = 1 / upper(row, row);
  }
}

int UpperProfile::offDiagonalCount() const {
  int count = 0;
  for (int row = 0; row < lastColumns_.size(); ++row) count += lastColumns_[row] - row;
  return count;
}

void UpperProfile::solveTransposedOnTheRight(const Eigen::MatrixXd& upper, Eigen::Ref<Eigen::MatrixXd> rows) const {
  Eigen::Index first = 0;
  if (kernels::kUseAvx2Fma && rows.cols() > 0) {
    const auto solveBlock = [&](int packets) {
      kernels::solveProfileRowsAvx2(packets, &rows.coeffRef(first, 0), rows.outerStride(),
                                    static_cast<int>(rows.cols()), upper.data(), upper.outerStride(),
                                    lastColumns_.data(), inverseDiagonal_.data(),
                                    solvedColumns_.data() + solvedColumns_.size());
    };
    for (; first + 8 <= rows.rows(); first += 8) solveBlock(2);
    if (first + 4 <= rows.rows()) solveBlock(1), first += 4;
  }
  for (; first + 8 <= rows.rows(); first += 8) solveRows<8>(upper, rows, first);
  if (first + 4 <= rows.rows()) solveRows<4>(upper, rows, first), first += 4;
  if (first + 2 <= rows.rows()) solveRows<2>(upper, rows, first), first += 2;
  if (first < rows.rows()) solveRows<1>(upper, rows, first);
}

template <int Height>
void UpperProfile::solveRows(const Eigen::MatrixXd& upper, Eigen::Ref<Eigen::MatrixXd> rows, Eigen::Index first) const {
  using Column = Eigen::Matrix<double, Height, 1>;
  const auto column = [&](int c) { return Eigen::Map<Column>(&rows.coeffRef(first, c)); };
  // Uᵀ is lower triangular: the block's trailing zero columns stay zero and are left out.
  auto last = static_cast<int>(upper.cols()) - 1;
  while (last >= 0 && (column(last).array() == 0).all()) --last;
  // Column k of B = Σ_j X(:, j) U(k, j) over j in [k, last(k)]: back substitution from the last
  // column, each X(:, k) from the columns already solved, summed in registers; two sums, so
  // that each addition does not wait for the one before.
  // Only the nonzero columns of X enter the sums. X(:, k) stays zero where B(:, k) is zero and
  // so is every X(:, j) of k's profile: with a tree's factor, the rows of a branch's Jacobian
  // stay zero off the branch and its ancestors (a foot's row on the other leg and the arms). The
  // nonzero columns solved so far fill the end of solvedColumns_, ascending.
  int* const solvedEnd = solvedColumns_.data() + solvedColumns_.size();
  int* solvedBegin = solvedEnd;
  for (int k = last; k >= 0; --k) {
    const int end = std::min(lastColumns_[k], last);
    const int* const from = solvedBegin;
    const int* to = from;
    while (to != solvedEnd && *to <= end) ++to;
    if (from == to && (column(k).array() == 0).all()) continue;
    Column sum = column(k);
    Column otherSum = Column::Zero();
    const int* j = from;
    for (; j + 1 < to; j += 2) {
      sum -= upper(k, j[0]) * column(j[0]);
      otherSum -= upper(k, j[1]) * column(j[1]);
    }
    if (j != to) sum -= upper(k, *j) * column(*j);
    column(k) = (sum + otherSum) * inverseDiagonal_[k];
    *--solvedBegin = k;
  }
}

void UpperProfile::solveTransposed(const Eigen::MatrixXd& upper, Eigen::Ref<Eigen::VectorXd> vector) const {
  // Forward substitution by the rows of U: x_k, once known, leaves b over k's profile.
  const auto n = static_cast<int>(upper.rows());
  for (int k = 0; k < n; ++k) {
    vector[k] *= inverseDiagonal_[k];
    const int width = lastColumns_[k] - k;
    if (width > 0) vector.segment(k + 1, width) -= vector[k] * upper.row(k).segment(k + 1, width).transpose();
  }
}

}  // namespace sot::solver
