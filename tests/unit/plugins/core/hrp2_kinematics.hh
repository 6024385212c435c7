// HRP-2 from the committed URDF, and the signals the Dynamic entity would give a feature:
// the pose of a frame and its Jacobian, or the CoM and its Jacobian, at a state q.
#pragma once

#include <sot/graph/types.hh>
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/load_urdf.hh>

#include "hrp2_half_sitting.hh"
#include "source_tree.hh"

#include <cstdlib>
#include <string>

namespace sot::core::test {

inline const model::Model& hrp2() {
  static const model::Model robot = model::loadUrdf(sot::test::hrp2UrdfPath());
  return robot;
}

using sot::test::halfSitting;

class Hrp2Kinematics {
 public:
  Hrp2Kinematics() : data_(hrp2()) {}
  void update(const graph::Vector& q) { model::forwardKinematics(hrp2(), data_, q); }
  graph::Homogeneous pose(const std::string& frame) const {
    return data_.framePlacements[static_cast<std::size_t>(hrp2().frameIndex(frame))].matrix();
  }
  graph::Matrix jacobian(const std::string& frame, model::ReferenceFrame reference) const {
    model::Matrix6X J(6, hrp2().nv);
    model::frameJacobian(hrp2(), data_, hrp2().frameIndex(frame), reference, J);
    return J;
  }
  graph::Vector com() {
    model::centerOfMass(hrp2(), data_);
    return data_.com;
  }
  graph::Matrix comJacobian() { return model::centerOfMassJacobian(hrp2(), data_); }

 private:
  model::Data data_;
};

}  // namespace sot::core::test
