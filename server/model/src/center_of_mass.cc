#include <sot/model/center_of_mass.hh>

#include <sot/model/spatial_inertia.hh>

namespace sot::model {

const Eigen::Vector3d& centerOfMass(const Model& model, Data& data) {
  Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    firstMoment += model.bodies[i].mass * (data.bodyPlacements[i] * model.bodies[i].com);
  }
  data.com = firstMoment / model.totalMass;
  return data.com;
}

const Matrix3X& centerOfMassJacobian(const Model& model, Data& data) {
  const std::size_t bodyCount = model.bodies.size();
  for (std::size_t i = 0; i < bodyCount; ++i) {
    data.subtreeFirstMoments[i] = model.bodies[i].mass * (data.bodyPlacements[i] * model.bodies[i].com);
  }
  for (std::size_t i = bodyCount; i-- > 1;) {
    data.subtreeFirstMoments[static_cast<std::size_t>(model.bodies[i].parent)] += data.subtreeFirstMoments[i];
  }
  const double inverseMass = 1.0 / model.totalMass;
  data.com = data.subtreeFirstMoments[0] * inverseMass;

  Matrix3X& J = data.comJacobian;
  J.leftCols<3>().setIdentity();
  J.middleCols<3>(3).noalias() =
      -SpatialInertia::skew(data.com - data.bodyPlacements[0].translation()) * data.rpyRatesToAngularVelocity;
  // A joint moves its subtree's mass about its axis: ċ = a × (Σ m·c − m_sub·p) / M per unit rate.
  for (std::size_t i = 1; i < bodyCount; ++i) {
    const Body& body = model.bodies[i];
    J.col(body.velocityIndex) =
        data.worldAxes[i].cross(data.subtreeFirstMoments[i] - body.subtreeMass * data.bodyPlacements[i].translation()) *
        inverseMass;
  }
  return J;
}

}  // namespace sot::model
