// sot-simulator as a user runs it: options, scene errors, log, summary, signals, refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "../common/corba_processes.hh"
#include "csv_table.hh"
#include "source_tree.hh"

namespace sot::simulator {
namespace {

using namespace std::chrono_literals;
using sot::testing::binary;
using sot::testing::ChildProcess;
using sot::testing::StandardError;
using testing::CsvTable;

class CliTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (directory_.path() / name).string(); }

  int run(std::vector<std::string> arguments, std::string& output, std::string& error) {
    arguments.insert(arguments.begin(), binary("bin/sot-simulator"));
    ChildProcess child(arguments, {}, "/dev/null", StandardError::Separate);
    const int status = child.wait(120s);
    output = child.output();
    error = child.errors();
    return status;
  }

  sot::testing::TemporaryDirectory directory_;
};

TEST_F(CliTest, HelpListsTheOptions) {
  std::string output, error;
  EXPECT_EQ(run({"--help"}, output, error), 0);
  for (const char* option : {"--scene", "--controller", "--controller-option", "--duration", "--realtime", "--log",
                             "--naming", "--remote-controller"}) {
    EXPECT_NE(output.find(option), std::string::npos) << option;
  }
  EXPECT_NE(output.find("3 when the physics diverged"), std::string::npos) << output;
}

TEST_F(CliTest, ASceneErrorNamesTheFileAndTheLine) {
  const std::string scene = path("broken.scene");
  std::ofstream(scene) << "robot " << sot::test::hrp2UrdfPath() << "\n# fine so far\nfrictoin 1\n";
  std::string output, error;
  EXPECT_EQ(run({"--scene", scene, "--duration", "1"}, output, error), 1);
  EXPECT_NE(error.find(scene + ":3: unknown setting 'frictoin'"), std::string::npos) << error;
}

TEST_F(CliTest, AWrongOptionIsAUsageError) {
  std::string output, error;
  EXPECT_EQ(run({"--controller-option", "novalue", "--duration", "0.1"}, output, error), 2);
  EXPECT_NE(error.find("KEY=VALUE"), std::string::npos) << error;
  EXPECT_EQ(run({"--remote-controller", "sot/x"}, output, error), 2);
  EXPECT_NE(error.find("needs --naming"), std::string::npos) << error;
  EXPECT_EQ(run({"--solver", "exact", "--duration", "0.1"}, output, error), 2);
  EXPECT_NE(error.find("--solver expects lcp or pgs, got 'exact'"), std::string::npos) << error;
}

// Bullet's projected Gauss-Seidel on request: no contact solve of ours, so no residual to report.
TEST_F(CliTest, TheSolverCanBeChosen) {
  std::string output, error;
  ASSERT_EQ(run({"--duration", "0.1", "--solver", "pgs", "--log", path("pgs.csv")}, output, error), 0) << error;
  EXPECT_EQ(output.find("contact solve residual"), std::string::npos) << output;
  EXPECT_EQ(CsvTable(path("pgs.csv")).last("solver_factorisations"), 0);
  ASSERT_EQ(run({"--duration", "0.1", "--solver", "lcp"}, output, error), 0) << error;
  EXPECT_NE(output.find("contact solve residual"), std::string::npos) << output;
}

TEST_F(CliTest, AnUnreachableNamingServiceIsAClearError) {
  std::string output, error;
  EXPECT_EQ(run({"--naming", "127.0.0.1:1", "--duration", "0.1"}, output, error), 1);
  EXPECT_NE(error.find("naming service at 127.0.0.1:1 unreachable"), std::string::npos) << error;
}

TEST_F(CliTest, LogsEveryControlPeriodAndPrintsASummary) {
  std::string output, error;
  ASSERT_EQ(run({"--duration", "0.5", "--log", path("run.csv")}, output, error), 0) << error;
  const CsvTable log(path("run.csv"));
  ASSERT_EQ(log.header.size(), 1u + 6u + 30u + 24u + 4u);
  EXPECT_EQ(log.header[7], "RLEG_JOINT0");
  EXPECT_EQ(log.header[36], "LARM_JOINT6");
  ASSERT_EQ(log.rows.size(), 101u);  // t = 0 and 100 periods of 5 ms
  EXPECT_NEAR(log.last("time"), 0.5, 1e-9);
  EXPECT_NEAR(log.last("base_z"), 0.6487, 0.005);
  EXPECT_NEAR(log.last("RLEG_JOINT3"), 0.872665, 1e-3);
  EXPECT_NEAR(log.last("RLEG_FORCE_SENSOR_fz") + log.last("LLEG_FORCE_SENSOR_fz"), 56.037 * 9.81, 0.02 * 56.037 * 9.81);
  // Standing, each step's contact solve settles to rounding.
  EXPECT_LT(log.last("solver_residual"), 1e-12);
  EXPECT_GE(log.last("solver_factorisations"), 1);
  EXPECT_EQ(log.last("solver_unconverged"), 0);
  EXPECT_NE(output.find("contact solve residual median "), std::string::npos) << output;
  EXPECT_NE(output.find(", 0 of 500 steps unsettled"), std::string::npos) << output;
  EXPECT_NE(output.find("sot-simulator: simulated 0.500 s in "), std::string::npos) << output;
  EXPECT_NE(output.find("x real time"), std::string::npos) << output;
}

