// VectorConstant: a constant vector, sout. `resize N` (zeros), `fill X`, `set [3](1,2,3)`.
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class VectorConstant : public Entity {
 public:
  explicit VectorConstant(const std::string& name);
  void setValue(const Vector& value);

  Output<Vector> sout{this, "sout", "the constant"};

 private:
  Vector value_;
};

}  // namespace sot::core
