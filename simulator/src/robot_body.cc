// The robot's multibody: built from the robot description, given colliders, placed, and read
// back as link states after each step.
#include "robot_body.hh"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "bullet_conversions.hh"
#include <sot/model/free_flyer.hh>

namespace sot::simulator {
namespace {

PrincipalFrame principalFrame(const RobotLink& link) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(link.inertia);
  Eigen::Matrix3d axes = eigen.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  PrincipalFrame frame;
  frame.fromLink.linear() = axes;
  frame.fromLink.translation() = link.com;
  frame.inertia = eigen.eigenvalues().cwiseMax(1e-9);
  return frame;
}

}  // namespace

std::pair<int, Eigen::Isometry3d> locateFrame(const RobotDescription& robot, const std::string& name) {
  if (const int link = robot.linkIndex(name); link >= 0) return {link, Eigen::Isometry3d::Identity()};
  if (const RobotFrame* frame = robot.frame(name)) return {frame->link, frame->offset};
  throw std::invalid_argument("no link or frame '" + name + "' in " + robot.path);
}

RobotBody::RobotBody(const RobotDescription& robot, const Scene& scene, btMultiBodyDynamicsWorld& world)
    : robot_(robot), world_(world) {
  const int linkCount = static_cast<int>(robot.links.size());
  for (const RobotLink& link : robot.links) {
    if (link.mass <= 0.0) throw std::runtime_error(robot.path + ": link '" + link.name + "' has no mass");
    principal_.push_back(principalFrame(link));
  }
  findFeet(scene);
  // Bullet wants diagonal inertias: axes, pivots and offsets are expressed in the principal frames.
  body_ =
      std::make_unique<btMultiBody>(linkCount - 1, robot.links[0].mass, toBullet(principal_[0].inertia), false, false);
  for (int i = 1; i < linkCount; ++i) {
    const RobotLink& link = robot.links[i];
    const PrincipalFrame& parent = principal_[link.parent];
    const PrincipalFrame& self = principal_[i];
    const Eigen::Matrix3d parentToSelf =
        (parent.fromLink.linear().transpose() * link.jointOrigin.linear() * self.fromLink.linear()).transpose();
    const Eigen::Quaterniond rotation(parentToSelf);
    body_->setupRevolute(bulletIndex(i), link.mass, toBullet(self.inertia), bulletIndex(link.parent),
                         btQuaternion(rotation.x(), rotation.y(), rotation.z(), rotation.w()),
                         toBullet(self.fromLink.linear().transpose() * link.axis),
                         toBullet(parent.fromLink.inverse() * link.jointOrigin.translation()),
                         toBullet(self.fromLink.linear().transpose() * link.com), true);
  }
  body_->finalizeMultiDof();
  body_->setCanSleep(false);
  body_->setHasSelfCollision(false);
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  // Bullet clamps each velocity coordinate at 100 (rad/s, m/s) in its constraint solves, which
  // pins a blown-up joint at the clamp instead of showing it to the divergence check.
  body_->setMaxCoordinateVelocity(std::numeric_limits<btScalar>::infinity());
  world_.addMultiBody(body_.get());
  addColliders(scene);
}

RobotBody::~RobotBody() {
  for (auto& collider : colliders_) world_.removeCollisionObject(collider.get());
  world_.removeMultiBody(body_.get());
}

void RobotBody::findFeet(const Scene& scene) {
  for (const SceneFoot& foot : scene.feet) {
    const int link = robot_.linkIndex(foot.link);
    if (link < 0) throw SceneError(scene.path, foot.line, "foot: no link '" + foot.link + "' in " + robot_.path);
    footLinks_.push_back(link);
    feet_.push_back(foot);
  }
}

void RobotBody::addColliders(const Scene& scene) {
  const int linkCount = static_cast<int>(robot_.links.size());
  colliders_.resize(linkCount);
  for (int i = 0; i < linkCount; ++i) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), bulletIndex(i));
    const auto foot = std::find(footLinks_.begin(), footLinks_.end(), i);
    if (foot != footLinks_.end()) {
      const SceneFoot& box = feet_[foot - footLinks_.begin()];
      auto& boxShape = shapes_.emplace_back(std::make_unique<btBoxShape>(toBullet(box.size / 2.0)));
      auto compound = std::make_unique<btCompoundShape>();
      Eigen::Isometry3d boxPose = Eigen::Isometry3d::Identity();
      boxPose.translation() = box.center;
      compound->addChildShape(toBullet(principal_[i].fromLink.inverse() * boxPose), boxShape.get());
      collider->setCollisionShape(compound.get());
      shapes_.push_back(std::move(compound));
      collider->setFriction(scene.friction);
      // The converged solve makes a sole a spring in every direction: a contact point keeps
      // where it first touched while it sticks, and its friction rows pull it back there.
      if (scene.solver == Scene::Solver::kLcp) {
        collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
      }
      world_.addCollisionObject(collider.get(), kFootGroup, kEnvironmentGroup);
    } else {
      // Bullet silently skips motors of links without a collider: give every link one.
      auto& sphere = shapes_.emplace_back(std::make_unique<btSphereShape>(0.01));
      collider->setCollisionShape(sphere.get());
      world_.addCollisionObject(collider.get(), kInertGroup, 0);
    }
    if (i == 0) {
      body_->setBaseCollider(collider.get());
    } else {
      body_->getLink(bulletIndex(i)).m_collider = collider.get();
    }
    colliders_[i] = std::move(collider);
  }
}

void RobotBody::place(const std::vector<double>& positions, const Eigen::Vector3d& basePosition,
                      const Eigen::Vector3d& baseRpy) {
  for (std::size_t j = 0; j < positions.size(); ++j) {
    body_->setJointPos(bulletIndex(robot_.joints[j].link), positions[j]);
    body_->setJointVel(bulletIndex(robot_.joints[j].link), 0.0);
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = model::rpyToRotation(baseRpy);
  base.translation() = basePosition;
  body_->setBaseWorldTransform(toBullet(base * principal_[0].fromLink));
  body_->setBaseVel(btVector3(0, 0, 0));
  body_->setBaseOmega(btVector3(0, 0, 0));
  body_->forwardKinematics(scratchRotations_, scratchOrigins_);
  body_->updateCollisionObjectWorldTransforms(scratchRotations_, scratchOrigins_);
  links_.resize(robot_.links.size());
  updateLinkStates();
  previousLinks_ = links_;
}

void RobotBody::advanceLinkStates() {
  std::swap(previousLinks_, links_);
  updateLinkStates();
}

void RobotBody::updateLinkStates() {
  const int linkCount = static_cast<int>(robot_.links.size());
  body_->forwardKinematics(scratchRotations_, scratchOrigins_);
  scratchOmega_.resize(linkCount);
  scratchVelocity_.resize(linkCount);
  body_->compTreeLinkVelocities(&scratchOmega_[0], &scratchVelocity_[0]);
  for (int i = 0; i < linkCount; ++i) {
    LinkState& state = links_[i];
    state.bulletPose =
        toEigen(i == 0 ? body_->getBaseWorldTransform() : body_->getLink(bulletIndex(i)).m_cachedWorldTransform);
    const Eigen::Matrix3d& rotation = state.bulletPose.linear();
    state.velocity = rotation * toEigen(scratchVelocity_[i]);
    state.angularVelocity = rotation * toEigen(scratchOmega_[i]);
    state.angularMomentum =
        rotation * principal_[i].inertia.asDiagonal() * rotation.transpose() * state.angularVelocity;
  }
}

}  // namespace sot::simulator
