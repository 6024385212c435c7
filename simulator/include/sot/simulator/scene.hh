#pragma once
// A scene: the robot, where it starts, the solver settings and what else is in the world.
// The file format is documented in simulator/scenes/README.md.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

namespace sot::simulator {

// A scene-file error; what() reads "FILE:LINE: message".
class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, int line, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + message) {}
};

struct SceneBox {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
};

// A box collider on a link that touches the ground (a foot sole), in the link's frame.
struct SceneFoot {
  int line = 0;  // in the scene file, for errors found once the robot is known
  std::string link;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
};

struct SceneWaypoint {
  double time = 0.0;                                       // after the person's start time, s
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  // from the grip point, world axes
};

// A person holding a robot frame through a spring-damper whose anchor follows waypoints.
// Where a person waits for the robot: it takes hold once the frame, within `radius` of `point`
// (world, m), has stayed within kRestTolerance of where it came to rest for `still` seconds.
// (Judged on positions, not on speeds: contact noise makes the speed of a resting hand jitter.)
struct SceneReach {
  static constexpr double kRestTolerance = 0.01;  // m
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double still = 0.0;
};

struct ScenePerson {
  int line = 0;
  std::string frame;
  double stiffness = 0.0;           // N/m
  double damping = 0.0;             // N s/m
  double start = 0.0;               // s; the anchor starts at the frame's position then (unless `reach`)
  std::optional<SceneReach> reach;  // instead of `start`: when the robot comes and stops
  std::vector<SceneWaypoint> waypoints;
};

// A wrench applied at a link's or frame's origin for a while (world axes).
struct SceneWrench {
  int line = 0;
  std::string frame;
  double start = 0.0;
  double duration = 0.0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

// What the sensors add to the physics, as on the real robot (all off by default: the readings
// are then the physics itself). The force/torque sensors are read every 1 ms physics step, with
// Gaussian noise, through a first-order low-pass (HRP-2's are read at 1 kHz and filtered), and
// offset by a constant bias; the IMU's readings of each control period get Gaussian noise.
struct SceneSensorModel {
  double forceFilterHz = 0;                                         // low-pass cutoff, Hz; 0: none
  double forceNoise = 0, torqueNoise = 0;                           // standard deviation per 1 kHz sample, N, N·m
  std::array<std::array<double, 6>, 4> forceBias{};                 // per sensor (kForceSensorNames order)
  double gyroNoise = 0, accelerometerNoise = 0, attitudeNoise = 0;  // rad/s, m/s², rad
  std::uint64_t seed = 1;                                           // of the noise: runs repeat
  bool forceModelled() const { return forceFilterHz > 0 || forceNoise > 0 || torqueNoise > 0; }
};

struct Scene {
  std::string path;
  std::string robot;  // absolute URDF path
  Eigen::Vector3d basePosition{0.0, 0.0, 0.6487};
  Eigen::Vector3d baseRpy = Eigen::Vector3d::Zero();
  std::map<std::string, double> posture;    // joint name -> rad; unnamed joints start at 0
  std::map<std::string, int> postureLines;  // joint name -> line of its last posture entry
  // The contact and servo solve: "lcp", converged every step (multi_body_lcp_solver.hh), or
  // "pgs", Bullet's projected Gauss-Seidel for solverIterations.
  enum class Solver { kLcp, kPgs };
  Solver solver = Solver::kLcp;
  int solverIterations = 50;
  double contactStiffness = 2e6;  // N/m per contact point, with the lcp solver
  double friction = 1.0;
  double servoPositionGain = 1.0;  // Bullet motor kp (dead-beat at 1)
  double servoVelocityGain = 1.0;  // Bullet motor kd
  bool ground = true;
  SceneSensorModel sensorModel;
  std::vector<SceneFoot> feet;
  std::vector<SceneBox> boxes;
  std::vector<ScenePerson> persons;
  std::vector<SceneWrench> wrenches;
};

// Throws SceneError (file and line) on any malformed or unknown line.
Scene parseScene(const std::string& text, const std::string& path);
Scene loadScene(const std::string& path);

}  // namespace sot::simulator
