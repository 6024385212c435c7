// The URDF text of a .rob robot: its first link with a geometry becomes the root (the
// virtual base links before it are dropped: the free-flyer stays implicit).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rob_file.hh"

namespace sot::tools {

// A massless frame fixed to a link (URDF: a link without inertia and a joint <name>_FIXED).
struct FixedFrame {
  std::string name;
  std::string parentLink;
  std::array<double, 3> translation{};
  std::string comment;  // written above the frame; empty for none
};

struct UrdfRobot {
  std::string text;
  std::vector<std::string> linkNames;    // the kept links, in file order
  std::vector<std::string> meshSources;  // their .rob geometry paths, same order
};

// Link names come from the geometry file names (hrp2/BODY.off -> BODY); meshes are referred
// to as meshes/<LINK>.stl. Throws std::runtime_error on a structure URDF cannot express.
UrdfRobot writeUrdf(const RobFile& rob, const std::string& robotName, const std::vector<FixedFrame>& frames,
                    const std::string& headerComment);

}  // namespace sot::tools
