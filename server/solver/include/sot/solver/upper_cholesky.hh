#pragma once
// The upper Cholesky factor U of a symmetric positive definite A, A = U Uᵀ: the usual factor of A
// with the order of its rows and columns reversed. U⁻ᵀ is lower triangular, so J U⁻ᵀ keeps the
// trailing zeros of J, and for a robot's inertia matrix U keeps the kinematic tree's zeros (two
// joints on different branches have a zero in A and in U), which the solves of upper_profile.hh
// skip. Shared by the weighted solver and `Dynamic.inertiaCholesky`; no allocation once sized.

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace sot::solver {

class UpperCholesky {
 public:
  // Writes U into `upper` (zeros below the diagonal); false if A is not positive definite.
  bool compute(const Eigen::MatrixXd& A, Eigen::MatrixXd& upper);

 private:
  Eigen::MatrixXd reversed_;         // P A P, P the order-reversing permutation
  Eigen::LLT<Eigen::MatrixXd> llt_;  // of P A P = L Lᵀ, so that U = P L P
};

}  // namespace sot::solver
