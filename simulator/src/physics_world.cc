// The Bullet world: solver settings, gravity, the ground plane and the scene's static boxes.
#include "physics_world.hh"

#include "bullet_conversions.hh"
#include <sot/model/free_flyer.hh>

namespace sot::simulator {
namespace {

// Bullet takes the product of the two bodies' friction coefficients for a contact: the ground and
// the boxes carry 1, the feet the scene's coefficient, so that a contact has exactly that one.
constexpr double kEnvironmentFriction = 1.0;

btMultiBodyConstraintSolver* chooseSolver(const Scene& scene, std::unique_ptr<MultiBodyLcpSolver>& lcp,
                                          std::unique_ptr<MultiBodyPgsSolver>& pgs) {
  if (scene.solver == Scene::Solver::kLcp) {
    ContactCompliance compliance;
    compliance.normalStiffness = scene.contactStiffness;
    lcp = std::make_unique<MultiBodyLcpSolver>(compliance);
    return lcp.get();
  }
  pgs = std::make_unique<MultiBodyPgsSolver>();
  return pgs.get();
}

}  // namespace

PhysicsWorld::PhysicsWorld(const Scene& scene, double gravity)
    : world_(&dispatcher_, &broadphase_, chooseSolver(scene, lcp_, pgs_), &collisionConfiguration_) {
  world_.setGravity(btVector3(0, 0, -gravity));
  btContactSolverInfo& info = world_.getSolverInfo();
  info.m_numIterations = scene.solverIterations;
  info.m_erp = 0.2;
  info.m_erp2 = 0.2;
  info.m_globalCfm = 0.0;
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
}

StaticEnvironment::StaticEnvironment(PhysicsWorld& physics, const Scene& scene) : world_(physics.world()) {
  if (scene.ground) addGround(physics);
  for (const SceneBox& box : scene.boxes) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = model::rpyToRotation(box.rpy);
    pose.translation() = box.position;
    addStaticBox(box.size, pose);
  }
}

StaticEnvironment::~StaticEnvironment() {
  for (auto& rigid : statics_) world_.removeRigidBody(rigid.get());
}

// A plane at z = 0 touching a sole at several points, not one.
void StaticEnvironment::addGround(PhysicsWorld& physics) {
  physics.collisionConfiguration().setPlaneConvexMultipointIterations(4, 4);
  auto& plane = shapes_.emplace_back(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, plane.get());
  info.m_friction = kEnvironmentFriction;
  auto& rigid = statics_.emplace_back(std::make_unique<btRigidBody>(info));
  world_.addRigidBody(rigid.get(), kEnvironmentGroup, kFootGroup);
}

void StaticEnvironment::addStaticBox(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) {
  auto& shape = shapes_.emplace_back(std::make_unique<btBoxShape>(toBullet(size / 2.0)));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform = toBullet(pose);
  info.m_friction = kEnvironmentFriction;
  auto& rigid = statics_.emplace_back(std::make_unique<btRigidBody>(info));
  world_.addRigidBody(rigid.get(), kEnvironmentGroup, kFootGroup);
}

}  // namespace sot::simulator
