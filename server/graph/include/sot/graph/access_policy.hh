// What the clients of a controller may touch on its host: the files their commands read and
// write, and the plugins they load. The process's own scripts (its command line, sot-shell) are
// not bound by it; commands that came through the coshell are (Engine::CallerScope).
//
//   AccessPolicy policy = AccessPolicy::clientDefaults(std::filesystem::current_path());
//   policy.allowWrite("/var/log/sot");
//   engine.setAccessPolicy(std::move(policy));
//
// A path is checked as the process would open it: made absolute against the working directory,
// its symbolic links resolved, then it must lie inside one of the allowed directories. A plugin
// named without a '/' comes from the plugin search path and is always allowed; one given by its
// path only from a directory allowed for plugins.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sot::graph {

class AccessPolicy {
 public:
  // Reads under `workingDirectory`, writes under its out/, plugins by name only.
  static AccessPolicy clientDefaults(const std::filesystem::path& workingDirectory);

  void allowRead(const std::filesystem::path& directory);
  void allowWrite(const std::filesystem::path& directory);
  void allowPluginPath(const std::filesystem::path& directory);

  // Each throws GraphError "COMMAND: 'PATH' is outside the directories a client may read (...)".
  void checkRead(const std::string& path, std::string_view command) const;
  void checkWrite(const std::string& path, std::string_view command) const;
  void checkPluginPath(const std::string& path) const;

  // What `coshell.policy` prints: one line per kind of access, the directories listed.
  std::string describe() const;

 private:
  std::vector<std::filesystem::path> reads_;
  std::vector<std::filesystem::path> writes_;
  std::vector<std::filesystem::path> pluginPaths_;
};

}  // namespace sot::graph
