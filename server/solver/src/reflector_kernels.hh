// Householder reflectors applied to small blocks (private to the solver).
#pragma once

#include <Eigen/Core>

#include "avx2_kernels.hh"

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

/// Rows [first, first + Height) of block ← those rows of block H, their product with v held in
/// registers.
template <int Height, typename Block>
void reflectColumnsOfRows(Block& block, Eigen::Index first, const double* essential, double tau) {
  using Column = Eigen::Matrix<double, Height, 1>;
  const auto column = [&](Eigen::Index c) { return Eigen::Map<Column>(&block.coeffRef(first, c)); };
  Column product = column(0);
  for (Eigen::Index c = 1; c < block.cols(); ++c) product += essential[c - 1] * column(c);
  product *= tau;
  column(0) -= product;
  for (Eigen::Index c = 1; c < block.cols(); ++c) column(c) -= essential[c - 1] * product;
}

/// block ← block H; block.cols() == 1 + essential size. By blocks of rows (each row's arithmetic
/// is independent of the others'), so that the product with v stays in registers.
template <typename Block> void reflectColumns(Block&& block, const double* essential, double tau) {
  const Eigen::Index rows = block.rows();
  if (tau == 0 || rows == 0) return;
  if (kUseAvx2Fma) {
    reflectColumnsAvx2(&block.coeffRef(0, 0), block.outerStride(), rows, block.cols(), essential, tau);
    return;
  }
  Eigen::Index first = 0;
  for (; first + 16 <= rows; first += 16) reflectColumnsOfRows<16>(block, first, essential, tau);
  if (first + 8 <= rows) reflectColumnsOfRows<8>(block, first, essential, tau), first += 8;
  if (first + 4 <= rows) reflectColumnsOfRows<4>(block, first, essential, tau), first += 4;
  if (first + 2 <= rows) reflectColumnsOfRows<2>(block, first, essential, tau), first += 2;
  if (first < rows) reflectColumnsOfRows<1>(block, first, essential, tau);
}

}  // namespace sot::solver::kernels
