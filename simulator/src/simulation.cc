#include "sot/simulator/simulation.hh"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "joint_servo.hh"
#include "multi_body_pgs_solver.hh"
#include "sot/simulator/person.hh"

namespace sot::simulator {
namespace {

// Only the feet touch the environment; the other links' colliders touch nothing.
constexpr int kEnvironmentGroup = 1 << 8;
constexpr int kFootGroup = 1 << 9;
constexpr int kInertGroup = 1 << 10;
// Bullet takes the product of the two bodies' friction coefficients for a contact: the ground and
// the boxes carry 1, the feet the scene's coefficient, so that a contact has exactly that one.
constexpr double kEnvironmentFriction = 1.0;

btVector3 toBullet(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform toBullet(const Eigen::Isometry3d& transform) {
  const Eigen::Quaterniond q(transform.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), toBullet(transform.translation()));
}

Eigen::Isometry3d toEigen(const btTransform& transform) {
  const btQuaternion q = transform.getRotation();
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  result.translation() = toEigen(transform.getOrigin());
  return result;
}

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2))),
          std::atan2(r(1, 0), r(0, 0))};
}

// The Bullet link frame: at the COM, along the principal axes of inertia.
struct PrincipalFrame {
  Eigen::Isometry3d fromLink = Eigen::Isometry3d::Identity();  // URDF link frame -> Bullet frame
  Eigen::Vector3d inertia = Eigen::Vector3d::Ones();
};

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

struct LinkState {
  Eigen::Isometry3d bulletPose = Eigen::Isometry3d::Identity();  // COM principal frame, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();            // of the COM, world
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();     // world
  Eigen::Vector3d angularMomentum = Eigen::Vector3d::Zero();     // about the COM, world
};

struct ActiveWrench {
  int link;
  Eigen::Vector3d point;  // in the link's URDF frame
  Eigen::Vector3d force, torque;
  double start, end;
};

struct ForceSensor {
  int link;
  Eigen::Isometry3d offset;  // link URDF frame -> sensor frame
  int foot;                  // index in feet for an ankle sensor, -1 for a wrist sensor
  std::vector<int> subtree;  // links beyond a wrist sensor
};

struct Person {
  PersonSpring spring;
  int link;
  Eigen::Vector3d point;  // in the link's URDF frame
  Eigen::Vector3d lastForce = Eigen::Vector3d::Zero();
};

ReferenceGuard guardFor(const RobotDescription& robot) {
  std::vector<std::string> names;
  std::vector<double> lower, upper;
  for (const RobotJoint& joint : robot.joints) {
    names.push_back(joint.name);
    lower.push_back(joint.lower);
    upper.push_back(joint.upper);
  }
  return ReferenceGuard(names, lower, upper);
}

}  // namespace

struct Simulation::Impl {
  RobotDescription robot;
  Scene scene;
  std::vector<std::string> jointNames;
  std::vector<PrincipalFrame> principal;
  std::vector<double> inertMass;

  btDefaultCollisionConfiguration collisionConfiguration;
  btCollisionDispatcher dispatcher{&collisionConfiguration};
  btDbvtBroadphase broadphase;
  MultiBodyPgsSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collisionConfiguration};
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // per link
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<std::unique_ptr<JointServo>> motors;       // per joint
  std::vector<int> footLinks;
  std::vector<SceneFoot> feet;

  double time = 0.0;
  std::vector<double> previousReferences, references;
  std::vector<double> servoTargets;  // what the motors were last told, rate-limited
  ReferenceGuard guard;
  std::vector<LinkState> links, previousLinks;
  std::vector<Eigen::Vector3d> appliedForce, appliedTorque;  // per link, last step, world, at COM
  btAlignedObjectArray<btQuaternion> scratchRotations;
  btAlignedObjectArray<btVector3> scratchOrigins, scratchOmega, scratchVelocity;
  std::vector<ActiveWrench> wrenches;
  std::vector<Person> persons;
  std::vector<ForceSensor> forceSensors;
  SensorState sensors;

  explicit Impl(const Scene& sceneIn);
  ~Impl();
  int bulletIndex(int link) const { return link - 1; }
  Eigen::Isometry3d linkPose(int link) const { return links[link].bulletPose * principal[link].fromLink.inverse(); }
  std::pair<int, Eigen::Isometry3d> locate(const std::string& name) const;
  std::pair<int, Eigen::Isometry3d> locateInScene(const std::string& name, int line, const char* setting) const;
  int lineOf(const std::string& joint) const {
    const auto found = scene.postureLines.find(joint);
    return found == scene.postureLines.end() ? 0 : found->second;
  }
  void build();
  void addStaticBox(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose);
  void placeRobot();
  void updateLinkStates();
  void applyExternalForces();
  void physicsStep(double fraction);
  void sample();
  Eigen::Matrix<double, 6, 1> contactWrench(const ForceSensor& sensor, const Eigen::Isometry3d& sensorPose) const;
  Eigen::Matrix<double, 6, 1> subtreeWrench(const ForceSensor& sensor, const Eigen::Isometry3d& sensorPose) const;
  Person& personFor(const std::string& frame);
};

