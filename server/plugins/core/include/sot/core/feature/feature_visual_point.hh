// FeatureVisualPoint: a point seen by a camera, s = (x, y) = (X/Z, Y/Z) in normalised image
// coordinates, with depth Z. J = L·Jq with the classic interaction matrix
//   L = [ −1/Z   0    x/Z   x·y     −(1+x²)   y ]
//       [  0   −1/Z   y/Z   1+y²    −x·y     −x ]
// and Jq the 6×n Jacobian [v; ω] of the camera frame, in the camera frame.
#pragma once

#include <sot/core/feature/feature.hh>

namespace sot::core {

class FeatureVisualPoint : public Feature {
 public:
  explicit FeatureVisualPoint(const std::string& name);
  const graph::Vector& value(graph::Time t) override { return xy(t); }

  graph::Input<graph::Vector> xy{this, "xy", "image point (x, y), normalised coordinates"};
  graph::Input<double> Z{this, "Z", "depth of the point in the camera frame", 1.0};
  graph::Input<graph::Matrix> Jq{this, "Jq", "6×n Jacobian [v; ω] of the camera, camera frame"};

 protected:
  void computeError(graph::Vector& fullError, graph::Time t) override;
  void computeJacobian(graph::Matrix& fullJacobian, graph::Time t) override;
};

}  // namespace sot::core
