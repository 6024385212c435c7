#pragma once
// The Bullet world the robot lives in: the collision pipeline, the multibody PGS solver and its
// settings, gravity, and the static environment of the scene (ground plane, boxes).

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "multi_body_lcp_solver.hh"
#include "multi_body_pgs_solver.hh"
#include <sot/simulator/scene.hh>

namespace sot::simulator {

// Only the feet touch the environment; the other links' colliders touch nothing.
inline constexpr int kEnvironmentGroup = 1 << 8;
inline constexpr int kFootGroup = 1 << 9;
inline constexpr int kInertGroup = 1 << 10;

class PhysicsWorld {
 public:
  // The scene's solver, its iterations (pgs) or contact stiffness (lcp).
  PhysicsWorld(const Scene& scene, double gravity);
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  btMultiBodyDynamicsWorld& world() { return world_; }
  btDefaultCollisionConfiguration& collisionConfiguration() { return collisionConfiguration_; }
  const btCollisionDispatcher& dispatcher() const { return dispatcher_; }
  // The last physics step's contact solve, with the lcp solver; null with pgs.
  const ContactSolveReport* lastContactSolve() const { return lcp_ ? &lcp_->lastReport() : nullptr; }
  MultiBodyLcpSolver* lcpSolver() { return lcp_.get(); }

 private:
  btDefaultCollisionConfiguration collisionConfiguration_;
  btCollisionDispatcher dispatcher_{&collisionConfiguration_};
  btDbvtBroadphase broadphase_;
  std::unique_ptr<MultiBodyLcpSolver> lcp_;
  std::unique_ptr<MultiBodyPgsSolver> pgs_;
  btMultiBodyDynamicsWorld world_;
};

// The scene's ground and boxes. Made after the robot's colliders: the order of the collision
// objects decides the order of the contacts, hence the solver's arithmetic.
class StaticEnvironment {
 public:
  StaticEnvironment(PhysicsWorld& physics, const Scene& scene);
  ~StaticEnvironment();
  StaticEnvironment(const StaticEnvironment&) = delete;
  StaticEnvironment& operator=(const StaticEnvironment&) = delete;

 private:
  void addGround(PhysicsWorld& physics);
  void addStaticBox(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose);

  btMultiBodyDynamicsWorld& world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> statics_;
};

}  // namespace sot::simulator
