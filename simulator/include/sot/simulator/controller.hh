#pragma once
// The controller API of sot-simulator, modelled on OpenHRP's Controller.
//
// Each control period the simulator calls, in OpenHRP's order,
//   input()   -- read the sensors through RobotIo::sensors()
//   control() -- compute
//   output()  -- write the joint references through RobotIo::setJointReferences()
// and then runs the physics for one period. Before the first period it calls
// setModelName(), setTimeStep(), initialize() and start(); stop() after the last one.
//
// A controller plugin is a shared library exporting, with C linkage,
//   sot::simulator::Controller* sot_simulator_create_controller(sot::simulator::RobotIo& io);
// The simulator owns the returned object, deletes it (virtual destructor) before
// unloading the library, and keeps `io` alive as long as the controller.
// Header only: it depends on the standard library alone.

#include <array>
#include <map>
#include <string>
#include <vector>

namespace sot::simulator {

// The four 6-axis force/torque sensors, in this order in SensorState::forceSensors.
inline constexpr std::array<const char*, 4> kForceSensorNames{"RLEG_FORCE_SENSOR", "LLEG_FORCE_SENSOR",
                                                              "RARM_FORCE_SENSOR", "LARM_FORCE_SENSOR"};

// What the robot's sensors read at the start of a control period.
struct SensorState {
  double time = 0.0;                    // simulated time, s
  std::vector<double> jointPositions;   // encoders, rad, in RobotIo::jointNames() order
  std::vector<double> jointVelocities;  // rad/s
  // Wrench exerted by the part of the robot beyond each sensor (the sole's contact, the
  // hand with its weight) on the part before it, in the sensor's frame: fx fy fz tx ty tz.
  std::array<std::array<double, 6>, 4> forceSensors{};
  std::array<double, 3> attitude{};       // waist roll, pitch, yaw (rad; R = Rz Ry Rx)
  std::array<double, 3> rateGyro{};       // waist angular velocity in the waist frame, rad/s
  std::array<double, 3> accelerometer{};  // waist specific force in the waist frame, m/s^2
  // Ground truth, for logging only: waist x y z roll pitch yaw in the world.
  std::array<double, 6> basePose{};
};

// The robot as the simulator shows it to a controller.
class RobotIo {
 public:
  virtual ~RobotIo() = default;
  virtual const SensorState& sensors() const = 0;
  // One reference per joint, in jointNames() order (rad). NaN or out-of-limit values are
  // refused by the simulator (held or clamped, and reported).
  virtual void setJointReferences(const std::vector<double>& positions) = 0;
  virtual const std::vector<std::string>& jointNames() const = 0;
  virtual std::string modelPath() const = 0;  // the robot's URDF file
  // The --controller-option KEY=VALUE pairs of the command line.
  virtual const std::map<std::string, std::string>& options() const = 0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void setModelName(const std::string& name) = 0;
  virtual void setTimeStep(double seconds) = 0;
  virtual void initialize() = 0;
  virtual void start() = 0;
  virtual void input() = 0;
  virtual void control() = 0;
  virtual void output() = 0;
  virtual void stop() = 0;
};

inline constexpr const char* kCreateControllerSymbol = "sot_simulator_create_controller";
using CreateControllerFunction = Controller* (*)(RobotIo& io);

}  // namespace sot::simulator

extern "C" sot::simulator::Controller* sot_simulator_create_controller(sot::simulator::RobotIo& io);
