// HRP-2 in half-sitting (DESIGN.md §7), for the walking tests.
#pragma once

#include <sot/model/load_urdf.hh>

#include "source_tree.hh"

#include <cstdlib>
#include <string>

namespace sot::pattern_generator::test {

inline std::string hrp2Urdf() { return sot::test::hrp2UrdfPath(); }

inline Eigen::VectorXd halfSitting() {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(36);
  const double leg[6] = {0, 0, -0.453786, 0.872665, -0.418879, 0};
  const double rightArm[7] = {0.261799, -0.17453, 0, -0.523599, 0, 0, 0.1};
  for (int i = 0; i < 6; ++i) q[6 + i] = q[12 + i] = leg[i];
  for (int i = 0; i < 7; ++i) q[22 + i] = q[29 + i] = rightArm[i];
  q[30] = 0.17453;
  q[2] = 0.6487;
  return q;
}

}  // namespace sot::pattern_generator::test
