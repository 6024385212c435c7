// STARTING: connects to the coshell, reads the robot's clock, finds the planner in the naming
// service (trying again until the connect timeout) and reads where the robot and the person are.
// Started in the middle of a run, it carries on: a walk under way (pg.inprocess 1) is watched
// (WALKING), an interaction in place (every task the script pushes in the stack) is left as it is.
#pragma once

#include <sot/decision/state.hh>

#include <omniORB4/CORBA.h>

#include <chrono>

namespace sot::decision {

class StartingState final : public State {
 public:
  void enter(Context& context) override;
  // One lookup of the planner; once found, the poses.
  std::optional<Finished> step(Context& context) override;
  // Between two lookups of a planner not yet registered.
  std::chrono::milliseconds stepPeriod() const override { return std::chrono::milliseconds(100); }

 private:
  CORBA::ORB_var orb_;
  std::chrono::steady_clock::time_point deadline_;
};

}  // namespace sot::decision
