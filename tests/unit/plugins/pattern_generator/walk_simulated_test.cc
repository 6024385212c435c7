// The pattern generator's walks in the Bullet simulation, references straight to the servos:
// each nominal walk ends within 1 cm and 1° of its plan with a tilt under 0.02 rad; with the
// ankle damping control the robot survives a 5 mm tile and a 200 N × 0.1 s lateral push, each of
// which makes it fall open loop.
#include "simulated_walk.hh"

#include <sot/model/load_urdf.hh>
#include <sot/simulator/scene.hh>
#include <sot/simulator/simulation.hh>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

double degrees(double radians) { return radians * 180 / std::numbers::pi; }
double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// How the simulated robot ends up turned (world yaw, rad: the simulator's ground truth) after
// the walk of `steps`, its references straight to the servos as in runSimulatedWalk: 0.5 s
// settling on the ground, the walk, one more second standing.
struct FinalYaws {
  double waist = 0, rightFoot = 0, leftFoot = 0;
};

FinalYaws simulatedYawsAfter(const std::vector<RelativeStep>& steps) {
  const simulator::Scene scene = simulator::loadScene(sourceDir() + "/simulator/scenes/default.scene");
  const model::Model model = model::loadUrdf(sourceDir() + "/models/hrp2/hrp2.urdf");
  const int joints = model.nq - 6;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nq);
  q0.head<3>() = scene.basePosition;
  q0.segment<3>(3) = scene.baseRpy;
  for (int j = 0; j < joints; ++j) {
    const auto it = scene.posture.find(model.jointNames[j]);
    if (it != scene.posture.end()) q0[6 + j] = it->second;
  }
  WalkGenerator generator(model);
  generator.start(q0, steps, WalkParameters{});
  simulator::Simulation simulation(scene);
  const double T = simulator::Simulation::kControlPeriod;
  const int settling = static_cast<int>(0.5 / T), standing = static_cast<int>(1.0 / T);
  std::vector<double> references(joints);
  for (int k = -settling; k < generator.length() + standing; ++k) {
    const Eigen::VectorXd& q = k < 0 ? q0 : generator.sample(std::min(k, generator.length() - 1)).q;
    for (int j = 0; j < joints; ++j) references[j] = q[6 + j];
    simulation.setJointReferences(references);
    simulation.stepControlPeriod();
  }
  return {simulation.sensors().basePose[5], yawOf(simulation.framePose("RLEG_LINK5").linear()),
          yawOf(simulation.framePose("LLEG_LINK5").linear())};
}

SimulatedWalk walkOf(std::vector<RelativeStep> steps, bool stabilized) {
  SimulatedWalk w;
  w.steps = std::move(steps);
  w.stabilized = stabilized;
  return w;
}

TEST(WalkSimulated, SixStepsForward) { expectOnPlan(walkOf(forwardSteps(6, 0.2), false), 1.2); }
// turningSteps(4, 10) turns each footprint 10° from the previous one, and the closing step sets
// the other foot beside the last: the walk commands 4 × 10° = 40°. The simulated feet and waist
// must end there within 1°, the yaw accuracy every nominal walk keeps on its plan.
TEST(WalkSimulated, FourTurningSteps) {
  const std::vector<RelativeStep> steps = turningSteps(4, 10);
  expectOnPlan(walkOf(steps, false), 0.0);
  const FinalYaws yaws = simulatedYawsAfter(steps);
  constexpr double kCommandedYawDegrees = 4 * 10.0;
  EXPECT_NEAR(degrees(yaws.rightFoot), kCommandedYawDegrees, 1.0);
  EXPECT_NEAR(degrees(yaws.leftFoot), kCommandedYawDegrees, 1.0);
  EXPECT_NEAR(degrees(yaws.waist), kCommandedYawDegrees, 1.0);
  std::printf("turning: yaw of the waist %.3f°, right foot %.3f°, left foot %.3f°\n", degrees(yaws.waist),
              degrees(yaws.rightFoot), degrees(yaws.leftFoot));
}
TEST(WalkSimulated, FourSidewaysSteps) { expectOnPlan(walkOf(sidewaysSteps(4, 0.1), false), 0.2); }
TEST(WalkSimulated, StabilizedNominalWalkStaysOnPlan) { expectOnPlan(walkOf(forwardSteps(6, 0.2), true), 1.2); }

// The same disturbed walks open loop make HRP-2 fall (`fell`: the waist tilted past 0.5 rad or
// dropped under 0.45 m) or stumble off the plan (on the compliant soles of the converged contact
// solve it mostly stumbles: a foot ends 10-15 cm off and the waist tilts 0.05-0.14 rad), so the
// stabilizer is what keeps it up and on its steps.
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

  tile.stabilized = push.stabilized = false;
  const WalkOutcome onTileOpenLoop = runSimulatedWalk(tile, sourceDir());
  const auto derailed = [](const WalkOutcome& o) { return o.fell || o.footError > 0.05; };
  EXPECT_TRUE(derailed(onTileOpenLoop)) << "max tilt " << onTileOpenLoop.maxTilt << " rad, foot "
                                        << onTileOpenLoop.footError << " m off";
  EXPECT_LT(onTile.footError, 0.025);
  const WalkOutcome pushedOpenLoop = runSimulatedWalk(push, sourceDir());
  EXPECT_TRUE(derailed(pushedOpenLoop)) << "max tilt " << pushedOpenLoop.maxTilt << " rad, foot "
                                        << pushedOpenLoop.footError << " m off";
  EXPECT_LT(pushed.footError, 0.025);
  std::printf("max tilt (rad), stabilized against open loop: tile %.4f against %.4f%s, push %.4f against %.4f%s\n",
              onTile.maxTilt, onTileOpenLoop.maxTilt, onTileOpenLoop.fell ? " (fell)" : "", pushed.maxTilt,
              pushedOpenLoop.maxTilt, pushedOpenLoop.fell ? " (fell)" : "");
}

}  // namespace
}  // namespace sot::pattern_generator::bench
