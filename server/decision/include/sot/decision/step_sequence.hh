// The arguments of `pg.parsecmd :stepseq`, written by the decision server from the planner's
// numbers after checking them: the planner's own text is never sent, so that a planner cannot
// put a script line into the command.
//
//   const std::string arguments = stepseqArguments(steps, "sot/planner");  // "0.0095 -0.095 0 0.2 0.19 0 …"
#pragma once

#include <cstddef>
#include <span>
#include <string>

namespace sot::decision {

// One triple of :stepseq: dx, dy (m) in the frame of the previous footprint, dθ (degrees).
struct PlannedStep {
  double dx = 0, dy = 0, dthetaDegrees = 0;
};

// Beyond these a plan is refused before anything is sent. They are looser than what the pattern
// generator accepts (StepLimits: a stride of at most 0.3 m from the nominal 0.19 m between the
// ankles, so |dx| <= 0.3 m and |dy| <= 0.49 m, and a turn of at most 30° a step), which stays the
// judge of feasibility: these only keep absurd numbers out of the command.
struct PlanBounds {
  std::size_t maxSteps = 200;   // triples, the first included: sot-planner's default --max-steps
  double maxShiftMetres = 0.5;  // |dx| and |dy|
  double maxTurnDegrees = 60;   // |dθ|
};

// "0.0095 -0.095 0 0.2 0.19 0 …": each number in the shortest form that reads back exactly, so
// the text is numbers and single spaces, nothing a script reads as a line end or a comment.
// Throws Failure (context.hh) naming `planner`, the step (1-based, as the pattern generator
// counts them) and the bound when a number is not finite or a bound is exceeded.
std::string stepseqArguments(std::span<const PlannedStep> steps, const std::string& planner,
                             const PlanBounds& bounds = {});

}  // namespace sot::decision
