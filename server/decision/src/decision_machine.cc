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

// Enters the state, steps it until it finishes and leaves it; a failure is the outcome Failed.
// Nothing when a stop was requested while it waited between two steps.
std::optional<Finished> runState(State& state, Context& context, const std::stop_token& stop) {
  try {
    state.enter(context);
    std::optional<Finished> finished;
    while (!(finished = state.step(context))) {
      if (!waitWall(stop, state.stepPeriod())) return std::nullopt;
    }
    state.leave(context);
    return finished;
  } catch (const std::exception& error) {
    return Finished{Outcome::Failed, error.what()};
  }
}

}  // namespace

DecisionMachine::DecisionMachine(MachineOptions options, Record& record)
    : options_(std::move(options)), record_(record) {}

void DecisionMachine::run(const std::stop_token& stop) {
  Context context(options_, record_);
  for (StateId current = StateId::Starting; !isFinal(current);) {
    const std::unique_ptr<State> state = makeState(current);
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
