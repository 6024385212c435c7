// Feature errors against their definition and feature Jacobians against finite differences of
// the error, on HRP-2 frames computed by sot_model.
#include "hrp2_kinematics.hh"

#include <sot/core/feature/feature_generic.hh>
#include <sot/core/feature/feature_joint_limits.hh>
#include <sot/core/feature/feature_point6d.hh>
#include <sot/core/feature/feature_point6d_relative.hh>
#include <sot/core/feature/feature_posture.hh>
#include <sot/core/feature/feature_visual_point.hh>
#include <sot/core/feature/rotation_vector.hh>
#include <sot/core/feature/row_selection.hh>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>

namespace sot::core::test {
namespace {

graph::Vector randomVector(int n, unsigned seed, double scale) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-scale, scale);
  graph::Vector v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(generator);
  return v;
}

graph::Vector testState(unsigned seed) {
  graph::Vector q = halfSitting() + randomVector(36, seed, 0.3);
  return q;
}

// Sets the feature's inputs for state q (through `setInputs`), then reads error or jacobian.
// Each evaluation uses a new time so that nothing cached is reused.
struct FeatureProbe {
  Feature& feature;
  std::function<void(const graph::Vector&)> setInputs;
  graph::Time time = 0;

  graph::Vector error(const graph::Vector& q) {
    setInputs(q);
    return feature.error(++time);
  }
  graph::Matrix jacobian(const graph::Vector& q) {
    setInputs(q);
    return feature.jacobian(++time);
  }
  // Central differences of the error, column by column.
  graph::Matrix numericJacobian(const graph::Vector& q, double h = 1e-6) {
    const graph::Vector e0 = error(q);
    graph::Matrix J(e0.size(), q.size());
    for (int i = 0; i < q.size(); ++i) {
      graph::Vector plus = q, minus = q;
      plus[i] += h;
      minus[i] -= h;
      J.col(i) = (error(plus) - error(minus)) / (2 * h);
    }
    return J;
  }
};

void expectJacobianMatchesFiniteDifferences(FeatureProbe& probe, const graph::Vector& q, double tolerance = 1e-6) {
  const graph::Matrix analytic = probe.jacobian(q);
  const graph::Matrix numeric = probe.numericJacobian(q);
  ASSERT_EQ(analytic.rows(), numeric.rows());
  ASSERT_EQ(analytic.cols(), numeric.cols());
  EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), tolerance) << "analytic:\n"
                                                                   << analytic << "\nnumeric:\n"
                                                                   << numeric;
}

graph::Homogeneous offsetPose(const graph::Homogeneous& pose, const Eigen::Vector3d& translation,
                              const Eigen::Vector3d& rotation) {
  graph::Homogeneous M = pose;
  M.topRightCorner<3, 1>() += translation;
  M.topLeftCorner<3, 3>() =
      pose.topLeftCorner<3, 3>() * Eigen::AngleAxisd(rotation.norm(), rotation.normalized()).toRotationMatrix();
  return M;
}

TEST(RotationVector, InverseRightJacobianMapsAngularVelocityToRotationVectorRate) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const Eigen::Vector3d phi = randomVector(3, seed, 1.5);
    const Eigen::Vector3d omega = randomVector(3, seed + 10, 1.0);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix();
    ASSERT_LT((rotationVector(R) - phi).norm(), 1e-12);
    const double h = 1e-6;
    auto turned = [&](double s) {
      return rotationVector(R * Eigen::AngleAxisd(s * omega.norm(), omega.normalized()).toRotationMatrix());
    };
    const Eigen::Vector3d numeric = (turned(h) - turned(-h)) / (2 * h);
    EXPECT_LT((inverseRightJacobian(phi) * omega - numeric).norm(), 1e-8);
  }
  // Near zero the series branch is used: Jr⁻¹ → I.
  EXPECT_LT((inverseRightJacobian(Eigen::Vector3d(1e-7, 0, 0)) - Eigen::Matrix3d::Identity()).norm(), 1e-6);
}

