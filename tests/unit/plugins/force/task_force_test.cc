// TaskForce in a SOT weighted by A, against eq. 11-14 computed here independently: the joint
// velocities of A q̈ = Jᵀf − JᵀBJ q̇ integrated in joint space with a direct solve, the exact
// solution of eq. 11 (a matrix exponential), its steady state B⁻¹f; then the sensor's bias, the
// dead band, the saturation, bad inputs and the allocation-free tick.
#include <sot/core/task/stack_of_tasks.hh>
#include <sot/force/task_force.hh>
#include <sot/graph/engine.hh>

#include <allocation_counter.hh>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <functional>

namespace sot::force {
namespace {

constexpr int kDofs = 12;

// A random contact: J full rank, A and B symmetric positive definite, f a wrench.
struct Problem {
  graph::Matrix J, A;
  Matrix6 B;
  Vector6 f;
  explicit Problem(unsigned seed) {
    std::srand(seed);
    J = graph::Matrix::Random(6, kDofs);
    const graph::Matrix M = graph::Matrix::Random(kDofs, kDofs);
    A = M * M.transpose() + kDofs * graph::Matrix::Identity(kDofs, kDofs);
    const Matrix6 C = Matrix6::Random();
    B = C * C.transpose() + 20 * Matrix6::Identity();
    f = Vector6::Random() * 10;
  }
  Matrix6 inverseLambda() const { return J * A.llt().solve(J.transpose()); }
};

struct Rig {
  graph::Engine engine;
  TaskForce& task;
  core::StackOfTasks& sot;

  explicit Rig(const Problem& p)
      : task(create<TaskForce>(withPlugins(engine), "TaskForce", "taskForce")),
        sot(create<core::StackOfTasks>(engine, "SOT", "sot")) {
    // The bare law: no dead band, no saturation, r's frame is the world and the sensor's.
    task.setJacobianFrame(TaskForce::JacobianFrame::World);
    task.position.set(graph::Homogeneous::Identity());
    task.forceDeadband.set(0.0);
    task.torqueDeadband.set(0.0);
    task.maxVelocity.set(1e9);
    task.maxAngularVelocity.set(1e9);
    task.Jq.set(p.J);
    task.inertia.set(p.A);
    task.damping.set(graph::Matrix(p.B));
    task.force.set(graph::Vector(p.f));
    sot.weight.set(p.A);
    sot.push(task);
  }

  template <class T> static T& create(graph::Engine& engine, const std::string& className, const std::string& name) {
    return dynamic_cast<T&>(engine.pool().create(className, name));
  }
  static graph::Engine& withPlugins(graph::Engine& engine) {
    engine.plugins().load("sot-core");
    engine.plugins().load("sot-force");
    return engine;
  }
};

// ṙ(t) of eq. 11 with M = Λ, from rest: ṙ = (I − exp(−Λ⁻¹B t)) B⁻¹f. Λ⁻¹B is similar to the
// symmetric S = B^½ Λ⁻¹ B^½, whose eigen decomposition gives the exponential.
struct ExactAdmittance {
  Matrix6 sqrtB, inverseSqrtB, V;
  Vector6 rates, steady;
  explicit ExactAdmittance(const Problem& p) {
    const Eigen::SelfAdjointEigenSolver<Matrix6> eigenB(p.B);
    sqrtB = eigenB.operatorSqrt();
    inverseSqrtB = eigenB.operatorInverseSqrt();
    const Eigen::SelfAdjointEigenSolver<Matrix6> eigenS(sqrtB * p.inverseLambda() * sqrtB);
    V = eigenS.eigenvectors();
    rates = eigenS.eigenvalues();
    steady = p.B.llt().solve(p.f);
  }
  Vector6 at(double t) const {
    const Vector6 decay = (-rates * t).array().exp();
    return steady - inverseSqrtB * V * decay.asDiagonal() * V.transpose() * sqrtB * steady;
  }
};

TEST(TaskForce, SotJointVelocitiesAreEquation14IntegratedInJointSpace) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Problem p(seed);
    Rig rig(p);
    const double dt = rig.engine.dt();
    const ExactAdmittance exact(p);
    ASSERT_GT(exact.rates.minCoeff(), 0.3) << "slowest mode of eq. 11 in 1/s";
    // Eq. 14 on its own, damping implicit as in the task: (A + dt·JᵀBJ) q̇⁺ = A q̇ + dt·Jᵀf.
    const graph::Matrix Bq = p.J.transpose() * p.B * p.J;
    const Eigen::LDLT<graph::Matrix> step(p.A + dt * Bq);
    graph::Vector reference = graph::Vector::Zero(kDofs);
    double worstGap = 0;
    double worstToExact = 0;
    // Long enough for the slowest mode to die out to e^-25.
    const int ticks = static_cast<int>(std::lround(25.0 / exact.rates.minCoeff() / dt));
    for (int k = 1; k <= ticks; ++k) {
      const graph::Vector& qdot = rig.sot.control(k);
      ASSERT_EQ(rig.sot.failure(), "") << "tick " << k;
      reference = step.solve(p.A * reference + dt * p.J.transpose() * p.f);
      worstGap = std::max(worstGap, (qdot - reference).norm() / reference.norm());
      worstToExact = std::max(worstToExact, (p.J * qdot - exact.at(k * dt)).norm() / exact.steady.norm());
    }
    const Vector6 rdot = p.J * rig.sot.control(ticks);
    std::printf(
        "seed %u: SOT vs eq. 14 %.2g (relative), vs exact eq. 11 %.2g of |B⁻¹f|, rates %.3g..%.3g /s, "
        "steady |Jq̇ - B⁻¹f| %.2g\n",
        seed, worstGap, worstToExact, exact.rates.minCoeff(), exact.rates.maxCoeff(), (rdot - exact.steady).norm());
    EXPECT_LT(worstGap, 1e-9);
    // Backward Euler's error on a mode of rate λ is at most about λ·dt/2 of its amplitude.
    EXPECT_LT(worstToExact, exact.rates.maxCoeff() * dt);
    EXPECT_LT((rdot - exact.steady).norm(), 1e-9 * exact.steady.norm());
  }
}

