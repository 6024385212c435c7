#include <sot/model/forward_kinematics.hh>
#include <sot/openhrp/leg_odometry.hh>

#include <utility>

namespace sot::openhrp {

LegOdometry::LegOdometry(model::Model model, const std::string& rightFoot, const std::string& leftFoot)
    : model_(std::move(model)),
      frames_{model_.frameIndex(rightFoot), model_.frameIndex(leftFoot)},
      q_(graph::Vector::Zero(model_.nq)) {
  anchors_.fill(Eigen::Vector3d::Zero());
  offsets_.fill(Eigen::Vector3d::Zero());
}

void LegOdometry::footOffsets(const Eigen::Vector3d& attitude, const graph::Vector& encoders) {
  q_.head<3>().setZero();
  q_.segment<3>(3) = attitude;
  q_.tail(model_.nq - 6) = encoders;
  // Each foot down its own chain: the legs' joints, not the whole tree's.
  for (int f = 0; f < 2; ++f) offsets_[f] = model::framePlacement(model_, q_, frames_[f]).translation();
}

void LegOdometry::reset(const graph::Vector& q) {
  footOffsets(q.segment<3>(3), q.tail(model_.nq - 6));
  for (int f = 0; f < 2; ++f) anchors_[f] = q.head<3>() + offsets_[f];
  support_ = kRight;
}

void LegOdometry::update(const Eigen::Vector3d& attitude, const graph::Vector& encoders, double rightFz, double leftFz,
                         graph::Vector& pose) {
  footOffsets(attitude, encoders);
  const double fz[2] = {rightFz, leftFz};
  const Foot other = support_ == kRight ? kLeft : kRight;
  if (fz[other] > fz[support_] + kSwitchMargin * (std::abs(rightFz) + std::abs(leftFz))) {
    // The waist where the old support puts it now; the new support stays where that places it.
    anchors_[other] = anchors_[support_] - offsets_[support_] + offsets_[other];
    support_ = other;
  }
  pose.head<3>() = anchors_[support_] - offsets_[support_];
  pose.segment<3>(3) = attitude;
}

}  // namespace sot::openhrp
