// SWITCHING and JOINING: run a script through the coshell, whole, so that it takes effect
// between two ticks (SWITCHING: the interaction script, taskLegs out and the force tasks in;
// JOINING: the walking-together scripts). A failing line is reported with the script's file and
// the line. A script whose sending failed with the connection is sent again only if the stack
// does not show it ran: the tasks it pushes are not all there, or (when they all were there
// before) the stack has not changed.
#pragma once

#include <sot/decision/state.hh>

#include <optional>
#include <string>
#include <vector>

namespace sot::decision {

class SwitchingState final : public State {
 public:
  // `what`: the script's name in messages ("interaction", "walking-together").
  SwitchingState(std::string what, std::string path, const std::string& text);
  std::optional<Finished> step(Context& context) override;

 private:
  std::string what_, path_;
  const std::string& text_;
  std::optional<std::vector<std::string>> tasksBefore_;
  std::optional<std::string> ran_;
  bool fateUnknown_ = false;
};

}  // namespace sot::decision
