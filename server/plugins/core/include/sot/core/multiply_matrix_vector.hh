// Multiply_matrix_vector: sout = sin1 · sin2, a matrix times a vector.
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Multiply_matrix_vector : public Entity {
 public:
  explicit Multiply_matrix_vector(const std::string& name);

  Input<Matrix> sin1{this, "sin1", "the matrix"};
  Input<Vector> sin2{this, "sin2", "the vector"};
  Output<Vector> sout{this, "sout", "sin1 · sin2"};
};

}  // namespace sot::core
