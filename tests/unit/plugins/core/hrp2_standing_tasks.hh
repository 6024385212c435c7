// The standing part of the HRP-2 test stacks, built from sot-core entities, that sot-core's and
// sot-force's tests put their own tasks on:
//   taskFeet     both ankles fixed where they are at q0 (two FeaturePoint6d, 12 rows)
//   taskCom      the CoM at its q0 position plus an offset (FeatureGeneric on the CoM and Jcom)
//   taskPosture  the 30 joints toward half-sitting (FeaturePosture)
// and an empty SOT `sot`. setStandingState(q) feeds the features from sot_model, as the Dynamic
// entity would; a derived stack creates its own entities with make() and pushes the tasks.
#pragma once

#include "hrp2_kinematics.hh"

#include <sot/core/feature/feature_generic.hh>
#include <sot/core/feature/feature_point6d.hh>
#include <sot/core/feature/feature_posture.hh>
#include <sot/core/task/stack_of_tasks.hh>
#include <sot/core/task/task.hh>
#include <sot/graph/engine.hh>

#include <string>

namespace sot::core::test {

struct StandingGains {
  double feet = 50;
  double com = 2;
  double posture = 0.5;
};

class Hrp2StandingTasks {
  // First member: the plugins are loaded before the entities below are created.
  graph::Engine& engine_;

 public:
  static constexpr const char* kRightAnkle = "RLEG_LINK5";
  static constexpr const char* kLeftAnkle = "LLEG_LINK5";

  // `plugins`: loaded before any entity is made (sot-core, and those a derived stack needs).
  Hrp2StandingTasks(graph::Engine& engine, const std::vector<std::string>& plugins, const graph::Vector& q0,
                    const Eigen::Vector3d& comOffset, StandingGains gains)
      : engine_(withPlugins(engine, plugins)) {
    kin.update(q0);
    rleg0 = kin.pose(kRightAnkle);
    lleg0 = kin.pose(kLeftAnkle);
    comTarget = kin.com() + comOffset;

    auto& rlegDes = make<FeaturePoint6d>("FeaturePoint6d", "featureRlegDes");
    auto& llegDes = make<FeaturePoint6d>("FeaturePoint6d", "featureLlegDes");
    rlegDes.position.set(rleg0);
    llegDes.position.set(lleg0);
    rleg.sdes.set(graph::EntityRef{&rlegDes});
    lleg.sdes.set(graph::EntityRef{&llegDes});
    taskFeet.addFeature(rleg);
    taskFeet.addFeature(lleg);
    taskFeet.controlGain.set(gains.feet);

    auto& comDes = make<FeatureGeneric>("FeatureGeneric", "featureComDes");
    comDes.errorIN.set(comTarget);
    com.sdes.set(graph::EntityRef{&comDes});
    taskCom.addFeature(com);
    taskCom.controlGain.set(gains.com);

    posture.posture.set(halfSitting());
    posture.selec.set(graph::Flags::fromBits("000000" + std::string(30, '1')));
    taskPosture.addFeature(posture);
    taskPosture.controlGain.set(gains.posture);
    setStandingState(q0);
  }

  void setStandingState(const graph::Vector& q) {
    kin.update(q);
    rleg.position.set(kin.pose(kRightAnkle));
    rleg.Jq.set(kin.jacobian(kRightAnkle, model::ReferenceFrame::Local));
    lleg.position.set(kin.pose(kLeftAnkle));
    lleg.Jq.set(kin.jacobian(kLeftAnkle, model::ReferenceFrame::Local));
    com.errorIN.set(kin.com());
    com.jacobianIN.set(kin.comJacobian());
    posture.state.set(q);
  }

  Hrp2Kinematics kin;
  graph::Homogeneous rleg0, lleg0;
  graph::Vector comTarget;

 protected:
  template <class T> T& make(const std::string& className, const std::string& name) {
    return dynamic_cast<T&>(engine_.pool().create(className, name));
  }

 private:
  static graph::Engine& withPlugins(graph::Engine& engine, const std::vector<std::string>& plugins) {
    for (const std::string& plugin : plugins) engine.plugins().load(plugin);
    return engine;
  }

 public:
  FeaturePoint6d& rleg = make<FeaturePoint6d>("FeaturePoint6d", "featureRleg");
  FeaturePoint6d& lleg = make<FeaturePoint6d>("FeaturePoint6d", "featureLleg");
  FeatureGeneric& com = make<FeatureGeneric>("FeatureGeneric", "featureCom");
  FeaturePosture& posture = make<FeaturePosture>("FeaturePosture", "featurePosture");
  Task& taskFeet = make<Task>("Task", "taskFeet");
  Task& taskCom = make<Task>("Task", "taskCom");
  Task& taskPosture = make<Task>("Task", "taskPosture");
  StackOfTasks& sot = make<StackOfTasks>("SOT", "sot");
};

}  // namespace sot::core::test
