// Led by the hand (tests/common/led_by_hand_run.hh): a person holding both wrists of the simulated
// HRP-2 walks 1.0 m backwards, turns 30° about the point it has led the robot to, and stops. The
// robot, told nothing but the pull on its hands (scripts/led-by-hand.sot), follows: checked on the
// simulator's truth. The quick lead (1.0 m in 6 s) is met at three timings (the person setting off
// up to 0.35 s later, against the grip and pg's looks at the velocity), so that a pass is not the
// luck of one.
#include <gtest/gtest.h>

#include <cstdio>

#include "led_by_hand_run.hh"

namespace sot {
namespace {

struct LeadCase {
  testing::Lead lead;
  const char* label;
};

class LedByHand : public ::testing::TestWithParam<LeadCase> {};

TEST_P(LedByHand, Hrp2FollowsAPersonWhoWalksOffTurnsAndStops) {
  const testing::Outcome o = testing::ledByHand(GetParam().lead);
  std::printf(
      "%s: fell %d, walk over %d, walked %.3f m, feet %.3f m and %.1f deg from where led, pull at most %.1f N at %.2f "
      "s, max tilt "
      "%.3f rad at %.2f s, %d steps, %d after the lead stopped asking\n",
      GetParam().lead.name, o.fell, o.stopped, o.distance, o.positionError, o.yawErrorDegrees, o.maxForce,
      o.maxForceTime, o.maxTilt, o.maxTiltTime, o.steps, o.stepsAfterStill);
  EXPECT_FALSE(o.fell);
  EXPECT_LT(o.maxTilt, 0.1);
  EXPECT_LT(o.positionError, 0.15);
  EXPECT_LT(o.yawErrorDegrees, 10);
  EXPECT_LT(o.maxForce, 40);
  EXPECT_GT(o.steps, 6);  // it walked: 1 m takes steps of at most 0.15 m
  // The person stops: the robot stops within a step and the walk ends in double support.
  EXPECT_GE(o.stillAt, 0);
  EXPECT_LE(o.stepsAfterStill, 1);
  EXPECT_TRUE(o.stopped);
}

INSTANTIATE_TEST_SUITE_P(Leads, LedByHand,
                         ::testing::Values(LeadCase{{"1.0 m in 6 s, then 30 deg", 1.0, 6, 30}, "Quick"},
                                           LeadCase{{"1.0 m in 6 s, then 30 deg, setting off 0.175 s later", 1.0, 6, 30,
                                                     testing::kWalkStart + 0.175},
                                                    "QuickSetOffLater"},
                                           LeadCase{{"1.0 m in 6 s, then 30 deg, setting off 0.35 s later", 1.0, 6, 30,
                                                     testing::kWalkStart + 0.35},
                                                    "QuickSetOffLaterStill"},
                                           LeadCase{{"1.0 m in 10 s, then 30 deg", 1.0, 10, 30}, "Slower"}),
                         [](const ::testing::TestParamInfo<LeadCase>& info) { return std::string(info.param.label); });

}  // namespace
}  // namespace sot
