// TaskForce on HRP-2's right wrist (no physics, q += q̇·dt), in the stack of the case study
// after walking: feet fixed, CoM held, taskForce, posture, the SOT weighted by A(q). A person
// pushes the wrist with a constant 10 N for 1 s, then lets go. Measured on the model, not read
// from the task: the wrist moves along the push at B⁻¹f, the feet and the CoM stay, and the
// wrist stops once released.
#include "../core/hrp2_standing_tasks.hh"

#include <sot/force/task_force.hh>
#include <sot/graph/engine.hh>
#include <sot/model/joint_space_inertia.hh>

#include <Eigen/Cholesky>

#include <allocation_counter.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sot::force {
namespace {

using core::test::halfSitting;
using core::test::hrp2;

using core::test::Hrp2StandingTasks;

constexpr const char* kRightAnkle = Hrp2StandingTasks::kRightAnkle;
constexpr const char* kLeftAnkle = Hrp2StandingTasks::kLeftAnkle;
constexpr const char* kSensor = "RARM_FORCE_SENSOR";

// The standing tasks with taskForce on the right wrist between the CoM and the posture, and the
// SOT weighted by A(q).
class Hrp2ForceStack : public Hrp2StandingTasks {
 public:
  explicit Hrp2ForceStack(graph::Engine& engine, const graph::Vector& q0)
      : Hrp2StandingTasks(engine, {"sot-core", "sot-force"}, q0, Eigen::Vector3d::Zero(), {}), data(hrp2()) {
    com0 = comTarget;
    setState(q0);
    for (core::Task* task : {&taskFeet, &taskCom, static_cast<core::Task*>(&taskForce), &taskPosture}) {
      sot.push(*task);
    }
  }

  // What dyn and the device would give at state q.
  void setState(const graph::Vector& q) {
    setStandingState(q);
    taskForce.position.set(kin.pose(kSensor));
    taskForce.Jq.set(kin.jacobian(kSensor, model::ReferenceFrame::Local));
    const graph::Matrix& A = model::jointSpaceInertia(hrp2(), data, q);
    taskForce.inertia.set(A);
    sot.weight.set(A);
  }

  // A force on the sensor's origin, given in the world, as the sensor reads it.
  void push(const Eigen::Vector3d& worldForce) {
    graph::Vector wrench = graph::Vector::Zero(6);
    wrench.head<3>() = kin.pose(kSensor).topLeftCorner<3, 3>().transpose() * worldForce;
    taskForce.force.set(wrench);
  }

  Eigen::Vector3d wrist() const { return kin.pose(kSensor).topRightCorner<3, 1>(); }

