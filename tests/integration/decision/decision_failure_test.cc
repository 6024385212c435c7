// Failures of the decision server and the planner over real processes: a script line or a
// command the coshell refuses, a planner that is not there or whose text carries a script line,
// bad requests and bad options.
#include "decision_processes.hh"

#include <sot/coshell/served_object.hh>

#include <atomic>
#include <cmath>
#include <csignal>
#include <numbers>
#include <sstream>
#include <utility>

namespace sot::testing {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A planner in this process answering every request with four sane steps 0.2 m long, and a
// `stepseq` text of another walk (0.1 m) followed by a script line of its own.
class InjectingPlanner final : public POA_PathPlanner::Planner {
 public:
  static constexpr const char* kInjectedLine = "new VectorConstant injected";

  PathPlanner::Plan* planToPose(const PathPlanner::Pose2D&, const PathPlanner::Pose2D&,
                                PathPlanner::FirstFoot) override {
    return plan();
  }
  PathPlanner::Plan* planToPerson(const PathPlanner::Pose2D&, const PathPlanner::Pose2D&, CORBA::Double,
                                  PathPlanner::FirstFoot) override {
    return plan();
  }
  int requests() const { return requests_; }

 private:
  PathPlanner::Plan* plan() {
    ++requests_;
    const PathPlanner::Step steps[] = {
        {0.0095, -0.095, 0}, {0.2, 0.19, 0}, {0.2, -0.19, 0}, {0.2, 0.19, 0}, {0, -0.19, 0}};
    auto* plan = new PathPlanner::Plan;
    plan->steps.length(std::size(steps));
    for (CORBA::ULong i = 0; i < std::size(steps); ++i) plan->steps[i] = steps[i];
    plan->stepseq = CORBA::string_dup((std::string("0.0095 -0.095 0 0.1 0.19 0 0 -0.19 0\n") + kInjectedLine).c_str());
    plan->goal = {0.6, 0, 0};
    return plan;
  }

