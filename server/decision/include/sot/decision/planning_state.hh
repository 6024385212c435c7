// PLANNING: asks the planner for the footsteps that bring the robot `distance` in front of the
// person and sends them to the pattern generator (`pg.parsecmd :stepseq …`), unless there is no
// step to make.
#pragma once

#include <sot/decision/state.hh>

namespace sot::decision {

class PlanningState final : public State {
 public:
  std::optional<Finished> step(Context& context) override;
};

}  // namespace sot::decision
