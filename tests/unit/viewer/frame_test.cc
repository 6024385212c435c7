#include <sot/viewer/frame.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace sot::viewer {
namespace {

RobotFrame sampleFrame() {
  RobotFrame frame;
  frame.time = 1.25;
  frame.realTimeFactor = 0.98;
  frame.sampledAt = 1.8e12;
  frame.waist = {0.1, 0.2, 0.65, 0.01, -0.02, 0.3};
  frame.joints = {0.5, -0.25, 1.5};
  for (int k = 0; k < 24; ++k) frame.wrenches[k] = k - 12;
  PersonView person;
  person.hand = {1, 2, 3};
  person.held = {4, 5, 6};
  person.force = {7, 8, 9};
  person.holding = true;
  frame.persons = {person, PersonView{}};
  frame.signals = {{"dyn.com", {0.01, 0.0, 0.8}}, {"pg.footprints", {}}};
  return frame;
}

TEST(ViewerFrameTest, TheLayoutIsTheDocumentedOne) {
  const std::string bytes = encodeFrame(sampleFrame());
  ASSERT_EQ(bytes.size() % 8, 0u);
  std::vector<double> values(bytes.size() / 8);
  std::memcpy(values.data(), bytes.data(), bytes.size());
  // kind, time, factor, sampled, waist (6), J, joints (3), wrenches (24), P, persons (2 × 10),
  // signals (1 + 3, 1 + 0)
  ASSERT_EQ(values.size(), 4u + 6 + 1 + 3 + 24 + 1 + 20 + 4 + 1);
  EXPECT_EQ(values[0], 1.0);
  EXPECT_EQ(values[1], 1.25);
  EXPECT_EQ(values[2], 0.98);
  EXPECT_EQ(values[3], 1.8e12);
  EXPECT_EQ(values[6], 0.65);
  EXPECT_EQ(values[9], 0.3);
  EXPECT_EQ(values[10], 3.0);
  EXPECT_EQ(values[12], -0.25);
  EXPECT_EQ(values[14], -12.0);
  EXPECT_EQ(values[14 + 23], 11.0);
  EXPECT_EQ(values[38], 2.0);
  EXPECT_EQ(values[39], 1.0);  // first person's hand x
  EXPECT_EQ(values[48], 1.0);  // holding
  EXPECT_EQ(values[58], 0.0);  // the second does not hold
  EXPECT_EQ(values[59], 3.0);  // dyn.com's length
  EXPECT_EQ(values[62], 0.8);
  EXPECT_EQ(values[63], 0.0);  // pg.footprints: empty
}

TEST(ViewerFrameTest, DecodingGivesTheFrameBack) {
  const RobotFrame frame = sampleFrame();
  const RobotFrame back = decodeFrame(encodeFrame(frame), 3, {"dyn.com", "pg.footprints"});
  EXPECT_EQ(back.time, frame.time);
  EXPECT_EQ(back.sampledAt, frame.sampledAt);
  EXPECT_EQ(back.waist, frame.waist);
  EXPECT_EQ(back.joints, frame.joints);
  EXPECT_EQ(back.wrenches, frame.wrenches);
  ASSERT_EQ(back.persons.size(), 2u);
  EXPECT_EQ(back.persons[0].force, frame.persons[0].force);
  EXPECT_TRUE(back.persons[0].holding);
  EXPECT_FALSE(back.persons[1].holding);
  ASSERT_EQ(back.signals.size(), 2u);
  EXPECT_EQ(back.signals[0].value, frame.signals[0].value);
  EXPECT_TRUE(back.signals[1].value.empty());
}

TEST(ViewerFrameTest, AFrameThatDoesNotFitItsLayoutIsRefused) {
  const std::string bytes = encodeFrame(sampleFrame());
  EXPECT_THROW(decodeFrame(bytes, 4, {"dyn.com", "pg.footprints"}), std::invalid_argument);
  EXPECT_THROW(decodeFrame(bytes, 3, {"dyn.com"}), std::invalid_argument);
  EXPECT_THROW(decodeFrame(bytes.substr(0, bytes.size() - 8), 3, {"dyn.com", "pg.footprints"}), std::invalid_argument);
  EXPECT_THROW(decodeFrame(bytes.substr(0, 13), 3, {}), std::invalid_argument);
}

// The angles against a rotation built from them, R = Rz(yaw) Ry(pitch) Rx(roll).
TEST(ViewerFrameTest, RollPitchYawInvertsTheRotation) {
  for (const auto& [roll, pitch, yaw] :
       {std::array{0.1, -0.2, 0.3}, std::array{-1.0, 0.5, -2.5}, std::array{0.0, 0.0, 3.0}}) {
    const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
                 cy = std::cos(yaw), sy = std::sin(yaw);
    const std::array<double, 9> r{cy * cp,
                                  cy * sp * sr - sy * cr,
                                  cy * sp * cr + sy * sr,
                                  sy * cp,
                                  sy * sp * sr + cy * cr,
                                  sy * sp * cr - cy * sr,
                                  -sp,
                                  cp * sr,
                                  cp * cr};
    const std::array<double, 3> angles = rollPitchYaw(r);
    EXPECT_NEAR(angles[0], roll, 1e-12);
    EXPECT_NEAR(angles[1], pitch, 1e-12);
    EXPECT_NEAR(angles[2], yaw, 1e-12);
  }
}

}  // namespace
}  // namespace sot::viewer
