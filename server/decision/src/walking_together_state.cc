#include <sot/decision/context.hh>
#include <sot/decision/walking_together_state.hh>

#include "text.hh"

namespace sot::decision {

void WalkingTogetherState::enter(Context& context) {
  inprocess_ = context.options.patternGenerator + ".inprocess";
  entered_ = context.robotTime();
  nextPoll_ = entered_;
}

std::optional<Finished> WalkingTogetherState::step(Context& context) {
  const MachineOptions& options = context.options;
  const double now = context.robotTime();
  if (now < nextPoll_) return std::nullopt;
  nextPoll_ = now + kPoll;
  const std::vector<double> walking = context.readVector(inprocess_);
  context.record.countPoll();
  if (walking.size() != 1) throw Failure(inprocess_ + " has " + std::to_string(walking.size()) + " entries, not 1");
  if (walking[0] != 0 && !walkBegan_) walkBegan_ = now;
  if (walking[0] == 0 && walkBegan_) {
    try {
      context.command(options.patternGenerator + ".parsecmd :velocity off");
    } catch (const FateUnknown& error) {
      throw Unreachable(error.what());  // turning it off twice does no harm: the step is run again
    }
    return Finished{Outcome::WalkOver, inprocess_ + " is 0 after " + fixed(now - *walkBegan_, 1) +
                                           " s of walking together: the robot stands"};
  }
  const double since = now - (walkBegan_ ? *walkBegan_ : entered_);
  if (since > options.walkTimeout) {
    throw Failure(std::string(walkBegan_ ? "the walk together is still under way" : "no walk together began") +
                  " after " + fixed(since, 1) + " s of robot time (the walk timeout is " +
                  fixed(options.walkTimeout, 1) + " s)");
  }
  context.record.setMessage(std::string(walkBegan_ ? "walking together: " : "led by the hand, not walking yet: ") +
                            inprocess_ + " is " + fixed(walking[0], 0) + " at " + fixed(now) + " s");
  return std::nullopt;
}

}  // namespace sot::decision