TEST(FeatureGeneric, ErrorIsValueMinusDesiredAndJacobianPassesThrough) {
  Hrp2Kinematics kin;
  FeatureGeneric com("featureCom");
  FeatureGeneric comDes("featureComDes");
  const graph::Vector target = (graph::Vector(3) << 0.03, 0, 0.7).finished();
  comDes.errorIN.set(target);
  com.sdes.set(graph::EntityRef{&comDes});
  FeatureProbe probe{com, [&](const graph::Vector& q) {
                       kin.update(q);
                       com.errorIN.set(kin.com());
                       com.jacobianIN.set(kin.comJacobian());
                     }};
  const graph::Vector q = testState(1);
  kin.update(q);
  EXPECT_LT((probe.error(q) - (kin.com() - target)).norm(), 1e-15);
  expectJacobianMatchesFiniteDifferences(probe, q);

  // Changing the desired value is seen at the same tick: the desired feature is a dependency.
  const graph::Time t = probe.time;
  const graph::Vector before = com.error(t);
  comDes.errorIN.set(target + graph::Vector::Ones(3));
  EXPECT_LT((com.error(t) - (before - graph::Vector::Ones(3))).norm(), 1e-15);

  // Without a desired feature, s* = 0.
  com.sdes.set(graph::EntityRef{});
  EXPECT_LT((com.error(t) - com.errorIN(t)).norm(), 1e-15);
}

TEST(FeatureGeneric, SelectionKeepsTheChosenRows) {
  FeatureGeneric f("f");
  f.errorIN.set((graph::Vector(4) << 1, 2, 3, 4).finished());
  f.jacobianIN.set(graph::Matrix::Identity(4, 5));
  f.selec.set(graph::Flags::fromBits("1010"));
  const graph::Vector& e = f.error(0);
  ASSERT_EQ(e.size(), 2);
  EXPECT_EQ(e[0], 1);
  EXPECT_EQ(e[1], 3);
  const graph::Matrix& J = f.jacobian(0);
  ASSERT_EQ(J.rows(), 2);
  EXPECT_EQ(J(0, 0), 1);
  EXPECT_EQ(J(1, 2), 1);
  EXPECT_EQ(J.sum(), 2);
}

TEST(FeatureGeneric, DesiredOfAnotherSizeIsAnErrorNamingBoth) {
  FeatureGeneric f("f");
  FeatureGeneric d("fDes");
  f.errorIN.set(graph::Vector::Zero(3));
  d.errorIN.set(graph::Vector::Zero(2));
  f.sdes.set(graph::EntityRef{&d});
  try {
    f.error(0);
    FAIL() << "expected an error";
  } catch (const graph::GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("fDes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3"), std::string::npos) << e.what();
  }
}

class Point6dTest : public ::testing::TestWithParam<model::ReferenceFrame> {};

TEST_P(Point6dTest, ErrorIsTranslationAndRotationVectorAndJacobianMatchesFiniteDifferences) {
  const model::ReferenceFrame frame = GetParam();
  Hrp2Kinematics kin;
  FeaturePoint6d wrist("featureWrist");
  FeaturePoint6d wristDes("featureWristDes");
  if (frame == model::ReferenceFrame::World) wrist.setJacobianFrame(FeaturePoint6d::JacobianFrame::World);
  const graph::Vector q = testState(2);
  kin.update(q);
  const graph::Homogeneous target = offsetPose(kin.pose("RARM_LINK6"), {0.2, -0.05, 0.1}, {0.4, -0.3, 0.5});
  wristDes.position.set(target);
  wrist.sdes.set(graph::EntityRef{&wristDes});
  FeatureProbe probe{wrist, [&](const graph::Vector& x) {
                       kin.update(x);
                       wrist.position.set(kin.pose("RARM_LINK6"));
                       wrist.Jq.set(kin.jacobian("RARM_LINK6", frame));
                     }};
  const graph::Vector e = probe.error(q);
  const graph::Homogeneous M = kin.pose("RARM_LINK6");
  EXPECT_LT((e.head<3>() - (M.topRightCorner<3, 1>() - target.topRightCorner<3, 1>())).norm(), 1e-14);
  // exp([φ]×) takes the desired orientation to the current one: R = R*·exp([φ]×).
  const Eigen::Vector3d phi = e.tail<3>();
  const Eigen::Matrix3d fromPhi = Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix();
  EXPECT_LT((target.topLeftCorner<3, 3>() * fromPhi - M.topLeftCorner<3, 3>()).norm(), 1e-12);
  expectJacobianMatchesFiniteDifferences(probe, q);
}

INSTANTIATE_TEST_SUITE_P(JacobianFrames, Point6dTest,
                         ::testing::Values(model::ReferenceFrame::Local, model::ReferenceFrame::World));

