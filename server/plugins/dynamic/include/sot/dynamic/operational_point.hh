// An operational point of a Dynamic entity: one frame of the model whose world placement and
// Jacobian are output signals of the entity.
#pragma once

#include <sot/graph/signal.hh>
#include <sot/model/model.hh>

#include <string>

namespace sot::dynamic {

struct OperationalPoint {
  std::string name;
  std::string target;  // as the user gave it: a rank, a joint name or a frame name
  int frame = 0;       // index in Model::frames
  graph::Output<graph::Homogeneous>* placement = nullptr;
  graph::Output<graph::Matrix>* jacobian = nullptr;
  model::Matrix6X jacobianBuffer;
  long placementComputations = 0;
  long jacobianComputations = 0;
};

// The frame `target` designates: a joint rank (0 is the free-flyer, whose body is the waist) or
// a joint name give the frame of the body that joint moves; any other word must be a frame name
// (a URDF link: RLEG_SOLE, GAZE...). Throws GraphError naming the model and the nearest names.
int resolveOperationalPoint(const model::Model& model, const std::string& target);

}  // namespace sot::dynamic
