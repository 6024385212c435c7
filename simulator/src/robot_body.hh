#pragma once
// The robot as a Bullet multibody: the floating base and revolute links built from the robot
// description in principal inertia frames, their colliders (the scene's foot boxes, inert
// spheres elsewhere), the initial placement, and the world state of every link after each step.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "physics_world.hh"
#include <sot/simulator/robot_description.hh>
#include <sot/simulator/scene.hh>

namespace sot::simulator {

// The Bullet link frame: at the COM, along the principal axes of inertia.
struct PrincipalFrame {
  Eigen::Isometry3d fromLink = Eigen::Isometry3d::Identity();  // URDF link frame -> Bullet frame
  Eigen::Vector3d inertia = Eigen::Vector3d::Ones();
};

struct LinkState {
  Eigen::Isometry3d bulletPose = Eigen::Isometry3d::Identity();  // COM principal frame, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();            // of the COM, world
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();     // world
  Eigen::Vector3d angularMomentum = Eigen::Vector3d::Zero();     // about the COM, world
};

// The link and offset of a link's or fixed frame's URDF frame; throws std::invalid_argument
// on an unknown name.
std::pair<int, Eigen::Isometry3d> locateFrame(const RobotDescription& robot, const std::string& name);

class RobotBody {
 public:
  // Adds the multibody and its colliders to the world; throws on a massless link or a foot
  // on an unknown link.
  RobotBody(const RobotDescription& robot, const Scene& scene, btMultiBodyDynamicsWorld& world);
  ~RobotBody();
  RobotBody(const RobotBody&) = delete;
  RobotBody& operator=(const RobotBody&) = delete;

  btMultiBody& multiBody() { return *body_; }
  const btMultiBody& multiBody() const { return *body_; }
  // Bullet numbers the links after the base from 0; the description numbers the base 0.
  static int bulletIndex(int link) { return link - 1; }
  const btCollisionObject& collider(int link) const { return *colliders_[link]; }
  // The scene's feet and their links, in scene order.
  const std::vector<SceneFoot>& feet() const { return feet_; }
  const std::vector<int>& footLinks() const { return footLinks_; }

  // Joints at `positions` (description order) and at rest, the base at the scene's pose.
  void place(const std::vector<double>& positions, const Eigen::Vector3d& basePosition, const Eigen::Vector3d& baseRpy);
  // After a physics step: the current link states become the previous ones, then are read anew.
  void advanceLinkStates();

  const LinkState& link(int link) const { return links_[link]; }
  const LinkState& previousLink(int link) const { return previousLinks_[link]; }
  std::size_t linkCount() const { return links_.size(); }
  // World pose of a link's URDF frame.
  Eigen::Isometry3d linkPose(int link) const { return links_[link].bulletPose * principal_[link].fromLink.inverse(); }

 private:
  void findFeet(const Scene& scene);
  void addColliders(const Scene& scene);
  void updateLinkStates();

  const RobotDescription& robot_;
  btMultiBodyDynamicsWorld& world_;
  std::vector<PrincipalFrame> principal_;
  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;  // per link
  std::vector<int> footLinks_;
  std::vector<SceneFoot> feet_;
  std::vector<LinkState> links_, previousLinks_;
  btAlignedObjectArray<btQuaternion> scratchRotations_;
  btAlignedObjectArray<btVector3> scratchOrigins_, scratchOmega_, scratchVelocity_;
};

}  // namespace sot::simulator
