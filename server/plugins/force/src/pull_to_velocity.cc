#include <sot/force/pull_to_velocity.hh>

#include <sot/graph/engine.hh>
#include <sot/graph/value_text.hh>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

namespace sot::force {
namespace {

constexpr graph::Time kNever = std::numeric_limits<graph::Time>::min();

// Shortened by the band towards zero, zero within it: continuous, as the admittance's dead band.
double beyondBand(double value, double band) { return std::copysign(std::max(0.0, std::abs(value) - band), value); }

}  // namespace

PullToVelocity::PullToVelocity(const std::string& name) : graph::Entity(name) {
  displacement.computeWith([this](graph::Vector& out, graph::Time t) { computeDisplacement(out, t); })
      .dependsOn(rightHand, leftHand, carrier);
  velocity.computeWith([this](graph::Vector& out, graph::Time t) { computeVelocity(out, t); })
      .dependsOn(displacement, deadband, gain, limit, lead, smoothing);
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

Eigen::Vector3d PullToVelocity::pairPose(graph::Time t) {
  const Eigen::Vector3d right = relative(rightHand, t), left = relative(leftHand, t);
  const Eigen::Vector2d middle = 0.5 * (right + left).head<2>();
  const Eigen::Vector2d across = (right - left).head<2>();
  return {middle.x(), middle.y(), std::atan2(across.y(), across.x())};
}

void PullToVelocity::takeRest(graph::Time t) {
  rest_ = pairPose(t);
  displacement.invalidate();
}

void PullToVelocity::computeDisplacement(graph::Vector& out, graph::Time t) {
  if (!rest_) takeRest(t);
  const Eigen::Vector3d now = pairPose(t);
  const double turn = std::remainder(now.z() - rest_->z(), 2 * std::numbers::pi);
  const Eigen::Vector2d moved = now.head<2>() - Eigen::Rotation2Dd(turn) * rest_->head<2>();
  out.resize(3);
  out << moved.x(), moved.y(), turn * 180 / std::numbers::pi;
}

Eigen::Vector3d PullToVelocity::checkedParameter(graph::Input<graph::Vector>& parameter, graph::Time t) {
  const graph::Vector& value = parameter(t);
  if (value.size() != 3 || !value.allFinite() || (value.array() < 0).any()) {
    throw graph::GraphError(parameter.path() + ": expected 3 finite numbers >= 0, got " + graph::formatValue(value));
  }
  return value;
}

void PullToVelocity::computeVelocity(graph::Vector& out, graph::Time t) {
  const Eigen::Vector3d pull = displacement(t);
  const Eigen::Vector3d band = checkedParameter(deadband, t), gains = checkedParameter(gain, t);
  const Eigen::Vector3d bounds = checkedParameter(limit, t);
  const double tau = smoothing(t), ahead = lead(t);
  if (!(tau >= 0) || !std::isfinite(tau)) {
    throw graph::GraphError(smoothing.path() + ": expected a finite number >= 0, got " + graph::formatNumber(tau));
  }
  if (!(ahead >= 0) || !std::isfinite(ahead)) {
    throw graph::GraphError(lead.path() + ": expected a finite number >= 0, got " + graph::formatNumber(ahead));
  }
  // One filter step per tick (a recomputation in the tick redoes it); after a gap, the raw value
  // and no rate.
  const double dt = engine().dt();
  if (t == state_.time) state_ = stateBefore_;
  stateBefore_ = state_;
  const bool fresh = state_.time == kNever || t != state_.time + 1;
  const Eigen::Vector3d rate = fresh ? Eigen::Vector3d::Zero() : Eigen::Vector3d((pull - state_.previous) / dt);
  Eigen::Vector3d raw;
  for (int i = 0; i < 3; ++i) {
    raw[i] = std::clamp(gains[i] * beyondBand(pull[i] + ahead * rate[i], band[i]), -bounds[i], bounds[i]);
  }
  if (fresh) state_.filtered = raw;
  state_.filtered += (raw - state_.filtered) * (tau > 0 ? std::min(1.0, dt / tau) : 1.0);
  state_.previous = pull;
  state_.time = t;
  out = state_.filtered;
}

}  // namespace sot::force
