// Inverse: sout = sin⁻¹ of a rigid transformation, (R, p)⁻¹ = (Rᵀ, −Rᵀp).
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Inverse : public graph::Entity {
 public:
  explicit Inverse(const std::string& name);

  graph::Input<graph::Homogeneous> sin{this, "sin", "a rigid transformation"};
  graph::Output<graph::Homogeneous> sout{this, "sout", "its inverse"};
};

}  // namespace sot::core
