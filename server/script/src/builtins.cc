#include "builtins.hh"

#include "shown_text.hh"

#include <sot/graph/suggest.hh>
#include <sot/graph/value_text.hh>

#include <limits>

namespace sot::script {
namespace {

constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();

// Words that can be echoed and looked up as they are; anything else is reported shortened.
bool isPlainWord(std::string_view word, std::size_t longest = 128) {
  if (word.empty() || word.size() > longest) return false;
  for (char c : word) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) return false;
  }
  return true;
}

std::string quotedWord(std::string_view word) { return "'" + shownText(word) + "'"; }

std::string arityError(const BuiltinInfo& builtin, std::size_t count) {
  std::string expected = std::to_string(builtin.minArgs);
  if (builtin.maxArgs == kAny) {
    expected = "at least " + expected;
  } else if (builtin.maxArgs != builtin.minArgs) {
    expected += " or " + std::to_string(builtin.maxArgs);
  }
  return std::string(builtin.name) + ": expected " + expected + " argument" + (builtin.maxArgs == 1 ? "" : "s") +
         ", got " + std::to_string(count) + " (usage: " + std::string(builtin.usage) + ")";
}

std::vector<std::string> builtinNames() {
  std::vector<std::string> names;
  for (const BuiltinInfo& b : builtinTable()) names.emplace_back(b.name);
  return names;
}

}  // namespace

const std::vector<BuiltinInfo>& builtinTable() {
  static const std::vector<BuiltinInfo> table{
      {"loadPlugin", "loadPlugin NAME", "load the entity classes of a plugin (NAME.so in the plugin path, or a path)",
       1, 1},
      {"unloadPlugin", "unloadPlugin NAME", "unload a plugin; refused while entities of its classes exist", 1, 1},
      {"new", "new CLASS NAME", "create an entity", 2, 2},
      {"destroy", "destroy NAME", "destroy an entity; inputs plugged into it are unplugged", 1, 1},
      {"plug", "plug A.out B.in", "connect the signal A.out to the input B.in (same type)", 2, 2},
      {"unplug", "unplug B.in", "disconnect an input", 1, 1},
      {"set", "set E.sig VALUE", "make an input hold a constant (the rest of the line, in the literal syntax)", 2,
       kAny},
      {"get", "get E.sig", "print the current value of a signal, in the literal syntax", 1, 1},
      {"compute", "compute E.sig [T]", "force the evaluation of a signal at tick T (default: now)", 1, 2},
      {"run", "run FILE", "run a script (a relative FILE is found beside the including script)", 1, 1},
      {"help", "help [CMD]", "list the commands, or explain one (a builtin, an entity, ENTITY.COMMAND)", 0, 1},
  };
  return table;
}

const BuiltinInfo* findBuiltin(std::string_view name) {
  for (const BuiltinInfo& b : builtinTable()) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

LineExecutor::LineExecutor(graph::Engine& engine, RunFile runFile) : engine_(engine), runFile_(std::move(runFile)) {}

void LineExecutor::execute(const LexedLine& line, const std::filesystem::path& folder, std::string& out) {
  if (line.words.empty()) return;
  const std::string& first = line.words[0].text;
  if (const BuiltinInfo* builtin = findBuiltin(first)) {
    runBuiltin(*builtin, line, folder, out);
    return;
  }
  if (first.find('.') != std::string::npos) {
    runEntityCommand(line, out);
    return;
  }
  if (!isPlainWord(first))
    throw graph::GraphError("unknown command " + quotedWord(first) + " ('help' lists the commands)");
  if (engine_.pool().find(first)) {
    throw graph::GraphError("'" + first + "' is an entity, not a command: write " + first + ".COMMAND ('" + first +
                            ".help' lists them)");
  }
  throw graph::GraphError("unknown command '" + first + "'" + graph::didYouMean(first, builtinNames()) +
                          " ('help' lists the commands)");
}

graph::Entity& LineExecutor::entityNamed(const std::string& word) const {
  if (!isPlainWord(word)) throw graph::GraphError("unknown entity " + quotedWord(word));
  return engine_.pool().get(word);
}

graph::SignalBase& LineExecutor::signalNamed(const std::string& word) const {
  const std::size_t dot = word.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == word.size()) {
    throw graph::GraphError(quotedWord(word) + " is not a signal: expected ENTITY.SIGNAL");
  }
  graph::Entity& entity = entityNamed(word.substr(0, dot));
  const std::string signal = word.substr(dot + 1);
  if (!isPlainWord(signal)) {
    throw graph::GraphError("unknown signal " + quotedWord(signal) + " of entity '" + entity.name() + "'");
  }
  return entity.signal(signal);
}

