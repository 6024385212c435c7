// The controller module that sot-simulator loads with --controller.
#include <sot/openhrp/sot_controller.hh>

extern "C" sot::simulator::Controller* sot_simulator_create_controller(sot::simulator::RobotIo& io) {
  return new sot::openhrp::SotController(io);
}
