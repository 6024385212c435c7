// Joint-space inertia, inverse dynamics and ZMP against each other and against the
// Lagrangian written with finite differences of the kinetic and potential energies.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "hrp2_fixture.hh"
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/inverse_dynamics.hh>
#include <sot/model/joint_space_inertia.hh>
#include <sot/model/model_error.hh>
#include <sot/model/zmp.hh>

namespace sot::model {
namespace {

using test::hrp2;
using test::randomConfiguration;
using test::randomVector;

// ½ Σ (m |v_c|² + ωᵀ I_c ω) from the world Jacobians of the bodies: independent of the CRBA.
double kineticEnergyFromJacobians(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  Data data(model);
  forwardKinematics(model, data, q);
  Matrix6X J(6, model.nv);
  double energy = 0;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    frameJacobian(model, data, model.frameIndex(body.name), ReferenceFrame::World, J);
    const Vector6d twist = J * qdot;
    const Eigen::Matrix3d R = data.bodyPlacements[b].linear();
    const Eigen::Vector3d omega = twist.tail<3>();
    const Eigen::Vector3d comVelocity = twist.head<3>() + omega.cross(R * body.com);
    energy += 0.5 * body.mass * comVelocity.squaredNorm() + 0.5 * omega.dot(R * body.inertia * R.transpose() * omega);
  }
  return energy;
}

TEST(JointSpaceInertia, IsSymmetricPositiveDefinite) {
  const Model& model = hrp2();
  Data data(model);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::MatrixXd A = jointSpaceInertia(model, data, randomConfiguration(seed));
    EXPECT_LT((A - A.transpose()).norm(), 1e-12);
    const Eigen::LLT<Eigen::MatrixXd> cholesky(A);
    EXPECT_EQ(cholesky.info(), Eigen::Success);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().minCoeff(), 0.0);
    EXPECT_NEAR(A(0, 0), model.totalMass, 1e-12);
    EXPECT_NEAR(A(2, 2), model.totalMass, 1e-12);
  }
}

// The tree follows the URDF's: a leg hangs from the waist, a hand from the chest, and two limbs
// share only their ancestors. A is zero between coordinates on different branches: moving one
// joint moves no body of the other's subtree.
TEST(JointSpaceInertia, IsZeroOffItsTree) {
  const Model& model = hrp2();
  const std::vector<int> tree = inertiaTree(model);
  ASSERT_EQ(tree.size(), 36u);
  const auto coordinate = [&](const std::string& joint) {
    const auto found = std::find(model.jointNames.begin(), model.jointNames.end(), joint);
    EXPECT_NE(found, model.jointNames.end()) << joint;
    return 6 + static_cast<int>(found - model.jointNames.begin());
  };
  const auto chain = [&](int k) {
    std::vector<int> ancestors;
    for (int j = tree[static_cast<std::size_t>(k)]; j >= 0; j = tree[static_cast<std::size_t>(j)]) {
      EXPECT_LT(j, k);
      ancestors.push_back(j);
    }
    return ancestors;
  };
  const auto hangsFrom = [&](int k, int ancestor) {
    const std::vector<int> ancestors = chain(k);
    return std::find(ancestors.begin(), ancestors.end(), ancestor) != ancestors.end();
  };
  EXPECT_EQ(tree[0], -1);
  EXPECT_EQ(chain(5), (std::vector<int>{4, 3, 2, 1, 0}));
  EXPECT_EQ(tree[static_cast<std::size_t>(coordinate("RLEG_JOINT0"))], 5);
  EXPECT_TRUE(hangsFrom(coordinate("RLEG_JOINT5"), coordinate("RLEG_JOINT0")));
  EXPECT_FALSE(hangsFrom(coordinate("RLEG_JOINT5"), coordinate("LLEG_JOINT0")));
  EXPECT_TRUE(hangsFrom(coordinate("RARM_JOINT6"), coordinate("CHEST_JOINT1")));
  EXPECT_FALSE(hangsFrom(coordinate("RARM_JOINT6"), coordinate("LARM_JOINT0")));
  EXPECT_FALSE(hangsFrom(coordinate("HEAD_JOINT1"), coordinate("RARM_JOINT0")));

  Data data(model);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::MatrixXd A = jointSpaceInertia(model, data, randomConfiguration(seed));
    int offTree = 0;
    for (int i = 0; i < 36; ++i) {
      for (int j = 0; j < i; ++j) {
        if (hangsFrom(i, j)) continue;
        ++offTree;
        EXPECT_EQ(A(i, j), 0) << model.jointNames[static_cast<std::size_t>(i - 6)] << ", " << j;
      }
    }
    EXPECT_GT(offTree, 200);
  }
}

