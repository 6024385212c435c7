#include <sot/pattern_generator/velocity_steps.hh>

#include <algorithm>
#include <cmath>

namespace sot::pattern_generator {
namespace {

RelativeStep scaledStep(const WalkVelocity& v, Foot support, double T, double scale, const StepLimits& limits) {
  const double side = support == Foot::Right ? 1.0 : -1.0;  // the swing foot lands on this side
  RelativeStep step;
  step.dx = scale * v.forward * T;
  step.dy = side * limits.nominalWidth;
  // Sideways only with the foot that leads the motion: the other one follows to the nominal width.
  if (v.lateral * side > 0) step.dy += scale * 2 * v.lateral * T;
  step.dthetaDegrees = scale * v.turnDegrees * T;
  return step;
}

}  // namespace

WalkVelocity saturate(const WalkVelocity& v, const VelocityLimits& limits) {
  double scale = 1;
  const auto bound = [&scale](double value, double limit) {
    if (std::abs(value) > limit) scale = std::min(scale, limit / std::abs(value));
  };
  bound(v.forward, v.forward >= 0 ? limits.maxForward : limits.maxBackward);
  bound(v.lateral, limits.maxLateral);
  bound(v.turnDegrees, limits.maxTurnDegrees);
  return {scale * v.forward, scale * v.lateral, scale * v.turnDegrees};
}

bool isStill(const WalkVelocity& v, const VelocityLimits& limits) {
  return std::hypot(v.forward, v.lateral) < limits.stillLinear && std::abs(v.turnDegrees) < limits.stillTurnDegrees;
}

bool startsWalk(const WalkVelocity& v, const VelocityLimits& limits) {
  return std::hypot(v.forward, v.lateral) >= limits.startLinear || std::abs(v.turnDegrees) >= limits.startTurnDegrees;
}

RelativeStep stepFor(const WalkVelocity& v, Foot support, double stepPeriod, const StepLimits& limits) {
  RelativeStep step = scaledStep(v, support, stepPeriod, 1.0, limits);
  if (stepInfeasibility(step, support, limits).empty()) return step;
  // Scale 0 is a step in place beside the support foot, always feasible: bisect towards it.
  double feasible = 0, infeasible = 1;
  for (int i = 0; i < 40; ++i) {
    const double middle = 0.5 * (feasible + infeasible);
    (stepInfeasibility(scaledStep(v, support, stepPeriod, middle, limits), support, limits).empty() ? feasible
                                                                                                    : infeasible) =
        middle;
  }
  return scaledStep(v, support, stepPeriod, feasible, limits);
}

std::vector<RelativeStep> stepsFor(const WalkVelocity& v, Foot support, int count, double stepPeriod,
                                   const StepLimits& limits) {
  std::vector<RelativeStep> steps;
  steps.reserve(std::max(0, count));
  for (int i = 0; i < count; ++i) {
    steps.push_back(stepFor(v, support, stepPeriod, limits));
    support = otherFoot(support);
  }
  return steps;
}

}  // namespace sot::pattern_generator
