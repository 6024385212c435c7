// FeatureGeneric: a feature whose value s and Jacobian come from other entities as they are,
// e.g. the CoM and its Jacobian from the dynamic model (paper §III-B.4).
#pragma once

#include <sot/core/feature/feature.hh>

namespace sot::core {

class FeatureGeneric : public Feature {
 public:
  explicit FeatureGeneric(const std::string& name);
  const Vector& value(Time t) override { return errorIN(t); }

  Input<Vector> errorIN{this, "errorIN", "the current value s of the feature"};
  Input<Matrix> jacobianIN{this, "jacobianIN", "its Jacobian L·M·Jq"};

 protected:
  void computeError(Vector& fullError, Time t) override;
  void computeJacobian(Matrix& fullJacobian, Time t) override;
};

}  // namespace sot::core
