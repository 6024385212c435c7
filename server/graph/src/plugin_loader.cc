#include <sot/graph/factory.hh>
#include <sot/graph/plugin_loader.hh>
#include <sot/graph/pool.hh>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace sot::graph {

namespace fs = std::filesystem;

PluginLoader::PluginLoader() = default;

PluginLoader::~PluginLoader() {
  for (auto& [name, plugin] : plugins_) dlclose(plugin.handle);
}

std::vector<std::string> PluginLoader::searchPath() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("SOT_PLUGIN_PATH")) {
    std::string_view rest(env);
    while (!rest.empty()) {
      const std::size_t colon = rest.find(':');
      const std::string_view dir = rest.substr(0, colon);
      if (!dir.empty()) dirs.emplace_back(dir);
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  dirs.emplace_back(SOT_BUILD_PLUGIN_DIR);
  dirs.emplace_back(SOT_INSTALL_PLUGIN_DIR);
  return dirs;
}

std::string PluginLoader::resolve(const std::string& name) const {
  if (name.find('/') != std::string::npos) {
    if (!fs::exists(name)) throw GraphError("loadPlugin: no file '" + name + "'");
    return fs::canonical(name).string();
  }
  std::string searched;
  for (const std::string& dir : searchPath()) {
    const fs::path candidate = fs::path(dir) / (name + ".so");
    std::error_code ec;
    if (fs::exists(candidate, ec)) return fs::canonical(candidate).string();
    searched += "\n  " + dir;
  }
  throw GraphError("loadPlugin: no plugin '" + name + "' (looked for " + name + ".so in:" + searched +
                   "\nset SOT_PLUGIN_PATH to add folders)");
}

std::vector<std::string> PluginLoader::load(const std::string& name) {
  if (auto it = plugins_.find(name); it != plugins_.end()) {
    return ClassRegistry::instance().classesOfPlugin(it->second.path);
  }
  const std::string path = resolve(name);
  ClassRegistry::setLoadingPlugin(path);
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  ClassRegistry::setLoadingPlugin("");
  if (!handle) throw GraphError("loadPlugin " + name + ": " + dlerror());
  plugins_.emplace(name, Plugin{path, handle});
  return ClassRegistry::instance().classesOfPlugin(path);
}

void PluginLoader::unload(const std::string& name, const Pool& pool) {
  auto it = plugins_.find(name);
  if (it == plugins_.end()) throw GraphError("unloadPlugin: plugin '" + name + "' is not loaded");
  const std::vector<std::string> classes = ClassRegistry::instance().classesOfPlugin(it->second.path);
  std::string live;
  for (const Entity* e : pool.entities()) {
    for (const std::string& c : classes) {
      if (e->className() == c) live += (live.empty() ? "" : ", ") + e->name() + " (" + c + ")";
    }
  }
  if (!live.empty()) {
    throw GraphError("unloadPlugin " + name + ": entities of its classes still exist: " + live +
                     "; destroy them first");
  }
  dlclose(it->second.handle);
  plugins_.erase(it);
}

bool PluginLoader::isLoaded(const std::string& name) const { return plugins_.count(name) != 0; }

std::vector<std::string> PluginLoader::loaded() const {
  std::vector<std::string> names;
  for (const auto& [name, plugin] : plugins_) names.push_back(name);
  return names;
}

}  // namespace sot::graph
