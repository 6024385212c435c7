// Householder reflectors applied to small blocks (private to the solver).
#pragma once

#include <Eigen/Core>

// Householder reflector H = I − τ v vᵀ, v = [1; essential], applied to small column-major
// blocks. Same arithmetic as Eigen's applyHouseholderOnThe{Left,Right}, without the dispatch
// of its general matrix-vector products, which dominates at the sizes of a robot's tasks.

namespace sot::solver::kernels {

/// block ← H block; block.rows() == 1 + essential size.
template <typename Block> void reflectRows(Block&& block, const double* essential, double tau) {
  const Eigen::Index rows = block.rows();
  if (tau == 0 || rows == 0) return;
  const Eigen::Map<const Eigen::VectorXd> tail(essential, rows - 1);
  for (Eigen::Index c = 0; c < block.cols(); ++c) {
    Eigen::Map<Eigen::VectorXd> column(&block.coeffRef(0, c), rows);
    const double s = tau * (column[0] + tail.dot(column.tail(rows - 1)));
    column[0] -= s;
    column.tail(rows - 1) -= s * tail;
  }
}

/// block ← block H; block.cols() == 1 + essential size; `workspace` holds block.rows().
template <typename Block> void reflectColumns(Block&& block, const double* essential, double tau, double* workspace) {
  const Eigen::Index rows = block.rows();
  const Eigen::Index cols = block.cols();
  if (tau == 0 || rows == 0) return;
  Eigen::Map<Eigen::VectorXd> product(workspace, rows);
  const auto column = [&](Eigen::Index c) { return Eigen::Map<Eigen::VectorXd>(&block.coeffRef(0, c), rows); };
  product = column(0);
  for (Eigen::Index c = 1; c < cols; ++c) product += essential[c - 1] * column(c);
  product *= tau;
  column(0) -= product;
  for (Eigen::Index c = 1; c < cols; ++c) column(c) -= essential[c - 1] * product;
}

}  // namespace sot::solver::kernels
