#pragma once
// The upper factor U of A = U Uᵀ (the factor of upper_cholesky.hh) for an A shaped by a tree: a
// robot's joint-space inertia, where A(i, j) is zero unless i and j are on one branch, one an
// ancestor of the other. U then has the same zeros (no fill), and the factor is computed from
// the leaves to the root (Featherstone's LᵀL): each coordinate, once its column is known, takes
// its outer product off its ancestors' columns. That is the same arithmetic as UpperCholesky's
// envelope, but without a dependent chain of dot products along each row; on HRP-2's inertia it
// takes about half the time (bench_model).

#include <Eigen/Core>
#include <span>
#include <vector>

namespace sot::solver {

class TreeCholesky {
 public:
  /// The tree: parents[k] is the coordinate that k hangs from, smaller than k, or -1 for a root.
  /// Throws std::invalid_argument otherwise. Allocates; `compute` then does not.
  void setTree(std::span<const int> parents);
  int size() const { return static_cast<int>(chainStarts_.size()) - 1; }

  /// Writes U into `upper` (zeros below the diagonal and off the tree), reading only A's entries
  /// (i, j) of the upper triangle with i = j or i an ancestor of j: every other entry is taken as
  /// zero. False if that matrix is not positive definite (or holds a NaN or an infinity). Throws
  /// std::invalid_argument if A is not size() × size(); `upper` is resized to it.
  bool compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& upper) const;

 private:
  // Coordinate k's chain, the root down to k itself, in chains_[chainStarts_[k], chainStarts_[k + 1]):
  // ascending, since a parent comes before its child.
  std::vector<int> chains_;
  std::vector<int> chainStarts_{0};
};

}  // namespace sot::solver
