// One state of the decision machine, as an object: entered once, stepped until it says how it
// finished (the outcome, which the transition table turns into the next state, and the reason
// recorded with the transition), then left. A state fails by throwing Failure (context.hh).
#pragma once

#include <chrono>
#include <optional>
#include <string>

namespace sot::decision {

struct Context;

// How a state finished; with the state it leaves, the key of the transition table.
enum class Outcome {
  Ready,               // STARTING: the coshell, the robot's clock, the planner and both poses are known
  WalkUnderWay,        // STARTING: pg walks already (sent by an earlier decision server): it is watched
  AlreadyInteracting,  // STARTING: the interaction script's tasks are in the stack already
  TogetherUnderWay,    // STARTING: the walking-together scripts' tasks are in the stack already
  StepsSent,           // PLANNING: the pattern generator has the footsteps
  NoStepToMake,        // PLANNING: the robot already stands where it should
  WalkOver,            // WALKING, WALKING_TOGETHER: pg.inprocess is 0
  ScriptRan,           // SWITCHING, JOINING: the script ran
  PersonLeads,         // INTERACTING: the pull stayed past the threshold long enough
  Failed,              // any state: what failed is the reason
};

struct Finished {
  Outcome outcome;
  std::string reason;
};

class State {
 public:
  virtual ~State() = default;
  virtual void enter(Context&) {}
  // Nothing while the state goes on; the machine then waits stepPeriod() of wall time (or stops,
  // when asked to) and steps it again.
  virtual std::optional<Finished> step(Context& context) = 0;
  // Once step has finished (not after a failure, nor when the machine is stopped).
  virtual void leave(Context&) {}
  // The wall time between two steps of a state that has not finished.
  virtual std::chrono::milliseconds stepPeriod() const { return std::chrono::milliseconds(50); }
};

}  // namespace sot::decision
