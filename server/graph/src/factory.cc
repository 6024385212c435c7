#include <sot/graph/factory.hh>

#include <map>
#include <mutex>

namespace sot::graph {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, ClassInfo> classes;
};

Registry& registry() {
  static Registry r;
  return r;
}

thread_local std::string loadingPlugin;

}  // namespace

ClassRegistry& ClassRegistry::instance() {
  static ClassRegistry r;
  return r;
}

void ClassRegistry::setLoadingPlugin(const std::string& plugin) { loadingPlugin = plugin; }

void ClassRegistry::add(const std::string& name, EntityMaker make) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  r.classes[name] = ClassInfo{name, make, loadingPlugin};
}

void ClassRegistry::remove(const std::string& name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  r.classes.erase(name);
}

bool ClassRegistry::find(const std::string& name, ClassInfo& out) const {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  auto it = r.classes.find(name);
  if (it == r.classes.end()) return false;
  out = it->second;
  return true;
}

std::vector<std::string> ClassRegistry::classNames() const {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [name, info] : r.classes) names.push_back(name);
  return names;
}

std::vector<std::string> ClassRegistry::classesOfPlugin(const std::string& plugin) const {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [name, info] : r.classes) {
    if (info.plugin == plugin) names.push_back(name);
  }
  return names;
}

ClassRegistration::ClassRegistration(const char* name, EntityMaker make) : name_(name) {
  ClassRegistry::instance().add(name_, make);
}

ClassRegistration::~ClassRegistration() { ClassRegistry::instance().remove(name_); }

}  // namespace sot::graph
