// The registry of entity classes. A plugin registers its classes when it is loaded:
//
//   SOT_ENTITY_CLASS(FeatureGeneric, "FeatureGeneric");
//
// at namespace scope in the class's .cc file.
#pragma once

#include <sot/graph/entity.hh>

#include <memory>
#include <string>
#include <vector>

namespace sot::graph {

using EntityMaker = std::unique_ptr<Entity> (*)(const std::string& name);

struct ClassInfo {
  std::string name;
  EntityMaker make = nullptr;
  std::string plugin;  // canonical path of the plugin that registered it; empty if built in
};

class ClassRegistry {
 public:
  static ClassRegistry& instance();
  void add(const std::string& name, EntityMaker make);
  void remove(const std::string& name);
  // Copies, so a concurrent unload cannot invalidate them.
  bool find(const std::string& name, ClassInfo& out) const;
  std::vector<std::string> classNames() const;
  std::vector<std::string> classesOfPlugin(const std::string& plugin) const;

  // The plugin being loaded on this thread, so classes know where they come from.
  static void setLoadingPlugin(const std::string& plugin);
};

// A static object of this type registers a class for as long as its library is loaded.
class ClassRegistration {
 public:
  ClassRegistration(const char* name, EntityMaker make);
  ~ClassRegistration();
  ClassRegistration(const ClassRegistration&) = delete;
  ClassRegistration& operator=(const ClassRegistration&) = delete;

 private:
  std::string name_;
};

}  // namespace sot::graph

#define SOT_ENTITY_CLASS(Type, Name)                                                   \
  static const ::sot::graph::ClassRegistration sotClassRegistration_##Type {           \
    Name, [](const std::string& entityName) -> std::unique_ptr<::sot::graph::Entity> { \
      return std::make_unique<Type>(entityName);                                       \
    }                                                                                  \
  }
