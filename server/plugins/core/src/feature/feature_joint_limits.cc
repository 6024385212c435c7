#include <sot/core/feature/feature_joint_limits.hh>

#include <sot/graph/value_text.hh>

#include <cmath>

namespace sot::core {
namespace {

// Distance of q past the safe band of [lower, upper], 0 inside it or for an unbounded joint.
double pastSafeBand(double q, double lower, double upper, double margin) {
  if (!std::isfinite(lower) || !std::isfinite(upper)) return 0;
  const double band = margin * (upper - lower);
  if (q > upper - band) return q - (upper - band);
  if (q < lower + band) return q - (lower + band);
  return 0;
}

}  // namespace

FeatureJointLimits::FeatureJointLimits(const std::string& name) : Feature(name) {
  error.dependsOn(joint, upperJl, lowerJl);
  jacobian.dependsOn(joint, upperJl, lowerJl);
  addCommand(
      "margin", {{"FRACTION", graph::ArgKind::Number, true}},
      "print, or set, the fraction of each joint's range kept free at both ends",
      [this](const graph::CommandArgs& args) {
        if (args.has(0)) setMargin(args.number(0));
        return graph::formatNumber(margin_) + "\n";
      },
      graph::Effect::ReadsWithoutArgs);
}

void FeatureJointLimits::setMargin(double margin) {
  if (!(margin >= 0 && margin < 0.5)) {
    throw graph::GraphError(this->name() + ".margin: expected a fraction in [0, 0.5), got " +
                            graph::formatNumber(margin));
  }
  margin_ = margin;
  error.invalidate();
  jacobian.invalidate();
}

void FeatureJointLimits::checkSizes(graph::Time t) {
  const auto n = joint(t).size();
  if (upperJl(t).size() != n || lowerJl(t).size() != n) {
    throw graph::GraphError(this->name() + ": joint has " + std::to_string(n) + " entries, upperJl " +
                            std::to_string(upperJl(t).size()) + ", lowerJl " + std::to_string(lowerJl(t).size()));
  }
}

void FeatureJointLimits::computeError(graph::Vector& fullError, graph::Time t) {
  checkSizes(t);
  const graph::Vector& q = joint(t);
  const graph::Vector& upper = upperJl(t);
  const graph::Vector& lower = lowerJl(t);
  fullError.resize(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) fullError[i] = pastSafeBand(q[i], lower[i], upper[i], margin_);
}

void FeatureJointLimits::computeJacobian(graph::Matrix& fullJacobian, graph::Time t) {
  checkSizes(t);
  const graph::Vector& q = joint(t);
  const graph::Vector& upper = upperJl(t);
  const graph::Vector& lower = lowerJl(t);
  // Zero off the diagonal from one tick to the next in the feature's own buffer: only the
  // diagonal changes.
  if (fullJacobian.rows() != q.size() || fullJacobian.cols() != q.size()) fullJacobian.setZero(q.size(), q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    fullJacobian(i, i) = pastSafeBand(q[i], lower[i], upper[i], margin_) != 0 ? 1 : 0;
  }
}

}  // namespace sot::core
