#include <sot/simulator/robot_description.hh>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace sot::simulator {
namespace {

const char* kTwoLinkUrdf = R"(<?xml version="1.0"?>
<robot name="toy">
  <link name="base"><inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="2"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/></inertial></link>
  <joint name="zeta" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 2 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="2"/></joint>
  <link name="arm"><inertial><origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="4" iyz="0" izz="9"/></inertial></link>
  <joint name="alpha" type="revolute"><parent link="arm"/><child link="tip"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="5" velocity="2"/></joint>
  <link name="tip"><inertial><mass value="0.5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="tool_fixed" type="fixed"><parent link="tip"/><child link="tool"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/></joint>
  <link name="tool"/>
  <joint name="mark_fixed" type="fixed"><parent link="tool"/><child link="mark"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/></joint>
  <link name="mark"/>
</robot>
)";

std::string writeTemporary(const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() / ("sot_robot_description_" + std::to_string(::getpid()) + ".urdf");
  std::ofstream(path) << text;
  return path.string();
}

TEST(RobotDescriptionTest, KeepsTheFileOrderOfJointsAndFoldsFixedFrames) {
  const std::string path = writeTemporary(kTwoLinkUrdf);
  const RobotDescription robot = loadRobotDescription(path);
  std::filesystem::remove(path);
  ASSERT_EQ(robot.joints.size(), 2u);
  EXPECT_EQ(robot.joints[0].name, "zeta");  // declared first although alphabetically last
  EXPECT_EQ(robot.joints[1].name, "alpha");
  ASSERT_EQ(robot.links.size(), 3u);
  EXPECT_EQ(robot.links[robot.joints[1].link].name, "tip");
  EXPECT_EQ(robot.links[robot.linkIndex("tip")].parent, robot.linkIndex("arm"));
  EXPECT_EQ(robot.links[robot.linkIndex("arm")].axis, Eigen::Vector3d::UnitY());
  EXPECT_NEAR(robot.totalMass(), 3.5, 1e-12);
  // The inertial frame's yaw of 90 degrees swaps the x and y moments.
  EXPECT_NEAR(robot.links[robot.linkIndex("arm")].inertia(0, 0), 4.0, 1e-12);
  EXPECT_NEAR(robot.links[robot.linkIndex("arm")].inertia(1, 1), 1.0, 1e-12);
  const RobotFrame* mark = robot.frame("mark");
  ASSERT_NE(mark, nullptr);
  EXPECT_EQ(mark->link, robot.linkIndex("tip"));
  EXPECT_TRUE(mark->offset.translation().isApprox(Eigen::Vector3d(0.2, 0.0, -0.1)));
  EXPECT_EQ(robot.joints[0].effort, 10.0);
  EXPECT_EQ(robot.joints[1].lower, -2.0);
}

TEST(RobotDescriptionTest, ReadsHrp2InOpenHrpOrder) {
  const RobotDescription robot =
      loadRobotDescription(std::string(std::getenv("SOT_SOURCE_DIR")) + "/models/hrp2/hrp2.urdf");
  ASSERT_EQ(robot.joints.size(), 30u);
  const char* expected[] = {"RLEG_JOINT0", "LLEG_JOINT0", "CHEST_JOINT0", "HEAD_JOINT0", "RARM_JOINT0", "LARM_JOINT0"};
  const int first[] = {0, 6, 12, 14, 16, 23};
  for (int group = 0; group < 6; ++group) EXPECT_EQ(robot.joints[first[group]].name, expected[group]);
  EXPECT_EQ(robot.links[0].name, "BODY");
  EXPECT_NEAR(robot.totalMass(), 56.037, 0.01);  // docs/architecture.md §5
  for (const char* frame : {"RLEG_SOLE", "LLEG_SOLE", "RLEG_FORCE_SENSOR", "LLEG_FORCE_SENSOR", "RARM_FORCE_SENSOR",
                            "LARM_FORCE_SENSOR", "GAZE"}) {
    EXPECT_NE(robot.frame(frame), nullptr) << frame;
  }
  for (std::size_t i = 1; i < robot.links.size(); ++i) EXPECT_LT(robot.links[i].parent, static_cast<int>(i));
}

TEST(RobotDescriptionTest, ErrorsNameTheFile) {
  try {
    loadRobotDescription("/nonexistent/robot.urdf");
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()), "/nonexistent/robot.urdf: cannot open the robot's URDF");
  }
}

}  // namespace
}  // namespace sot::simulator