Simulation::Impl::Impl(const Scene& sceneIn)
    : robot(loadRobotDescription(sceneIn.robot)),
      scene(sceneIn),
      guard(guardFor(robot)) {
  for (const RobotJoint& joint : robot.joints) jointNames.push_back(joint.name);
  for (const auto& [name, angle] : scene.posture) {
    if (robot.jointIndex(name) < 0) {
      throw SceneError(scene.path, lineOf(name), "posture: no joint '" + name + "' in " + robot.path);
    }
  }
  build();
}

Simulation::Impl::~Impl() {
  for (auto& motor : motors) world.removeMultiBodyConstraint(motor.get());
  for (auto& collider : colliders) world.removeCollisionObject(collider.get());
  for (auto& rigid : statics) world.removeRigidBody(rigid.get());
  if (body) world.removeMultiBody(body.get());
}

std::pair<int, Eigen::Isometry3d> Simulation::Impl::locate(const std::string& name) const {
  if (const int link = robot.linkIndex(name); link >= 0) return {link, Eigen::Isometry3d::Identity()};
  if (const RobotFrame* frame = robot.frame(name)) return {frame->link, frame->offset};
  throw std::invalid_argument("no link or frame '" + name + "' in " + robot.path);
}

std::pair<int, Eigen::Isometry3d> Simulation::Impl::locateInScene(const std::string& name, int line,
                                                                  const char* setting) const {
  if (robot.linkIndex(name) < 0 && !robot.frame(name)) {
    throw SceneError(scene.path, line, std::string(setting) + ": no link or frame '" + name + "' in " + robot.path);
  }
  return locate(name);
}

void Simulation::Impl::addStaticBox(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) {
  auto& shape = shapes.emplace_back(std::make_unique<btBoxShape>(toBullet(size / 2.0)));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform = toBullet(pose);
  info.m_friction = kEnvironmentFriction;
  auto& rigid = statics.emplace_back(std::make_unique<btRigidBody>(info));
  world.addRigidBody(rigid.get(), kEnvironmentGroup, kFootGroup);
}

