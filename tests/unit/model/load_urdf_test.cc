// Loading the HRP-2 URDF into a Model, and every malformed input it must reject.
#include <sot/model/load_urdf.hh>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "hrp2_fixture.hh"
#include <sot/model/model_error.hh>

namespace sot::model {
namespace {

using test::hrp2;

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "no ModelError";
}

const char* const kLink =
    R"(<link name="%s"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>)";

std::string link(const std::string& name) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, kLink, name.c_str());
  return buffer;
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
         "velocity=\"1\"/></joint>";
}

std::string robot(const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; }

TEST(LoadUrdf, Hrp2HasAFreeFlyerAndThirtyJointsInOpenHrpOrder) {
  const Model& model = hrp2();
  EXPECT_EQ(model.nq, 36);
  EXPECT_EQ(model.nv, 36);
  ASSERT_EQ(model.jointNames.size(), 30u);
  EXPECT_EQ(model.jointNames.front(), "RLEG_JOINT0");
  EXPECT_EQ(model.jointNames[12], "CHEST_JOINT0");
  EXPECT_EQ(model.jointNames[16], "RARM_JOINT0");
  EXPECT_EQ(model.jointNames.back(), "LARM_JOINT6");
  EXPECT_EQ(model.bodies.size(), 31u);
  EXPECT_EQ(model.bodies[0].name, "BODY");
  EXPECT_NEAR(model.totalMass, 56.04, 0.005);
  for (std::size_t i = 1; i < model.bodies.size(); ++i) EXPECT_LT(model.bodies[i].parent, static_cast<int>(i));
}

TEST(LoadUrdf, RanksCountTheFreeFlyerAsJointZero) {
  const Model& model = hrp2();
  EXPECT_EQ(model.jointIndex("RLEG_JOINT5"), 6);  // the paper's `createOpPoint rleg 6`
  EXPECT_EQ(model.jointIndex("LLEG_JOINT5"), 12);
  EXPECT_EQ(model.bodies[static_cast<std::size_t>(model.bodyOfJoint(6))].name, "RLEG_LINK5");
  EXPECT_EQ(model.bodies[static_cast<std::size_t>(model.bodyOfJoint(12))].name, "LLEG_LINK5");
  EXPECT_EQ(model.bodyOfJoint(0), 0);
  EXPECT_EQ(model.stateIndexOfJoint(6), 11);
  EXPECT_EQ(model.bodies[static_cast<std::size_t>(model.bodyOfJoint(6))].velocityIndex, 11);
}

TEST(LoadUrdf, LimitsComeFromTheUrdf) {
  const Model& model = hrp2();
  const int knee = model.stateIndexOfJoint(model.jointIndex("RLEG_JOINT3"));
  EXPECT_NEAR(model.lowerPositionLimits[knee], -2 * M_PI / 180, 1e-12);
  EXPECT_NEAR(model.upperPositionLimits[knee], 150 * M_PI / 180, 1e-12);
  EXPECT_EQ(model.velocityLimits[knee], 3);
  EXPECT_EQ(model.effortLimits[knee], 100);
  EXPECT_TRUE(std::isinf(model.upperPositionLimits[0]));
  EXPECT_EQ(model.lowerPositionLimits.size(), 36);
}

TEST(LoadUrdf, FixedLinksAreMergedButKeptAsFrames) {
  const Model& model = hrp2();
  const Frame& sole = model.frames[static_cast<std::size_t>(model.frameIndex("RLEG_SOLE"))];
  EXPECT_EQ(model.bodies[static_cast<std::size_t>(sole.body)].name, "RLEG_LINK5");
  EXPECT_NEAR(sole.placement.translation().z(), -0.105, 1e-15);
  EXPECT_EQ(model.frames.size(), 31u + 7u);
  EXPECT_EQ(model.frames[static_cast<std::size_t>(model.frameIndex("GAZE"))].body, model.bodyOfJoint(16));
}

