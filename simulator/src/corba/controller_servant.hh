#pragma once
// An in-process Controller behind the OpenHRP::Controller interface. A failure of the
// controller or of the simulator's calls is printed and raised as CORBA::UNKNOWN.

#include <memory>

#include "OpenHRP.hh"
#include "corba/remote_robot_io.hh"
#include <sot/simulator/controller.hh>

namespace sot::simulator::corba {

class ControllerServant final : public POA_OpenHRP::Controller {
 public:
  // `makeController` is called once, with this servant's RobotIo.
  template <typename Maker> ControllerServant(std::map<std::string, std::string> options, Maker&& makeController)
      : io_(std::move(options)), controller_(makeController(io_)) {}

  void setDynamicsSimulator(OpenHRP::DynamicsSimulator_ptr simulator) override;
  void setModelName(const char* name) override;
  void setTimeStep(CORBA::Double seconds) override;
  void initialize() override;
  void start() override;
  void input() override;
  void control() override;
  void output() override;
  void stop() override;

 private:
  template <typename Call> void guarded(const char* operation, Call&& call);

  RemoteRobotIo io_;
  std::unique_ptr<sot::simulator::Controller> controller_;
};

}  // namespace sot::simulator::corba
