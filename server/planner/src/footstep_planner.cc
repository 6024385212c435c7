#include <sot/planner/footstep_planner.hh>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

namespace sot::planner {
namespace {

constexpr double kPositionTolerance = 1e-3;                     // m: a goal this close needs no walk
constexpr double kYawTolerance = 0.1 * std::numbers::pi / 180;  // rad
constexpr double kLimitSlack = 1e-9;                            // the pattern generator's own slack

double radians(double degrees) { return degrees * std::numbers::pi / 180; }
double degrees(double radians) { return radians * 180 / std::numbers::pi; }

std::string number(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

std::string describe(const Pose2d& p) {
  return "(" + number(p.x) + " m, " + number(p.y) + " m, " + number(degrees(p.yaw)) + "°)";
}

void checkFinite(const Pose2d& pose, const char* what) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) {
    throw PlanningError(std::string("the ") + what + " pose is not finite: " + describe(pose));
  }
}

// The footprint of `foot` when standing with the waist's ground projection at `waist`.
Footprint footprintBeside(const Pose2d& waist, Foot foot, const PlannerParameters& p) {
  const double side = foot == Foot::Left ? 0.5 * p.feetWidth : -0.5 * p.feetWidth;
  const double c = std::cos(waist.yaw), s = std::sin(waist.yaw);
  return {foot, waist.x + c * p.ankleForward - s * side, waist.y + s * p.ankleForward + c * side, waist.yaw};
}

// Rounded to 1e-9 (m, degrees) so that 0.3 reads 0.3, not 0.29999999999999993: within the
// pattern generator's slack, and the plan is checked after rounding.
double rounded(double x) { return std::round(x * 1e9) / 1e9; }

Step relativeStep(const Footprint& from, const Footprint& to) {
  const double c = std::cos(from.yaw), s = std::sin(from.yaw);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {rounded(c * dx + s * dy), rounded(-s * dx + c * dy), rounded(degrees(to.yaw - from.yaw))};
}

// Steps whose swing feet land beside waists[1], waists[2], …, then beside the last one again
// (the feet side by side). waists[0] is the start.
std::vector<Step> stepsThrough(std::span<const Pose2d> waists, Foot firstSwing, const PlannerParameters& p) {
  const Foot support = otherFoot(firstSwing);
  std::vector<Step> steps{
      {rounded(p.ankleForward), rounded(support == Foot::Right ? -0.5 * p.feetWidth : 0.5 * p.feetWidth), 0}};
  Footprint previous = footprintBeside(waists.front(), support, p);
  Foot swing = firstSwing;
  auto land = [&](const Pose2d& waist) {
    const Footprint next = footprintBeside(waist, swing, p);
    steps.push_back(relativeStep(previous, next));
    previous = next;
    swing = otherFoot(swing);
  };
  for (std::size_t k = 1; k < waists.size(); ++k) land(waists[k]);
  land(waists.back());
  return steps;
}

// Why the pattern generator would refuse the plan (1-based step as in the command), or empty.
std::string planInfeasibility(const std::vector<Step>& steps, Foot firstSwing, const PlannerParameters& p) {
  Foot support = otherFoot(firstSwing);
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const std::string why = stepInfeasibility(steps[i], support, p);
    if (!why.empty()) return "step " + std::to_string(i + 1) + ": " + why;
    support = otherFoot(support);
  }
  return {};
}

// Increments of at most `limit` covering `amount` (≥ 0).
double incrementsFor(double amount, double limit) { return std::max(0.0, std::ceil(amount / limit - 1e-9)); }

// Turn towards the goal, walk straight to it, turn to its yaw.
std::vector<Pose2d> turnWalkTurn(const Pose2d& start, const Pose2d& goal, const PlannerParameters& p) {
  std::vector<Pose2d> waists{start};
  Pose2d w = start;
  auto turnBy = [&](double angle) {
    const double from = w.yaw;
    const int n = static_cast<int>(incrementsFor(std::abs(angle), radians(p.maxTurnDegrees)));
    for (int i = 1; i <= n; ++i) {
      w.yaw = from + angle * i / n;
      waists.push_back(w);
    }
  };
  const double dx = goal.x - start.x, dy = goal.y - start.y, distance = std::hypot(dx, dy);
  if (distance > kPositionTolerance) {
    turnBy(wrapAngle(std::atan2(dy, dx) - w.yaw));
    const int n = static_cast<int>(incrementsFor(distance, p.maxStride));
    for (int i = 1; i <= n; ++i) {
      w.x = start.x + dx * i / n;
      w.y = start.y + dy * i / n;
      waists.push_back(w);
    }
  }
  turnBy(wrapAngle(goal.yaw - w.yaw));
  return waists;
}

