// FeatureJointLimits: keeps joints away from their limits. A joint enters the feature when it
// leaves the safe band [lower + m·range, upper − m·range] (m = `margin`, default 0.1); its
// error is then its distance past the band's edge and its Jacobian row the joint's unit row.
// Joints inside the band, or with an infinite limit, contribute 0 (a zero row).
#pragma once

#include <sot/core/feature/feature.hh>

namespace sot::core {

class FeatureJointLimits : public Feature {
 public:
  explicit FeatureJointLimits(const std::string& name);
  const graph::Vector& value(graph::Time t) override { return joint(t); }
  double margin() const { return margin_; }
  void setMargin(double margin);  // in [0, 0.5)

  graph::Input<graph::Vector> joint{this, "joint", "the robot state q"};
  graph::Input<graph::Vector> upperJl{this, "upperJl", "upper limits, one per entry of q"};
  graph::Input<graph::Vector> lowerJl{this, "lowerJl", "lower limits, one per entry of q"};

 protected:
  void computeError(graph::Vector& fullError, graph::Time t) override;
  void computeJacobian(graph::Matrix& fullJacobian, graph::Time t) override;

 private:
  void checkSizes(graph::Time t);
  double margin_ = 0.1;
};

}  // namespace sot::core
