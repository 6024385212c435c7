// SWITCHING: runs the interaction script through the coshell, whole, so that it takes effect
// between two ticks (taskLegs out, the force tasks in). A failing line is reported with the
// script's file and the line. A script whose sending failed with the connection is sent again
// only if the stack does not have the tasks it pushes.
#pragma once

#include <sot/decision/state.hh>

#include <optional>
#include <string>
#include <vector>

namespace sot::decision {

class SwitchingState final : public State {
 public:
  std::optional<Finished> step(Context& context) override;

 private:
  std::optional<std::vector<std::string>> tasksBefore_;
  std::optional<std::string> ran_;
  bool fateUnknown_ = false;
};

}  // namespace sot::decision