// The waist along the straight line from start to goal, yaw turning evenly, in n increments.
std::vector<Pose2d> straightLine(const Pose2d& start, const Pose2d& goal, int n) {
  const double dx = goal.x - start.x, dy = goal.y - start.y, turn = wrapAngle(goal.yaw - start.yaw);
  std::vector<Pose2d> waists;
  for (int k = 0; k <= n; ++k) {
    const double f = double(k) / n;
    waists.push_back({start.x + f * dx, start.y + f * dy, start.yaw + f * turn});
  }
  return waists;
}

// On a tie, the foot on the side the robot moves to first: sideways, else the way it turns.
Foot preferredFirstSwing(const Pose2d& start, const Pose2d& goal) {
  const double dx = goal.x - start.x, dy = goal.y - start.y;
  const double lateral = -std::sin(start.yaw) * dx + std::cos(start.yaw) * dy;
  if (std::abs(lateral) > kPositionTolerance) return lateral > 0 ? Foot::Left : Foot::Right;
  return wrapAngle(goal.yaw - start.yaw) < 0 ? Foot::Right : Foot::Left;
}

}  // namespace

void checkParameters(const PlannerParameters& p) {
  auto require = [](bool ok, const std::string& why) {
    if (!ok) throw PlanningError("planner parameters: " + why);
  };
  require(std::isfinite(p.maxStride) && p.maxStride > 0,
          "the stride limit must be positive, got " + number(p.maxStride));
  require(std::isfinite(p.maxTurnDegrees) && p.maxTurnDegrees > 0 && p.maxTurnDegrees <= 90,
          "the turn limit must be in (0, 90] degrees, got " + number(p.maxTurnDegrees));
  require(std::isfinite(p.minLateralGap) && p.minLateralGap >= 0,
          "the lateral gap must be at least 0, got " + number(p.minLateralGap));
  require(
      std::isfinite(p.feetWidth) && p.feetWidth > p.minLateralGap,
      "the feet width (" + number(p.feetWidth) + " m) must exceed the lateral gap (" + number(p.minLateralGap) + " m)");
  require(std::isfinite(p.ankleForward), "the ankle offset must be finite, got " + number(p.ankleForward));
  require(p.maxSteps >= 3, "a plan must be allowed at least 3 steps, got " + std::to_string(p.maxSteps));
}

double wrapAngle(double radians) {
  const double wrapped = std::remainder(radians, 2 * std::numbers::pi);
  return wrapped <= -std::numbers::pi ? wrapped + 2 * std::numbers::pi : wrapped;
}

std::string stepInfeasibility(const Step& step, Foot support, const PlannerParameters& p) {
  if (!std::isfinite(step.dx) || !std::isfinite(step.dy) || !std::isfinite(step.dthetaDegrees)) {
    return "the step is not a finite number";
  }
  const double side = support == Foot::Right ? 1.0 : -1.0;  // the swing foot lands on this side
  const double lateral = side * step.dy;
  if (lateral < p.minLateralGap) {
    return "the feet would cross: the swing ankle lands " + number(lateral) + " m beside the support ankle (at least " +
           number(p.minLateralGap) + " m)";
  }
  const double stride = std::hypot(step.dx, step.dy - side * p.feetWidth);
  if (stride > p.maxStride + kLimitSlack)
    return "stride of " + number(stride) + " m (at most " + number(p.maxStride) + " m)";
  if (std::abs(step.dthetaDegrees) > p.maxTurnDegrees + kLimitSlack) {
    return "turn of " + number(step.dthetaDegrees) + "° (at most " + number(p.maxTurnDegrees) + "°)";
  }
  return {};
}