void Simulation::Impl::build() {
  const int linkCount = static_cast<int>(robot.links.size());
  for (const RobotLink& link : robot.links) {
    if (link.mass <= 0.0) throw std::runtime_error(robot.path + ": link '" + link.name + "' has no mass");
    principal.push_back(principalFrame(link));
  }
  world.setGravity(btVector3(0, 0, -kGravity));
  btContactSolverInfo& info = world.getSolverInfo();
  info.m_numIterations = scene.solverIterations;
  info.m_erp = 0.2;
  info.m_erp2 = 0.2;
  info.m_globalCfm = 0.0;
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  body = std::make_unique<btMultiBody>(linkCount - 1, robot.links[0].mass, toBullet(principal[0].inertia),
                                       false, false);
  for (int i = 1; i < linkCount; ++i) {
    const RobotLink& link = robot.links[i];
    const PrincipalFrame& parent = principal[link.parent];
    const PrincipalFrame& self = principal[i];
    const Eigen::Matrix3d parentToSelf =
        (parent.fromLink.linear().transpose() * link.jointOrigin.linear() * self.fromLink.linear()).transpose();
    const Eigen::Quaterniond rotation(parentToSelf);
    body->setupRevolute(bulletIndex(i), link.mass, toBullet(self.inertia), bulletIndex(link.parent),
                        btQuaternion(rotation.x(), rotation.y(), rotation.z(), rotation.w()),
                        toBullet(self.fromLink.linear().transpose() * link.axis),
                        toBullet(parent.fromLink.inverse() * link.jointOrigin.translation()),
                        toBullet(self.fromLink.linear().transpose() * link.com), true);
  }
  body->finalizeMultiDof();
  body->setCanSleep(false);
  body->setHasSelfCollision(false);
  body->setLinearDamping(0.0);
  body->setAngularDamping(0.0);
  world.addMultiBody(body.get());

  for (const SceneFoot& foot : scene.feet) {
    const int link = robot.linkIndex(foot.link);
    if (link < 0) throw SceneError(scene.path, foot.line, "foot: no link '" + foot.link + "' in " + robot.path);
    footLinks.push_back(link);
    feet.push_back(foot);
  }
  colliders.resize(linkCount);
  for (int i = 0; i < linkCount; ++i) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), bulletIndex(i));
    const auto foot = std::find(footLinks.begin(), footLinks.end(), i);
    if (foot != footLinks.end()) {
      const SceneFoot& box = feet[foot - footLinks.begin()];
      auto& boxShape = shapes.emplace_back(std::make_unique<btBoxShape>(toBullet(box.size / 2.0)));
      auto compound = std::make_unique<btCompoundShape>();
      Eigen::Isometry3d boxPose = Eigen::Isometry3d::Identity();
      boxPose.translation() = box.center;
      compound->addChildShape(toBullet(principal[i].fromLink.inverse() * boxPose), boxShape.get());
      collider->setCollisionShape(compound.get());
      shapes.push_back(std::move(compound));
      collider->setFriction(scene.friction);
      world.addCollisionObject(collider.get(), kFootGroup, kEnvironmentGroup);
    } else {
      // Bullet silently skips motors of links without a collider: give every link one.
      auto& sphere = shapes.emplace_back(std::make_unique<btSphereShape>(0.01));
      collider->setCollisionShape(sphere.get());
      world.addCollisionObject(collider.get(), kInertGroup, 0);
    }
    if (i == 0) {
      body->setBaseCollider(collider.get());
    } else {
      body->getLink(bulletIndex(i)).m_collider = collider.get();
    }
    colliders[i] = std::move(collider);
  }
  if (scene.ground) {
    collisionConfiguration.setPlaneConvexMultipointIterations(4, 4);
    auto& plane = shapes.emplace_back(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, plane.get());
    info.m_friction = kEnvironmentFriction;
    auto& rigid = statics.emplace_back(std::make_unique<btRigidBody>(info));
    world.addRigidBody(rigid.get(), kEnvironmentGroup, kFootGroup);
  }
  for (const SceneBox& box : scene.boxes) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotationFromRpy(box.rpy);
    pose.translation() = box.position;
    addStaticBox(box.size, pose);
  }

  references.assign(robot.joints.size(), 0.0);
  for (const auto& [name, angle] : scene.posture) references[robot.jointIndex(name)] = angle;
  for (std::size_t j = 0; j < references.size(); ++j) {
    if (references[j] < robot.joints[j].lower || references[j] > robot.joints[j].upper) {
      throw SceneError(scene.path, lineOf(robot.joints[j].name),
                       "posture: " + robot.joints[j].name + " = " + std::to_string(references[j]) +
                           " is outside the joint's limits");
    }
  }
  previousReferences = references;
  servoTargets = references;
  for (const RobotJoint& joint : robot.joints) {
    auto motor = std::make_unique<JointServo>(body.get(), bulletIndex(joint.link), joint.effort * kPhysicsStep);
    world.addMultiBodyConstraint(motor.get());
    motors.push_back(std::move(motor));
  }
  placeRobot();

  for (const char* name : kForceSensorNames) {
    const RobotFrame* frame = robot.frame(name);
    if (!frame) throw std::runtime_error(robot.path + ": no force sensor frame '" + std::string(name) + "'");
    ForceSensor sensor{frame->link, frame->offset, -1, {}};
    const auto foot = std::find(footLinks.begin(), footLinks.end(), frame->link);
    if (foot != footLinks.end()) {
      sensor.foot = static_cast<int>(foot - footLinks.begin());
    } else {
      for (int i = 0; i < linkCount; ++i) {
        for (int ancestor = i; ancestor >= 0; ancestor = robot.links[ancestor].parent) {
          if (ancestor == frame->link) {
            sensor.subtree.push_back(i);
            break;
          }
        }
      }
    }
    forceSensors.push_back(sensor);
  }
  for (const ScenePerson& config : scene.persons) {
    const auto [link, offset] = locateInScene(config.frame, config.line, "person");
    persons.push_back({PersonSpring(config), link, offset.translation()});
  }
  for (const SceneWrench& wrench : scene.wrenches) {
    const auto [link, offset] = locateInScene(wrench.frame, wrench.line, "wrench");
    wrenches.push_back({link, offset.translation(), wrench.force, wrench.torque, wrench.start,
                        wrench.start + wrench.duration});
  }
  sensors.jointPositions.resize(robot.joints.size());
  sensors.jointVelocities.resize(robot.joints.size());
  sample();
}

