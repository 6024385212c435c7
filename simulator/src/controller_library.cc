#include <sot/simulator/controller_library.hh>

#include <dlfcn.h>

#include <stdexcept>

namespace sot::simulator {

ControllerLibrary::ControllerLibrary(const std::string& path) : path_(path) {
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw std::runtime_error("cannot load controller " + path + ": " + dlerror());
  factory_ = reinterpret_cast<CreateControllerFunction>(dlsym(handle_, kCreateControllerSymbol));
  if (!factory_) {
    const std::string error = dlerror();
    dlclose(handle_);
    throw std::runtime_error("controller " + path + " has no " + kCreateControllerSymbol + ": " + error);
  }
}

ControllerLibrary::~ControllerLibrary() { dlclose(handle_); }

std::unique_ptr<Controller> ControllerLibrary::create(RobotIo& io) const {
  std::unique_ptr<Controller> controller(factory_(io));
  if (!controller) throw std::runtime_error("controller " + path_ + ": the factory returned no controller");
  return controller;
}

}  // namespace sot::simulator
