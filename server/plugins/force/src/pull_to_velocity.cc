#include <sot/force/pull_to_velocity.hh>

#include <sot/graph/engine.hh>
#include <sot/graph/value_text.hh>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sot::force {
namespace {

constexpr graph::Time kNever = std::numeric_limits<graph::Time>::min();

// Shortened by the band towards zero, zero within it: continuous, as the admittance's dead band.
double beyondBand(double value, double band) { return std::copysign(std::max(0.0, std::abs(value) - band), value); }

}  // namespace

PullToVelocity::PullToVelocity(const std::string& name) : graph::Entity(name), filterTime_(kNever) {
  displacement.computeWith([this](graph::Vector& out, graph::Time t) { computeDisplacement(out, t); })
      .dependsOn(rightHand, leftHand, carrier);
  velocity.computeWith([this](graph::Vector& out, graph::Time t) { computeVelocity(out, t); })
      .dependsOn(displacement, deadband, gain, limit, smoothing);
  addCommand("rest", {}, "the hands' placement relative to the carrier now becomes their rest",
             [this](const graph::CommandArgs&) {
               takeRest(engine().time());
               return std::string();
             });
}

Eigen::Vector3d PullToVelocity::relative(graph::Input<graph::Homogeneous>& hand, graph::Time t) {
  const graph::Homogeneous& frame = carrier(t);
  const graph::Homogeneous& placement = hand(t);
  if (!frame.allFinite()) throw graph::GraphError(carrier.path() + ": has a NaN or infinite entry");
  if (!placement.allFinite()) throw graph::GraphError(hand.path() + ": has a NaN or infinite entry");
  return frame.topLeftCorner<3, 3>().transpose() * (placement.topRightCorner<3, 1>() - frame.topRightCorner<3, 1>());
}

void PullToVelocity::takeRest(graph::Time t) {
  const Eigen::Vector3d right = relative(rightHand, t), left = relative(leftHand, t);
  restRight_ = right;
  restLeft_ = left;
  displacement.invalidate();
}

void PullToVelocity::computeDisplacement(graph::Vector& out, graph::Time t) {
  if (!restRight_) takeRest(t);
  const Eigen::Vector3d right = relative(rightHand, t) - *restRight_;
  const Eigen::Vector3d left = relative(leftHand, t) - *restLeft_;
  out.resize(3);
  out << 0.5 * (right.x() + left.x()), 0.5 * (right.y() + left.y()), 0.5 * (right.x() - left.x());
}

Eigen::Vector3d PullToVelocity::checkedParameter(graph::Input<graph::Vector>& parameter, graph::Time t) {
  const graph::Vector& value = parameter(t);
  if (value.size() != 3 || !value.allFinite() || (value.array() < 0).any()) {
    throw graph::GraphError(parameter.path() + ": expected 3 finite numbers >= 0, got " + graph::formatValue(value));
  }
  return value;
}

void PullToVelocity::computeVelocity(graph::Vector& out, graph::Time t) {
  const graph::Vector& pull = displacement(t);
  const Eigen::Vector3d band = checkedParameter(deadband, t), gains = checkedParameter(gain, t);
  const Eigen::Vector3d bounds = checkedParameter(limit, t);
  const double tau = smoothing(t);
  if (!(tau >= 0) || !std::isfinite(tau)) {
    throw graph::GraphError(smoothing.path() + ": expected a finite number >= 0, got " + graph::formatNumber(tau));
  }
  Eigen::Vector3d raw;
  for (int i = 0; i < 3; ++i) raw[i] = std::clamp(gains[i] * beyondBand(pull[i], band[i]), -bounds[i], bounds[i]);
  // One filter step per tick (a recomputation in the tick redoes it); after a gap, from the raw value.
  if (t == filterTime_) {
    filtered_ = filteredBefore_;
  } else if (filterTime_ == kNever || t != filterTime_ + 1) {
    filtered_ = raw;
  }
  filteredBefore_ = filtered_;
  const double dt = engine().dt();
  filtered_ += (raw - filtered_) * (tau > 0 ? std::min(1.0, dt / tau) : 1.0);
  filterTime_ = t;
  out = filtered_;
}

}  // namespace sot::force
