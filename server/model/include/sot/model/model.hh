// A humanoid's kinematic tree with a free-flyer root, built once (see load_urdf.hh) and then
// only read by the algorithms, which keep their results in a Data workspace (data.hh).
//
// State (nq = nv = 6 + movable joints; 36 for HRP-2):
//   q  = [x y z roll pitch yaw, joint angles in URDF document order]
//   q̇ = the time derivative of q (the base angular part is rpy rates, not angular velocity)
// The base orientation is R = Rz(yaw)·Ry(pitch)·Rx(roll), its position (x, y, z) is the
// origin of the root body. Joint ranks count the free-flyer as joint 0, so the joint of rank
// r ≥ 1 is jointNames[r - 1] and its coordinate is q[5 + r].
#pragma once

#include <string>
#include <vector>

#include <sot/model/types.hh>

namespace sot::model {

enum class AxisKind { X, Y, Z, General };

// A rigid body: the root (the base, moved by the free-flyer) or the child of one revolute
// joint. Links attached by fixed joints are merged into the body that carries them.
struct Body {
  std::string name;       // the URDF link name
  int parent = -1;        // index in Model::bodies, always smaller than the body's; -1 for the root
  int velocityIndex = 0;  // coordinate of its joint in q and q̇ (0 for the root: its 6 coordinates)
  Eigen::Matrix3d jointRotation = Eigen::Matrix3d::Identity();  // joint frame in the parent body at q = 0
  Eigen::Vector3d jointTranslation = Eigen::Vector3d::Zero();
  bool jointRotationIsIdentity = true;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit joint axis in the body frame
  AxisKind axisKind = AxisKind::Z;
  double mass = 0;                                    // including merged links
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the CoM, body frame
  double subtreeMass = 0;                             // the body and all its descendants
};

// A named frame: every URDF link (movable or merged), fixed to a body.
struct Frame {
  std::string name;
  int body = 0;
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  // in the body frame
  bool placementIsIdentity = true;
};

class Model {
 public:
  std::string source;        // file the model came from, for messages
  std::vector<Body> bodies;  // bodies[0] is the root; parents come before children
  std::vector<Frame> frames;
  std::vector<std::string> jointNames;  // movable joints, in state order (rank r -> jointNames[r - 1])
  std::vector<int> bodyOfRank;          // body moved by the joint of each rank (rank 0: the root, 0)
  // Per state coordinate (size nq): the free-flyer's six are unbounded.
  Eigen::VectorXd lowerPositionLimits, upperPositionLimits, velocityLimits, effortLimits;
  double totalMass = 0;
  Eigen::Vector3d gravity{0, 0, -9.81};
  int nq = 6;
  int nv = 6;

  // Rank of a joint, the free-flyer counting as 0 (HRP-2: RLEG_JOINT5 -> 6). Throws ModelError
  // naming the source and the closest known name.
  int jointIndex(const std::string& name) const;
  // Index in frames of a frame (any URDF link name). Throws ModelError like jointIndex.
  int frameIndex(const std::string& name) const;
  // The body moved by the joint of rank r (rank 0: the root). Throws ModelError out of range.
  int bodyOfJoint(int rank) const;
  // Coordinate of the joint of rank r ≥ 1 in q (rank 0: the free-flyer's first, 0).
  int stateIndexOfJoint(int rank) const;
  // Throws ModelError unless the vector has nq entries; `what` names it in the message.
  void checkStateSize(Eigen::Index size, const char* what) const;
};

}  // namespace sot::model
