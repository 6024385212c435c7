#include "planner_servant.hh"

#include <iostream>

namespace sot::planner {
namespace {

Pose2d poseOf(const PathPlanner::Pose2D& p) { return {p.x, p.y, p.yaw}; }

std::optional<Foot> footOf(PathPlanner::FirstFoot f) {
  switch (f) {
    case PathPlanner::RIGHT: return Foot::Right;
    case PathPlanner::LEFT: return Foot::Left;
    default: return std::nullopt;
  }
}

PathPlanner::Plan* planTo(const Pose2d& start, const Pose2d& goal, PathPlanner::FirstFoot firstFoot,
                          const PlannerParameters& parameters) {
  std::vector<Step> steps;
  try {
    steps = planFootsteps(start, goal, footOf(firstFoot), parameters);
  } catch (const PlanningError& error) {
    std::cerr << "sot-planner: refused: " << error.what() << std::endl;
    throw PathPlanner::PlanningFailed(error.what());
  }
  auto* plan = new PathPlanner::Plan;
  plan->steps.length(static_cast<CORBA::ULong>(steps.size()));
  for (std::size_t i = 0; i < steps.size(); ++i) {
    plan->steps[static_cast<CORBA::ULong>(i)] = PathPlanner::Step{steps[i].dx, steps[i].dy, steps[i].dthetaDegrees};
  }
  plan->stepseq = CORBA::string_dup(stepseqArguments(steps).c_str());
  plan->goal = PathPlanner::Pose2D{goal.x, goal.y, goal.yaw};
  std::cout << "sot-planner: " << steps.size() << " steps to (" << goal.x << ", " << goal.y << ", " << goal.yaw
            << " rad)" << std::endl;
  return plan;
}

}  // namespace

PathPlanner::Plan* PlannerServant::planToPose(const PathPlanner::Pose2D& start, const PathPlanner::Pose2D& goal,
                                              PathPlanner::FirstFoot leading) {
  return planTo(poseOf(start), poseOf(goal), leading, parameters_);
}

PathPlanner::Plan* PlannerServant::planToPerson(const PathPlanner::Pose2D& start, const PathPlanner::Pose2D& person,
                                                CORBA::Double distance, PathPlanner::FirstFoot leading) {
  Pose2d goal;
  try {
    goal = poseInFrontOf(poseOf(person), distance);
  } catch (const PlanningError& error) {
    throw PathPlanner::PlanningFailed(error.what());
  }
  return planTo(poseOf(start), goal, leading, parameters_);
}

}  // namespace sot::planner