std::vector<Step> planFootsteps(const Pose2d& start, const Pose2d& goal, std::optional<Foot> firstSwing,
                                const PlannerParameters& p) {
  checkFinite(start, "start");
  checkFinite(goal, "goal");
  checkParameters(p);
  const double distance = std::hypot(goal.x - start.x, goal.y - start.y);
  const double turn = wrapAngle(goal.yaw - start.yaw);
  if (distance <= kPositionTolerance && std::abs(turn) <= kYawTolerance) return {};

  // A straight walk needs at least this many increments, whatever the way; each adds a step.
  const double fewest =
      std::max(incrementsFor(distance, p.maxStride), incrementsFor(std::abs(turn), radians(p.maxTurnDegrees)));
  if (fewest + 2 > p.maxSteps) {
    throw PlanningError("the goal " + describe(goal) + " is " + number(distance) + " m from the start " +
                        describe(start) + ": at least " + number(fewest + 2) + " steps, more than the " +
                        std::to_string(p.maxSteps) + " of a plan");
  }

  const Foot preferred = preferredFirstSwing(start, goal);
  std::vector<Foot> feet =
      firstSwing ? std::vector<Foot>{*firstSwing} : std::vector<Foot>{preferred, otherFoot(preferred)};
  std::vector<Step> best;
  std::string refusal;
  for (const Foot foot : feet) {
    std::vector<Step> turning = stepsThrough(turnWalkTurn(start, goal, p), foot, p);
    const std::string why = planInfeasibility(turning, foot, p);
    if (why.empty() && (best.empty() || turning.size() < best.size())) best = std::move(turning);
    if (!why.empty() && refusal.empty()) refusal = why;
    // A straight line is worth it only with fewer increments than the best so far.
    const int bound = static_cast<int>(best.empty() ? p.maxSteps - 2 : best.size() - 3);
    for (int n = std::max(1, static_cast<int>(fewest)); n <= bound; ++n) {
      std::vector<Step> straight = stepsThrough(straightLine(start, goal, n), foot, p);
      if (planInfeasibility(straight, foot, p).empty()) {
        best = std::move(straight);
        break;
      }
    }
  }
  if (best.empty()) throw PlanningError("no plan to " + describe(goal) + " within the step limits: " + refusal);
  if (best.size() > static_cast<std::size_t>(p.maxSteps)) {
    throw PlanningError("the goal " + describe(goal) + " needs " + std::to_string(best.size()) +
                        " steps, more than the " + std::to_string(p.maxSteps) + " of a plan");
  }
  return best;
}

Pose2d poseInFrontOf(const Pose2d& person, double distance) {
  checkFinite(person, "person's");
  if (!std::isfinite(distance) || distance <= 0) {
    throw PlanningError("the distance to the person must be positive, got " + number(distance) + " m");
  }
  return {person.x + distance * std::cos(person.yaw), person.y + distance * std::sin(person.yaw),
          wrapAngle(person.yaw + std::numbers::pi)};
}

std::vector<Footprint> footprintsOf(const Pose2d& start, std::span<const Step> steps) {
  std::vector<Footprint> prints;
  if (steps.empty()) return prints;
  const Step& first = steps.front();
  const double c = std::cos(start.yaw), s = std::sin(start.yaw);
  prints.push_back({first.dy < 0 ? Foot::Right : Foot::Left, start.x + c * first.dx - s * first.dy,
                    start.y + s * first.dx + c * first.dy, start.yaw});
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const Footprint& from = prints.back();
    const double cf = std::cos(from.yaw), sf = std::sin(from.yaw);
    prints.push_back({otherFoot(from.foot), from.x + cf * steps[i].dx - sf * steps[i].dy,
                      from.y + sf * steps[i].dx + cf * steps[i].dy, from.yaw + radians(steps[i].dthetaDegrees)});
  }
  return prints;
}

Pose2d standingPose(const Footprint& a, const Footprint& b, const PlannerParameters& p) {
  const double yaw = a.yaw + 0.5 * wrapAngle(b.yaw - a.yaw);
  return {0.5 * (a.x + b.x) - std::cos(yaw) * p.ankleForward, 0.5 * (a.y + b.y) - std::sin(yaw) * p.ankleForward,
          wrapAngle(yaw)};
}

std::string stepseqArguments(std::span<const Step> steps) {
  std::string text;
  char buffer[32];
  for (const Step& step : steps) {
    for (double value : {step.dx, step.dy, step.dthetaDegrees}) {
      if (value == 0) value = 0;  // no "-0"
      const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
      if (!text.empty()) text += ' ';
      text.append(buffer, error == std::errc() ? end : buffer);
    }
  }
  return text;
}

}  // namespace sot::planner
