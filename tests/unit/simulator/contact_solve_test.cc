// The converged contact and servo solve (multi_body_lcp_solver.hh) against mechanics: a box on
// the ground in a real Bullet world (at rest its contact forces carry its weight under its
// centre, dropped it comes to rest, pushed it sticks or slides as Coulomb says, on a slope it
// stays), and HRP-2 standing while an arm swings (the ankle sensors quiet, their ZMP where the
// CoM's motion puts it).
#include "joint_space_inverse_inertia.hh"
#include "multi_body_lcp_solver.hh"
#include "physics_world.hh"
#include "robot_body.hh"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <vector>

#include <sot/simulator/simulation.hh>

namespace sot::simulator {
namespace {

constexpr double kStep = 0.001;
constexpr double kGravity = 9.81;

// A box of `mass` kg, 0.24 × 0.14 × 0.04 m (a sole), as a multibody without links, on a static
// plane through the origin whose normal is tilted by `slope` rad about y.
struct BoxOnGround {
  ContactCompliance compliance;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  MultiBodyLcpSolver solver{compliance};
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  btVector3 half{0.12, 0.07, 0.02};
  double mass;
  std::unique_ptr<btMultiBody> body;
  btBoxShape box{half};
  std::unique_ptr<btStaticPlaneShape> planeShape;
  std::unique_ptr<btRigidBody> ground;
  std::unique_ptr<btMultiBodyLinkCollider> collider;
  btVector3 normal;

  BoxOnGround(double massIn, double friction, double slope, double height) : mass(massIn) {
    world.setGravity(btVector3(0, 0, -kGravity));
    world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
    configuration.setPlaneConvexMultipointIterations(4, 4);
    const btQuaternion tilt(btVector3(0, 1, 0), slope);
    normal = quatRotate(tilt, btVector3(0, 0, 1));
    btVector3 inertia;
    box.calculateLocalInertia(mass, inertia);
    body = std::make_unique<btMultiBody>(0, mass, inertia, false, false);
    body->finalizeMultiDof();
    body->setLinearDamping(0);
    body->setAngularDamping(0);
    body->setCanSleep(false);
    body->setBaseWorldTransform(btTransform(tilt, normal * (half.z() + height)));
    world.addMultiBody(body.get());
    collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), -1);
    collider->setCollisionShape(&box);
    collider->setFriction(friction);
    collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    collider->setWorldTransform(body->getBaseWorldTransform());
    world.addCollisionObject(collider.get(), 1, 2);
    body->setBaseCollider(collider.get());
    planeShape = std::make_unique<btStaticPlaneShape>(normal, 0);
    btRigidBody::btRigidBodyConstructionInfo groundInfo(0.0, nullptr, planeShape.get());
    groundInfo.m_friction = 1.0;
    ground = std::make_unique<btRigidBody>(groundInfo);
    world.addRigidBody(ground.get(), 2, 1);
  }
  ~BoxOnGround() {
    world.removeRigidBody(ground.get());
    world.removeCollisionObject(collider.get());
    world.removeMultiBody(body.get());
  }
  void step(const btVector3& push = btVector3(0, 0, 0)) {
    body->addBaseForce(push);
    world.stepSimulation(kStep, 0, kStep);
    ASSERT_TRUE(solver.lastReport().converged);
    ASSERT_LT(solver.lastReport().residual, 1e-9);
  }
  btVector3 position() const { return body->getBasePos(); }
  // The force of the ground on the box in the last step, and its centre of pressure.
  btVector3 contactForce(btVector3* centre = nullptr) const {
    btVector3 force(0, 0, 0), moment(0, 0, 0);
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const double sign = manifold->getBody0() == collider.get() ? 1.0 : -1.0;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& point = manifold->getContactPoint(p);
        const btVector3 f = sign *
                            (point.m_normalWorldOnB * point.getAppliedImpulse() +
                             point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                             point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2) /
                            kStep;
        force += f;
        moment += point.getPositionWorldOnB().cross(f);
      }
    }
    if (centre) *centre = btVector3(-moment.y() / force.z(), moment.x() / force.z(), 0);
    return force;
  }
};

TEST(ContactSolveTest, ABoxAtRestCarriesItsWeightUnderItsCentre) {
  BoxOnGround rig(56.0, 1.0, 0.0, 0.0);
  for (int k = 0; k < 500; ++k) rig.step();
  btVector3 centre;
  const btVector3 force = rig.contactForce(&centre);
  EXPECT_NEAR(force.z(), 56.0 * kGravity, 1e-6 * 56.0 * kGravity);
  EXPECT_NEAR(force.x(), 0.0, 1e-6);
  EXPECT_NEAR(force.y(), 0.0, 1e-6);
  EXPECT_NEAR(centre.x(), rig.position().x(), 1e-6);
  EXPECT_NEAR(centre.y(), rig.position().y(), 1e-6);
  // Four corners, each a spring: the box sinks by its weight over their stiffness.
  EXPECT_NEAR(rig.half.z() - rig.position().z(), 56.0 * kGravity / (4 * rig.compliance.normalStiffness), 2e-6);
}

