#include <sot/pattern_generator/footstep_plan.hh>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <sstream>

namespace sot::pattern_generator {
namespace {

std::string metres(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x << " m";
  return s.str();
}

}  // namespace

std::string stepInfeasibility(const RelativeStep& step, Foot support, const StepLimits& limits) {
  const double side = support == Foot::Right ? 1.0 : -1.0;  // the swing foot lands on this side
  if (!std::isfinite(step.dx) || !std::isfinite(step.dy) || !std::isfinite(step.dthetaDegrees)) {
    return "the step is not a finite number";
  }
  const double lateral = side * step.dy;
  if (lateral < limits.minLateralGap) {
    return "the feet would cross: the " + std::string(footName(otherFoot(support))) + " foot would land " +
           metres(lateral) + " to the " + (side > 0 ? "left" : "right") + " of the " + footName(support) +
           " foot (at least " + metres(limits.minLateralGap) + ")";
  }
  const double stride = std::hypot(step.dx, step.dy - side * limits.nominalWidth);
  if (stride > limits.maxStride + 1e-9) {
    return "stride of " + metres(stride) + " (at most " + metres(limits.maxStride) + ")";
  }
  if (std::abs(step.dthetaDegrees) > limits.maxTurnDegrees + 1e-9) {
    std::ostringstream s;
    s << "turn of " << step.dthetaDegrees << "° (at most " << limits.maxTurnDegrees << "° a step)";
    return s.str();
  }
  return {};
}

Footprint footprintAfter(const Footprint& from, const RelativeStep& step) {
  Footprint next;
  next.foot = otherFoot(from.foot);
  next.position = from.position + Eigen::Rotation2Dd(from.yaw) * Eigen::Vector2d(step.dx, step.dy);
  next.yaw = from.yaw + step.dthetaDegrees * std::numbers::pi / 180.0;
  return next;
}

std::vector<Footprint> planFootprints(const Eigen::Vector3d& waistGround, const Footprint& right, const Footprint& left,
                                      std::span<const RelativeStep> steps, const StepLimits& limits) {
  if (steps.empty()) throw StepError("no step given");
  const RelativeStep& first = steps[0];
  if (!(std::abs(first.dy) > 0)) {
    throw StepError("step 1: its dy must name the support foot (negative: right, positive: left), got 0");
  }
  const Footprint& support = first.dy < 0 ? right : left;
  const Eigen::Vector2d named =
      waistGround.head<2>() + Eigen::Rotation2Dd(waistGround.z()) * Eigen::Vector2d(first.dx, first.dy);
  const double offset = (named - support.position).norm();
  if (offset > limits.firstFootprintTolerance) {
    throw StepError("step 1: the " + std::string(footName(support.foot)) + " foot stands " + metres(offset) +
                    " from the footprint named (at most " + metres(limits.firstFootprintTolerance) +
                    "): the first triple names the support foot, relative to the waist");
  }
  std::vector<Footprint> prints{support};
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const std::string why = stepInfeasibility(steps[i], prints.back().foot, limits);
    if (!why.empty()) throw StepError("step " + std::to_string(i + 1) + " refused: " + why);
    prints.push_back(footprintAfter(prints.back(), steps[i]));
  }
  return prints;
}

}  // namespace sot::pattern_generator
