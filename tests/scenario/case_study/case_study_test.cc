// The case study (docs/case-study.md), every part its own process over a real omniNames: the
// simulator runs HRP-2 under the SoT (scripts/case-study.sot), sot-decision asks sot-planner
// for the footsteps to the person, sends them to pg, polls pg.inprocess and, once the walk is
// over, runs scripts/interact.sot; the scene's person then holds both wrists, pulls them 8 cm
// towards itself, lets them come back and lifts them 5 cm. What is claimed of the robot is checked
// on the simulator's log (the robot as Bullet has it, simulated_robot.hh); pg's plan and the
// decision server's transitions come from the tracer of the init script and its output.
#include "simulated_robot.hh"

#include <sot/client/coshell_client.hh>
#include <sot/coshell/orb_arguments.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <thread>

namespace sot::testing {
namespace {

using namespace std::chrono_literals;

constexpr double kDuration = 20.0;   // robot seconds of the run
constexpr double kWalkLength = 0.7;  // the person at 1.2 m, the robot to stop 0.5 m from them

std::string source(const std::string& relative) { return std::string(std::getenv("SOT_SOURCE_DIR")) + "/" + relative; }

// When the simulator says the person took hold of `frame` ("t=11.145 s: the person takes hold of
// RARM_FORCE_SENSOR"); NaN if it did not.
double holdTime(const std::string& output, const std::string& frame) {
  const std::size_t end = output.find(" s: the person takes hold of " + frame);
  if (end == std::string::npos) return std::nan("");
  const std::size_t start = output.rfind("t=", end);
  return std::stod(output.substr(start + 2, end - start - 2));
}

// The robot time of a transition in sot-decision's output ("t = 8.055 s  WALKING -> SWITCHING").
double transitionTime(const std::string& output, const std::string& transition) {
  const std::size_t end = output.find(" s  " + transition);
  const std::size_t start = output.rfind("t = ", end);
  if (end == std::string::npos || start == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::stod(output.substr(start + 4, end - start - 4));
}

TEST(CaseStudy, WalksToThePersonThenTheWristsComply) {
  NamingService naming;
  TemporaryDirectory directory;
  const std::string logPath = (directory.path() / "trace.csv").string();
  const std::string signalsPath = (directory.path() / "signals.csv").string();

  ChildProcess planner({binary("bin/sot-planner"), "--naming", naming.hostPort()});
  // Paced at wall time, as in the demo: the decision server's start-up and polling then take the
  // robot time they take on the robot (run as fast as it can, the simulation outruns them).
  ChildProcess simulator({binary("bin/sot-simulator"), "--realtime", "--naming", naming.hostPort(), "--scene",
                          source("simulator/scenes/case-study.scene"), "--duration", std::to_string(kDuration + 10),
                          "--log", logPath, "--controller", binary("lib/sot-openhrp-controller.so"),
                          "--controller-option", "script=" + source("scripts/case-study.sot"), "--controller-option",
                          "allow-write=" + directory.path().string(), "--controller-option",
                          "naming=" + naming.hostPort()});
  ChildProcess decision({binary("bin/sot-decision"), "--naming", naming.hostPort(), "--person", "1.2,0,180",
                         "--distance", "0.5", "--interaction-script", source("scripts/interact.sot"),
                         "--exit-when-finished"});

  const coshell::OrbArguments orb =
      coshell::splitOrbArguments({"test", "--naming", naming.hostPort()}, coshell::OrbRole::Client);
  client::CoshellClient shell({.orbArguments = orb.orb,
                               .namingService = orb.namingService,
                               .namePath = {"sot", "coshell"},
                               .ior = {},
                               .reconnectTimeout = 30s});

  // The decision server walks the robot there and switches to the interaction by itself.
  ASSERT_EQ(decision.wait(120s), 0) << decision.output() << simulator.output();
  const double walkSent = transitionTime(decision.output(), "PLANNING -> WALKING");
  const double walkOver = transitionTime(decision.output(), "WALKING -> SWITCHING");
  const double switched = transitionTime(decision.output(), "SWITCHING -> INTERACTING");
  ASSERT_FALSE(std::isnan(switched)) << decision.output();
  EXPECT_LT(walkSent, 1.0) << decision.output();
  EXPECT_LE(switched - walkOver, 0.1);
  RecordProperty("walk_over_at_s", std::to_string(walkOver));

  // Until the end of the person's moves, then the tracer's rows.
  double now = 0;
  while ((now = std::stod(shell.runAndRead("get OpenHRP.time"))) < kDuration) std::this_thread::sleep_for(50ms);
  EXPECT_NE(shell.runAndRead("sot.display").find("taskForceLH"), std::string::npos);
  EXPECT_NE(shell.runAndRead("OpenHRP.status").find("held 0 ticks"), std::string::npos);
  shell.runAndRead("tracer.stop");
  shell.runAndRead("tracer.dump " + signalsPath);
  // The loop is not held for the dump: it says "still writing" until it is written.
  while (shell.runAndRead("tracer.wait").rfind("still writing", 0) == 0) std::this_thread::sleep_for(20ms);
  simulator.sendSignal(SIGTERM);
  EXPECT_EQ(simulator.wait(30s), 0) << simulator.output();
  // The person, waiting with its hands out, takes the wrists once they have rested there 4 s (since
  // the walk ended, or since the switch if that moved them): after the switch has put the force
  // tasks in place, and in time for its moves to end within the run.
  // Each hand is taken when it has rested: the two within a fraction of a second.
  const double rightHeld = holdTime(simulator.output(), "RARM_FORCE_SENSOR");
  const double leftHeld = holdTime(simulator.output(), "LARM_FORCE_SENSOR");
  ASSERT_FALSE(std::isnan(rightHeld) || std::isnan(leftHeld)) << simulator.output();
  EXPECT_NEAR(leftHeld, rightHeld, 0.5) << simulator.output();
  for (const double held : {rightHeld, leftHeld}) {
    EXPECT_GT(held, switched) << "the force tasks must be there before the person takes the hands";
    EXPECT_LT(held, switched + 4.0) << simulator.output();
  }
  RecordProperty("person_takes_hold_at_s", std::to_string(rightHeld));

  // The walk, as Bullet has it: the waist 0.7 m ahead, upright all along.
  const CsvTable log(logPath);
  double maxTilt = 0, minHeight = 1;
  for (const auto& row : log.rows) {
    maxTilt = std::max(maxTilt, std::hypot(row[log.column("base_roll")], row[log.column("base_pitch")]));
    minHeight = std::min(minHeight, row[log.column("base_z")]);
  }
  EXPECT_NEAR(log.last("base_x"), kWalkLength, 0.02);
  EXPECT_NEAR(log.last("base_y"), 0.0, 0.02);
  EXPECT_NEAR(log.last("base_yaw"), 0.0, 1.0 * M_PI / 180);
  EXPECT_LT(maxTilt, 0.1);
  EXPECT_GT(minHeight, 0.6);
  RecordProperty("max_tilt_rad", std::to_string(maxTilt));

  // The feet and the wrists as the simulator had them (forward kinematics of the measured joints
  // and waist), against pg's plan from the tracer: the feet where pg planned them once the walk
  // is over (within 1 cm), then not moving while the person pulls (within 3 mm, kFeetStillBound);
  // the wrists following the person's 8 cm pull, coming back, and rising with the 5 cm lift: a
  // stiff arm would hardly move against its 300 N/m spring.
  const CsvTable signals(signalsPath);
  const CsvTable robot = simulatedRobot(logPath, directory.path());
  const double from = switched + 0.01;
  const double end = robot.last("time");
  for (const auto& [foot, reference] : {std::pair{"rleg", "rlegref"}, std::pair{"lleg", "llegref"}}) {
    const double gap = horizontalGap(robot, foot, signals, reference, from);
    EXPECT_LT(gap, kFeetOnPlanBound) << foot;
    RecordProperty(std::string(foot) + "_off_plan_mm", std::to_string(1e3 * gap));
  }
  const double footSlide =
      std::max(largestDisplacement(robot, "rleg", from, end), largestDisplacement(robot, "lleg", from, end));
  EXPECT_LT(footSlide, kFeetStillBound);
  // Each hand's anchor 8 cm ahead since 1 s: the largest pull between 2.5 and 3 s after the grip.
  auto largestPull = [&](const std::string& wrist, double held) {
    double pull = 0;
    for (double t = held + 2.5; t <= held + 3.0; t += 0.005)
      pull = std::max(pull, displacement(robot, wrist, 0, from, t));
    return pull;
  };
  const double rightPull = largestPull("rwrist", rightHeld);
  const double leftPull = largestPull("lwrist", leftHeld);
  EXPECT_GT(rightPull, 0.06);
  EXPECT_GT(leftPull, 0.06);
  EXPECT_NEAR(displacement(robot, "rwrist", 0, from, end), 0.0, 0.015);
  EXPECT_GT(displacement(robot, "rwrist", 2, from, end), 0.035);
  EXPECT_GT(displacement(robot, "lwrist", 2, from, end), 0.035);
  RecordProperty("right_wrist_pull_mm", std::to_string(1e3 * rightPull));
  RecordProperty("feet_slide_during_interaction_mm", std::to_string(1e3 * footSlide));

  // The report of the demo, on the same run, comes to the same verdict.
  std::ofstream(directory.path() / "decision.log") << decision.output();
  ChildProcess report({source("scripts/case-study-report"), directory.path().string()},
                      {"SOT_BIN_DIR=" + binary("bin")});
  ASSERT_EQ(report.wait(60s), 0) << report.output();
  EXPECT_NE(report.output().find("verdict: the robot stayed up and its feet held"), std::string::npos)
      << report.output();
}

// Where the paper ends: after the interaction the person tugs the hands, and sot-decision
// --together (as scripts/demo runs it) puts the robot under the person's lead; the person walks
// 1.0 m backwards in 10 s and turns 30° about the point it led the robot to
// (simulator/scenes/walk-together.scene), and stops. Checked on the simulator's log: the robot
// went where it was led, upright, pulled under 40 N, and the decision server stood it.
TEST(CaseStudy, ThenThePersonLeadsTheRobotByTheHand) {
  NamingService naming;
  TemporaryDirectory directory;
  const std::string logPath = (directory.path() / "trace.csv").string();
  ChildProcess planner({binary("bin/sot-planner"), "--naming", naming.hostPort()});
  ChildProcess simulator({binary("bin/sot-simulator"), "--realtime", "--naming", naming.hostPort(), "--scene",
                          source("simulator/scenes/walk-together.scene"), "--duration", "60", "--log", logPath,
                          "--controller", binary("lib/sot-openhrp-controller.so"), "--controller-option",
                          "script=" + source("scripts/case-study.sot"), "--controller-option",
                          "naming=" + naming.hostPort()});
  ChildProcess decision({binary("bin/sot-decision"), "--naming", naming.hostPort(), "--person", "1.2,0,180",
                         "--distance", "0.5", "--interaction-script", source("scripts/interact.sot"), "--together",
                         source("scripts/walk-with-person.sot"), "--together", source("scripts/led-by-hand.sot"),
                         "--together-pull", "10", "--together-time", "0.3", "--exit-when-finished"});
  ASSERT_EQ(decision.wait(150s), 0) << decision.output() << simulator.output();
  const double joined = transitionTime(decision.output(), "INTERACTING -> JOINING");
  const double together = transitionTime(decision.output(), "JOINING -> WALKING_TOGETHER");
  const double standing = transitionTime(decision.output(), "WALKING_TOGETHER -> STANDING");
  ASSERT_FALSE(std::isnan(joined) || std::isnan(together) || std::isnan(standing)) << decision.output();
  // The person's tug comes 8 s after it took hold, some 18 s into the run.
  EXPECT_GT(joined, 18.0) << decision.output();
  EXPECT_GT(standing, together + 10.0) << decision.output();  // 1 m at the person's pace takes that
  std::this_thread::sleep_for(1s);                            // the robot standing, a second more of the log
  simulator.sendSignal(SIGTERM);
  EXPECT_EQ(simulator.wait(30s), 0) << simulator.output();

  const CsvTable log(logPath);
  const std::size_t time = log.column("time"), x = log.column("base_x"), y = log.column("base_y");
  const std::size_t yaw = log.column("base_yaw");
  double startX = std::nan(""), startY = 0, startYaw = 0, maxTilt = 0, maxTiltTime = 0, minHeight = 1, maxPull = 0;
  double togetherTilt = 0;  // from JOINING on, where the waist follows pg's references
  for (const auto& row : log.rows) {
    const double tilt = std::hypot(row[log.column("base_roll")], row[log.column("base_pitch")]);
    if (tilt > maxTilt) {
      maxTilt = tilt;
      maxTiltTime = row[time];
    }
    minHeight = std::min(minHeight, row[log.column("base_z")]);
    if (row[time] < joined) continue;
    togetherTilt = std::max(togetherTilt, tilt);
    if (std::isnan(startX)) {
      startX = row[x];
      startY = row[y];
      startYaw = row[yaw];
    }
    for (const char* hand : {"RARM", "LARM"}) {
      const std::string person = std::string("person_") + hand + "_FORCE_SENSOR_force_";
      maxPull = std::max(maxPull, std::hypot(row[log.column(person + "x")], row[log.column(person + "y")]));
    }
  }
  ASSERT_FALSE(std::isnan(startX));
  // Led 1 m forward, then turned 30° in place there.
  EXPECT_NEAR(log.last("base_x") - startX, 1.0, 0.15);
  EXPECT_NEAR(log.last("base_y") - startY, 0.0, 0.15);
  EXPECT_NEAR((log.last("base_yaw") - startYaw) * 180 / M_PI, 30.0, 10.0);
  // Over the run, the person's tug during the interaction bends the robot at the hips the most
  // (0.046-0.074 rad in 26 wall-time runs); walking together, a rocking from one sole's edge to the other would show.
  EXPECT_LT(maxTilt, 0.1) << "at " << maxTiltTime << " s\n" << decision.output();
  EXPECT_LT(togetherTilt, 0.05) << decision.output();
  EXPECT_GT(minHeight, 0.6);
  EXPECT_LT(maxPull, 40.0);
  RecordProperty("walked_together_m", std::to_string(log.last("base_x") - startX));
  RecordProperty("turned_deg", std::to_string((log.last("base_yaw") - startYaw) * 180 / M_PI));
  RecordProperty("largest_pull_n", std::to_string(maxPull));
  RecordProperty("max_tilt_rad", std::to_string(maxTilt));
  RecordProperty("max_tilt_walking_together_rad", std::to_string(togetherTilt));
}

}  // namespace
}  // namespace sot::testing
