// The simulator's joint servo on a one-link pendulum in a real Bullet world: dead-beat within
// one step when its torque suffices, bounded by its impulse limit otherwise; its applied
// impulse is the joint torque times the step, positive along the joint axis.
#include "joint_servo.hh"

#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace sot::simulator {
namespace {

constexpr double kStep = 0.001;
constexpr double kMass = 2.0;
constexpr double kLength = 0.5;  // joint to the link's centre of mass
constexpr double kGravity = 9.81;

// A fixed base and one link that swings about y; at angle 0 the link points along +x.
struct Pendulum {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  btMultiBody body{1, 1.0, btVector3(1, 1, 1), true, false};
  btSphereShape sphere{0.01};
  btMultiBodyLinkCollider collider{&body, 0};
  std::unique_ptr<JointServo> servo;

  explicit Pendulum(double maxTorque) {
    world.setGravity(btVector3(0, 0, -kGravity));
    world.getSolverInfo().m_numIterations = 20;
    body.setupRevolute(0, kMass, btVector3(0.01, 0.01, 0.01), -1, btQuaternion::getIdentity(), btVector3(0, 1, 0),
                       btVector3(0, 0, 0), btVector3(kLength, 0, 0), true);
    body.finalizeMultiDof();
    body.setLinearDamping(0);
    body.setAngularDamping(0);
    body.setCanSleep(false);
    world.addMultiBody(&body);
    // A servo is solved only in the island of a collider of its body.
    collider.setCollisionShape(&sphere);
    world.addCollisionObject(&collider, 1, 0);
    body.getLink(0).m_collider = &collider;
    servo = std::make_unique<JointServo>(&body, 0, maxTorque * kStep);
    world.addMultiBodyConstraint(servo.get());
  }
  ~Pendulum() {
    world.removeMultiBodyConstraint(servo.get());
    world.removeCollisionObject(&collider);
    world.removeMultiBody(&body);
  }
  void step() { world.stepSimulation(kStep, 0, kStep); }
  double angle() const { return body.getJointPos(0); }
};

constexpr double kAmpleTorque = 1e6;  // N m: never the bound here

TEST(JointServoTest, ReachesItsTargetWithinOneStepAndHoldsItAgainstGravity) {
  Pendulum pendulum(kAmpleTorque);
  pendulum.servo->setTargets(0.05, 1.0, 0.0, 1.0);
  pendulum.step();
  EXPECT_NEAR(pendulum.angle(), 0.05, 1e-9);
  for (int k = 0; k < 100; ++k) pendulum.step();
  EXPECT_NEAR(pendulum.angle(), 0.05, 1e-9);
  EXPECT_NEAR(pendulum.body.getJointVel(0), 0.0, 1e-9);
  // Rotating about +y lowers the link's end, so gravity pulls it on towards +y: the
  // servo pushes back with the torque m g l cos(0.05) about -y.
  EXPECT_NEAR(pendulum.servo->getAppliedImpulse(0) / kStep, -kMass * kGravity * kLength * std::cos(0.05), 1e-6);
}

// With both gains 1 (as btMultiBodyJointMotor) the step ends at the position target plus the
// velocity target times the step.
TEST(JointServoTest, FollowsAVelocityTarget) {
  Pendulum pendulum(kAmpleTorque);
  for (int k = 1; k <= 100; ++k) {
    pendulum.servo->setTargets(0.5 * k * kStep, 1.0, 0.5, 1.0);
    pendulum.step();
  }
  EXPECT_NEAR(pendulum.angle(), 0.05 + 0.5 * kStep, 1e-9);
  EXPECT_NEAR(pendulum.body.getJointVel(0), 0.5, 1e-9);
}

TEST(JointServoTest, ItsTorqueIsBoundedByTheEffortLimit) {
  const double limit = 0.5 * kMass * kGravity * kLength;  // half what holding the link level takes
  Pendulum pendulum(limit);
  pendulum.servo->setTargets(0.0, 1.0, 0.0, 1.0);
  pendulum.step();
  EXPECT_NEAR(pendulum.servo->getAppliedImpulse(0), -limit * kStep, 1e-12);
  for (int k = 1; k < 50; ++k) pendulum.step();
  // The link sags under the other half of its weight's torque, at nearly constant acceleration.
  const double acceleration = (kMass * kGravity * kLength - limit) / (kMass * kLength * kLength);
  EXPECT_NEAR(pendulum.angle(), 0.5 * acceleration * 0.05 * 0.05, 0.1 * 0.5 * acceleration * 0.05 * 0.05);
  EXPECT_NEAR(pendulum.servo->getAppliedImpulse(0), -limit * kStep, 1e-12);
}

}  // namespace
}  // namespace sot::simulator
