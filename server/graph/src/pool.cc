#include <sot/graph/engine.hh>
#include <sot/graph/factory.hh>
#include <sot/graph/pool.hh>
#include <sot/graph/suggest.hh>
#include <sot/graph/tick_profile.hh>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>

namespace sot::graph {
namespace {

// Writes `text` to `path`, which must be a regular file or not exist yet. It runs between two
// ticks, so it must not wait: a FIFO (which would wait for a reader, or for one to read) or a
// device is refused, and opening never blocks.
void writeRegularFile(const std::string& path, const std::string& text, const std::string& command) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0644);
  if (fd < 0) throw GraphError(command + ": cannot write '" + path + "': " + std::strerror(errno));
  struct stat status {};
  const bool regular = ::fstat(fd, &status) == 0 && S_ISREG(status.st_mode);
  bool written = regular && ::ftruncate(fd, 0) == 0;
  for (std::size_t done = 0; written && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    written = n > 0;
    if (written) done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (!regular) throw GraphError(command + ": '" + path + "' is not a regular file");
  if (!written) throw GraphError(command + ": writing '" + path + "' failed");
}

// The `pool` entity of the paper: the factory's face in scripts.
class PoolEntity final : public Entity {
 public:
  explicit PoolEntity(Pool& pool) : Entity("pool") {
    addCommand(
        "list", {}, "list every entity with its class",
        [&pool](const CommandArgs&) {
          std::string text;
          for (const Entity* e : pool.entities()) text += e->name() + " (" + e->className() + ")\n";
          return text;
        },
        Effect::Describes);
    addCommand(
        "listFeature", {}, "list the features", [&pool](const CommandArgs&) { return listOf(pool, "feature"); },
        Effect::Describes);
    addCommand(
        "listTask", {}, "list the tasks", [&pool](const CommandArgs&) { return listOf(pool, "task"); },
        Effect::Describes);
    addCommand(
        "listClasses", {}, "list the entity classes that can be created",
        [](const CommandArgs&) {
          std::string text;
          for (const std::string& c : ClassRegistry::instance().classNames()) text += c + "\n";
          return text;
        },
        Effect::Reads);
    addCommand(
        "graph", {}, "the graph as Graphviz dot", [&pool](const CommandArgs&) { return pool.graphviz(); },
        Effect::Describes);
    addCommand("writegraph", {{"FILE", ArgKind::Text}}, "write the graph as Graphviz dot to FILE",
               [&pool](const CommandArgs& args) {
                 pool.engine().checkWrite(args.text(0), "pool.writegraph");
                 writeRegularFile(args.text(0), pool.graphviz(), "pool.writegraph");
                 return std::string();
               });
  }

  // The paper's `pool.help`: "Pool:" then the commands.
  std::string helpText() const override {
    std::string text = "Pool:\n";
    for (int generic = 0; generic < 2; ++generic) {
      for (const Command& c : commands()) {
        const bool isGeneric = c.name == "help" || c.name == "signals" || c.name == "print";
        if (isGeneric == (generic == 1)) text += "- " + c.usage() + ": " + c.help + "\n";
      }
    }
    return text;
  }

