#include <sot/simulator/person.hh>

namespace sot::simulator {

PersonSpring::PersonSpring(ScenePerson config) : config_(std::move(config)) {}

Eigen::Vector3d PersonSpring::displacementAt(double elapsed) const {
  const std::vector<SceneWaypoint>& points = config_.waypoints;
  if (points.empty() || elapsed <= 0.0) return Eigen::Vector3d::Zero();
  if (elapsed <= points.front().time) {
    return points.front().displacement * (elapsed / points.front().time);
  }
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (elapsed <= points[i].time) {
      const double s = (elapsed - points[i - 1].time) / (points[i].time - points[i - 1].time);
      return points[i - 1].displacement + s * (points[i].displacement - points[i - 1].displacement);
    }
  }
  return points.back().displacement;
}

bool PersonSpring::holding(double time, const Eigen::Vector3d& position) {
  if (holdStart_) return true;
  if (!config_.reach) {
    if (time >= config_.start) holdStart_ = config_.start;
    return holdStart_.has_value();
  }
  const SceneReach& reach = *config_.reach;
  if ((position - reach.point).norm() > reach.radius) {
    stillSince_.reset();
    return false;
  }
  if (!stillSince_ || (position - restPoint_).norm() > SceneReach::kRestTolerance) {
    stillSince_ = time;
    restPoint_ = position;
  }
  if (time - *stillSince_ >= reach.still) holdStart_ = time;
  return holdStart_.has_value();
}

Eigen::Vector3d PersonSpring::force(double time, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  anchor_.reset();
  if (!enabled_) {
    stillSince_.reset();  // switched on again, the person waits for the hand to rest anew
    return Eigen::Vector3d::Zero();
  }
  if (!target_ && !holding(time, position)) return Eigen::Vector3d::Zero();
  if (!grip_) grip_ = position;
  anchor_ = target_ ? *target_ : Eigen::Vector3d(*grip_ + displacementAt(time - *holdStart_));
  return config_.stiffness * (*anchor_ - position) - config_.damping * velocity;
}

}  // namespace sot::simulator
