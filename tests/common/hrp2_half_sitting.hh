// HRP-2's half-sitting state (docs/architecture.md §5): waist at z = 0.6487, upright, then the 30 joints
// in OpenHRP order.
#pragma once

#include <Eigen/Core>

namespace sot::test {

inline Eigen::VectorXd halfSitting() {
  Eigen::VectorXd q(36);
  q << 0, 0, 0.6487, 0, 0, 0,                       //
      0, 0, -0.453786, 0.872665, -0.418879, 0,      //
      0, 0, -0.453786, 0.872665, -0.418879, 0,      //
      0, 0, 0, 0,                                   //
      0.261799, -0.17453, 0, -0.523599, 0, 0, 0.1,  //
      0.261799, 0.17453, 0, -0.523599, 0, 0, 0.1;
  return q;
}

}  // namespace sot::test
