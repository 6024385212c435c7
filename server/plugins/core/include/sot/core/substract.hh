// Substract (dynamic-graph's spelling): sout = sin1 − sin2 (vectors of the same size).
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Substract : public Entity {
 public:
  explicit Substract(const std::string& name);

  Input<Vector> sin1{this, "sin1", "the vector to subtract from"};
  Input<Vector> sin2{this, "sin2", "the vector subtracted"};
  Output<Vector> sout{this, "sout", "sin1 - sin2"};
};

}  // namespace sot::core
