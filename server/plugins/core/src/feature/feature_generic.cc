#include <sot/core/feature/feature_generic.hh>

namespace sot::core {

FeatureGeneric::FeatureGeneric(const std::string& name) : Feature(name) {
  error.dependsOn(errorIN);
  jacobian.dependsOn(jacobianIN);
}

void FeatureGeneric::computeError(graph::Vector& fullError, graph::Time t) {
  const graph::Vector& s = errorIN(t);
  if (const graph::Vector* desired = desiredValue(t)) {
    checkDesiredSize(s.size(), desired->size());
    fullError = s - *desired;
  } else {
    fullError = s;
  }
}

void FeatureGeneric::computeJacobian(graph::Matrix& fullJacobian, graph::Time t) { fullJacobian = jacobianIN(t); }

}  // namespace sot::core
