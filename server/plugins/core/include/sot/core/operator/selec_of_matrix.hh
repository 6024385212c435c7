// Selec_of_matrix: sout = the block of rows [ROWMIN, ROWMAX) and columns [COLMIN, COLMAX) of
// sin (`selec ROWMIN ROWMAX COLMIN COLMAX`). Until `selec` is called the whole matrix passes.
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Selec_of_matrix : public graph::Entity {
 public:
  explicit Selec_of_matrix(const std::string& name);
  void select(long rowFirst, long rowEnd, long colFirst, long colEnd);

  graph::Input<graph::Matrix> sin{this, "sin", "the matrix"};
  graph::Output<graph::Matrix> sout{this, "sout", "the selected block"};

 private:
  long rowFirst_ = 0;
  long rowEnd_ = -1;  // -1: to the end
  long colFirst_ = 0;
  long colEnd_ = -1;
};

}  // namespace sot::core
