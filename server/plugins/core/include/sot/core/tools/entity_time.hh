// EntityTime: another entity's self time, as engine.profile measures it, as a signal the tracer
// can record beside the robot's. `watch ENTITY` chooses it; `microseconds` is its time in the
// last tick the profile completed (the tick before the one being computed), 0 while
// `engine.profile` is off or when the entity is gone.
#pragma once

#include <sot/graph/entity.hh>

#include <string>

namespace sot::core {

class EntityTime : public graph::Entity {
 public:
  explicit EntityTime(const std::string& name);
  void watch(const std::string& entity);
  const std::string& watched() const { return watched_; }

  graph::Output<double> microseconds{this, "microseconds",
                                     "the watched entity's self time in the last profiled tick, us"};

 private:
  std::string watched_;
};

}  // namespace sot::core
