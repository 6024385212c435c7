// INTERACTING, when walking together is asked (--together): the robot is in physical interaction
// and the pull on its hands is read every 0.1 s of robot time (the largest horizontal force of the
// pull signals). Past the threshold for the pull time without a break, the person is leading;
// once it has stayed under half the threshold for a second (the hands let go back to where they
// rest, which the walking-together script takes as the rest of the lead), the outcome
// PersonLeads. Without
// --together the machine stops in INTERACTING.
#pragma once

#include <sot/decision/state.hh>

#include <optional>
#include <string>
#include <vector>

namespace sot::decision {

class InteractingState final : public State {
 public:
  void enter(Context& context) override;
  std::optional<Finished> step(Context& context) override;

  static constexpr double kPullPoll = 0.1;   // s of robot time between two readings of the pull
  static constexpr double kLetGoTime = 1.0;  // s under half the threshold: the hands are let go

 private:
  double nextPoll_ = 0;               // s of robot time
  std::optional<double> pullSince_;   // when the pull last went past the threshold
  std::optional<std::string> tug_;    // the pull held long enough, described
  std::optional<double> letGoSince_;  // when the pull last fell under half the threshold after it
};

// The largest horizontal force (N) among wrenches [fx fy fz τx τy τz].
double horizontalPull(const std::vector<std::vector<double>>& wrenches);

}  // namespace sot::decision
