// The `OpenHRP` entity: the robot as the graph sees it (paper §III-C, docs/architecture.md §5).
//
// Each tick it publishes the robot state and sensors, reads `control` (q̇, the time
// derivative of the state vector) and integrates q += q̇·dt, free-flyer included. A control
// that is missing, of the wrong size or not finite is not applied: the device holds its
// position and records why. A q̇ beyond a velocity limit is scaled down as a whole (its
// direction kept), and joints are kept within their position limits.
//
// A following-error watchdog compares, each tick, the joints of q (the references of the last
// period) with the encoders: beyond the limit the device holds the encoders' positions of that
// moment, stops integrating, and stays held until `resume`.
#pragma once

#include <sot/graph/entity.hh>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sot::model {
class Model;
}

namespace sot::openhrp {

class LegOdometry;

// The sensors of one control period, in the device's own buffers (no allocation per tick).
struct SensorReadings {
  double time = 0;
  graph::Vector encoders;  // joint angles
  graph::Vector jointVelocities;
  std::array<graph::Vector, 4> forces;                 // RLEG, LLEG, RARM, LARM wrenches (fx fy fz tx ty tz)
  Eigen::Vector3d attitude = Eigen::Vector3d::Zero();  // waist roll, pitch, yaw
  graph::Vector gyrometer = graph::Vector::Zero(3);
  graph::Vector accelerometer = graph::Vector::Zero(3);
};

class Device final : public graph::Entity {
 public:
  // rad: 70 times the largest |q - encoders| measured over the case study (walk, then the person
  // pulling the wrists), 0.0027 rad (RLEG_JOINT3); standing and reaching, 0.001 rad.
  static constexpr double kDefaultFollowingErrorLimit = 0.2;

  explicit Device(const std::string& name);
  ~Device() override;
  Category category() const override { return {"device", "purple"}; }
  // Before the solver's consumers: the device's tick publishes what the graph reads.
  int tickPriority() const override { return 0; }
  void onTick(graph::Time t) override;

  // Sizes the device for a robot of `joints` joints, with per-state-coordinate limits (6 + joints).
  void configure(int joints, const graph::Vector& lowerLimits, const graph::Vector& upperLimits,
                 const graph::Vector& velocityLimits);
  // The state the robot starts from; published at the current tick.
  void resetState(const graph::Vector& q);
  // The robot's model, for robotState's leg odometry on these two foot frames (the ankle sensors'
  // frames on HRP-2); without it robotState's waist part is state's. Throws model::ModelError if
  // a frame is missing.
  void setOdometryModel(const model::Model& model, const std::string& rightFoot, const std::string& leftFoot);
  // The joints' names, for the watchdog's messages (without them a joint is named by its index).
  void setJointNames(std::vector<std::string> names);
  void setFollowingErrorLimit(double radians);
  double followingErrorLimit() const { return followingErrorLimit_; }
  // Held by the watchdog: the joint references are the encoders at the trip until resume().
  bool followingErrorHeld() const { return followingErrorHeld_; }
  // Ends a watchdog hold: q's joints become the current encoders (its free-flyer part, which no
  // sensor gives, is kept) and integration goes on.
  void resume();
  // The largest |q - encoders| seen over the joints since the start (rad).
  double largestFollowingError() const { return largestFollowingError_; }
  SensorReadings& sensors() { return sensors_; }
  // q after the last tick: what output() sends (its joint part).
  const graph::Vector& integratedState() const { return q_; }

  std::uint64_t heldTicks() const { return heldTicks_; }
  std::uint64_t saturatedTicks() const { return saturatedTicks_; }
  std::uint64_t clampedTicks() const { return clampedTicks_; }
  const std::string& lastHoldReason() const { return holdReason_; }
  std::string statusText() const;

  graph::Input<graph::Vector> control{this, "control",
                                      "q̇: the time derivative of the state (6 free-flyer rates, then joints)"};
  graph::Output<graph::Vector> state{this, "state",
                                     "q: [x y z roll pitch yaw] of the waist, then the joints (integrated)"};
  graph::Output<graph::Vector> encoders{this, "encoders", "measured joint angles (rad)"};
  graph::Output<graph::Vector> velocities{this, "velocities", "measured joint velocities (rad/s)"};
  graph::Output<graph::Vector> forceRLEG{this, "forceRLEG",
                                         "right ankle wrench at the sole, sensor frame (fx fy fz tx ty tz)"};
  graph::Output<graph::Vector> forceLLEG{this, "forceLLEG", "left ankle wrench at the sole, sensor frame"};
  graph::Output<graph::Vector> forceRARM{this, "forceRARM", "right wrist wrench, sensor frame"};
  graph::Output<graph::Vector> forceLARM{this, "forceLARM", "left wrist wrench, sensor frame"};
  graph::Output<graph::Matrix> attitude{this, "attitude", "waist orientation measured by the IMU (3x3 rotation)"};
  graph::Output<graph::Vector> gyrometer{this, "gyrometer", "waist angular velocity, waist frame (rad/s)"};
  graph::Output<graph::Vector> accelerometer{this, "accelerometer", "waist specific force, waist frame (m/s^2)"};
  graph::Output<graph::Vector> robotState{
      this, "robotState",
      "the measured state: [x y z roll pitch yaw] of the waist from the IMU's attitude and the supporting foot (leg "
      "odometry), then the encoders"};
  graph::Output<double> time{this, "time", "robot time (s)"};

 private:
  void publishAll(graph::Time t);
  void hold(const char* reason);
  void hold(const std::string& reason);
  void watchFollowingError();
  std::string jointLabel(Eigen::Index joint) const;

  int joints_ = 0;
  graph::Vector q_, qdot_, lower_, upper_, velocityLimits_;
  graph::Matrix rotation_;
  SensorReadings sensors_;
  std::unique_ptr<LegOdometry> odometry_;
  graph::Vector measuredState_, waistPose_;
  std::uint64_t heldTicks_ = 0;
  std::uint64_t saturatedTicks_ = 0;
  std::uint64_t clampedTicks_ = 0;
  std::string holdReason_;
  bool holding_ = false;  // the last tick held: report only the start of each hold
  std::vector<std::string> jointNames_;
  double followingErrorLimit_ = kDefaultFollowingErrorLimit;
  bool followingErrorHeld_ = false;
  std::string followingErrorTrip_;  // why the watchdog holds, built once at the trip
  double largestFollowingError_ = 0;
  Eigen::Index largestFollowingErrorJoint_ = 0;
};

}  // namespace sot::openhrp
