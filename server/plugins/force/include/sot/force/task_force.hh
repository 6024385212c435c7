// TaskForce: the admittance task of the paper's §IV-C on a contact point r (a wrist), for a
// velocity-resolved SOT whose `weight` is the robot's inertia A (eq. 12 with W = A).
//
// Each tick, from the wrench f measured by the wrist sensor (bias removed, dead band applied,
// moved to r, in world axes), the reference velocity of r is integrated from eq. 11 with the
// virtual mass M = Λ = (J A⁻¹ Jᵀ)⁻¹:
//   (I + dt·Λ⁻¹B) ṙ*(k+1) = ṙ*(k) + dt·Λ⁻¹f,   then saturated
// The SOT gives q̇ = A⁻¹Jᵀ(J A⁻¹Jᵀ)⁻¹ ṙ*, so that the whole body obeys
//   A q̈ = Jᵀf − JᵀBJ q̇   (eq. 14)
// with the damping integrated implicitly (see admittance.hh).
//
//   error    = f, the wrench at r in world axes [f; τ about r]
//   jacobian = J, r's Jacobian with [v; ω] in world axes (the axes of f and B)
//   task     = ṙ*
//
// Any unusable input (a NaN, a wrong size, an A that is not positive definite, a singular Λ)
// makes `jacobian` or `task` fail with a message naming it: the SOT then gives control = 0 for
// the tick, as for any failing task, `status` says why, and ṙ* starts again from 0.
#pragma once

#include <sot/core/feature/jacobian_frame.hh>
#include <sot/core/task/task.hh>
#include <sot/force/admittance.hh>
#include <sot/solver/upper_profile.hh>

#include <Eigen/Cholesky>

#include <string>

namespace sot::force {

class TaskForce : public core::Task {
 public:
  using JacobianFrame = core::JacobianFrame;
  // Λ⁻¹ with λ_min/λ_max under this (a singular value ratio of 1e-5) is taken as singular.
  static constexpr double kSingularEigenvalueRatio = 1e-10;

  explicit TaskForce(const std::string& name);

  JacobianFrame jacobianFrame() const { return frame_; }
  void setJacobianFrame(JacobianFrame frame);
  // Takes the wrench read now as the hand's own (see SensorBias), replacing the previous samples
  // or adding to them; throws when it cannot be read.
  void calibrate(bool addSample = false);
  void clearCalibration();
  const SensorBias& bias() const { return bias_; }
  // ṙ* back to rest.
  void reset();

  // Empty when the last computation succeeded; otherwise what went wrong.
  const std::string& failure() const { return failure_; }
  bool saturated() const { return saturated_; }
  std::string statusText() const;
  std::string helpText() const override;

