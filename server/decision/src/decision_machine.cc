#include <sot/decision/context.hh>
#include <sot/decision/decision_machine.hh>
#include <sot/decision/state_table.hh>

#include <condition_variable>
#include <iostream>
#include <mutex>

namespace sot::decision {
namespace {

// False when a stop was requested before the end of `duration`.
bool waitWall(const std::stop_token& stop, std::chrono::milliseconds duration) {
  std::mutex mutex;
  std::condition_variable_any woken;
  std::unique_lock lock(mutex);
  woken.wait_for(lock, stop, duration, [] { return false; });
  return !stop.stop_requested();
}

using Clock = std::chrono::steady_clock;

// Enters the state, steps it until it finishes and leaves it; a failure is the outcome Failed.
// A coshell that cannot be reached (Unreachable) is tried again at each step, entering included,
// for options.reconnectTimeout. Nothing when a stop was requested while it waited between steps.
std::optional<Finished> runState(State& state, Context& context, const std::stop_token& stop) {
  std::optional<Clock::time_point> unreachableSince;
  try {
    bool entered = false;
    while (true) {
      try {
        if (!entered) {
          state.enter(context);
          entered = true;
        }
        if (std::optional<Finished> finished = state.step(context)) {
          state.leave(context);
          return finished;
        }
        if (unreachableSince) {
          std::cout << "sot-decision: the coshell answers again" << std::endl;
          unreachableSince.reset();
        }
      } catch (const Unreachable& error) {
        const Clock::time_point now = Clock::now();
        if (!unreachableSince) {
          unreachableSince = now;
          std::cout << "sot-decision: " << error.what() << "; trying again" << std::endl;
        }
        const auto away = now - *unreachableSince;
        if (away > context.options.reconnectTimeout) {
          throw Failure(std::string(error.what()) + "; unreachable for " +
                        std::to_string(std::chrono::duration_cast<std::chrono::seconds>(away).count()) + " s");
        }
        context.record.setMessage(std::string("unreachable, trying again: ") + error.what());
      }
      if (!waitWall(stop, state.stepPeriod())) return std::nullopt;
    }
  } catch (const std::exception& error) {
    return Finished{Outcome::Failed, error.what()};
  }
}

}  // namespace

DecisionMachine::DecisionMachine(MachineOptions options, Record& record)
    : options_(std::move(options)), record_(record) {}

void DecisionMachine::run(const std::stop_token& stop) {
  Context context(options_, record_);
  for (StateId current = StateId::Starting; !stopsIn(current, options_);) {
    const std::unique_ptr<State> state = makeState(current, options_);
    const std::optional<Finished> finished = runState(*state, context, stop);
    if (!finished) break;
    current = nextState(current, finished->outcome);
    record_.enter(current, finished->reason);
  }
  if (stop.stop_requested()) {
    std::cout << "sot-decision: stopped in " << stateName(record_.snapshot().state) << std::endl;
    return;
  }
  std::cout << "sot-decision: finished in " << stateName(record_.snapshot().state) << "; transitions:\n"
            << record_.report() << std::flush;
}

}  // namespace sot::decision
