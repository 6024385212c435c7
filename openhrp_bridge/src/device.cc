#include <sot/graph/engine.hh>
#include <sot/graph/value_text.hh>
#include <sot/model/free_flyer.hh>
#include <sot/openhrp/device.hh>
#include <sot/openhrp/leg_odometry.hh>

#include <cmath>
#include <cstdio>
#include <utility>

namespace sot::openhrp {
namespace {

std::string radians(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

Device::Device(const std::string& name) : graph::Entity(name) {
  addCommand(
      "status", {}, "ticks held, saturated and clamped, the largest following error, why the last hold happened",
      [this](const graph::CommandArgs&) { return statusText(); }, graph::Effect::Reads);
  addCommand(
      "followingErrorLimit", {{"RADIANS", graph::ArgKind::Number, true}},
      "print, or set, the largest |state - encoders| of a joint before the device holds",
      [this](const graph::CommandArgs& args) {
        if (args.has(0)) setFollowingErrorLimit(args.number(0));
        return graph::formatNumber(followingErrorLimit_) + "\n";
      },
      graph::Effect::ReadsWithoutArgs);
  addCommand("resume", {}, "end a following-error hold: the state's joints become the encoders'",
             [this](const graph::CommandArgs&) {
               if (!followingErrorHeld_) return this->name() + ": not held by the following-error watchdog\n";
               resume();
               return std::string();
             });
}

Device::~Device() = default;

void Device::setOdometryModel(const model::Model& model, const std::string& rightFoot, const std::string& leftFoot) {
  if (model.nq != static_cast<int>(q_.size())) {
    throw graph::GraphError(name() + ": the odometry's model has " + std::to_string(model.nq) +
                            " state coordinates, the device " + std::to_string(q_.size()));
  }
  odometry_ = std::make_unique<LegOdometry>(model, rightFoot, leftFoot);
  odometry_->reset(q_);
}

void Device::configure(int joints, const graph::Vector& lowerLimits, const graph::Vector& upperLimits,
                       const graph::Vector& velocityLimits) {
  const int n = 6 + joints;
  if (lowerLimits.size() != n || upperLimits.size() != n || velocityLimits.size() != n) {
    throw graph::GraphError(name() + ": limits must have " + std::to_string(n) + " entries");
  }
  joints_ = joints;
  q_ = graph::Vector::Zero(n);
  qdot_ = graph::Vector::Zero(n);
  lower_ = lowerLimits;
  upper_ = upperLimits;
  velocityLimits_ = velocityLimits;
  rotation_ = graph::Matrix::Identity(3, 3);
  measuredState_ = graph::Vector::Zero(n);
  waistPose_ = graph::Vector::Zero(6);
  sensors_.encoders = graph::Vector::Zero(joints);
  sensors_.jointVelocities = graph::Vector::Zero(joints);
  for (graph::Vector& f : sensors_.forces) f = graph::Vector::Zero(6);
  jointNames_.clear();
}

void Device::setJointNames(std::vector<std::string> names) {
  if (static_cast<int>(names.size()) != joints_) {
    throw graph::GraphError(name() + ": " + std::to_string(names.size()) + " joint names for " +
                            std::to_string(joints_) + " joints");
  }
  jointNames_ = std::move(names);
}

void Device::setFollowingErrorLimit(double radians) {
  if (!(radians > 0)) {
    throw graph::GraphError(name() + ".followingErrorLimit: expected a positive angle in rad, got " +
                            graph::formatNumber(radians));
  }
  followingErrorLimit_ = radians;
}

void Device::resume() {
  q_.tail(joints_) = sensors_.encoders;
  followingErrorHeld_ = false;
}

std::string Device::jointLabel(Eigen::Index joint) const {
  if (jointNames_.empty()) return "encoder " + std::to_string(joint);
  return jointNames_[static_cast<std::size_t>(joint)];
}

void Device::resetState(const graph::Vector& q) {
  if (q.size() != q_.size()) {
    throw graph::GraphError(name() + ": the initial state has " + std::to_string(q.size()) + " entries, expected " +
                            std::to_string(q_.size()));
  }
  q_ = q;
  if (odometry_) odometry_->reset(q_);
  publishAll(inPool() ? engine().time() : 0);
}

void Device::publishAll(graph::Time t) {
  state.publish(q_, t);
  encoders.publish(sensors_.encoders, t);
  velocities.publish(sensors_.jointVelocities, t);
  forceRLEG.publish(sensors_.forces[0], t);
  forceLLEG.publish(sensors_.forces[1], t);
  forceRARM.publish(sensors_.forces[2], t);
  forceLARM.publish(sensors_.forces[3], t);
  rotation_ = model::rpyToRotation(sensors_.attitude);
  attitude.publish(rotation_, t);
  gyrometer.publish(sensors_.gyrometer, t);
  accelerometer.publish(sensors_.accelerometer, t);
  if (odometry_) {
    odometry_->update(sensors_.attitude, sensors_.encoders, sensors_.forces[0][2], sensors_.forces[1][2], waistPose_);
    measuredState_.head<6>() = waistPose_;
  } else {
    measuredState_.head<6>() = q_.head<6>();
  }
  measuredState_.tail(joints_) = sensors_.encoders;
  robotState.publish(measuredState_, t);
  time.publish(sensors_.time, t);
}

void Device::hold(const char* reason) {
  ++heldTicks_;
  if (!holding_ || holdReason_ != reason) {
    holdReason_ = reason;
    std::fprintf(stderr, "%s: holding position at t=%.3f s: %s\n", name().c_str(), sensors_.time, reason);
  }
  holding_ = true;
}

void Device::hold(const std::string& reason) { hold(reason.c_str()); }

// q's joints are the references sent after the last tick; the encoders were read at the end of
// the period that followed them.
void Device::watchFollowingError() {
  Eigen::Index joint = 0;
  const double largest = (q_.tail(joints_) - sensors_.encoders).cwiseAbs().maxCoeff(&joint);
  if (largest > largestFollowingError_) {
    largestFollowingError_ = largest;
    largestFollowingErrorJoint_ = joint;
  }
  if (largest <= followingErrorLimit_) return;
  followingErrorHeld_ = true;
  followingErrorTrip_ = "following error of " + jointLabel(joint) + " " + radians(largest) + " rad over the " +
                        radians(followingErrorLimit_) + " rad limit";
  q_.tail(joints_) = sensors_.encoders;
}

void Device::onTick(graph::Time t) {
  if (!followingErrorHeld_ && joints_ > 0) watchFollowingError();
  publishAll(t);
  if (followingErrorHeld_) {
    hold(followingErrorTrip_.c_str());
    return;
  }
  const graph::Vector* command = nullptr;
  try {
    command = &control(t);
  } catch (const std::exception& error) {
    hold(error.what());
    return;
  }
  if (command->size() != q_.size()) {
    hold(name() + ".control has " + std::to_string(command->size()) + " entries, expected " +
         std::to_string(q_.size()));
    return;
  }
  if (!command->allFinite()) {
    hold(name() + ".control is not finite");
    return;
  }
  holding_ = false;
  const double excess = (command->cwiseAbs().array() / velocityLimits_.array()).maxCoeff();
  qdot_ = *command;
  if (excess > 1.0) {
    qdot_ /= excess;
    ++saturatedTicks_;
  }
  const double dt = engine().dt();
  q_.noalias() += dt * qdot_;
  const bool outside = (q_.array() < lower_.array()).any() || (q_.array() > upper_.array()).any();
  if (outside) {
    q_ = q_.cwiseMax(lower_).cwiseMin(upper_);
    ++clampedTicks_;
  }
}

std::string Device::statusText() const {
  std::string text = "held " + std::to_string(heldTicks_) + " ticks, velocity-saturated " +
                     std::to_string(saturatedTicks_) + ", position-clamped " + std::to_string(clampedTicks_) + "\n";
  text += "following error: largest " + radians(largestFollowingError_) + " rad";
  if (largestFollowingError_ > 0) text += " (" + jointLabel(largestFollowingErrorJoint_) + ")";
  text += ", limit " + radians(followingErrorLimit_) + " rad";
  text += followingErrorHeld_ ? "; holding until " + name() + ".resume\n" : "\n";
  if (!holdReason_.empty()) text += "last hold: " + holdReason_ + "\n";
  return text;
}

}  // namespace sot::openhrp
