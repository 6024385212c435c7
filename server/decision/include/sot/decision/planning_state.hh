// PLANNING: asks the planner for the footsteps that bring the robot `distance` in front of the
// person and sends them to the pattern generator (`pg.parsecmd :stepseq …`), unless there is no
// step to make. Steps whose sending failed with the connection are sent again only once the
// robot shows it did not get them: pg not walking, and the robot where it started (within 5 cm
// and 5°).
#pragma once

#include <sot/decision/state.hh>

#include <string>

namespace sot::decision {

class PlanningState final : public State {
 public:
  std::optional<Finished> step(Context& context) override;

 private:
  std::optional<Finished> send(Context& context);
  // Whether the steps sent before the connection failed reached pg.
  bool arrived(Context& context);

  std::string stepseq_;  // planned and to send; empty before the plan
  int steps_ = 0;
  bool fateUnknown_ = false;
  std::optional<std::string> sent_;  // once pg has the steps: the transition's reason
};

}  // namespace sot::decision
