// The same robot as a KDL tree with the base fixed at a given placement, as the independent
// reference of the tests and benchmarks (KDL's root segment is "world").
#pragma once

#include <kdl/tree.hpp>

#include "sot/model/model.hh"

namespace sot::model::test {

struct KdlRobot {
  KDL::Tree tree;
  std::vector<std::string> segmentOfBody;  // KDL segment name of each body
};

// The base is attached by a fixed segment at `basePlacement`; bodies are added in order, so
// KDL's joint number of body i is i − 1.
KdlRobot kdlTreeFromModel(const Model& model, const Eigen::Isometry3d& basePlacement);

KDL::Frame toKdl(const Eigen::Isometry3d& placement);
Eigen::Isometry3d fromKdl(const KDL::Frame& frame);

}  // namespace sot::model::test
