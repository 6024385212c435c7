// Multiply_of_homogeneous: sout = sin1 · sin2, the composition of two rigid transformations
// (the pose of a frame given in another frame's coordinates).
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Multiply_of_homogeneous : public Entity {
 public:
  explicit Multiply_of_homogeneous(const std::string& name);

  Input<Homogeneous> sin1{this, "sin1", "the left transformation"};
  Input<Homogeneous> sin2{this, "sin2", "the right transformation"};
  Output<Homogeneous> sout{this, "sout", "sin1 · sin2"};
};

}  // namespace sot::core
