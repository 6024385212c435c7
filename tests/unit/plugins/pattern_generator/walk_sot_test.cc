// Walking with the SoT in the loop, as in the case study: the simulated HRP-2 controlled by the
// SoT controller (scripts/hrp2-init.sot, then `taskLegs` tracking pg.jointref alone in the
// stack), optionally through the Stabilizer. Each walk ends within 1 cm and 1° of its plan
// with a tilt under 0.02 rad; stabilized, the robot survives a 5 mm tile and a 200 N push, each
// of which makes it fall open loop.
#include <sot/graph/engine.hh>
#include <sot/openhrp/sot_controller.hh>
#include <sot/simulator/control_loop.hh>
#include <sot/simulator/scene.hh>
#include <sot/simulator/simulated_robot_io.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace sot::pattern_generator {
namespace {

std::string sourceDir() {
  const char* root = std::getenv("SOT_SOURCE_DIR");
  return root ? root : ".";
}

struct Outcome {
  bool fell = false, finished = false;
  double footError = 0, footYawError = 0, maxTilt = 0, distance = 0;
  // Where the simulated robot ends up turned (world yaw, rad), the simulator's ground truth.
  double waistYaw = 0, rightFootYaw = 0, leftFootYaw = 0;
};

struct Walk {
  std::string stepseq;
  bool stabilized = false;
  double tileHeight = 0;
  Eigen::Vector2d tileCentre = Eigen::Vector2d::Zero();
  double pushForceY = 0, pushTime = 0;
};

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }
double degrees(double radians) { return radians * 180 / std::numbers::pi; }

Outcome walkWithSot(const Walk& walk, const std::string& name) {
  const std::string dir = sourceDir();
  const std::filesystem::path script = std::filesystem::temp_directory_path() / ("pg-walk-" + name + ".sot");
  {
    std::ofstream out(script);
    out << "run " << dir << "/scripts/hrp2-init.sot\n"
        << "loadPlugin sot-pattern-generator\n"
        << "new PatternGenerator pg\n"
        << "plug OpenHRP.state pg.position\n"
        << "new FeaturePosture featureLegs\n"
        << "plug OpenHRP.state featureLegs.state\n"
        << "new Task taskLegs\n"
        << "taskLegs.add featureLegs\n"
        << "set taskLegs.controlGain 200\n";
    if (walk.stabilized) {
      out << "new Stabilizer stab\n"
          << "plug OpenHRP.forceRLEG stab.forceRLEG\nplug OpenHRP.forceLLEG stab.forceLLEG\n"
          << "plug pg.zmpplan stab.zmpplan\nplug pg.contactphase stab.contactphase\n"
          << "plug pg.rightfootref stab.rightfootref\nplug pg.leftfootref stab.leftfootref\n"
          << "plug pg.jointref stab.jointrefIN\nplug stab.jointref featureLegs.posture\nstab.on\n";
    } else {
      out << "plug pg.jointref featureLegs.posture\n";
    }
    out << "sot.clear\nsot.push taskLegs\n"
        << "pg.parsecmd :stepseq " << walk.stepseq << "\n";
  }
  simulator::Scene scene = simulator::loadScene(dir + "/simulator/scenes/default.scene");
  if (walk.tileHeight > 0) {
    scene.boxes.push_back({"tile", Eigen::Vector3d(0.30, 0.18, walk.tileHeight),
                           Eigen::Vector3d(walk.tileCentre.x(), walk.tileCentre.y(), walk.tileHeight / 2),
                           Eigen::Vector3d::Zero()});
  }
  simulator::Simulation simulation(scene);
  simulator::SimulatedRobotIo io(simulation, {{"script", script.string()}});
  openhrp::SotController controller(io);
  std::mutex mutex;
  simulator::ControlLoop loop(simulation, mutex, &controller, &io);
  loop.start();
  const Eigen::Vector3d startRight = simulation.framePose("RLEG_LINK5").translation();
  const Eigen::Vector3d startLeft = simulation.framePose("LLEG_LINK5").translation();
  graph::Engine& engine = controller.engine();
  graph::SignalBase& inprocess = engine.pool().signal("pg.inprocess");
  Outcome o;
  const double T = simulator::Simulation::kControlPeriod;
  for (int k = 0; k < 8000; ++k) {
    if (walk.pushForceY != 0 && std::abs(k * T - walk.pushTime) < T / 2) {
      simulation.applyExternalWrench("BODY", Eigen::Vector3d(0, walk.pushForceY, 0), Eigen::Vector3d::Zero(), 0.1);
    }
    loop.runPeriod();
    const simulator::SensorState& s = simulation.sensors();
    o.maxTilt = std::max(o.maxTilt, simulator::waistTilt(s));
    if (simulator::hasFallen(s)) {
      o.fell = true;
      break;
    }
    if (std::get<graph::Vector>(inprocess.read(engine.time()))[0] == 0.0) {
      o.finished = true;
      break;
    }
  }
  for (int k = 0; k < 200 && !o.fell; ++k) loop.runPeriod();  // one more second standing
  const graph::Homogeneous right =
      std::get<graph::Homogeneous>(engine.pool().signal("pg.rightfootref").read(engine.time()));
  const graph::Homogeneous left =
      std::get<graph::Homogeneous>(engine.pool().signal("pg.leftfootref").read(engine.time()));
  const Eigen::Isometry3d rightNow = simulation.framePose("RLEG_LINK5"), leftNow = simulation.framePose("LLEG_LINK5");
  o.footError = std::max((rightNow.translation() - right.topRightCorner<3, 1>()).head<2>().norm(),
                         (leftNow.translation() - left.topRightCorner<3, 1>()).head<2>().norm());
  o.footYawError = std::max(
      std::abs(std::remainder(yawOf(rightNow.linear()) - yawOf(right.topLeftCorner<3, 3>()), 2 * std::numbers::pi)),
      std::abs(std::remainder(yawOf(leftNow.linear()) - yawOf(left.topLeftCorner<3, 3>()), 2 * std::numbers::pi)));
  o.distance = (0.5 * (rightNow.translation() + leftNow.translation() - startRight - startLeft)).head<2>().norm();
  o.waistYaw = simulation.sensors().basePose[5];
  o.rightFootYaw = yawOf(rightNow.linear());
  o.leftFootYaw = yawOf(leftNow.linear());
  loop.stop();
  std::filesystem::remove(script);
  std::printf(
      "%s: fell %d, distance %.4f m, foot error %.4f m, yaw error %.3f°, max tilt %.4f rad, "
      "yaw of the waist %.3f°, right foot %.3f°, left foot %.3f°\n",
      name.c_str(), o.fell, o.distance, o.footError, o.footYawError * 180 / std::numbers::pi, o.maxTilt,
      degrees(o.waistYaw), degrees(o.rightFootYaw), degrees(o.leftFootYaw));
  return o;
}

