// Squared norms of the rows of a column-major block (private to the solver).
#pragma once

#include <Eigen/Core>

#include "avx2_kernels.hh"

// A row is strided across a column-major matrix, and Eigen's reductions over a block of one
// go entry by entry at the sizes of a robot's tasks. These sum down the block's contiguous
// columns instead, a few rows at a time, in registers.

namespace sot::solver::kernels {

/// norms[first, first + Height) ← the squared norms of those rows of the block.
template <int Height>
void squaredRowNormsOfRows(const Eigen::Block<const Eigen::MatrixXd>& block, Eigen::Index first, double* norms) {
  using Column = Eigen::Matrix<double, Height, 1>;
  Column sum = Column::Zero();
  for (Eigen::Index c = 0; c < block.cols(); ++c)
    sum += Eigen::Map<const Column>(block.data() + first + c * block.outerStride()).cwiseAbs2();
  Eigen::Map<Column>(norms + first) = sum;
}

/// norms[0, block.rows()) ← the squared norms of the block's rows.
inline void squaredRowNorms(const Eigen::Block<const Eigen::MatrixXd>& block, double* norms) {
  const Eigen::Index rows = block.rows();
  if (kUseAvx2Fma) {
    squaredRowNormsAvx2(block.data(), block.outerStride(), rows, block.cols(), norms);
    return;
  }
  Eigen::Index first = 0;
  for (; first + 8 <= rows; first += 8) squaredRowNormsOfRows<8>(block, first, norms);
  if (first + 4 <= rows) squaredRowNormsOfRows<4>(block, first, norms), first += 4;
  if (first + 2 <= rows) squaredRowNormsOfRows<2>(block, first, norms), first += 2;
  if (first < rows) squaredRowNormsOfRows<1>(block, first, norms);
}

}  // namespace sot::solver::kernels
