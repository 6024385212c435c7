// Walking together over real processes: omniNames, a robot-less sot-server with the real pattern
// generator, sot-planner and sot-decision --together. After the interaction script the decision
// server watches the pull (here an output vector signal the test writes over CORBA, standing for
// the force tasks' wrenches): a pull under the threshold changes nothing; past it for 0.5 s of
// robot time then let go, the walking-together script runs; when the on-line walk is over,
// on-line walking is turned off and the machine stands.
#include "decision_processes.hh"

#include <array>
#include <thread>

namespace sot::testing {
namespace {

TEST(DecisionTogetherTest, APullPastTheThresholdStartsTheWalkTogetherAndItsEndStandsTheRobot) {
  auto server = startServer("sot-server", {"--name", "together/coshell", "--script", fixture("robot.sot")});
  auto plannerProcess = startServer("sot-planner", {"--name", "together/planner"});
  client::CoshellClient coshell = coshellClient("together/coshell");
  const int pull = coshell.createOutputVectorSignal("pull");
  const auto writePull = [&](double fx) {
    const std::array<double, 6> wrench{fx, 0, 40, 0, 0, 0};  // the vertical part is not a pull
    coshell.writeOutputVectorSignal(pull, wrench);
  };
  writePull(0);
  auto decisionProcess =
      startServer("sot-decision", {"--name", "together/decision", "--coshell", "together/coshell", "--planner",
                                   "together/planner", "--person", "1.2,0,180", "--interaction-script",
                                   fixture("interact.sot"), "--together", fixture("together.sot"), "--pull-signals",
                                   "coshell.pull", "--together-pull", "15", "--together-time", "0.5"});
  Decision::DecisionServer_var decision = decisionServer("together/decision");

  const Decision::StatusReport interacting = waitForState(decision, Decision::INTERACTING, std::chrono::seconds(60));
  ASSERT_EQ(interacting.state, Decision::INTERACTING) << interacting.message.in() << "\n" << decisionProcess->output();
  writePull(12);  // under the threshold: still interacting a second later
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const Decision::StatusReport_var stillInteracting = decision->status();
  EXPECT_EQ(stillInteracting->state, Decision::INTERACTING) << decisionProcess->output();
  EXPECT_NE(std::string(stillInteracting->message.in()).find("the pull is 12.0 N"), std::string::npos)
      << stillInteracting->message.in();
  EXPECT_EQ(coshell.readVector("pg.inprocess"), std::vector<double>{0.0});

  writePull(20);  // a tug: past the threshold for 0.5 s, the person leads…
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const Decision::StatusReport_var tugged = decision->status();
  EXPECT_EQ(tugged->state, Decision::INTERACTING) << decisionProcess->output();
  EXPECT_NE(std::string(tugged->message.in()).find("waiting for the hands to be let go"), std::string::npos)
      << tugged->message.in();
  writePull(3);  // …and lets the hands go back
  const Decision::StatusReport together = waitForState(decision, Decision::WALKING_TOGETHER, std::chrono::seconds(10));
  ASSERT_EQ(together.state, Decision::WALKING_TOGETHER) << together.message.in() << "\n" << decisionProcess->output();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(coshell.readVector("pg.inprocess"), std::vector<double>{1.0});  // the script's on-line walk
  EXPECT_EQ(Decision::StatusReport_var(decision->status())->state, Decision::WALKING_TOGETHER);

  coshell.runAndRead("pg.parsecmd :velocity 0 0 0");  // the person stops: the walk closes
  const Decision::StatusReport standing = waitForState(decision, Decision::STANDING, std::chrono::seconds(20));
  ASSERT_EQ(standing.state, Decision::STANDING) << standing.message.in() << "\n" << decisionProcess->output();
  EXPECT_EQ(coshell.readVector("pg.inprocess"), std::vector<double>{0.0});
  // On-line walking is off: a planned walk is taken again.
  EXPECT_NO_THROW(coshell.runAndRead("pg.parsecmd :stepseq 0 -0.095 0 0 0.19 0"));

  const std::vector<Decision::Transition> transitions = history(decision);
  ASSERT_EQ(transitions.size(), 7u);
  const Decision::MachineState expected[3][2] = {{Decision::INTERACTING, Decision::JOINING},
                                                 {Decision::JOINING, Decision::WALKING_TOGETHER},
                                                 {Decision::WALKING_TOGETHER, Decision::STANDING}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(transitions[4 + i].from, expected[i][0]) << i;
    EXPECT_EQ(transitions[4 + i].to, expected[i][1]) << i;
  }
  EXPECT_NE(std::string(transitions[4].reason.in()).find("the person pulled 20.0 N, past 15.0 N"), std::string::npos)
      << transitions[4].reason.in();
  EXPECT_STREQ(standing.stateName.in(), "STANDING");
}

}  // namespace
}  // namespace sot::testing
