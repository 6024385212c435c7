#include <sot/model/frame_jacobian.hh>

#include <sot/model/model_error.hh>
#include <sot/model/spatial_inertia.hh>

namespace sot::model {

void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame reference, Matrix6X& J) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size())) {
    throw ModelError("frame index " + std::to_string(frame) + " out of range in " + model.source + " (" +
                     std::to_string(model.frames.size()) + " frames)");
  }
  if (J.cols() != model.nv) J.resize(6, model.nv);
  J.setZero();
  const Eigen::Isometry3d& placement = data.framePlacements[static_cast<std::size_t>(frame)];
  const Eigen::Vector3d& origin = placement.translation();
  // World, or the frame's own axes: both blocks are rotated by Rᵀ.
  const Eigen::Matrix3d toFrame = reference == ReferenceFrame::Local ? Eigen::Matrix3d(placement.linear().transpose())
                                                                     : Eigen::Matrix3d::Identity();

  // Base: v = ṗ + ω × (o − p), ω = E·rpẏ.
  const Eigen::Matrix3d& E = data.rpyRatesToAngularVelocity;
  const Eigen::Vector3d lever = origin - data.bodyPlacements[0].translation();
  J.block<3, 3>(0, 0) = toFrame;
  J.block<3, 3>(0, 3).noalias() = toFrame * (-SpatialInertia::skew(lever) * E);
  J.block<3, 3>(3, 3).noalias() = toFrame * E;

  for (int i = model.frames[static_cast<std::size_t>(frame)].body; i > 0;
       i = model.bodies[static_cast<std::size_t>(i)].parent) {
    const auto b = static_cast<std::size_t>(i);
    const Eigen::Vector3d& axis = data.worldAxes[b];
    const int column = model.bodies[b].velocityIndex;
    J.col(column).head<3>().noalias() = toFrame * axis.cross(origin - data.bodyPlacements[b].translation());
    J.col(column).tail<3>().noalias() = toFrame * axis;
  }
}

}  // namespace sot::model
