// The PathPlanner::Planner servant: IDL types in, sot_planner, IDL types out.
#pragma once

#include <sot/planner/footstep_planner.hh>

#include "PathPlanner.hh"

namespace sot::planner {

class PlannerServant final : public POA_PathPlanner::Planner {
 public:
  explicit PlannerServant(const PlannerParameters& parameters) : parameters_(parameters) {}

  PathPlanner::Plan* planToPose(const PathPlanner::Pose2D& start, const PathPlanner::Pose2D& goal,
                                PathPlanner::FirstFoot leading) override;
  PathPlanner::Plan* planToPerson(const PathPlanner::Pose2D& start, const PathPlanner::Pose2D& person,
                                  CORBA::Double distance, PathPlanner::FirstFoot leading) override;

 private:
  PlannerParameters parameters_;
};

}  // namespace sot::planner
