// Klampt's robot format (.rob): one keyword per line, then its values; a line ending in
// a backslash continues on the next one. Only what the URDF conversion needs is kept.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sot::tools {

struct RobLink {
  std::string name;  // the .rob link name (a joint name such as RLEG_JOINT0)
  int parent = -1;   // index in RobFile::links, -1 for the root
  std::array<double, 3> axis{};
  char jointType = 'r';  // 'r' revolute, 'p' prismatic
  std::array<double, 9> parentRotation{};
  std::array<double, 3> parentTranslation{};
  double qMinDeg = 0, qMaxDeg = 0;
  std::string geometry;  // mesh path as written in the file, empty for virtual links
  double mass = 0;
  std::array<double, 3> com{};
  std::array<double, 9> inertia{};  // row-major, about the CoM, link frame
  double torqueMax = 0, velocityMax = 0;
};

struct RobFile {
  std::vector<RobLink> links;
};

// Throws std::runtime_error naming the file and the keyword at fault.
RobFile readRobFile(const std::string& path);

}  // namespace sot::tools
