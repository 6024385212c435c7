#include <sot/simulator/reference_guard.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sot::simulator {
namespace {

TEST(ReferenceGuardTest, PassesValidReferences) {
  ReferenceGuard guard({"a", "b"}, {-1.0, -2.0}, {1.0, 2.0});
  std::vector<double> accepted{0.0, 0.0};
  guard.filter({0.5, -1.5}, accepted, 0.0);
  EXPECT_EQ(accepted, (std::vector<double>{0.5, -1.5}));
  EXPECT_EQ(guard.heldCount() + guard.clampedCount() + guard.wrongSizeCount(), 0);
}

TEST(ReferenceGuardTest, HoldsNonFiniteAndClampsOutOfLimit) {
  ReferenceGuard guard({"a", "b", "c"}, {-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0});
  std::vector<double> accepted{0.25, 0.5, 0.75};
  testing::internal::CaptureStderr();
  guard.filter({std::numeric_limits<double>::quiet_NaN(), 3.0, -std::numeric_limits<double>::infinity()}, accepted,
               1.5);
  guard.filter({std::numeric_limits<double>::quiet_NaN(), -7.0, 0.0}, accepted, 1.505);
  const std::string report = testing::internal::GetCapturedStderr();
  EXPECT_EQ(accepted, (std::vector<double>{0.25, -1.0, 0.0}));
  EXPECT_EQ(guard.heldCount(), 3);
  EXPECT_EQ(guard.clampedCount(), 2);
  // Only the first occurrence of each kind is printed, with the joint and the time.
  EXPECT_NE(report.find("t=1.5 s: reference nan for a refused"), std::string::npos) << report;
  EXPECT_NE(report.find("reference 3 for b outside [-1, 1], clamped to 1"), std::string::npos) << report;
  EXPECT_EQ(report.find("1.505"), std::string::npos) << report;
  EXPECT_EQ(guard.summary(), "refused references: 3 non-finite (held), 2 out of limits (clamped), 0 of wrong size");
}

TEST(ReferenceGuardTest, RefusesAWrongSizeAsAWhole) {
  ReferenceGuard guard({"a", "b"}, {-1.0, -1.0}, {1.0, 1.0});
  std::vector<double> accepted{0.1, 0.2};
  testing::internal::CaptureStderr();
  guard.filter({0.5}, accepted, 0.0);
  testing::internal::GetCapturedStderr();
  EXPECT_EQ(accepted, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(guard.wrongSizeCount(), 1);
}

}  // namespace
}  // namespace sot::simulator
