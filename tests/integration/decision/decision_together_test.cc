// Walking together over real processes: omniNames, a robot-less sot-server with the real pattern
// generator, sot-planner and sot-decision --together. After the interaction script the decision
// server watches the pull (here an output vector signal the test writes over CORBA, standing for
// the force tasks' wrenches): a pull under the threshold changes nothing; past it for 0.5 s of
// robot time then let go, the walking-together script runs; a decision server killed then and
// started again carries on watching; when the on-line walk is over, on-line walking is turned
// off and the machine stands.
#include "decision_processes.hh"

#include <array>
#include <csignal>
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
                                   fixture("interact.sot"), "--together", fixture("together.sot"), "--pull-signal",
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
  const std::string firstOutput = decisionProcess->output();

  // Killed mid-walk and started again, the decision server carries on watching the walk together
  // (the stack has the walking-together scripts' tasks): it plans nothing, runs no script.
  decisionProcess->sendSignal(SIGKILL);
  decisionProcess->wait(std::chrono::seconds(10));
  decisionProcess = startServer(
      "sot-decision", {"--name", "together/decision2", "--coshell", "together/coshell", "--planner", "together/planner",
                       "--person", "1.2,0,180", "--interaction-script", fixture("interact.sot"), "--together",
                       fixture("together.sot"), "--pull-signal", "coshell.pull"});
  decision = decisionServer("together/decision2");
  const Decision::StatusReport resumed = waitForState(decision, Decision::WALKING_TOGETHER, std::chrono::seconds(10));
  ASSERT_EQ(resumed.state, Decision::WALKING_TOGETHER) << resumed.message.in() << "\n" << decisionProcess->output();
  EXPECT_NE(decisionProcess->output().find("STARTING -> WALKING_TOGETHER"), std::string::npos)
      << decisionProcess->output();

  coshell.runAndRead("pg.parsecmd :velocity 0 0 0");  // the person stops: the walk closes
  const Decision::StatusReport standing = waitForState(decision, Decision::STANDING, std::chrono::seconds(20));
  ASSERT_EQ(standing.state, Decision::STANDING) << standing.message.in() << "\n" << decisionProcess->output();
  EXPECT_EQ(coshell.readVector("pg.inprocess"), std::vector<double>{0.0});
  // On-line walking is off: a planned walk is taken again.
  EXPECT_NO_THROW(coshell.runAndRead("pg.parsecmd :stepseq 0 -0.095 0 0 0.19 0"));

  // The first server's transitions, as it printed them, and the second's.
  for (const char* transition :
       {"INTERACTING -> JOINING: the person pulled 20.0 N, past 15.0 N", "JOINING -> WALKING_TOGETHER"}) {
    EXPECT_NE(firstOutput.find(transition), std::string::npos) << firstOutput;
  }
  const std::vector<Decision::Transition> transitions = history(decision);
  ASSERT_EQ(transitions.size(), 2u);
  EXPECT_EQ(transitions[0].from, Decision::STARTING);
  EXPECT_EQ(transitions[0].to, Decision::WALKING_TOGETHER);
  EXPECT_EQ(transitions[1].from, Decision::WALKING_TOGETHER);
  EXPECT_EQ(transitions[1].to, Decision::STANDING);
  EXPECT_STREQ(standing.stateName.in(), "STANDING");
}

}  // namespace
}  // namespace sot::testing
