#include <sot/model/forward_kinematics.hh>

#include <cmath>

#include "newton_euler.hh"
#include <sot/model/free_flyer.hh>

namespace sot::model {
namespace {

// Columns a, b of R ← rotated by the angle (c = cos, s = sin) about the third axis.
template <int a, int b> inline void turnColumns(Eigen::Isometry3d::LinearPart R, double c, double s) {
  const Eigen::Vector3d first = R.col(a);
  R.col(a) = c * first + s * R.col(b);
  R.col(b) = c * R.col(b) - s * first;
}

// R ← R·Rot(axis, angle); the axis-aligned cases touch two columns only.
inline void rotateAboutAxis(Eigen::Isometry3d::LinearPart R, const Body& body, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  switch (body.axisKind) {
    case AxisKind::X: turnColumns<1, 2>(R, c, s); break;
    case AxisKind::Y: turnColumns<2, 0>(R, c, s); break;
    case AxisKind::Z: turnColumns<0, 1>(R, c, s); break;
    case AxisKind::General: R = Eigen::Matrix3d(R) * Eigen::AngleAxisd(angle, body.axis).toRotationMatrix(); break;
  }
}

}  // namespace

namespace detail {

void bodyKinematics(const Model& model, Data& data, const ConstVectorRef& q) {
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
    placement.translation().noalias() = parent.translation() + parent.linear() * body.jointTranslation;
    if (body.jointRotationIsIdentity) {
      placement.linear() = parent.linear();
    } else {
      placement.linear().noalias() = parent.linear() * body.jointRotation;
    }
    data.worldAxes[i].noalias() = placement.linear() * body.axis;
    rotateAboutAxis(placement.linear(), body, q[body.velocityIndex]);
  }
}

}  // namespace detail

void forwardKinematics(const Model& model, Data& data, const ConstVectorRef& q) {
  detail::bodyKinematics(model, data, q);
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const Frame& frame = model.frames[f];
    const Eigen::Isometry3d& body = data.bodyPlacements[static_cast<std::size_t>(frame.body)];
    Eigen::Isometry3d& placement = data.framePlacements[f];
    if (frame.placementIsIdentity) {
      placement.matrix() = body.matrix();
    } else {
      placement.linear().noalias() = body.linear() * frame.placement.linear();
      placement.translation().noalias() = body.translation() + body.linear() * frame.placement.translation();
    }
  }
}

}  // namespace sot::model
