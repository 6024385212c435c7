#include <sot/core/feature/feature_posture.hh>

namespace sot::core {

FeaturePosture::FeaturePosture(const std::string& name) : Feature(name) {
  error.dependsOn(state, posture);
  jacobian.dependsOn(state);
}

void FeaturePosture::computeError(Vector& fullError, Time t) {
  const Vector& q = state(t);
  const Vector* desired = posture.hasValue() ? &posture(t) : desiredValue(t);
  if (!desired) {
    fullError = q;
    return;
  }
  if (desired->size() != q.size()) {
    throw GraphError(this->name() + ".error: state has " + std::to_string(q.size()) + " entries, the posture has " +
                     std::to_string(desired->size()));
  }
  fullError = q - *desired;
}

void FeaturePosture::computeJacobian(Matrix& fullJacobian, Time t) {
  const auto n = state(t).size();
  fullJacobian.setIdentity(n, n);
}

}  // namespace sot::core
