// The HRP-2 stack of the closed-loop test and of bench_core, built from sot-core entities:
//   1. taskFeet    both ankles fixed where they are (two FeaturePoint6d, 12 rows)
//   2. taskCom     the CoM 3 cm forward (FeatureGeneric on the CoM and its Jacobian)
//   3. taskWrist   the right wrist 20 cm ahead, same orientation (FeaturePoint6d)
//   4. taskPosture the 30 joints toward half-sitting (FeaturePosture)
// setState(q) feeds the features from sot_model, as the Dynamic entity would.
#pragma once

#include "hrp2_kinematics.hh"

#include <sot/core/feature_generic.hh>
#include <sot/core/feature_point6d.hh>
#include <sot/core/feature_posture.hh>
#include <sot/core/stack_of_tasks.hh>
#include <sot/core/task.hh>
#include <sot/graph/engine.hh>

#include <string>

namespace sot::core::test {

struct Hrp2StackGains {
  double feet = 50;
  double com = 2;
  double wrist = 2;
  double posture = 0.5;
};

class Hrp2Stack {
  // First member: the plugin is loaded before the entities below are created.
  Engine& engine_;

 public:
  static constexpr const char* kRightAnkle = "RLEG_LINK5";
  static constexpr const char* kLeftAnkle = "LLEG_LINK5";
  static constexpr const char* kRightWrist = "RARM_LINK6";

  Hrp2Stack(Engine& engine, const Vector& q0, Hrp2StackGains gains = {}) : engine_(withCorePlugin(engine)) {
    kin.update(q0);
    rleg0 = kin.pose(kRightAnkle);
    lleg0 = kin.pose(kLeftAnkle);
    comTarget = kin.com() + Eigen::Vector3d(0.03, 0, 0);
    wristTarget = kin.pose(kRightWrist);
    wristTarget(0, 3) += 0.2;

    auto& rlegDes = make<FeaturePoint6d>("FeaturePoint6d", "featureRlegDes");
    auto& llegDes = make<FeaturePoint6d>("FeaturePoint6d", "featureLlegDes");
    rlegDes.position.set(rleg0);
    llegDes.position.set(lleg0);
    rleg.sdes.set(EntityRef{&rlegDes});
    lleg.sdes.set(EntityRef{&llegDes});
    run(taskFeet, "add", "featureRleg");
    run(taskFeet, "add", "featureLleg");
    taskFeet.controlGain.set(gains.feet);

    auto& comDes = make<FeatureGeneric>("FeatureGeneric", "featureComDes");
    comDes.errorIN.set(comTarget);
    com.sdes.set(EntityRef{&comDes});
    run(taskCom, "add", "featureCom");
    taskCom.controlGain.set(gains.com);

    auto& wristDes = make<FeaturePoint6d>("FeaturePoint6d", "featureWristDes");
    wristDes.position.set(wristTarget);
    wrist.sdes.set(EntityRef{&wristDes});
    run(taskWrist, "add", "featureWrist");
    taskWrist.controlGain.set(gains.wrist);

    posture.posture.set(halfSitting());
    posture.selec.set(Flags::fromBits("000000" + std::string(30, '1')));
    run(taskPosture, "add", "featurePosture");
    taskPosture.controlGain.set(gains.posture);

    setState(q0);
    for (const char* task : {"taskFeet", "taskCom", "taskWrist", "taskPosture"}) run(sot, "push", task);
  }

  void setState(const Vector& q) {
    kin.update(q);
    rleg.position.set(kin.pose(kRightAnkle));
    rleg.Jq.set(kin.jacobian(kRightAnkle, model::ReferenceFrame::Local));
    lleg.position.set(kin.pose(kLeftAnkle));
    lleg.Jq.set(kin.jacobian(kLeftAnkle, model::ReferenceFrame::Local));
    com.errorIN.set(kin.com());
    com.jacobianIN.set(kin.comJacobian());
    wrist.position.set(kin.pose(kRightWrist));
    wrist.Jq.set(kin.jacobian(kRightWrist, model::ReferenceFrame::Local));
    posture.state.set(q);
  }

  Hrp2Kinematics kin;
  Homogeneous rleg0, lleg0, wristTarget;
  Vector comTarget;

 private:
  template <class T>
  T& make(const std::string& className, const std::string& name) {
    return dynamic_cast<T&>(engine_.pool().create(className, name));
  }
  static void run(Entity& e, const std::string& command, const std::string& arg) {
    e.runCommand(command, std::vector<std::string>{arg});
  }

  static Engine& withCorePlugin(Engine& engine) {
    engine.plugins().load("sot-core");
    return engine;
  }

 public:
  FeaturePoint6d& rleg = make<FeaturePoint6d>("FeaturePoint6d", "featureRleg");
  FeaturePoint6d& lleg = make<FeaturePoint6d>("FeaturePoint6d", "featureLleg");
  FeatureGeneric& com = make<FeatureGeneric>("FeatureGeneric", "featureCom");
  FeaturePoint6d& wrist = make<FeaturePoint6d>("FeaturePoint6d", "featureWrist");
  FeaturePosture& posture = make<FeaturePosture>("FeaturePosture", "featurePosture");
  Task& taskFeet = make<Task>("Task", "taskFeet");
  Task& taskCom = make<Task>("Task", "taskCom");
  Task& taskWrist = make<Task>("Task", "taskWrist");
  Task& taskPosture = make<Task>("Task", "taskPosture");
  StackOfTasks& sot = make<StackOfTasks>("SOT", "sot");
};

}  // namespace sot::core::test
