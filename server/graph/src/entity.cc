#include <sot/graph/engine.hh>
#include <sot/graph/entity.hh>
#include <sot/graph/pool.hh>
#include <sot/graph/suggest.hh>
#include <sot/graph/tick_profile.hh>
#include <sot/graph/value_text.hh>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace sot::graph {

std::string Command::usage() const {
  std::string text = name;
  for (const ArgSpec& a : args) {
    const std::string word = a.kind == ArgKind::Rest ? a.name + "..." : a.name;
    text += a.optional || a.kind == ArgKind::Rest ? " [" + word + "]" : " " + word;
  }
  return text;
}

Entity::Entity(std::string name) : name_(std::move(name)) {
  addCommand(
      "help", {}, "list the commands and signals of this entity", [this](const CommandArgs&) { return helpText(); },
      Effect::Describes);
  addCommand(
      "signals", {}, "list the signals with their type and direction",
      [this](const CommandArgs&) { return signalsText(); }, Effect::Describes);
  addCommand(
      "print", {}, "print the current value of every signal", [this](const CommandArgs&) { return printText(); },
      Effect::Reads);
}

Entity::~Entity() {
  // Dynamic signals go first, while the entity's own members still exist.
  dynamicSignals_.clear();
}

void Entity::registerSignal(SignalBase* s) { signals_.push_back(s); }

void Entity::unregisterSignal(SignalBase* s) {
  signals_.erase(std::remove(signals_.begin(), signals_.end(), s), signals_.end());
}

SignalBase* Entity::findSignal(std::string_view name) const {
  for (SignalBase* s : signals_) {
    if (s->name() == name) return s;
  }
  return nullptr;
}

SignalBase& Entity::signal(std::string_view name) const {
  if (SignalBase* s = findSignal(name)) return *s;
  std::vector<std::string> names;
  for (const SignalBase* s : signals_) names.push_back(s->name());
  throw GraphError("unknown signal '" + std::string(name) + "' of entity '" + name_ + "' (" + className_ + ")" +
                   didYouMean(name, names));
}

