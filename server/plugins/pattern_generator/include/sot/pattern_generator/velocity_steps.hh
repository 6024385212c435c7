// Steps chosen from a walking velocity: what pg's on-line walking (`:velocity VX VY OMEGA`) steps
// on. Each step lasts one step period (single + double support); the step that realises the
// velocity v over it moves the swing foot v·T forward, turns it ω·T, and moves it sideways by
// 2·vy·T on the steps of the foot on the side of the motion only (the other foot then comes back
// beside it), so that the feet never cross.
#pragma once

#include <sot/pattern_generator/footstep_plan.hh>

#include <vector>

namespace sot::pattern_generator {

// In the frame of the support foot: forward and leftward (m/s), turning left (degrees/s).
struct WalkVelocity {
  double forward = 0, lateral = 0, turnDegrees = 0;
};

// HRP-2's on-line walking range (a whole velocity beyond it is scaled down, direction kept), and
// what counts as standing still.
struct VelocityLimits {
  double maxForward = 0.25, maxBackward = 0.15, maxLateral = 0.1;  // m/s
  double maxTurnDegrees = 20;                                      // degrees/s
  double stillLinear = 0.005, stillTurnDegrees = 2.0;              // below both: a stop
  // Standing, a walk starts only beyond either of these: a velocity that hovers about a stop (a
  // person's lead settling, a turn that ended a few degrees past its mark) does not start a walk
  // of steps in place each time it leaves it.
  double startLinear = 0.02, startTurnDegrees = 5.0;
};

// `v` scaled by the largest factor ≤ 1 that brings every component within its limit.
WalkVelocity saturate(const WalkVelocity& v, const VelocityLimits& limits);
bool isStill(const WalkVelocity& v, const VelocityLimits& limits);
// Enough to start a walk from standing.
bool startsWalk(const WalkVelocity& v, const VelocityLimits& limits);

// The step of the foot other than `support` for velocity `v` over `stepPeriod` s, scaled down
// further if the step limits require it (a long step period), so that it is always feasible.
RelativeStep stepFor(const WalkVelocity& v, Foot support, double stepPeriod, const StepLimits& limits);

// `count` steps in a row from `support` (the feet alternating), all for `v`.
std::vector<RelativeStep> stepsFor(const WalkVelocity& v, Foot support, int count, double stepPeriod,
                                   const StepLimits& limits);

}  // namespace sot::pattern_generator