TEST(LoadUrdf, FixedLinkInertiaIsAddedToItsBody) {
  const std::string xml = robot(link("base") + link("arm") + link("weight") + joint("j", "revolute", "base", "arm") +
                                "<joint name=\"w\" type=\"fixed\"><parent link=\"arm\"/><child link=\"weight\"/>"
                                "<origin xyz=\"0.2 0 0\"/></joint>");
  const Model model = loadUrdfString(xml);
  ASSERT_EQ(model.bodies.size(), 2u);
  const Body& arm = model.bodies[1];
  EXPECT_DOUBLE_EQ(arm.mass, 2.0);
  EXPECT_NEAR(arm.com.x(), 0.1, 1e-15);
  // Two unit point-inertias 0.1 m either side of the CoM along x: + 2·0.01 about y and z.
  EXPECT_NEAR(arm.inertia(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(arm.inertia(1, 1), 2.02, 1e-12);
  EXPECT_NEAR(arm.inertia(2, 2), 2.02, 1e-12);
  EXPECT_DOUBLE_EQ(model.totalMass, 3.0);
}

TEST(LoadUrdfErrors, UnknownJointSuggestsTheClosestName) {
  const std::string message = errorOf([] { hrp2().jointIndex("RLEG_JOIN5"); });
  EXPECT_NE(message.find("unknown joint 'RLEG_JOIN5' in hrp2.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean RLEG_JOINT5?"), std::string::npos) << message;
  EXPECT_NE(errorOf([] { hrp2().frameIndex("RLEG_SOL"); }).find("did you mean RLEG_SOLE?"), std::string::npos);
}

TEST(LoadUrdfErrors, RankOutOfRange) {
  EXPECT_NE(errorOf([] { hrp2().bodyOfJoint(31); }).find("joint rank 31 out of range"), std::string::npos);
  EXPECT_NE(errorOf([] { hrp2().bodyOfJoint(-1); }).find("out of range"), std::string::npos);
}

TEST(LoadUrdfErrors, StateOfTheWrongSize) {
  const std::string message = errorOf([] { hrp2().checkStateSize(30, "configuration q"); });
  EXPECT_NE(message.find("configuration q has 30 entries, hrp2.urdf expects 36"), std::string::npos) << message;
}

TEST(LoadUrdfErrors, NotXml) {
  const std::string message = errorOf([] { loadUrdfString("<robot name=\"r\"><link", "broken.urdf"); });
  EXPECT_NE(message.find("broken.urdf: not a valid URDF"), std::string::npos) << message;
}

TEST(LoadUrdfErrors, RejectedByUrdfdom) {
  // A revolute joint without limits is well-formed XML but not a valid URDF.
  const std::string xml = robot(link("a") + link("b") +
                                "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>");
  const std::string message = errorOf([&] { loadUrdfString(xml, "nolimit.urdf"); });
  EXPECT_NE(message.find("nolimit.urdf: not a valid URDF"), std::string::npos) << message;
}

TEST(LoadUrdfErrors, MissingFile) {
  EXPECT_NE(
      errorOf([] { loadUrdf("/nonexistent/robot.urdf"); }).find("cannot open URDF file '/nonexistent/robot.urdf'"),
      std::string::npos);
}

TEST(LoadUrdfErrors, MissingMesh) {
  const auto directory = std::filesystem::temp_directory_path() / "sot_model_missing_mesh";
  std::filesystem::create_directories(directory);
  const auto path = directory / "robot.urdf";
  std::ofstream(path) << robot(
      "<link name=\"a\"><visual><geometry><mesh filename=\"meshes/a.stl\"/></geometry></visual></link>");
  const std::string message = errorOf([&] { loadUrdf(path.string()); });
  EXPECT_NE(message.find("robot.urdf: link 'a': mesh file 'meshes/a.stl' not found"), std::string::npos) << message;
}

TEST(LoadUrdfErrors, SeveralRoots) {
  const std::string xml = robot(link("a") + link("b") + link("c") + joint("j", "revolute", "a", "b"));
  const std::string message = errorOf([&] { loadUrdfString(xml, "two.urdf"); });
  EXPECT_NE(message.find("two.urdf: several root links (a, c)"), std::string::npos) << message;
}

TEST(LoadUrdfErrors, LinkWithTwoParents) {
  const std::string xml = robot(link("a") + link("b") + link("c") + joint("j1", "revolute", "a", "b") +
                                joint("j2", "revolute", "b", "c") + joint("j3", "revolute", "a", "c"));
  const std::string message = errorOf([&] { loadUrdfString(xml, "loop.urdf"); });
  EXPECT_NE(message.find("link 'c' is the child of both 'j2' and 'j3': a kinematic loop"), std::string::npos)
      << message;
}

TEST(LoadUrdfErrors, DetachedLoop) {
  const std::string xml =
      robot(link("a") + link("b") + link("c") + joint("j1", "revolute", "b", "c") + joint("j2", "revolute", "c", "b"));
  const std::string message = errorOf([&] { loadUrdfString(xml, "loop.urdf"); });
  EXPECT_NE(message.find("kinematic loop"), std::string::npos) << message;
}

TEST(LoadUrdfErrors, UnsupportedJointType) {
  const std::string xml = robot(link("a") + link("b") + joint("slide", "prismatic", "a", "b"));
  const std::string message = errorOf([&] { loadUrdfString(xml, "slide.urdf"); });
  EXPECT_NE(message.find("slide.urdf: joint 'slide' is prismatic"), std::string::npos) << message;
}

TEST(LoadUrdfErrors, JointToAnUnknownLink) {
  const std::string xml = robot(link("a") + joint("j", "revolute", "a", "ghost"));
  EXPECT_NE(errorOf([&] { loadUrdfString(xml, "ghost.urdf"); }).find("joint 'j' refers to link 'ghost'"),
            std::string::npos);
}

// dyn.load reads it between two ticks: what would never end or would wait is refused at once.
TEST(LoadUrdf, WhatIsNotARegularFileOfAUrdfsSizeIsRefusedAtOnce) {
  EXPECT_EQ(errorOf([] { loadUrdf("/dev/zero"); }), "cannot load '/dev/zero': not a regular file");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sot-urdf-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "robot.urdf").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf([&] { loadUrdf(fifo); }), "cannot load '" + fifo + "': not a regular file");
  const std::string huge = (dir / "huge.urdf").string();
  std::ofstream(huge).put(0);
  std::filesystem::resize_file(huge, (16u << 20) + 1);
  EXPECT_EQ(errorOf([&] { loadUrdf(huge); }), "cannot load '" + huge + "': larger than 16 MiB, which no URDF is");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sot::model
