// Led by the hand (tests/common/led_by_hand_run.hh): a person holding both wrists of the simulated
// HRP-2 walks 1.0 m backwards in 10 s, turns 30° about the point it has led the robot to, and
// stops. The robot, told nothing but the pull on its hands (scripts/led-by-hand.sot), follows:
// checked on the simulator's truth.
#include <gtest/gtest.h>

#include <cstdio>

#include "led_by_hand_run.hh"

namespace sot {
namespace {

TEST(LedByHand, Hrp2FollowsAPersonWhoWalksOffTurnsAndStops) {
  const testing::Outcome o = testing::ledByHand({"1.0 m in 10 s, then 30 deg", 1.0, 10, 30});
  std::printf(
      "fell %d, walk over %d, feet %.3f m and %.1f deg from where led, pull at most %.1f N at %.2f s, max tilt %.3f "
      "rad, %d steps, %d after the lead stopped asking\n",
      o.fell, o.stopped, o.positionError, o.yawErrorDegrees, o.maxForce, o.maxForceTime, o.maxTilt, o.steps,
      o.stepsAfterStill);
  EXPECT_FALSE(o.fell);
  EXPECT_LT(o.maxTilt, 0.1);
  EXPECT_LT(o.positionError, 0.15);
  EXPECT_LT(o.yawErrorDegrees, 10);
  EXPECT_LT(o.maxForce, 40);
  EXPECT_GT(o.steps, 8);  // it walked: 1 m takes steps of at most 0.2 m
  // The person stops: the robot stops within a step and the walk ends in double support.
  EXPECT_GE(o.stillAt, 0);
  EXPECT_LE(o.stepsAfterStill, 1);
  EXPECT_TRUE(o.stopped);
}

}  // namespace
}  // namespace sot
