// Add: sout = sin1 + sin2 (vectors of the same size).
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Add : public Entity {
 public:
  explicit Add(const std::string& name);

  Input<Vector> sin1{this, "sin1", "first term"};
  Input<Vector> sin2{this, "sin2", "second term"};
  Output<Vector> sout{this, "sout", "sin1 + sin2"};
};

}  // namespace sot::core
