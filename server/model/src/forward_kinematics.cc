#include <sot/model/forward_kinematics.hh>

#include <cmath>
#include <string>

#include "newton_euler.hh"
#include <sot/model/free_flyer.hh>
#include <sot/model/model_error.hh>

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

// The placement of a body's joint frame, before its rotation by the joint's angle.
inline void placeJoint(const Body& body, const Eigen::Isometry3d& parent, Eigen::Isometry3d& placement) {
  placement.translation().noalias() = parent.translation() + parent.linear() * body.jointTranslation;
  if (body.jointRotationIsIdentity) {
    placement.linear() = parent.linear();
  } else {
    placement.linear().noalias() = parent.linear() * body.jointRotation;
  }
}

inline void placeRoot(const ConstVectorRef& q, Eigen::Isometry3d& placement) {
  placement.linear() = rpyToRotation(q.segment<3>(3));
  placement.translation() = q.head<3>();
}

inline void placeFrame(const Frame& frame, const Eigen::Isometry3d& body, Eigen::Isometry3d& placement) {
  if (frame.placementIsIdentity) {
    placement.matrix() = body.matrix();
  } else {
    placement.linear().noalias() = body.linear() * frame.placement.linear();
    placement.translation().noalias() = body.translation() + body.linear() * frame.placement.translation();
  }
}

// The world placement of `body` from the root down its chain, with forwardKinematics' arithmetic.
Eigen::Isometry3d chainPlacement(const Model& model, const ConstVectorRef& q, int index) {
  Eigen::Isometry3d placement;
  if (index == 0) {
    placeRoot(q, placement);
    return placement;
  }
  const Body& body = model.bodies[static_cast<std::size_t>(index)];
  placeJoint(body, chainPlacement(model, q, body.parent), placement);
  rotateAboutAxis(placement.linear(), body, q[body.velocityIndex]);
  return placement;
}

}  // namespace

namespace detail {

void bodyKinematics(const Model& model, Data& data, const ConstVectorRef& q) {
  model.checkStateSize(q.size(), "configuration q");
  placeRoot(q, data.bodyPlacements[0]);
  data.rpyRatesToAngularVelocity = rpyRatesToAngularVelocity(q.segment<3>(3));

  const std::size_t bodyCount = model.bodies.size();
  for (std::size_t i = 1; i < bodyCount; ++i) {
    const Body& body = model.bodies[i];
    Eigen::Isometry3d& placement = data.bodyPlacements[i];
    placeJoint(body, data.bodyPlacements[static_cast<std::size_t>(body.parent)], placement);
    data.worldAxes[i].noalias() = placement.linear() * body.axis;
    rotateAboutAxis(placement.linear(), body, q[body.velocityIndex]);
  }
}

}  // namespace detail

void forwardKinematics(const Model& model, Data& data, const ConstVectorRef& q) {
  detail::bodyKinematics(model, data, q);
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const Frame& frame = model.frames[f];
    placeFrame(frame, data.bodyPlacements[static_cast<std::size_t>(frame.body)], data.framePlacements[f]);
  }
}

Eigen::Isometry3d framePlacement(const Model& model, const ConstVectorRef& q, int frame) {
  model.checkStateSize(q.size(), "configuration q");
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw ModelError(model.source + ": no frame of index " + std::to_string(frame) + " (the model has " +
                     std::to_string(model.frames.size()) + ")");
  const Frame& placed = model.frames[static_cast<std::size_t>(frame)];
  Eigen::Isometry3d placement;
  placeFrame(placed, chainPlacement(model, q, placed.body), placement);
  return placement;
}

}  // namespace sot::model