TEST(TaskForce, DiscretisationConvergesToTheExactAdmittanceAtFirstOrder) {
  const Problem p(4);
  const ExactAdmittance exact(p);
  auto worstGap = [&](double dt) {
    Rig rig(p);
    rig.engine.setDt(dt);
    double worst = 0;
    for (int k = 1; k * dt <= 2.0; ++k) {
      worst = std::max(worst, (p.J * rig.sot.control(k) - exact.at(k * dt)).norm() / exact.steady.norm());
    }
    return worst;
  };
  const double coarse = worstGap(0.005);
  const double fine = worstGap(0.0005);
  std::printf("gap to the exact eq. 11: %.3g at dt = 5 ms, %.3g at 0.5 ms\n", coarse, fine);
  EXPECT_GT(coarse / fine, 8.0);
  EXPECT_LT(coarse / fine, 12.0);
}

TEST(TaskForce, OneStepPerTickEvenWhenRecomputedAndRestartAfterAGap) {
  const Problem p(5);
  Rig rig(p);
  const double dt = rig.engine.dt();
  const Matrix6 L = p.inverseLambda();
  const Matrix6 system = Matrix6::Identity() + dt * L * p.B;
  const Vector6 first = system.lu().solve(dt * L * p.f);
  const Vector6 second = system.lu().solve(first + dt * L * p.f);
  EXPECT_LT((Vector6(rig.task.task(1)) - first).norm(), 1e-12);
  rig.task.force.set(graph::Vector(p.f));  // same tick, invalidated: the step is redone, not repeated
  EXPECT_LT((Vector6(rig.task.task(1)) - first).norm(), 1e-12);
  EXPECT_LT((Vector6(rig.task.task(2)) - second).norm(), 1e-12);
  EXPECT_LT((Vector6(rig.task.task(9)) - first).norm(), 1e-12);  // ticks 3-8 missed: from rest
  rig.task.reset();
  EXPECT_LT((Vector6(rig.task.task(9)) - first).norm(), 1e-12);
}

