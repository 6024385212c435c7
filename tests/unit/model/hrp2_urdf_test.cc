// The committed HRP-2 URDF (models/hrp2) against the facts of the robot and
// against the converter that produced it.
#include "source_tree.hh"

#include <gtest/gtest.h>
#include <tinyxml.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

namespace {

namespace fs = std::filesystem;

fs::path modelDir() { return sot::test::sourceTreePath("models/hrp2"); }

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> openHrpJointOrder() {
  std::vector<std::string> names;
  for (const auto& [limb, count] : std::vector<std::pair<std::string, int>>{
           {"RLEG", 6}, {"LLEG", 6}, {"CHEST", 2}, {"HEAD", 2}, {"RARM", 7}, {"LARM", 7}}) {
    for (int i = 0; i < count; ++i) names.push_back(limb + "_JOINT" + std::to_string(i));
  }
  return names;
}

std::map<std::string, double> halfSitting() {
  const std::vector<double> angles = {0,        0,        -0.453786, 0.872665,  -0.418879, 0,        // right leg
                                      0,        0,        -0.453786, 0.872665,  -0.418879, 0,        // left leg
                                      0,        0,        0,         0,                              // chest, head
                                      0.261799, -0.17453, 0,         -0.523599, 0,         0, 0.1,   // right arm
                                      0.261799, 0.17453,  0,         -0.523599, 0,         0, 0.1};  // left arm
  std::map<std::string, double> q;
  const auto names = openHrpJointOrder();
  for (std::size_t i = 0; i < names.size(); ++i) q[names[i]] = angles[i];
  return q;
}

class Hrp2Urdf : public ::testing::Test {
 protected:
  void SetUp() override {
    model = urdf::parseURDFFile((modelDir() / "hrp2.urdf").string());
    ASSERT_TRUE(model) << "urdfdom cannot parse " << modelDir() / "hrp2.urdf";
  }

  // Placement of a link in the world by walking the joint chain (independent of sot_model).
  Eigen::Isometry3d placement(const std::string& linkName, const Eigen::Isometry3d& base,
                              const std::map<std::string, double>& q) const {
    urdf::LinkConstSharedPtr link = model->getLink(linkName);
    Eigen::Isometry3d fromBase = Eigen::Isometry3d::Identity();
    while (link->parent_joint) {
      const urdf::Joint& joint = *link->parent_joint;
      const auto& p = joint.parent_to_joint_origin_transform.position;
      const auto& r = joint.parent_to_joint_origin_transform.rotation;
      Eigen::Isometry3d step = Eigen::Translation3d(p.x, p.y, p.z) * Eigen::Quaterniond(r.w, r.x, r.y, r.z);
      if (joint.type == urdf::Joint::REVOLUTE) {
        step.rotate(Eigen::AngleAxisd(q.at(joint.name), Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z)));
      }
      fromBase = step * fromBase;
      link = model->getLink(joint.parent_link_name);
    }
    return base * fromBase;
  }

  urdf::ModelInterfaceSharedPtr model;
};

TEST_F(Hrp2Urdf, RootIsTheWaist) { EXPECT_EQ(model->getRoot()->name, "BODY"); }

TEST_F(Hrp2Urdf, TotalMassIsTheRobots) {
  double mass = 0;
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const auto& link : links) {
    if (link->inertial) mass += link->inertial->mass;
  }
  EXPECT_NEAR(mass, 56.04, 0.005);
}

TEST_F(Hrp2Urdf, ThirtyRevoluteJointsInOpenHrpOrder) {
  TiXmlDocument document;
  ASSERT_TRUE(document.LoadFile((modelDir() / "hrp2.urdf").string().c_str()));
  std::vector<std::string> revolute;
  for (const TiXmlElement* joint = document.RootElement()->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    if (std::string(joint->Attribute("type")) == "revolute") revolute.emplace_back(joint->Attribute("name"));
  }
  EXPECT_EQ(revolute, openHrpJointOrder());
  for (const auto& name : revolute) {
    const auto joint = model->getJoint(name);
    ASSERT_TRUE(joint->limits) << name;
    EXPECT_LT(joint->limits->lower, joint->limits->upper) << name;
    EXPECT_GT(joint->limits->effort, 0) << name;
    EXPECT_DOUBLE_EQ(joint->limits->velocity, 3.0) << name;
  }
  EXPECT_NEAR(model->getJoint("RLEG_JOINT3")->limits->upper, 150 * M_PI / 180, 1e-12);
}

