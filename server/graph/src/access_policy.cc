#include <sot/graph/access_policy.hh>
#include <sot/graph/types.hh>

#include <algorithm>

namespace sot::graph {

namespace fs = std::filesystem;

namespace {

// The path the process would open, its links resolved (the part that does not exist yet is kept
// as written, normalised): a link inside an allowed directory leads where it points.
fs::path resolved(const fs::path& path) {
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  if (error) absolute = path;
  fs::path real = fs::weakly_canonical(absolute, error);
  return error ? absolute.lexically_normal() : real;
}

bool inside(const fs::path& path, const std::vector<fs::path>& directories) {
  return std::any_of(directories.begin(), directories.end(), [&](const fs::path& directory) {
    return std::mismatch(directory.begin(), directory.end(), path.begin(), path.end()).first == directory.end();
  });
}

std::string listed(const std::vector<fs::path>& directories) {
  if (directories.empty()) return "none";
  std::string text;
  for (const fs::path& directory : directories) text += (text.empty() ? "" : ", ") + directory.string();
  return text;
}

void check(const std::string& path, std::string_view command, const std::vector<fs::path>& directories,
           std::string_view access, std::string_view option) {
  if (inside(resolved(path), directories)) return;
  throw GraphError(std::string(command) + ": '" + path + "' is outside the directories a client may " +
                   std::string(access) + " (" + listed(directories) + "; 'coshell.policy' shows the policy, the " +
                   "server's " + std::string(option) + " adds a directory)");
}

}  // namespace

AccessPolicy AccessPolicy::clientDefaults(const fs::path& workingDirectory) {
  AccessPolicy policy;
  policy.allowRead(workingDirectory);
  policy.allowWrite(workingDirectory / "out");
  return policy;
}

void AccessPolicy::allowRead(const fs::path& directory) { reads_.push_back(resolved(directory)); }
void AccessPolicy::allowWrite(const fs::path& directory) { writes_.push_back(resolved(directory)); }
void AccessPolicy::allowPluginPath(const fs::path& directory) { pluginPaths_.push_back(resolved(directory)); }

void AccessPolicy::checkRead(const std::string& path, std::string_view command) const {
  check(path, command, reads_, "read", "--allow-read");
}

void AccessPolicy::checkWrite(const std::string& path, std::string_view command) const {
  check(path, command, writes_, "write", "--allow-write");
}

void AccessPolicy::checkPluginPath(const std::string& path) const {
  if (path.find('/') == std::string::npos) return;
  if (pluginPaths_.empty()) {
    throw GraphError("loadPlugin: a client loads plugins by name, from the plugin directories ('" + path +
                     "' is a path; the server's --allow-plugin-path DIR allows plugins from DIR)");
  }
  check(path, "loadPlugin", pluginPaths_, "load plugins from", "--allow-plugin-path");
}

std::string AccessPolicy::describe() const {
  return "read: " + listed(reads_) + "\nwrite: " + listed(writes_) + "\nplugins: by name from the plugin directories" +
         (pluginPaths_.empty() ? std::string() : "; by path from " + listed(pluginPaths_)) + "\n";
}

}  // namespace sot::graph
