// The simulation stops at a diverging physics state: real Bullet driven to blow up by absurd
// loads (scene wrench lines) or fed a NaN force, and the default scene and a fall that never trip.
#include <sot/simulator/simulation.hh>

#include <allocation_counter.hh>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

namespace sot::simulator {
namespace {

std::string defaultScenePath() {
  return std::string(std::getenv("SOT_SOURCE_DIR")) + "/simulator/scenes/default.scene";
}

// The default scene with more lines.
Scene defaultSceneWith(const std::string& lines) {
  std::ifstream file(defaultScenePath());
  std::stringstream text;
  text << file.rdbuf() << lines;
  return parseScene(text.str(), defaultScenePath());
}

// Steps until the physics diverges (or `seconds` pass); the exception's message, "" if none.
std::string divergenceWithin(Simulation& sim, double seconds) {
  try {
    while (sim.time() < seconds - 1e-9) sim.stepControlPeriod();
  } catch (const PhysicsDiverged& diverged) {
    return diverged.what();
  }
  return "";
}

bool finiteSensors(const Simulation& sim) {
  for (const double q : sim.sensors().jointPositions) {
    if (!std::isfinite(q)) return false;
  }
  for (const double v : sim.sensors().jointVelocities) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

TEST(DivergenceTest, AnAbsurdTorqueSpinningAWristStopsTheSimulationForGood) {
  // 10 kN m on the hand for 10 ms: the wrist spins up by 1e4 rad/s in the first 1 ms step.
  Simulation sim(defaultSceneWith("wrench RARM_LINK6 start 1 duration 0.01 force 0 0 0 torque 0 0 1e4\n"));
  const std::string message = divergenceWithin(sim, 2.0);
  std::smatch speed;
  ASSERT_TRUE(std::regex_match(message, speed,
                               std::regex(R"(the physics diverged at t=1\.001 s: joint RARM_JOINT[0-6] velocity )"
                                          R"((-?[0-9.e+]+) rad/s \(bound 1000\))")))
      << message;
  EXPECT_GT(std::abs(std::stod(speed[1])), 5000.0) << message;
  EXPECT_NEAR(sim.time(), 1.001, 1e-9);
  // Stepping has stopped: the same error, no time passes, the sensors of the last sound period.
  EXPECT_NEAR(sim.sensors().time, 1.0, 1e-9);
  EXPECT_TRUE(finiteSensors(sim));
  for (int i = 0; i < 3; ++i) {
    try {
      sim.stepControlPeriod();
      ADD_FAILURE() << "stepped after the divergence";
    } catch (const PhysicsDiverged& again) {
      EXPECT_EQ(again.what(), message);
    }
  }
  EXPECT_NEAR(sim.time(), 1.001, 1e-9);
  EXPECT_TRUE(std::isfinite(sim.framePose("RARM_LINK6").translation().norm()));
}

TEST(DivergenceTest, AnAbsurdForceOnTheWaistIsABaseSpeedOverTheBound) {
  Simulation sim(defaultSceneWith("wrench BODY start 0.5 duration 0.01 force 0 0 1e7\n"));
  const std::string message = divergenceWithin(sim, 1.0);
  EXPECT_TRUE(std::regex_match(
      message, std::regex(R"(the physics diverged at t=0\.501 s: base speed [0-9.]+ m/s \(bound 50\))")))
      << message;
}

TEST(DivergenceTest, ANanForceMakesTheStateNonFinite) {
  Simulation sim(loadScene(defaultScenePath()));
  while (sim.time() < 0.5 - 1e-9) sim.stepControlPeriod();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  sim.applyExternalWrench("RARM_LINK6", Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d::Zero(), 0.1);
  const std::string message = divergenceWithin(sim, 1.0);
  // The whole state is NaN after that step; the base comes first.
  EXPECT_TRUE(std::regex_match(
      message, std::regex(R"(the physics diverged at t=0\.501 s: base position \(-?nan, -?nan, -?nan\) m)")))
      << message;
  EXPECT_TRUE(finiteSensors(sim));
}

TEST(DivergenceTest, ASteadyControlPeriodWithItsChecksAllocatesNothing) {
  Simulation sim(loadScene(defaultScenePath()));
  for (int i = 0; i < 20; ++i) sim.stepControlPeriod();
  const sot::test::AllocationScope scope;
  for (int i = 0; i < 200; ++i) sim.stepControlPeriod();
  EXPECT_EQ(scope.allocations(), 0);
}

TEST(DivergenceTest, TheDefaultSceneAndAFallNeverTrip) {
  Simulation standing(loadScene(defaultScenePath()));
  EXPECT_EQ(divergenceWithin(standing, 5.0), "");
  EXPECT_NEAR(standing.framePose("BODY").translation().z(), 0.6487, 0.005);

  // A 300 N shove at the chest for 0.3 s topples the robot: its joints reach 26 rad/s, its waist
  // 4.8 m/s as it falls (only the feet touch the ground).
  Simulation falling(defaultSceneWith("wrench CHEST_LINK1 start 0.5 duration 0.3 force 300 0 0\n"));
  double fastestJoint = 0;
  try {
    while (falling.time() < 3.0 - 1e-9) {
      falling.stepControlPeriod();
      for (const double v : falling.sensors().jointVelocities) fastestJoint = std::max(fastestJoint, std::abs(v));
    }
  } catch (const PhysicsDiverged& diverged) {
    FAIL() << diverged.what();
  }
  EXPECT_LT(falling.framePose("BODY").translation().z(), 0.3);
  EXPECT_GT(fastestJoint, 10.0);
}

}  // namespace
}  // namespace sot::simulator
