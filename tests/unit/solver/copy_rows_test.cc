// copyRows against Eigen's own block assignment, on whole matrices, row blocks and blocks of
// matrices with a larger outer stride.
#include <gtest/gtest.h>

#include <sot/solver/copy_rows.hh>

#include <array>

namespace sot::solver {
namespace {

TEST(CopyRows, WholeMatrixIsCopied) {
  const Eigen::MatrixXd from = Eigen::MatrixXd::Random(36, 36);
  Eigen::MatrixXd to = Eigen::MatrixXd::Zero(36, 36);
  copyRows(from, 0, to, 0, 36);
  EXPECT_EQ(to, from);
}

TEST(CopyRows, RowBlocksLandWhereEigensAssignmentPutsThem) {
  const Eigen::MatrixXd from = Eigen::MatrixXd::Random(36, 36);
  for (const auto& [fromRow, toRow, count] : {std::array<int, 3>{6, 0, 30}, {0, 5, 1}, {35, 0, 1}, {3, 10, 20}}) {
    Eigen::MatrixXd to = Eigen::MatrixXd::Random(40, 36);
    Eigen::MatrixXd expected = to;
    expected.middleRows(toRow, count) = from.middleRows(fromRow, count);
    copyRows(from, fromRow, to, toRow, count);
    EXPECT_EQ(to, expected) << "from row " << fromRow << " to row " << toRow << ", " << count << " rows";
  }
}

TEST(CopyRows, BlocksOfLargerMatricesKeepTheirStride) {
  const Eigen::MatrixXd source = Eigen::MatrixXd::Random(50, 12);
  Eigen::MatrixXd target = Eigen::MatrixXd::Random(45, 12);
  Eigen::MatrixXd expected = target;
  expected.block(7, 0, 9, 12) = source.block(20, 0, 9, 12);
  // Whole blocks, each with its matrix's outer stride: not one contiguous copy.
  copyRows(source.middleRows(20, 9), 0, target.middleRows(7, 9), 0, 9);
  EXPECT_EQ(target, expected);
}

TEST(CopyRows, NothingToCopyLeavesTheTargetAlone) {
  const Eigen::MatrixXd from = Eigen::MatrixXd::Random(4, 3);
  Eigen::MatrixXd to = Eigen::MatrixXd::Random(4, 3);
  const Eigen::MatrixXd before = to;
  copyRows(from, 0, to, 0, 0);
  EXPECT_EQ(to, before);
  const Eigen::MatrixXd noColumns(4, 0);
  Eigen::MatrixXd noColumnsTo(4, 0);
  copyRows(noColumns, 0, noColumnsTo, 0, 4);
  EXPECT_EQ(noColumnsTo.size(), 0);
}

}  // namespace
}  // namespace sot::solver
