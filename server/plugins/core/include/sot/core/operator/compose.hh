// Compose: the rigid transformation of a 6-vector [x y z roll pitch yaw], with
// R = Rz(yaw)·Ry(pitch)·Rx(roll), the free-flyer's convention (sot::model::rpyToRotation).
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Compose : public graph::Entity {
 public:
  explicit Compose(const std::string& name);

  graph::Input<graph::Vector> sin{this, "sin", "[x y z roll pitch yaw]"};
  graph::Output<graph::Homogeneous> sout{this, "sout", "the 4×4 transformation"};
};

}  // namespace sot::core
