// Selec_of_vector: sout = sin[MIN, MAX), the entries MIN to MAX − 1 (`selec MIN MAX`).
// Until `selec` is called the whole vector passes.
#pragma once

#include <sot/graph/entity.hh>

namespace sot::core {

class Selec_of_vector : public graph::Entity {
 public:
  explicit Selec_of_vector(const std::string& name);
  // 0 ≤ first ≤ end.
  void select(long first, long end);

  graph::Input<graph::Vector> sin{this, "sin", "the vector"};
  graph::Output<graph::Vector> sout{this, "sout", "the selected entries"};

 private:
  long first_ = 0;
  long end_ = -1;  // -1: to the end
};

}  // namespace sot::core
