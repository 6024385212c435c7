#include <sot/decision/context.hh>
#include <sot/decision/interacting_state.hh>

#include <algorithm>
#include <cmath>

#include "text.hh"

namespace sot::decision {

double horizontalPull(const std::vector<std::vector<double>>& wrenches) {
  double largest = 0;
  for (const std::vector<double>& wrench : wrenches) largest = std::max(largest, std::hypot(wrench[0], wrench[1]));
  return largest;
}

void InteractingState::enter(Context& context) { nextPoll_ = context.robotTime(); }

std::optional<Finished> InteractingState::step(Context& context) {
  const MachineOptions& options = context.options;
  const double now = context.robotTime();
  if (now < nextPoll_) return std::nullopt;
  nextPoll_ = now + kPullPoll;
  std::vector<std::vector<double>> wrenches;
  for (const std::string& signal : options.pullSignals) {
    std::vector<double> wrench = context.readVector(signal);
    if (wrench.size() < 2) {
      throw Failure(signal + " has " + std::to_string(wrench.size()) + " entries, not a wrench [f; τ]");
    }
    wrenches.push_back(std::move(wrench));
  }
  const double pull = horizontalPull(wrenches);
  if (tug_) {
    // The hands are let go back to where they rest before the walk's script takes that as the rest.
    if (pull >= 0.5 * options.pullThreshold) {
      letGoSince_.reset();
    } else if (!letGoSince_) {
      letGoSince_ = now;
    } else if (now - *letGoSince_ >= kLetGoTime) {
      return Finished{Outcome::PersonLeads, *tug_ + ", then let go (under " + fixed(0.5 * options.pullThreshold, 1) +
                                                " N for " + fixed(now - *letGoSince_, 2) + " s): walking together"};
    }
  } else if (pull <= options.pullThreshold) {
    pullSince_.reset();
  } else if (!pullSince_) {
    pullSince_ = now;
  } else if (now - *pullSince_ >= options.pullTime) {
    tug_ = "the person pulled " + fixed(pull, 1) + " N, past " + fixed(options.pullThreshold, 1) + " N for " +
           fixed(now - *pullSince_, 2) + " s";
  }
  context.record.setMessage(
      std::string(tug_ ? "the person leads, waiting for the hands to be let go: " : "interacting: ") + "the pull is " +
      fixed(pull, 1) + " N at " + fixed(now) + " s");
  return std::nullopt;
}

}  // namespace sot::decision
