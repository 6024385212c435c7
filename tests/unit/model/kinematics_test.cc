// Forward kinematics, frame Jacobians and the centre of mass against finite differences and
// against the URDF's own link data.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include "hrp2_fixture.hh"
#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/frame_jacobian.hh>
#include <sot/model/free_flyer.hh>
#include <sot/model/model_error.hh>

namespace sot::model {
namespace {

using test::halfSitting;
using test::hrp2;

constexpr double kStep = 1e-6;

// Finite-difference twist [v; ω] (world) of a frame when the state moves along q̇ at unit speed.
Vector6d numericalTwist(const Model& model, int frame, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  Data plus(model), minus(model);
  forwardKinematics(model, plus, q + kStep * qdot);
  forwardKinematics(model, minus, q - kStep * qdot);
  const auto& Xp = plus.framePlacements[static_cast<std::size_t>(frame)];
  const auto& Xm = minus.framePlacements[static_cast<std::size_t>(frame)];
  Vector6d twist;
  twist.head<3>() = (Xp.translation() - Xm.translation()) / (2 * kStep);
  // Ṙ·Rᵀ = [ω]×; both placements are within 1e-6 of the centre.
  const Eigen::Matrix3d W = (Xp.linear() - Xm.linear()) / (2 * kStep) * (0.5 * (Xp.linear() + Xm.linear())).transpose();
  twist.tail<3>() << 0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1));
  return twist;
}

TEST(ForwardKinematics, SolesOnTheGroundInHalfSitting) {
  const Model& model = hrp2();
  Data data(model);
  forwardKinematics(model, data, halfSitting());
  for (const char* sole : {"RLEG_SOLE", "LLEG_SOLE"}) {
    const auto& X = data.framePlacements[static_cast<std::size_t>(model.frameIndex(sole))];
    EXPECT_NEAR(X.translation().z(), 0.0, 1e-3) << sole;
    EXPECT_TRUE(X.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-5)) << sole;
  }
  // Symmetric legs: soles at y = ±0.095 (hip 0.060 + ankle 0.035), at the same x.
  const auto right = data.framePlacements[static_cast<std::size_t>(model.frameIndex("RLEG_SOLE"))].translation();
  const auto left = data.framePlacements[static_cast<std::size_t>(model.frameIndex("LLEG_SOLE"))].translation();
  EXPECT_NEAR(right.y(), -0.095, 1e-12);
  EXPECT_NEAR(left.y(), 0.095, 1e-12);
  EXPECT_NEAR(right.x(), left.x(), 1e-12);
}

TEST(ForwardKinematics, BasePlacementFollowsTheRpyConvention) {
  const Model& model = hrp2();
  Data data(model);
  Eigen::VectorXd q = halfSitting();
  q.segment<3>(0) << 0.1, -0.2, 0.7;
  q.segment<3>(3) << 0.3, -0.2, 1.1;
  forwardKinematics(model, data, q);
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_TRUE(data.bodyPlacements[0].linear().isApprox(expected, 1e-14));
  EXPECT_TRUE(data.bodyPlacements[0].translation().isApprox(Eigen::Vector3d(0.1, -0.2, 0.7)));
  EXPECT_TRUE(rotationToRpy(expected).isApprox(Eigen::Vector3d(0.3, -0.2, 1.1), 1e-14));
}

TEST(ForwardKinematics, WrongSizeIsAnError) {
  const Model& model = hrp2();
  Data data(model);
  EXPECT_THROW(forwardKinematics(model, data, Eigen::VectorXd::Zero(30)), ModelError);
}

// One frame's chain alone gives the whole tree's placement of that frame.
TEST(FramePlacement, IsForwardKinematicsPlacementForEveryFrame) {
  const Model& model = hrp2();
  Data data(model);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd q = test::randomConfiguration(seed);
    forwardKinematics(model, data, q);
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
      const Eigen::Matrix4d whole = data.framePlacements[static_cast<std::size_t>(f)].matrix();
      EXPECT_LT((framePlacement(model, q, f).matrix() - whole).cwiseAbs().maxCoeff(), 1e-14)
          << model.frames[static_cast<std::size_t>(f)].name << ", state " << seed;
    }
  }
}

TEST(FramePlacement, BadFrameOrStateIsAnError) {
  const Model& model = hrp2();
  const Eigen::VectorXd q = halfSitting();
  EXPECT_THROW(framePlacement(model, q, -1), ModelError);
  EXPECT_THROW(framePlacement(model, q, static_cast<int>(model.frames.size())), ModelError);
  EXPECT_THROW(framePlacement(model, Eigen::VectorXd::Zero(30), 0), ModelError);
}

class FrameJacobian : public ::testing::TestWithParam<unsigned> {};