TEST(FeaturePoint6d, NoDesiredMeansTheIdentityAndSelectionKeepsTranslation) {
  FeaturePoint6d f("f");
  graph::Homogeneous M = graph::Homogeneous::Identity();
  M.topRightCorner<3, 1>() << 1, 2, 3;
  f.position.set(M);
  f.Jq.set(graph::Matrix::Identity(6, 8));
  f.selec.set(graph::Flags::fromBits("111000"));
  const graph::Vector& e = f.error(0);
  ASSERT_EQ(e.size(), 3);
  EXPECT_EQ(e, (graph::Vector(3) << 1, 2, 3).finished());
  EXPECT_EQ(f.jacobian(0).rows(), 3);
}

class Point6dRelativeTest : public ::testing::TestWithParam<model::ReferenceFrame> {};

TEST_P(Point6dRelativeTest, JacobianMatchesFiniteDifferences) {
  const model::ReferenceFrame frame = GetParam();
  Hrp2Kinematics kin;
  FeaturePoint6dRelative twoFeet("featureTwofeet");
  FeaturePoint6dRelative twoFeetDes("featureTwofeetDes");
  if (frame == model::ReferenceFrame::World) twoFeet.setJacobianFrame(FeaturePoint6d::JacobianFrame::World);
  const graph::Vector q = testState(3);
  kin.update(q);
  // The desired relative pose: the left foot (reference) 0.3 m to the left of the right one, turned.
  twoFeetDes.position.set(offsetPose(graph::Homogeneous::Identity(), {0.05, -0.3, 0.02}, {0.1, 0.2, -0.3}));
  twoFeetDes.positionRef.set(graph::Homogeneous::Identity());
  twoFeet.sdes.set(graph::EntityRef{&twoFeetDes});
  FeatureProbe probe{twoFeet, [&](const graph::Vector& x) {
                       kin.update(x);
                       twoFeet.position.set(kin.pose("RLEG_LINK5"));
                       twoFeet.positionRef.set(kin.pose("LLEG_LINK5"));
                       twoFeet.Jq.set(kin.jacobian("RLEG_LINK5", frame));
                       twoFeet.JqRef.set(kin.jacobian("LLEG_LINK5", frame));
                     }};
  const graph::Vector e = probe.error(q);
  const graph::Homogeneous relative = kin.pose("LLEG_LINK5").inverse() * kin.pose("RLEG_LINK5");
  EXPECT_LT((e.head<3>() - (relative.topRightCorner<3, 1>() - Eigen::Vector3d(0.05, -0.3, 0.02))).norm(), 1e-12);
  expectJacobianMatchesFiniteDifferences(probe, q);
}

INSTANTIATE_TEST_SUITE_P(JacobianFrames, Point6dRelativeTest,
                         ::testing::Values(model::ReferenceFrame::Local, model::ReferenceFrame::World));

TEST(FeatureVisualPoint, InteractionMatrixMatchesFiniteDifferencesOfTheProjection) {
  Hrp2Kinematics kin;
  FeatureVisualPoint point("featurePoint");
  FeatureVisualPoint pointDes("featurePointDes");
  pointDes.xy.set((graph::Vector(2) << 0.05, -0.02).finished());
  point.sdes.set(graph::EntityRef{&pointDes});
  const graph::Vector q = testState(4);
  kin.update(q);
  const graph::Homogeneous camera0 = kin.pose("GAZE");
  // A point fixed in the world, about 1 m in front of the camera's z axis.
  const Eigen::Vector3d world =
      camera0.topLeftCorner<3, 3>() * Eigen::Vector3d(0.1, -0.05, 1.0) + camera0.topRightCorner<3, 1>();
  FeatureProbe probe{point, [&](const graph::Vector& x) {
                       kin.update(x);
                       const graph::Homogeneous camera = kin.pose("GAZE");
                       const Eigen::Vector3d P =
                           camera.topLeftCorner<3, 3>().transpose() * (world - camera.topRightCorner<3, 1>());
                       point.xy.set((graph::Vector(2) << P.x() / P.z(), P.y() / P.z()).finished());
                       point.Z.set(P.z());
                       point.Jq.set(kin.jacobian("GAZE", model::ReferenceFrame::Local));
                     }};
  const graph::Vector e = probe.error(q);
  EXPECT_NEAR(e[0], 0.1 - 0.05, 1e-12);
  EXPECT_NEAR(e[1], -0.05 + 0.02, 1e-12);
  expectJacobianMatchesFiniteDifferences(probe, q);
}