// Joints left out of compliantJoints only carry r (walking: the legs and waist, which pg moves):
// their columns are zero in the task's Jacobian, and the admittance is that of the others, its
// apparent inertia J̃ A⁻¹ J̃ᵀ with the carried columns zeroed.
TEST(TaskForce, CarriedJointsAreLeftOutOfTheJacobianAndTheApparentInertia) {
  const Problem p(8);
  Rig rig(p);
  rig.task.compliantJoints.set(graph::Flags::fromBits("000011111111"));
  const graph::Matrix& J = rig.task.jacobian(1);
  ASSERT_EQ(J.cols(), kDofs);
  EXPECT_EQ(J.leftCols(4).norm(), 0.0);
  EXPECT_EQ(J.rightCols(kDofs - 4), p.J.rightCols(kDofs - 4));
  graph::Matrix carried = p.J;
  carried.leftCols(4).setZero();
  const double dt = rig.engine.dt();
  const Matrix6 L = carried * p.A.llt().solve(carried.transpose());
  const Vector6 first = (Matrix6::Identity() + dt * L * p.B).lu().solve(dt * L * p.f);
  EXPECT_LT((Vector6(rig.task.task(1)) - first).norm(), 1e-12 * first.norm());
  // By default every joint complies.
  rig.task.compliantJoints.set(graph::Flags::all());
  EXPECT_EQ(rig.task.jacobian(2), p.J);
}

// An operator's offset moves r by its changes only, on top of the admittance, through a
// critically damped follower: the first value is where it starts from, a jump of 1 cm is made
// whole with a continuous velocity within the bounds, a recomputation in the tick changes nothing,
// and a wrong offset fails the task naming the signal.
TEST(TaskForce, AnOperatorsOffsetMovesTheContactByItsChanges) {
  const Problem p(9);
  Rig rig(p);
  rig.task.force.set(graph::Vector::Zero(6));
  rig.task.maxVelocity.set(0.2);
  const double dt = rig.engine.dt();
  rig.task.offset.set(graph::Vector::Constant(3, 0.05));  // already 5 cm: no jump
  EXPECT_EQ(Vector6(rig.task.task(1)), Vector6::Zero());
  graph::Vector moved = graph::Vector::Constant(3, 0.05);
  moved[1] += 0.01;
  rig.task.offset.set(moved);
  double travelled = 0, fastest = 0, largestChange = 0, previous = 0;
  for (graph::Time t = 2; t < 2 + 200; ++t) {
    const Vector6 v = rig.task.task(t);
    EXPECT_EQ(Vector6(rig.task.task(t)), v);  // recomputed in the tick: the same
    EXPECT_NEAR(v[0], 0, 1e-15);
    travelled += v[1] * dt;
    fastest = std::max(fastest, v.head<3>().norm());
    largestChange = std::max(largestChange, std::abs(v[1] - previous));
    previous = v[1];
  }
  EXPECT_NEAR(travelled, 0.01, 1e-6);  // 1 s, twenty time constants: all of it
  EXPECT_LE(fastest, 0.2 + 1e-12);
  // w² Δ dt = (1/0.05 s)² × 1 cm × 5 ms: the most the velocity changes in a tick.
  EXPECT_LE(largestChange, 400 * 0.01 * dt + 1e-12);
  rig.task.offset.set(graph::Vector::Constant(2, 0.0));
  EXPECT_THROW(rig.task.task(300), graph::GraphError);
  EXPECT_NE(rig.task.statusText().find("taskForce.offset: expected 3 or 6 finite numbers"), std::string::npos)
      << rig.task.statusText();
}

// With a carrier, what r was asked to do relative to it and did not (here r never moves) is
// asked again at trackingGain, the shortfall counted up to 2 cm only.
TEST(TaskForce, WithACarrierTheShortfallIsAskedAgainUpToTwoCentimetres) {
  const Problem p(10);
  Rig rig(p);
  rig.task.force.set(graph::Vector::Zero(6));
  rig.task.carrier.set(graph::Homogeneous::Identity());
  rig.task.trackingGain.set(10.0);
  rig.task.offset.set(graph::Vector::Zero(3));
  EXPECT_EQ(Vector6(rig.task.task(1)), Vector6::Zero());
  graph::Vector away = graph::Vector::Zero(3);
  away[2] = 0.1;  // 10 cm up, never realized: position stays where it is
  rig.task.offset.set(away);
  Vector6 v = Vector6::Zero();
  for (graph::Time t = 2; t < 2 + 400; ++t) v = rig.task.task(t);
  // The follower has finished; the lag is held at 2 cm: 10/s × 2 cm = 0.2 m/s, straight up.
  EXPECT_NEAR(v[2], 0.2, 1e-6);
  EXPECT_NEAR(v.head<2>().norm(), 0, 1e-9);
}

