// The case study on three hosts (three_hosts.hh) with delay and loss on their links: skipped
// (and reported so) where the kernel has no netem.
#include "three_hosts.hh"

#include <gtest/gtest.h>

namespace sot::testing {
namespace {

// 20 ms of delay and 1 % loss on every host's link (netem, where the kernel has it): the case study
// still completes, and the control loop keeps its period: it never waits on the network.
TEST_F(ThreeHosts, DelayAndLossBetweenTheHostsLeaveTheLoopAlone) {
  for (const auto host : {TestHosts::kRobot, TestHosts::kPlanning, TestHosts::kOperator}) {
    if (!hosts_.impair(host, "20ms", "1%")) GTEST_SKIP() << "no netem in this kernel: " << hosts_.lastError();
  }
  const std::string logPath = (directory_.path() / "trace.csv").string();
  const std::string timing = (directory_.path() / "timing.txt").string();
  const auto simulator = startRobot(logPath, timing);
  const auto planner = startPlanner();
  const auto decision = startDecision();
  ASSERT_EQ(decision->wait(180s), 0) << decision->output() << simulator->output();
  simulator->sendSignal(SIGTERM);
  ASSERT_EQ(simulator->wait(30s), 0) << simulator->output();
  expectOneWalkToThePerson(logPath);
  std::ifstream in(timing);
  std::vector<double> compute;
  for (double us, interval; in >> us >> interval;) compute.push_back(us);
  ASSERT_GT(compute.size(), 1000u);
  std::sort(compute.begin(), compute.end());
  EXPECT_LT(compute[compute.size() * 99 / 100], 2500.0);
  RecordProperty("control_p99_us", std::to_string(compute[compute.size() * 99 / 100]));
}

}  // namespace
}  // namespace sot::testing