void Simulation::Impl::placeRobot() {
  for (std::size_t j = 0; j < references.size(); ++j) {
    body->setJointPos(bulletIndex(robot.joints[j].link), references[j]);
    body->setJointVel(bulletIndex(robot.joints[j].link), 0.0);
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = rotationFromRpy(scene.baseRpy);
  base.translation() = scene.basePosition;
  body->setBaseWorldTransform(toBullet(base * principal[0].fromLink));
  body->setBaseVel(btVector3(0, 0, 0));
  body->setBaseOmega(btVector3(0, 0, 0));
  body->forwardKinematics(scratchRotations, scratchOrigins);
  body->updateCollisionObjectWorldTransforms(scratchRotations, scratchOrigins);
  links.resize(robot.links.size());
  appliedForce.assign(robot.links.size(), Eigen::Vector3d::Zero());
  appliedTorque.assign(robot.links.size(), Eigen::Vector3d::Zero());
  updateLinkStates();
  previousLinks = links;
}

void Simulation::Impl::updateLinkStates() {
  const int linkCount = static_cast<int>(robot.links.size());
  body->forwardKinematics(scratchRotations, scratchOrigins);
  scratchOmega.resize(linkCount);
  scratchVelocity.resize(linkCount);
  body->compTreeLinkVelocities(&scratchOmega[0], &scratchVelocity[0]);
  for (int i = 0; i < linkCount; ++i) {
    LinkState& state = links[i];
    state.bulletPose = toEigen(i == 0 ? body->getBaseWorldTransform() : body->getLink(bulletIndex(i)).m_cachedWorldTransform);
    const Eigen::Matrix3d& rotation = state.bulletPose.linear();
    state.velocity = rotation * toEigen(scratchVelocity[i]);
    state.angularVelocity = rotation * toEigen(scratchOmega[i]);
    state.angularMomentum =
        rotation * principal[i].inertia.asDiagonal() * rotation.transpose() * state.angularVelocity;
  }
}

void Simulation::Impl::applyExternalForces() {
  body->clearForcesAndTorques();
  for (std::size_t i = 0; i < links.size(); ++i) {
    appliedForce[i].setZero();
    appliedTorque[i].setZero();
  }
  const auto push = [&](int link, const Eigen::Vector3d& point, const Eigen::Vector3d& force,
                        const Eigen::Vector3d& torque) {
    const Eigen::Vector3d lever = linkPose(link) * point - links[link].bulletPose.translation();
    appliedForce[link] += force;
    appliedTorque[link] += torque + lever.cross(force);
  };
  for (const ActiveWrench& wrench : wrenches) {
    if (time >= wrench.start && time < wrench.end) push(wrench.link, wrench.point, wrench.force, wrench.torque);
  }
  std::erase_if(wrenches, [&](const ActiveWrench& wrench) { return time >= wrench.end; });
  for (Person& person : persons) {
    const LinkState& state = links[person.link];
    const Eigen::Vector3d position = linkPose(person.link) * person.point;
    const Eigen::Vector3d velocity =
        state.velocity + state.angularVelocity.cross(position - state.bulletPose.translation());
    person.lastForce = person.spring.force(time, position, velocity);
    push(person.link, person.point, person.lastForce, Eigen::Vector3d::Zero());
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (appliedForce[i].isZero() && appliedTorque[i].isZero()) continue;
    if (i == 0) {
      body->addBaseForce(toBullet(appliedForce[i]));
      body->addBaseTorque(toBullet(appliedTorque[i]));
    } else {
      body->addLinkForce(bulletIndex(static_cast<int>(i)), toBullet(appliedForce[i]));
      body->addLinkTorque(bulletIndex(static_cast<int>(i)), toBullet(appliedTorque[i]));
    }
  }
}

// The servo target follows the interpolated reference no faster than the joint's velocity
// limit, like a real motor: a step in the references never makes a torque-limited
// dead-beat servo overshoot.
void Simulation::Impl::physicsStep(double fraction) {
  for (std::size_t j = 0; j < motors.size(); ++j) {
    const double interpolated = previousReferences[j] + fraction * (references[j] - previousReferences[j]);
    const double limit = robot.joints[j].velocity > 0.0 ? robot.joints[j].velocity * kPhysicsStep
                                                        : std::numeric_limits<double>::infinity();
    const double move = std::clamp(interpolated - servoTargets[j], -limit, limit);
    servoTargets[j] += move;
    motors[j]->setTargets(servoTargets[j], scene.servoPositionGain, move / kPhysicsStep, scene.servoVelocityGain);
  }
  applyExternalForces();
  world.stepSimulation(kPhysicsStep, 0, kPhysicsStep);
  time += kPhysicsStep;
  std::swap(previousLinks, links);
  updateLinkStates();
}

Eigen::Matrix<double, 6, 1> Simulation::Impl::contactWrench(const ForceSensor& sensor,
                                                            const Eigen::Isometry3d& sensorPose) const {
  const btCollisionObject* foot = colliders[sensor.link].get();
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool footIsA = manifold->getBody0() == foot;
    if (!footIsA && manifold->getBody1() != foot) continue;
    const double sign = footIsA ? 1.0 : -1.0;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      const btVector3 impulse = point.m_normalWorldOnB * point.getAppliedImpulse() +
                                point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                                point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2;
      const Eigen::Vector3d f = sign * toEigen(impulse) / kPhysicsStep;
      const Eigen::Vector3d at = toEigen(footIsA ? point.getPositionWorldOnA() : point.getPositionWorldOnB());
      force += f;
      moment += (at - sensorPose.translation()).cross(f);
    }
  }
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << sensorPose.linear().transpose() * force, sensorPose.linear().transpose() * moment;
  return wrench;
}

