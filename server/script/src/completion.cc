#include "builtins.hh"
#include "line_lexer.hh"

#include <sot/graph/factory.hh>
#include <sot/script/interpreter.hh>

#include <algorithm>
#include <filesystem>

namespace sot::script {
namespace {

namespace fs = std::filesystem;

enum class SignalKind { Any, Inputs };

void addSignals(const graph::Pool& pool, std::string_view word, SignalKind kind, std::vector<std::string>& out) {
  const std::size_t dot = word.find('.');
  if (dot == std::string_view::npos) {
    for (const std::string& name : pool.names()) out.push_back(name + ".");
    return;
  }
  const graph::Entity* entity = pool.find(word.substr(0, dot));
  if (!entity) return;
  for (const graph::SignalBase* s : entity->signals()) {
    if (kind == SignalKind::Any || s->isInput()) out.push_back(entity->name() + "." + s->name());
  }
}

void addCommands(const graph::Pool& pool, std::string_view word, std::vector<std::string>& out) {
  const std::size_t dot = word.find('.');
  if (dot == std::string_view::npos) {
    for (const std::string& name : pool.names()) out.push_back(name + ".");
    return;
  }
  const graph::Entity* entity = pool.find(word.substr(0, dot));
  if (!entity) return;
  for (const graph::Command& c : entity->commands()) out.push_back(entity->name() + "." + c.name);
}

void addFiles(std::string_view word, std::vector<std::string>& out) {
  const std::size_t slash = word.rfind('/');
  const std::string folder = slash == std::string_view::npos ? "" : std::string(word.substr(0, slash + 1));
  std::error_code ec;
  constexpr int kMaxEntries = 1000;
  int seen = 0;
  for (fs::directory_iterator it(folder.empty() ? "." : folder, ec), end; !ec && it != end && seen < kMaxEntries;
       it.increment(ec), ++seen) {
    const bool isFolder = it->is_directory(ec);
    out.push_back(folder + it->path().filename().string() + (isFolder ? "/" : ""));
  }
}

void addPlugins(std::vector<std::string>& out) {
  for (const std::string& dir : graph::PluginLoader::searchPath()) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().extension() == ".so") out.push_back(it->path().stem().string());
    }
  }
}

}  // namespace

std::vector<std::string> Interpreter::complete(std::string_view line) const {
  std::vector<std::string> before;
  std::size_t pos = 0;
  std::string_view current;
  while (pos < line.size()) {
    while (pos < line.size() && isBlank(line[pos])) ++pos;
    const std::size_t start = pos;
    while (pos < line.size() && !isBlank(line[pos])) ++pos;
    if (pos == line.size()) {
      current = line.substr(start);
    } else {
      before.emplace_back(line.substr(start, pos - start));
    }
  }
  const graph::Pool& pool = engine_.pool();
  std::vector<std::string> candidates;
  if (before.empty()) {
    candidates = builtins();
    addCommands(pool, current, candidates);
  } else if (const BuiltinInfo* b = findBuiltin(before[0])) {
    const std::string_view name = b->name;
    const std::size_t argument = before.size();
    if (argument == 1) {
      if (name == "loadPlugin") addPlugins(candidates);
      if (name == "unloadPlugin") candidates = engine_.plugins().loaded();
      if (name == "new") candidates = graph::ClassRegistry::instance().classNames();
      if (name == "destroy") {
        for (const graph::Entity* e : pool.entities()) {
          if (e->name() != "pool" && e->className() != "Engine") candidates.push_back(e->name());
        }
      }
      if (name == "plug" || name == "get" || name == "compute") addSignals(pool, current, SignalKind::Any, candidates);
      if (name == "unplug" || name == "set") addSignals(pool, current, SignalKind::Inputs, candidates);
      if (name == "run") addFiles(current, candidates);
      if (name == "help") {
        candidates = builtins();
        addCommands(pool, current, candidates);
      }
    } else if (argument == 2 && name == "plug") {
      addSignals(pool, current, SignalKind::Inputs, candidates);
    }
  } else if (before[0].find('.') != std::string::npos) {
    candidates = pool.names();
  }
  std::erase_if(candidates, [&](const std::string& c) { return !c.starts_with(current); });
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  return candidates;
}

}  // namespace sot::script
