// The committed HRP-2 model and states to test the algorithms on.
#pragma once

#include <cstdlib>
#include <random>
#include <string>

#include <sot/model/load_urdf.hh>
#include "hrp2_half_sitting.hh"
#include "source_tree.hh"

namespace sot::model::test {

using sot::test::hrp2UrdfPath;

inline const Model& hrp2() {
  static const Model model = loadUrdf(hrp2UrdfPath());
  return model;
}

using sot::test::halfSitting;

// A reproducible state away from every singular or symmetric posture.
inline Eigen::VectorXd randomVector(int size, unsigned seed, double scale = 1.0) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-scale, scale);
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = uniform(generator);
  return v;
}

inline Eigen::VectorXd randomConfiguration(unsigned seed) {
  Eigen::VectorXd q = halfSitting() + randomVector(36, seed, 0.4);
  q[4] = 0.3 * q[4];  // keep the pitch away from ±π/2
  return q;
}

}  // namespace sot::model::test