TEST(TaskForce, WrenchIsMovedToTheContactPointInWorldAxesAndJacobianRotated) {
  const Problem p(6);
  Rig rig(p);
  rig.task.setJacobianFrame(TaskForce::JacobianFrame::Local);
  graph::Homogeneous contact = graph::Homogeneous::Identity();
  contact.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  contact.topRightCorner<3, 1>() = Eigen::Vector3d(0.3, -0.2, 0.8);
  graph::Homogeneous sensor = graph::Homogeneous::Identity();
  sensor.topLeftCorner<3, 3>() = Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  sensor.topRightCorner<3, 1>() = Eigen::Vector3d(0, 0, 0.05);
  rig.task.position.set(contact);
  rig.task.sensorPlacement.set(sensor);
  const Eigen::Matrix3d Rr = contact.topLeftCorner<3, 3>();
  const Eigen::Matrix3d Rs = Rr * sensor.topLeftCorner<3, 3>();

  const graph::Matrix& J = rig.task.jacobian(1);
  ASSERT_EQ(J.rows(), 6);
  EXPECT_LT((J.topRows<3>() - Rr * p.J.topRows<3>()).norm(), 1e-12);
  EXPECT_LT((J.bottomRows<3>() - Rr * p.J.bottomRows<3>()).norm(), 1e-12);
  // Same power for any joint velocity: at the sensor origin, v_s = v_r + ω × (R_r p_rs).
  const graph::Vector& w = rig.task.error(1);
  for (int trial = 0; trial < 5; ++trial) {
    const graph::Vector qdot = graph::Vector::Random(kDofs);
    const Vector6 twist = J * qdot;
    const Eigen::Vector3d sensorVelocity = twist.head<3>() + twist.tail<3>().cross(Rr * sensor.topRightCorner<3, 1>());
    const double sensorPower = (Rs * p.f.head<3>()).dot(sensorVelocity) + (Rs * p.f.tail<3>()).dot(twist.tail<3>());
    EXPECT_NEAR(w.dot(twist), sensorPower, 1e-10 * std::abs(sensorPower));
  }
}

// A 0.9 kg hand on the sensor, seen at the sensor's world orientation R, and a push on top.
graph::Vector handReading(const Eigen::Matrix3d& R, const Eigen::Vector3d& worldPush = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d com(0.005, 0.01, -0.06);
  const Eigen::Vector3d weight(0, 0, -9.81 * 0.9);
  graph::Vector w(6);
  w.head<3>() = R.transpose() * (weight + worldPush);
  w.tail<3>() = com.cross(R.transpose() * weight);
  return w;
}

graph::Homogeneous rotated(double angle, const Eigen::Vector3d& axis) {
  graph::Homogeneous M = graph::Homogeneous::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return M;
}

TEST(TaskForce, CalibrationRemovesTheHandWeightAsTheWristTurns) {
  const Problem p(7);
  Rig rig(p);
  const graph::Homogeneous pose0 = rotated(2.0, Eigen::Vector3d(0.2, 1, 0));
  const graph::Homogeneous pose1 = rotated(1.2, Eigen::Vector3d(1, 0.3, 0.2));
  const graph::Homogeneous pose2 = rotated(0.5, Eigen::Vector3d(0, 0.4, 1));
  const graph::Homogeneous pose3 = rotated(2.5, Eigen::Vector3d(0.3, -0.2, 1));
  rig.task.position.set(pose0);
  rig.task.force.set(handReading(pose0.topLeftCorner<3, 3>()));
  // Uncalibrated, the task sees the hand's weight, 8.8 N down.
  EXPECT_NEAR(rig.task.error(1).head<3>().norm(), 9.81 * 0.9, 1e-9);
  rig.task.runCommand("calibrate", {});
  EXPECT_LT(rig.task.error(1).norm(), 1e-12);
  for (const graph::Homogeneous& pose : {pose1, pose3}) {
    rig.task.position.set(pose);
    rig.task.force.set(handReading(pose.topLeftCorner<3, 3>()));
    rig.task.runCommand("calibrate", std::vector<std::string>{"add"});
  }
  EXPECT_EQ(rig.task.bias().sampleCount(), 3);

  // Turned elsewhere and pushed 5 N along world x at the sensor: the task sees the push only.
  rig.task.position.set(pose2);
  rig.task.force.set(handReading(pose2.topLeftCorner<3, 3>(), Eigen::Vector3d(5, 0, 0)));
  const graph::Vector& w = rig.task.error(2);
  EXPECT_LT((w.head<3>() - Eigen::Vector3d(5, 0, 0)).norm(), 1e-9);
  EXPECT_LT(w.tail<3>().norm(), 1e-8);
  EXPECT_NE(rig.task.statusText().find("3 samples"), std::string::npos) << rig.task.statusText();

  rig.task.runCommand("clearCalibration", {});
  EXPECT_NEAR((rig.task.error(2).head<3>() - Eigen::Vector3d(5, 0, 0)).norm(), 9.81 * 0.9, 1e-9);
}

