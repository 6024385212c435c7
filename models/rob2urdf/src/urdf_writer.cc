#include "urdf_writer.hh"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace sot::tools {
namespace {

// Shortest text that reads back to the same double, so that the output is reproducible.
std::string number(double value) {
  if (value == 0) return "0";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string triple(const std::array<double, 3>& v) { return number(v[0]) + " " + number(v[1]) + " " + number(v[2]); }

bool isIdentity(const std::array<double, 9>& r) {
  for (int i = 0; i < 9; ++i) {
    if (r[i] != (i % 4 == 0 ? 1.0 : 0.0)) return false;
  }
  return true;
}

std::string linkNameOf(const RobLink& link) {
  if (link.geometry.empty()) {
    throw std::runtime_error("link '" + link.name + "' has no geometry: its URDF link name is unknown");
  }
  return std::filesystem::path(link.geometry).stem().string();
}

void writeLink(std::ostringstream& out, const RobLink& link, const std::string& name) {
  const auto& I = link.inertia;
  // The .rob matrices are symmetric up to the last printed digit; URDF stores one triangle.
  const auto mean = [&](int a, int b) { return number(0.5 * (I[a] + I[b])); };
  out << "  <link name=\"" << name << "\">\n"
      << "    <inertial>\n"
      << "      <origin xyz=\"" << triple(link.com) << "\" rpy=\"0 0 0\"/>\n"
      << "      <mass value=\"" << number(link.mass) << "\"/>\n"
      << "      <inertia ixx=\"" << number(I[0]) << "\" ixy=\"" << mean(1, 3) << "\" ixz=\"" << mean(2, 6)
      << "\" iyy=\"" << number(I[4]) << "\" iyz=\"" << mean(5, 7) << "\" izz=\"" << number(I[8]) << "\"/>\n"
      << "    </inertial>\n";
  for (const char* element : {"visual", "collision"}) {
    out << "    <" << element << ">\n"
        << "      <geometry><mesh filename=\"meshes/" << name << ".stl\"/></geometry>\n"
        << "    </" << element << ">\n";
  }
  out << "  </link>\n";
}

void writeJoint(std::ostringstream& out, const RobLink& link, const std::string& parent, const std::string& child) {
  if (link.jointType != 'r') {
    throw std::runtime_error("joint '" + link.name + "' is not revolute: only revolute joints are converted");
  }
  if (!isIdentity(link.parentRotation)) {
    throw std::runtime_error("joint '" + link.name + "' has a rotated Tparent: only translations are converted");
  }
  constexpr double degree = std::numbers::pi / 180.0;
  out << "  <joint name=\"" << link.name << "\" type=\"revolute\">\n"
      << "    <parent link=\"" << parent << "\"/>\n"
      << "    <child link=\"" << child << "\"/>\n"
      << "    <origin xyz=\"" << triple(link.parentTranslation) << "\" rpy=\"0 0 0\"/>\n"
      << "    <axis xyz=\"" << triple(link.axis) << "\"/>\n"
      << "    <limit lower=\"" << number(link.qMinDeg * degree) << "\" upper=\"" << number(link.qMaxDeg * degree)
      << "\" effort=\"" << number(link.torqueMax) << "\" velocity=\"" << number(link.velocityMax) << "\"/>\n"
      << "  </joint>\n";
}

void writeFrame(std::ostringstream& out, const FixedFrame& frame) {
  if (!frame.comment.empty()) out << "  <!-- " << frame.comment << " -->\n";
  out << "  <link name=\"" << frame.name << "\"/>\n"
      << "  <joint name=\"" << frame.name << "_FIXED\" type=\"fixed\">\n"
      << "    <parent link=\"" << frame.parentLink << "\"/>\n"
      << "    <child link=\"" << frame.name << "\"/>\n"
      << "    <origin xyz=\"" << triple(frame.translation) << "\" rpy=\"0 0 0\"/>\n"
      << "  </joint>\n";
}

}  // namespace

UrdfRobot writeUrdf(const RobFile& rob, const std::string& robotName, const std::vector<FixedFrame>& frames,
                    const std::string& headerComment) {
  std::size_t root = 0;
  while (root < rob.links.size() && rob.links[root].geometry.empty()) ++root;
  if (root == rob.links.size()) throw std::runtime_error("no link has a geometry: nothing to convert");
  for (std::size_t i = 1; i <= root; ++i) {
    if (rob.links[i].parent != static_cast<int>(i) - 1) {
      throw std::runtime_error("the virtual links before '" + rob.links[root].name + "' are not a chain");
    }
  }

  UrdfRobot robot;
  std::vector<std::string> names(rob.links.size());
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<!-- " << headerComment << " -->\n<robot name=\"" << robotName << "\">\n";
  for (std::size_t i = root; i < rob.links.size(); ++i) {
    const RobLink& link = rob.links[i];
    names[i] = linkNameOf(link);
    if (i != root) {
      if (link.parent < static_cast<int>(root)) {
        throw std::runtime_error("link '" + link.name + "' hangs from a virtual base link");
      }
      writeJoint(out, link, names[static_cast<std::size_t>(link.parent)], names[i]);
    }
    writeLink(out, link, names[i]);
    robot.linkNames.push_back(names[i]);
    robot.meshSources.push_back(link.geometry);
  }
  for (const FixedFrame& frame : frames) writeFrame(out, frame);
  out << "</robot>\n";
  robot.text = out.str();
  return robot;
}

}  // namespace sot::tools
