// The simulated HRP-2 under the SoT through faults and abuse: the decision server killed in the
// middle of the walk (the robot finishes the walk and stands), and a soak of 16 coshell clients
// sending 2000 mixed commands each (valid, malformed, oversized, reads) while the robot stands.
// What is claimed of the robot is checked on the simulator's log (simulated_robot.hh).
#include "simulated_robot.hh"

#include <sot/client/coshell_client.hh>
#include <sot/coshell/orb_arguments.hh>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

namespace sot::testing {
namespace {

using namespace std::chrono_literals;

std::string source(const std::string& relative) { return std::string(std::getenv("SOT_SOURCE_DIR")) + "/" + relative; }

// One for the binary: the ORB of a process knows one naming service.
NamingService& naming() {
  static NamingService shared;
  return shared;
}

client::CoshellClient coshellOf(std::chrono::milliseconds reconnect = 30s) {
  const coshell::OrbArguments orb =
      coshell::splitOrbArguments({"test", "--naming", naming().hostPort()}, coshell::OrbRole::Client);
  return client::CoshellClient({.orbArguments = orb.orb,
                                .namingService = orb.namingService,
                                .namePath = {"sot", "coshell"},
                                .ior = {},
                                .reconnectTimeout = reconnect});
}

double robotTime(client::CoshellClient& shell) { return std::stod(shell.runAndRead("get OpenHRP.time")); }

// The largest tilt and the lowest waist of the simulated robot over the whole log.
std::pair<double, double> tiltAndLowestWaist(const CsvTable& log) {
  double tilt = 0, lowest = 1;
  for (const auto& row : log.rows) {
    tilt = std::max(tilt, std::hypot(row[log.column("base_roll")], row[log.column("base_pitch")]));
    lowest = std::min(lowest, row[log.column("base_z")]);
  }
  return {tilt, lowest};
}

// The waist's largest horizontal move between robot times `from` and `to`.
double waistMove(const CsvTable& log, double from, double to) {
  const std::vector<double>& start = rowAt(log, from);
  double largest = 0;
  for (const auto& row : log.rows) {
    const double t = row[log.column("time")];
    if (t < from || t > to) continue;
    largest = std::max(largest, std::hypot(row[log.column("base_x")] - start[log.column("base_x")],
                                           row[log.column("base_y")] - start[log.column("base_y")]));
  }
  return largest;
}

TEST(Faults, TheDecisionServerKilledMidWalkLeavesTheRobotToFinishTheWalkAndStand) {
  TemporaryDirectory directory;
  const std::string logPath = (directory.path() / "trace.csv").string();
  constexpr double kEnd = 13.0;
  ChildProcess planner({binary("bin/sot-planner"), "--naming", naming().hostPort()});
  ChildProcess simulator({binary("bin/sot-simulator"), "--realtime", "--naming", naming().hostPort(), "--scene",
                          source("simulator/scenes/case-study.scene"), "--duration", std::to_string(kEnd + 5), "--log",
                          logPath, "--controller", binary("lib/sot-openhrp-controller.so"), "--controller-option",
                          "script=" + source("scripts/case-study.sot"), "--controller-option",
                          "naming=" + naming().hostPort()});
  ChildProcess decision({binary("bin/sot-decision"), "--naming", naming().hostPort(), "--person", "1.2,0,180",
                         "--distance", "0.5", "--interaction-script", source("scripts/interact.sot")});
  client::CoshellClient shell = coshellOf();

  // Once pg walks, the decision server goes, without a word.
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (shell.readVector("pg.inprocess").at(0) < 0.5) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << decision.output() << simulator.output();
    std::this_thread::sleep_for(20ms);
  }
  const double killedAt = robotTime(shell);
  decision.sendSignal(SIGKILL);
  decision.wait(10s);

  while (robotTime(shell) < kEnd) std::this_thread::sleep_for(50ms);
  EXPECT_EQ(shell.readVector("pg.inprocess").at(0), 0.0) << "the walk must be over";
  EXPECT_EQ(shell.runAndRead("sot.display").find("taskForce"), std::string::npos)
      << "nobody switched to the interaction";
  EXPECT_NE(shell.runAndRead("OpenHRP.status").find("held 0 ticks"), std::string::npos);
  simulator.sendSignal(SIGTERM);
  ASSERT_EQ(simulator.wait(30s), 0) << simulator.output();

