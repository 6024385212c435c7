// Bad input to Dynamic: clear errors, and the entity and the graph stay usable afterwards.
#include <filesystem>
#include <fstream>

#include <cmath>
#include <cstdlib>

#include "dynamic_fixture.hh"

namespace sot::dynamic::test {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A two-joint arm on a free base, written to a temporary model folder as NAME/NAME.urdf.
class ModelFolder {
 public:
  ModelFolder() : root_(std::filesystem::temp_directory_path() / ("sot-dynamic-test-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(root_ / "arm");
    std::ofstream(root_ / "arm" / "arm.urdf") << R"(<robot name="arm">
  <link name="base"><inertial><mass value="2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0 0 0.5"/><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="lower"><inertial><origin xyz="0 0 0.5"/><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="lower"/><origin xyz="0 0 1"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="lower"/><child link="tip"/><origin xyz="0 0 1"/></joint>
</robot>)";
    std::ofstream(root_ / "broken.urdf") << "<robot name=\"broken\"><link name=\"a\"></robot>";
  }
  ~ModelFolder() { std::filesystem::remove_all(root_); }
  std::string path() const { return root_.string(); }

 private:
  std::filesystem::path root_;
};

TEST_F(DynamicTest, UnknownJointOrFrameSuggestsTheNearestName) {
  const std::string message = errorOf([&] { command("createOpPoint", {"rleg", "RLEG_JOINT7"}); });
  EXPECT_TRUE(contains(message, "dyn.createOpPoint: unknown joint or frame 'RLEG_JOINT7'")) << message;
  EXPECT_TRUE(contains(message, "did you mean 'RLEG_JOINT")) << message;
  EXPECT_EQ(dyn->findSignal("rleg"), nullptr);
  EXPECT_EQ(dyn->findSignal("Jrleg"), nullptr);
}

TEST_F(DynamicTest, RankOutOfRangeIsRefused) {
  for (const char* rank : {"31", "-1", "1000"}) {
    const std::string message = errorOf([&] { command("createOpPoint", {"p", rank}); });
    EXPECT_TRUE(contains(message, std::string("joint rank ") + rank + " out of range")) << message;
    EXPECT_TRUE(contains(message, "from 0 (free-flyer) to 30")) << message;
  }
  EXPECT_EQ(dyn->findSignal("p"), nullptr);
  command("createOpPoint", {"p", "30"});  // LARM_JOINT6, the last one
  EXPECT_NE(command("opPoints").find("frame LARM_LINK6"), std::string::npos);
}

TEST_F(DynamicTest, DuplicateOpPointAndClashingSignalNamesAreRefused) {
  command("createOpPoint", {"rleg", "6"});
  EXPECT_EQ(errorOf([&] {
              command("createOpPoint", {"rleg", "12"});
            }),
            "dyn.createOpPoint: op point 'rleg' already exists (6); destroyOpPoint it first");
  EXPECT_EQ(errorOf([&] {
              command("createOpPoint", {"com", "12"});
            }),
            "dyn.createOpPoint: 'dyn' already has a signal 'com'");
  EXPECT_EQ(errorOf([&] {
              command("createOpPoint", {"Jrleg", "12"});
            }),
            "dyn.createOpPoint: 'dyn' already has a signal 'Jrleg'");
  EXPECT_TRUE(contains(errorOf([&] { command("createOpPoint", {"a.b", "12"}); }), "invalid op point name 'a.b'"));
  EXPECT_EQ(command("opPoints"), "rleg (6): frame RLEG_LINK5, signals rleg and Jrleg\n");
}

TEST_F(DynamicTest, WrongStateSizeNamesTheSignalAndBothSizes) {
  input("position").set(graph::Vector::Zero(35));
  const std::string message = errorOf([&] { output<graph::Vector>("com")(1); });
  EXPECT_TRUE(contains(message, "dyn.position has 35 entries")) << message;
  EXPECT_TRUE(contains(message, "expects 36")) << message;
  EXPECT_TRUE(contains(message, "hrp2.urdf")) << message;
  input("position").set(halfSitting());
  input("velocity").set(graph::Vector::Zero(7));
  const std::string zmpMessage = errorOf([&] { output<graph::Vector>("zmp")(1); });
  EXPECT_TRUE(contains(zmpMessage, "dyn.velocity has 7 entries")) << zmpMessage;
  EXPECT_NO_THROW(output<graph::Vector>("com")(1));
}

TEST_F(DynamicTest, NonFiniteStateIsAnErrorAndTheEntitySurvivesIt) {
  command("createOpPoint", {"rleg", "6"});
  graph::Vector q = halfSitting();
  q[9] = std::nan("");
  input("position").set(q);
  for (const char* signal : {"com", "Jcom", "zmp", "inertia", "gravity", "rleg", "Jrleg"}) {
    const std::string message = errorOf([&] { dyn->signal(signal).read(1); });
    EXPECT_EQ(message, "dyn.position[9] (RLEG_JOINT3) is NaN: every entry of the state must be finite") << signal;
  }
  input("position").set(halfSitting());
  EXPECT_NEAR(output<graph::Homogeneous>("rleg")(1)(2, 3), 0.105, 1e-3);
  EXPECT_EQ(output<graph::Vector>("com")(1).size(), 3);
}

TEST_F(DynamicTest, MissingPositionAndMissingModelAreClearErrors) {
  EXPECT_TRUE(contains(errorOf([&] { output<graph::Vector>("com")(1); }), "dyn.position has no value"));
  graph::Entity& empty = engine.pool().create("Dynamic", "empty");
  dynamic_cast<graph::Input<graph::Vector>&>(empty.signal("position")).set(halfSitting());
  EXPECT_EQ(errorOf([&] { empty.signal("com").read(1); }),
            "entity 'empty' has no model: load one with 'empty.load FILE.urdf' or 'empty.load hrp2'");
  const std::vector<std::string> args{"rleg", "6"};
  EXPECT_TRUE(contains(errorOf([&] { empty.runCommand("createOpPoint", args); }), "has no model"));
  EXPECT_EQ(empty.runCommand("model", {}), "no model loaded\n");
}

TEST_F(DynamicTest, FailingLoadKeepsThePreviousModelAndItsOpPoints) {
  const ModelFolder folder;
  command("createOpPoint", {"rleg", "6"});
  input("position").set(halfSitting());
  const graph::Homogeneous before = output<graph::Homogeneous>("rleg")(1);
  const std::string missing = errorOf([&] { command("load", {"/nonexistent/robot.urdf"}); });
  EXPECT_TRUE(contains(missing, "dyn.load: ")) << missing;
  EXPECT_TRUE(contains(missing, "/nonexistent/robot.urdf")) << missing;
  EXPECT_TRUE(contains(missing, "the previous model is kept")) << missing;
  const std::string broken = errorOf([&] { command("load", {folder.path() + "/broken.urdf"}); });
  EXPECT_TRUE(contains(broken, "broken.urdf")) << broken;
  // The arm has no rank 6: the op point cannot follow, so the load is refused as a whole.
  ::setenv("SOT_MODEL_PATH", folder.path().c_str(), 1);
  const std::string noPlace = errorOf([&] { command("load", {"arm"}); });
  ::unsetenv("SOT_MODEL_PATH");
  EXPECT_TRUE(contains(noPlace, "op point 'rleg' (6) has no place in the new model")) << noPlace;
  EXPECT_TRUE(contains(command("model"), "hrp2.urdf: state 36"));
  EXPECT_EQ(output<graph::Homogeneous>("rleg")(2), before);
}

TEST_F(DynamicTest, ModelNamesAreSearchedInSotModelPathFirst) {
  const ModelFolder folder;
  ::setenv("SOT_MODEL_PATH", ("/nonexistent:" + folder.path()).c_str(), 1);
  command("createOpPoint", {"waist", "0"});
  command("load", {"arm"});
  command("createOpPoint", {"hand", "tip"});
  const std::string unknown = errorOf([&] { command("load", {"nobody"}); });
  ::unsetenv("SOT_MODEL_PATH");
  EXPECT_TRUE(contains(command("model"), "arm.urdf: state 8 (6 free-flyer + 2 joints)")) << command("model");
  EXPECT_TRUE(contains(unknown, "no model named 'nobody': tried /nonexistent/nobody/nobody.urdf, " + folder.path() +
                                    "/nobody/nobody.urdf, "))
      << unknown;
  // Velocity and acceleration follow the new size; the waist op point follows to the arm's base.
  EXPECT_EQ(input("velocity")(0).size(), 8);
  EXPECT_TRUE(input("velocity")(0).isZero());
  EXPECT_TRUE(contains(command("opPoints"), "waist (0): frame base"));
  graph::Vector q = graph::Vector::Zero(8);
  q[2] = 1.0;
  input("position").set(q);
  const graph::Homogeneous tip = output<graph::Homogeneous>("hand")(1);
  EXPECT_NEAR(tip(2, 3), 3.0, 1e-12);  // base at z = 1, two 1 m links straight up
  EXPECT_EQ(output<graph::Matrix>("Jhand")(1).cols(), 8);
  EXPECT_EQ(output<graph::Vector>("com")(1).size(), 3);
  EXPECT_NEAR(output<graph::Vector>("com")(1)[2], (2 * 1.0 + 1 * 1.5 + 1 * 2.5) / 4, 1e-12);
}

TEST_F(DynamicTest, DestroyOpPointUnplugsWhatReadsIt) {
  engine.plugins().load("sot-test-entities");
  graph::Entity& user = engine.pool().create("AllTypes", "user");
  command("createOpPoint", {"rleg", "6"});
  input("position").set(halfSitting());
  user.signal("homogeneousIn").plug(dyn->signal("rleg"));
  user.signal("matrixIn").plug(dyn->signal("Jrleg"));
  EXPECT_EQ(std::get<graph::Matrix>(user.signal("matrixOut").read(1)), output<graph::Matrix>("Jrleg")(1));
  command("destroyOpPoint", {"rleg"});
  EXPECT_EQ(dyn->findSignal("rleg"), nullptr);
  EXPECT_EQ(dyn->findSignal("Jrleg"), nullptr);
  EXPECT_EQ(user.signal("homogeneousIn").source(), nullptr);
  EXPECT_TRUE(contains(errorOf([&] { user.signal("matrixOut").read(2); }), "dyn.Jrleg, which no longer exists"));
  EXPECT_TRUE(contains(errorOf([&] { command("destroyOpPoint", {"rlef"}); }), "no op point 'rlef'"));
  command("createOpPoint", {"rleg", "12"});  // the name is free again
  EXPECT_TRUE(contains(command("opPoints"), "rleg (12): frame LLEG_LINK5"));
}

TEST_F(DynamicTest, DestroyingTheEntityUnplugsItsOpPointReaders) {
  engine.plugins().load("sot-test-entities");
  graph::Entity& user = engine.pool().create("AllTypes", "user");
  command("createOpPoint", {"rleg", "6"});
  user.signal("matrixIn").plug(dyn->signal("Jrleg"));
  engine.pool().destroy("dyn");
  EXPECT_EQ(user.signal("matrixIn").source(), nullptr);
}

TEST_F(DynamicTest, HelpListsEveryCommandAndTheJacobianFrame) {
  const std::string help = command("help");
  for (const graph::Command& c : dyn->commands()) {
    EXPECT_TRUE(contains(help, "- " + c.usage() + ": " + c.help + "\n")) << c.name;
    EXPECT_FALSE(c.help.empty()) << c.name;
    EXPECT_EQ(c.help.find('\n'), std::string::npos) << c.name;
  }
  for (const char* name : {"load", "createOpPoint", "destroyOpPoint", "opPoints", "model", "computations"}) {
    EXPECT_NE(dyn->findCommand(name), nullptr) << name;
  }
  EXPECT_TRUE(contains(help, "JNAME is expressed in the op point's OWN (local) frame")) << help;
  command("createOpPoint", {"rleg", "6"});
  EXPECT_TRUE(contains(command("signals"), "out Jrleg (matrix): 6 x nv Jacobian of rleg in its OWN frame"))
      << command("signals");
}

}  // namespace
}  // namespace sot::dynamic::test