const Command* Entity::findCommand(std::string_view name) const {
  for (const Command& c : commands_) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

void Entity::addCommand(std::string name, std::vector<ArgSpec> args, std::string help,
                        std::function<std::string(const CommandArgs&)> run, Effect effect) {
  commands_.erase(std::remove_if(commands_.begin(), commands_.end(), [&](const Command& c) { return c.name == name; }),
                  commands_.end());
  commands_.push_back(Command{std::move(name), std::move(args), std::move(help), std::move(run), effect});
}

std::string Entity::runCommand(std::string_view name, std::span<const std::string> args) {
  const Command* command = findCommand(name);
  if (!command) {
    std::vector<std::string> names;
    for (const Command& c : commands_) names.push_back(c.name);
    throw GraphError("unknown command '" + std::string(name) + "' of entity '" + name_ + "' (" + className_ + ")" +
                     didYouMean(name, names) + "; '" + name_ + ".help' lists them");
  }
  std::size_t required = 0;
  std::size_t most = 0;
  bool unbounded = false;
  for (const ArgSpec& a : command->args) {
    if (a.kind == ArgKind::Rest) {
      unbounded = true;
    } else {
      ++most;
      if (!a.optional) ++required;
    }
  }
  const std::string where = name_ + "." + command->name;
  if (args.size() < required || (!unbounded && args.size() > most)) {
    throw GraphError(where + ": expected " +
                     (unbounded          ? "at least "
                      : required == most ? ""
                                         : "from ") +
                     std::to_string(required) + (unbounded || required == most ? "" : " to " + std::to_string(most)) +
                     " argument" + (most == 1 && !unbounded ? "" : "s") + ", got " + std::to_string(args.size()) +
                     " (usage: " + command->usage() + ")");
  }
  if (inPool() && command->changesWith(args.size())) engine().checkMayChange(where);
  CommandArgs checked(*this, *command, args);
  for (std::size_t i = 0; i < args.size() && i < command->args.size(); ++i) {
    switch (command->args[i].kind) {
      case ArgKind::Number: checked.number(i); break;
      case ArgKind::Integer: checked.integer(i); break;
      case ArgKind::Entity: checked.entity(i); break;
      case ArgKind::Text:
      case ArgKind::Rest: break;
    }
  }
  return command->run(checked);
}

std::string Entity::helpText() const {
  std::string text = className_ + " '" + name_ + "':\n";
  for (const Command& c : commands_) text += "- " + c.usage() + ": " + c.help + "\n";
  return text;
}

std::string Entity::signalsText() const {
  std::string text;
  for (const SignalBase* s : signals_) {
    text += std::string(s->isInput() ? "in  " : "out ") + s->name() + " (" + std::string(typeName(s->type())) + ")";
    if (s->source()) text += " <- " + s->source()->path();
    if (!s->help().empty()) text += ": " + s->help();
    text += "\n";
  }
  return text;
}

std::string Entity::printText() {
  std::string text = className_ + " '" + name_ + "'\n";
  const Time now = inPool() ? engine().time() : 0;
  for (SignalBase* s : signals_) {
    text += "  " + s->name() + " = ";
    if (!s->hasValue()) {
      text += "(no value)\n";
      continue;
    }
    try {
      text += formatValue(s->read(now)) + "\n";
    } catch (const GraphError& e) {
      text += std::string("(error: ") + e.what() + ")\n";
    }
  }
  return text;
}

void Entity::onEntityDestroyed(Entity& dying) {
  for (SignalBase* s : signals_) {
    if (s->type() != SignalType::EntityRef || !s->isInput() || s->source()) continue;
    auto* ref = static_cast<Input<EntityRef>*>(s);
    if (ref->hasValue() && (*ref)(0).entity == &dying) {
      ref->set(EntityRef{});
    }
  }
}

Engine& Entity::engine() const {
  if (!pool_) throw GraphError("entity '" + name_ + "' is not in a pool yet");
  return pool_->engine();
}

void Entity::removeDynamicSignal(std::string_view name) {
  auto it = std::find_if(dynamicSignals_.begin(), dynamicSignals_.end(),
                         [&](const std::unique_ptr<SignalBase>& s) { return s->name() == name; });
  if (it == dynamicSignals_.end())
    throw GraphError("entity '" + name_ + "' has no signal '" + std::string(name) + "' to remove");
  dynamicSignals_.erase(it);
}

CommandArgs::CommandArgs(const Entity& owner, const Command& command, std::span<const std::string> words)
    : owner_(owner), command_(command), words_(words) {}

std::string CommandArgs::where() const { return owner_.name() + "." + command_.name; }

const std::string& CommandArgs::text(std::size_t i) const {
  if (i >= words_.size()) throw GraphError(where() + ": missing argument " + std::to_string(i + 1));
  return words_[i];
}

namespace {
std::string argLabel(const Command& c, std::size_t i) {
  std::string label = "argument " + std::to_string(i + 1);
  if (i < c.args.size()) label += " (" + c.args[i].name + ")";
  return label;
}
}  // namespace

double CommandArgs::number(std::size_t i) const { return parseNumber(text(i), where() + ": " + argLabel(command_, i)); }

long CommandArgs::integer(std::size_t i) const { return parseInteger(text(i), where() + ": " + argLabel(command_, i)); }

Entity& CommandArgs::entity(std::size_t i) const {
  const std::string& name = text(i);
  try {
    return owner_.engine().pool().get(name);
  } catch (const GraphError& e) {
    throw GraphError(where() + ": " + argLabel(command_, i) + ": " + e.what());
  }
}

std::span<const std::string> CommandArgs::rest(std::size_t from) const {
  if (from >= words_.size()) return {};
  return words_.subspan(from);
}

namespace {

// from_chars without its leniencies: a leading '+' is accepted, "+-5" and trailing junk are not.
template <typename T>
T parseDecimal(std::string_view word, std::string_view what, std::string_view kind, std::string_view range) {
  T value{};
  const char* begin = word.data();
  const char* end = word.data() + word.size();
  if (begin != end && *begin == '+') ++begin;
  const bool twoSigns = begin != word.data() && begin != end && *begin == '-';
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range && !twoSigns) {
    throw GraphError(std::string(what) + ": '" + std::string(word) + "' is out of " + std::string(range));
  }
  if (ec != std::errc() || ptr != end || word.empty() || twoSigns) {
    throw GraphError(std::string(what) + ": expected " + std::string(kind) + ", got '" + std::string(word) + "'");
  }
  return value;
}

}  // namespace

double parseNumber(std::string_view word, std::string_view what) {
  const double value = parseDecimal<double>(word, what, "a number", "the range of a double");
  if (!std::isfinite(value)) {
    throw GraphError(std::string(what) + ": expected a finite number, got '" + std::string(word) + "'");
  }
  return value;
}

long parseInteger(std::string_view word, std::string_view what) {
  return parseDecimal<long>(word, what, "a whole number", "range");
}

}  // namespace sot::graph
