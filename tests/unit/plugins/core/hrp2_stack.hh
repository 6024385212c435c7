// The HRP-2 stack of the closed-loop test and of bench_core, built from sot-core entities:
//   1. taskFeet    both ankles fixed where they are (two FeaturePoint6d, 12 rows)
//   2. taskCom     the CoM 3 cm forward (FeatureGeneric on the CoM and its Jacobian)
//   3. taskWrist   the right wrist 20 cm ahead, same orientation (FeaturePoint6d)
//   4. taskPosture the 30 joints toward half-sitting (FeaturePosture)
// setState(q) feeds the features from sot_model, as the Dynamic entity would.
#pragma once

#include "hrp2_standing_tasks.hh"

namespace sot::core::test {

struct Hrp2StackGains : StandingGains {
  double wrist = 2;
};

class Hrp2Stack : public Hrp2StandingTasks {
 public:
  static constexpr const char* kRightWrist = "RARM_LINK6";

  Hrp2Stack(graph::Engine& engine, const graph::Vector& q0, Hrp2StackGains gains = {})
      : Hrp2StandingTasks(engine, {"sot-core"}, q0, Eigen::Vector3d(0.03, 0, 0), gains) {
    wristTarget = kin.pose(kRightWrist);
    wristTarget(0, 3) += 0.2;
    auto& wristDes = make<FeaturePoint6d>("FeaturePoint6d", "featureWristDes");
    wristDes.position.set(wristTarget);
    wrist.sdes.set(graph::EntityRef{&wristDes});
    taskWrist.addFeature(wrist);
    taskWrist.controlGain.set(gains.wrist);
    setState(q0);
    for (Task* task : {&taskFeet, &taskCom, &taskWrist, &taskPosture}) sot.push(*task);
  }

  void setState(const graph::Vector& q) {
    setStandingState(q);
    wrist.position.set(kin.pose(kRightWrist));
    wrist.Jq.set(kin.jacobian(kRightWrist, model::ReferenceFrame::Local));
  }

  graph::Homogeneous wristTarget;
  FeaturePoint6d& wrist = make<FeaturePoint6d>("FeaturePoint6d", "featureWrist");
  Task& taskWrist = make<Task>("Task", "taskWrist");
};

}  // namespace sot::core::test