TEST_F(Hrp2Urdf, NamedFramesAreFixedToTheirLinks) {
  const std::map<std::string, std::string> parents = {{"RLEG_SOLE", "RLEG_LINK5"},
                                                      {"LLEG_SOLE", "LLEG_LINK5"},
                                                      {"RLEG_FORCE_SENSOR", "RLEG_LINK5"},
                                                      {"LLEG_FORCE_SENSOR", "LLEG_LINK5"},
                                                      {"RARM_FORCE_SENSOR", "RARM_LINK5"},
                                                      {"LARM_FORCE_SENSOR", "LARM_LINK5"},
                                                      {"GAZE", "HEAD_LINK1"}};
  for (const auto& [frame, parent] : parents) {
    const auto joint = model->getJoint(frame + "_FIXED");
    ASSERT_TRUE(joint) << frame;
    EXPECT_EQ(joint->type, urdf::Joint::FIXED);
    EXPECT_EQ(joint->parent_link_name, parent);
    EXPECT_FALSE(model->getLink(frame)->inertial) << frame << " must be massless";
  }
  EXPECT_DOUBLE_EQ(model->getJoint("RLEG_SOLE_FIXED")->parent_to_joint_origin_transform.position.z, -0.105);
}

TEST_F(Hrp2Urdf, SolesAreOnTheGroundInHalfSitting) {
  const Eigen::Isometry3d waist(Eigen::Translation3d(0, 0, 0.6487));
  for (const char* sole : {"RLEG_SOLE", "LLEG_SOLE"}) {
    const Eigen::Isometry3d placed = placement(sole, waist, halfSitting());
    EXPECT_NEAR(placed.translation().z(), 0.0, 1e-3) << sole;
    EXPECT_NEAR(placed.rotation()(2, 2), 1.0, 1e-5) << sole << " is flat";
  }
  const Eigen::Vector3d right = placement("RLEG_SOLE", waist, halfSitting()).translation();
  EXPECT_NEAR(right.y(), -0.095, 1e-9) << "hip offset 0.060 plus ankle offset 0.035";
}

TEST_F(Hrp2Urdf, EveryMeshIsABinaryStlBesideTheUrdf) {
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  int meshes = 0;
  for (const auto& link : links) {
    if (!link->visual) continue;
    const auto* mesh = dynamic_cast<const urdf::Mesh*>(link->visual->geometry.get());
    ASSERT_NE(mesh, nullptr) << link->name;
    EXPECT_EQ(mesh->filename, "meshes/" + link->name + ".stl");
    const std::string bytes = readBytes(modelDir() / mesh->filename);
    ASSERT_GE(bytes.size(), 84u) << mesh->filename;
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, bytes.data() + 80, 4);
    EXPECT_GT(triangles, 0u);
    EXPECT_EQ(bytes.size(), 84u + 50u * triangles) << mesh->filename;
    ++meshes;
  }
  EXPECT_EQ(meshes, 31);
}

TEST(Hrp2Converter, ReproducesTheCommittedFilesByteForByte) {
  // The converter's inputs are committed (tests/data/hrp2-reference/README.md).
  const fs::path reference = sot::test::sourceTreePath("tests/data/hrp2-reference");
  ASSERT_TRUE(fs::exists(reference / "hrp2.rob")) << reference;
  const char* binaryDir = std::getenv("SOT_BINARY_DIR");
  ASSERT_NE(binaryDir, nullptr) << "run by ctest, which gives the build folder";
  const fs::path out = fs::path(binaryDir) / "model_urdf_test_output";
  fs::remove_all(out);
  const std::string command = (fs::path(binaryDir) / "bin/sot-rob2urdf").string() + " " +
                              (reference / "hrp2.rob").string() + " " + (reference / "hrp2-meshes").string() + " " +
                              out.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_TRUE(readBytes(out / "hrp2.urdf") == readBytes(modelDir() / "hrp2.urdf")) << "regenerate the URDF";
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(modelDir() / "meshes")) {
    EXPECT_TRUE(readBytes(entry.path()) == readBytes(out / "meshes" / entry.path().filename()))
        << entry.path().filename();
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<std::size_t>(std::distance(fs::directory_iterator(out / "meshes"), {})));
  EXPECT_EQ(compared, 31u);
}

}  // namespace
