#include <sot/core/feature/feature_generic.hh>

namespace sot::core {

FeatureGeneric::FeatureGeneric(const std::string& name) : Feature(name) {
  error.dependsOn(errorIN);
  jacobian.dependsOn(jacobianIN);
}

void FeatureGeneric::computeError(Vector& fullError, Time t) {
  const Vector& s = errorIN(t);
  if (const Vector* desired = desiredValue(t)) {
    checkDesiredSize(s.size(), desired->size());
    fullError = s - *desired;
  } else {
    fullError = s;
  }
}

void FeatureGeneric::computeJacobian(Matrix& fullJacobian, Time t) { fullJacobian = jacobianIN(t); }

}  // namespace sot::core
