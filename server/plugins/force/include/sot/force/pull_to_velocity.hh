// PullToVelocity: how far a person has pulled the robot's hands from where they rest, relative to
// the body that carries them, turned into a walking velocity for the pattern generator, so that
// the robot is led by the hand:
//
//   plug dyn.rwrist lead.rightHand       plug dyn.lwrist lead.leftHand
//   plug dyn.waist lead.carrier          lead.rest          (the hands' rest: where they are now)
//   plug lead.velocity pg.velocity       pg.parsecmd :velocity on
//
//   displacement = [forward, leftward (m), turn (°)]: the planar motion, in the carrier's frame,
//                  that takes the pair of hands (their midpoint, and the line from the left hand
//                  to the right one) from its rest to where it is now. Walking that motion brings
//                  the hands back to their rest: a pure turn of the hands about the carrier's
//                  origin asks the robot to turn in place, a turn about a point ahead of it to
//                  walk round that point.
//   velocity     = [vx, vy (m/s), ω (°/s)]: each component of displacement + lead × its rate
//                  (the rate leads the hands' move: the robot sets off as the person does, not
//                  once the hands are far) beyond its dead band (continuous: shortened by it),
//                  times its gain, bounded, then smoothed by a first-order filter; what
//                  pg.velocity takes.
//
// The mapping is the entity's inputs, so a user can change it or replace the entity; the rest
// is taken at the first computation if `rest` was not run.
#pragma once

#include <sot/graph/entity.hh>

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <string>

namespace sot::force {

class PullToVelocity final : public graph::Entity {
 public:
  explicit PullToVelocity(const std::string& name);

  graph::Input<graph::Homogeneous> rightHand{this, "rightHand", "world placement (4x4) of the right hand"};
  graph::Input<graph::Homogeneous> leftHand{this, "leftHand", "world placement (4x4) of the left hand"};
  graph::Input<graph::Homogeneous> carrier{this, "carrier", "world placement (4x4) of the body that carries them"};
  graph::Input<graph::Vector> deadband{this, "deadband", "forward, leftward (m), turn (°) ignored",
                                       graph::Vector(Eigen::Vector3d(0.02, 0.02, 2.0))};
  graph::Input<graph::Vector> gain{this, "gain", "1/s each: m/s per m, m/s per m, °/s per °",
                                   graph::Vector(Eigen::Vector3d(2.0, 1.0, 1.0))};
  graph::Input<graph::Vector> limit{this, "limit", "bound on |vx|, |vy| (m/s), |ω| (°/s)",
                                    graph::Vector(Eigen::Vector3d(0.25, 0.1, 20.0))};
  graph::Input<double> lead{this, "lead", "s: how much of the displacement's rate is added to it", 0.0};
  graph::Input<double> smoothing{this, "smoothing", "time constant (s) of the velocity's low-pass", 0.3};
  graph::Output<graph::Vector> displacement{this, "displacement", "the pull: forward, leftward (m), turn (°)"};
  graph::Output<graph::Vector> velocity{this, "velocity", "the walking velocity: vx vy (m/s) ω (°/s)"};

  // The hands' placement relative to the carrier now becomes their rest.
  void takeRest(graph::Time t);

 private:
  void computeDisplacement(graph::Vector& out, graph::Time t);
  void computeVelocity(graph::Vector& out, graph::Time t);
  Eigen::Vector3d relative(graph::Input<graph::Homogeneous>& hand, graph::Time t);
  Eigen::Vector3d checkedParameter(graph::Input<graph::Vector>& parameter, graph::Time t);

  // The pair of hands in the carrier's frame: midpoint (x, y) and heading (rad).
  Eigen::Vector3d pairPose(graph::Time t);

  std::optional<Eigen::Vector3d> rest_;  // the pair's pose at rest
  // The filter's output and the displacement (for its rate) at the tick `time` they were last
  // computed, and the same before that tick's step, so that a recomputation redoes the step.
  struct FilterState {
    Eigen::Vector3d filtered = Eigen::Vector3d::Zero(), previous = Eigen::Vector3d::Zero();
    graph::Time time = std::numeric_limits<graph::Time>::min();
  };
  FilterState state_, stateBefore_;
};

}  // namespace sot::force
