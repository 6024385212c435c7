// The decision machine's transitions, in one table: (state, outcome) -> next state, and which
// State object runs each state. A state no row leaves is final: the machine stops there.
// A new scenario adds its rows and its states to the table and to makeState (state_table.cc).
#pragma once

#include <sot/decision/options.hh>
#include <sot/decision/record.hh>
#include <sot/decision/state.hh>

#include <memory>
#include <span>

namespace sot::decision {

struct TransitionRow {
  StateId from;
  Outcome outcome;
  StateId to;
};

std::span<const TransitionRow> transitionTable();
// Throws std::logic_error when the table has no row for (from, outcome).
StateId nextState(StateId from, Outcome outcome);
bool isFinal(StateId state);
// Whether the machine stops in `state`: a final state, or INTERACTING when no walking-together
// script is given.
bool stopsIn(StateId state, const MachineOptions& options);
// The object that runs `state`; nullptr for a final state.
std::unique_ptr<State> makeState(StateId state, const MachineOptions& options);

}  // namespace sot::decision
