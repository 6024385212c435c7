// The SoT as a remote OpenHRP controller, every part its own process over a real omniNames:
// sot-controller (the engine, the init script, the coshell), sot-simulator driving it through
// CORBA, and coshell clients. The wrist task is pushed through the coshell; the robot is checked
// from the simulator's side (its CSV log and its DynamicsSimulator, i.e. Bullet), the task error
// from the controller's side.
#include "../../integration/common/corba_processes.hh"
#include "../../integration/simulator/csv_table.hh"

#include <sot/client/coshell_client.hh>
#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>

#include "OpenHRP.hh"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <thread>

namespace sot::testing {
namespace {

using namespace std::chrono_literals;
using Position = std::array<double, 3>;

constexpr double kDuration = 10.0;        // robot seconds of the run
constexpr double kControlPeriod = 0.005;  // the simulator's control period
constexpr double kPushTime = 0.5;         // when the wrist task is sent
constexpr double kReachWithin = 3.0;      // seconds of robot time for the wrist to get there

std::string source(const std::string& relative) { return std::string(std::getenv("SOT_SOURCE_DIR")) + "/" + relative; }

double distance(const Position& a, const Position& b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

// The robot as the simulator has it, read through its own DynamicsSimulator object.
class SimulatedRobot {
 public:
  explicit SimulatedRobot(const coshell::OrbArguments& orb) : orb_(orb) {}
  // Retries while omniNames starts up and until the simulator has registered.
  bool connect(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      try {
        if (CORBA::is_nil(root_)) root_ = coshell::namingRoot(coshell::initOrb(orb_.orb), orb_.namingService);
        dynamics_ = OpenHRP::DynamicsSimulator::_narrow(coshell::resolveName(root_, {"sot", "DynamicsSimulator"}));
        if (!CORBA::is_nil(dynamics_)) return true;
      } catch (const coshell::CorbaError&) {
        std::this_thread::sleep_for(50ms);
      }
    }
    return false;
  }
  Position position(const char* frame) {
    OpenHRP::DblSequence_var pose;
    dynamics_->getCharacterLinkData("hrp2", frame, OpenHRP::ABS_TRANSFORM, pose.out());
    return {pose[0], pose[1], pose[2]};
  }

 private:
  coshell::OrbArguments orb_;
  CosNaming::NamingContext_var root_;
  OpenHRP::DynamicsSimulator_var dynamics_;
};

class RemoteControllerScenario : public ::testing::Test {
 protected:
  RemoteControllerScenario()
      : orb(coshell::splitOrbArguments({"test", "--naming", naming.hostPort()}, coshell::OrbRole::Client)),
        shell({.orbArguments = orb.orb,
               .namingService = orb.namingService,
               .namePath = {"sot", "coshell"},
               .ior = {},
               .reconnectTimeout = 5s}),
        robot(orb) {}

  // The controller's robot time (OpenHRP.time), read through the coshell.
  double robotTime() { return std::stod(shell.runAndRead("get OpenHRP.time")); }

  // Returns the first robot time read that is at least `time`; NaN if it does not come.
  double waitForRobotTime(double time, std::chrono::milliseconds timeout = 60s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const double now = robotTime();
      if (now >= time) return now;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  bool connectShell(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      try {
        shell.connect();
        return true;
      } catch (const client::ConnectionError&) {
        std::this_thread::sleep_for(50ms);
      }
    }
    return false;
  }