TEST(JointSpaceInertia, GivesTheKineticEnergy) {
  const Model& model = hrp2();
  Data data(model);
  for (unsigned seed : {4u, 5u, 6u}) {
    const Eigen::VectorXd q = randomConfiguration(seed), qdot = randomVector(36, seed + 100);
    const double energy = 0.5 * qdot.dot(jointSpaceInertia(model, data, q) * qdot);
    EXPECT_NEAR(energy, kineticEnergyFromJacobians(model, q, qdot), 1e-10 * energy);
  }
}

// After forwardKinematics at q, the inertia needs no pass of its own: the same matrix to the
// last bit (in data.inertia or in a matrix of the caller's), and the frames forwardKinematics placed are left as they
// were (Dynamic's op points read them after the inertia).
TEST(JointSpaceInertia, AfterKinematicsIsTheSameAtTheSamePlacements) {
  const Model& model = hrp2();
  Data own(model), shared(model);
  for (unsigned seed : {10u, 11u, 12u}) {
    const Eigen::VectorXd q = randomConfiguration(seed);
    const Eigen::MatrixXd expected = jointSpaceInertia(model, own, q);
    forwardKinematics(model, shared, q);
    const std::vector<Eigen::Isometry3d> frames = shared.framePlacements;
    EXPECT_EQ(jointSpaceInertiaAfterKinematics(model, shared), expected);
    Eigen::MatrixXd into = Eigen::MatrixXd::Constant(36, 36, 7.0);  // every entry overwritten
    jointSpaceInertiaAfterKinematics(model, shared, into);
    EXPECT_EQ(into, expected);
    for (std::size_t f = 0; f < frames.size(); ++f) EXPECT_EQ(shared.framePlacements[f].matrix(), frames[f].matrix());
  }
}