  // As Bullet had it: the whole walk, upright, then standing still for the last 3 s.
  const CsvTable log(logPath);
  const auto [tilt, lowest] = tiltAndLowestWaist(log);
  EXPECT_LT(killedAt, 3.0);
  EXPECT_NEAR(log.last("base_x"), 0.7, 0.02);
  EXPECT_NEAR(log.last("base_y"), 0.0, 0.02);
  EXPECT_LT(tilt, 0.1);
  EXPECT_GT(lowest, 0.6);
  const double end = log.last("time");
  EXPECT_LT(waistMove(log, end - 3.0, end), 1e-3);
  const CsvTable robot = simulatedRobot(logPath, directory.path());
  for (const char* foot : {"rleg", "lleg"}) EXPECT_LT(largestDisplacement(robot, foot, end - 3.0, end), 1e-3) << foot;
  RecordProperty("decision_killed_at_s", std::to_string(killedAt));
}

// One soak client's commands, i = 0..kCommands-1, in a fixed mix; returns what went wrong.
constexpr int kClients = 16;
constexpr int kCommands = 2000;

std::string soak(client::CoshellClient& shell, int c) {
  const std::string signal = "soak" + std::to_string(c);
  const int rank = shell.createOutputVectorSignal(signal);
  long lastTime = -1;
  for (int i = 0; i < kCommands; ++i) {
    const std::string where = "client " + std::to_string(c) + ", command " + std::to_string(i) + ": ";
    try {
      switch (i % 5) {
        case 0: {  // a write, read back through the graph: nothing lost, nothing from another client
          const std::vector<double> value{double(c), double(i)};
          shell.writeOutputVectorSignal(rank, value);
          const std::string expected = "[2](" + std::to_string(c) + "," + std::to_string(i) + ")\n";
          const std::string read = shell.runAndRead("get coshell." + signal);
          if (read != expected) return where + "read " + read + " instead of " + expected;
          break;
        }
        case 1: {  // a read answered from the per-tick copy
          const std::vector<double> com = shell.readVector("dyn.com");
          if (com.size() != 3 || !std::isfinite(com[2]) || com[2] < 0.5 || com[2] > 1.0)
            return where + "dyn.com is not a standing robot's";
          break;
        }
        case 2: {  // malformed
          try {
            shell.runAndRead("nosuch" + std::to_string(c) + ".go");
            return where + "a malformed command was accepted";
          } catch (const client::CommandError& error) {
            if (std::string(error.what()).find("unknown entity 'nosuch" + std::to_string(c) + "'") == std::string::npos)
              return where + "unexpected error: " + error.what();
          }
          break;
        }
        case 3: {  // the clock, never backwards
          const long now = std::stol(shell.runAndRead("engine.time"));
          if (now < lastTime) return where + "engine.time went back";
          lastTime = now;
          break;
        }
        default: {  // oversized every 100th, else a script of two lines
          if (i % 100 == 4) {
            try {
              shell.runAndRead(std::string(300000, '#'));
              return where + "an oversized command was accepted";
            } catch (const client::CommandError& error) {
              if (std::string(error.what()).find("more than the 262144 a coshell accepts") == std::string::npos)
                return where + "unexpected error: " + error.what();
            }
          } else if (shell.runAndRead("get coshell." + signal + "\nengine.dt").find("0.005\n") == std::string::npos) {
            return where + "a two-line script lost its output";
          }
        }
      }
    } catch (const std::exception& error) {
      return where + error.what();
    }
  }
  return {};
}

TEST(Faults, SixteenClientsSoakTheCoshellWhileTheRobotStands) {
  TemporaryDirectory directory;
  const std::string logPath = (directory.path() / "trace.csv").string();
  ChildProcess simulator({binary("bin/sot-simulator"), "--realtime", "--naming", naming().hostPort(), "--log", logPath,
                          "--duration", "600", "--controller", binary("lib/sot-openhrp-controller.so"),
                          "--controller-option", "script=" + source("scripts/hrp2-init.sot"), "--controller-option",
                          "naming=" + naming().hostPort()});
  client::CoshellClient shell = coshellOf();
  while (robotTime(shell) < 1.0) std::this_thread::sleep_for(20ms);
  const double soakStart = robotTime(shell);

  std::vector<std::string> failures(kClients);
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) {
    clients.emplace_back([&, c] {
      client::CoshellClient own = coshellOf();
      failures[static_cast<std::size_t>(c)] = soak(own, c);
    });
  }
  for (std::thread& client : clients) client.join();
  const double soakEnd = robotTime(shell);
  for (int c = 0; c < kClients; ++c) EXPECT_EQ(failures[static_cast<std::size_t>(c)], "") << "client " << c;
  EXPECT_NE(shell.runAndRead("OpenHRP.status").find("held 0 ticks"), std::string::npos);
  simulator.sendSignal(SIGTERM);
  ASSERT_EQ(simulator.wait(30s), 0) << simulator.output();

  // The loop's time per period, as the controller measured it over the run.
  const std::string output = simulator.output();
  const std::size_t at = output.find("p99 ");
  ASSERT_NE(at, std::string::npos) << output;
  const double p99 = std::stod(output.substr(at + 4));
  std::cout << kClients * kCommands << " commands in " << soakEnd - soakStart
            << " s of robot time; controller period p99 " << p99 << " us\n";
  RecordProperty("controller_p99_us", std::to_string(p99));
  RecordProperty("soak_robot_seconds", std::to_string(soakEnd - soakStart));

  // The robot, as Bullet had it, held its posture through the soak.
  const CsvTable log(logPath);
  EXPECT_LT(waistMove(log, soakStart, soakEnd), 1e-3);
  const CsvTable robot = simulatedRobot(logPath, directory.path());
  for (const char* foot : {"rleg", "lleg"}) {
    EXPECT_LT(largestDisplacement(robot, foot, soakStart, soakEnd), 1e-3) << foot;
  }
  const std::vector<double>& comBefore = rowAt(robot, soakStart);
  double comMove = 0;
  for (const auto& row : robot.rows) {
    const double t = row[robot.column("time")];
    if (t < soakStart || t > soakEnd) continue;
    double squared = 0;
    for (const char* axis : {"com_0", "com_1", "com_2"}) {
      squared += std::pow(row[robot.column(axis)] - comBefore[robot.column(axis)], 2);
    }
    comMove = std::max(comMove, std::sqrt(squared));
  }
  EXPECT_LT(comMove, 1e-3);
  RecordProperty("com_move_during_soak_mm", std::to_string(1e3 * comMove));
}

}  // namespace
}  // namespace sot::testing
