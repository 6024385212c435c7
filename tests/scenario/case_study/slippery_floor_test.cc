// The case study's checks must be able to fail. HRP-2 stands under the case study's graph
// (scripts/case-study.sot) on a floor of friction 0.05 and is pushed at the waist
// (slippery-floor.scene): its feet slide on the simulated floor while the controller's own model
// (OpenHRP.state, the integral of the velocities it commands, and dyn.* computed from it) keeps
// them still. The checks of the case-study test (simulated_robot.hh) and the verdict of
// scripts/case-study-report must both see the slide.
#include "simulated_robot.hh"

#include <sot/client/coshell_client.hh>
#include <sot/coshell/orb_arguments.hh>

#include <gtest/gtest.h>

#include <thread>

namespace sot::testing {
namespace {

using namespace std::chrono_literals;

std::string source(const std::string& relative) { return std::string(std::getenv("SOT_SOURCE_DIR")) + "/" + relative; }

TEST(CaseStudyChecks, SeeTheFeetSlideOnASlipperyFloor) {
  constexpr double kPushStart = 2.0, kEnd = 5.0;
  NamingService naming;
  TemporaryDirectory directory;
  const std::string logPath = (directory.path() / "trace.csv").string();
  const std::string signalsPath = (directory.path() / "signals.csv").string();
  ChildProcess simulator({binary("bin/sot-simulator"), "--naming", naming.hostPort(), "--scene",
                          source("tests/scenario/case_study/slippery-floor.scene"), "--duration", "60", "--log",
                          logPath, "--controller", binary("lib/sot-openhrp-controller.so"), "--controller-option",
                          "script=" + source("scripts/case-study.sot"), "--controller-option",
                          "allow-write=" + directory.path().string(), "--controller-option",
                          "naming=" + naming.hostPort()});
  const coshell::OrbArguments orb =
      coshell::splitOrbArguments({"test", "--naming", naming.hostPort()}, coshell::OrbRole::Client);
  client::CoshellClient shell({.orbArguments = orb.orb,
                               .namingService = orb.namingService,
                               .namePath = {"sot", "coshell"},
                               .ior = {},
                               .reconnectTimeout = 30s});
  while (std::stod(shell.runAndRead("get OpenHRP.time")) < kEnd) std::this_thread::sleep_for(20ms);
  shell.runAndRead("tracer.stop");
  shell.runAndRead("tracer.dump " + signalsPath);
  // The loop is not held for the dump: it says "still writing" until it is written.
  while (shell.runAndRead("tracer.wait").rfind("still writing", 0) == 0) std::this_thread::sleep_for(20ms);
  simulator.sendSignal(SIGTERM);
  ASSERT_EQ(simulator.wait(30s), 0) << simulator.output();

  const CsvTable robot = simulatedRobot(logPath, directory.path());
  const CsvTable signals(signalsPath);
  const double simulatedSlide =
      std::max(largestDisplacement(robot, "rleg", 1.0, kEnd), largestDisplacement(robot, "lleg", 1.0, kEnd));
  const double believedSlide =
      std::max(largestDisplacement(signals, "rleg", 1.0, kEnd), largestDisplacement(signals, "lleg", 1.0, kEnd));
  EXPECT_GT(simulatedSlide, 10 * kFeetStillBound) << "the push must make the feet slide on the simulated floor";
  EXPECT_LT(believedSlide, kFeetStillBound) << "the controller's model does not see a slide: why it is not checked";
  EXPECT_GT(displacement(robot, "rleg", 0, 1.0, kEnd), 0.0) << "the feet slide along the push";
  RecordProperty("simulated_slide_mm", std::to_string(1e3 * simulatedSlide));
  RecordProperty("believed_slide_mm", std::to_string(1e3 * believedSlide));

  // The report says so, taking the push's start as the start of the interaction.
  ChildProcess report({source("scripts/case-study-report"), "--interaction-from", std::to_string(kPushStart),
                       directory.path().string()},
                      {"SOT_BIN_DIR=" + binary("bin")});
  ASSERT_EQ(report.wait(60s), 0) << report.output();
  EXPECT_NE(report.output().find("verdict: FEET SLID: moved more than 3 mm during the interaction"), std::string::npos)
      << report.output();
  EXPECT_EQ(report.output().find("the robot stayed up and its feet held"), std::string::npos) << report.output();
}

}  // namespace
}  // namespace sot::testing
