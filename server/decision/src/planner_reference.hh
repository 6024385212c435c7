// The planner's object reference, which STARTING finds and PLANNING asks (PathPlanner.idl).
#pragma once

#include "PathPlanner.hh"

namespace sot::decision {

struct PlannerReference {
  PathPlanner::Planner_var planner;
};

}  // namespace sot::decision