  NamingService naming;
  TemporaryDirectory directory;
  coshell::OrbArguments orb;
  client::CoshellClient shell;
  SimulatedRobot robot;
};

TEST_F(RemoteControllerScenario, StandsReachesAndOutlivesKilledCoshellClients) {
  ChildProcess controller({binary("bin/sot-controller"), "--naming", naming.hostPort(), "--script",
                           source("scripts/hrp2-init.sot"), "--allow-read",
                           source("scripts")});  // the client runs scripts/reach-right-wrist.sot
  ASSERT_TRUE(controller.waitForOutput("controller registered as sot/sot-controller", 30s)) << controller.output();
  const std::string logPath = (directory.path() / "run.csv").string();
  ChildProcess simulator({binary("bin/sot-simulator"), "--naming", naming.hostPort(), "--remote-controller",
                          "sot/sot-controller", "--duration", std::to_string(kDuration), "--realtime", "--log",
                          logPath});
  ASSERT_TRUE(connectShell(60s)) << controller.output() << simulator.output();
  ASSERT_TRUE(robot.connect(30s)) << simulator.output();

  // The wrist task, pushed as an operator would, once the robot has stood for a while.
  const double pushedAfter = waitForRobotTime(kPushTime);
  ASSERT_FALSE(std::isnan(pushedAfter)) << controller.output();
  const Position wrist0 = robot.position("RARM_LINK5");
  const Position rightSole0 = robot.position("RLEG_SOLE");
  const Position leftSole0 = robot.position("LLEG_SOLE");
  shell.run("run " + source("scripts/reach-right-wrist.sot"));

  // Both times are read after the event they stand for, so the measured delay is never shorter.
  double reachedAt = std::numeric_limits<double>::infinity();
  double lastError = std::numeric_limits<double>::infinity();
  while (robotTime() < pushedAfter + kReachWithin + 0.5) {
    try {
      const std::vector<double> error = shell.readVector("featureRarm.error");
      lastError = std::sqrt(std::inner_product(error.begin(), error.end(), error.begin(), 0.0));
    } catch (const client::CommandError&) {
      continue;  // the script has not run yet: featureRarm does not exist
    }
    if (lastError < 0.01) {
      reachedAt = robotTime();
      break;
    }
  }
  EXPECT_LE(reachedAt - pushedAfter, kReachWithin) << "featureRarm.error norm " << lastError;
  RecordProperty("wrist_task_error_under_1cm_after_s", std::to_string(reachedAt - pushedAfter));

  // The wrist as Bullet has it, 3 s after the push: 20 cm forward and 10 cm up from where it was.
  ASSERT_FALSE(std::isnan(waitForRobotTime(pushedAfter + kReachWithin)));
  const Position wrist = robot.position("RARM_LINK5");
  EXPECT_LT(distance(wrist, {wrist0[0] + 0.2, wrist0[1], wrist0[2] + 0.1}), 0.01)
      << wrist[0] - wrist0[0] << " " << wrist[1] - wrist0[1] << " " << wrist[2] - wrist0[2];
  RecordProperty("wrist_from_target_after_3s_mm",
                 std::to_string(1e3 * distance(wrist, {wrist0[0] + 0.2, wrist0[1], wrist0[2] + 0.1})));

  // Clients killed in the middle of a stream of calls (each call waits for a tick, so one is
  // almost always in flight): the loop must not notice.
  const std::string streamPath = (directory.path() / "stream.sot").string();
  {
    std::ofstream stream(streamPath);
    for (int i = 0; i < 20000; ++i) stream << "get OpenHRP.state\n";
  }
  for (int round = 0; round < 3; ++round) {
    ChildProcess client({binary("bin/coshell"), "--naming", naming.hostPort()}, {}, streamPath);
    // A state prints about 300 characters: several kB means dozens of answered calls.
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (client.output().size() < 4096u * static_cast<std::size_t>(round + 1) && client.running() &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(5ms);
    }
    ASSERT_TRUE(client.running()) << client.output();
    ASSERT_GE(client.output().size(), 4096u) << client.output();
    client.sendSignal(SIGKILL);
    EXPECT_EQ(client.wait(5s), 128 + SIGKILL);
  }
  const double afterKills = robotTime();
  EXPECT_FALSE(std::isnan(waitForRobotTime(afterKills + 20 * kControlPeriod, 10s)))
      << "the loop stopped at " << afterKills;

  // Near the end: the controller never held the robot, the feet never moved.
  ASSERT_FALSE(std::isnan(waitForRobotTime(kDuration - 0.5)));
  const std::string status = shell.runAndRead("OpenHRP.status");
  EXPECT_NE(status.find("held 0 ticks"), std::string::npos) << status;
  EXPECT_LT(distance(robot.position("RLEG_SOLE"), rightSole0), 1e-3);
  EXPECT_LT(distance(robot.position("LLEG_SOLE"), leftSole0), 1e-3);

  // The run completes all its periods, and the controller's stop() reports every one of them.
  ASSERT_EQ(simulator.wait(60s), 0) << simulator.output() << controller.output();
  EXPECT_NE(simulator.output().find("simulated 10.000 s"), std::string::npos) << simulator.output();
  const std::string periods =
      "sot-controller: " + std::to_string(static_cast<int>(kDuration / kControlPeriod + 0.5)) + " periods";
  EXPECT_TRUE(controller.waitForOutput(periods, 10s)) << controller.output();
  EXPECT_EQ(controller.output().find("controller stop:"), std::string::npos) << controller.output();

  // The robot stood for the whole run, as the simulator logged it: the waist kept its height
  // throughout, and its attitude until the push (reaching, the stack may lean the waist: no task
  // holds its orientation, and the feet, checked above, stay flat).
  const simulator::testing::CsvTable log(logPath);
  ASSERT_EQ(log.rows.size(), static_cast<std::size_t>(kDuration / kControlPeriod + 0.5) + 1);
  EXPECT_NEAR(log.last("time"), kDuration, 1e-6);
  const std::size_t time = log.column("time"), z = log.column("base_z");
  const std::size_t roll = log.column("base_roll"), pitch = log.column("base_pitch");
  const std::vector<double>& start = log.rows.front();
  double sink = 0, tiltBeforePush = 0, tilt = 0;
  for (const std::vector<double>& row : log.rows) {
    sink = std::max(sink, std::abs(row[z] - start[z]));
    const double rowTilt = std::max(std::abs(row[roll] - start[roll]), std::abs(row[pitch] - start[pitch]));
    tilt = std::max(tilt, rowTilt);
    if (row[time] < pushedAfter) tiltBeforePush = std::max(tiltBeforePush, rowTilt);
  }
  EXPECT_LT(sink, 5e-3);
  EXPECT_LT(tiltBeforePush, 0.5 * M_PI / 180);
  RecordProperty("waist_height_change_mm", std::to_string(sink * 1e3));
  RecordProperty("waist_roll_pitch_before_push_deg", std::to_string(tiltBeforePush * 180 / M_PI));
  RecordProperty("waist_roll_pitch_whole_run_deg", std::to_string(tilt * 180 / M_PI));

  controller.sendSignal(SIGTERM);
  EXPECT_EQ(controller.wait(20s), 0) << controller.output();
  naming.process().sendSignal(SIGTERM);
  naming.process().wait(10s);
}

}  // namespace
}  // namespace sot::testing
