// Entity PatternGenerator (`pg`): walking references for HRP-2 from Kajita's preview control.
//
//   pg.parsecmd :singlesupporttime 0.78      timing, heights, sampling, preview (before walking)
//   pg.parsecmd :stepseq 0 -0.095 0  0.2 0.19 0  0.2 -0.19 0
//   pg.addStep 0.2 0.19 0                    one more step (or a one-step walk when standing)
//   pg.parsecmd :stop                        end at the next double support
//   pg.parsecmd :velocity 0.1 0 5            on-line walking: steps chosen each step from the
//                                            velocity (vx vy m/s, ω °/s, support foot frame)
//   pg.parsecmd :velocity on                 the same from the input `velocity` (plugged)
//
// A walk starts at the tick after `:stepseq`, from the robot's `position` at that moment, and
// `inprocess` is 1 until its last sample. Two ways to use the references:
//   articular: plug pg.jointref into a posture feature of taskLegs;
//   CoM/feet:  plug comref, leftfootref, rightfootref into the desired CoM and feet features.
// Foot references are the ankle frames (RLEG_LINK5, LLEG_LINK5, 0.105 m above the soles) — the
// op-points `rleg 6` and `lleg 12` of Dynamic. Standing, the outputs hold the robot's `position`
// (before any walk) or the last sample of the last walk.
#pragma once

#include <sot/pattern_generator/velocity_steps.hh>
#include <sot/pattern_generator/walk_generator.hh>

#include <sot/graph/entity.hh>

#include <limits>
#include <memory>

namespace sot::pattern_generator {

class PatternGenerator final : public graph::Entity {
 public:
  // On line, a changed velocity is looked at every kRedecideInterval s at most (a stop too).
  static constexpr double kRedecideInterval = 0.1;

  explicit PatternGenerator(const std::string& name);
  ~PatternGenerator() override;

  graph::Input<graph::Vector> position{this, "position", "the robot state (36), where walks start from"};
  graph::Input<graph::Vector> velocity{this, "velocity",
                                       "on-line walking velocity (3): vx vy (m/s) ω (°/s) in the support foot's frame"};
  graph::Output<graph::Vector> comref{this, "comref", "CoM reference (3)"};
  graph::Output<graph::Vector> dcomref{this, "dcomref", "CoM velocity reference (3)"};
  graph::Output<graph::Vector> zmpref{this, "zmpref", "ZMP reference of the cart-table model (3, on the ground)"};
  graph::Output<graph::Homogeneous> leftfootref{this, "leftfootref", "left ankle frame reference"};
  graph::Output<graph::Homogeneous> rightfootref{this, "rightfootref", "right ankle frame reference"};
  graph::Output<graph::Vector> waistattitude{this, "waistattitude", "waist roll pitch yaw reference (3)"};
  graph::Output<graph::Vector> waistposition{this, "waistposition", "waist position reference (3)"};
  graph::Output<graph::Vector> jointref{this, "jointref",
                                        "whole-body reference (36): waist and legs from the IK, upper body held"};
  graph::Output<graph::Vector> zmpplan{this, "zmpplan", "multibody ZMP of jointref (3)"};
  graph::Output<int> contactphase{this, "contactphase", "0 double support, 1 left foot support, 2 right foot support"};
  graph::Output<graph::Vector> inprocess{this, "inprocess", "[1](1) while walking, [1](0) otherwise"};
  graph::Output<graph::Vector> footprints{
      this, "footprints", "the walk's footprints not yet landed: x y θ (rad) side (0 right, 1 left), 4 per footprint"};

  // Parses one parsecmd line (the words after `parsecmd`); throws GraphError naming the fault.
  std::string parseCommand(std::span<const std::string> words);
  const WalkParameters& nextWalkParameters() const { return parameters_; }
  // First tick of the current (or last) walk; meaningful once a walk was planned.
  graph::Time walkStart() const { return walkStart_; }
  WalkGenerator& generator();

 private:
  // The parsecmd commands, one table (pattern_generator.cc) for the dispatch, the help and errors.
  struct ParsecmdCommand;
  static const std::vector<ParsecmdCommand>& parsecmdCommands();
  // Whether a walk is under way at the engine's current tick.
  bool walkingNow() const;
  const WalkSample& current(graph::Time t);
  double sampleIndex(graph::Time t) const;
  bool walkingAt(graph::Time t) const;
  void startWalk(std::span<const RelativeStep> steps);
  // Plans a walk from q starting at the next tick, leaving the outputs to the caller.
  void planWalk(const graph::Vector& q, std::span<const RelativeStep> steps, const WalkParameters& parameters);
  // An on-line walk starts sooner than a planned one: its initial hold at most kOnlineInitialHold,
  // its initial double support at most one step period,
  static constexpr double kOnlineInitialHold = 0.4;
  // and its final hold at most kOnlineFinalHold: a person who leads on after a stop waits less.
  static constexpr double kOnlineFinalHold = 1.0;
  WalkParameters onlineStart() const;
  // :stop and :velocity off: on-line walking off, the walk ending at its next double support.
  void stopWalk();
  void addSteps(std::span<const RelativeStep> steps);
  // The first triple of a walk from standing in q: the `support` foot where it stands.
  RelativeStep supportTriple(const graph::Vector& q, Foot support);
  // On-line walking, before the references of tick t: starts a walk when standing and asked to
  // move, and chooses the steps not begun each time a swing begins or the velocity changes.
  void steer(graph::Time t);
  WalkVelocity commandedVelocity(graph::Time t);
  void invalidateOutputs();
  graph::Vector readPosition(graph::Time t);

  std::string modelPath_;  // empty: HRP-2, found by name as `dyn.load hrp2` finds it
  std::unique_ptr<model::Model> model_;
  std::unique_ptr<WalkGenerator> generator_;
  WalkParameters parameters_;
  graph::Time commandTime_ = 0, walkStart_ = 0;
  graph::Time currentTime_ = std::numeric_limits<graph::Time>::min();
  bool currentValid_ = false;
  bool online_ = false;   // :velocity
  int stepsDecided_ = 0;  // on-line: the steps begun when the future ones were last chosen
  WalkVelocity decided_;  // on-line: the velocity they were chosen for, and when
  graph::Time decidedAt_ = 0;
  // Between swing begins the steps are chosen again when the velocity has changed by more than
  // these, at most every kRedecideInterval s.
  static constexpr double kRedecideLinear = 0.01, kRedecideTurnDegrees = 1.0;
  static constexpr double kRedecideLock = 0.2;  // s: a swing beginning sooner keeps its footprint
  VelocityLimits velocityLimits_;
  WalkSample current_, next_;
};

}  // namespace sot::pattern_generator
