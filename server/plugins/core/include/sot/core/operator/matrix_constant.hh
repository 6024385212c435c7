// MatrixConstant: a constant matrix, sout. `resize R C` (zeros), `fill X`, `eye`,
// `set [2,2]((1,0),(0,1))`.
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class MatrixConstant : public graph::Entity {
 public:
  explicit MatrixConstant(const std::string& name);
  void setValue(const graph::Matrix& value);

  graph::Output<graph::Matrix> sout{this, "sout", "the constant"};

 private:
  graph::Matrix value_;
};

}  // namespace sot::core
