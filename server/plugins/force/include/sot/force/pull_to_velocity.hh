// PullToVelocity: how far a person has pulled the robot's hands from where they rest, relative to
// the body that carries them, turned into a walking velocity for the pattern generator, so that
// the robot is led by the hand:
//
//   plug dyn.rwrist lead.rightHand       plug dyn.lwrist lead.leftHand
//   plug dyn.waist lead.carrier          lead.rest          (the hands' rest: where they are now)
//   plug lead.velocity pg.velocity       pg.parsecmd :velocity on
//
//   displacement = [forward, leftward, twist] (m): the hands' mean move from their rest, in the
//                  carrier's frame, and half of the right hand's forward move minus the left's
//                  (a person turning left pulls the robot's right hand and pushes its left)
//   velocity     = [vx, vy (m/s), ω (°/s)]: each component of the displacement beyond its dead
//                  band (continuous: shortened by it), times its gain, bounded, then smoothed by
//                  a first-order filter; what pg.velocity takes.
//
// The mapping is the entity's inputs, so a user can change it or replace the entity; the rest
// is taken at the first computation if `rest` was not run.
#pragma once

#include <sot/graph/entity.hh>

#include <Eigen/Core>

#include <optional>
#include <string>

namespace sot::force {

class PullToVelocity final : public graph::Entity {
 public:
  explicit PullToVelocity(const std::string& name);

  graph::Input<graph::Homogeneous> rightHand{this, "rightHand", "world placement (4x4) of the right hand"};
  graph::Input<graph::Homogeneous> leftHand{this, "leftHand", "world placement (4x4) of the left hand"};
  graph::Input<graph::Homogeneous> carrier{this, "carrier", "world placement (4x4) of the body that carries them"};
  graph::Input<graph::Vector> deadband{this, "deadband", "forward, leftward, twist (m) ignored",
                                       graph::Vector(Eigen::Vector3d(0.02, 0.02, 0.01))};
  graph::Input<graph::Vector> gain{this, "gain", "1/s, 1/s and °/s per m beyond the dead band",
                                   graph::Vector(Eigen::Vector3d(2.0, 1.0, 300.0))};
  graph::Input<graph::Vector> limit{this, "limit", "bound on |vx|, |vy| (m/s), |ω| (°/s)",
                                    graph::Vector(Eigen::Vector3d(0.25, 0.1, 20.0))};
  graph::Input<double> smoothing{this, "smoothing", "time constant (s) of the velocity's low-pass", 0.3};
  graph::Output<graph::Vector> displacement{this, "displacement", "the pull: forward, leftward, twist (m)"};
  graph::Output<graph::Vector> velocity{this, "velocity", "the walking velocity: vx vy (m/s) ω (°/s)"};

  // The hands' placement relative to the carrier now becomes their rest.
  void takeRest(graph::Time t);

 private:
  void computeDisplacement(graph::Vector& out, graph::Time t);
  void computeVelocity(graph::Vector& out, graph::Time t);
  Eigen::Vector3d relative(graph::Input<graph::Homogeneous>& hand, graph::Time t);
  Eigen::Vector3d checkedParameter(graph::Input<graph::Vector>& parameter, graph::Time t);

  std::optional<Eigen::Vector3d> restRight_, restLeft_;
  Eigen::Vector3d filtered_ = Eigen::Vector3d::Zero(), filteredBefore_ = Eigen::Vector3d::Zero();
  graph::Time filterTime_;
};

}  // namespace sot::force
