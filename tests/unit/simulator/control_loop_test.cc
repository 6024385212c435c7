// The controller bridge: OpenHRP call order, plugins loaded by path, references guarded.
#include <sot/simulator/control_loop.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <optional>

#include <sot/simulator/controller_library.hh>
#include <sot/simulator/simulated_robot_io.hh>

namespace sot::simulator {
namespace {

std::string sourcePath(const std::string& relative) {
  return std::string(std::getenv("SOT_SOURCE_DIR")) + "/" + relative;
}
std::string binaryPath(const std::string& relative) {
  return std::string(std::getenv("SOT_BINARY_DIR")) + "/" + relative;
}

class RecordingController final : public Controller {
 public:
  explicit RecordingController(RobotIo& io) : io_(io) {}
  void setModelName(const std::string& name) override { calls.push_back("setModelName " + name); }
  void setTimeStep(double seconds) override { calls.push_back("setTimeStep " + std::to_string(seconds)); }
  void initialize() override { calls.push_back("initialize"); }
  void start() override { calls.push_back("start"); }
  void input() override {
    calls.push_back("input");
    inputTimes.push_back(io_.sensors().time);
  }
  void control() override { calls.push_back("control"); }
  void output() override {
    calls.push_back("output");
    if (reference) io_.setJointReferences(*reference);
  }
  void stop() override { calls.push_back("stop"); }

  std::vector<std::string> calls;
  std::vector<double> inputTimes;
  std::optional<std::vector<double>> reference;

 private:
  RobotIo& io_;
};

TEST(ControlLoopTest, CallsTheControllerInOpenHrpOrderBeforeThePhysics) {
  Simulation simulation(loadScene(sourcePath("simulator/scenes/default.scene")));
  std::mutex mutex;
  SimulatedRobotIo io(simulation, {{"answer", "42"}});
  RecordingController controller(io);
  ControlLoop loop(simulation, mutex, &controller, &io);
  loop.start();
  loop.runPeriod();
  loop.runPeriod();
  loop.stop();
  const std::vector<std::string> expected{"setModelName hrp2",
                                          "setTimeStep 0.005000",
                                          "initialize",
                                          "start",
                                          "input",
                                          "control",
                                          "output",
                                          "input",
                                          "control",
                                          "output",
                                          "stop"};
  EXPECT_EQ(controller.calls, expected);
  ASSERT_EQ(controller.inputTimes.size(), 2u);
  EXPECT_NEAR(controller.inputTimes[0], 0.0, 1e-12);
  EXPECT_NEAR(controller.inputTimes[1], 0.005, 1e-12);
  EXPECT_NEAR(simulation.time(), 0.010, 1e-12);
  EXPECT_EQ(io.options().at("answer"), "42");
  EXPECT_EQ(io.jointNames().size(), 30u);
  EXPECT_EQ(io.modelPath(), sourcePath("models/hrp2/hrp2.urdf"));
}

TEST(ControlLoopTest, ReferencesReachTheServosOnlyThroughTheGuard) {
  Simulation simulation(loadScene(sourcePath("simulator/scenes/default.scene")));
  std::mutex mutex;
  SimulatedRobotIo io(simulation, {});
  RecordingController controller(io);
  ControlLoop loop(simulation, mutex, &controller, &io);
  const std::vector<double> start = simulation.jointReferences();
  std::vector<double> reference = start;
  const int knee = simulation.robot().jointIndex("RLEG_JOINT3");
  const int wrist = simulation.robot().jointIndex("LARM_JOINT5");
  reference[knee] = std::nan("");
  reference[wrist] = -50.0;
  controller.reference = reference;
  testing::internal::CaptureStderr();
  loop.start();
  for (int period = 0; period < 40; ++period) loop.runPeriod();
  const std::string report = testing::internal::GetCapturedStderr();
  EXPECT_EQ(simulation.referenceGuard().heldCount(), 40);
  EXPECT_EQ(simulation.referenceGuard().clampedCount(), 40);
  EXPECT_NE(report.find("reference nan for RLEG_JOINT3 refused"), std::string::npos) << report;
  EXPECT_NE(report.find("reference -50 for LARM_JOINT5 outside"), std::string::npos) << report;
  EXPECT_EQ(simulation.jointReferences()[knee], start[knee]);
  EXPECT_EQ(simulation.jointReferences()[wrist], simulation.robot().joints[wrist].lower);
  EXPECT_NEAR(simulation.sensors().jointPositions[knee], start[knee], 1e-3);
}

TEST(ControlLoopTest, APluginHoldsHalfSittingFromAnotherPosture) {
  Scene scene = loadScene(sourcePath("simulator/scenes/default.scene"));
  scene.posture["RARM_JOINT0"] = 0.0;
  scene.posture["HEAD_JOINT1"] = 0.3;
  Simulation simulation(scene);
  std::mutex mutex;
  SimulatedRobotIo io(simulation, {});
  const ControllerLibrary library(binaryPath("lib/hold_posture_controller.so"));
  std::unique_ptr<Controller> controller = library.create(io);
  ControlLoop loop(simulation, mutex, controller.get(), &io);
  loop.start();
  while (simulation.time() < 1.0 - 1e-9) loop.runPeriod();
  loop.stop();
  const auto angle = [&](const char* joint) {
    return simulation.sensors().jointPositions[simulation.robot().jointIndex(joint)];
  };
  EXPECT_NEAR(angle("RARM_JOINT0"), 0.261799, 1e-3);  // docs/architecture.md §5
  EXPECT_NEAR(angle("HEAD_JOINT1"), 0.0, 1e-3);
  EXPECT_NEAR(angle("RLEG_JOINT3"), 0.872665, 1e-3);
  EXPECT_NEAR(simulation.framePose("BODY").translation().z(), 0.6487, 0.005);
}

TEST(ControlLoopTest, WithoutAControllerTheServosHoldTheScenePosture) {
  Simulation simulation(loadScene(sourcePath("simulator/scenes/default.scene")));
  std::mutex mutex;
  ControlLoop loop(simulation, mutex, nullptr, nullptr);
  loop.start();
  const std::vector<double> start = simulation.sensors().jointPositions;
  for (int period = 0; period < 100; ++period) loop.runPeriod();
  for (std::size_t j = 0; j < start.size(); ++j) EXPECT_NEAR(simulation.sensors().jointPositions[j], start[j], 1e-3);
}

TEST(ControllerLibraryTest, ErrorsNameTheLibraryAndTheFactory) {
  try {
    ControllerLibrary library("/nonexistent/controller.so");
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("cannot load controller /nonexistent/controller.so"), std::string::npos);
  }
  const std::string notAController = binaryPath("lib/libsot_simulator.so");
  try {
    ControllerLibrary library(notAController);
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("has no sot_simulator_create_controller"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace sot::simulator
