// Entity: a named node of the graph with signals and string commands.
#pragma once

#include <sot/graph/signal.hh>

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sot::graph {

class Engine;
class Pool;
class CommandArgs;
class TickProfile;
struct EntityTiming;

// What an argument of an entity command must be; checked before the command runs.
enum class ArgKind {
  Text,     // any word
  Number,   // a finite double
  Integer,  // a whole number
  Entity,   // the name of an existing entity
  Rest,     // zero or more words (last argument only)
};

struct ArgSpec {
  std::string name;  // shown in the usage line, e.g. "TASK"
  ArgKind kind = ArgKind::Text;
  bool optional = false;
};

// Whether a command may change the graph or the robot: an observer client runs only those that
// do not (Engine::checkMayChange).
enum class Effect {
  Changes,
  Reads,             // never changes anything (print, display)
  ReadsWithoutArgs,  // a getter without arguments, a setter with them (engine.dt)
  // Reads what commands made of the graph, never a value of a tick, and the same for every caller
  // (help, pool.list, E.signals, pool.graph): a coshell may answer it again from the first answer
  // until a command may have changed the graph (Engine::structureChanges).
  Describes,
};

struct Command {
  std::string name;
  std::vector<ArgSpec> args;
  std::string help;  // one line
  std::function<std::string(const CommandArgs&)> run;
  Effect effect = Effect::Changes;
  std::string usage() const;
  bool changesWith(std::size_t argumentCount) const {
    return effect == Effect::Changes || (effect == Effect::ReadsWithoutArgs && argumentCount > 0);
  }
};

class Entity {
 public:
  // What kind of node an entity is, as its plugin declares it; the engine knows no kinds. The pool
  // lists by name (`listFeature` is category "feature", `listTask` "task", as sot-core's pool) and
  // draws the graph in the colour (a Graphviz colour name). Plain entities have neither.
  struct Category {
    std::string_view name;
    std::string_view colour;
  };
  // Entities that take no part in ticks return this from tickPriority().
  static constexpr int kNoTick = -1;

  explicit Entity(std::string name);
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  virtual ~Entity();

  const std::string& name() const { return name_; }
  // The class name it was created with ("FeatureGeneric"); set by the factory or the pool.
  const std::string& className() const { return className_; }
  virtual Category category() const { return {}; }

  const std::vector<SignalBase*>& signals() const { return signals_; }
  SignalBase* findSignal(std::string_view name) const;
  // Throws "unknown signal 'x' of entity 'e' — did you mean 'y'?".
  SignalBase& signal(std::string_view name) const;

  const std::vector<Command>& commands() const { return commands_; }
  const Command* findCommand(std::string_view name) const;
  // Checks the arguments against the command's declaration, then runs it.
  std::string runCommand(std::string_view name, std::span<const std::string> args);

  virtual std::string helpText() const;
  std::string signalsText() const;
  // `print`: class, name and each signal's current value or state.
  virtual std::string printText();

  // Tasks held in priority order (the SOT), drawn as a cluster by writegraph.
  virtual std::vector<const Entity*> stackedTasks() const { return {}; }
  // Entities this one uses without a signal plug (a task's features), drawn as edges.
  virtual std::vector<const Entity*> usedEntities() const { return {}; }
  // Another entity is being destroyed: drop every reference to it. The base clears
  // entity-reference inputs that point at it.
  virtual void onEntityDestroyed(Entity& dying);

  // Entities that act every tick (devices, tracers) return an order >= 0; lower runs first.
  virtual int tickPriority() const { return kNoTick; }
  virtual void onTick(Time) {}

  // The engine whose pool holds this entity; an error before it is added to a pool.
  Engine& engine() const;
  bool inPool() const { return pool_ != nullptr; }
  // Where its signals' computations are chained: its engine's, nullptr in no pool.
  EvaluationContext* evaluationContext() const { return evaluation_; }

 protected:
  void addCommand(std::string name, std::vector<ArgSpec> args, std::string help,
                  std::function<std::string(const CommandArgs&)> run, Effect effect = Effect::Changes);
  // Signals created at run time (operational points, coshell signals), owned by the entity.
  template <class S> S& addDynamicSignal(std::unique_ptr<S> signal) {
    S& ref = *signal;
    dynamicSignals_.push_back(std::move(signal));
    return ref;
  }
  // Destroys a signal made by addDynamicSignal; inputs plugged to it are unplugged.
  void removeDynamicSignal(std::string_view name);
  // Called once the entity is in a pool (engine() is valid from then on).
  virtual void onAddedToPool() {}

 private:
  friend class SignalBase;
  friend class Pool;
  friend class TickProfile;
  void registerSignal(SignalBase* s);
  void unregisterSignal(SignalBase* s);

  std::string name_;
  std::string className_;
  Pool* pool_ = nullptr;
  EvaluationContext* evaluation_ = nullptr;
  std::vector<SignalBase*> signals_;
  std::vector<std::unique_ptr<SignalBase>> dynamicSignals_;
  std::vector<Command> commands_;
  std::unique_ptr<EntityTiming> timing_;  // while the engine profiles its ticks (TickProfile)
};

// The checked arguments of a command, with typed accessors.
class CommandArgs {
 public:
  CommandArgs(const Entity& owner, const Command& command, std::span<const std::string> words);
  std::size_t size() const { return words_.size(); }
  bool has(std::size_t i) const { return i < words_.size(); }
  const std::string& text(std::size_t i) const;
  double number(std::size_t i) const;
  long integer(std::size_t i) const;
  Entity& entity(std::size_t i) const;
  std::span<const std::string> rest(std::size_t from) const;
  // "entity.command" for error messages.
  std::string where() const;

 private:
  const Entity& owner_;
  const Command& command_;
  std::span<const std::string> words_;
};

// Strict conversions shared by commands and literals: the whole word must be a finite number.
double parseNumber(std::string_view word, std::string_view what);
long parseInteger(std::string_view word, std::string_view what);

}  // namespace sot::graph