TEST(InverseDynamics, IsInertiaTimesAccelerationPlusBias) {
  const Model& model = hrp2();
  Data data(model);
  for (unsigned seed : {7u, 8u, 9u}) {
    const Eigen::VectorXd q = randomConfiguration(seed), qdot = randomVector(36, seed + 100),
                          qddot = randomVector(36, seed + 200, 3.0);
    const Eigen::VectorXd tau = inverseDynamics(model, data, q, qdot, qddot);
    const Eigen::VectorXd bias = inverseDynamics(model, data, q, qdot, Eigen::VectorXd::Zero(36));
    const Eigen::MatrixXd A = jointSpaceInertia(model, data, q);
    EXPECT_LT((tau - (A * qddot + bias)).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(InverseDynamics, GravityIsTheGradientOfThePotentialEnergy) {
  const Model& model = hrp2();
  Data data(model), probe(model);
  const Eigen::VectorXd q = randomConfiguration(10);
  const Eigen::VectorXd g = gravityTorques(model, data, q);
  const auto potential = [&](const Eigen::VectorXd& state) {
    forwardKinematics(model, probe, state);
    return -model.totalMass * model.gravity.dot(centerOfMass(model, probe));
  };
  constexpr double h = 1e-6;
  for (int k = 0; k < model.nv; ++k) {
    const Eigen::VectorXd dq = h * Eigen::VectorXd::Unit(model.nv, k);
    EXPECT_NEAR(g[k], (potential(q + dq) - potential(q - dq)) / (2 * h), 1e-6) << "coordinate " << k;
  }
  EXPECT_NEAR(g[2], 9.81 * model.totalMass, 1e-9);
}

// Lagrange: b(q, q̇) = Ȧ·q̇ − ∂T/∂q, with Ȧ and ∂T/∂q by central differences of the CRBA.
TEST(InverseDynamics, VelocityTermsFollowFromTheLagrangian) {
  const Model& model = hrp2();
  Data data(model);
  constexpr double h = 1e-6;
  for (unsigned seed : {11u, 12u}) {
    const Eigen::VectorXd q = randomConfiguration(seed), qdot = randomVector(36, seed + 100);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(36);
    // Copies: both calls return the same data.torques.
    const Eigen::VectorXd withVelocity = inverseDynamics(model, data, q, qdot, zero);
    const Eigen::VectorXd gravity = gravityTorques(model, data, q);
    const Eigen::VectorXd bias = withVelocity - gravity;
    const Eigen::MatrixXd Aplus = jointSpaceInertia(model, data, q + h * qdot);
    const Eigen::MatrixXd Aminus = jointSpaceInertia(model, data, q - h * qdot);
    Eigen::VectorXd expected = (Aplus - Aminus) / (2 * h) * qdot;
    for (int k = 0; k < model.nv; ++k) {
      const Eigen::VectorXd dq = h * Eigen::VectorXd::Unit(model.nv, k);
      const double Tplus = 0.5 * qdot.dot(jointSpaceInertia(model, data, q + dq) * qdot);
      const double Tminus = 0.5 * qdot.dot(jointSpaceInertia(model, data, q - dq) * qdot);
      expected[k] -= (Tplus - Tminus) / (2 * h);
    }
    EXPECT_LT((bias - expected).cwiseAbs().maxCoeff(), 1e-6) << "seed " << seed;
  }
}

TEST(InverseDynamics, WrongSizesAreErrors) {
  const Model& model = hrp2();
  Data data(model);
  const Eigen::VectorXd q = test::halfSitting();
  try {
    inverseDynamics(model, data, q, Eigen::VectorXd::Zero(35), Eigen::VectorXd::Zero(36));
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("velocity has 35 entries, hrp2.urdf expects 36"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(jointSpaceInertia(model, data, Eigen::VectorXd::Zero(7)), ModelError);
  EXPECT_THROW(gravityTorques(model, data, Eigen::VectorXd::Zero(37)), ModelError);
}

TEST(Zmp, OfAStaticPostureIsTheComGroundProjection) {
  const Model& model = hrp2();
  Data data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(36);
  for (unsigned seed : {13u, 14u}) {
    const Eigen::VectorXd q = randomConfiguration(seed);
    const Eigen::Vector3d p = zmp(model, data, q, zero, zero);
    forwardKinematics(model, data, q);
    const Eigen::Vector3d com = centerOfMass(model, data);
    EXPECT_NEAR(p.x(), com.x(), 1e-12);
    EXPECT_NEAR(p.y(), com.y(), 1e-12);
    EXPECT_EQ(p.z(), 0.0);
  }
}

// A rigid robot (joints still) accelerating horizontally: the cart-table ZMP x − z·ẍ/g.
TEST(Zmp, OfATranslatingRobotIsTheCartTableZmp) {
  const Model& model = hrp2();
  Data data(model);
  const Eigen::VectorXd q = test::halfSitting();
  Eigen::VectorXd qddot = Eigen::VectorXd::Zero(36);
  qddot[0] = 0.8;
  qddot[1] = -0.5;
  const Eigen::Vector3d p = zmp(model, data, q, Eigen::VectorXd::Zero(36), qddot);
  forwardKinematics(model, data, q);
  const Eigen::Vector3d com = centerOfMass(model, data);
  EXPECT_NEAR(p.x(), com.x() - com.z() * 0.8 / 9.81, 1e-12);
  EXPECT_NEAR(p.y(), com.y() + com.z() * 0.5 / 9.81, 1e-12);
}

TEST(Zmp, UndefinedInFreeFall) {
  const Model& model = hrp2();
  Data data(model);
  Eigen::VectorXd qddot = Eigen::VectorXd::Zero(36);
  qddot[2] = -9.81;
  EXPECT_THROW(zmp(model, data, test::halfSitting(), Eigen::VectorXd::Zero(36), qddot), ModelError);
}

}  // namespace
}  // namespace sot::model
