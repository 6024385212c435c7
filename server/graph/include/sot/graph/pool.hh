// Pool: owns the entities of one engine and answers the `pool` entity's commands.
#pragma once

#include <sot/graph/entity.hh>

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sot::graph {

class Pool {
 public:
  explicit Pool(Engine& engine);
  ~Pool();
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  // Creates an entity of a registered class; throws (and adds nothing) on an unknown class,
  // a name already taken, an invalid name or a constructor that fails.
  Entity& create(const std::string& className, const std::string& name);
  // Adds an entity built in code (a device, the coshell), under the given class name.
  Entity& add(std::unique_ptr<Entity> entity, std::string className);
  // Destroys an entity: every input plugged into it is unplugged (a later read says why)
  // and every entity holding a reference to it drops it. Refused for the built-in entities and
  // for a pinned one.
  void destroy(const std::string& name);
  // Pins an entity that code outside the graph holds on to (the device a control loop drives,
  // the coshell a server serves): destroying it is refused with `holder` named, until unpin.
  void pin(const std::string& name, std::string holder);
  void unpin(const std::string& name);

  Entity* find(std::string_view name) const;
  // Throws "unknown entity 'x' — did you mean 'y'?".
  Entity& get(std::string_view name) const;
  // "entity.signal"
  SignalBase& signal(std::string_view path) const;
  std::vector<Entity*> entities() const;  // sorted by name
  std::vector<std::string> names() const;

  // The graph in Graphviz dot, in the style of the paper's Fig. 1.
  std::string graphviz() const;
  Engine& engine() const { return engine_; }

 private:
  Entity& insert(std::unique_ptr<Entity> entity, std::string className);
  Engine& engine_;
  std::map<std::string, std::unique_ptr<Entity>, std::less<>> entities_;
  std::map<std::string, std::string, std::less<>> pinned_;  // name -> who holds it
};

// Names of entities are identifiers: a letter or '_' then letters, digits, '_' or '-'.
bool isValidEntityName(std::string_view name);

}  // namespace sot::graph
