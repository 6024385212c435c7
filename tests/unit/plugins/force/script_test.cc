// The case study's switch (docs/case-study.md, the switch) written as a user would: a script loads
// sot-force, builds taskForce and taskForceLH on Dynamic's wrist op points, and once "walking"
// is over removes taskLegs and pushes them. The device is stood for by VectorConstants (state,
// and the wrist sensors, which read each hand's weight plus the person's push).
#include "../core/hrp2_kinematics.hh"
#include "source_tree.hh"

#include <sot/core/operator/vector_constant.hh>
#include <sot/core/task/stack_of_tasks.hh>
#include <sot/force/task_force.hh>
#include <sot/graph/engine.hh>
#include <sot/graph/value_text.hh>
#include <sot/script/interpreter.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sot::force {
namespace {

using core::test::halfSitting;

// A 0.8 kg hand, its CoM 6 cm down the forearm axis from the sensor, plus a push at the sensor.
graph::Vector sensorReading(const graph::Homogeneous& sensorPose, const Eigen::Vector3d& worldPush) {
  const Eigen::Matrix3d R = sensorPose.topLeftCorner<3, 3>();
  const Eigen::Vector3d weight(0, 0, -9.81 * 0.8);
  const Eigen::Vector3d com(0, 0, -0.06);
  graph::Vector w(6);
  w.head<3>() = R.transpose() * (weight + worldPush);
  w.tail<3>() = com.cross(R.transpose() * weight);
  return w;
}

TEST(ForceScript, CaseStudySwitchToBothAdmittanceTasks) {
  graph::Engine engine;
  script::Interpreter interpreter(engine);
  const graph::Vector q0 = halfSitting();
  interpreter.runText(R"(loadPlugin sot-core
loadPlugin sot-dynamic
loadPlugin sot-force
new VectorConstant state
state.set )" + graph::formatValue(q0) +
                          R"(
new VectorConstant forceRARM
forceRARM.resize 6
new VectorConstant forceLARM
forceLARM.resize 6
new Dynamic dyn
dyn.load hrp2
plug state.sout dyn.position
dyn.createOpPoint rleg 6
dyn.createOpPoint lleg 12
dyn.createOpPoint rwrist RARM_FORCE_SENSOR
dyn.createOpPoint lwrist LARM_FORCE_SENSOR
)",
                      "robot.sot");
  graph::Pool& pool = engine.pool();
  auto value = [&](const std::string& signal) { return pool.signal(signal).read(engine.time()); };
  interpreter.runFile(sot::test::sourceTreePath("tests/unit/plugins/standing-tasks.sot"));
  interpreter.runText(R"(# taskLegs stands for the walk's articular references
new FeaturePosture featureLegs
plug state.sout featureLegs.state
set featureLegs.posture )" +
                          graph::formatValue(q0) + R"(
set featureLegs.selec 000000111111111111111111111111111111
new Task taskLegs
taskLegs.add featureLegs
new SOT sot
plug dyn.inertia sot.weight
sot.push taskFeet
sot.push taskCom
sot.push taskLegs

