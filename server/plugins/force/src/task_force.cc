#include <sot/force/task_force.hh>

#include <sot/graph/engine.hh>
#include <sot/graph/value_text.hh>
#include <sot/solver/all_finite.hh>

#include <cmath>
#include <cstdio>
#include <limits>

namespace sot::force {
namespace {

constexpr graph::Time kNever = std::numeric_limits<graph::Time>::min();

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

}  // namespace

TaskForce::TaskForce(const std::string& name) : Task(name), stepTime_(kNever) {
  // Every output records its failure before passing it on, so that `status` can tell why.
  auto guarded = [this](auto compute) {
    return [this, compute](auto& value, graph::Time t) {
      try {
        (this->*compute)(value, t);
      } catch (const std::exception& e) {
        fail(e.what(), t);
      }
    };
  };
  error.computeWith(guarded(&TaskForce::computeWrench))
      .dependsOn(force, position, sensorPlacement, forceDeadband, torqueDeadband);
  jacobian.computeWith(guarded(&TaskForce::computeJacobian)).dependsOn(position, Jq, compliantJoints);
  task.computeWith(guarded(&TaskForce::computeVelocity))
      .dependsOn(jacobian, inertia, damping, maxVelocity, maxAngularVelocity, offset, offsetTime, carrier,
                 trackingGain);

  addCommand("add", {{"FEATURE", graph::ArgKind::Entity}}, "refused: a TaskForce has no features",
             [this](const graph::CommandArgs&) -> std::string {
               throw graph::GraphError(this->name() +
                                       ".add: a TaskForce has no features; plug force, position, Jq and inertia");
             });
  addCommand(
      "frame", {{"local|world", graph::ArgKind::Text, true}}, "print, or set, the frame in which Jq is expressed",
      [this](const graph::CommandArgs& args) {
        if (args.has(0)) setJacobianFrame(core::parseJacobianFrame(args));
        return core::jacobianFrameText(frame_);
      },
      graph::Effect::ReadsWithoutArgs);
  addCommand("calibrate", {{"add", graph::ArgKind::Text, true}},
             "take the wrench read now, nothing touching the hand, as the hand's own; with add, as one more sample "
             "(three orientations make its torque exact at every orientation)",
             [this](const graph::CommandArgs& args) {
               if (args.has(0) && args.text(0) != "add") {
                 throw graph::GraphError(args.where() + ": expected add or nothing, got '" + args.text(0) + "'");
               }
               calibrate(args.has(0));
               return statusText();
             });
  addCommand("clearCalibration", {}, "forget the hand's wrench", [this](const graph::CommandArgs&) {
    clearCalibration();
    return std::string();
  });
  addCommand("reset", {}, "set the reference velocity back to 0", [this](const graph::CommandArgs&) {
    reset();
    return std::string();
  });
  addCommand(
      "status", {}, "wrench, velocity, saturation, calibration, or why the last tick failed",
      [this](const graph::CommandArgs&) { return statusText(); }, graph::Effect::Reads);
}

void TaskForce::setJacobianFrame(JacobianFrame frame) {
  frame_ = frame;
  jacobian.invalidate();
}

Eigen::Matrix3d TaskForce::sensorRotation(graph::Time t) {
  return position(t).topLeftCorner<3, 3>() * sensorPlacement(t).topLeftCorner<3, 3>();
}

void TaskForce::calibrate(bool addSample) {
  const graph::Time now = engine().time();
  const graph::Vector& wrench = force(now);
  if (wrench.size() != 6 || !wrench.allFinite()) {
    throw graph::GraphError(name() + ".calibrate: " + force.path() + " must be 6 finite numbers, got " +
                            std::to_string(wrench.size()) + (wrench.allFinite() ? " entries" : " entries with a NaN"));
  }
  const Eigen::Matrix3d rotation = sensorRotation(now);
  if (!rotation.allFinite()) throw graph::GraphError(name() + ".calibrate: the sensor's orientation is not finite");
  if (!addSample) bias_.clear();
  bias_.addSample(wrench, rotation);
  error.invalidate();
}

void TaskForce::clearCalibration() {
  bias_.clear();
  error.invalidate();
}

void TaskForce::reset() {
  state_ = before_ = StepState{};
  stepTime_ = kNever;
  task.invalidate();
}

void TaskForce::fail(const std::string& what, graph::Time t) {
  if (failedTicks_ == 0 || failureTime_ != t) ++failedTicks_;  // once per tick, whichever output saw it
  failure_ = what;
  failureTime_ = t;
  state_ = before_ = StepState{};
  stepTime_ = kNever;
  throw graph::GraphError(what);
}

void TaskForce::computeWrench(graph::Vector& wrench, graph::Time t) {
  const graph::Vector& measured = force(t);
  if (measured.size() != 6) {
    throw graph::GraphError(force.path() + ": expected 6 entries [f; τ], got " + std::to_string(measured.size()));
  }
  if (!measured.allFinite()) throw graph::GraphError(force.path() + ": the wrench has a NaN or infinite entry");
  const graph::Homogeneous& contact = position(t);
  const graph::Homogeneous& sensor = sensorPlacement(t);
  if (!contact.allFinite()) throw graph::GraphError(position.path() + ": has a NaN or infinite entry");
  if (!sensor.allFinite()) throw graph::GraphError(sensorPlacement.path() + ": has a NaN or infinite entry");
  const double forceBand = forceDeadband(t);
  const double torqueBand = torqueDeadband(t);
  if (!(forceBand >= 0) || !(torqueBand >= 0) || !std::isfinite(forceBand + torqueBand)) {
    throw graph::GraphError(name() + ": forceDeadband and torqueDeadband must be finite and >= 0");
  }
  const Eigen::Matrix3d contactRotation = contact.topLeftCorner<3, 3>();
  const Eigen::Matrix3d sensorRotation = sensor.topLeftCorner<3, 3>();
  Vector6 compensated = measured;
  if (bias_.calibrated()) compensated -= bias_.at(contactRotation * sensorRotation);
  compensated.head<3>() = deadband(compensated.head<3>(), forceBand);
  compensated.tail<3>() = deadband(compensated.tail<3>(), torqueBand);
  wrench = contactWrench(compensated, contactRotation, sensorRotation, sensor.topRightCorner<3, 1>());
}

void TaskForce::computeJacobian(graph::Matrix& J, graph::Time t) {
  const graph::Matrix& given = Jq(t);
  if (given.rows() != 6)
    throw graph::GraphError(Jq.path() + ": expected 6 rows [v; ω], got " + std::to_string(given.rows()));
  if (!given.allFinite()) throw graph::GraphError(Jq.path() + ": has a NaN or infinite entry");
  if (frame_ == JacobianFrame::World) {
    J = given;
  } else {
    const graph::Homogeneous& contact = position(t);
    if (!contact.allFinite()) throw graph::GraphError(position.path() + ": has a NaN or infinite entry");
    const Eigen::Matrix3d rotation = contact.topLeftCorner<3, 3>();
    J.resize(6, given.cols());
    J.topRows<3>().noalias() = rotation * given.topRows<3>();
    J.bottomRows<3>().noalias() = rotation * given.bottomRows<3>();
  }
  // Walking, the waist and legs carry the hand where pg takes them: the admittance is then the
  // hand's motion relative to them, through the other joints only.
  const graph::Flags& complying = compliantJoints(t);
  for (Eigen::Index c = 0; c < J.cols(); ++c) {
    if (!complying[static_cast<int>(c)]) J.col(c).setZero();
  }
}

const Matrix6& TaskForce::inverseApparentInertia(const graph::Matrix& J, graph::Time t) {
  if (inertiaCholesky.isPlugged() || inertiaCholesky.hasValue()) return inverseApparentInertiaFromFactor(J, t);
  const graph::Matrix& A = inertia(t);
  if (A.rows() != J.cols() || A.cols() != J.cols()) {
    throw graph::GraphError(inertia.path() + ": expected " + std::to_string(J.cols()) + "x" + std::to_string(J.cols()) +
                            " (the Jacobian's width), got " + std::to_string(A.rows()) + "x" +
                            std::to_string(A.cols()));
  }
  if (!A.allFinite()) throw graph::GraphError(inertia.path() + ": has a NaN or infinite entry");
  inertiaFactor_.compute(A);
  if (inertiaFactor_.info() != Eigen::Success) throw graph::GraphError(inertia.path() + ": A is not positive definite");
  inverseInertiaJt_ = J.transpose();
  inertiaFactor_.solveInPlace(inverseInertiaJt_);
  inverseLambda_.noalias() = J * inverseInertiaJt_;
  return checkedInverseLambda();
}

const Matrix6& TaskForce::checkedInverseLambda() const {
  double ratio = 0;
  if (eigenvalueRatioUnder(inverseLambda_, kSingularEigenvalueRatio, ratio)) {
    throw graph::GraphError(name() + ".task: singular contact, Λ = (J A⁻¹ Jᵀ)⁻¹ does not exist (eigenvalue ratio of " +
                            "J A⁻¹ Jᵀ " + format("%.3g", ratio) + "): the arm is at a singularity or Jq lost a rank");
  }
  return inverseLambda_;
}

// The same with the factor shared by dyn, A = U Uᵀ: J A⁻¹ Jᵀ = X Xᵀ with X = J U⁻ᵀ, solved by U's
// profile (the tree's zeros: a hand's row stops at the arm's last joint) instead of densely.
const Matrix6& TaskForce::inverseApparentInertiaFromFactor(const graph::Matrix& J, graph::Time t) {
  const graph::Matrix& U = inertiaCholesky(t);
  if (U.rows() != J.cols() || U.cols() != J.cols()) {
    throw graph::GraphError(inertiaCholesky.path() + ": expected " + std::to_string(J.cols()) + "x" +
                            std::to_string(J.cols()) + " (the Jacobian's width), got " + std::to_string(U.rows()) +
                            "x" + std::to_string(U.cols()));
  }
  if (!solver::allFinite(U) || !(U.diagonal().array() > 0).all()) {
    throw graph::GraphError(inertiaCholesky.path() + ": not a Cholesky factor (a diagonal entry is not positive)");
  }
  factorProfile_.find(U);
  jacobianOverFactor_ = J;
  factorProfile_.solveTransposedOnTheRight(U, jacobianOverFactor_);
  // X Xᵀ as the sum of its columns' outer products, each 6 contiguous entries: X is zero off the
  // arm's chain and its ancestors, and those columns are skipped.
  inverseLambda_.setZero();
  for (Eigen::Index c = 0; c < jacobianOverFactor_.cols(); ++c) {
    const Eigen::Map<const Vector6> column(jacobianOverFactor_.col(c).data());
    if (!column.isZero(0)) inverseLambda_.noalias() += column * column.transpose();
  }
  return checkedInverseLambda();
}

const Matrix6& TaskForce::checkedDamping(graph::Time t) {
  const graph::Matrix& B = damping(t);
  if (B.rows() != 6 || B.cols() != 6) {
    throw graph::GraphError(damping.path() + ": expected 6x6, got " + std::to_string(B.rows()) + "x" +
                            std::to_string(B.cols()));
  }
  damping_ = B;
  if (!damping_.allFinite()) throw graph::GraphError(damping.path() + ": has a NaN or infinite entry");
  // A positive definite symmetric part is what makes the admittance dissipate energy.
  const Matrix6 symmetric = 0.5 * (damping_ + damping_.transpose());
  if (symmetric.llt().info() != Eigen::Success)
    throw graph::GraphError(damping.path() + ": B is not positive definite");
  return damping_;
}

double TaskForce::checkedLimit(graph::Input<double>& limit, graph::Time t) {
  const double value = limit(t);
  if (!(value > 0) || !std::isfinite(value)) {
    throw graph::GraphError(limit.path() + ": must be finite and > 0, got " + format("%g", value));
  }
  return value;
}

void TaskForce::computeVelocity(graph::Vector& velocity, graph::Time t) {
  const Vector6 wrench = error(t);
  const graph::Matrix& J = jacobian(t);
  const Matrix6& inverseLambda = inverseApparentInertia(J, t);
  const Matrix6& B = checkedDamping(t);
  const double maxLinear = checkedLimit(maxVelocity, t);
  const double maxAngular = checkedLimit(maxAngularVelocity, t);
  // One step per tick: a recomputation within the tick redoes it; after a gap (the task was out
  // of the stack, or a tick failed) the contact starts again from rest.
  if (t == stepTime_) {
    state_ = before_;
  } else {
    stepRestarted_ = stepTime_ == kNever || t != stepTime_ + 1;
  }
  const bool restart = stepRestarted_;
  if (restart) state_.velocity.setZero();
  before_ = state_;
  const Vector6 operatorVelocity = offsetVelocity(t, restart, maxLinear, maxAngular);
  state_.velocity = admittanceStep(inverseLambda, B, wrench, state_.velocity, engine().dt());
  saturated_ = saturate(state_.velocity, maxLinear, maxAngular);
  Vector6 total = state_.velocity + operatorVelocity;
  if (carrier.isPlugged() || carrier.hasValue()) total.head<3>() += carrierCorrection(t, restart, total);
  saturate(total, maxLinear, maxAngular);
  stepTime_ = t;
  failure_.clear();
  velocity = total;
}

Eigen::Vector3d TaskForce::carrierCorrection(graph::Time t, bool restart, const Vector6& asked) {
  const graph::Homogeneous& frame = carrier(t);
  const double gain = checkedLimit(trackingGain, t);
  if (!frame.allFinite()) throw graph::GraphError(carrier.path() + ": has a NaN or infinite entry");
  const Eigen::Matrix3d R = frame.topLeftCorner<3, 3>();
  const Eigen::Vector3d relative = R.transpose() * (position(t).topRightCorner<3, 1>() - frame.topRightCorner<3, 1>());
  Eigen::Vector3d& target = state_.target;
  if (restart) target = relative;
  // What the SOT could not realize (its damping, a joint limit) is asked again, up to 2 cm: a
  // hand held back longer is not thrown when it is let go.
  constexpr double kMaxLag = 0.02;
  Eigen::Vector3d lag = target - relative;
  if (lag.norm() > kMaxLag) {
    lag *= kMaxLag / lag.norm();
    target = relative + lag;
  }
  target += R.transpose() * asked.head<3>() * engine().dt();
  return R * (gain * lag);
}

Vector6 TaskForce::offsetVelocity(graph::Time t, bool restart, double maxLinear, double maxAngular) {
  if (!offset.isPlugged() && !offset.hasValue()) return Vector6::Zero();
  const graph::Vector& given = offset(t);
  if ((given.size() != 3 && given.size() != 6) || !given.allFinite()) {
    throw graph::GraphError(offset.path() + ": expected 3 or 6 finite numbers (m, then rad), got " +
                            graph::formatValue(given));
  }
  const double smoothing = checkedLimit(offsetTime, t);
  Vector6 wanted = Vector6::Zero();
  wanted.head(given.size()) = given;
  if (restart) {
    state_.offsetTaken = wanted;
    state_.offsetRate.setZero();
    return Vector6::Zero();
  }
  // A critically damped follower: an operator writing at 50 Hz moves r with a continuous
  // velocity (steps of it would shake the hand, and its sensor would read the hand's inertia).
  const double dt = engine().dt();
  const double w = 1.0 / smoothing;
  Vector6& rate = state_.offsetRate;
  rate += dt * (w * w * (wanted - state_.offsetTaken) - 2 * w * rate);
  saturate(rate, maxLinear, maxAngular);
  state_.offsetTaken += dt * rate;
  return rate;
}

std::string TaskForce::statusText() const {
  std::string text;
  if (task.lastComputed() == kNever && failure_.empty()) {
    text = "not computed yet\n";
  } else if (!failure_.empty()) {
    text = "failed at tick " + std::to_string(failureTime_) +
           ", the reference velocity is reset to 0 and the SOT gives control = 0: " + failure_ + "\n";
  } else {
    const graph::Vector& f = error.cached();
    text = "ok at tick " + std::to_string(task.lastComputed()) + ": " +
           format("|f| = %.4g N, |τ| = %.4g N·m", f.head<3>().norm(), f.tail<3>().norm()) +
           format(", |v*| = %.4g m/s, |ω*| = %.4g rad/s", state_.velocity.head<3>().norm(),
                  state_.velocity.tail<3>().norm()) +
           (saturated_ ? " (saturated)\n" : "\n");
  }
  if (bias_.calibrated()) {
    const Eigen::Vector3d& w = bias_.worldForce();
    const Eigen::Vector3d& c = bias_.lever();
    text += format("bias: the hand's %.4g N, world (%.4g, ", w.norm(), w.x(), w.y()) +
            format("%.4g), at (%.4g, %.4g, ", w.z(), c.x(), c.y()) + format("%.4g) m in the sensor frame, ", c.z()) +
            std::to_string(bias_.sampleCount()) + (bias_.sampleCount() == 1 ? " sample\n" : " samples\n");
  } else {
    text += "bias: none (calibrate with nothing touching the hand)\n";
  }
  if (failedTicks_ > 0) text += "failed ticks so far: " + std::to_string(failedTicks_) + "\n";
  return text;
}

std::string TaskForce::helpText() const {
  return graph::Entity::helpText() +
         "Admittance of the contact point r (paper eq. 11-14), for a SOT whose weight is A:\n"
         "  (I + dt·Λ⁻¹B) ṙ*(k+1) = ṙ*(k) + dt·Λ⁻¹f,  Λ⁻¹ = J A⁻¹ Jᵀ,  ṙ* saturated by maxVelocity/maxAngularVelocity\n"
         "Frames: force is [f; τ] in the sensor frame about its origin; sensorPlacement puts the sensor in r's frame\n"
         "(identity: r is the sensor frame, e.g. dyn.createOpPoint rwrist RARM_FORCE_SENSOR). error is the wrench at "
         "r\n"
         "in world axes (bias removed, dead band applied), jacobian and task are [v; ω] of r in world axes, damping B\n"
         "too. controlGain is not used. Plug: force <- OpenHRP.forceRARM, position <- dyn.NAME, Jq <- dyn.JNAME,\n"
         "inertia <- dyn.inertia, and plug dyn.inertia into the SOT's weight.\n";
}

}  // namespace sot::force