TEST(ContactSolveTest, ABoxDroppedOnTheFloorComesToRest) {
  BoxOnGround rig(5.0, 1.0, 0.0, 0.02);
  for (int k = 0; k < 1000; ++k) rig.step();
  const btVector3 settled = rig.position();
  double jitter = 0;
  btVector3 previous = settled;
  for (int k = 0; k < 2000; ++k) {
    rig.step();
    jitter = std::max(jitter, double((rig.position() - previous).length()));
    previous = rig.position();
  }
  EXPECT_LT((rig.position() - settled).length(), 1e-6) << "creeps";
  EXPECT_LT(jitter, 1e-7);
  EXPECT_NEAR(rig.contactForce().z(), 5.0 * kGravity, 1e-6 * 5.0 * kGravity);
}

// Coulomb: a horizontal push under μ m g holds the box; over it, the box slides with
// acceleration (F - μ m g) / m.
TEST(ContactSolveTest, APushedBoxSticksOrSlidesAsCoulombSays) {
  constexpr double kMass = 10.0, kFriction = 0.5, kWeight = kMass * kGravity;
  BoxOnGround holding(kMass, kFriction, 0.0, 0.0);
  for (int k = 0; k < 200; ++k) holding.step();
  const btVector3 start = holding.position();
  for (int k = 0; k < 1000; ++k) holding.step(btVector3(0.5 * kFriction * kWeight, 0, 0));
  EXPECT_LT((holding.position() - start).length(), 1e-4);  // the soles' tangential spring, no slip
  EXPECT_NEAR(holding.contactForce().x(), -0.5 * kFriction * kWeight, 1e-3 * kWeight);

  BoxOnGround sliding(kMass, kFriction, 0.0, 0.0);
  for (int k = 0; k < 200; ++k) sliding.step();
  const btVector3 push(2.0 * kFriction * kWeight, 0, 0);
  for (int k = 0; k < 100; ++k) sliding.step(push);
  const double v0 = sliding.body->getBaseVel().x();
  // Each step the friction is μ times the normal force, against the motion (the normal force
  // itself varies from step to step as the sliding box's contact points are renewed).
  for (int k = 0; k < 500; ++k) {
    sliding.step(push);
    const btVector3 force = sliding.contactForce();
    ASSERT_NEAR(force.x(), -kFriction * force.z(), 1e-6 * kWeight) << "step " << k;
  }
  const double acceleration = (sliding.body->getBaseVel().x() - v0) / (500 * kStep);
  EXPECT_NEAR(acceleration, kFriction * kGravity, 0.01 * kFriction * kGravity);
}

TEST(ContactSolveTest, ASoleOnAFiveDegreeSlopeDoesNotSlide) {
  BoxOnGround rig(56.0, 1.0, 5.0 * std::numbers::pi / 180, 0.0);
  for (int k = 0; k < 500; ++k) rig.step();
  const btVector3 start = rig.position();
  for (int k = 0; k < 5000; ++k) rig.step();
  EXPECT_LT((rig.position() - start).length(), 1e-6);
  // The ground holds the whole weight: along its normal m g cos 5°, along it m g sin 5°.
  EXPECT_NEAR(rig.contactForce().dot(rig.normal), 56.0 * kGravity * std::cos(5.0 * std::numbers::pi / 180), 1e-3);
  EXPECT_NEAR(rig.contactForce().z(), 56.0 * kGravity, 1e-3);
}

