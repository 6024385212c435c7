// The script snippets of the paper's §III-B, verbatim, through sot::script::Interpreter and the
// sot-core plugin. The entities the paper takes from other plugins (dyn, dyn2, PGselec, pg)
// are stand-ins with the same signals and commands, holding known values.
#include <sot/core/stack_of_tasks.hh>
#include <sot/graph/engine.hh>
#include <sot/script/interpreter.hh>

#include <gtest/gtest.h>

#include <memory>

namespace sot::core::test {
namespace {

constexpr int kDofs = 8;

// Like Dynamic: com, Jcom, and createOpPoint NAME RANK making NAME (pose) and JNAME (Jacobian).
class StandInDynamic final : public Entity {
 public:
  explicit StandInDynamic(const std::string& name) : Entity(name) {
    comValue << 0.01, 0.02, 0.7;
    comJacobian = Matrix::Zero(3, kDofs);
    comJacobian.leftCols(3).setIdentity();
    com.publish(comValue, 0);
    Jcom.publish(comJacobian, 0);
    addCommand("createOpPoint", {{"NAME", ArgKind::Text}, {"RANK", ArgKind::Integer}}, "an operational point",
               [this](const CommandArgs& args) {
                 createOpPoint(args.text(0), args.integer(1));
                 return std::string();
               });
  }
  void createOpPoint(const std::string& point, long rank) {
    Homogeneous pose = Homogeneous::Identity();
    pose(1, 3) = rank * 0.01;
    addDynamicSignal(std::make_unique<Output<Homogeneous>>(this, point, "pose")).publish(pose, 0);
    addDynamicSignal(std::make_unique<Output<Matrix>>(this, "J" + point, "Jacobian"))
        .publish(Matrix::Identity(6, kDofs), 0);
  }
  Eigen::Vector3d comValue;
  Matrix comJacobian;
  Output<Vector> com{this, "com", "centre of mass"};
  Output<Matrix> Jcom{this, "Jcom", "its Jacobian"};
};

class StandInSelection final : public Entity {
 public:
  explicit StandInSelection(const std::string& name) : Entity(name) {
    scomref.publish((Vector(3) << 0.03, 0, 0.68).finished(), 0);
  }
  Output<Vector> scomref{this, "scomref", "the CoM reference of the pattern generator"};
};

class StandInPatternGenerator final : public Entity {
 public:
  explicit StandInPatternGenerator(const std::string& name) : Entity(name) {
    addCommand("parsecmd", {{"ARGS", ArgKind::Rest}}, "a pattern-generator command", [this](const CommandArgs& args) {
      for (const std::string& w : args.rest(0)) received += (received.empty() ? "" : " ") + w;
      return std::string();
    });
  }
  std::string received;
};

class PaperScriptTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Pool& pool = engine.pool();
    dyn = static_cast<StandInDynamic*>(&pool.add(std::make_unique<StandInDynamic>("dyn"), "Dynamic"));
    // The paper creates the points on dyn2 and plugs them from dyn: both get them.
    dyn->createOpPoint("rleg", 6);
    dyn->createOpPoint("lleg", 12);
    pool.add(std::make_unique<StandInDynamic>("dyn2"), "Dynamic");
    pool.add(std::make_unique<StandInSelection>("PGselec"), "Selec_of_vector");
    pg = static_cast<StandInPatternGenerator*>(
        &pool.add(std::make_unique<StandInPatternGenerator>("pg"), "PatternGenerator"));
  }
  Engine engine;
  script::Interpreter interpreter{engine};
  StandInDynamic* dyn = nullptr;
  StandInPatternGenerator* pg = nullptr;
};

TEST_F(PaperScriptTest, SectionIIIBSnippetsRunVerbatim) {
  interpreter.runText("loadPlugin sot-core\nnew SOT sot\n", "setup");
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
  const Vector first = std::get<Vector>(engine.pool().signal("featureCom.error").read(engine.time()));
  EXPECT_LT((first - (Vector(3) << 0.01, 0.02, 0.06).finished()).norm(), 1e-15);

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
  const Time t = engine.time();
  // featureCom: s − s* with s* now from the pattern generator's reference.
  const Vector expected = (Vector(3) << 0.01 - 0.03, 0.02, 0.7 - 0.68).finished();
  EXPECT_LT((std::get<Vector>(engine.pool().signal("featureCom.error").read(t)) - expected).norm(), 1e-15);
  // The SOT: Jcom = [I 0], gain 1, so q̇ = [−e; 0].
  auto& sot = dynamic_cast<StackOfTasks&>(engine.pool().get("sot"));
  const Vector qdot = sot.control(t);
  ASSERT_EQ(qdot.size(), kDofs);
  EXPECT_LT((qdot.head<3>() + expected).norm(), 1e-12);
  EXPECT_LT(qdot.tail(kDofs - 3).norm(), 1e-12);
  // featureTwofeet: rleg relative to lleg is 0.06 m to the right.
  const Vector twoFeet = std::get<Vector>(engine.pool().signal("featureTwofeet.error").read(t));
  EXPECT_LT((twoFeet - (Vector(6) << 0, -0.06, 0, 0, 0, 0).finished()).norm(), 1e-15);
  EXPECT_EQ(pg->received, ":singlesupporttime 0.780");

  EXPECT_EQ(interpreter.runText("pool.listFeature\n"), "featureCom\nfeatureComDes\nfeatureTwofeet\n");
  EXPECT_EQ(interpreter.runText("pool.listTask\n"), "taskCom\n");
  EXPECT_NE(engine.pool().graphviz().find("taskCom"), std::string::npos);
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
