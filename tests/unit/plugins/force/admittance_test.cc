// The math of sot_force checked against independent facts: the virtual power of a wrench on a
// rigid body's twist does not depend on the point it is expressed at; a hand's weight seen by a
// sensor at any orientation; the dead band and the saturation's geometry; the step's fixed point.
#include <sot/force/admittance.hh>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>

namespace sot::force {
namespace {

Eigen::Matrix3d randomRotation(int seed) {
  std::srand(static_cast<unsigned>(seed));
  return Eigen::Quaterniond(Eigen::Vector4d::Random().normalized()).toRotationMatrix();
}

TEST(Admittance, ContactWrenchDevelopsTheSamePowerAsTheSensorWrench) {
  for (int seed = 1; seed <= 20; ++seed) {
    const Eigen::Matrix3d contactRotation = randomRotation(seed);
    const Eigen::Matrix3d sensorRotation = randomRotation(100 + seed);
    const Eigen::Vector3d offset = Eigen::Vector3d::Random() * 0.1;  // sensor origin in r's frame
    const Vector6 sensorWrench = Vector6::Random() * 10;
    const Vector6 atContact = contactWrench(sensorWrench, contactRotation, sensorRotation, offset);

    // Any rigid motion: v of r and ω, world axes; the sensor origin moves at v + ω × (R_r p).
    const Eigen::Vector3d v = Eigen::Vector3d::Random();
    const Eigen::Vector3d w = Eigen::Vector3d::Random();
    const Eigen::Vector3d sensorVelocity = v + w.cross(contactRotation * offset);
    const Eigen::Matrix3d toWorld = contactRotation * sensorRotation;
    const double sensorPower =
        (toWorld * sensorWrench.head<3>()).dot(sensorVelocity) + (toWorld * sensorWrench.tail<3>()).dot(w);
    const double contactPower = atContact.head<3>().dot(v) + atContact.tail<3>().dot(w);
    EXPECT_NEAR(contactPower, sensorPower, 1e-12 * (1 + std::abs(sensorPower))) << "seed " << seed;
    EXPECT_NEAR((atContact.head<3>() - toWorld * sensorWrench.head<3>()).norm(), 0, 1e-12);
  }
}

TEST(Admittance, DeadbandIsZeroInsideAndShortensOutsideAlongTheSameDirection) {
  const Eigen::Vector3d inside(0.3, -0.4, 0);  // |x| = 0.5
  EXPECT_EQ(deadband(inside, 0.5), Eigen::Vector3d::Zero());
  const Eigen::Vector3d outside(3, 0, -4);  // |x| = 5
  const Eigen::Vector3d shortened = deadband(outside, 1);
  EXPECT_NEAR(shortened.norm(), 4, 1e-15);
  EXPECT_NEAR(shortened.normalized().dot(outside.normalized()), 1, 1e-15);
  EXPECT_EQ(deadband(outside, 0), outside);
}

TEST(Admittance, SaturationBoundsEachPartAndKeepsItsDirection) {
  Vector6 twist;
  twist << 0.6, 0, 0.8, 0.1, 0.2, 0.2;  // |v| = 1, |ω| = 0.3
  EXPECT_TRUE(saturate(twist, 0.5, 1.0));
  EXPECT_NEAR(twist.head<3>().norm(), 0.5, 1e-15);
  EXPECT_NEAR(twist[0] / twist[2], 0.75, 1e-15);
  EXPECT_NEAR(twist.tail<3>().norm(), 0.3, 1e-15);
  EXPECT_FALSE(saturate(twist, 0.5, 1.0));
}

TEST(Admittance, StepConvergesToTheSteadyStateOfEquation11) {
  Matrix6 inverseLambda = Matrix6::Random();
  inverseLambda = inverseLambda * inverseLambda.transpose() + Matrix6::Identity();
  Matrix6 damping = Matrix6::Random();
  damping = damping * damping.transpose() + 5 * Matrix6::Identity();
  const Vector6 f = Vector6::Random() * 10;
  Vector6 v = Vector6::Zero();
  for (int k = 0; k < 20000; ++k) v = admittanceStep(inverseLambda, damping, f, v, 0.005);
  const Vector6 expected = damping.lu().solve(f);
  EXPECT_LT((v - expected).norm(), 1e-10 * expected.norm());
}

TEST(Admittance, StepStaysStableWhereAnExplicitOneDiverges) {
  // A hand's rotation: Λ⁻¹ = 500 /(kg·m²), B = 2 N·m·s/rad, dt·Λ⁻¹B = 5 > 2.
  const Matrix6 inverseLambda = 500 * Matrix6::Identity();
  const Matrix6 damping = 2 * Matrix6::Identity();
  Vector6 v = Vector6::Constant(1);
  Vector6 explicitEuler = v;
  for (int k = 0; k < 50; ++k) {
    v = admittanceStep(inverseLambda, damping, Vector6::Zero(), v, 0.005);
    explicitEuler -= 0.005 * inverseLambda * damping * explicitEuler;
  }
  EXPECT_LT(v.norm(), 1e-10);
  EXPECT_GT(explicitEuler.norm(), 1e10);
}

// A hand of 0.9 kg whose CoM is at `com` in the sensor frame, on a sensor with a torque offset.
struct Hand {
  Eigen::Vector3d com{0.01, -0.02, -0.07};
  Eigen::Vector3d weight{0, 0, -9.81 * 0.9};
  Eigen::Vector3d offsetTorque{0.002, 0.001, -0.003};
  Vector6 reading(const Eigen::Matrix3d& R) const {
    Vector6 w;
    w.head<3>() = R.transpose() * weight;
    w.tail<3>() = com.cross(R.transpose() * weight) + offsetTorque;
    return w;
  }
};

TEST(Admittance, OneBiasSampleIsExactAtItsOrientationAndForTheForceAtAny) {
  const Hand hand;
  const Eigen::Matrix3d R0 = randomRotation(7);
  SensorBias bias;
  bias.addSample(hand.reading(R0), R0);
  EXPECT_LT((bias.at(R0) - hand.reading(R0)).norm(), 1e-12);
  EXPECT_LT((bias.worldForce() - hand.weight).norm(), 1e-12);
  // The lever found explains the torque normal to the force, and has no part along it.
  const Vector6 w0 = hand.reading(R0);
  const Eigen::Vector3d down = w0.head<3>().normalized();
  const Eigen::Vector3d normalTorque = w0.tail<3>() - w0.tail<3>().dot(down) * down;
  EXPECT_LT((bias.lever().cross(w0.head<3>()) - normalTorque).norm(), 1e-5 * normalTorque.norm());
  EXPECT_LT(std::abs(bias.lever().dot(down)), 1e-12);
  for (int seed = 1; seed <= 10; ++seed) {
    const Eigen::Matrix3d R = randomRotation(seed);
    EXPECT_LT((hand.reading(R) - bias.at(R)).head<3>().norm(), 1e-12) << "seed " << seed;
  }
}

TEST(Admittance, BiasSamplesAtThreeOrientationsAreExactAtEveryOrientation) {
  const Hand hand;
  SensorBias bias;
  // Two leave a lever along f1 − f2 traded against the offset: exact at both samples only.
  for (int seed : {3, 4}) bias.addSample(hand.reading(randomRotation(seed)), randomRotation(seed));
  for (int seed : {3, 4}) {
    EXPECT_LT((hand.reading(randomRotation(seed)) - bias.at(randomRotation(seed))).norm(), 1e-9) << "seed " << seed;
  }
  bias.addSample(hand.reading(randomRotation(5)), randomRotation(5));
  EXPECT_EQ(bias.sampleCount(), 3);
  EXPECT_LT((bias.lever() - hand.com).norm(), 1e-9);
  EXPECT_LT((bias.torqueOffset() - hand.offsetTorque).norm(), 1e-9);
  for (int seed = 10; seed <= 30; ++seed) {
    const Eigen::Matrix3d R = randomRotation(seed);
    EXPECT_LT((hand.reading(R) - bias.at(R)).norm(), 1e-9) << "seed " << seed;
  }
  bias.clear();
  EXPECT_FALSE(bias.calibrated());
  EXPECT_EQ(bias.at(randomRotation(3)), Vector6::Zero());
}

// The bound against the eigenvalues, on SPD matrices from well to badly conditioned.
TEST(Admittance, EigenvalueRatioLowerBoundIsUnderTheRatioByAtMost36) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gaussian;
  for (int trial = 0; trial < 200; ++trial) {
    Matrix6 basis;
    for (double& x : basis.reshaped()) x = gaussian(rng);
    const Matrix6 Q = Eigen::HouseholderQR<Matrix6>(basis).householderQ();
    Vector6 eigenvalues;
    for (int i = 0; i < 6; ++i) eigenvalues[i] = std::pow(10.0, -trial % 12 * (i / 5.0));
    const Matrix6 m = Q * eigenvalues.asDiagonal() * Q.transpose();
    const double ratio = eigenvalueRatio(m);
    const double bound = eigenvalueRatioLowerBound(m);
    EXPECT_LE(bound, ratio * (1 + 1e-9)) << "trial " << trial;
    EXPECT_GE(bound, ratio / 36 * (1 - 1e-9)) << "trial " << trial;
  }
}

TEST(Admittance, EigenvalueRatioLowerBoundIsZeroWithoutAFactor) {
  Matrix6 m = Matrix6::Identity();
  EXPECT_NEAR(eigenvalueRatioLowerBound(m), 1.0 / 36, 1e-15);
  m(5, 5) = 0;
  EXPECT_EQ(eigenvalueRatioLowerBound(m), 0);
  m(5, 5) = -1;
  EXPECT_EQ(eigenvalueRatioLowerBound(m), 0);
  m(5, 5) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(eigenvalueRatioLowerBound(m), 0);
  EXPECT_EQ(eigenvalueRatioLowerBound(Matrix6::Zero()), 0);
}

// The check the force tasks make: settled by the bound when it clears the limit, by the exact
// ratio otherwise.
TEST(Admittance, EigenvalueRatioUnderALimitGivesTheExactRatioWhenUnder) {
  double ratio = 0;
  EXPECT_FALSE(eigenvalueRatioUnder(Matrix6::Identity(), 1e-10, ratio));
  EXPECT_NEAR(ratio, 1.0 / 36, 1e-15);  // the bound: enough to clear the limit
  Vector6 eigenvalues;
  eigenvalues << 1, 1, 1, 1, 1, 1e-12;
  const Matrix6 nearlySingular = eigenvalues.asDiagonal();
  EXPECT_TRUE(eigenvalueRatioUnder(nearlySingular, 1e-10, ratio));
  EXPECT_EQ(ratio, eigenvalueRatio(nearlySingular));
  // Over the limit, but with a bound under it (about 4e-11): the eigenvalues clear it.
  eigenvalues << 1, 1, 1, 1, 1, 2e-10;
  const Matrix6 close = eigenvalues.asDiagonal();
  ASSERT_LT(eigenvalueRatioLowerBound(close), 1e-10);
  EXPECT_FALSE(eigenvalueRatioUnder(close, 1e-10, ratio));
  EXPECT_NEAR(ratio, 2e-10, 1e-16);
}

TEST(Admittance, EigenvalueRatioSeesASingularMatrix) {
  Matrix6 m = Matrix6::Identity();
  EXPECT_NEAR(eigenvalueRatio(m), 1, 1e-15);
  m(5, 5) = 0;
  EXPECT_EQ(eigenvalueRatio(m), 0);
  EXPECT_EQ(eigenvalueRatio(Matrix6::Zero()), 0);
}

}  // namespace
}  // namespace sot::force
