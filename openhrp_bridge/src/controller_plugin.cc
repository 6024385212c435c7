// The controller module that sot-simulator loads with --controller.
#include <sot/openhrp/sot_controller.hh>

#include <cstdio>
#include <exception>

// Nothing may cross this C boundary: a failure is said here, and the simulator, given no
// controller, says that it has none.
extern "C" sot::simulator::Controller* sot_simulator_create_controller(sot::simulator::RobotIo& io) {
  try {
    return new sot::openhrp::SotController(io);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "sot-openhrp-controller: cannot create the controller: %s\n", error.what());
  } catch (...) {
    std::fprintf(stderr, "sot-openhrp-controller: cannot create the controller\n");
  }
  return nullptr;
}