new TaskForce taskForce
plug forceRARM.sout taskForce.force
plug dyn.rwrist taskForce.position
plug dyn.Jrwrist taskForce.Jq
plug dyn.inertia taskForce.inertia
set taskForce.damping [6,6]((100,0,0,0,0,0),(0,100,0,0,0,0),(0,0,100,0,0,0),(0,0,0,2,0,0),(0,0,0,0,2,0),(0,0,0,0,0,2))
new TaskForce taskForceLH
plug forceLARM.sout taskForceLH.force
plug dyn.lwrist taskForceLH.position
plug dyn.Jlwrist taskForceLH.Jq
plug dyn.inertia taskForceLH.inertia
set taskForceLH.maxVelocity 0.2
)",
                      "stack.sot");
  auto& state = dynamic_cast<core::VectorConstant&>(pool.get("state"));
  auto& forceRARM = dynamic_cast<core::VectorConstant&>(pool.get("forceRARM"));
  auto& forceLARM = dynamic_cast<core::VectorConstant&>(pool.get("forceLARM"));
  auto& sot = dynamic_cast<core::StackOfTasks&>(pool.get("sot"));
  const double dt = engine.dt();
  auto pose = [&](const char* signal) { return std::get<graph::Homogeneous>(value(signal)); };
  auto position = [&](const char* signal) { return Eigen::Vector3d(pose(signal).topRightCorner<3, 1>()); };
  graph::Vector q = q0;
  // One control period: the device's sensors, then the SOT, then q += q̇·dt.
  auto tick = [&](const Eigen::Vector3d& rightPush, const Eigen::Vector3d& leftPush) {
    engine.tick();
    forceRARM.setValue(sensorReading(pose("dyn.rwrist"), rightPush));
    forceLARM.setValue(sensorReading(pose("dyn.lwrist"), leftPush));
    q += sot.control(engine.time()) * dt;
    state.setValue(q);
  };
  for (int k = 0; k < 20; ++k) tick(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  ASSERT_EQ(sot.failure(), "");

  // Walking is over: the decision server's script.
  const std::string calibration = interpreter.runText(R"(sot.rm taskLegs
taskForce.calibrate
taskForceLH.calibrate
sot.push taskForce
sot.push taskForceLH
)",
                                                      "interaction.sot");
  EXPECT_NE(calibration.find("bias: the hand's 7.848 N"), std::string::npos) << calibration;
  EXPECT_NE(interpreter.runText("sot.display\n").find("4. taskForceLH"), std::string::npos);

  // Calibrated, no one touching: both wrists hold still.
  const Eigen::Vector3d right0 = position("dyn.rwrist");
  const Eigen::Vector3d left0 = position("dyn.lwrist");
  const Eigen::Vector3d rleg0 = position("dyn.rleg");
  for (int k = 0; k < 40; ++k) tick(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  ASSERT_EQ(sot.failure(), "");
  EXPECT_LT((position("dyn.rwrist") - right0).norm(), 1e-12);
  EXPECT_LT((position("dyn.lwrist") - left0).norm(), 1e-12);

  // The person takes both wrists: 10 N forward on the right, 10 N to the left and up on the left.
  const Eigen::Vector3d rightPush(10, 0, 0);
  const Eigen::Vector3d leftPush = Eigen::Vector3d(0, 1, 1).normalized() * 10;
  for (int k = 0; k < 99; ++k) tick(rightPush, leftPush);
  const Eigen::Vector3d right99 = position("dyn.rwrist");
  const Eigen::Vector3d left99 = position("dyn.lwrist");
  tick(rightPush, leftPush);
  ASSERT_EQ(sot.failure(), "");
  const Eigen::Vector3d rightMove = position("dyn.rwrist") - right0;
  const Eigen::Vector3d leftMove = position("dyn.lwrist") - left0;
  const double rightSpeed = (position("dyn.rwrist") - right99).norm() / dt;
  const double leftSpeed = (position("dyn.lwrist") - left99).norm() / dt;
  std::printf("0.5 s pushed: right wrist %.4f m (%.2f deg off) at %.4f m/s, left %.4f m (%.2f deg off) at %.4f m/s\n",
              rightMove.norm(), std::acos(rightMove.normalized().dot(rightPush.normalized())) * 180 / std::numbers::pi,
              rightSpeed, leftMove.norm(),
              std::acos(leftMove.normalized().dot(leftPush.normalized())) * 180 / std::numbers::pi, leftSpeed);
  EXPECT_GT(rightMove.normalized().dot(rightPush.normalized()), std::cos(3 * std::numbers::pi / 180));
  EXPECT_GT(leftMove.normalized().dot(leftPush.normalized()), std::cos(3 * std::numbers::pi / 180));
  // Both tend to B⁻¹f = (10 N − the 1 N dead band) / 100 N·s/m = 0.09 m/s, under the left one's
  // 0.2 m/s bound; the distance is 0.5 s of it less the transient of Λ/B.
  EXPECT_NEAR(rightSpeed, 0.09, 0.003);
  EXPECT_NEAR(leftSpeed, 0.09, 0.003);
  for (const double move : {rightMove.norm(), leftMove.norm()}) {
    EXPECT_GT(move, 0.85 * 0.045);
    EXPECT_LT(move, 0.045);
  }
  EXPECT_LT((position("dyn.rleg") - rleg0).norm(), 1e-6);
  EXPECT_NE(interpreter.runText("taskForce.status\n").find("ok at tick"), std::string::npos);

  // A broken left sensor: control = 0 for the tick, and both statuses say why.
  engine.tick();
  forceRARM.setValue(sensorReading(pose("dyn.rwrist"), rightPush));
  graph::Vector broken = graph::Vector::Zero(6);
  broken[2] = std::nan("");
  forceLARM.setValue(broken);
  EXPECT_EQ(sot.control(engine.time()).norm(), 0.0);
  const std::string status = interpreter.runText("sot.status\n");
  EXPECT_NE(status.find("task 'taskForceLH'"), std::string::npos) << status;
  EXPECT_NE(status.find("NaN"), std::string::npos) << status;
  EXPECT_NE(interpreter.runText("taskForceLH.status\n").find("failed at tick"), std::string::npos);
  const std::string help = interpreter.runText("taskForce.help\n");
  EXPECT_NE(help.find("Frames:"), std::string::npos) << help;
}

}  // namespace
}  // namespace sot::force
