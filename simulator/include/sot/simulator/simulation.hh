#pragma once
// HRP-2 (or any URDF humanoid) as a floating-base Bullet multibody on flat ground, with
// high-gain position servos, force/torque sensors, a waist IMU, external wrenches and
// scripted persons. One control period = kStepsPerControlPeriod physics steps of
// kPhysicsStep; the joint references of a period are interpolated over its steps, and
// each servo target moves no faster than its joint's velocity limit. After each physics step
// the robot's state is checked for a divergence of the physics (PhysicsDiverged).
// Not thread-safe: callers from several threads share one lock around it.

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <sot/simulator/controller.hh>
#include <sot/simulator/reference_guard.hh>
#include <sot/simulator/robot_description.hh>
#include <sot/simulator/scene.hh>

namespace sot::simulator {

// Bullet blew up: a non-finite or absurdly fast base or joint. what() says what, when, and the
// value: "the physics diverged at t=3.215 s: joint RARM_JOINT2 velocity 1.2e+05 rad/s (bound 1000)".
class PhysicsDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How well the contact and servo rows were solved over the last control period's physics steps
// (the scene's lcp solver; all zero with pgs, whose iterations stop at their count).
struct ContactSolveStatistics {
  double residual = 0;         // largest violation of the rows' conditions, m/s or rad/s
  double complementarity = 0;  // largest |impulse × velocity| of a contact normal, N·s·m/s
  int factorisations = 0;      // most active-set iterations of a step
  int unconverged = 0;         // steps whose active set did not settle
};

// The residuals of every physics step's contact solve since the start, as a histogram of 20 bins
// a decade: quantiles are exact to 12 %.
class ResidualHistogram {
 public:
  void add(double residual);
  std::size_t count() const { return count_; }
  // The q-quantile (0 ≤ q ≤ 1) of the residuals added; 0 if none.
  double quantile(double q) const;

 private:
  static constexpr int kBinsPerDecade = 20;
  static constexpr int kLowestDecade = -18;  // residuals under 1e-18 count as 1e-18
  static constexpr int kDecades = 22;
  std::array<std::size_t, kBinsPerDecade * kDecades> bins_{};
  std::size_t count_ = 0;
};

class Simulation {
 public:
  static constexpr double kPhysicsStep = 0.001;
  static constexpr int kStepsPerControlPeriod = 5;
  static constexpr double kControlPeriod = kPhysicsStep * kStepsPerControlPeriod;
  static constexpr double kGravity = 9.81;

  explicit Simulation(const Scene& scene);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const RobotDescription& robot() const;
  const std::vector<std::string>& jointNames() const;
  double time() const;

  // References to reach at the end of the next control period (jointNames() order).
  // Refused values never reach Bullet: see ReferenceGuard.
  void setJointReferences(const std::vector<double>& positions);
  // The references the servos are driven to, after the guard.
  const std::vector<double>& jointReferences() const;
  const ReferenceGuard& referenceGuard() const;

  // Runs one control period of physics, then samples the sensors. Throws PhysicsDiverged from
  // the step where the physics diverged, and at every call after it without stepping: time()
  // stays there and the sensors keep the readings of the last sound period.
  void stepControlPeriod();
  const SensorState& sensors() const;
  const ContactSolveStatistics& contactSolve() const;
  // Every step's residual since the start, and how many steps did not settle (lcp solver).
  const ResidualHistogram& contactSolveResiduals() const;
  std::size_t unconvergedContactSolves() const;

  // World pose of a link's or fixed frame's URDF frame; throws on an unknown name.
  Eigen::Isometry3d framePose(const std::string& name) const;
  Eigen::Vector3d centerOfMass() const;
  // The lowest corner of each foot box above the ground (in scene order).
  std::vector<double> footLowestCornerHeights() const;

  // A wrench (world axes) at the origin of a link or frame, from now for `duration` s.
  void applyExternalWrench(const std::string& frame, const Eigen::Vector3d& force, const Eigen::Vector3d& torque,
                           double duration);
  // Persons of the scene, by held frame. Setting a target for a frame nobody holds yet
  // makes a person with kDefaultPersonStiffness / kDefaultPersonDamping take it.
  static constexpr double kDefaultPersonStiffness = 1000.0;
  static constexpr double kDefaultPersonDamping = 100.0;
  void setPersonEnabled(const std::string& frame, bool enabled);
  void setPersonTarget(const std::string& frame, const Eigen::Vector3d& anchor);
  // Force the person applied to the frame in the last physics step (zero if none).
  Eigen::Vector3d personForce(const std::string& frame) const;
  // When the person holding `frame` took hold (scene time); none before, or if nobody holds it.
  std::optional<double> personHoldStart(const std::string& frame) const;
  struct PersonReading {
    std::string frame;
    std::optional<Eigen::Vector3d> hand;  // the spring's anchor, while the person holds the frame
    Eigen::Vector3d held, force;          // the frame's origin, the force of the last step (world)
  };
  // Every person of the scene into `out`, whose storage is reused from one call to the next (the
  // log reads them every period).
  void persons(std::vector<PersonReading>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What the two ankle sensors read, in the world: their vertical force and the centre of pressure
// on the ground (the measured ZMP), each reading placed at its sensor frame on the simulated
// robot. The centre is (0, 0) when they carry 1 N or less.
struct AnkleLoad {
  Eigen::Vector2d centreOfPressure = Eigen::Vector2d::Zero();
  double verticalForce = 0;
};
AnkleLoad ankleLoad(const Simulation& simulation);

// The waist's tilt from upright (rad: the angle between its z axis and the world's), and whether
// the robot has fallen: the waist below 0.45 m or tilted past 0.5 rad.
double waistTilt(const SensorState& sensors);
bool hasFallen(const SensorState& sensors);

}  // namespace sot::simulator
