#include <sot/model/joint_space_inertia.hh>

#include "newton_euler.hh"

namespace sot::model {

const Eigen::MatrixXd& jointSpaceInertia(const Model& model, Data& data, const ConstVectorRef& q) {
  detail::bodyKinematics(model, data, q);
  return jointSpaceInertiaAfterKinematics(model, data);
}

const Eigen::MatrixXd& jointSpaceInertiaAfterKinematics(const Model& model, Data& data) {
  jointSpaceInertiaAfterKinematics(model, data, data.inertia);
  return data.inertia;
}

void jointSpaceInertiaAfterKinematics(const Model& model, Data& data, Eigen::MatrixXd& A) {
  detail::updateBodyInertiasAndMotions(model, data);
  const std::size_t bodyCount = model.bodies.size();
  // World-frame composite inertias add up without any change of frame.
  for (std::size_t i = 0; i < bodyCount; ++i) data.compositeInertias[i] = data.bodyInertias[i];
  for (std::size_t i = bodyCount; i-- > 1;) {
    data.compositeInertias[static_cast<std::size_t>(model.bodies[i].parent)] += data.compositeInertias[i];
  }

  A.setZero(model.nv, model.nv);
  for (std::size_t i = 1; i < bodyCount; ++i) {
    const int column = model.bodies[i].velocityIndex;
    const Vector6d force = data.compositeInertias[i] * data.jointMotions[i];
    for (auto j = static_cast<int>(i); j > 0; j = model.bodies[static_cast<std::size_t>(j)].parent) {
      const auto b = static_cast<std::size_t>(j);
      const int row = model.bodies[b].velocityIndex;
      A(row, column) = A(column, row) = data.jointMotions[b].dot(force);
    }
    const Vector6d base = detail::baseGeneralisedForce(data, force);
    A.block<6, 1>(0, column) = base;
    A.block<1, 6>(column, 0) = base.transpose();
  }

  Matrix6d S = Matrix6d::Zero();
  const Eigen::Matrix3d& E = data.rpyRatesToAngularVelocity;
  S.topLeftCorner<3, 3>().setIdentity();
  S.topRightCorner<3, 3>().noalias() = SpatialInertia::skew(data.bodyPlacements[0].translation()) * E;
  S.bottomRightCorner<3, 3>() = E;
  const Matrix6d composite = data.compositeInertias[0].matrix();
  A.topLeftCorner<6, 6>().noalias() = S.transpose() * composite * S;
}

std::vector<int> inertiaTree(const Model& model) {
  std::vector<int> parents(static_cast<std::size_t>(model.nv), -1);
  for (int k = 1; k < 6; ++k) parents[static_cast<std::size_t>(k)] = k - 1;
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    const Body& body = model.bodies[i];
    const auto parent = static_cast<std::size_t>(body.parent);
    parents[static_cast<std::size_t>(body.velocityIndex)] = parent == 0 ? 5 : model.bodies[parent].velocityIndex;
  }
  return parents;
}

}  // namespace sot::model
