#include "newton_euler.hh"

#include <sot/model/free_flyer.hh>

namespace sot::model::detail {

void updateBodyInertiasAndMotions(const Model& model, Data& data) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& body = model.bodies[i];
    const Eigen::Isometry3d& placement = data.bodyPlacements[i];
    const Eigen::Matrix3d& R = placement.linear();
    // R·I·Rᵀ is symmetric: one triangle of the second product is enough.
    const Eigen::Matrix3d RI = R * body.inertia;
    Eigen::Matrix3d rotated;
    for (int r = 0; r < 3; ++r) {
      for (int c = r; c < 3; ++c) rotated(r, c) = rotated(c, r) = RI.row(r).dot(R.row(c));
    }
    data.bodyInertias[i] = SpatialInertia::fromCom(body.mass, placement * body.com, rotated);
    data.jointMotions[i].head<3>() = placement.translation().cross(data.worldAxes[i]);
    data.jointMotions[i].tail<3>() = data.worldAxes[i];
  }
}

void newtonEulerPasses(const Model& model, Data& data, const ConstVectorRef& q, const ConstVectorRef& velocity,
                       const ConstVectorRef& acceleration) {
  model.checkStateSize(velocity.size(), "velocity");
  model.checkStateSize(acceleration.size(), "acceleration");
  bodyKinematics(model, data, q);
  updateBodyInertiasAndMotions(model, data);

  const Eigen::Vector3d p = q.head<3>(), rpy = q.segment<3>(3);
  const Eigen::Vector3d pDot = velocity.head<3>(), rpyDot = velocity.segment<3>(3);
  const Eigen::Matrix3d& E = data.rpyRatesToAngularVelocity;
  const Eigen::Vector3d omega = E * rpyDot;
  const Eigen::Vector3d omegaDot =
      E * acceleration.segment<3>(3) + rpyRatesToAngularVelocityDerivative(rpy, rpyDot) * rpyDot;
  data.velocities[0] << pDot + p.cross(omega), omega;
  // Gravity enters as an upward acceleration of the base (a uniform field at every point).
  data.accelerations[0] << acceleration.head<3>() + pDot.cross(omega) + p.cross(omegaDot) - model.gravity, omegaDot;

  const std::size_t bodyCount = model.bodies.size();
  for (std::size_t i = 1; i < bodyCount; ++i) {
    const Body& body = model.bodies[i];
    const auto parent = static_cast<std::size_t>(body.parent);
    const Vector6d jointVelocity = data.jointMotions[i] * velocity[body.velocityIndex];
    data.velocities[i] = data.velocities[parent] + jointVelocity;
    data.accelerations[i] = data.accelerations[parent] + data.jointMotions[i] * acceleration[body.velocityIndex] +
                            crossMotion(data.velocities[i], jointVelocity);
  }
  for (std::size_t i = 0; i < bodyCount; ++i) {
    const SpatialInertia& I = data.bodyInertias[i];
    data.forces[i] = I * data.accelerations[i] + crossForce(data.velocities[i], I * data.velocities[i]);
  }
  for (std::size_t i = bodyCount; i-- > 1;) {
    data.forces[static_cast<std::size_t>(model.bodies[i].parent)] += data.forces[i];
  }
}

Vector6d baseGeneralisedForce(const Data& data, const Vector6d& force) {
  const Eigen::Vector3d& p = data.bodyPlacements[0].translation();
  Vector6d out;
  out << force.head<3>(), data.rpyRatesToAngularVelocity.transpose() * (force.tail<3>() - p.cross(force.head<3>()));
  return out;
}

}  // namespace sot::model::detail
