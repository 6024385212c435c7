// The entity classes of the sot-force plugin, registered when `loadPlugin sot-force` loads it.
#include <sot/force/task_force.hh>

#include <sot/graph/factory.hh>

namespace sot::force {

SOT_ENTITY_CLASS(TaskForce, "TaskForce");

}  // namespace sot::force
