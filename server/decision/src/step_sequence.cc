#include <sot/decision/context.hh>
#include <sot/decision/step_sequence.hh>

#include <charconv>
#include <cmath>
#include <initializer_list>

namespace sot::decision {
namespace {

// The shortest text that reads back to the same double; 0 for -0.
std::string shortest(double x) {
  if (x == 0) x = 0;
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, error == std::errc() ? end : buffer);
}

void check(double value, const char* name, double bound, const char* unit, std::size_t index,
           const std::string& planner) {
  const bool finite = std::isfinite(value);
  const std::string what = "the planner " + planner + " sent step " + std::to_string(index + 1) + " with " + name +
                           " = " + shortest(value) + (finite ? unit : "");
  if (!finite) throw Failure(what + ": not a finite number");
  if (std::abs(value) > bound) throw Failure(what + ", beyond the bound of " + shortest(bound) + unit);
}

}  // namespace

std::string stepseqArguments(std::span<const PlannedStep> steps, const std::string& planner, const PlanBounds& bounds) {
  if (steps.size() > bounds.maxSteps) {
    throw Failure("the planner " + planner + " sent " + std::to_string(steps.size()) + " steps: step " +
                  std::to_string(bounds.maxSteps + 1) + " is beyond the bound of " + std::to_string(bounds.maxSteps) +
                  " steps");
  }
  std::string text;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PlannedStep& step = steps[i];
    check(step.dx, "dx", bounds.maxShiftMetres, " m", i, planner);
    check(step.dy, "dy", bounds.maxShiftMetres, " m", i, planner);
    check(step.dthetaDegrees, "dtheta", bounds.maxTurnDegrees, "°", i, planner);
    for (double value : {step.dx, step.dy, step.dthetaDegrees}) {
      if (!text.empty()) text += ' ';
      text += shortest(value);
    }
  }
  return text;
}

}  // namespace sot::decision
