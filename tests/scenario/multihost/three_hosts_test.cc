// The case study on three hosts (three_hosts.hh): run to the end, through a restart of the naming
// service, a cut link to the planning host, and a decision server killed and started again.
#include "../case_study/simulated_robot.hh"
#include "three_hosts.hh"

#include <gtest/gtest.h>

namespace sot::testing {
namespace {

// The number between the last `prefix` before `marker` and `marker` in `output`: the time of a
// line such as "t = 8.105 s  SWITCHING -> INTERACTING" or "t=10.1 s: the person takes hold".
double timeOf(const std::string& output, const std::string& prefix, const std::string& marker) {
  const std::size_t end = output.find(marker);
  const std::size_t start = end == std::string::npos ? std::string::npos : output.rfind(prefix, end);
  if (start == std::string::npos) return std::nan("");
  return std::stod(output.substr(start + prefix.size(), end - start - prefix.size()));
}

TEST_F(ThreeHosts, TheCaseStudyRunsAcrossThemAndTheNamingServiceComesBack) {
  const std::string logPath = (directory_.path() / "trace.csv").string();
  const auto simulatorProcess = startRobot(logPath);
  ChildProcess& simulator = *simulatorProcess;
  const auto plannerProcess = startPlanner();
  ChildProcess& planner = *plannerProcess;
  const auto decisionProcess = startDecision();
  ChildProcess& decision = *decisionProcess;

  // As on one host (the case-study scenario test): the walk, the switch, the interaction.
  ASSERT_EQ(decision.wait(120s), 0) << decision.output() << simulator.output();
  EXPECT_NE(decision.output().find("WALKING -> SWITCHING"), std::string::npos) << decision.output();
  EXPECT_NE(decision.output().find("SWITCHING -> INTERACTING"), std::string::npos) << decision.output();
  const std::optional<std::string> stack = operatorCommand({"sot.display"});
  ASSERT_TRUE(stack) << lastFailure_;
  EXPECT_NE(stack->find("taskForceLH"), std::string::npos) << *stack;
  while (robotTime() < 20.0) std::this_thread::sleep_for(500ms);
  EXPECT_NE(simulator.output().find("the person takes hold of RARM_FORCE_SENSOR"), std::string::npos);

  // The naming service killed and started again, empty: the servers bind their names again, and a
  // new client on the operator host finds the coshell within 2 s.
  omniNames_->sendSignal(SIGKILL);
  ASSERT_EQ(omniNames_->wait(10s), 128 + SIGKILL);
  startNaming();
  const auto restarted = std::chrono::steady_clock::now();
  std::optional<std::string> found;
  while (!(found = operatorCommand({"engine.time"}, "0")) && std::chrono::steady_clock::now() < restarted + 5s)
    std::this_thread::sleep_for(100ms);
  const double foundAfter = std::chrono::duration<double>(std::chrono::steady_clock::now() - restarted).count();
  ASSERT_TRUE(found) << lastFailure_;
  EXPECT_LT(foundAfter, 2.0);
  RecordProperty("found_again_after_s", std::to_string(foundAfter));
  EXPECT_TRUE(operatorCommand({"get OpenHRP.time"}, "0")) << lastFailure_;

  simulator.sendSignal(SIGTERM);
  ASSERT_EQ(simulator.wait(30s), 0) << simulator.output();
  planner.sendSignal(SIGTERM);
  EXPECT_EQ(planner.wait(10s), 0) << planner.output();

  // The walk as Bullet had it: 0.7 m ahead, upright, as on one host.
  const CsvTable log(logPath);
  double maxTilt = 0;
  for (const auto& row : log.rows)
    maxTilt = std::max(maxTilt, std::hypot(row[log.column("base_roll")], row[log.column("base_pitch")]));
  EXPECT_NEAR(log.last("base_x"), 0.7, 0.02);
  EXPECT_NEAR(log.last("base_y"), 0.0, 0.02);
  EXPECT_LT(maxTilt, 0.1);
  RecordProperty("walked_m", std::to_string(log.last("base_x")));

  // The interaction as on one host, on the simulated robot: the right wrist follows the person's
  // 8 cm pull (its largest between 2.5 and 3 s after the grip), the feet stay where they are.
  const double switched = timeOf(decision.output(), "t = ", " s  SWITCHING -> INTERACTING");
  const double held = timeOf(simulator.output(), "t=", " s: the person takes hold of RARM_FORCE_SENSOR");
  ASSERT_FALSE(std::isnan(switched) || std::isnan(held)) << decision.output() << simulator.output();
  const CsvTable robot = simulatedRobot(logPath, directory_.path());
  double pull = 0;
  for (double t = held + 2.5; t <= held + 3.0; t += 0.005)
    pull = std::max(pull, displacement(robot, "rwrist", 0, switched + 0.01, t));
  EXPECT_GT(pull, 0.06);
  const double feet = std::max(largestDisplacement(robot, "rleg", switched + 0.01, robot.last("time")),
                               largestDisplacement(robot, "lleg", switched + 0.01, robot.last("time")));
  EXPECT_LT(feet, kFeetStillBound);
  RecordProperty("right_wrist_pull_mm", std::to_string(1e3 * pull));
  RecordProperty("feet_moved_mm", std::to_string(1e3 * feet));
}

// The planning host's link cut for 3 s in the middle of the walk: the robot walks on and stands;
// the decision server, its calls timing out, tries again, finds the coshell once the link is back
// and switches once the walk is over, sending nothing twice.
TEST_F(ThreeHosts, ACutLinkToThePlanningHostIsSurvived) {
  const std::string logPath = (directory_.path() / "trace.csv").string();
  const auto simulator = startRobot(logPath);
  const auto planner = startPlanner();
  const auto decision = startDecision();
  ASSERT_TRUE(decision->waitForOutput("PLANNING -> WALKING", 60s)) << decision->output();
  std::this_thread::sleep_for(1500ms);
  ASSERT_TRUE(hosts_.setLink(TestHosts::kPlanning, false));
  const double cutAt = robotTime();
  std::this_thread::sleep_for(3s);
  ASSERT_TRUE(hosts_.setLink(TestHosts::kPlanning, true));
  const auto back = std::chrono::steady_clock::now();
  ASSERT_EQ(decision->wait(120s), 0) << decision->output() << simulator->output();
  const std::string output = decision->output();
  EXPECT_NE(output.find("trying again"), std::string::npos) << output;
  EXPECT_NE(output.find("the coshell answers again"), std::string::npos) << output;
  EXPECT_EQ(transitions(output, "PLANNING -> WALKING"), 1) << output;
  EXPECT_EQ(transitions(output, "SWITCHING -> INTERACTING"), 1) << output;
  RecordProperty("link_cut_at_robot_s", std::to_string(cutAt));
  RecordProperty("interacting_after_link_back_s",
                 std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - back).count()));
  const std::optional<std::string> stack = operatorCommand({"sot.display"});
  ASSERT_TRUE(stack) << lastFailure_;
  EXPECT_NE(stack->find("taskForceLH"), std::string::npos) << *stack;
  std::this_thread::sleep_for(1s);
  simulator->sendSignal(SIGTERM);
  ASSERT_EQ(simulator->wait(30s), 0) << simulator->output();
  expectOneWalkToThePerson(logPath);
}

