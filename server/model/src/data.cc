#include <sot/model/data.hh>

namespace sot::model {

Data::Data(const Model& model)
    : bodyPlacements(model.bodies.size(), Eigen::Isometry3d::Identity()),
      framePlacements(model.frames.size(), Eigen::Isometry3d::Identity()),
      worldAxes(model.bodies.size(), Eigen::Vector3d::Zero()),
      rpyRatesToAngularVelocity(Eigen::Matrix3d::Identity()),
      comJacobian(Matrix3X::Zero(3, model.nv)),
      subtreeFirstMoments(model.bodies.size(), Eigen::Vector3d::Zero()),
      inertia(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      torques(Eigen::VectorXd::Zero(model.nv)),
      bodyInertias(model.bodies.size()),
      compositeInertias(model.bodies.size()),
      jointMotions(model.bodies.size(), Vector6d::Zero()),
      velocities(model.bodies.size(), Vector6d::Zero()),
      accelerations(model.bodies.size(), Vector6d::Zero()),
      forces(model.bodies.size(), Vector6d::Zero()),
      zeroState(Eigen::VectorXd::Zero(model.nv)) {}

}  // namespace sot::model
