// The script snippets of the paper's §III-B, verbatim, through sot::script::Interpreter on the
// real classes: sot-core's features, Task and SOT, sot-dynamic's Dynamic (dyn, dyn2) loaded
// with HRP-2 in half-sitting, sot-pattern-generator's PatternGenerator (pg).
//
// Only PGselec is a stand-in: the paper plugs `PGselec.scomref`, a signal no class has (the
// real selection, sot-core's Selec_of_vector, has `sin` and `sout`). The stand-in forwards the
// real pg's CoM reference under that name.
#include "hrp2_half_sitting.hh"
#include "source_tree.hh"

#include <sot/core/task/stack_of_tasks.hh>
#include <sot/graph/engine.hh>
#include <sot/graph/value_text.hh>
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/load_urdf.hh>
#include <sot/script/interpreter.hh>

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <memory>

namespace sot::core::test {
namespace {

class StandInPGselec final : public graph::Entity {
 public:
  explicit StandInPGselec(const std::string& name) : graph::Entity(name) {
    scomref.computeWith([this](graph::Vector& v, graph::Time t) { v = sin(t); }).dependsOn(sin);
  }
  graph::Input<graph::Vector> sin{this, "sin", "pg's CoM reference"};
  graph::Output<graph::Vector> scomref{this, "scomref",
                                       "the CoM reference of the pattern generator, as the paper names it"};
};

class PaperScriptTest : public ::testing::Test {
 protected:
  // The robot the paper's snippets talk to, standing still in half-sitting: the state comes from
  // a VectorConstant (no device). The paper plugs dyn.rleg and dyn.lleg after creating them on
  // dyn2, so dyn gets them here, as scripts/hrp2-init.sot does.
  void buildRobot() {
    interpreter.runText(R"(loadPlugin sot-core
loadPlugin sot-dynamic
loadPlugin sot-pattern-generator
new VectorConstant state
state.set )" + graph::formatValue(sot::test::halfSitting()) +
                            R"(
new Dynamic dyn
dyn.load hrp2
plug state.sout dyn.position
dyn.createOpPoint rleg 6
dyn.createOpPoint lleg 12
new Dynamic dyn2
dyn2.load hrp2
plug state.sout dyn2.position
new PatternGenerator pg
plug state.sout pg.position
pg.parsecmd :singlesupporttime 0.7
new SOT sot
)",
                        "robot.sot");
    engine.pool().add(std::make_unique<StandInPGselec>("PGselec"), "StandInPGselec");
    interpreter.runText("plug pg.comref PGselec.sin\n", "robot.sot");
  }
  template <class T> T read(const std::string& signal) {
    return std::get<T>(engine.pool().signal(signal).read(engine.time()));
  }

  graph::Engine engine;
  script::Interpreter interpreter{engine};
};

