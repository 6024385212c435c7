#include <sot/core/feature/feature_posture.hh>

namespace sot::core {

FeaturePosture::FeaturePosture(const std::string& name) : Feature(name) {
  error.dependsOn(state, posture);
  jacobian.dependsOn(state);
}

void FeaturePosture::computeError(graph::Vector& fullError, graph::Time t) {
  const graph::Vector& q = state(t);
  const graph::Vector* desired = posture.hasValue() ? &posture(t) : desiredValue(t);
  if (!desired) {
    fullError = q;
    return;
  }
  if (desired->size() != q.size()) {
    throw graph::GraphError(this->name() + ".error: state has " + std::to_string(q.size()) +
                            " entries, the posture has " + std::to_string(desired->size()));
  }
  fullError = q - *desired;
}

void FeaturePosture::computeJacobian(graph::Matrix& fullJacobian, graph::Time t) {
  const auto n = state(t).size();
  // The identity stays in the feature's own buffer from one tick to the next.
  if (fullJacobian.rows() != n || fullJacobian.cols() != n) fullJacobian.setIdentity(n, n);
}

}  // namespace sot::core