  std::atomic<int> requests_{0};
};

TEST(DecisionFailureTest, AFailingScriptLineStopsItInTheFailedState) {
  auto server = startServer("sot-server", {"--name", "typo/coshell", "--script", fixture("robot.sot")});
  auto plannerProcess = startServer("sot-planner", {"--name", "typo/planner"});
  client::CoshellClient coshell = coshellClient("typo/coshell");
  // The person, read from the graph: 0.5 m ahead facing the robot, which is where it must stand.
  const int person = coshell.createOutputVectorSignal("person");
  const std::vector<double> pose{0.5, 0, std::numbers::pi};
  coshell.writeOutputVectorSignal(person, pose);
  auto decisionProcess = startServer(
      "sot-decision", {"--name", "typo/decision", "--coshell", "typo/coshell", "--planner", "typo/planner",
                       "--person-signal", "coshell.person", "--interaction-script", fixture("interact-typo.sot")});
  Decision::DecisionServer_var decision = decisionServer("typo/decision");

  const Decision::StatusReport failed = waitForState(decision, Decision::FAILED, std::chrono::seconds(30));
  ASSERT_EQ(failed.state, Decision::FAILED) << decisionProcess->output();
  EXPECT_STREQ(failed.stateName.in(), "FAILED");
  const std::string message = failed.message.in();
  EXPECT_TRUE(message.starts_with(
      "the interaction script failed at `sot.push taskForc`: " + fixture("interact-typo.sot") + ":3: "))
      << message;
  EXPECT_TRUE(contains(message, "did you mean 'taskForce'")) << message;
  EXPECT_STREQ(failed.stepseq.in(), "");
  EXPECT_EQ(failed.polls, 0u);

  const std::vector<Decision::Transition> transitions = history(decision);
  ASSERT_EQ(transitions.size(), 3u);
  EXPECT_EQ(transitions[0].to, Decision::PLANNING);
  EXPECT_EQ(transitions[1].to, Decision::SWITCHING);
  EXPECT_TRUE(contains(transitions[1].reason.in(), "already at (0.000, 0.000, 0.0°): no step to make"))
      << transitions[1].reason.in();
  EXPECT_EQ(transitions[2].from, Decision::SWITCHING);
  EXPECT_EQ(transitions[2].to, Decision::FAILED);
  EXPECT_EQ(std::string(transitions[2].reason.in()), message);

  // Nothing ran after the failing line: taskLegs is removed (line 2), nothing pushed.
  EXPECT_TRUE(contains(coshell.runAndRead("sot.display"), "sot: 0 tasks")) << coshell.runAndRead("sot.display");
  // It stays failed and serving until told to stop.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  Decision::StatusReport_var later = decision->status();
  EXPECT_EQ(later->state, Decision::FAILED);
  EXPECT_EQ(history(decision).size(), 3u);
  decisionProcess->sendSignal(SIGTERM);
  EXPECT_EQ(decisionProcess->wait(std::chrono::seconds(10)), 0) << decisionProcess->output();
  EXPECT_FALSE(isBound("typo/decision"));
}

TEST(DecisionFailureTest, ACommandTheCoshellRefusesIsReportedWithTheCommand) {
  auto server = startServer("sot-server", {"--name", "nopg/coshell", "--script", fixture("robot.sot")});
  auto plannerProcess = startServer("sot-planner", {"--name", "nopg/planner"});
  ChildProcess decision({binary("bin/sot-decision"), "--naming", sharedNamingService().hostPort(), "--name",
                         "nopg/decision", "--coshell", "nopg/coshell", "--planner", "nopg/planner", "--person",
                         "1.2,0,180", "--pg", "walker", "--interaction-script", fixture("interact.sot"),
                         "--exit-when-finished"});
  EXPECT_EQ(decision.wait(std::chrono::seconds(30)), 1) << decision.output();
  const std::string output = decision.output();
  EXPECT_TRUE(contains(output,
                       "PLANNING -> FAILED: `walker.parsecmd :stepseq 0.0095 -0.095 0 0.233333333 0.19 0 "
                       "0.233333333 -0.19 0 0.233333333 0.19 0 0 -0.19 0` failed: "))
      << output;
  EXPECT_TRUE(contains(output, "unknown entity 'walker'")) << output;
  EXPECT_TRUE(contains(output, "finished in FAILED")) << output;
  EXPECT_FALSE(isBound("nopg/decision"));
  // The graph was left alone: taskLegs still in the stack.
  client::CoshellClient coshell = coshellClient("nopg/coshell");
  EXPECT_TRUE(contains(coshell.runAndRead("sot.display"), "1. taskLegs")) << coshell.runAndRead("sot.display");
}

TEST(DecisionFailureTest, APlannersTextIsNeverRunOnlyItsSteps) {
  auto server = startServer("sot-server", {"--name", "hostile/coshell", "--script", fixture("robot.sot")});
  const coshell::OrbArguments serving =
      coshell::splitOrbArguments({"test", "--naming", sharedNamingService().hostPort()}, coshell::OrbRole::Server);
  CORBA::ORB_var orb = coshell::initOrb(serving.orb);
  auto* planner = new InjectingPlanner;
  coshell::ServedObject served(orb, planner, {"hostile", "planner"}, serving.namingService);
  auto decisionProcess = startServer(
      "sot-decision", {"--name", "hostile/decision", "--coshell", "hostile/coshell", "--planner", "hostile/planner",
                       "--person", "1.1,0,180", "--interaction-script", fixture("interact.sot")});
  Decision::DecisionServer_var decision = decisionServer("hostile/decision");

  const Decision::StatusReport done = waitForState(decision, Decision::INTERACTING, std::chrono::seconds(60));
  ASSERT_EQ(done.state, Decision::INTERACTING) << done.message.in() << "\n" << decisionProcess->output();
  EXPECT_EQ(planner->requests(), 1);
  EXPECT_STREQ(done.stepseq.in(), "0.0095 -0.095 0 0.2 0.19 0 0.2 -0.19 0 0.2 0.19 0 0 -0.19 0");
  const std::vector<Decision::Transition> transitions = history(decision);
  ASSERT_EQ(transitions.size(), 4u);
  EXPECT_EQ(transitions[1].to, Decision::WALKING);
  EXPECT_TRUE(contains(transitions[1].reason.in(), "4 steps to (0.600, 0.000, 0.0°)")) << transitions[1].reason.in();

  // The robot walked the steps: both feet 0.6 m ahead, side by side. The line never ran.
  client::CoshellClient coshell = coshellClient("hostile/coshell");
  expectFeetSideBySideAt(coshell, 0.6);
  EXPECT_FALSE(contains(coshell.runAndRead("pool.list"), "injected")) << coshell.runAndRead("pool.list");
  // It is a line the coshell would have run.
  coshell.runAndRead(InjectingPlanner::kInjectedLine);
  EXPECT_TRUE(contains(coshell.runAndRead("pool.list"), "injected")) << coshell.runAndRead("pool.list");

  decisionProcess->sendSignal(SIGTERM);
  EXPECT_EQ(decisionProcess->wait(std::chrono::seconds(10)), 0) << decisionProcess->output();
}

TEST(DecisionFailureTest, AWalkStillInProcessAfterTheTimeoutIsAFailure) {
  auto server = startServer("sot-server", {"--name", "slow/coshell", "--script", fixture("robot.sot")});
  auto plannerProcess = startServer("sot-planner", {"--name", "slow/planner"});
  ChildProcess decision({binary("bin/sot-decision"), "--naming", sharedNamingService().hostPort(), "--name",
                         "slow/decision", "--coshell", "slow/coshell", "--planner", "slow/planner", "--person",
                         "1.2,0,180", "--poll-period", "0.5", "--walk-timeout", "1.2", "--interaction-script",
                         fixture("interact.sot"), "--exit-when-finished"});
  EXPECT_EQ(decision.wait(std::chrono::seconds(30)), 1) << decision.output();
  // Polls at 0.5, 1.0, 1.5 s: the third finds the walk (6 s long) still in process.
  const std::string output = decision.output();
  const std::string failure = "WALKING -> FAILED: pg.inprocess is still 1 after ";
  const std::size_t at = output.find(failure);
  ASSERT_NE(at, std::string::npos) << output;
  std::istringstream rest(output.substr(at + failure.size()));
  double after = 0;
  std::string unit, remainder;
  rest >> after >> unit;
  std::getline(rest, remainder);
  EXPECT_GE(after, 1.5);
  EXPECT_LT(after, 2.5);
  EXPECT_EQ(remainder, " of robot time (the walk timeout is 1.2 s)");
  client::CoshellClient coshell = coshellClient("slow/coshell");
  EXPECT_TRUE(contains(coshell.runAndRead("sot.display"), "1. taskLegs")) << "the script did not run";
}

TEST(DecisionFailureTest, NoPlannerIsAFailureAfterTheConnectTimeout) {
  auto server = startServer("sot-server", {"--name", "alone/coshell", "--script", fixture("robot.sot")});
  ChildProcess decision({binary("bin/sot-decision"), "--naming", sharedNamingService().hostPort(), "--name",
                         "alone/decision", "--coshell", "alone/coshell", "--planner", "alone/planner", "--person",
                         "1.2,0,180", "--connect-timeout", "1", "--interaction-script", fixture("interact.sot"),
                         "--exit-when-finished"});
  EXPECT_EQ(decision.wait(std::chrono::seconds(30)), 1) << decision.output();
  EXPECT_TRUE(
      contains(decision.output(), "STARTING -> FAILED: cannot find the planner: nothing is bound as 'alone/planner'"))
      << decision.output();
}

TEST(PlannerServerTest, PlansOverCorbaAndRefusesBadRequests) {
  auto plannerProcess = startServer("sot-planner", {"--name", "direct/planner", "--max-stride", "0.2"});
  PathPlanner::Planner_var planner = sot::testing::planner("direct/planner");
  const PathPlanner::Pose2D start{0, 0, 0};
  PathPlanner::Plan_var plan = planner->planToPerson(start, {1.2, 0, std::numbers::pi}, 0.5, PathPlanner::RIGHT);
  EXPECT_STREQ(plan->stepseq.in(), "0.0095 0.095 0 0.175 -0.19 0 0.175 0.19 0 0.175 -0.19 0 0.175 0.19 0 0 -0.19 0");
  ASSERT_EQ(plan->steps.length(), 6u);
  EXPECT_DOUBLE_EQ(plan->steps[1].dx, 0.175);
  EXPECT_DOUBLE_EQ(plan->steps[1].dy, -0.19);
  EXPECT_NEAR(plan->goal.x, 0.7, 1e-12);
  EXPECT_NEAR(plan->goal.y, 0, 1e-12);
  EXPECT_NEAR(plan->goal.yaw, 0, 1e-12);
  PathPlanner::Plan_var none = planner->planToPose(start, start, PathPlanner::AUTO);
  EXPECT_EQ(none->steps.length(), 0u);
  EXPECT_STREQ(none->stepseq.in(), "");

  try {
    planner->planToPose({NAN, 0, 0}, start, PathPlanner::AUTO);
    ADD_FAILURE() << "a NaN start was planned";
  } catch (const PathPlanner::PlanningFailed& refused) {
    EXPECT_STREQ(refused.message.in(), "the start pose is not finite: (nan m, 0 m, 0°)");
  }
  try {
    planner->planToPerson(start, {1, 0, 0}, -1, PathPlanner::AUTO);
    ADD_FAILURE() << "a negative distance was planned";
  } catch (const PathPlanner::PlanningFailed& refused) {
    EXPECT_STREQ(refused.message.in(), "the distance to the person must be positive, got -1 m");
  }
  plannerProcess->sendSignal(SIGINT);
  EXPECT_EQ(plannerProcess->wait(std::chrono::seconds(10)), 0) << plannerProcess->output();
  EXPECT_FALSE(isBound("direct/planner"));
}

TEST(DecisionOptionsTest, BadOptionsAreRefusedWithAReason) {
  auto run = [](std::vector<std::string> argv) {
    ChildProcess process(std::move(argv));
    const int status = process.wait(std::chrono::seconds(10));
    return std::make_pair(status, process.output());
  };
  const std::string decision = binary("bin/sot-decision"), planner = binary("bin/sot-planner");
  const std::string script = fixture("interact.sot");
  const auto [help, helpText] = run({decision, "--help"});
  EXPECT_EQ(help, 0);
  EXPECT_TRUE(contains(helpText, "--interaction-script")) << helpText;
  const auto [noPerson, noPersonText] = run({decision, "--interaction-script", script});
  EXPECT_EQ(noPerson, 2);
  EXPECT_TRUE(contains(noPersonText, "give either --person or --person-signal")) << noPersonText;
  const auto [badPerson, badPersonText] = run({decision, "--person", "1,2", "--interaction-script", script});
  EXPECT_EQ(badPerson, 2);
  EXPECT_TRUE(contains(badPersonText, "--person expects X,Y,YAW (m, m, degrees), got '1,2'")) << badPersonText;
  const auto [noScript, noScriptText] =
      run({decision, "--person", "1,0,180", "--interaction-script", "/nonexistent.sot"});
  EXPECT_EQ(noScript, 2);
  EXPECT_TRUE(contains(noScriptText, "cannot read the interaction script '/nonexistent.sot'")) << noScriptText;
  const auto [badFoot, badFootText] =
      run({decision, "--person", "1,0,180", "--first-foot", "middle", "--interaction-script", script});
  EXPECT_EQ(badFoot, 2);
  EXPECT_TRUE(contains(badFootText, "--first-foot expects auto, right or left, got 'middle'")) << badFootText;
  const auto [badTurn, badTurnText] = run({planner, "--max-turn", "100"});
  EXPECT_EQ(badTurn, 2);
  EXPECT_TRUE(contains(badTurnText, "the turn limit must be in (0, 90] degrees, got 100")) << badTurnText;
}

}  // namespace
}  // namespace sot::testing