void LineExecutor::runBuiltin(const BuiltinInfo& builtin, const LexedLine& line, const std::filesystem::path& folder,
                              std::string& out) {
  const std::vector<Word>& w = line.words;
  const std::size_t count = w.size() - 1;
  if (count < builtin.minArgs || count > builtin.maxArgs) throw graph::GraphError(arityError(builtin, count));
  const std::string_view name = builtin.name;
  if (name != "get" && name != "help") engine_.checkMayChange(name);
  graph::Pool& pool = engine_.pool();
  if (name == "loadPlugin" || name == "unloadPlugin") {
    constexpr std::size_t kLongestPath = 4096;
    if (!isPlainWord(w[1].text, kLongestPath)) {
      throw graph::GraphError(std::string(name) + ": no plugin " + quotedWord(w[1].text));
    }
    if (name == "loadPlugin") {
      engine_.checkPluginPath(w[1].text);
      engine_.plugins().load(w[1].text);
    } else {
      engine_.plugins().unload(w[1].text, pool);
    }
  } else if (name == "new") {
    if (!isPlainWord(w[1].text)) throw graph::GraphError("new: unknown entity class " + quotedWord(w[1].text));
    if (!graph::isValidEntityName(w[2].text)) {
      throw graph::GraphError("new: invalid entity name " + quotedWord(w[2].text) +
                              ": use a letter or '_' then letters, digits, '_' or '-'");
    }
    pool.create(w[1].text, w[2].text);
  } else if (name == "destroy") {
    pool.destroy(entityNamed(w[1].text).name());
  } else if (name == "plug") {
    graph::SignalBase& source = signalNamed(w[1].text);
    graph::SignalBase& target = signalNamed(w[2].text);
    target.plug(source);
  } else if (name == "unplug") {
    signalNamed(w[1].text).unplug();
  } else if (name == "set") {
    graph::SignalBase& target = signalNamed(w[1].text);
    if (!target.isInput()) {
      throw graph::GraphError("set: " + target.path() +
                              " is an output signal: it cannot be set (set an input instead)");
    }
    const std::string_view text = line.restAfter(1);
    graph::Value value;
    try {
      value = graph::parseValue(target.type(), text, &pool);
    } catch (const graph::GraphError& e) {
      throw graph::GraphError("set " + target.path() + ": " + e.what());
    }
    target.assign(value);
  } else if (name == "get") {
    graph::SignalBase& signal = signalNamed(w[1].text);
    out += graph::formatValue(signal.read(engine_.time())) + "\n";
  } else if (name == "compute") {
    graph::SignalBase& signal = signalNamed(w[1].text);
    graph::Time t = engine_.time();
    if (count == 2) {
      try {
        t = graph::parseInteger(w[2].text, "");
      } catch (const graph::GraphError&) {
        throw graph::GraphError("compute: T must be a tick (a whole number), got " + quotedWord(w[2].text));
      }
    }
    signal.recompute(t);
  } else if (name == "run") {
    const std::filesystem::path file(w[1].text);
    if (w[1].text.empty()) throw graph::GraphError("run: empty file name");
    const bool relative = file.is_relative() && !folder.empty();
    const std::filesystem::path path = relative ? (folder / file).lexically_normal() : file;
    engine_.checkRead(path.string(), "run");
    runFile_(path, relative ? path.string() : w[1].text, out);
  } else if (name == "help") {
    out += help(w);
  }
}

std::string LineExecutor::help(const std::vector<Word>& words) const {
  if (words.size() == 1) {
    std::string text = "Commands:\n";
    for (const BuiltinInfo& b : builtinTable()) text += "- " + std::string(b.usage) + ": " + std::string(b.help) + "\n";
    text +=
        "- ENTITY.COMMAND ARGS...: a command of an entity ('pool.list' lists the entities, "
        "'ENTITY.help' their commands)\n";
    return text;
  }
  const std::string& topic = words[1].text;
  if (const BuiltinInfo* b = findBuiltin(topic)) {
    return "usage: " + std::string(b->usage) + "\n" + std::string(b->help) + "\n";
  }
  const std::size_t dot = topic.find('.');
  if (dot != std::string::npos) {
    graph::Entity& entity = entityNamed(topic.substr(0, dot));
    const std::string command = topic.substr(dot + 1);
    if (const graph::Command* c = entity.findCommand(command)) {
      return "usage: " + entity.name() + "." + c->usage() + "\n" + c->help + "\n";
    }
    if (const graph::SignalBase* s = entity.findSignal(command)) {
      return std::string(s->isInput() ? "input" : "output") + " signal " + s->path() + " (" +
             std::string(graph::typeName(s->type())) + "): " + s->help() + "\n";
    }
    std::vector<std::string> names;
    for (const graph::Command& c : entity.commands()) names.push_back(c.name);
    for (const graph::SignalBase* s : entity.signals()) names.push_back(s->name());
    throw graph::GraphError("help: entity '" + entity.name() + "' has no command or signal " + quotedWord(command) +
                            (isPlainWord(command) ? graph::didYouMean(command, names) : ""));
  }
  if (isPlainWord(topic)) {
    if (graph::Entity* entity = engine_.pool().find(topic)) return entity->helpText();
    std::vector<std::string> names = builtinNames();
    for (const std::string& n : engine_.pool().names()) names.push_back(n);
    throw graph::GraphError("help: no command or entity '" + topic + "'" + graph::didYouMean(topic, names));
  }
  throw graph::GraphError("help: no command or entity " + quotedWord(topic));
}

void LineExecutor::runEntityCommand(const LexedLine& line, std::string& out) {
  const std::string& first = line.words[0].text;
  const std::size_t dot = first.find('.');
  graph::Entity& entity = entityNamed(first.substr(0, dot));
  const std::string command = first.substr(dot + 1);
  if (!isPlainWord(command)) {
    throw graph::GraphError("unknown command " + quotedWord(command) + " of entity '" + entity.name() + "' ('" +
                            entity.name() + ".help' lists them)");
  }
  std::vector<std::string> args;
  for (std::size_t i = 1; i < line.words.size(); ++i) args.push_back(line.words[i].text);
  const std::string printed = entity.runCommand(command, args);
  out += printed;
  if (!printed.empty() && printed.back() != '\n') out += '\n';
}

}  // namespace sot::script
