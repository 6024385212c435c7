#include <sot/pattern_generator/gait_schedule.hh>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sot::pattern_generator {
namespace {

int samplesOf(double seconds, double period) { return std::max(0, static_cast<int>(std::lround(seconds / period))); }

Eigen::Vector2d lerp(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double s) { return a + s * (b - a); }

// The angle equal to `to` modulo 2π nearest to `from`.
double unwrapNear(double from, double to) { return from + std::remainder(to - from, 2 * std::numbers::pi); }

}  // namespace

double quinticBlend(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10 - 15 * s + 6 * s * s);
}

GaitSchedule::GaitSchedule(const GaitTiming& timing, const AnklePose& right, const AnklePose& left,
                           const Eigen::Vector2d& initialZmp, std::vector<Footprint> footprints, double width)
    : timing_(timing),
      initialRight_(right),
      initialLeft_(left),
      initialZmp_(initialZmp),
      footprints_(std::move(footprints)) {
  if (footprints_.size() >= 2) {
    const Footprint& last = footprints_.back();
    const Footprint& other = footprints_[footprints_.size() - 2];
    Footprint closing;
    closing.foot = other.foot;
    closing.yaw = last.yaw;
    closing.position =
        last.position + Eigen::Rotation2Dd(last.yaw) * Eigen::Vector2d(0, closing.foot == Foot::Left ? width : -width);
    const bool besideAlready = (closing.position - other.position).norm() < 1e-3 &&
                               std::abs(std::remainder(closing.yaw - other.yaw, 2 * std::numbers::pi)) < 1e-3;
    if (!besideAlready) {
      footprints_.push_back(closing);
      closingStep_ = true;
    }
  }
  build();
}

void GaitSchedule::build() {
  const double T = timing_.samplingPeriod;
  holdSamples_ = samplesOf(timing_.initialHold, T);
  initialSamples_ = holdSamples_ + std::max(1, samplesOf(timing_.initialDoubleSupport, T));
  singleSamples_ = std::max(1, samplesOf(timing_.singleSupport, T));
  doubleSamples_ = std::max(1, samplesOf(timing_.doubleSupport, T));
  const int holdSamples = std::max(1, samplesOf(timing_.finalHold, T));
  finalTransitionSamples_ = std::clamp(samplesOf(timing_.finalTransition, T), 1, holdSamples);

  steps_.clear();
  AnklePose current[2] = {initialRight_, initialLeft_};
  int begin = initialSamples_;
  for (std::size_t i = 1; i < footprints_.size(); ++i) {
    const Footprint& print = footprints_[i];
    AnklePose& foot = current[print.foot == Foot::Right ? 0 : 1];
    Step step{print.foot, foot, foot, begin, begin + singleSamples_};
    step.to.position.head<2>() = print.position;
    step.to.yaw = unwrapNear(foot.yaw, print.yaw);
    foot = step.to;
    steps_.push_back(step);
    begin += singleSamples_ + doubleSamples_;
  }
  const int lastLanding = steps_.empty() ? initialSamples_ : steps_.back().end;
  length_ = lastLanding + holdSamples + 1;
}

std::vector<Footprint> GaitSchedule::plannedFootprints() const {
  std::vector<Footprint> prints = footprints_;
  if (closingStep_) prints.pop_back();
  return prints;
}

bool GaitSchedule::stopAfter(int k) {
  std::size_t keep = 0;
  while (keep < steps_.size() && steps_[keep].begin <= k) ++keep;
  if (keep == steps_.size()) return false;
  footprints_.resize(keep + 1);
  closingStep_ = false;
  build();
  return true;
}

Eigen::Vector2d GaitSchedule::zmpReference(int k) const {
  k = std::clamp(k, 0, length_ - 1);
  const Eigen::Vector2d support0 = footprints_.front().position;
  if (k <= initialSamples_ || steps_.empty()) {
    return lerp(initialZmp_, support0, quinticBlend(double(k - holdSamples_) / (initialSamples_ - holdSamples_)));
  }
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    const Step& step = steps_[i];
    const Eigen::Vector2d support = footprints_[i].position;
    const Eigen::Vector2d landed = footprints_[i + 1].position;
    if (k <= step.end) return support;
    const bool last = i + 1 == steps_.size();
    if (!last && k < steps_[i + 1].begin) {
      return lerp(support, landed, quinticBlend(double(k - step.end) / doubleSamples_));
    }
    if (last) {
      const Eigen::Vector2d middle = 0.5 * (support + landed);
      return lerp(support, middle, quinticBlend(double(k - step.end) / finalTransitionSamples_));
    }
  }
  return support0;
}

void GaitSchedule::anklePoses(int k, AnklePose& right, AnklePose& left) const {
  k = std::clamp(k, 0, length_ - 1);
  right = initialRight_;
  left = initialLeft_;
  for (const Step& step : steps_) {
    AnklePose& foot = step.swing == Foot::Right ? right : left;
    if (k >= step.end) {
      foot = step.to;
      continue;
    }
    if (k > step.begin) {
      const double s = double(k - step.begin) / (step.end - step.begin);
      const double blend = quinticBlend(s);
      foot.position = step.from.position + blend * (step.to.position - step.from.position);
      foot.position.z() += timing_.stepHeight * 64 * std::pow(s * (1 - s), 3);
      foot.yaw = step.from.yaw + blend * (step.to.yaw - step.from.yaw);
    }
    return;
  }
}

ContactPhase GaitSchedule::contactPhase(int k) const {
  for (const Step& step : steps_) {
    if (k < step.begin) break;
    if (k < step.end) return step.swing == Foot::Right ? ContactPhase::LeftSupport : ContactPhase::RightSupport;
  }
  return ContactPhase::Double;
}

}  // namespace sot::pattern_generator
