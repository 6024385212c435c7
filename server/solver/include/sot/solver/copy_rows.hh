#pragma once
// A block of rows of one column-major matrix copied into another, one memcpy a column (a single
// one when both blocks are whole, contiguous matrices). Eigen's assignment of one middleRows
// block to another copies entry by entry at the sizes of a robot's tasks: callgrind counts
// about 8 instructions a double for a 30 × 36 block, against 1.4 this way. The features, the
// tasks and the solver's stack each copy their Jacobians so, every tick.

#include <Eigen/Core>

#include <cstring>

namespace sot::solver {

/// to.middleRows(toRow, count) = from.middleRows(fromRow, count); both have the same columns.
inline void copyRows(const Eigen::Ref<const Eigen::MatrixXd>& from, Eigen::Index fromRow,
                     Eigen::Ref<Eigen::MatrixXd> to, Eigen::Index toRow, Eigen::Index count) {
  const Eigen::Index cols = from.cols();
  if (count == 0 || cols == 0) return;
  const auto bytes = static_cast<std::size_t>(count) * sizeof(double);
  if (count == from.rows() && count == to.rows() && from.outerStride() == count && to.outerStride() == count) {
    std::memcpy(to.data(), from.data(), bytes * static_cast<std::size_t>(cols));
    return;
  }
  for (Eigen::Index c = 0; c < cols; ++c)
    std::memcpy(to.data() + toRow + c * to.outerStride(), from.data() + fromRow + c * from.outerStride(), bytes);
}

}  // namespace sot::solver
