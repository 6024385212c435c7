// VectorConstant: a constant vector, sout. `resize N` (zeros), `fill X`, `set [3](1,2,3)`.
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class VectorConstant : public graph::Entity {
 public:
  explicit VectorConstant(const std::string& name);
  void setValue(const graph::Vector& value);

  graph::Output<graph::Vector> sout{this, "sout", "the constant"};

 private:
  graph::Vector value_;
};

}  // namespace sot::core
