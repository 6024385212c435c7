// Stack_of_vector: sout = [sin1; sin2].
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Stack_of_vector : public Entity {
 public:
  explicit Stack_of_vector(const std::string& name);

  Input<Vector> sin1{this, "sin1", "the upper part"};
  Input<Vector> sin2{this, "sin2", "the lower part"};
  Output<Vector> sout{this, "sout", "[sin1; sin2]"};
};

}  // namespace sot::core
