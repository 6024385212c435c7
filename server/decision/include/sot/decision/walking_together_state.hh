// WALKING_TOGETHER: the walking-together script has put the robot under the person's lead
// (pg's on-line walking from the pull); pg.inprocess is read every 0.2 s of robot time. Once the
// walk has begun and is over (the person stopped, the robot stopped in double support), on-line
// walking is turned off (`pg.parsecmd :velocity off`), so that the robot stands: the outcome
// WalkOver. A walk that has not begun within the walk timeout, or is still under way after it,
// is a failure.
#pragma once

#include <sot/decision/state.hh>

#include <optional>
#include <string>

namespace sot::decision {

class WalkingTogetherState final : public State {
 public:
  void enter(Context& context) override;
  std::optional<Finished> step(Context& context) override;

  static constexpr double kPoll = 0.2;  // s of robot time between two readings of pg.inprocess

 private:
  std::string inprocess_;
  double entered_ = 0, nextPoll_ = 0;  // s of robot time
  std::optional<double> walkBegan_;
};

}  // namespace sot::decision
