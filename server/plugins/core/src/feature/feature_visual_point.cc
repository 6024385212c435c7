#include <sot/core/feature/feature_visual_point.hh>

#include <cmath>

namespace sot::core {

FeatureVisualPoint::FeatureVisualPoint(const std::string& name) : Feature(name) {
  error.dependsOn(xy);
  jacobian.dependsOn(xy, Z, Jq);
}

void FeatureVisualPoint::computeError(graph::Vector& fullError, graph::Time t) {
  const graph::Vector& s = xy(t);
  if (s.size() != 2) throw graph::GraphError(this->name() + ".xy: expected 2 entries, got " + std::to_string(s.size()));
  if (const graph::Vector* desired = desiredValue(t)) {
    checkDesiredSize(s.size(), desired->size());
    fullError = s - *desired;
  } else {
    fullError = s;
  }
}

void FeatureVisualPoint::computeJacobian(graph::Matrix& fullJacobian, graph::Time t) {
  const graph::Vector& s = xy(t);
  if (s.size() != 2) throw graph::GraphError(this->name() + ".xy: expected 2 entries, got " + std::to_string(s.size()));
  const double depth = Z(t);
  if (!(std::abs(depth) > 0)) throw graph::GraphError(this->name() + ".Z: the depth must not be zero");
  const graph::Matrix& J = Jq(t);
  if (J.rows() != 6) throw graph::GraphError(this->name() + ".Jq: expected 6 rows, got " + std::to_string(J.rows()));
  const double x = s[0];
  const double y = s[1];
  Eigen::Matrix<double, 2, 6> L;
  L << -1 / depth, 0, x / depth, x * y, -(1 + x * x), y,  //
      0, -1 / depth, y / depth, 1 + y * y, -x * y, -x;
  fullJacobian.resize(2, J.cols());
  fullJacobian.noalias() = L * J;
}

}  // namespace sot::core
