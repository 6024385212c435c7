#include <sot/core/tools/entity_time.hh>

#include <sot/graph/engine.hh>
#include <sot/graph/pool.hh>
#include <sot/graph/tick_profile.hh>

namespace sot::core {

EntityTime::EntityTime(const std::string& name) : graph::Entity(name) {
  microseconds.computeWith([this](double& out, graph::Time) {
    // By name each time: an entity destroyed since `watch` reads 0, never a dangling one.
    const graph::Entity* entity = watched_.empty() ? nullptr : engine().pool().find(watched_);
    out = entity ? engine().profile().lastMicroseconds(*entity) : 0.0;
  });
  addCommand(
      "watch", {{"ENTITY", graph::ArgKind::Text, true}}, "print, or choose, the entity whose time is read",
      [this](const graph::CommandArgs& args) {
        if (!args.has(0)) return watched_.empty() ? std::string("(none)\n") : watched_ + "\n";
        watch(args.text(0));
        return std::string();
      },
      graph::Effect::ReadsWithoutArgs);
}

void EntityTime::watch(const std::string& entity) {
  if (!engine().pool().find(entity)) throw graph::GraphError(name() + ".watch: no entity '" + entity + "'");
  watched_ = entity;
  microseconds.invalidate();
}

}  // namespace sot::core
