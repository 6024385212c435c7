// The planner's object reference, which STARTING finds and PLANNING asks (PathPlanner.idl), and how
// PLANNING finds it again in the naming service when the planner went away (restarted).
#pragma once

#include <sot/decision/context.hh>

#include <sot/coshell/naming.hh>
#include <sot/coshell/orb.hh>

#include "PathPlanner.hh"

#include <chrono>
#include <optional>

namespace sot::decision {

struct PlannerReference {
  CORBA::ORB_var orb;
  PathPlanner::Planner_var planner;  // nil while it is looked for again
  // Set once the planner went away: when PLANNING stops looking for it.
  std::optional<std::chrono::steady_clock::time_point> lookUntil;
};

// The planner bound as options.plannerPath. Throws coshell::CorbaError when the naming service or
// the name is not there, Failure when the object bound is not a planner.
inline PathPlanner::Planner_var findPlanner(CORBA::ORB_ptr orb, const Context& context) {
  CosNaming::NamingContext_var root = coshell::namingRoot(orb, context.options.namingService);
  CORBA::Object_var object = coshell::resolveName(root, context.options.plannerPath);
  PathPlanner::Planner_var planner;
  try {
    planner = PathPlanner::Planner::_narrow(object);
  } catch (const CORBA::Exception& error) {
    throw coshell::CorbaError("'" + context.plannerName + "' does not answer: " + coshell::describe(error));
  }
  if (CORBA::is_nil(planner)) {
    throw Failure("'" + context.plannerName + "' in the naming service is not a PathPlanner::Planner");
  }
  return planner;
}

}  // namespace sot::decision
