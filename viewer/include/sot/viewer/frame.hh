// One picture of the robot for the page: the simulated robot's state (the truth, not the
// controller's model), its persons, and the watched signals; sent to every browser as one binary
// WebSocket message, laid out as docs/viewer.md says.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace sot::viewer {

// The force sensors in frame order, each named as its frame in the URDF.
inline constexpr std::array<const char*, 4> kForceSensorNames{"RLEG_FORCE_SENSOR", "LLEG_FORCE_SENSOR",
                                                              "RARM_FORCE_SENSOR", "LARM_FORCE_SENSOR"};

struct PersonView {
  std::array<double, 3> hand{}, held{}, force{};  // world: the spring's anchor, the held point, N on the robot
  bool holding = false;
};

struct SignalValue {
  std::string name;
  std::vector<double> value;  // empty when it could not be read
};

struct RobotFrame {
  double time = 0;                                                   // simulated s
  double realTimeFactor = std::numeric_limits<double>::quiet_NaN();  // simulated s per wall s
  double sampledAt = 0;               // ms since 1970 (the viewer's clock) when its reading of the state began
  std::array<double, 6> waist{};      // x y z roll pitch yaw
  std::vector<double> joints;         // rad, in the hello's order
  std::array<double, 24> wrenches{};  // per sensor fx fy fz tx ty tz, its frame
  std::vector<PersonView> persons;
  std::vector<SignalValue> signals;
};

// The message: little-endian float64 values, kind 1 first.
std::string encodeFrame(const RobotFrame& frame);
// Its inverse (tests, benchmarks); throws std::invalid_argument when the bytes do not fit the layout.
RobotFrame decodeFrame(std::string_view bytes, std::size_t jointCount, const std::vector<std::string>& signalNames);

// Roll, pitch, yaw of a row-major rotation R = Rz(yaw) Ry(pitch) Rx(roll).
std::array<double, 3> rollPitchYaw(const std::array<double, 9>& rowMajor);

}  // namespace sot::viewer
