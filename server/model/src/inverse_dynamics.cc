#include <sot/model/inverse_dynamics.hh>

#include "newton_euler.hh"

namespace sot::model {

const Eigen::VectorXd& inverseDynamics(const Model& model, Data& data, const ConstVectorRef& q,
                                       const ConstVectorRef& velocity, const ConstVectorRef& acceleration) {
  detail::newtonEulerPasses(model, data, q, velocity, acceleration);
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    data.torques[model.bodies[i].velocityIndex] = data.jointMotions[i].dot(data.forces[i]);
  }
  data.torques.head<6>() = detail::baseGeneralisedForce(data, data.forces[0]);
  return data.torques;
}

const Eigen::VectorXd& gravityTorques(const Model& model, Data& data, const ConstVectorRef& q) {
  return inverseDynamics(model, data, q, data.zeroState, data.zeroState);
}

}  // namespace sot::model
