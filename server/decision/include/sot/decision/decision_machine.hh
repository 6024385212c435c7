// The case study's decision (paper §IV-B): ask the planner for the footsteps to the person, send
// them to the pattern generator, read `pg.inprocess` every poll period of robot time, and once
// the walk is over run the interaction script (which removes taskLegs and pushes the force
// tasks) through the coshell. Any failure stops it in the FAILED state, with what failed.
//
// The machine runs one State after the other (state.hh), the next one chosen by the transition
// table (state_table.hh) from the outcome of the one before, and records each transition.
#pragma once

#include <sot/decision/options.hh>
#include <sot/decision/record.hh>

#include <stop_token>

namespace sot::decision {

class DecisionMachine {
 public:
  DecisionMachine(MachineOptions options, Record& record);
  // Runs until a final state (INTERACTING or FAILED), or until a stop is requested.
  void run(const std::stop_token& stop);

 private:
  MachineOptions options_;
  Record& record_;
};

}  // namespace sot::decision
