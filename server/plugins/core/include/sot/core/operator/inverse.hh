// Inverse: sout = sin⁻¹ of a rigid transformation, (R, p)⁻¹ = (Rᵀ, −Rᵀp).
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Inverse : public Entity {
 public:
  explicit Inverse(const std::string& name);

  Input<Homogeneous> sin{this, "sin", "a rigid transformation"};
  Output<Homogeneous> sout{this, "sout", "its inverse"};
};

}  // namespace sot::core