// HRP-2 in half-sitting, its right shoulder swinging 0.1 rad over 2 s (a sinusoid): what the
// ankle sensors read, against the equations of its centre of mass taken from the simulated links.
TEST(ContactSolveTest, QuietStandingWithASwingingArmKeepsTheAnkleSensorsQuiet) {
  Simulation sim(loadScene(std::string(std::getenv("SOT_SOURCE_DIR")) + "/simulator/scenes/default.scene"));
  const double weight = sim.robot().totalMass() * Simulation::kGravity;
  const int shoulder = sim.robot().jointIndex("RARM_JOINT0");
  std::vector<double> reference = sim.jointReferences();
  const double rest = reference[shoulder];
  for (int k = 0; k < 100; ++k) sim.stepControlPeriod();  // settled on the soles' springs
  std::vector<Eigen::Vector3d> com;
  std::vector<Eigen::Vector2d> zmp;
  std::vector<double> sumFz;
  double largestChange = 0;
  double previousFz[2] = {sim.sensors().forceSensors[0][2], sim.sensors().forceSensors[1][2]};
  const double start = sim.time();
  while (sim.time() < start + 2.0 - 1e-9) {
    const double t = sim.time() + Simulation::kControlPeriod - start;
    reference[shoulder] = rest - 0.05 * (1 - std::cos(std::numbers::pi * t));  // 0 to -0.1 rad and back
    sim.setJointReferences(reference);
    sim.stepControlPeriod();
    ASSERT_EQ(sim.contactSolve().unconverged, 0);
    ASSERT_LT(sim.contactSolve().residual, 1e-9);
    for (int s = 0; s < 2; ++s) {
      const double fz = sim.sensors().forceSensors[s][2];
      largestChange = std::max(largestChange, std::abs(fz - previousFz[s]));
      previousFz[s] = fz;
    }
    const AnkleLoad load = ankleLoad(sim);
    com.push_back(sim.centerOfMass());
    zmp.push_back(load.centreOfPressure);
    sumFz.push_back(load.verticalForce);
  }
  EXPECT_LT(largestChange, 1.0);
  // The ZMP of a point mass at the CoM, its acceleration by central differences of 5 ms samples.
  double worstZmp = 0, worstWeight = 0;
  for (std::size_t k = 1; k + 1 < com.size(); ++k) {
    const Eigen::Vector3d a = (com[k + 1] - 2 * com[k] + com[k - 1]) / std::pow(Simulation::kControlPeriod, 2);
    const Eigen::Vector2d model = com[k].head<2>() - com[k].z() / (Simulation::kGravity + a.z()) * a.head<2>();
    worstZmp = std::max(worstZmp, (zmp[k] - model).norm());
    worstWeight = std::max(worstWeight, std::abs(sumFz[k] - weight) / weight);
  }
  std::printf(
      "swinging arm: ankle fz changes at most %.3f N a sample, the ZMP within %.2f mm of the CoM's, "
      "sum Fz within %.3f %% of m g\n",
      largestChange, 1e3 * worstZmp, 100 * worstWeight);
  EXPECT_LT(worstZmp, 0.005);
  EXPECT_LT(worstWeight, 0.005);
}

// The servos' Delassus block from sot_model's composite rigid bodies against Bullet's
// articulated-body pass, a unit torque at each joint in turn, in a posture away from symmetry.
TEST(ContactSolveTest, TheJointBlockOfTheInverseInertiaIsBulletsOwn) {
  Scene scene = loadScene(std::string(std::getenv("SOT_SOURCE_DIR")) + "/simulator/scenes/default.scene");
  scene.baseRpy = Eigen::Vector3d(0.1, -0.2, 0.3);
  const RobotDescription robot = loadRobotDescription(scene.robot);
  PhysicsWorld physics(scene, kGravity);
  RobotBody body(robot, scene, physics.world());
  std::vector<double> posture(robot.joints.size());
  for (std::size_t j = 0; j < posture.size(); ++j) posture[j] = 0.3 * std::sin(1.7 * static_cast<double>(j));
  body.place(posture, scene.basePosition, scene.baseRpy);
  JointSpaceInverseInertia inverse(robot, body);
  inverse.update(body);
  btMultiBody& multiBody = body.multiBody();
  const int dofs = multiBody.getNumDofs() + 6;
  ASSERT_EQ(inverse.size(), dofs);
  btAlignedObjectArray<btScalar> scratchR;
  btAlignedObjectArray<btVector3> scratchV;
  btAlignedObjectArray<btMatrix3x3> scratchM;
  // Bullet's articulated inertias, for the posture (it updates them so at each step).
  multiBody.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.001, scratchR, scratchV, scratchM, false, false,
                                                                 false);
  std::vector<double> torque(dofs), response(dofs);
  double largest = 0, worst = 0;
  for (int k = 6; k < dofs; ++k) {
    std::fill(torque.begin(), torque.end(), 0.0);
    torque[k] = 1;
    multiBody.calcAccelerationDeltasMultiDof(torque.data(), response.data(), scratchR, scratchV);
    for (int i = 6; i < dofs; ++i) {
      const double ours = inverse.data()[static_cast<std::size_t>(k) * dofs + i];
      largest = std::max(largest, std::abs(response[i]));
      worst = std::max(worst, std::abs(ours - response[i]));
    }
  }
  EXPECT_GT(largest, 1.0);
  EXPECT_LT(worst, 1e-9 * largest);
}

}  // namespace
}  // namespace sot::simulator