// Newton-Euler on the links beyond the sensor: what they exert on the sensor is the
// external load on them minus the rate of change of their momentum (weight included).
Eigen::Matrix<double, 6, 1> Simulation::Impl::subtreeWrench(const ForceSensor& sensor,
                                                            const Eigen::Isometry3d& sensorPose) const {
  const Eigen::Vector3d gravity(0.0, 0.0, -kGravity);
  const Eigen::Vector3d origin = sensorPose.translation();
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (const int i : sensor.subtree) {
    const Eigen::Vector3d com = links[i].bulletPose.translation();
    const Eigen::Vector3d acceleration = (links[i].velocity - previousLinks[i].velocity) / kPhysicsStep;
    const Eigen::Vector3d momentumRate = robot.links[i].mass * (acceleration - gravity);
    const Eigen::Vector3d angularMomentumRate =
        (links[i].angularMomentum - previousLinks[i].angularMomentum) / kPhysicsStep;
    force += appliedForce[i] - momentumRate;
    moment += appliedTorque[i] + (com - origin).cross(appliedForce[i] - momentumRate) - angularMomentumRate;
  }
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << sensorPose.linear().transpose() * force, sensorPose.linear().transpose() * moment;
  return wrench;
}

void Simulation::Impl::sample() {
  sensors.time = time;
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    sensors.jointPositions[j] = body->getJointPos(bulletIndex(robot.joints[j].link));
    sensors.jointVelocities[j] = body->getJointVel(bulletIndex(robot.joints[j].link));
  }
  for (std::size_t s = 0; s < forceSensors.size(); ++s) {
    const ForceSensor& sensor = forceSensors[s];
    const Eigen::Isometry3d pose = linkPose(sensor.link) * sensor.offset;
    const Eigen::Matrix<double, 6, 1> wrench = sensor.foot >= 0 ? contactWrench(sensor, pose) : subtreeWrench(sensor, pose);
    for (int k = 0; k < 6; ++k) sensors.forceSensors[s][k] = wrench[k];
  }
  const Eigen::Isometry3d waist = linkPose(0);
  const Eigen::Matrix3d& rotation = waist.linear();
  const auto originVelocity = [&](const LinkState& state) {
    return Eigen::Vector3d(state.velocity +
                           state.angularVelocity.cross(waist.translation() - state.bulletPose.translation()));
  };
  const Eigen::Vector3d acceleration = (originVelocity(links[0]) - originVelocity(previousLinks[0])) / kPhysicsStep;
  const Eigen::Vector3d rpy = rpyFromRotation(rotation);
  const Eigen::Vector3d gyro = rotation.transpose() * links[0].angularVelocity;
  const Eigen::Vector3d specificForce = rotation.transpose() * (acceleration + Eigen::Vector3d(0.0, 0.0, kGravity));
  for (int k = 0; k < 3; ++k) {
    sensors.attitude[k] = rpy[k];
    sensors.rateGyro[k] = gyro[k];
    sensors.accelerometer[k] = specificForce[k];
    sensors.basePose[k] = waist.translation()[k];
    sensors.basePose[k + 3] = rpy[k];
  }
}

