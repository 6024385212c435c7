#include "sot/model/forward_kinematics.hh"

#include <cmath>

#include "sot/model/free_flyer.hh"

namespace sot::model {
namespace {

// R ← R·Rot(axis, angle), with the axis-aligned cases done on two columns.
void rotateAboutAxis(Eigen::Matrix3d& R, const Body& body, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const auto turn = [&](int a, int b) {
    const Eigen::Vector3d first = R.col(a);
    R.col(a) = c * first + s * R.col(b);
    R.col(b) = c * R.col(b) - s * first;
  };
  switch (body.axisKind) {
    case AxisKind::X: turn(1, 2); break;
    case AxisKind::Y: turn(2, 0); break;
    case AxisKind::Z: turn(0, 1); break;
    case AxisKind::General: R = R * Eigen::AngleAxisd(angle, body.axis).toRotationMatrix(); break;
  }
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const ConstVectorRef& q) {
  model.checkStateSize(q.size(), "configuration q");
  const Eigen::Vector3d rpy = q.segment<3>(3);
  data.bodyPlacements[0].linear() = rpyToRotation(rpy);
  data.bodyPlacements[0].translation() = q.head<3>();
  data.rpyRatesToAngularVelocity = rpyRatesToAngularVelocity(rpy);

  const std::size_t bodyCount = model.bodies.size();
  for (std::size_t i = 1; i < bodyCount; ++i) {
    const Body& body = model.bodies[i];
    const Eigen::Isometry3d& parent = data.bodyPlacements[static_cast<std::size_t>(body.parent)];
    Eigen::Isometry3d& placement = data.bodyPlacements[i];
    Eigen::Matrix3d R = parent.linear();
    if (!body.jointRotationIsIdentity) R = R * body.jointRotation;
    placement.translation() = parent.translation() + parent.linear() * body.jointTranslation;
    data.worldAxes[i] = R * body.axis;
    rotateAboutAxis(R, body, q[body.velocityIndex]);
    placement.linear() = R;
  }
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const Frame& frame = model.frames[f];
    const Eigen::Isometry3d& body = data.bodyPlacements[static_cast<std::size_t>(frame.body)];
    data.framePlacements[f] = frame.placementIsIdentity ? body : body * frame.placement;
  }
}

}  // namespace sot::model
