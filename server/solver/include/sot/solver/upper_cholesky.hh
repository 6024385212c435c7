#pragma once
// The upper Cholesky factor U of a symmetric positive definite A, A = U Uᵀ: the usual factor of A
// with the order of its rows and columns reversed. U⁻ᵀ is lower triangular, so J U⁻ᵀ keeps the
// trailing zeros of J, and for a robot's inertia matrix U keeps the kinematic tree's zeros (two
// joints on different branches have a zero in A and in U), which the solves of upper_profile.hh
// skip. Shared by the weighted solver and `Dynamic.inertiaCholesky`; no allocation once sized.
//
// Computed within A's envelope: U(r, c) is zero past the last nonzero of A's row r (the usual
// factor's fill never precedes a row's first nonzero, here reversed), so each entry is one dot
// product over the columns both rows can hold. Exact for any A; for an inertia matrix in
// depth-first joint order, row r's envelope is r's subtree, and the work is that of the tree.

#include <Eigen/Core>

#include <sot/solver/upper_profile.hh>

namespace sot::solver {

class UpperCholesky {
 public:
  // Writes U into `upper` (zeros below the diagonal), reading A's upper triangle only; false if A
  // is not positive definite (or holds a NaN).
  bool compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& upper);

 private:
  // Uᵀ, so that the dot products run down contiguous columns: column r holds U's row r.
  Eigen::MatrixXd transposed_;
  UpperProfile envelope_;  // of A's upper triangle: each row's last nonzero
  // 1 / U(r, r), so that each entry multiplies: a division's latency would hold up the next entry
  // of the row, which waits for this one.
  Eigen::VectorXd inverseDiagonal_;
};

}  // namespace sot::solver