  graph::Input<graph::Vector> force{this, "force", "measured wrench [f; τ] (6), in the sensor frame, about its origin"};
  graph::Input<graph::Homogeneous> position{this, "position", "world placement (4x4) of the contact point r"};
  graph::Input<graph::Matrix> Jq{this, "Jq", "r's 6xn Jacobian [v; ω], in r's own frame (see the frame command)"};
  graph::Input<graph::Flags> compliantJoints{
      this, "compliantJoints",
      "columns of Jq through which r complies (default all); the others only carry it, as higher tasks move them",
      graph::Flags::all()};
  graph::Input<graph::Matrix> inertia{this, "inertia", "the robot's nxn inertia A (the SOT's weight)"};
  graph::Input<graph::Matrix> inertiaCholesky{
      this, "inertiaCholesky",
      "optional: A's upper factor U, A = U.U' (dyn.inertiaCholesky); given, A is not factored again here"};
  graph::Input<graph::Matrix> damping{this, "damping",
                                      "the 6x6 damping B of eq. 11, world axes at r (N·s/m, N·m·s/rad)",
                                      graph::Matrix(Vector6(100, 100, 100, 2, 2, 2).asDiagonal())};
  graph::Input<graph::Homogeneous> sensorPlacement{this, "sensorPlacement", "the sensor frame in r's frame (4x4)",
                                                   graph::Homogeneous::Identity()};
  graph::Input<double> forceDeadband{this, "forceDeadband", "|f| under this is ignored, above it shortened by it (N)",
                                     1.0};
  graph::Input<double> torqueDeadband{this, "torqueDeadband", "the same for |τ| (N·m)", 0.1};
  graph::Input<double> maxVelocity{this, "maxVelocity", "bound on |v*| (m/s)", 0.3};
  graph::Input<double> maxAngularVelocity{this, "maxAngularVelocity", "bound on |ω*| (rad/s)", 1.0};
  // An operator's displacement of r on top of the admittance (the paper's telepresence: a remote
  // operator's signal in the law). Only its changes move r, through a critically damped follower
  // (offsetTime): the first value read (and the first after a gap or a reset) is where it starts
  // from, so plugging one in never makes r jump, and a value that stops changing (a client gone)
  // leaves r where it was taken.
  graph::Input<graph::Vector> offset{
      this, "offset",
      "operator's displacement of r (3: m, or 6: with rad; world axes), followed at up to the velocity bounds"};
  graph::Input<double> offsetTime{
      this, "offsetTime", "time constant (s) of the critically damped follower of offset (lag about twice it)", 0.05};
  // Optional: the frame that carries r (e.g. the waist). With it, r's position relative to it is
  // kept where the task asked it to go (admittance and offset), the part the SOT did not realize
  // asked again at trackingGain: without it each tick's shortfall is lost.
  graph::Input<graph::Homogeneous> carrier{this, "carrier", "world placement (4x4) of the frame that carries r"};
  graph::Input<double> trackingGain{this, "trackingGain",
                                    "with a carrier: 1/s at which r makes up what it was asked and did not do", 10.0};

 private:
  [[noreturn]] void fail(const std::string& what, graph::Time t);
  void computeWrench(graph::Vector& wrench, graph::Time t);
  void computeJacobian(graph::Matrix& J, graph::Time t);
  void computeVelocity(graph::Vector& velocity, graph::Time t);
  const Matrix6& inverseApparentInertia(const graph::Matrix& J, graph::Time t);
  const Matrix6& inverseApparentInertiaFromFactor(const graph::Matrix& J, graph::Time t);
  const Matrix6& checkedInverseLambda() const;
  const Matrix6& checkedDamping(graph::Time t);
  double checkedLimit(graph::Input<double>& limit, graph::Time t);
  // The velocity that moves r by the change of `offset` since the last step (zero without one).
  Vector6 offsetVelocity(graph::Time t, bool restart, double maxLinear, double maxAngular);
  // With a carrier: the velocity (world axes) that makes up r's lag behind where it was asked to go.
  Eigen::Vector3d carrierCorrection(graph::Time t, bool restart, const Vector6& asked);
  Eigen::Matrix3d sensorRotation(graph::Time t);

  JacobianFrame frame_ = JacobianFrame::Local;
  SensorBias bias_;
  // What a step integrates: ṙ*, how much of `offset` r has been moved by and at what rate, and
  // (with a carrier) where r should be relative to it, in its axes. `state_` is after the last
  // step, `before_` before it: a second computation in the same tick redoes the step from
  // `before_` instead of integrating twice.
  struct StepState {
    Vector6 velocity = Vector6::Zero();
    Vector6 offsetTaken = Vector6::Zero();
    Vector6 offsetRate = Vector6::Zero();
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
  };
  StepState state_, before_;
  graph::Time stepTime_;
  bool stepRestarted_ = true;  // the step at stepTime_ started from rest
  Eigen::LLT<graph::Matrix> inertiaFactor_;
  graph::Matrix inverseInertiaJt_;  // A⁻¹Jᵀ, with A factored here
  // With the shared factor U: its profile, and X = J U⁻ᵀ (so that J A⁻¹ Jᵀ = X Xᵀ).
  solver::UpperProfile factorProfile_;
  graph::Matrix jacobianOverFactor_;
  Matrix6 inverseLambda_;
  Matrix6 damping_;
  bool saturated_ = false;
  std::string failure_;
  graph::Time failureTime_ = 0;
  long failedTicks_ = 0;
};

}  // namespace sot::force
