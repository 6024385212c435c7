// WALKING: reads pg.inprocess every poll period of robot time until it is 0; a walk still in
// process after the walk timeout is a failure.
#pragma once

#include <sot/decision/state.hh>

#include <string>

namespace sot::decision {

class WalkingState final : public State {
 public:
  void enter(Context& context) override;
  // One reading of the robot's clock, and of pg.inprocess when a poll is due.
  std::optional<Finished> step(Context& context) override;
  // Between two readings of the robot's clock while waiting for the next poll.
  std::chrono::milliseconds stepPeriod() const override { return std::chrono::milliseconds(50); }

 private:
  std::string inprocess_;  // "pg.inprocess"
  double nextPoll_ = 0;    // s of robot time
};

}  // namespace sot::decision