Simulation::Simulation(const Scene& scene) : impl_(std::make_unique<Impl>(scene)) {}
Simulation::~Simulation() = default;

const RobotDescription& Simulation::robot() const { return impl_->robot; }
const std::vector<std::string>& Simulation::jointNames() const { return impl_->jointNames; }
double Simulation::time() const { return impl_->time; }

void Simulation::setJointReferences(const std::vector<double>& positions) {
  impl_->guard.filter(positions, impl_->references, impl_->time);
}

const std::vector<double>& Simulation::jointReferences() const { return impl_->references; }
const ReferenceGuard& Simulation::referenceGuard() const { return impl_->guard; }

void Simulation::stepControlPeriod() {
  for (int k = 1; k <= kStepsPerControlPeriod; ++k) {
    impl_->physicsStep(static_cast<double>(k) / kStepsPerControlPeriod);
  }
  impl_->previousReferences = impl_->references;
  impl_->sample();
}

const SensorState& Simulation::sensors() const { return impl_->sensors; }

Eigen::Isometry3d Simulation::framePose(const std::string& name) const {
  const auto [link, offset] = impl_->locate(name);
  return impl_->linkPose(link) * offset;
}

Eigen::Vector3d Simulation::centerOfMass() const {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < impl_->links.size(); ++i) {
    weighted += impl_->robot.links[i].mass * impl_->links[i].bulletPose.translation();
  }
  return weighted / impl_->robot.totalMass();
}

std::vector<double> Simulation::footLowestCornerHeights() const {
  std::vector<double> heights;
  for (std::size_t f = 0; f < impl_->feet.size(); ++f) {
    const SceneFoot& foot = impl_->feet[f];
    const Eigen::Isometry3d pose = impl_->linkPose(impl_->footLinks[f]);
    double lowest = std::numeric_limits<double>::infinity();
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
      lowest = std::min(lowest, (pose * (foot.center + 0.5 * foot.size.cwiseProduct(sign))).z());
    }
    heights.push_back(lowest);
  }
  return heights;
}

void Simulation::applyExternalWrench(const std::string& frame, const Eigen::Vector3d& force,
                                     const Eigen::Vector3d& torque, double duration) {
  const auto [link, offset] = impl_->locate(frame);
  impl_->wrenches.push_back({link, offset.translation(), force, torque, impl_->time, impl_->time + duration});
}

Person& Simulation::Impl::personFor(const std::string& frame) {
  for (Person& person : persons) {
    if (person.spring.frame() == frame) return person;
  }
  const auto [link, offset] = locate(frame);
  ScenePerson config;
  config.frame = frame;
  config.stiffness = kDefaultPersonStiffness;
  config.damping = kDefaultPersonDamping;
  config.start = time;
  persons.push_back({PersonSpring(config), link, offset.translation()});
  return persons.back();
}

void Simulation::setPersonEnabled(const std::string& frame, bool enabled) {
  impl_->personFor(frame).spring.setEnabled(enabled);
}

void Simulation::setPersonTarget(const std::string& frame, const Eigen::Vector3d& anchor) {
  impl_->personFor(frame).spring.setTarget(anchor);
}

Eigen::Vector3d Simulation::personForce(const std::string& frame) const {
  for (const Person& person : impl_->persons) {
    if (person.spring.frame() == frame) return person.lastForce;
  }
  return Eigen::Vector3d::Zero();
}

std::optional<double> Simulation::personHoldStart(const std::string& frame) const {
  for (const Person& person : impl_->persons) {
    if (person.spring.frame() == frame) return person.spring.holdStart();
  }
  return std::nullopt;
}

}  // namespace sot::simulator
