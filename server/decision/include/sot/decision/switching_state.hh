// SWITCHING: runs the interaction script through the coshell, whole, so that it takes effect
// between two ticks (taskLegs out, the force tasks in). A failing line is reported with the
// script's file and the line.
#pragma once

#include <sot/decision/state.hh>

namespace sot::decision {

class SwitchingState final : public State {
 public:
  std::optional<Finished> step(Context& context) override;
};

}  // namespace sot::decision
