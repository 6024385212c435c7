// The simulator's solver against Bullet's own, in two real Bullet worlds that differ only by
// the solver: a box on the ground with a servoed arm swinging on top, so that the rows are
// servo rows, contact normals and friction pairs, sticking and sliding. The trajectories must
// be bitwise the same.
#include "multi_body_pgs_solver.hh"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "joint_servo.hh"

namespace sot::simulator {
namespace {

constexpr double kStep = 0.001;

template <typename Solver> struct BoxWithArm {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  Solver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  btMultiBody body{1, 5.0, btVector3(0.02, 0.02, 0.03), false, false};
  btBoxShape box{btVector3(0.1, 0.1, 0.05)};
  btSphereShape sphere{0.01};
  btStaticPlaneShape planeShape{btVector3(0, 0, 1), 0};
  std::unique_ptr<btRigidBody> ground;
  btMultiBodyLinkCollider baseCollider{&body, -1};
  btMultiBodyLinkCollider armCollider{&body, 0};
  std::unique_ptr<JointServo> servo;

  explicit BoxWithArm(double maxTorque) {
    world.setGravity(btVector3(0, 0, -9.81));
    btContactSolverInfo& info = world.getSolverInfo();
    info.m_numIterations = 20;
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
    configuration.setPlaneConvexMultipointIterations(4, 4);
    // An arm of 2 kg, 0.3 m from a vertical axis on top of the box.
    body.setupRevolute(0, 2.0, btVector3(0.01, 0.02, 0.02), -1, btQuaternion::getIdentity(), btVector3(0, 0, 1),
                       btVector3(0, 0, 0.06), btVector3(0.3, 0, 0), true);
    body.finalizeMultiDof();
    body.setLinearDamping(0);
    body.setAngularDamping(0);
    body.setCanSleep(false);
    body.setHasSelfCollision(false);
    body.setBaseWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.05)));
    world.addMultiBody(&body);
    btTransform pose;
    btAlignedObjectArray<btQuaternion> rotations;
    btAlignedObjectArray<btVector3> origins;
    body.forwardKinematics(rotations, origins);
    baseCollider.setCollisionShape(&box);
    baseCollider.setFriction(0.5);
    baseCollider.setWorldTransform(body.getBaseWorldTransform());
    world.addCollisionObject(&baseCollider, 1, 2);
    body.setBaseCollider(&baseCollider);
    armCollider.setCollisionShape(&sphere);
    world.addCollisionObject(&armCollider, 4, 0);
    body.getLink(0).m_collider = &armCollider;
    body.updateCollisionObjectWorldTransforms(rotations, origins);
    btRigidBody::btRigidBodyConstructionInfo groundInfo(0.0, nullptr, &planeShape);
    groundInfo.m_friction = 0.5;
    ground = std::make_unique<btRigidBody>(groundInfo);
    world.addRigidBody(ground.get(), 2, 1);
    servo = std::make_unique<JointServo>(&body, 0, maxTorque * kStep);
    world.addMultiBodyConstraint(servo.get());
  }
  ~BoxWithArm() {
    world.removeMultiBodyConstraint(servo.get());
    world.removeRigidBody(ground.get());
    world.removeCollisionObject(&armCollider);
    world.removeCollisionObject(&baseCollider);
    world.removeMultiBody(&body);
  }
  void step(double time) {
    // A swing whose reaction turns the box, first sticking, then sliding on the ground.
    const double amplitude = 0.2 + 2.0 * time;
    servo->setTargets(amplitude * std::sin(20.0 * time), 1.0, 20.0 * amplitude * std::cos(20.0 * time), 1.0);
    world.stepSimulation(kStep, 0, kStep);
  }
};

TEST(MultiBodyPgsSolverTest, IteratesBitwiseAsBulletsSolver) {
  BoxWithArm<btMultiBodyConstraintSolver> bullet(200.0);
  BoxWithArm<MultiBodyPgsSolver> ours(200.0);
  double turned = 0;
  for (int k = 0; k < 1000; ++k) {
    bullet.step(k * kStep);
    ours.step(k * kStep);
    ASSERT_EQ(bullet.body.getJointPos(0), ours.body.getJointPos(0)) << "step " << k;
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(bullet.body.getBasePos()[i], ours.body.getBasePos()[i]) << "step " << k;
      ASSERT_EQ(bullet.body.getBaseOmega()[i], ours.body.getBaseOmega()[i]) << "step " << k;
    }
    ASSERT_EQ(bullet.servo->getAppliedImpulse(0), ours.servo->getAppliedImpulse(0)) << "step " << k;
    turned = std::max(turned, std::abs(ours.body.getBaseOmega().z()));
  }
  // The box stood on the ground and the swing turned it: every kind of row was at work.
  EXPECT_NEAR(ours.body.getBasePos().z(), 0.05, 1e-3);
  EXPECT_GT(turned, 0.1);
  EXPECT_GT(bullet.dispatcher.getNumManifolds(), 0);
}

}  // namespace
}  // namespace sot::simulator
