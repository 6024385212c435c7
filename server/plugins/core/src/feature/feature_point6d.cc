#include <sot/core/feature/feature_point6d.hh>
#include <sot/core/feature/rotation_vector.hh>

namespace sot::core {

FeaturePoint6d::FeaturePoint6d(const std::string& name) : Feature(name) {
  error.dependsOn(position);
  jacobian.dependsOn(position, Jq);
  addCommand(
      "frame", {{"local|world", graph::ArgKind::Text, true}}, "print, or set, the frame in which Jq is expressed",
      [this](const graph::CommandArgs& args) {
        if (args.has(0)) setJacobianFrame(core::parseJacobianFrame(args));
        return core::jacobianFrameText(frame_);
      },
      graph::Effect::ReadsWithoutArgs);
}

void FeaturePoint6d::setJacobianFrame(JacobianFrame frame) {
  frame_ = frame;
  jacobian.invalidate();
}

const graph::Homogeneous& FeaturePoint6d::desiredPose(graph::Time t) {
  Feature* desired = desiredFeature(t);
  if (!desired) return identity_;
  auto* pointDesired = dynamic_cast<FeaturePoint6d*>(desired);
  if (!pointDesired) {
    throw graph::GraphError(this->name() + ".sdes: '" + desired->name() + "' is a " + desired->className() +
                            ", not a 6D feature (FeaturePoint6d or FeaturePoint6dRelative)");
  }
  return pointDesired->pose(t);
}

const graph::Matrix& FeaturePoint6d::localJacobian(const graph::Matrix& jacobian, const Eigen::Matrix3d& rotation,
                                                   const char* signal) {
  if (jacobian.rows() != 6) {
    throw graph::GraphError(this->name() + "." + signal + ": expected 6 rows, got " + std::to_string(jacobian.rows()));
  }
  if (frame_ == JacobianFrame::Local) return jacobian;
  localBuffer_.resize(6, jacobian.cols());
  localBuffer_.topRows<3>().noalias() = rotation.transpose() * jacobian.topRows<3>();
  localBuffer_.bottomRows<3>().noalias() = rotation.transpose() * jacobian.bottomRows<3>();
  return localBuffer_;
}

void FeaturePoint6d::computeError(graph::Vector& fullError, graph::Time t) {
  const graph::Homogeneous& M = position(t);
  const graph::Homogeneous& desired = desiredPose(t);
  fullError.resize(6);
  fullError.head<3>() = M.topRightCorner<3, 1>() - desired.topRightCorner<3, 1>();
  fullError.tail<3>() = rotationVector(desired.topLeftCorner<3, 3>().transpose() * M.topLeftCorner<3, 3>());
}

void FeaturePoint6d::computeJacobian(graph::Matrix& fullJacobian, graph::Time t) {
  const graph::Homogeneous& M = position(t);
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const graph::Homogeneous& desired = desiredPose(t);
  const Eigen::Vector3d phi = rotationVector(desired.topLeftCorner<3, 3>().transpose() * R);
  const graph::Matrix& J = localJacobian(Jq(t), R, "Jq");
  fullJacobian.resize(6, J.cols());
  fullJacobian.topRows<3>().noalias() = R * J.topRows<3>();
  fullJacobian.bottomRows<3>().noalias() = inverseRightJacobian(phi) * J.bottomRows<3>();
}

}  // namespace sot::core
