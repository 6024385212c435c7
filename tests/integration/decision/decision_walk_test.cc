// The case study's decision over real processes: omniNames, a robot-less sot-server with the
// real pattern generator, sot-planner and sot-decision. The decision server walks the robot to
// the person, polls pg.inprocess every second of robot time, then runs the interaction script.
#include "decision_processes.hh"

#include <csignal>
#include <sstream>

namespace sot::testing {
namespace {

TEST(DecisionWalkTest, WalksToThePersonThenSwitchesToInteraction) {
  auto server = startServer("sot-server", {"--name", "walk/coshell", "--script", fixture("robot.sot")});
  auto plannerProcess = startServer("sot-planner", {"--name", "walk/planner"});
  // The person 1.2 m ahead, facing the robot: the robot stops 0.5 m from them, 0.7 m ahead.
  auto decisionProcess = startServer(
      "sot-decision", {"--name", "walk/decision", "--coshell", "walk/coshell", "--planner", "walk/planner", "--person",
                       "1.2,0,180", "--distance", "0.5", "--interaction-script", fixture("interact.sot")});
  client::CoshellClient coshell = coshellClient("walk/coshell");
  Decision::DecisionServer_var decision = decisionServer("walk/decision");

  const Decision::StatusReport walking = waitForState(decision, Decision::WALKING, std::chrono::seconds(30));
  ASSERT_EQ(walking.state, Decision::WALKING) << walking.message.in() << "\n" << decisionProcess->output();
  EXPECT_EQ(coshell.readVector("pg.inprocess"), std::vector<double>{1.0});
  const Decision::StatusReport done = waitForState(decision, Decision::INTERACTING, std::chrono::seconds(60));
  ASSERT_EQ(done.state, Decision::INTERACTING) << done.message.in() << "\n" << decisionProcess->output();

  EXPECT_STREQ(done.stateName.in(), "INTERACTING");
  EXPECT_STREQ(done.stepseq.in(),
               "0.0095 -0.095 0 0.233333333 0.19 0 0.233333333 -0.19 0 0.233333333 0.19 0 0 -0.19 0");
  const std::vector<Decision::Transition> transitions = history(decision);
  ASSERT_EQ(transitions.size(), 4u);
  const Decision::MachineState expected[4][2] = {{Decision::STARTING, Decision::PLANNING},
                                                 {Decision::PLANNING, Decision::WALKING},
                                                 {Decision::WALKING, Decision::SWITCHING},
                                                 {Decision::SWITCHING, Decision::INTERACTING}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(transitions[i].from, expected[i][0]) << i;
    EXPECT_EQ(transitions[i].to, expected[i][1]) << i;
    EXPECT_GE(transitions[i].robotTime, i == 0 ? 0.0 : transitions[i - 1].robotTime) << i;
  }
  EXPECT_NE(std::string(transitions[1].reason.in()).find("4 steps to (0.700, 0.000, 0.0°)"), std::string::npos)
      << transitions[1].reason.in();

  // Four steps of 0.4 s between 2 s before and 2.5 s after: inprocess falls 6 s of robot time
  // after the :stepseq, and is seen at the first poll after that, polls being 1 s apart.
  const double walk = transitions[2].robotTime - transitions[1].robotTime;
  EXPECT_GE(walk, 6.0 - 0.01);
  EXPECT_LE(walk, 7.0 + 0.25);
  EXPECT_GE(done.polls, 6u);
  EXPECT_LE(done.polls, 7u);
  const double engineTime = std::stod(coshell.runAndRead("engine.time")) * 0.005;
  EXPECT_LE(done.robotTime, engineTime);
  EXPECT_GE(done.robotTime, transitions[3].robotTime);

  // The graph after the script: the legs task gone, the force tasks pushed; the feet 0.7 m ahead.
  const std::string display = coshell.runAndRead("sot.display");
  EXPECT_EQ(display.find("taskLegs"), std::string::npos) << display;
  EXPECT_NE(display.find("1. taskForce:"), std::string::npos) << display;
  EXPECT_NE(display.find("2. taskForceLH:"), std::string::npos) << display;
  EXPECT_EQ(coshell.readVector("pg.inprocess"), std::vector<double>{0.0});
  expectFeetSideBySideAt(coshell, 0.7);

  // SIGTERM: both servers unregister and exit cleanly.
  decisionProcess->sendSignal(SIGTERM);
  plannerProcess->sendSignal(SIGTERM);
  EXPECT_EQ(decisionProcess->wait(std::chrono::seconds(10)), 0) << decisionProcess->output();
  EXPECT_EQ(plannerProcess->wait(std::chrono::seconds(10)), 0) << plannerProcess->output();
  EXPECT_FALSE(isBound("walk/decision"));
  EXPECT_FALSE(isBound("walk/planner"));
  EXPECT_TRUE(isBound("walk/coshell"));
  EXPECT_NE(decisionProcess->output().find("finished in INTERACTING"), std::string::npos) << decisionProcess->output();
}

}  // namespace
}  // namespace sot::testing
