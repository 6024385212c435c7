// The SoT controls the simulated HRP-2 in-process: standing, then reaching with the right wrist.
#include <sot/openhrp/sot_controller.hh>
#include <sot/simulator/control_loop.hh>
#include <sot/simulator/scene.hh>
#include <sot/simulator/simulated_robot_io.hh>
#include <sot/simulator/simulation.hh>

#include <gtest/gtest.h>

#include <cstdlib>
#include <mutex>

namespace sot::openhrp {
namespace {

std::string sourcePath(const std::string& relative) {
  return std::string(std::getenv("SOT_SOURCE_DIR")) + "/" + relative;
}

class StandingTest : public ::testing::Test {
 protected:
  StandingTest()
      : scene(simulator::loadScene(sourcePath("simulator/scenes/default.scene"))),
        simulation(scene),
        io(simulation, {{"script", sourcePath("scripts/hrp2-init.sot")}}),
        controller(io),
        loop(simulation, mutex, &controller, &io) {}

  void SetUp() override {
    loop.start();
    rightSole0 = simulation.framePose("RLEG_SOLE").translation();
    leftSole0 = simulation.framePose("LLEG_SOLE").translation();
    waist0 = simulation.framePose("BODY").translation();
  }
  void TearDown() override { loop.stop(); }

  // Runs `seconds` of control, checking the feet and the waist at every period.
  void run(double seconds) {
    const int periods = static_cast<int>(seconds / simulator::Simulation::kControlPeriod + 0.5);
    for (int i = 0; i < periods; ++i) {
      loop.runPeriod();
      footSlide = std::max({footSlide, (simulation.framePose("RLEG_SOLE").translation() - rightSole0).norm(),
                            (simulation.framePose("LLEG_SOLE").translation() - leftSole0).norm()});
      const Eigen::Vector3d com = simulation.centerOfMass();
      const double xMin = std::min(rightSole0.x(), leftSole0.x()) - 0.1056;
      const double xMax = std::max(rightSole0.x(), leftSole0.x()) + 0.1356;
      const double yMin = rightSole0.y() - 0.079;
      const double yMax = leftSole0.y() + 0.079;
      comInside = comInside && com.x() > xMin && com.x() < xMax && com.y() > yMin && com.y() < yMax;
      const Eigen::Matrix3d r = simulation.framePose("BODY").linear();
      tilt = std::max(tilt, std::acos(std::clamp(r(2, 2), -1.0, 1.0)));
    }
  }

  // As a coshell client would: a job posted to the engine, applied at the next tick.
  std::string script(const std::string& text) {
    auto result = controller.engine().post([&, text] { return controller.interpreter().runText(text); });
    run(simulator::Simulation::kControlPeriod);
    return result.get();
  }

  simulator::Scene scene;
  simulator::Simulation simulation;
  simulator::SimulatedRobotIo io;
  SotController controller;
  std::mutex mutex;
  simulator::ControlLoop loop;
  Eigen::Vector3d rightSole0, leftSole0, waist0;
  double footSlide = 0;
  double tilt = 0;
  bool comInside = true;
};

TEST_F(StandingTest, HoldsHrp2StandingForTenSeconds) {
  run(10.0);
  EXPECT_LT(footSlide, 1e-3);
  EXPECT_LT(std::abs(simulation.framePose("BODY").translation().z() - waist0.z()), 5e-3);
  EXPECT_LT(tilt, 0.5 * M_PI / 180);
  EXPECT_TRUE(comInside);
  EXPECT_EQ(controller.device().heldTicks(), 0u) << controller.device().lastHoldReason();
  EXPECT_EQ(controller.engine().tickErrors(), 0u) << controller.engine().lastTickError();
}

TEST_F(StandingTest, ReachesARightWristTargetWithinOneCentimetreInThreeSeconds) {
  run(0.5);
  const Eigen::Vector3d target = simulation.framePose("RARM_LINK5").translation() + Eigen::Vector3d(0.2, 0, 0.1);
  auto posted = controller.engine().post(
      [&] { return controller.interpreter().runFile(sourcePath("scripts/reach-right-wrist.sot")); });
  run(3.0);
  ASSERT_EQ(posted.wait_for(std::chrono::seconds(0)), std::future_status::ready);
  posted.get();
  const double error = (simulation.framePose("RARM_LINK5").translation() - target).norm();
  EXPECT_LT(error, 0.01);
  EXPECT_LT(footSlide, 1e-3);
  EXPECT_TRUE(comInside);
  EXPECT_EQ(controller.device().heldTicks(), 0u) << controller.device().lastHoldReason();
}

TEST_F(StandingTest, AFailingScriptLineLeavesTheRobotStandingAndTheGraphUnchanged) {
  run(0.5);
  const std::string before = script("pool.list\nsot.signals\ndyn.signals\nfeatureCom.signals");
  EXPECT_THROW(script("new Task taskX\nplug dyn.com taskX.nothing"), script::ScriptError);
  // The first line took effect (a script stops at the failing line), the second changed nothing.
  script("destroy taskX");
  const std::string after = script("pool.list\nsot.signals\ndyn.signals\nfeatureCom.signals");
  run(1.0);
  EXPECT_EQ(before, after);
  EXPECT_LT(footSlide, 1e-3);
  EXPECT_EQ(controller.device().heldTicks(), 0u);
}

}  // namespace
}  // namespace sot::openhrp
