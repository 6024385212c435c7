#pragma once
// A controller plugin loaded from a shared library by path (see controller.hh).

#include <memory>
#include <string>

#include <sot/simulator/controller.hh>

namespace sot::simulator {

class ControllerLibrary {
 public:
  // Throws std::runtime_error with dlerror()'s text when the library or its factory is missing.
  explicit ControllerLibrary(const std::string& path);
  ~ControllerLibrary();
  ControllerLibrary(const ControllerLibrary&) = delete;
  ControllerLibrary& operator=(const ControllerLibrary&) = delete;

  // The controllers must be destroyed before this library.
  std::unique_ptr<Controller> create(RobotIo& io) const;

 private:
  std::string path_;
  void* handle_ = nullptr;
  CreateControllerFunction factory_ = nullptr;
};

}  // namespace sot::simulator
