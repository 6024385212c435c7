#include <sot/model/load_urdf.hh>

#include <tinyxml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include <sot/model/model_error.hh>
#include <sot/model/spatial_inertia.hh>

namespace sot::model {
namespace {

namespace fs = std::filesystem;

struct JointElement {
  std::string name, type, parent, child;
};

// What urdfdom does not tell (document order) or does not check (tree structure).
std::vector<JointElement> readJointsInDocumentOrder(const std::string& xml, const std::string& source) {
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error()) {
    throw ModelError(source + ": not a valid URDF: " + document.ErrorDesc() + " at line " +
                     std::to_string(document.ErrorRow()));
  }
  const TiXmlElement* robot = document.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    throw ModelError(source + ": not a valid URDF: no <robot> element");

  std::set<std::string> links;
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    if (const char* name = link->Attribute("name")) links.insert(name);
  }
  std::vector<JointElement> joints;
  std::map<std::string, std::string> parentJointOf;
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const auto attribute = [&](const TiXmlElement* element, const char* name) -> std::string {
      const char* value = element ? element->Attribute(name) : nullptr;
      return value ? value : "";
    };
    JointElement j{attribute(joint, "name"), attribute(joint, "type"),
                   attribute(joint->FirstChildElement("parent"), "link"),
                   attribute(joint->FirstChildElement("child"), "link")};
    for (const std::string* link : {&j.parent, &j.child}) {
      if (!links.contains(*link)) {
        throw ModelError(source + ": joint '" + j.name + "' refers to link '" + *link + "', which does not exist");
      }
    }
    if (const auto [it, inserted] = parentJointOf.emplace(j.child, j.name); !inserted) {
      throw ModelError(source + ": link '" + j.child + "' is the child of both '" + it->second + "' and '" + j.name +
                       "': a kinematic loop, the model must be a tree");
    }
    joints.push_back(j);
  }
  std::vector<std::string> roots;
  for (const std::string& link : links) {
    if (!parentJointOf.contains(link)) roots.push_back(link);
  }
  if (roots.size() != 1) {
    std::string names;
    for (const auto& root : roots) names += (names.empty() ? "" : ", ") + root;
    throw ModelError(source + (roots.empty() ? ": no root link: the joints form a kinematic loop"
                                             : ": several root links (" + names + "): the model must be one tree"));
  }
  std::set<std::string> reached{roots.front()};
  for (bool grew = true; grew;) {
    grew = false;
    for (const JointElement& j : joints) {
      if (reached.contains(j.parent) && reached.insert(j.child).second) grew = true;
    }
  }
  for (const std::string& link : links) {
    if (!reached.contains(link)) {
      throw ModelError(source + ": link '" + link + "' cannot be reached from the root '" + roots.front() +
                       "': its joints form a kinematic loop");
    }
  }
  return joints;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z).toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

void checkMeshes(const urdf::Link& link, const std::string& source, const std::string& meshDirectory) {
  std::vector<const urdf::Geometry*> geometries;
  for (const auto& visual : link.visual_array) {
    if (visual && visual->geometry) geometries.push_back(visual->geometry.get());
  }
  for (const auto& collision : link.collision_array) {
    if (collision && collision->geometry) geometries.push_back(collision->geometry.get());
  }
  for (const urdf::Geometry* geometry : geometries) {
    const auto* mesh = dynamic_cast<const urdf::Mesh*>(geometry);
    if (!mesh) continue;
    std::string file = mesh->filename;
    if (file.starts_with("file://")) file = file.substr(7);
    if (file.starts_with("package://")) {
      throw ModelError(source + ": link '" + link.name + "': mesh '" + mesh->filename +
                       "' is a package:// URI; use a path relative to the URDF");
    }
    const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : fs::path(meshDirectory) / file;
    if (!fs::is_regular_file(path)) {
      throw ModelError(source + ": link '" + link.name + "': mesh file '" + mesh->filename + "' not found (looked at " +
                       path.string() + ")");
    }
  }
}

AxisKind axisKindOf(const Eigen::Vector3d& axis) {
  if (axis == Eigen::Vector3d::UnitX()) return AxisKind::X;
  if (axis == Eigen::Vector3d::UnitY()) return AxisKind::Y;
  if (axis == Eigen::Vector3d::UnitZ()) return AxisKind::Z;
  return AxisKind::General;
}

class ModelBuilder {
 public:
  ModelBuilder(const urdf::ModelInterface& urdf, std::vector<JointElement> joints, Model& model)
      : urdf_(urdf), joints_(std::move(joints)), model_(model) {}

  void build() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::vector<double> lower(6, -inf), upper(6, inf), velocity(6, inf), effort(6, inf);
    for (const JointElement& j : joints_) {
      if (j.type == "fixed") continue;
      if (j.type != "revolute" && j.type != "continuous") {
        throw ModelError(model_.source + ": joint '" + j.name + "' is " + j.type +
                         ": only revolute, continuous and fixed joints are supported");
      }
      rankOf_[j.name] = static_cast<int>(model_.jointNames.size()) + 1;
      model_.jointNames.push_back(j.name);
      const auto& limits = urdf_.getJoint(j.name)->limits;
      const bool bounded = j.type == "revolute" && limits;
      lower.push_back(bounded ? limits->lower : -inf);
      upper.push_back(bounded ? limits->upper : inf);
      velocity.push_back(limits && limits->velocity > 0 ? limits->velocity : inf);
      effort.push_back(limits && limits->effort > 0 ? limits->effort : inf);
    }
    model_.nq = model_.nv = 6 + static_cast<int>(model_.jointNames.size());
    model_.bodyOfRank.assign(model_.jointNames.size() + 1, 0);
    const auto toVector = [](const std::vector<double>& v) {
      return Eigen::VectorXd::Map(v.data(), static_cast<Eigen::Index>(v.size()));
    };
    model_.lowerPositionLimits = toVector(lower);
    model_.upperPositionLimits = toVector(upper);
    model_.velocityLimits = toVector(velocity);
    model_.effortLimits = toVector(effort);

