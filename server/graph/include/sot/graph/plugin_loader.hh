// Loads entity plugins (shared libraries) by name from the plugin path.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace sot::graph {

class Pool;

class PluginLoader {
 public:
  PluginLoader();
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  // NAME (searched as NAME.so in the path) or a path to a .so. Returns the classes it provides.
  // Loading a plugin already loaded is not an error and returns its classes again.
  std::vector<std::string> load(const std::string& name);
  // Refuses, listing them, while entities of the plugin's classes live in `pool`.
  void unload(const std::string& name, const Pool& pool);
  bool isLoaded(const std::string& name) const;
  std::vector<std::string> loaded() const;

  // SOT_PLUGIN_PATH (':'-separated), then the build tree, then the install prefix.
  static std::vector<std::string> searchPath();

 private:
  struct Plugin {
    std::string path;
    void* handle;
  };
  std::string resolve(const std::string& name) const;
  std::map<std::string, Plugin> plugins_;  // by the name the user gave
};

}  // namespace sot::graph
