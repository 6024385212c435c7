#include <sot/decision/interacting_state.hh>
#include <sot/decision/options.hh>
#include <sot/decision/planning_state.hh>
#include <sot/decision/starting_state.hh>
#include <sot/decision/state_table.hh>
#include <sot/decision/switching_state.hh>
#include <sot/decision/walking_state.hh>
#include <sot/decision/walking_together_state.hh>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sot::decision {
namespace {

constexpr TransitionRow kTransitions[] = {
    {StateId::Starting, Outcome::Ready, StateId::Planning},
    {StateId::Starting, Outcome::WalkUnderWay, StateId::Walking},
    {StateId::Starting, Outcome::AlreadyInteracting, StateId::Interacting},
    {StateId::Starting, Outcome::TogetherUnderWay, StateId::WalkingTogether},
    {StateId::Starting, Outcome::Failed, StateId::Failed},
    {StateId::Planning, Outcome::StepsSent, StateId::Walking},
    {StateId::Planning, Outcome::NoStepToMake, StateId::Switching},
    {StateId::Planning, Outcome::Failed, StateId::Failed},
    {StateId::Walking, Outcome::WalkOver, StateId::Switching},
    {StateId::Walking, Outcome::Failed, StateId::Failed},
    {StateId::Switching, Outcome::ScriptRan, StateId::Interacting},
    {StateId::Switching, Outcome::Failed, StateId::Failed},
    {StateId::Interacting, Outcome::PersonLeads, StateId::Joining},
    {StateId::Interacting, Outcome::Failed, StateId::Failed},
    {StateId::Joining, Outcome::ScriptRan, StateId::WalkingTogether},
    {StateId::Joining, Outcome::Failed, StateId::Failed},
    {StateId::WalkingTogether, Outcome::WalkOver, StateId::Standing},
    {StateId::WalkingTogether, Outcome::Failed, StateId::Failed},
};

}  // namespace

std::span<const TransitionRow> transitionTable() { return kTransitions; }

StateId nextState(StateId from, Outcome outcome) {
  for (const TransitionRow& row : kTransitions) {
    if (row.from == from && row.outcome == outcome) return row.to;
  }
  throw std::logic_error(std::string("no transition from ") + stateName(from) + " for outcome " +
                         std::to_string(static_cast<int>(outcome)));
}

bool isFinal(StateId state) {
  return std::ranges::none_of(kTransitions, [state](const TransitionRow& row) { return row.from == state; });
}

bool stopsIn(StateId state, const MachineOptions& options) {
  return isFinal(state) || (state == StateId::Interacting && options.togetherText.empty());
}

std::unique_ptr<State> makeState(StateId state, const MachineOptions& options) {
  switch (state) {
    case StateId::Starting: return std::make_unique<StartingState>();
    case StateId::Planning: return std::make_unique<PlanningState>();
    case StateId::Walking: return std::make_unique<WalkingState>();
    case StateId::Switching:
      return std::make_unique<SwitchingState>("interaction", options.scriptPath, options.scriptText);
    case StateId::Interacting: return std::make_unique<InteractingState>();
    case StateId::Joining: {
      std::string paths;
      for (const std::string& path : options.togetherPaths) paths += (paths.empty() ? "" : " + ") + path;
      return std::make_unique<SwitchingState>("walking-together", paths, options.togetherText);
    }
    case StateId::WalkingTogether: return std::make_unique<WalkingTogetherState>();
    case StateId::Standing:
    case StateId::Failed: break;
  }
  return nullptr;
}

}  // namespace sot::decision