TEST(FeaturePosture, ErrorIsStateMinusPostureOnSelectedJoints) {
  FeaturePosture posture("featurePosture");
  const graph::Vector reference = halfSitting();
  posture.posture.set(reference);
  // The legs only (joints of rank 1 to 12: entries 6 to 17).
  posture.selec.set(graph::Flags::fromBits("000000111111111111000000000000000000"));
  FeatureProbe probe{posture, [&](const graph::Vector& x) { posture.state.set(x); }};
  const graph::Vector q = testState(5);
  const graph::Vector e = probe.error(q);
  ASSERT_EQ(e.size(), 12);
  EXPECT_LT((e - (q - reference).segment(6, 12)).norm(), 1e-15);
  expectJacobianMatchesFiniteDifferences(probe, q);
}

TEST(FeatureJointLimits, OnlyJointsPastTheSafeBandAreActive) {
  FeatureJointLimits limits("featureJl");
  limits.lowerJl.set((graph::Vector(3) << -1, -1, -1).finished());
  limits.upperJl.set((graph::Vector(3) << 1, 1, 1).finished());
  limits.setMargin(0.1);  // safe band [-0.8, 0.8]
  FeatureProbe probe{limits, [&](const graph::Vector& x) { limits.joint.set(x); }};
  const graph::Vector q = (graph::Vector(3) << 0.9, 0.1, -0.95).finished();
  const graph::Vector e = probe.error(q);
  EXPECT_NEAR(e[0], 0.1, 1e-15);
  EXPECT_EQ(e[1], 0);
  EXPECT_NEAR(e[2], -0.15, 1e-15);
  expectJacobianMatchesFiniteDifferences(probe, q);
  EXPECT_THROW(limits.setMargin(0.5), graph::GraphError);
}

// The Jacobian is kept from one computation to the next, its diagonal rewritten: a joint that
// leaves the band must lose its row's 1 as surely as one that enters gains it, at every size.
TEST(FeatureJointLimits, JointsLeavingTheBandAreInactiveAgain) {
  FeatureJointLimits limits("featureJl");
  limits.setMargin(0.1);  // safe band [-0.8, 0.8]
  FeatureProbe probe{limits, [&](const graph::Vector& x) { limits.joint.set(x); }};
  for (const int n : {3, 5, 3}) {
    limits.lowerJl.set(graph::Vector::Constant(n, -1));
    limits.upperJl.set(graph::Vector::Constant(n, 1));
    for (int active = 0; active < n; ++active) {
      graph::Vector q = graph::Vector::Zero(n);
      q[active] = 0.9;
      graph::Matrix expected = graph::Matrix::Zero(n, n);
      expected(active, active) = 1;
      EXPECT_EQ(probe.jacobian(q), expected) << "size " << n << ", joint " << active << " past its band";
      expectJacobianMatchesFiniteDifferences(probe, q);
    }
  }
}

TEST(FeaturePosture, JacobianFollowsTheStatesSize) {
  FeaturePosture posture("featurePosture");
  FeatureProbe probe{posture, [&](const graph::Vector& x) {
                       posture.state.set(x);
                       posture.posture.set(graph::Vector::Zero(x.size()));
                     }};
  for (const int n : {36, 10, 36}) {
    EXPECT_EQ(probe.jacobian(graph::Vector::Constant(n, 0.2)), graph::Matrix::Identity(n, n)) << "size " << n;
  }
}

// The selected rows by runs, against their definition one row at a time.
TEST(SelectRows, KeepsTheSelectedRowsInOrder) {
  std::mt19937 generator(17);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = std::uniform_int_distribution<int>(0, 40)(generator);
    std::string bits;
    for (int i = 0; i < std::uniform_int_distribution<int>(0, rows)(generator); ++i)
      bits += std::bernoulli_distribution(0.6)(generator) ? '1' : '0';
    const graph::Flags selection = graph::Flags::fromBits(bits);
    const graph::Matrix full = graph::Matrix::Random(rows, 7);
    graph::Matrix expected(selection.selectedAmong(rows), 7);
    for (int i = 0, row = 0; i < rows; ++i) {
      if (selection[i]) expected.row(row++) = full.row(i);
    }
    graph::Matrix selected = graph::Matrix::Constant(3, 3, 9);  // a buffer of another size, reused
    selectRows(full, selection, selected);
    EXPECT_EQ(selected, expected) << "flags " << bits << " over " << rows << " rows";
  }
}

}  // namespace
}  // namespace sot::core::test
