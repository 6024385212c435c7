// The pattern generator's walks in the Bullet simulation, references straight to the servos:
// each nominal walk ends within 1 cm and 1° of its plan with a tilt under 0.02 rad; with the
// ankle damping control the robot survives a 5 mm tile and a 200 N × 0.1 s lateral push.
#include "simulated_walk.hh"

#include <gtest/gtest.h>

#include <cstdlib>
#include <numbers>

namespace sot::pattern_generator::bench {
namespace {

std::string sourceDir() {
  const char* root = std::getenv("SOT_SOURCE_DIR");
  return root ? root : ".";
}

void expectOnPlan(const SimulatedWalk& walk, double distance) {
  const WalkOutcome o = runSimulatedWalk(walk, sourceDir());
  EXPECT_FALSE(o.fell) << walk.name;
  EXPECT_LT(o.footError, 0.01) << walk.name;
  EXPECT_LT(o.footYawError, std::numbers::pi / 180) << walk.name;
  EXPECT_LT(o.maxTilt, 0.02) << walk.name;
  EXPECT_NEAR(o.distance, distance, 0.01) << walk.name;
}

SimulatedWalk walkOf(std::vector<RelativeStep> steps, bool stabilized) {
  SimulatedWalk w;
  w.steps = std::move(steps);
  w.stabilized = stabilized;
  return w;
}

TEST(WalkSimulated, SixStepsForward) { expectOnPlan(walkOf(forwardSteps(6, 0.2), false), 1.2); }
TEST(WalkSimulated, FourTurningSteps) { expectOnPlan(walkOf(turningSteps(4, 10), false), 0.0); }
TEST(WalkSimulated, FourSidewaysSteps) { expectOnPlan(walkOf(sidewaysSteps(4, 0.1), false), 0.2); }
TEST(WalkSimulated, StabilizedNominalWalkStaysOnPlan) { expectOnPlan(walkOf(forwardSteps(6, 0.2), true), 1.2); }

TEST(WalkSimulated, StabilizedSurvivesATileAndAPush) {
  SimulatedWalk tile = walkOf(forwardSteps(6, 0.2), true);
  tile.tileHeight = 0.005;
  tile.tileUnder = 3;
  const WalkOutcome onTile = runSimulatedWalk(tile, sourceDir());
  EXPECT_FALSE(onTile.fell);
  EXPECT_LT(onTile.maxTilt, 0.05);
  SimulatedWalk push = walkOf(forwardSteps(6, 0.2), true);
  push.pushForceY = 200;
  push.pushTime = 4.0;
  const WalkOutcome pushed = runSimulatedWalk(push, sourceDir());
  EXPECT_FALSE(pushed.fell);
  EXPECT_LT(pushed.maxTilt, 0.1);
}

}  // namespace
}  // namespace sot::pattern_generator::bench
