// FeaturePosture: joint-space tracking, s = q (`state`), s* = `posture` (or, when `posture`
// has no value, the desired feature's value); J = the identity, so the selected rows of J
// are the selected joints' unit rows. The walking `taskLegs` tracks pg.jointref with it.
#pragma once

#include <sot/core/feature/feature.hh>

namespace sot::core {

class FeaturePosture : public Feature {
 public:
  explicit FeaturePosture(const std::string& name);
  const graph::Vector& value(graph::Time t) override { return state(t); }

  graph::Input<graph::Vector> state{this, "state", "the robot state q"};
  graph::Input<graph::Vector> posture{this, "posture", "the desired state, as many entries as state"};

 protected:
  void computeError(graph::Vector& fullError, graph::Time t) override;
  void computeJacobian(graph::Matrix& fullJacobian, graph::Time t) override;
};

}  // namespace sot::core