TEST(TaskForce, DeadbandKeepsSensorNoiseFromMovingTheArm) {
  const Problem p(8);
  Rig rig(p);
  rig.task.forceDeadband.set(1.0);
  rig.task.torqueDeadband.set(0.1);
  graph::Vector noise(6);
  noise << 0.4, -0.5, 0.3, 0.05, -0.04, 0.06;  // |f| = 0.71 N, |τ| = 0.087 N·m
  std::srand(9);
  for (int k = 1; k <= 400; ++k) {
    rig.task.force.set(graph::Vector(noise.cwiseProduct(graph::Vector::Random(6))));
    const graph::Vector& qdot = rig.sot.control(k);
    ASSERT_EQ(rig.sot.failure(), "");
    ASSERT_EQ(qdot.norm(), 0.0) << "tick " << k;
  }
  graph::Vector push(6);
  push << 3, 0, -4, 0, 0.3, 0;  // 5 N, 0.3 N·m: shortened by the bands, same directions
  rig.task.force.set(push);
  const graph::Vector& w = rig.task.error(401);
  EXPECT_LT((w.head<3>() - Eigen::Vector3d(2.4, 0, -3.2)).norm(), 1e-12);
  EXPECT_LT((w.tail<3>() - Eigen::Vector3d(0, 0.2, 0)).norm(), 1e-12);
}

TEST(TaskForce, SaturationBoundsTheReferenceVelocity) {
  const Problem p(10);
  Rig rig(p);
  rig.task.maxVelocity.set(0.3);
  rig.task.maxAngularVelocity.set(1.0);
  graph::Vector push(6);
  push << 2000, 0, 0, 0, 0, 300;  // B⁻¹f far beyond both bounds
  rig.task.force.set(push);
  for (int k = 1; k <= 400; ++k) {
    const Vector6 rdot = p.J * rig.sot.control(k);
    ASSERT_LE(rdot.head<3>().norm(), 0.3 + 1e-9) << "tick " << k;
    ASSERT_LE(rdot.tail<3>().norm(), 1.0 + 1e-9) << "tick " << k;
  }
  EXPECT_NEAR(Vector6(rig.task.task(400)).head<3>().norm(), 0.3, 1e-12);
  EXPECT_TRUE(rig.task.saturated());
  EXPECT_NE(rig.task.statusText().find("(saturated)"), std::string::npos);
}

struct BadInput {
  const char* what;
  std::function<void(TaskForce&)> spoil;
  const char* message;
};

