// MatrixConstant: a constant matrix, sout. `resize R C` (zeros), `fill X`, `eye`,
// `set [2,2]((1,0),(0,1))`.
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class MatrixConstant : public Entity {
 public:
  explicit MatrixConstant(const std::string& name);
  void setValue(const Matrix& value);

  Output<Matrix> sout{this, "sout", "the constant"};

 private:
  Matrix value_;
};

}  // namespace sot::core
