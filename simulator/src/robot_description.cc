#include <sot/simulator/robot_description.hh>

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <functional>
#include <numeric>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace sot::simulator {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translation() << pose.position.x, pose.position.y, pose.position.z;
  transform.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                           .normalized()
                           .toRotationMatrix();
  return transform;
}

// urdfdom keeps joints in a map; the declaration order is the robot's joint order.
std::vector<std::string> jointNamesInFileOrder(const std::string& xml) {
  std::vector<std::string> names;
  const std::regex jointTag(R"(<joint\b[^>]*\bname\s*=\s*["']([^"']+)["'])");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), jointTag); it != std::sregex_iterator(); ++it) {
    names.push_back((*it)[1].str());
  }
  return names;
}

}  // namespace

double RobotDescription::totalMass() const {
  return std::accumulate(links.begin(), links.end(), 0.0,
                         [](double sum, const RobotLink& link) { return sum + link.mass; });
}

int RobotDescription::linkIndex(const std::string& linkName) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == linkName) return static_cast<int>(i);
  }
  return -1;
}

int RobotDescription::jointIndex(const std::string& jointName) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == jointName) return static_cast<int>(i);
  }
  return -1;
}

const RobotFrame* RobotDescription::frame(const std::string& frameName) const {
  for (const RobotFrame& candidate : frames) {
    if (candidate.name == frameName) return &candidate;
  }
  return nullptr;
}

RobotDescription loadRobotDescription(const std::string& urdfPath) {
  std::ifstream file(urdfPath);
  if (!file) throw std::runtime_error(urdfPath + ": cannot open the robot's URDF");
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string xml = buffer.str();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw std::runtime_error(urdfPath + ": not a valid URDF");
  const auto fail = [&](const std::string& what) { throw std::runtime_error(urdfPath + ": " + what); };

  RobotDescription robot;
  robot.name = model->getName();
  robot.path = urdfPath;
  const std::vector<std::string> fileOrder = jointNamesInFileOrder(xml);

  // Depth first from the root, children in file order, so that parents come first.
  std::function<void(const urdf::LinkConstSharedPtr&, int, const Eigen::Isometry3d&)> visit =
      [&](const urdf::LinkConstSharedPtr& link, int movingParent, const Eigen::Isometry3d& offset) {
        int self = movingParent;
        const urdf::JointConstSharedPtr& joint = link->parent_joint;
        const bool moving = !joint || joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS;
        if (joint && !moving && joint->type != urdf::Joint::FIXED) {
          fail("joint '" + joint->name + "': only revolute, continuous and fixed joints are supported");
        }
        if (moving) {
          RobotLink entry;
          entry.name = link->name;
          entry.parent = movingParent;
          if (joint) {
            entry.jointOrigin = offset * toIsometry(joint->parent_to_joint_origin_transform);
            entry.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
          }
          if (link->inertial) {
            const urdf::Inertial& inertial = *link->inertial;
            const Eigen::Isometry3d inertialFrame = toIsometry(inertial.origin);
            Eigen::Matrix3d tensor;
            tensor << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz, inertial.ixz,
                inertial.iyz, inertial.izz;
            entry.mass = inertial.mass;
            entry.com = inertialFrame.translation();
            entry.inertia = inertialFrame.linear() * tensor * inertialFrame.linear().transpose();
          }
          robot.links.push_back(entry);
          self = static_cast<int>(robot.links.size()) - 1;
          if (joint) {
            RobotJoint jointEntry;
            jointEntry.name = joint->name;
            jointEntry.link = self;
            if (joint->limits) {
              jointEntry.lower = joint->limits->lower;
              jointEntry.upper = joint->limits->upper;
              jointEntry.velocity = joint->limits->velocity;
              jointEntry.effort = joint->limits->effort;
            }
            if (joint->type == urdf::Joint::CONTINUOUS || jointEntry.lower >= jointEntry.upper) {
              jointEntry.lower = -std::numeric_limits<double>::infinity();
              jointEntry.upper = std::numeric_limits<double>::infinity();
            }
            if (jointEntry.effort <= 0.0) fail("joint '" + joint->name + "' has no effort limit");
            robot.joints.push_back(jointEntry);
          }
        } else {
          const Eigen::Isometry3d frameOffset = offset * toIsometry(joint->parent_to_joint_origin_transform);
          if (link->inertial && link->inertial->mass > 0.0) {
            fail("link '" + link->name + "' on fixed joint '" + joint->name + "' has mass; merge it into its parent");
          }
          robot.frames.push_back({link->name, movingParent, frameOffset});
        }
        const Eigen::Isometry3d childOffset = moving ? Eigen::Isometry3d::Identity() : robot.frames.back().offset;
        std::vector<urdf::LinkSharedPtr> children = link->child_links;
        const auto orderOf = [&](const urdf::LinkSharedPtr& child) {
          return std::find(fileOrder.begin(), fileOrder.end(), child->parent_joint->name) - fileOrder.begin();
        };
        std::sort(children.begin(), children.end(),
                  [&](const auto& a, const auto& b) { return orderOf(a) < orderOf(b); });
        for (const urdf::LinkSharedPtr& child : children) visit(child, self, childOffset);
      };
  visit(model->getRoot(), -1, Eigen::Isometry3d::Identity());

  // Expose the joints in the order the URDF declares them.
  std::sort(robot.joints.begin(), robot.joints.end(), [&](const RobotJoint& a, const RobotJoint& b) {
    return std::find(fileOrder.begin(), fileOrder.end(), a.name) <
           std::find(fileOrder.begin(), fileOrder.end(), b.name);
  });
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    robot.links[robot.joints[j].link].joint = static_cast<int>(j);
  }
  if (robot.links.empty() || robot.links[0].mass <= 0.0) fail("the root link needs a mass");
  return robot;
}

}  // namespace sot::simulator
