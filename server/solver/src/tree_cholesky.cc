#include <sot/solver/tree_cholesky.hh>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace sot::solver {

void TreeCholesky::setTree(std::span<const int> parents) {
  const auto n = static_cast<int>(parents.size());
  for (int k = 0; k < n; ++k) {
    if (parents[k] < -1 || parents[k] >= k) {
      throw std::invalid_argument("TreeCholesky: the parent of coordinate " + std::to_string(k) + " is " +
                                  std::to_string(parents[k]) + ", expected -1 (a root) or a coordinate before it");
    }
  }
  std::vector<int> chains;
  std::vector<int> starts{0};
  starts.reserve(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k < n; ++k) {
    const auto start = chains.size();
    for (int j = k; j >= 0; j = parents[j]) chains.push_back(j);
    std::reverse(chains.begin() + static_cast<std::ptrdiff_t>(start), chains.end());
    starts.push_back(static_cast<int>(chains.size()));
  }
  chains_ = std::move(chains);
  chainStarts_ = std::move(starts);
}

bool TreeCholesky::compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& upper) const {
  const int n = size();
  if (A.rows() != n || A.cols() != n) {
    throw std::invalid_argument("TreeCholesky: A is " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) +
                                ", the tree has " + std::to_string(n) + " coordinates");
  }
  upper.setZero(n, n);
  // Column k of U holds k's chain: U(i, k) for i an ancestor of k, and U(k, k).
  for (int k = 0; k < n; ++k) {
    for (int c = chainStarts_[k]; c < chainStarts_[k + 1]; ++c) upper(chains_[c], k) = A(chains_[c], k);
  }
  double* const u = upper.data();
  const Eigen::Index stride = upper.outerStride();
  // From the leaves up: k's column is final once every descendant has been taken off it. Then
  // U(·, k) /= U(k, k), and for each ancestor i, U(j, i) −= U(i, k) U(j, k) over i's own chain j,
  // which is the start of k's.
  for (int k = n - 1; k >= 0; --k) {
    double* const column = u + k * stride;
    const double pivot = column[k];
    // Also false for a NaN anywhere it reached: the comparison fails.
    if (!(pivot > 0) || !std::isfinite(pivot)) return false;
    const double diagonal = std::sqrt(pivot);
    column[k] = diagonal;
    const int* const chain = chains_.data() + chainStarts_[k];
    const int ancestors = chainStarts_[k + 1] - chainStarts_[k] - 1;
    const double inverse = 1 / diagonal;
    for (int a = 0; a < ancestors; ++a) column[chain[a]] *= inverse;
    for (int a = 0; a < ancestors; ++a) {
      const double factor = column[chain[a]];
      double* const ancestorColumn = u + chain[a] * stride;
      for (int b = 0; b <= a; ++b) ancestorColumn[chain[b]] -= factor * column[chain[b]];
    }
  }
  return true;
}

}  // namespace sot::solver
