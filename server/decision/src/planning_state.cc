#include <sot/decision/context.hh>
#include <sot/decision/planning_state.hh>
#include <sot/decision/step_sequence.hh>

#include "planner_reference.hh"
#include "text.hh"

#include <sot/coshell/orb.hh>

#include <cmath>
#include <numbers>

namespace sot::decision {
namespace {

PathPlanner::FirstFoot idlFoot(FirstFoot f) {
  switch (f) {
    case FirstFoot::Right: return PathPlanner::RIGHT;
    case FirstFoot::Left: return PathPlanner::LEFT;
    case FirstFoot::Auto: break;
  }
  return PathPlanner::AUTO;
}

PathPlanner::Pose2D idlPose(const PlanarPose& pose) { return {pose.x, pose.y, pose.yaw}; }

// The planner's process is gone (restarting, say): a planner bound under its name later is asked.
bool plannerAway(const CORBA::SystemException& error) {
  return CORBA::TRANSIENT::_downcast(&error) || CORBA::OBJECT_NOT_EXIST::_downcast(&error) ||
         CORBA::COMM_FAILURE::_downcast(&error);
}

std::vector<PlannedStep> plannedSteps(const PathPlanner::StepSequence& steps) {
  std::vector<PlannedStep> out;
  out.reserve(steps.length());
  for (CORBA::ULong i = 0; i < steps.length(); ++i) out.push_back({steps[i].dx, steps[i].dy, steps[i].dtheta});
  return out;
}

}  // namespace

// Where the robot started and where it stands differ by more than this when it has walked.
constexpr double kMovedBound = 0.05;     // m
constexpr double kTurnedBound = 0.0873;  // rad (5°)

std::optional<Finished> PlanningState::send(Context& context) {
  const std::string& pg = context.options.patternGenerator;
  try {
    context.command(pg + ".parsecmd :stepseq " + stepseq_);
  } catch (const FateUnknown& error) {
    // Checked at the next step, as long as the coshell is unreachable at most reconnectTimeout.
    fateUnknown_ = true;
    throw Unreachable(std::string(error.what()) + " (the steps may have arrived: the robot is checked first)");
  }
  sent_ = std::to_string(steps_) + " steps to " + context.goal + " sent to " + pg;
  return step(context);
}

bool PlanningState::arrived(Context& context) {
  const MachineOptions& options = context.options;
  const std::vector<double> walking = context.readVector(options.patternGenerator + ".inprocess");
  if (walking.size() == 1 && walking[0] != 0) return true;
  const std::vector<double> q = context.readVector(options.robotStateSignal);
  if (q.size() < 6) return false;
  const double turned = std::remainder(q[5] - context.robotStart.yaw, 2 * std::numbers::pi);
  return std::hypot(q[0] - context.robotStart.x, q[1] - context.robotStart.y) > kMovedBound ||
         std::abs(turned) > kTurnedBound;
}

std::optional<Finished> PlanningState::step(Context& context) {
  // Once sent, only the robot's clock is read (again, if the coshell could not be reached).
  if (sent_) {
    context.walkStart = context.robotTime();
    return Finished{Outcome::StepsSent, *sent_};
  }
  if (fateUnknown_) {
    const bool got = arrived(context);  // may throw Unreachable: then the flag stays
    fateUnknown_ = false;
    if (!got) return send(context);
    sent_ = std::to_string(steps_) + " steps to " + context.goal + " had reached " + context.options.patternGenerator +
            " before the connection failed";
    return step(context);
  }
  const MachineOptions& options = context.options;
  PlannerReference& planner = *context.planner;
  PathPlanner::Plan_var plan;
  std::string away;
  try {
    if (CORBA::is_nil(planner.planner)) planner.planner = findPlanner(planner.orb, context);
    // Planning changes nothing in the planner: asking again one that may have had the request is harmless.
    plan = planner.planner->planToPerson(idlPose(context.robotStart), idlPose(context.person), options.distance,
                                         idlFoot(options.firstFoot));
  } catch (const PathPlanner::PlanningFailed& refused) {
    throw Failure("the planner refused: " + std::string(refused.message.in()));
  } catch (const coshell::CorbaError& error) {
    away = error.what();
  } catch (const CORBA::SystemException& error) {
    const std::string failed = "the planner " + context.plannerName + " failed: " + coshell::describe(error);
    if (!plannerAway(error)) throw Failure(failed);
    planner.planner = PathPlanner::Planner::_nil();
    away = failed;
  } catch (const CORBA::Exception& error) {
    throw Failure("the planner " + context.plannerName + " failed: " + coshell::describe(error));
  }
  if (!away.empty()) {
    const auto now = std::chrono::steady_clock::now();
    if (!planner.lookUntil) planner.lookUntil = now + options.connectTimeout;
    if (now >= *planner.lookUntil) throw Failure(away);
    context.record.setMessage("looking for the planner " + context.plannerName + " again: " + away);
    return std::nullopt;
  }
  context.goal = describePose(plan->goal.x, plan->goal.y, plan->goal.yaw);
  if (plan->steps.length() == 0) {
    context.robotTime();
    return Finished{Outcome::NoStepToMake, "already at " + context.goal + ": no step to make"};
  }
  // From the numbers, never from the planner's text: a line break there would be a second command.
  stepseq_ = stepseqArguments(plannedSteps(plan->steps), context.plannerName);
  steps_ = static_cast<int>(plan->steps.length()) - 1;
  context.record.setStepseq(stepseq_);
  return send(context);
}

}  // namespace sot::decision