TEST_F(PaperScriptTest, SectionIIIBSnippetsRunVerbatimOnTheRealClasses) {
  buildRobot();
  const std::string help = interpreter.runText("pool.help\n", "paper");
  EXPECT_EQ(help.rfind("Pool:\n", 0), 0u) << help;
  for (const char* line : {"- list", "- listFeature", "- listTask", "- writegraph"}) {
    EXPECT_NE(help.find(line), std::string::npos) << help;
  }

  interpreter.runText(R"(new FeatureGeneric featureCom
plug dyn.com featureCom.errorIN
plug dyn.Jcom featureCom.jacobianIN
new FeatureGeneric featureComDes
set featureComDes.errorIN [3](0,-0,0.64)
set featureCom.sdes featureComDes
)",
                      "paper");
  // dyn's CoM is HRP-2's in half-sitting, as the model library computes it on its own:
  // 0.808 m high, within 4 mm of the middle of the ankles (0.0095 m ahead of the waist).
  const model::Model hrp2 = model::loadUrdf(sot::test::hrp2UrdfPath());
  model::Data data(hrp2);
  model::forwardKinematics(hrp2, data, sot::test::halfSitting());
  const Eigen::Vector3d com = model::centerOfMass(hrp2, data);
  const graph::Vector dynCom = read<graph::Vector>("dyn.com");
  EXPECT_LT((dynCom - com).norm(), 1e-12) << dynCom.transpose();
  EXPECT_NEAR(dynCom.x(), 0.01289, 1e-4);
  EXPECT_NEAR(dynCom.y(), 0.00157, 1e-4);
  EXPECT_NEAR(dynCom.z(), 0.80850, 1e-4);
  const Eigen::Vector3d betweenAnkles = 0.5 * (read<graph::Homogeneous>("dyn.rleg").topRightCorner<3, 1>() +
                                               read<graph::Homogeneous>("dyn.lleg").topRightCorner<3, 1>());
  EXPECT_LT((dynCom.head<2>() - betweenAnkles.head<2>()).norm(), 0.004);
  EXPECT_LT((read<graph::Vector>("featureCom.error") - (dynCom - Eigen::Vector3d(0, 0, 0.64))).norm(), 1e-15);
  EXPECT_EQ(read<graph::Matrix>("featureCom.jacobian"), read<graph::Matrix>("dyn.Jcom"));

  interpreter.runText(R"(plug PGselec.scomref featureComDes.errorIN
new Task taskCom
taskCom.add featureCom
sot.push taskCom
dyn2.createOpPoint rleg 6
dyn2.createOpPoint lleg 12
new FeaturePoint6dRelative featureTwofeet
plug dyn.Jrleg featureTwofeet.Jq
plug dyn.Jlleg featureTwofeet.JqRef
plug dyn.rleg featureTwofeet.position
plug dyn.lleg featureTwofeet.positionRef
pg.parsecmd :singlesupporttime 0.780
)",
                      "paper");
  // Standing, pg's CoM reference is where dyn's CoM is: the CoM task has nothing to do.
  EXPECT_LT(read<graph::Vector>("featureCom.error").norm(), 1e-12)
      << read<graph::Vector>("featureCom.error").transpose();
  // featureTwofeet: the right ankle seen from the left one, 0.19 m to its right, both flat.
  const graph::Vector twoFeet = read<graph::Vector>("featureTwofeet.error");
  ASSERT_EQ(twoFeet.size(), 6);
  EXPECT_LT((twoFeet - (graph::Vector(6) << 0, -0.19, 0, 0, 0, 0).finished()).norm(), 1e-9) << twoFeet.transpose();
  // The same right ankle from dyn2, which made its own op points in the same model.
  EXPECT_TRUE(read<graph::Homogeneous>("dyn2.rleg").isApprox(read<graph::Homogeneous>("dyn.rleg"), 1e-15));

  // A walk with the paper's timing: pg's CoM reference leaves dyn's CoM, and the SOT (taskCom
  // alone, gain 1, no damping) answers with the least-norm q̇ that cancels the error: Jcom·q̇ = −e.
  interpreter.runText("pg.parsecmd :stepseq 0 -0.095 0 0.2 0.19 0\n", "walk");
  auto& sot = dynamic_cast<StackOfTasks&>(engine.pool().get("sot"));
  int singleSupportTicks = 0;
  for (int tick = 0; tick < 2000 && read<graph::Vector>("pg.inprocess")[0] == 1.0; ++tick) {
    engine.tick();
    if (read<int>("pg.contactphase") != 0) ++singleSupportTicks;
    const graph::Vector error = read<graph::Vector>("featureCom.error");
    EXPECT_LT((error - (read<graph::Vector>("dyn.com") - read<graph::Vector>("pg.comref"))).norm(), 1e-15)
        << "tick " << tick;
    if (tick % 100 != 0) continue;
    const graph::Vector qdot = sot.control(engine.time());
    ASSERT_EQ(sot.failure(), "") << "tick " << tick;
    ASSERT_EQ(qdot.size(), 36);
    const graph::Matrix Jcom = read<graph::Matrix>("dyn.Jcom");
    EXPECT_LT((Jcom * qdot + error).norm(), 1e-9 * (1 + error.norm())) << "tick " << tick;
    EXPECT_LT((qdot + Jcom.completeOrthogonalDecomposition().pseudoInverse() * error).norm(), 1e-9) << "tick " << tick;
  }
  EXPECT_EQ(read<graph::Vector>("pg.inprocess")[0], 0.0) << "the walk ends";
  // The one step and the closing one, 0.780 s each: the paper's line replaced the 0.7 s before it.
  EXPECT_EQ(singleSupportTicks, 2 * 156);
  // pg's CoM reference ends between the feet, 0.2 m ahead; dyn's stayed (nothing moves the robot here).
  EXPECT_NEAR(read<graph::Vector>("featureCom.error").x(), dynCom.x() - (0.00949046 + 0.2), 2e-3);

  EXPECT_EQ(interpreter.runText("pool.listFeature\n"), "featureCom\nfeatureComDes\nfeatureTwofeet\n");
  EXPECT_EQ(interpreter.runText("pool.listTask\n"), "taskCom\n");
  const std::string dot = engine.pool().graphviz();
  EXPECT_NE(dot.find("\"taskCom\" [label=\"taskCom\\nTask\", color=\"blue\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"featureCom\" [label=\"featureCom\\nFeatureGeneric\", color=\"darkgreen\"]"), std::string::npos)
      << dot;
}

TEST_F(PaperScriptTest, AMistypedFeatureIsAnErrorWithItsLineAndASuggestion) {
  interpreter.runText("loadPlugin sot-core\nnew SOT sot\nnew FeatureGeneric featureCom\nnew Task taskCom\n", "setup");
  try {
    interpreter.runText("taskCom.add featureCom\ntaskCom.add featureCo\n", "walk.sot");
    FAIL() << "expected an error";
  } catch (const script::ScriptError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("walk.sot:2"), std::string::npos) << what;
    EXPECT_NE(what.find("featureCom"), std::string::npos) << what;
  }
  // Pushing a feature instead of a task fails and leaves the stack as it was.
  EXPECT_THROW(interpreter.runText("sot.push featureCom\n"), script::ScriptError);
  EXPECT_TRUE(dynamic_cast<StackOfTasks&>(engine.pool().get("sot")).tasks().empty());
}

}  // namespace
}  // namespace sot::core::test
