#include <sot/model/zmp.hh>

#include "newton_euler.hh"
#include <sot/model/model_error.hh>

namespace sot::model {

Eigen::Vector3d zmp(const Model& model, Data& data, const ConstVectorRef& q, const ConstVectorRef& velocity,
                    const ConstVectorRef& acceleration) {
  detail::newtonEulerPasses(model, data, q, velocity, acceleration);
  // The ground must supply the whole wrench [f; n_O]; its moment about (x, y, 0) is horizontal-free there.
  const Vector6d& wrench = data.forces[0];
  const double vertical = wrench[2];
  if (!(vertical > 1e-9 * model.totalMass)) {
    throw ModelError("no ZMP: the vertical ground reaction would be " + std::to_string(vertical) +
                     " N (the robot is not supported by the ground)");
  }
  return {-wrench[4] / vertical, wrench[3] / vertical, 0.0};
}

}  // namespace sot::model