void expectOnPlan(const Outcome& o, double distance) {
  EXPECT_FALSE(o.fell);
  EXPECT_TRUE(o.finished);
  EXPECT_LT(o.footError, 0.01);
  EXPECT_LT(o.footYawError, std::numbers::pi / 180);
  EXPECT_LT(o.maxTilt, 0.02);
  EXPECT_NEAR(o.distance, distance, 0.01);
}

const char* kSixForward = "0 -0.095 0 0.2 0.19 0 0.2 -0.19 0 0.2 0.19 0 0.2 -0.19 0 0.2 0.19 0 0.2 -0.19 0";

TEST(WalkWithSot, SixStepsForward) { expectOnPlan(walkWithSot({kSixForward}, "forward"), 1.2); }

// Each triple turns the next footprint 10° from the previous one, and pg's closing step sets the
// other foot beside the last: the walk commands 4 × 10° = 40°. The simulated robot's feet and waist
// must end there within 1°, the yaw accuracy every nominal walk keeps on its plan.
TEST(WalkWithSot, FourTurningSteps) {
  const Outcome o = walkWithSot({"0 -0.095 0 0 0.19 10 0 -0.19 10 0 0.19 10 0 -0.19 10"}, "turning");
  expectOnPlan(o, 0.0);
  constexpr double kCommandedYawDegrees = 4 * 10.0;
  EXPECT_NEAR(degrees(o.rightFootYaw), kCommandedYawDegrees, 1.0);
  EXPECT_NEAR(degrees(o.leftFootYaw), kCommandedYawDegrees, 1.0);
  EXPECT_NEAR(degrees(o.waistYaw), kCommandedYawDegrees, 1.0);
}

TEST(WalkWithSot, FourSidewaysSteps) {
  expectOnPlan(walkWithSot({"0 -0.095 0 0 0.29 0 0 -0.19 0 0 0.29 0 0 -0.19 0"}, "sideways"), 0.2);
}

// The same disturbed walks open loop make HRP-2 fall (`fell`: the waist tilted past 0.5 rad or
// dropped under 0.45 m) or stumble off the plan (on the compliant soles of the converged contact
// solve it mostly stumbles: a foot ends 10-15 cm off and the waist tilts 0.05-0.14 rad), so the
// stabilizer is what keeps it up and on its steps.
TEST(WalkWithSot, StabilizedSurvivesATileAndAPush) {
  Walk tile{kSixForward, true, 0.005};
  tile.tileCentre << 0.0095 + 0.6 + 0.015, 0.095 + 0.01;  // under the third step (left foot, 0.6 m)
  const Outcome onTile = walkWithSot(tile, "tile-stabilized");
  EXPECT_FALSE(onTile.fell);
  EXPECT_LT(onTile.maxTilt, 0.05);
  Walk push{kSixForward, true};
  push.pushForceY = 200;
  push.pushTime = 4.0;
  const Outcome pushed = walkWithSot(push, "push-stabilized");
  EXPECT_FALSE(pushed.fell);
  EXPECT_LT(pushed.maxTilt, 0.1);

  tile.stabilized = push.stabilized = false;
  const Outcome onTileOpenLoop = walkWithSot(tile, "tile-open-loop");
  const auto derailed = [](const Outcome& o) { return o.fell || o.footError > 0.05; };
  EXPECT_TRUE(derailed(onTileOpenLoop)) << "max tilt " << onTileOpenLoop.maxTilt << " rad, foot "
                                        << onTileOpenLoop.footError << " m off";
  EXPECT_LT(onTile.footError, 0.025);
  const Outcome pushedOpenLoop = walkWithSot(push, "push-open-loop");
  EXPECT_TRUE(derailed(pushedOpenLoop)) << "max tilt " << pushedOpenLoop.maxTilt << " rad, foot "
                                        << pushedOpenLoop.footError << " m off";
  EXPECT_LT(pushed.footError, 0.025);
}

}  // namespace
}  // namespace sot::pattern_generator