TEST_P(FrameJacobian, MatchesFiniteDifferencesForEveryFrame) {
  const Model& model = hrp2();
  Data data(model);
  const Eigen::VectorXd q = test::randomConfiguration(GetParam());
  forwardKinematics(model, data, q);
  Matrix6X world(6, model.nv), local(6, model.nv);
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
    frameJacobian(model, data, f, ReferenceFrame::World, world);
    frameJacobian(model, data, f, ReferenceFrame::Local, local);
    const Eigen::Matrix3d R = data.framePlacements[static_cast<std::size_t>(f)].linear();
    for (int k = 0; k < model.nv; ++k) {
      const Vector6d numeric = numericalTwist(model, f, q, Eigen::VectorXd::Unit(model.nv, k));
      EXPECT_LT((world.col(k) - numeric).norm(), 1e-6)
          << model.frames[static_cast<std::size_t>(f)].name << " column " << k;
      Vector6d numericLocal;
      numericLocal << R.transpose() * numeric.head<3>(), R.transpose() * numeric.tail<3>();
      EXPECT_LT((local.col(k) - numericLocal).norm(), 1e-6)
          << model.frames[static_cast<std::size_t>(f)].name << " column " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RandomStates, FrameJacobian, ::testing::Values(1u, 2u, 3u));

TEST(FrameJacobianErrors, FrameOutOfRange) {
  const Model& model = hrp2();
  Data data(model);
  Matrix6X J;
  EXPECT_THROW(frameJacobian(model, data, 38, ReferenceFrame::World, J), ModelError);
}

TEST(CenterOfMass, IsTheMassWeightedMeanOfTheUrdfLinks) {
  const Model& model = hrp2();
  const auto urdf = urdf::parseURDFFile(test::hrp2UrdfPath());
  ASSERT_TRUE(urdf);
  Data data(model);
  const Eigen::VectorXd q = test::randomConfiguration(7);
  forwardKinematics(model, data, q);
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double mass = 0;
  for (const Frame& frame : model.frames) {
    const auto link = urdf->getLink(frame.name);
    if (!link->inertial) continue;
    const auto& p = link->inertial->origin.position;
    const auto& X = data.framePlacements[static_cast<std::size_t>(model.frameIndex(frame.name))];
    weighted += link->inertial->mass * (X * Eigen::Vector3d(p.x, p.y, p.z));
    mass += link->inertial->mass;
  }
  EXPECT_NEAR(mass, model.totalMass, 1e-12);
  EXPECT_LT((centerOfMass(model, data) - weighted / mass).norm(), 1e-12);
  centerOfMassJacobian(model, data);
  EXPECT_LT((data.com - weighted / mass).norm(), 1e-12) << "the Jacobian's CoM";
}

TEST(CenterOfMass, HalfSittingComIsAboveTheFeet) {
  const Model& model = hrp2();
  Data data(model);
  forwardKinematics(model, data, halfSitting());
  const Eigen::Vector3d com = centerOfMass(model, data);
  EXPECT_NEAR(com.y(), 0.0, 3e-3);  // the .rob's left hand is 0.01 m longer than the right
  EXPECT_GT(com.z(), 0.6);
  EXPECT_LT(com.z(), 0.9);
  EXPECT_LT(std::abs(com.x()), 0.1);  // within the feet (x ∈ [-0.1056, 0.1356] about the ankle)
}

TEST(CenterOfMass, JacobianMatchesFiniteDifferences) {
  const Model& model = hrp2();
  Data data(model), plus(model), minus(model);
  for (unsigned seed : {4u, 5u}) {
    const Eigen::VectorXd q = test::randomConfiguration(seed);
    forwardKinematics(model, data, q);
    const Matrix3X J = centerOfMassJacobian(model, data);
    for (int k = 0; k < model.nv; ++k) {
      const Eigen::VectorXd dq = kStep * Eigen::VectorXd::Unit(model.nv, k);
      forwardKinematics(model, plus, q + dq);
      forwardKinematics(model, minus, q - dq);
      const Eigen::Vector3d numeric = (centerOfMass(model, plus) - centerOfMass(model, minus)) / (2 * kStep);
      EXPECT_LT((J.col(k) - numeric).norm(), 1e-6) << "column " << k;
    }
  }
}

TEST(FreeFlyer, RpyRateMatrixGivesTheAngularVelocity) {
  const Eigen::Vector3d rpy(0.4, -0.7, 2.0), rates(0.3, -1.1, 0.6);
  const Eigen::Matrix3d Rdot = (rpyToRotation(rpy + kStep * rates) - rpyToRotation(rpy - kStep * rates)) / (2 * kStep);
  const Eigen::Matrix3d W = Rdot * rpyToRotation(rpy).transpose();
  const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
  EXPECT_LT((rpyRatesToAngularVelocity(rpy) * rates - omega).norm(), 1e-8);
  const Eigen::Matrix3d numericDerivative =
      (rpyRatesToAngularVelocity(rpy + kStep * rates) - rpyRatesToAngularVelocity(rpy - kStep * rates)) / (2 * kStep);
  EXPECT_LT((rpyRatesToAngularVelocityDerivative(rpy, rates) - numericDerivative).norm(), 1e-8);
}

}  // namespace
}  // namespace sot::model