TEST(TaskForce, BadInputGivesZeroControlAStatusAndARestartFromRest) {
  const double nan = std::nan("");
  const std::vector<BadInput> cases = {
      {"NaN wrench", [&](TaskForce& t) { t.force.set(graph::Vector::Constant(6, nan)); }, "NaN"},
      {"short wrench", [](TaskForce& t) { t.force.set(graph::Vector::Zero(5)); }, "expected 6 entries"},
      {"NaN Jacobian",
       [&](TaskForce& t) {
         graph::Matrix J = Problem(11).J;
         J(2, 3) = nan;
         t.Jq.set(J);
       },
       "taskForce.Jq: has a NaN"},
      {"Jacobian of 5 rows", [](TaskForce& t) { t.Jq.set(graph::Matrix(Problem(11).J.topRows(5))); },
       "expected 6 rows"},
      {"singular arm",
       [](TaskForce& t) {
         graph::Matrix J = Problem(11).J;
         J.row(5) = J.row(4);  // a lost direction: no Λ
         t.Jq.set(J);
       },
       "singular"},
      {"inertia of the wrong size", [](TaskForce& t) { t.inertia.set(graph::Matrix::Identity(5, 5)); },
       "expected 12x12"},
      {"indefinite inertia", [](TaskForce& t) { t.inertia.set(graph::Matrix(-graph::Matrix::Identity(kDofs, kDofs))); },
       "not positive definite"},
      {"NaN inertia", [&](TaskForce& t) { t.inertia.set(graph::Matrix::Constant(kDofs, kDofs, nan)); }, "NaN"},
      {"negative damping", [](TaskForce& t) { t.damping.set(graph::Matrix(-Matrix6::Identity())); },
       "B is not positive"},
      {"damping of the wrong size", [](TaskForce& t) { t.damping.set(graph::Matrix::Identity(3, 3)); }, "expected 6x6"},
      {"zero velocity bound", [](TaskForce& t) { t.maxVelocity.set(0.0); }, "maxVelocity: must be"},
      {"NaN position", [&](TaskForce& t) { t.position.set(graph::Homogeneous::Constant(nan)); }, "position: has a NaN"},
  };
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.what);
    const Problem p(11);
    Rig rig(p);
    for (int k = 1; k <= 3; ++k) ASSERT_GT(rig.sot.control(k).norm(), 0);
    c.spoil(rig.task);
    const graph::Vector& qdot = rig.sot.control(4);
    EXPECT_EQ(qdot.size(), kDofs);
    EXPECT_TRUE(qdot.allFinite());
    EXPECT_EQ(qdot.norm(), 0.0);
    EXPECT_NE(rig.sot.failure().find("task 'taskForce'"), std::string::npos) << rig.sot.failure();
    EXPECT_NE(rig.sot.failure().find(c.message), std::string::npos) << rig.sot.failure();
    EXPECT_NE(rig.task.statusText().find("failed at tick 4"), std::string::npos) << rig.task.statusText();
    EXPECT_NE(rig.task.statusText().find(c.message), std::string::npos) << rig.task.statusText();
    EXPECT_NE(rig.task.statusText().find("failed ticks so far: 1\n"), std::string::npos) << rig.task.statusText();

    // Repaired: the next tick is the first step from rest, not a continuation.
    Rig fresh(p);
    const graph::Vector firstStep = fresh.sot.control(1);
    Rig repaired(p);
    repaired.sot.control(1);
    repaired.sot.control(2);
    c.spoil(repaired.task);
    repaired.sot.control(3);
    repaired.task.force.set(graph::Vector(p.f));
    repaired.task.Jq.set(p.J);
    repaired.task.inertia.set(p.A);
    repaired.task.damping.set(graph::Matrix(p.B));
    repaired.task.maxVelocity.set(1e9);
    repaired.task.position.set(graph::Homogeneous::Identity());
    EXPECT_LT((repaired.sot.control(4) - firstStep).norm(), 1e-12 * firstStep.norm());
    EXPECT_NE(repaired.task.statusText().find("ok at tick 4"), std::string::npos) << repaired.task.statusText();
  }
}

TEST(TaskForce, RefusesFeatures) {
  const Problem p(12);
  Rig rig(p);
  rig.engine.pool().create("FeatureGeneric", "feature");
  EXPECT_THROW(rig.task.runCommand("add", std::vector<std::string>{"feature"}), graph::GraphError);
}

TEST(TaskForce, SteadyStateTickAllocatesNothing) {
  const Problem p(13);
  Rig rig(p);
  rig.task.setJacobianFrame(TaskForce::JacobianFrame::Local);
  rig.task.position.set(rotated(0.3, Eigen::Vector3d(1, 1, 0)));
  rig.task.force.set(handReading(rotated(0.3, Eigen::Vector3d(1, 1, 0)).topLeftCorner<3, 3>()));
  rig.task.runCommand("calibrate", {});
  rig.task.forceDeadband.set(1.0);
  for (graph::Time t = 1; t <= 3; ++t) rig.sot.control(t);
  long allocations = 0;
  graph::Vector push =
      handReading(rotated(0.3, Eigen::Vector3d(1, 1, 0)).topLeftCorner<3, 3>(), Eigen::Vector3d(4, 0, 0));
  for (graph::Time t = 4; t <= 50; ++t) {
    push[0] += 0.01;
    rig.task.force.set(push);  // as a device publishes it; set itself copies into its buffer
    sot::test::AllocationScope scope;
    rig.sot.control(t);
    allocations += scope.allocations();
  }
  EXPECT_EQ(rig.sot.failure(), "");
  EXPECT_GT(rig.sot.control(50).norm(), 0);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace sot::force