TEST_F(CliTest, StopsCleanlyOnSigint) {
  ChildProcess child({binary("bin/sot-simulator"), "--realtime"}, {}, "/dev/null", StandardError::Separate);
  std::this_thread::sleep_for(1500ms);
  child.sendSignal(SIGINT);
  EXPECT_EQ(child.wait(20s), 0);
  EXPECT_NE(child.output().find("stopped by signal"), std::string::npos) << child.output();
  EXPECT_NE(child.output().find("overruns"), std::string::npos) << child.output();
  // Paced at wall time: never faster than real time.
  double simulated = 0.0, wall = 0.0;
  ASSERT_EQ(std::sscanf(child.output().c_str(), "sot-simulator: simulated %lf s in %lf s wall", &simulated, &wall), 2)
      << child.output();
  EXPECT_GT(simulated, 0.0);
  EXPECT_LE(simulated, wall * 1.02 + 0.01);
}

TEST_F(CliTest, RefusesAndReportsBadReferencesFromAController) {
  std::string output, error;
  ASSERT_EQ(
      run({"--duration", "0.5", "--controller", binary("lib/sot_test_faulty_controller.so"), "--log", path("run.csv")},
          output, error),
      0)
      << error;
  EXPECT_NE(error.find("t=0.1 s: reference nan for CHEST_JOINT1 refused"), std::string::npos) << error;
  EXPECT_NE(error.find("t=0.2 s: reference 10 for HEAD_JOINT0 outside"), std::string::npos) << error;
  // 80 periods from 0.1 s (t = 0.1 ... 0.495) and 60 from 0.2 s.
  EXPECT_NE(output.find("refused references: 80 non-finite (held), 60 out of limits (clamped)"), std::string::npos)
      << output;
  const CsvTable log(path("run.csv"));
  EXPECT_NEAR(log.last("CHEST_JOINT1"), 0.0, 1e-3);
  EXPECT_NEAR(log.last("HEAD_JOINT0"), 0.785398, 0.01);  // HRP-2's HEAD_JOINT0 upper limit (45 degrees)
  EXPECT_NEAR(log.last("base_z"), 0.6487, 0.005);
}

TEST_F(CliTest, StopsCleanlyWhenThePhysicsDiverges) {
  // 10 kN m on the right hand from 0.2 s: the wrist spins up by 1e4 rad/s in one 1 ms step.
  const std::string scene = path("diverging.scene");
  std::ofstream(scene) << std::ifstream(sot::test::sourceTreePath("simulator/scenes/default.scene")).rdbuf()
                       << "wrench RARM_LINK6 start 0.2 duration 0.01 force 0 0 0 torque 0 0 1e4\n";
  std::string output, error;
  EXPECT_EQ(run({"--scene", scene, "--duration", "1", "--log", path("run.csv"), "--controller",
                 binary("lib/sot_test_faulty_controller.so")},
                output, error),
            3)
      << error;
  EXPECT_TRUE(std::regex_search(error, std::regex(R"(sot-simulator: the physics diverged at t=0\.201 s: joint )"
                                                  R"(RARM_JOINT[0-6] velocity -?[0-9.e+]+ rad/s \(bound 1000\); )"
                                                  R"(stopping\n)")))
      << error;
  EXPECT_NE(error.find("faulty controller: stopped at t=0.200 s"), std::string::npos) << error;
  EXPECT_NE(output.find("sot-simulator: simulated 0.201 s in "), std::string::npos) << output;
  // The log is whole up to the last sound period, its rows finite.
  const CsvTable log(path("run.csv"));
  ASSERT_EQ(log.rows.size(), 41u);  // t = 0 and 40 periods of 5 ms
  EXPECT_NEAR(log.last("time"), 0.2, 1e-9);
  for (const auto& row : log.rows) {
    for (const double value : row) EXPECT_TRUE(std::isfinite(value));
  }
  EXPECT_NEAR(log.last("base_z"), 0.6487, 0.005);
}

}  // namespace
}  // namespace sot::simulator
