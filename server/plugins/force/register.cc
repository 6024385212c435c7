// The entity classes of the sot-force plugin, registered when `loadPlugin sot-force` loads it.
#include <sot/force/pull_to_velocity.hh>
#include <sot/force/task_force.hh>

#include <sot/graph/factory.hh>

namespace sot::force {

SOT_ENTITY_CLASS(TaskForce, "TaskForce");
SOT_ENTITY_CLASS(PullToVelocity, "PullToVelocity");

}  // namespace sot::force
