#pragma once
// The profile of an upper triangular U: the last nonzero column of each row, so that the solves
// by Uᵀ stop there instead of running to the end of the row. For the upper factor of a robot's
// inertia (upper_cholesky.hh) with the joints in depth-first tree order, row i is nonzero on i
// and its descendants only, and those are contiguous: the profile is exactly the tree's nonzeros
// (HRP-2: 301 of the 630 entries above the diagonal). For any other U the profile still holds
// every nonzero, so the solves are exact for a dense U too (they then do the dense work).

#include <Eigen/Core>

namespace sot::solver {

class UpperProfile {
 public:
  /// Sizes the storage for n × n factors, so that `find` on that size does not allocate.
  void reserve(int size);

  /// Finds each row's last nonzero, reading the upper triangle only: from the end of each row
  /// back to its last nonzero, the very entries a check of a remembered profile would read. Also
  /// keeps the inverse of each diagonal entry, so that the solves multiply: a division's latency
  /// would hold up each next unknown, which waits for this one.
  void find(const Eigen::MatrixXd& upper);

  /// Column of the last nonzero of `row` (the diagonal if there is none after it).
  int lastColumn(int row) const { return lastColumns_[row]; }
  /// Entries above the diagonal inside the profile: n (n − 1) / 2 for a dense U.
  int offDiagonalCount() const;

  /// X Uᵀ = B in place, `rows` holding B on entry and X = B U⁻ᵀ on return; `upper` is the U of
  /// the last `find`.
  void solveTransposedOnTheRight(const Eigen::MatrixXd& upper, Eigen::Ref<Eigen::MatrixXd> rows) const;
  /// Uᵀ x = b in place, `vector` holding b on entry and x = U⁻ᵀ b on return.
  void solveTransposed(const Eigen::MatrixXd& upper, Eigen::Ref<Eigen::VectorXd> vector) const;

 private:
  // The solve of rows [first, first + Height) of `rows`, which are independent of the others;
  // by blocks of a few rows, each block stops at its own last nonzero column.
  template <int Height>
  void solveRows(const Eigen::MatrixXd& upper, Eigen::Ref<Eigen::MatrixXd> rows, Eigen::Index first) const;

  Eigen::VectorXi lastColumns_;
  Eigen::VectorXd inverseDiagonal_;
  // solveRows' scratch, sized with the profile: one profile serves one thread at a time.
  mutable Eigen::VectorXi solvedColumns_;
};

}  // namespace sot::solver
