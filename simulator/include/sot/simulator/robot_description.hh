#pragma once
// A robot read from URDF, reduced to what the simulator needs: a tree of moving links
// (parents before children), fixed frames attached to them, joints in the URDF's order.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace sot::simulator {

struct RobotLink {
  std::string name;
  int parent = -1;                                                // index in links, -1 for the root
  int joint = -1;                                                 // index in jointNames, -1 for the root
  Eigen::Isometry3d jointOrigin = Eigen::Isometry3d::Identity();  // parent frame -> this, q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                // in this link's frame
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in this link's frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, this link's axes
};

struct RobotJoint {
  std::string name;
  int link = -1;  // the link this joint moves
  double lower = 0.0, upper = 0.0, velocity = 0.0, effort = 0.0;
};

// A massless frame rigidly attached to a moving link (URDF fixed joints).
struct RobotFrame {
  std::string name;
  int link = -1;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // link frame -> this frame
};

struct RobotDescription {
  std::string name;
  std::string path;
  std::vector<RobotLink> links;  // links[0] is the root (the floating base)
  std::vector<RobotJoint> joints;
  std::vector<RobotFrame> frames;

  double totalMass() const;
  int linkIndex(const std::string& linkName) const;             // -1 if absent
  int jointIndex(const std::string& jointName) const;           // -1 if absent
  const RobotFrame* frame(const std::string& frameName) const;  // nullptr if absent
};

// Throws std::runtime_error naming the file on anything the simulator cannot use.
RobotDescription loadRobotDescription(const std::string& urdfPath);

}  // namespace sot::simulator