// The decision server killed in the middle of the walk and started again on its host: it finds the
// walk under way, watches it, and switches once it is over.
TEST_F(ThreeHosts, ADecisionServerStartedAgainMidWalkCarriesOn) {
  const std::string logPath = (directory_.path() / "trace.csv").string();
  const auto simulator = startRobot(logPath);
  const auto planner = startPlanner();
  auto decision = startDecision();
  ASSERT_TRUE(decision->waitForOutput("PLANNING -> WALKING", 60s)) << decision->output();
  std::this_thread::sleep_for(1500ms);
  decision->sendSignal(SIGKILL);
  ASSERT_EQ(decision->wait(10s), 128 + SIGKILL);
  decision = startDecision();
  ASSERT_EQ(decision->wait(120s), 0) << decision->output() << simulator->output();
  const std::string output = decision->output();
  EXPECT_NE(output.find("STARTING -> WALKING: pg.inprocess is 1: a walk is under way"), std::string::npos) << output;
  EXPECT_EQ(output.find("PLANNING"), std::string::npos) << output;
  EXPECT_NE(output.find("SWITCHING -> INTERACTING"), std::string::npos) << output;
  // Once more, now that it interacts: nothing is sent at all.
  decision = startDecision();
  ASSERT_EQ(decision->wait(60s), 0) << decision->output();
  EXPECT_NE(decision->output().find("STARTING -> INTERACTING"), std::string::npos) << decision->output();
  simulator->sendSignal(SIGTERM);
  ASSERT_EQ(simulator->wait(30s), 0) << simulator->output();
  expectOneWalkToThePerson(logPath);
}

}  // namespace
}  // namespace sot::testing
