#include <sot/core/feature/feature_point6d_relative.hh>
#include <sot/core/feature/rotation_vector.hh>

namespace sot::core {

FeaturePoint6dRelative::FeaturePoint6dRelative(const std::string& name) : FeaturePoint6d(name) {
  error.dependsOn(positionRef);
  jacobian.dependsOn(positionRef, JqRef);
}

const graph::Homogeneous& FeaturePoint6dRelative::pose(graph::Time t) {
  const graph::Homogeneous& M = position(t);
  const graph::Homogeneous& Mref = positionRef(t);
  const Eigen::Matrix3d RrefT = Mref.topLeftCorner<3, 3>().transpose();
  relative_.topLeftCorner<3, 3>() = RrefT * M.topLeftCorner<3, 3>();
  relative_.topRightCorner<3, 1>() = RrefT * (M.topRightCorner<3, 1>() - Mref.topRightCorner<3, 1>());
  return relative_;
}

void FeaturePoint6dRelative::computeError(graph::Vector& fullError, graph::Time t) {
  const graph::Homogeneous relative = pose(t);
  const graph::Homogeneous& desired = desiredPose(t);
  fullError.resize(6);
  fullError.head<3>() = relative.topRightCorner<3, 1>() - desired.topRightCorner<3, 1>();
  fullError.tail<3>() = rotationVector(desired.topLeftCorner<3, 3>().transpose() * relative.topLeftCorner<3, 3>());
}

void FeaturePoint6dRelative::computeJacobian(graph::Matrix& fullJacobian, graph::Time t) {
  const graph::Homogeneous relative = pose(t);
  const Eigen::Matrix3d Rrel = relative.topLeftCorner<3, 3>();
  const Eigen::Vector3d prel = relative.topRightCorner<3, 1>();
  const Eigen::Matrix3d R = position(t).topLeftCorner<3, 3>();
  const Eigen::Matrix3d Rref = positionRef(t).topLeftCorner<3, 3>();
  const graph::Homogeneous& desired = desiredPose(t);
  const Eigen::Vector3d phi = rotationVector(desired.topLeftCorner<3, 3>().transpose() * Rrel);

  // localJacobian reuses one buffer: copy the reference point's before converting Jq.
  localRef_ = localJacobian(JqRef(t), Rref, "JqRef");
  const graph::Matrix& J = localJacobian(Jq(t), R, "Jq");
  if (localRef_.cols() != J.cols()) {
    throw graph::GraphError(this->name() + ".jacobian: Jq has " + std::to_string(J.cols()) + " columns, JqRef has " +
                            std::to_string(localRef_.cols()));
  }
  fullJacobian.resize(6, J.cols());
  // ṗ_rel = R_rel·v − v_ref + [p_rel]×·ω_ref, ω_rel = ω − R_relᵀ·ω_ref (local frames).
  fullJacobian.topRows<3>().noalias() = Rrel * J.topRows<3>();
  fullJacobian.topRows<3>() -= localRef_.topRows<3>();
  fullJacobian.topRows<3>().noalias() += skew(prel) * localRef_.bottomRows<3>();
  const Eigen::Matrix3d Jinv = inverseRightJacobian(phi);
  fullJacobian.bottomRows<3>().noalias() = Jinv * J.bottomRows<3>();
  fullJacobian.bottomRows<3>().noalias() -= (Jinv * Rrel.transpose()) * localRef_.bottomRows<3>();
}

}  // namespace sot::core