    Body root;
    root.name = urdf_.getRoot()->name;
    model_.bodies.push_back(root);
    bodyInertias_.emplace_back();
    visit(root.name, 0, Eigen::Isometry3d::Identity());
    finishInertias();
  }

 private:
  void visit(const std::string& linkName, int body, const Eigen::Isometry3d& placementInBody) {
    const urdf::LinkConstSharedPtr link = urdf_.getLink(linkName);
    Frame frame{linkName, body, placementInBody, placementInBody.isApprox(Eigen::Isometry3d::Identity(), 0.0)};
    model_.frames.push_back(frame);
    if (link->inertial && link->inertial->mass > 0) addInertia(*link->inertial, body, placementInBody);
    for (const JointElement& j : joints_) {
      if (j.parent != linkName) continue;
      const urdf::JointConstSharedPtr joint = urdf_.getJoint(j.name);
      const Eigen::Isometry3d origin = placementInBody * toIsometry(joint->parent_to_joint_origin_transform);
      if (j.type == "fixed") {
        visit(j.child, body, origin);
        continue;
      }
      Body child;
      child.name = j.child;
      child.parent = body;
      child.velocityIndex = 5 + rankOf_.at(j.name);
      child.jointRotation = origin.linear();
      child.jointTranslation = origin.translation();
      child.jointRotationIsIdentity = origin.linear() == Eigen::Matrix3d::Identity();
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (axis.norm() < 1e-12) throw ModelError(model_.source + ": joint '" + j.name + "' has a zero axis");
      child.axis = axis.normalized();
      child.axisKind = axisKindOf(child.axis);
      const int index = static_cast<int>(model_.bodies.size());
      model_.bodyOfRank[static_cast<std::size_t>(rankOf_.at(j.name))] = index;
      model_.bodies.push_back(child);
      bodyInertias_.emplace_back();
      visit(j.child, index, Eigen::Isometry3d::Identity());
    }
  }

  // Accumulated about the body origin in body coordinates, reduced to the CoM at the end.
  void addInertia(const urdf::Inertial& inertial, int body, const Eigen::Isometry3d& placementInBody) {
    const Eigen::Isometry3d inertialInBody = placementInBody * toIsometry(inertial.origin);
    Eigen::Matrix3d aboutCom;
    aboutCom << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz, inertial.ixz,
        inertial.iyz, inertial.izz;
    const Eigen::Matrix3d R = inertialInBody.linear();
    bodyInertias_[static_cast<std::size_t>(body)] +=
        SpatialInertia::fromCom(inertial.mass, inertialInBody.translation(), R * aboutCom * R.transpose());
  }

  void finishInertias() {
    for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
      Body& body = model_.bodies[i];
      const SpatialInertia& I = bodyInertias_[i];
      body.mass = I.mass;
      if (I.mass > 0) {
        body.com = I.firstMoment / I.mass;
        body.inertia = I.rotational - I.mass * (body.com.squaredNorm() * Eigen::Matrix3d::Identity() -
                                                body.com * body.com.transpose());
      }
      body.subtreeMass = body.mass;
    }
    for (std::size_t i = model_.bodies.size(); i-- > 1;) {
      model_.bodies[static_cast<std::size_t>(model_.bodies[i].parent)].subtreeMass += model_.bodies[i].subtreeMass;
    }
    model_.totalMass = model_.bodies[0].subtreeMass;
  }

  const urdf::ModelInterface& urdf_;
  std::vector<JointElement> joints_;
  Model& model_;
  std::map<std::string, int> rankOf_;
  std::vector<SpatialInertia> bodyInertias_;
};

}  // namespace

Model loadUrdfString(const std::string& xml, const std::string& sourceName, const std::string& meshDirectory) {
  std::vector<JointElement> joints = readJointsInDocumentOrder(xml, sourceName);
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf) throw ModelError(sourceName + ": not a valid URDF (urdfdom rejected it; its message is above)");
  if (!meshDirectory.empty()) {
    std::vector<urdf::LinkSharedPtr> links;
    urdf->getLinks(links);
    for (const auto& link : links) checkMeshes(*link, sourceName, meshDirectory);
  }
  Model model;
  model.source = sourceName;
  ModelBuilder(*urdf, std::move(joints), model).build();
  return model;
}

Model loadUrdf(const std::string& path) {
  // A regular file of a URDF's size: a FIFO would wait for a writer, /dev/zero never ends, and
  // `dyn.load` reads it between two ticks. HRP-2's is 25 kB.
  constexpr std::uintmax_t kMaxUrdfBytes = 16u << 20;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!error && fs::exists(status) && !fs::is_regular_file(status)) {
    throw ModelError("cannot load '" + path + "': not a regular file");
  }
  if (!error && fs::is_regular_file(status) && fs::file_size(path, error) > kMaxUrdfBytes) {
    throw ModelError("cannot load '" + path + "': larger than 16 MiB, which no URDF is");
  }
  std::ifstream in(path);
  if (!in) throw ModelError("cannot open URDF file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  const fs::path directory = fs::absolute(fs::path(path)).parent_path();
  return loadUrdfString(text.str(), fs::path(path).filename().string(), directory.string());
}

}  // namespace sot::model
