// FeatureGeneric: a feature whose value s and Jacobian come from other entities as they are,
// e.g. the CoM and its Jacobian from the dynamic model (paper §III-B.4).
#pragma once

#include <sot/core/feature/feature.hh>

namespace sot::core {

class FeatureGeneric : public Feature {
 public:
  explicit FeatureGeneric(const std::string& name);
  const graph::Vector& value(graph::Time t) override { return errorIN(t); }

  graph::Input<graph::Vector> errorIN{this, "errorIN", "the current value s of the feature"};
  graph::Input<graph::Matrix> jacobianIN{this, "jacobianIN", "its Jacobian L·M·Jq"};

 protected:
  void computeError(graph::Vector& fullError, graph::Time t) override;
  void computeJacobian(graph::Matrix& fullJacobian, graph::Time t) override;
};

}  // namespace sot::core
