#include "divergence_check.hh"

#include <cmath>
#include <cstdio>

#include "robot_body.hh"

namespace sot::simulator {
namespace {

bool finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string overBound(const std::string& what, double value, const char* unit, double bound) {
  return what + " " + number(value) + " " + unit + " (bound " + number(bound) + ")";
}

}  // namespace

// A NaN fails every comparison: `!(speed <= bound)` catches it with the speeds over the bound.
std::optional<std::string> findDivergence(const btMultiBody& body, const RobotDescription& robot) {
  const btVector3& position = body.getBasePos();
  if (!finite(position)) {
    return "base position (" + number(position.x()) + ", " + number(position.y()) + ", " + number(position.z()) + ") m";
  }
  const btQuaternion& rotation = body.getWorldToBaseRot();
  if (!std::isfinite(rotation.x()) || !std::isfinite(rotation.y()) || !std::isfinite(rotation.z()) ||
      !std::isfinite(rotation.w())) {
    return "base orientation quaternion (" + number(rotation.x()) + ", " + number(rotation.y()) + ", " +
           number(rotation.z()) + ", " + number(rotation.w()) + ")";
  }
  if (const double speed = body.getBaseVel().length(); !(speed <= kDivergedBaseSpeed)) {
    return overBound("base speed", speed, "m/s", kDivergedBaseSpeed);
  }
  if (const double speed = body.getBaseOmega().length(); !(speed <= kDivergedBaseAngularSpeed)) {
    return overBound("base angular speed", speed, "rad/s", kDivergedBaseAngularSpeed);
  }
  for (const RobotJoint& joint : robot.joints) {
    const int link = RobotBody::bulletIndex(joint.link);
    if (const double angle = body.getJointPos(link); !std::isfinite(angle)) {
      return "joint " + joint.name + " position " + number(angle) + " rad";
    }
    if (const double speed = body.getJointVel(link); !(std::abs(speed) <= kDivergedJointSpeed)) {
      return overBound("joint " + joint.name + " velocity", speed, "rad/s", kDivergedJointSpeed);
    }
  }
  return std::nullopt;
}

}  // namespace sot::simulator