  model::Data data;
  graph::Vector com0;
  TaskForce& taskForce = make<TaskForce>("TaskForce", "taskForce");
};

double drift(const graph::Homogeneous& a, const graph::Homogeneous& b) {
  return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

TEST(Hrp2Force, WristCompliesWithAPushWhileFeetAndCoMHold) {
  graph::Engine engine;
  graph::Vector q = halfSitting();
  Hrp2ForceStack stack(engine, q);
  const double dt = engine.dt();
  const double linearDamping = 100;  // the default B: 100 N·s/m, 2 N·m·s/rad
  const double band = 1.0;           // the default dead band: the task sees 9 N of the 10
  stack.taskForce.forceDeadband.set(band);
  const Eigen::Vector3d f = Eigen::Vector3d(1, -0.3, 0.5).normalized() * 10;
  const Eigen::Vector3d steadyVelocity = f * (1 - band / f.norm()) / linearDamping;  // B⁻¹f, 0.09 m/s
  const Eigen::Vector3d wrist0 = stack.wrist();

  double feetDrift = 0;
  double comDrift = 0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  const int pushTicks = static_cast<int>(std::lround(1.0 / dt));
  for (int k = 1; k <= 2 * pushTicks; ++k) {
    stack.push(k <= pushTicks ? f : Eigen::Vector3d::Zero());
    const Eigen::Vector3d before = stack.wrist();
    const graph::Vector& qdot = stack.sot.control(k);
    ASSERT_EQ(stack.sot.failure(), "") << "tick " << k;
    q += qdot * dt;
    stack.setState(q);
    velocity = (stack.wrist() - before) / dt;
    feetDrift = std::max(
        {feetDrift, drift(stack.kin.pose(kRightAnkle), stack.rleg0), drift(stack.kin.pose(kLeftAnkle), stack.lleg0)});
    comDrift = std::max(comDrift, (stack.kin.com() - stack.com0).norm());
    for (int i = 6; i < 36; ++i) {
      ASSERT_GE(q[i], hrp2().lowerPositionLimits[i]) << hrp2().jointNames[i - 6];
      ASSERT_LE(q[i], hrp2().upperPositionLimits[i]) << hrp2().jointNames[i - 6];
    }
    if (k == pushTicks) {
      const Eigen::Vector3d displacement = stack.wrist() - wrist0;
      const double angle = std::acos(displacement.normalized().dot(f.normalized())) * 180 / std::numbers::pi;
      std::printf(
          "after 1 s of 10 N: wrist moved %.4f m, %.3f deg off the push; speed %.5f m/s (B⁻¹f %.5f), "
          "%.3f deg off\n",
          displacement.norm(), angle, velocity.norm(), steadyVelocity.norm(),
          std::acos(velocity.normalized().dot(f.normalized())) * 180 / std::numbers::pi);
      EXPECT_LT(angle, 3.0);
      EXPECT_LT((velocity - steadyVelocity).norm(), 0.02 * steadyVelocity.norm());
      // Nearly 1 s at B⁻¹f, less the transient of Λ/B (some tens of ms).
      EXPECT_GT(displacement.norm(), 0.9 * steadyVelocity.norm());
      EXPECT_LT(displacement.norm(), 1.0 * steadyVelocity.norm());
    }
  }
  std::printf("released for 1 s: wrist speed %.3g m/s; feet drift %.3g m, CoM drift %.3g m over 2 s\n", velocity.norm(),
              feetDrift, comDrift);
  EXPECT_LT(velocity.norm(), 1e-4 * steadyVelocity.norm());
  EXPECT_LT(feetDrift, 1e-6);
  EXPECT_LT(comDrift, 1e-5);
}

// U with A = U Uᵀ, upper triangular: the Cholesky factor of A in the reversed order of its rows
// and columns, as dyn.inertiaCholesky computes it.
graph::Matrix upperFactor(const graph::Matrix& A) {
  graph::Matrix U = Eigen::LLT<graph::Matrix>(graph::Matrix(A.reverse())).matrixL();
  U.reverseInPlace();
  return U;
}

// dyn.inertiaCholesky plugged in: the task takes A's factor instead of factoring A itself, and
// the stack's q̇ is the same, tick after tick of a push.
TEST(Hrp2Force, TheSharedInertiaFactorGivesTheSameVelocities) {
  graph::Engine ownEngine, sharedEngine;
  graph::Vector q = halfSitting();
  Hrp2ForceStack own(ownEngine, q), shared(sharedEngine, q);
  const Eigen::Vector3d f(6, -2, 3);
  double worst = 0, largest = 0;
  for (int k = 1; k <= 200; ++k) {
    for (Hrp2ForceStack* stack : {&own, &shared}) {
      stack->setState(q);
      stack->push(k <= 100 ? f : Eigen::Vector3d::Zero());
    }
    shared.taskForce.inertiaCholesky.set(upperFactor(model::jointSpaceInertia(hrp2(), shared.data, q)));
    const graph::Vector expected = own.sot.control(k);
    const graph::Vector& qdot = shared.sot.control(k);
    ASSERT_EQ(shared.sot.failure(), "") << "tick " << k;
    worst = std::max(worst, (qdot - expected).cwiseAbs().maxCoeff());
    largest = std::max(largest, expected.cwiseAbs().maxCoeff());
    q += expected * ownEngine.dt();
  }
  EXPECT_GT(largest, 1e-3);
  EXPECT_LT(worst, 1e-10);
}

// The SOT given W = A by its factor (sot.weightCholesky, as scripts/interact.sot plugs it)
// instead of A itself: the same q̇, tick after tick of a push, and by the reference solver too.
TEST(Hrp2Force, TheSotWeightedByTheFactorGivesTheSameVelocities) {
  graph::Engine ownEngine, sharedEngine;
  graph::Vector q = halfSitting();
  Hrp2ForceStack own(ownEngine, q), shared(sharedEngine, q);
  const Eigen::Vector3d f(-4, 5, 2);
  double worst = 0, largest = 0;
  for (int k = 1; k <= 200; ++k) {
    for (Hrp2ForceStack* stack : {&own, &shared}) {
      stack->setState(q);
      stack->push(k <= 100 ? f : Eigen::Vector3d::Zero());
    }
    const graph::Matrix U = upperFactor(model::jointSpaceInertia(hrp2(), shared.data, q));
    shared.sot.weightCholesky.set(U);
    shared.sot.weight.set(graph::Matrix::Identity(36, 36));  // not read while the factor is given
    const graph::Vector expected = own.sot.control(k);
    const graph::Vector& qdot = shared.sot.control(k);
    ASSERT_EQ(shared.sot.failure(), "") << "tick " << k;
    worst = std::max(worst, (qdot - expected).cwiseAbs().maxCoeff());
    largest = std::max(largest, expected.cwiseAbs().maxCoeff());
    q += expected * ownEngine.dt();
  }
  EXPECT_GT(largest, 1e-3);
  EXPECT_LT(worst, 1e-10);

  shared.sot.runCommand("solver", std::vector<std::string>{"reference"});
  own.sot.runCommand("solver", std::vector<std::string>{"reference"});
  const graph::Vector expected = own.sot.control(201);
  const graph::Vector& qdot = shared.sot.control(201);
  ASSERT_EQ(shared.sot.failure(), "");
  EXPECT_LT((qdot - expected).cwiseAbs().maxCoeff(), 1e-9);
}

// A factor with a negative diagonal, then one of the wrong size, set where `factorOf` says: the
// SOT's control fails each time with the message that names it.
void expectBadFactorsRefused(graph::Input<graph::Matrix>& (*factorOf)(Hrp2ForceStack&), const std::string& notAFactor,
                             const std::string& wrongSize) {
  graph::Engine engine;
  Hrp2ForceStack stack(engine, halfSitting());
  stack.push(Eigen::Vector3d(5, 0, 0));
  factorOf(stack).set(graph::Matrix::Identity(36, 36) * -1.0);
  stack.sot.control(1);
  EXPECT_NE(stack.sot.failure().find(notAFactor), std::string::npos) << stack.sot.failure();
  factorOf(stack).set(graph::Matrix::Identity(3, 3));
  stack.sot.control(2);
  EXPECT_NE(stack.sot.failure().find(wrongSize), std::string::npos) << stack.sot.failure();
}

TEST(Hrp2Force, AWeightFactorThatIsNotOneIsRefused) {
  expectBadFactorsRefused([](Hrp2ForceStack& s) -> graph::Input<graph::Matrix>& { return s.sot.weightCholesky; },
                          "weight factor is not a Cholesky factor", "weight factor is 3x3");
}

TEST(Hrp2Force, AFactorThatIsNotOneIsRefused) {
  expectBadFactorsRefused([](Hrp2ForceStack& s) -> graph::Input<graph::Matrix>& { return s.taskForce.inertiaCholesky; },
                          "taskForce.inertiaCholesky: not a Cholesky factor", "expected 36x36");
}

TEST(Hrp2Force, JacobianIsTheWristsWorldJacobianAndTheTickAllocatesNothing) {
  graph::Engine engine;
  graph::Vector q = halfSitting();
  Hrp2ForceStack stack(engine, q);
  const graph::Matrix expected = stack.kin.jacobian(kSensor, model::ReferenceFrame::World);
  EXPECT_LT((stack.taskForce.jacobian(1) - expected).norm(), 1e-12 * expected.norm());

  stack.push(Eigen::Vector3d(5, 0, 0));
  for (graph::Time t = 1; t <= 3; ++t) stack.sot.control(t);
  long allocations = 0;
  for (graph::Time t = 4; t <= 40; ++t) {
    q += stack.sot.control(t - 1) * engine.dt();
    stack.setState(q);
    stack.push(Eigen::Vector3d(5, 0, 0));
    sot::test::AllocationScope scope;
    stack.sot.control(t);
    allocations += scope.allocations();
  }
  EXPECT_EQ(stack.sot.failure(), "");
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace sot::force
