// The HRP-2 closed loop of hrp2_closed_loop_test.cc, built the way a user would: a script
// through sot::script::Interpreter, the model from the Dynamic entity (sot-dynamic), the state
// held by a VectorConstant standing for the device. Checks the same properties: feet fixed,
// CoM and wrist decaying at their gains, joint limits kept.
#include "hrp2_kinematics.hh"
#include "source_tree.hh"

#include <sot/core/operator/vector_constant.hh>
#include <sot/core/task/stack_of_tasks.hh>
#include <sot/graph/engine.hh>
#include <sot/graph/value_text.hh>
#include <sot/script/interpreter.hh>

#include <gtest/gtest.h>

#include <cmath>

namespace sot::core::test {
namespace {

TEST(ScriptClosedLoop, Hrp2StackBuiltByScriptOnTheDynamicEntity) {
  graph::Engine engine;
  script::Interpreter interpreter(engine);
  const graph::Vector q0 = halfSitting();
  interpreter.runText(R"(loadPlugin sot-core
loadPlugin sot-dynamic
new VectorConstant state
state.set )" + graph::formatValue(q0) +
                          R"(
new Dynamic dyn
dyn.load hrp2
plug state.sout dyn.position
dyn.createOpPoint rleg 6
dyn.createOpPoint lleg 12
dyn.createOpPoint rwrist RARM_JOINT6
)",
                      "robot.sot");
  graph::Pool& pool = engine.pool();
  auto value = [&](const std::string& signal) { return pool.signal(signal).read(engine.time()); };
  graph::Homogeneous wristTarget = std::get<graph::Homogeneous>(value("dyn.rwrist"));
  wristTarget(0, 3) += 0.2;
  const graph::Vector comTarget = std::get<graph::Vector>(value("dyn.com")) + Eigen::Vector3d(0.03, 0, 0);

  interpreter.runFile(sot::test::sourceTreePath("tests/unit/plugins/standing-tasks.sot"));
  interpreter.runText("set featureComDes.errorIN " + graph::formatValue(comTarget) + R"(

new FeaturePoint6d featureWrist
plug dyn.rwrist featureWrist.position
plug dyn.Jrwrist featureWrist.Jq
new FeaturePoint6d featureWristDes
set featureWristDes.position )" +
                          graph::formatValue(wristTarget) + R"(
set featureWrist.sdes featureWristDes
new Task taskWrist
taskWrist.add featureWrist
set taskWrist.controlGain 2

new FeaturePosture featurePosture
plug state.sout featurePosture.state
set featurePosture.posture )" +
                          graph::formatValue(q0) + R"(
set featurePosture.selec 000000111111111111111111111111111111
new Task taskPosture
taskPosture.add featurePosture
set taskPosture.controlGain 0.5

new SOT sot
sot.push taskFeet
sot.push taskCom
sot.push taskWrist
sot.push taskPosture
)",
                      "stack.sot");

  auto& state = dynamic_cast<VectorConstant&>(pool.get("state"));
  auto& sot = dynamic_cast<StackOfTasks&>(pool.get("sot"));
  const graph::Homogeneous rleg0 = std::get<graph::Homogeneous>(value("dyn.rleg"));
  const graph::Homogeneous lleg0 = std::get<graph::Homogeneous>(value("dyn.lleg"));
  const double comError0 = std::get<graph::Vector>(value("featureCom.error")).norm();
  const double wristError0 = std::get<graph::Vector>(value("featureWrist.error")).norm();
  ASSERT_NEAR(comError0, 0.03, 1e-12);
  ASSERT_NEAR(wristError0, 0.2, 1e-12);

  const model::Model& robot = hrp2();
  const double dt = engine.dt();
  const int steps = static_cast<int>(std::lround(3.0 / dt));
  graph::Vector q = q0;
  double feetDrift = 0;
  for (int k = 1; k <= steps; ++k) {
    engine.tick();
    const graph::Vector qdot = sot.control(engine.time());
    ASSERT_EQ(sot.failure(), "") << "tick " << k;
    q += qdot * dt;
    state.setValue(q);
    for (int i = 6; i < 36; ++i) {
      ASSERT_GE(q[i], robot.lowerPositionLimits[i]) << robot.jointNames[i - 6];
      ASSERT_LE(q[i], robot.upperPositionLimits[i]) << robot.jointNames[i - 6];
    }
    for (const auto& [signal, start] : {std::pair{"dyn.rleg", rleg0}, std::pair{"dyn.lleg", lleg0}}) {
      const graph::Homogeneous M = std::get<graph::Homogeneous>(value(signal));
      feetDrift = std::max(feetDrift, (M.topRightCorner<3, 1>() - start.topRightCorner<3, 1>()).norm());
    }
    const double comError = std::get<graph::Vector>(value("featureCom.error")).norm();
    const double wristError = std::get<graph::Vector>(value("featureWrist.error")).norm();
    EXPECT_NEAR(comError, comError0 * std::pow(1 - 2 * dt, k), 0.01 * comError0) << "tick " << k;
    EXPECT_NEAR(wristError, wristError0 * std::pow(1 - 2 * dt, k), 0.01 * wristError0) << "tick " << k;
  }
  EXPECT_LT(feetDrift, 1e-6);
  EXPECT_NE(interpreter.runText("sot.display\n").find("4. taskPosture: 30 rows"), std::string::npos);
}

}  // namespace
}  // namespace sot::core::test
