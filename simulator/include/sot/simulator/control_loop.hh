#pragma once
// The OpenHRP control period: input(), control(), output() of the controller, then one
// control period of physics. Without a controller the servos hold their references.
// The simulation is touched only under `simulationMutex`, and never while the controller
// runs, so that a remote controller can call back into the simulator meanwhile.

#include <mutex>

#include <sot/simulator/controller.hh>
#include <sot/simulator/simulated_robot_io.hh>
#include <sot/simulator/simulation.hh>

namespace sot::simulator {

class ControlLoop {
 public:
  ControlLoop(Simulation& simulation, std::mutex& simulationMutex, Controller* controller, SimulatedRobotIo* robotIo);

  // setModelName, setTimeStep, initialize, start.
  void start();
  void runPeriod();
  void stop();

 private:
  Simulation& simulation_;
  std::mutex& mutex_;
  Controller* controller_;
  SimulatedRobotIo* robotIo_;
  bool started_ = false;
};

}  // namespace sot::simulator
