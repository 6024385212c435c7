// Entity PatternGenerator (`pg`): walking references for HRP-2 from Kajita's preview control.
//
//   pg.parsecmd :singlesupporttime 0.78      timing, heights, sampling, preview (before walking)
//   pg.parsecmd :stepseq 0 -0.095 0  0.2 0.19 0  0.2 -0.19 0
//   pg.addStep 0.2 0.19 0                    one more step (or a one-step walk when standing)
//   pg.parsecmd :stop                        end at the next double support
//
// A walk starts at the tick after `:stepseq`, from the robot's `position` at that moment, and
// `inprocess` is 1 until its last sample. Two ways to use the references:
//   articular: plug pg.jointref into a posture feature of taskLegs;
//   CoM/feet:  plug comref, leftfootref, rightfootref into the desired CoM and feet features.
// Foot references are the ankle frames (RLEG_LINK5, LLEG_LINK5, 0.105 m above the soles) — the
// op-points `rleg 6` and `lleg 12` of Dynamic. Standing, the outputs hold the robot's `position`
// (before any walk) or the last sample of the last walk.
#pragma once

#include <sot/pattern_generator/walk_generator.hh>

#include <sot/graph/entity.hh>

#include <limits>
#include <memory>

namespace sot::pattern_generator {

class PatternGenerator final : public Entity {
 public:
  explicit PatternGenerator(const std::string& name);
  ~PatternGenerator() override;

  Input<Vector> position{this, "position", "the robot state (36), where walks start from"};
  Output<Vector> comref{this, "comref", "CoM reference (3)"};
  Output<Vector> dcomref{this, "dcomref", "CoM velocity reference (3)"};
  Output<Vector> zmpref{this, "zmpref", "ZMP reference of the cart-table model (3, on the ground)"};
  Output<Homogeneous> leftfootref{this, "leftfootref", "left ankle frame reference"};
  Output<Homogeneous> rightfootref{this, "rightfootref", "right ankle frame reference"};
  Output<Vector> waistattitude{this, "waistattitude", "waist roll pitch yaw reference (3)"};
  Output<Vector> waistposition{this, "waistposition", "waist position reference (3)"};
  Output<Vector> jointref{this, "jointref", "whole-body reference (36): waist and legs from the IK, upper body held"};
  Output<Vector> zmpplan{this, "zmpplan", "multibody ZMP of jointref (3)"};
  Output<int> contactphase{this, "contactphase", "0 double support, 1 left foot support, 2 right foot support"};
  Output<Vector> inprocess{this, "inprocess", "[1](1) while walking, [1](0) otherwise"};

  // Parses one parsecmd line (the words after `parsecmd`); throws GraphError naming the fault.
  std::string parseCommand(std::span<const std::string> words);
  const WalkParameters& nextWalkParameters() const { return parameters_; }
  // First tick of the current (or last) walk; meaningful once a walk was planned.
  Time walkStart() const { return walkStart_; }
  WalkGenerator& generator();

 private:
  // The parsecmd commands, one table (pattern_generator.cc) for the dispatch, the help and errors.
  struct ParsecmdCommand;
  static const std::vector<ParsecmdCommand>& parsecmdCommands();
  // Whether a walk is under way at the engine's current tick.
  bool walkingNow() const;
  const WalkSample& current(Time t);
  double sampleIndex(Time t) const;
  bool walkingAt(Time t) const;
  void startWalk(std::span<const RelativeStep> steps);
  void addSteps(std::span<const RelativeStep> steps);
  void invalidateOutputs();
  Vector readPosition();

  std::string modelPath_;  // empty: HRP-2, found by name as `dyn.load hrp2` finds it
  std::unique_ptr<model::Model> model_;
  std::unique_ptr<WalkGenerator> generator_;
  WalkParameters parameters_;
  Time commandTime_ = 0, walkStart_ = 0;
  Time currentTime_ = std::numeric_limits<Time>::min();
  bool currentValid_ = false;
  WalkSample current_, next_;
};

}  // namespace sot::pattern_generator
