#pragma once
// A remote OpenHRP::Controller seen as a Controller; CORBA failures become
// std::runtime_error naming the operation.

#include <string>

#include "OpenHRP.hh"
#include <sot/simulator/controller.hh>

namespace sot::simulator::corba {

class RemoteController final : public Controller {
 public:
  // Hands `simulator` to the remote controller (setDynamicsSimulator).
  RemoteController(std::string name, OpenHRP::Controller_ptr remote, OpenHRP::DynamicsSimulator_ptr simulator);

  void setModelName(const std::string& name) override;
  void setTimeStep(double seconds) override;
  void initialize() override;
  void start() override;
  void input() override;
  void control() override;
  void output() override;
  void stop() override;

 private:
  template <typename Call> void invoke(const char* operation, Call&& call);

  std::string name_;
  OpenHRP::Controller_var remote_;
};

}  // namespace sot::simulator::corba
