#include <sot/simulator/csv_log.hh>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace sot::simulator {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

TEST(CsvLogTest, WritesAHeaderThenOneRowPerState) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("sot_csv_log_" + std::to_string(::getpid()) + ".csv")).string();
  SensorState state;
  state.time = 0.25;
  state.basePose = {1, 2, 3, 4, 5, 6};
  state.jointPositions = {0.5, -0.5};
  for (int s = 0; s < 4; ++s) {
    for (int k = 0; k < 6; ++k) state.forceSensors[s][k] = 10 * s + k;
  }
  ContactSolveStatistics solve;
  solve.residual = 1e-12;
  solve.factorisations = 3;
  {
    CsvLog log(path, {"A", "B"});
    log.write(state, solve);
  }
  std::ifstream file(path);
  std::string header, row, extra;
  std::getline(file, header);
  std::getline(file, row);
  EXPECT_FALSE(std::getline(file, extra));
  std::filesystem::remove(path);
  const std::vector<std::string> names = split(header);
  ASSERT_EQ(names.size(), 1u + 6u + 2u + 24u + 4u);
  EXPECT_EQ(names[0], "time");
  EXPECT_EQ(names[6], "base_yaw");
  EXPECT_EQ(names[8], "B");
  EXPECT_EQ(names[9], "RLEG_FORCE_SENSOR_fx");
  EXPECT_EQ(names[32], "LARM_FORCE_SENSOR_tz");
  EXPECT_EQ(names[33], "solver_residual");
  EXPECT_EQ(names[35], "solver_factorisations");
  const std::vector<std::string> values = split(row);
  ASSERT_EQ(values.size(), names.size());
  EXPECT_EQ(std::stod(values[0]), 0.25);
  EXPECT_EQ(std::stod(values[3]), 3.0);
  EXPECT_EQ(std::stod(values[7]), 0.5);
  EXPECT_EQ(std::stod(values[9 + 6 * 3 + 5]), 35.0);
  EXPECT_EQ(std::stod(values[33]), 1e-12);
  EXPECT_EQ(std::stod(values[35]), 3.0);
}

TEST(CsvLogTest, WritesThePersonsOfTheSceneByHeldFrame) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("sot_csv_persons_" + std::to_string(::getpid()) + ".csv")).string();
  {
    CsvLog log(path, {"A"}, {"RARM_FORCE_SENSOR", "LARM_FORCE_SENSOR"});
    SensorState state;
    state.jointPositions = {0.5};
    // The left one is not in the readings (nobody holds it): it is written as not holding.
    log.write(state, ContactSolveStatistics{},
              {{"RARM_FORCE_SENSOR", Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6), Eigen::Vector3d(7, 8, 9)}});
  }
  std::ifstream file(path);
  std::string header, row;
  std::getline(file, header);
  std::getline(file, row);
  std::filesystem::remove(path);
  const std::vector<std::string> names = split(header), values = split(row);
  const std::size_t first = 1 + 6 + 1 + 24 + 4;
  ASSERT_EQ(names.size(), first + 2 * 10);
  ASSERT_EQ(values.size(), names.size());
  EXPECT_EQ(names[first], "person_RARM_FORCE_SENSOR_holding");
  EXPECT_EQ(names[first + 1], "person_RARM_FORCE_SENSOR_hand_x");
  EXPECT_EQ(names[first + 6], "person_RARM_FORCE_SENSOR_held_z");
  EXPECT_EQ(names[first + 10], "person_LARM_FORCE_SENSOR_holding");
  EXPECT_EQ(std::stod(values[first]), 1.0);
  EXPECT_EQ(std::stod(values[first + 2]), 2.0);
  EXPECT_EQ(std::stod(values[first + 6]), 6.0);
  EXPECT_EQ(std::stod(values[first + 9]), 9.0);
  EXPECT_EQ(std::stod(values[first + 10]), 0.0);
}

TEST(CsvLogTest, AnUnwritablePathIsAnError) {
  EXPECT_THROW(CsvLog("/nonexistent/dir/log.csv", {}), std::runtime_error);
}

}  // namespace
}  // namespace sot::simulator
