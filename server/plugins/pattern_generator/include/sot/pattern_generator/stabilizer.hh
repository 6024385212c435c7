// Entity Stabilizer: ankle damping control (ankle_damping_control.hh) between the pattern
// generator and the posture task. Off by default (jointref = jointrefIN).
//
//   new Stabilizer stab
//   plug OpenHRP.forceRLEG stab.forceRLEG      plug OpenHRP.forceLLEG stab.forceLLEG
//   plug pg.zmpplan stab.zmpplan               plug pg.contactphase stab.contactphase
//   plug pg.rightfootref stab.rightfootref     plug pg.leftfootref stab.leftfootref
//   plug pg.jointref stab.jointrefIN
//   plug stab.jointref featureLegs.posture     (instead of pg.jointref)
//   stab.on
//
// Wrenches are those of the ankle sensors: exerted by the ground on the foot, at the sole point
// 0.105 m under the ankle, in the foot frame. The corrections go to RLEG_JOINT4/5 and
// LLEG_JOINT4/5 (state entries 10, 11, 16, 17 of the HRP-2 state); `ankleoffsets` shows them.
#pragma once

#include <sot/pattern_generator/ankle_damping_control.hh>

#include <sot/graph/entity.hh>

#include <limits>

namespace sot::pattern_generator {

class Stabilizer final : public graph::Entity {
 public:
  explicit Stabilizer(const std::string& name);

  graph::Input<graph::Vector> forceRLEG{this, "forceRLEG",
                                        "right ankle wrench (6): ground on foot, at the sole, foot frame"};
  graph::Input<graph::Vector> forceLLEG{this, "forceLLEG", "left ankle wrench (6)"};
  graph::Input<graph::Vector> zmpplan{this, "zmpplan", "ZMP target (3), the plan's multibody ZMP"};
  graph::Input<int> contactphase{this, "contactphase", "0 double support, 1 left support, 2 right support", 0};
  graph::Input<graph::Homogeneous> rightfootref{this, "rightfootref", "right ankle frame reference"};
  graph::Input<graph::Homogeneous> leftfootref{this, "leftfootref", "left ankle frame reference"};
  graph::Input<graph::Vector> jointrefIN{this, "jointrefIN", "whole-body reference to correct (36)"};
  graph::Output<graph::Vector> jointref{this, "jointref", "jointrefIN with the ankle corrections"};
  graph::Output<graph::Vector> ankleoffsets{this, "ankleoffsets",
                                            "right pitch, right roll, left pitch, left roll offsets (rad)"};

  static constexpr int kRightAnklePitch = 10, kRightAnkleRoll = 11, kLeftAnklePitch = 16, kLeftAnkleRoll = 17;

 private:
  void advance(graph::Time t);

  AnkleDampingControl control_;
  bool on_ = false;
  graph::Time lastUpdate_ = std::numeric_limits<graph::Time>::min();
};

}  // namespace sot::pattern_generator