 private:
  static std::string listOf(const Pool& pool, std::string_view category) {
    std::string text;
    for (const Entity* e : pool.entities()) {
      if (e->category().name == category) text += e->name() + "\n";
    }
    return text;
  }
};

std::string dotEscaped(const std::string& s) {
  std::string escaped;
  for (char c : s) {
    if (c == '"' || c == '\\') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

std::string dotId(const std::string& s) { return "\"" + dotEscaped(s) + "\""; }

}  // namespace

bool isValidEntityName(std::string_view name) {
  if (name.empty() || name.size() > 128) return false;
  if (!std::isalpha(static_cast<unsigned char>(name[0])) && name[0] != '_') return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  }
  return true;
}

Pool::Pool(Engine& engine) : engine_(engine) { insert(std::make_unique<PoolEntity>(*this), "Pool"); }

namespace {
bool isBuiltIn(const Entity& e) { return e.name() == "pool" || e.className() == "Engine"; }
}  // namespace

Pool::~Pool() {
  // User entities first, each telling the others of its end, then the built-in ones.
  pinned_.clear();
  for (const std::string& name : names()) {
    Entity* e = find(name);
    if (e && !isBuiltIn(*e)) destroy(name);
  }
  entities_.clear();
}

Entity& Pool::create(const std::string& className, const std::string& name) {
  ClassInfo info;
  if (!ClassRegistry::instance().find(className, info)) {
    const std::vector<std::string> classes = ClassRegistry::instance().classNames();
    throw GraphError(
        "unknown entity class '" + className + "'" + didYouMean(className, classes) +
        (classes.empty() ? " (no plugin is loaded: loadPlugin NAME)" : " ('pool.listClasses' lists them)"));
  }
  if (!isValidEntityName(name)) {
    throw GraphError("invalid entity name '" + name + "': use a letter or '_' then letters, digits, '_' or '-'");
  }
  if (find(name)) throw GraphError("an entity named '" + name + "' already exists (" + find(name)->className() + ")");
  return insert(info.make(name), className);
}

Entity& Pool::add(std::unique_ptr<Entity> entity, std::string className) {
  if (!isValidEntityName(entity->name())) throw GraphError("invalid entity name '" + entity->name() + "'");
  if (find(entity->name())) throw GraphError("an entity named '" + entity->name() + "' already exists");
  return insert(std::move(entity), std::move(className));
}

Entity& Pool::insert(std::unique_ptr<Entity> entity, std::string className) {
  Entity& ref = *entity;
  ref.className_ = std::move(className);
  ref.pool_ = this;
  ref.evaluation_ = engine_.evaluation_.get();
  for (SignalBase* signal : ref.signals_) signal->context_ = ref.evaluation_;
  ++ref.evaluation_->structure;
  entities_.emplace(ref.name(), std::move(entity));
  try {
    ref.onAddedToPool();
    if (ref.tickPriority() != Entity::kNoTick) engine_.addTicking(&ref);
    if (engine_.profile_->on()) engine_.profile_->track(ref, entities_.size());
  } catch (...) {
    entities_.erase(ref.name());
    throw;
  }
  return ref;
}

void Pool::destroy(const std::string& name) {
  auto it = entities_.find(name);
  if (it == entities_.end()) get(name);
  if (isBuiltIn(*it->second)) {
    throw GraphError("entity '" + name + "' is built in and cannot be destroyed");
  }
  if (auto pin = pinned_.find(name); pin != pinned_.end()) {
    throw GraphError("entity '" + name + "' cannot be destroyed: " + pin->second + " uses it");
  }
  Entity& dying = *it->second;
  for (auto& [other, entity] : entities_) {
    if (entity.get() != &dying) entity->onEntityDestroyed(dying);
  }
  engine_.removeTicking(&dying);
  std::unique_ptr<Entity> owned = std::move(it->second);
  entities_.erase(it);
  owned.reset();
}

void Pool::pin(const std::string& name, std::string holder) {
  get(name);
  pinned_[name] = std::move(holder);
}

void Pool::unpin(const std::string& name) { pinned_.erase(name); }

Entity* Pool::find(std::string_view name) const {
  auto it = entities_.find(name);
  return it == entities_.end() ? nullptr : it->second.get();
}

Entity& Pool::get(std::string_view name) const {
  if (Entity* e = find(name)) return *e;
  throw GraphError("unknown entity '" + std::string(name) + "'" + didYouMean(name, names()));
}

SignalBase& Pool::signal(std::string_view path) const {
  const std::size_t dot = path.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == path.size()) {
    throw GraphError("'" + std::string(path) + "' is not a signal: expected ENTITY.SIGNAL");
  }
  return get(path.substr(0, dot)).signal(path.substr(dot + 1));
}

std::vector<Entity*> Pool::entities() const {
  std::vector<Entity*> list;
  for (const auto& [name, entity] : entities_) list.push_back(entity.get());
  return list;
}

std::vector<std::string> Pool::names() const {
  std::vector<std::string> list;
  for (const auto& [name, entity] : entities_) list.push_back(name);
  return list;
}

std::string Pool::graphviz() const {
  std::string dot =
      "digraph sot {\n  rankdir=LR;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n"
      "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  const std::vector<Entity*> all = entities();
  for (const Entity* e : all) {
    if (isBuiltIn(*e)) continue;
    const std::string_view declared = e->category().colour;
    const std::string color = declared.empty() ? "black" : dotId(std::string(declared));
    dot += "  " + dotId(e->name()) + " [label=\"" + dotEscaped(e->name()) + "\\n" + dotEscaped(e->className()) +
           "\", color=" + color + "];\n";
  }
  for (const Entity* e : all) {
    const std::vector<const Entity*> stack = e->stackedTasks();
    if (stack.empty()) continue;
    dot += "  subgraph " + dotId("cluster_" + e->name()) + " {\n    label=" + dotId(e->name()) + ";\n    color=blue;\n";
    for (const Entity* task : stack) dot += "    " + dotId(task->name()) + ";\n";
    for (std::size_t i = 1; i < stack.size(); ++i) {
      dot += "    " + dotId(stack[i - 1]->name()) + " -> " + dotId(stack[i]->name()) +
             " [color=red, style=bold, label=\"priority\"];\n";
    }
    dot += "  }\n";
    for (const Entity* task : stack) {
      dot += "  " + dotId(task->name()) + " -> " + dotId(e->name()) + " [style=dotted, color=blue];\n";
    }
  }
  for (const Entity* e : all) {
    for (const SignalBase* s : e->signals()) {
      const SignalBase* src = s->source();
      if (src) {
        dot += "  " + dotId(src->owner().name()) + " -> " + dotId(e->name()) +
               " [label=" + dotId(src->name() + " -> " + s->name()) + "];\n";
      }
      if (s->type() == SignalType::EntityRef && s->isInput() && !src && s->hasValue()) {
        auto* ref = static_cast<Input<EntityRef>*>(const_cast<SignalBase*>(s));
        if (const Entity* target = (*ref)(0).entity) {
          dot += "  " + dotId(e->name()) + " -> " + dotId(target->name()) + " [label=" + dotId(s->name()) +
                 ", style=dashed, color=gray40];\n";
        }
      }
    }
    for (const Entity* used : e->usedEntities()) {
      dot += "  " + dotId(used->name()) + " -> " + dotId(e->name()) + " [color=darkgreen];\n";
    }
  }
  return dot + "}\n";
}

}  // namespace sot::graph
