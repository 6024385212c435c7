#include <sot/pattern_generator/ankle_damping_control.hh>

#include <algorithm>
#include <cmath>

namespace sot::pattern_generator {
namespace {

double shrink(double x, double band) { return x > band ? x - band : x < -band ? x + band : 0.0; }

}  // namespace

void AnkleDampingControl::reset() {
  feet_[0] = {};
  feet_[1] = {};
}

void AnkleDampingControl::update(double dt, const FootMeasure& right, const FootMeasure& left) {
  updateFoot(dt, right, feet_[0]);
  updateFoot(dt, left, feet_[1]);
}

void AnkleDampingControl::updateFoot(double dt, const FootMeasure& measure, FootState& foot) const {
  const Parameters& p = parameters_;
  const Eigen::Vector3d raw(measure.wrench[2], measure.wrench[3], measure.wrench[4]);
  if (!foot.started) {
    foot.filtered = raw;
    foot.started = true;
  } else {
    foot.filtered += dt / (p.filterTime + dt) * (raw - foot.filtered);
  }
  const double fz = std::max(foot.filtered.x(), 0.0);
  // A centre of pressure at (x, y) gives τ = (y·fz, −x·fz) about the sole point.
  Eigen::Vector2d desired = Eigen::Vector2d::Zero();
  if (measure.aimAtTarget) desired << measure.copTarget.y() * fz, -measure.copTarget.x() * fz;
  const Eigen::Vector2d error = foot.filtered.tail<2>() - desired;
  const double band = p.deadBand * fz;
  const Eigen::Vector2d driven(shrink(error.x(), band), shrink(error.y(), band));
  const Eigen::Vector2d rate = p.gain * driven / (p.weight * p.leverArm) - foot.angle / p.leakTime;
  foot.angle = (foot.angle + dt * rate).cwiseMax(-p.maxAngle).cwiseMin(p.maxAngle);
}

}  // namespace sot::pattern_generator
