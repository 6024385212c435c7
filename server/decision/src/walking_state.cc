#include <sot/decision/context.hh>
#include <sot/decision/walking_state.hh>

#include "text.hh"

namespace sot::decision {
namespace {

// Robot times (ticks times dt) and poll times (sums of poll periods) that should be equal may
// differ in their last bits.
constexpr double kTimeTolerance = 1e-9;

}  // namespace

void WalkingState::enter(Context& context) {
  inprocess_ = context.options.patternGenerator + ".inprocess";
  nextPoll_ = context.walkStart + context.options.pollPeriod;
}

std::optional<Finished> WalkingState::step(Context& context) {
  const MachineOptions& options = context.options;
  const double now = context.robotTime();
  if (now >= nextPoll_ - kTimeTolerance) {
    const std::vector<double> walking = context.readVector(inprocess_);
    context.record.countPoll();
    if (walking.size() != 1) throw Failure(inprocess_ + " has " + std::to_string(walking.size()) + " entries, not 1");
    if (walking[0] == 0) return Finished{Outcome::WalkOver, inprocess_ + " is 0: the walk is over"};
    const double walked = now - context.walkStart;
    if (walked > options.walkTimeout) {
      throw Failure(inprocess_ + " is still 1 after " + fixed(walked, 1) + " s of robot time (the walk timeout is " +
                    fixed(options.walkTimeout, 1) + " s)");
    }
    while (nextPoll_ <= now + kTimeTolerance) nextPoll_ += options.pollPeriod;
    context.record.setMessage("walking to " + context.goal + ": " + inprocess_ + " is 1 at " + fixed(now) + " s");
  }
  return std::nullopt;
}

}  // namespace sot::decision
