// The case study on three hosts (test_hosts.hh), the fixture of the multi-host tests: omniNames
// and the simulator with the SoT on the robot host, sot-planner and sot-decision on the planning
// host, coshell clients on the operator host; every server listens on its host's address
// (--listen) and is found through the robot host's naming service. What is claimed of the robot
// is checked on the simulator's log.
#pragma once

#include "../../integration/simulator/csv_table.hh"
#include "test_hosts.hh"

#include <source_tree.hh>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

namespace sot::testing {

using namespace std::chrono_literals;
using simulator::testing::CsvTable;
using test::sourceTreePath;

inline constexpr const char* kNamingPort = "2809";  // each host has its own ports

class ThreeHosts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!hosts_.available()) GTEST_SKIP() << hosts_.why();
    naming_ = robotHost() + ":" + kNamingPort;
    startNaming();
  }

  static std::string robotHost() { return TestHosts::address(TestHosts::kRobot); }

  void startNaming() {
    namingData_.emplace();
    omniNames_ = std::make_unique<ChildProcess>(hosts_.on(
        TestHosts::kRobot, {"/usr/bin/omniNames", "-start", kNamingPort, "-always", "-datadir",
                            namingData_->path().string(), "-errlog", (namingData_->path() / "errors.log").string(),
                            "-ORBendPoint", "giop:tcp:" + robotHost() + ":" + kNamingPort}));
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (!listening(omniNames_->pid(), std::stoi(kNamingPort))) {
      ASSERT_LT(std::chrono::steady_clock::now(), deadline) << omniNames_->output();
      std::this_thread::sleep_for(20ms);
    }
  }

  // The coshell CLI on the operator host: its output, or nothing if it failed.
  std::optional<std::string> operatorCommand(const std::vector<std::string>& commands, const std::string& wait = "10") {
    std::vector<std::string> argv{binary("bin/coshell"), "--naming", naming_, "--wait", wait};
    for (const std::string& command : commands) argv.insert(argv.end(), {"-c", command});
    ChildProcess client(hosts_.on(TestHosts::kOperator, argv));
    if (client.wait(60s) != 0) {
      lastFailure_ = client.output();
      return std::nullopt;
    }
    return client.output();
  }

  double robotTime() {
    const std::optional<std::string> time = operatorCommand({"get OpenHRP.time"});
    return time ? std::stod(*time) : std::nan("");
  }

  // The simulator with the SoT on the robot host, answering the operator host's coshell.
  std::unique_ptr<ChildProcess> startRobot(const std::string& logPath, const std::string& timing = "") {
    std::vector<std::string> argv{binary("bin/sot-simulator"),
                                  "--realtime",
                                  "--naming",
                                  naming_,
                                  "--listen",
                                  robotHost(),
                                  "--scene",
                                  sourceTreePath("simulator/scenes/case-study.scene"),
                                  "--duration",
                                  "60",
                                  "--log",
                                  logPath,
                                  "--controller",
                                  binary("lib/sot-openhrp-controller.so"),
                                  "--controller-option",
                                  "script=" + sourceTreePath("scripts/case-study.sot"),
                                  "--controller-option",
                                  "naming=" + naming_};
    if (!timing.empty()) argv.insert(argv.end(), {"--controller-option", "timing=" + timing});
    auto simulator = std::make_unique<ChildProcess>(hosts_.on(TestHosts::kRobot, argv));
    // The operator reaches the coshell on the robot host: its reference carries that host's address.
    if (!operatorCommand({"engine.time"}, "30")) ADD_FAILURE() << lastFailure_ << simulator->output();
    return simulator;
  }

  // sot-decision on the planning host, its calls giving up after 2 s (a cut link is noticed soon).
  std::unique_ptr<ChildProcess> startDecision() {
    return std::make_unique<ChildProcess>(hosts_.on(
        TestHosts::kPlanning,
        {binary("bin/sot-decision"), "--naming", naming_, "--listen", TestHosts::address(TestHosts::kPlanning),
         "--call-timeout", "2", "--person", "1.2,0,180", "--distance", "0.5", "--interaction-script",
         sourceTreePath("scripts/interact.sot"), "--exit-when-finished", "--connect-timeout", "30"}));
  }
  std::unique_ptr<ChildProcess> startPlanner() {
    return std::make_unique<ChildProcess>(hosts_.on(
        TestHosts::kPlanning,
        {binary("bin/sot-planner"), "--naming", naming_, "--listen", TestHosts::address(TestHosts::kPlanning)}));
  }

  TestHosts hosts_;  // before the processes: they go first
  std::string naming_, lastFailure_;
  std::optional<TemporaryDirectory> namingData_;
  std::unique_ptr<ChildProcess> omniNames_;
  TemporaryDirectory directory_;
};

// How many of the transitions sot-decision printed as they happened (not those of its final
// report) are `transition`.
inline int transitions(const std::string& output, const std::string& transition) {
  std::istringstream lines(output);
  int count = 0;
  for (std::string line; std::getline(lines, line);)
    count += line.starts_with("sot-decision: t = ") && line.find(transition) != std::string::npos;
  return count;
}

// The walk as Bullet had it: 0.7 m ahead, as on one host (and not 1.4: not sent twice).
inline void expectOneWalkToThePerson(const std::string& logPath) {
  const CsvTable log(logPath);
  EXPECT_NEAR(log.last("base_x"), 0.7, 0.02);
  EXPECT_NEAR(log.last("base_y"), 0.0, 0.02);
}

}  // namespace sot::testing
