#include <sot/pattern_generator/leg_inverse_kinematics.hh>
#include <sot/pattern_generator/whole_body_ik.hh>
#include "hrp2_fixture.hh"

#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>

#include <gtest/gtest.h>

#include <random>

namespace sot::pattern_generator {
namespace {

class LegIkTest : public ::testing::Test {
 protected:
  model::Model model = model::loadUrdf(test::hrp2Urdf());
  model::Data data{model};
  std::mt19937 random{7};
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(random); }

  Eigen::Isometry3d placement(const Eigen::VectorXd& q, const char* frame) {
    model::forwardKinematics(model, data, q);
    return data.framePlacements[model.frameIndex(frame)];
  }
  // A random walking-like state: waist tilted a little, legs bent, within the joint limits.
  Eigen::VectorXd randomState() {
    Eigen::VectorXd q = test::halfSitting();
    q.head<3>() += Eigen::Vector3d(uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-0.05, 0.02));
    q.segment<3>(3) = Eigen::Vector3d(uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-3, 3));
    for (int first : {6, 12}) {
      q[first + 0] = uniform(-0.3, 0.3);
      q[first + 1] = uniform(-0.2, 0.2);
      q[first + 2] = uniform(-1.0, 0.2);
      q[first + 3] = uniform(0.2, 1.8);
      q[first + 4] = uniform(-1.0, 0.4);
      q[first + 5] = uniform(-0.3, 0.3);
    }
    return q;
  }
};

TEST_F(LegIkTest, RecoversTheAnglesOfRandomLegs) {
  const LegInverseKinematics right(model, "RLEG_JOINT0"), left(model, "LLEG_JOINT0");
  EXPECT_EQ(right.firstStateIndex(), 6);
  EXPECT_EQ(left.firstStateIndex(), 12);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = randomState();
    const Eigen::Isometry3d waist = placement(q, "BODY");
    for (const auto& [leg, frame] : {std::pair{&right, "RLEG_LINK5"}, std::pair{&left, "LLEG_LINK5"}}) {
      LegInverseKinematics::Angles angles;
      ASSERT_TRUE(leg->solve(waist, placement(q, frame), angles));
      EXPECT_LT((angles - q.segment<6>(leg->firstStateIndex())).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    }
  }
}

TEST_F(LegIkTest, ReportsAnAnkleOutOfReach) {
  const LegInverseKinematics right(model, "RLEG_JOINT0");
  Eigen::VectorXd q = test::halfSitting();
  Eigen::Isometry3d ankle = placement(q, "RLEG_LINK5");
  ankle.translation().z() -= 0.2;
  LegInverseKinematics::Angles angles;
  EXPECT_FALSE(right.solve(placement(q, "BODY"), ankle, angles));
  EXPECT_NEAR(angles(3), 0, 1e-12);  // stretched
}

TEST_F(LegIkTest, RefusesALegOfAnotherShape) {
  EXPECT_THROW(LegInverseKinematics(model, "RARM_JOINT0"), std::runtime_error);
}

TEST_F(LegIkTest, OwnCenterOfMassMatchesTheModel) {
  WholeBodyIk ik(model);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q = randomState();
    ik.setPosture(q);
    Eigen::Isometry3d waist = placement(q, "BODY");
    model::forwardKinematics(model, data, q);
    EXPECT_LT((ik.centerOfMass(waist, q) - model::centerOfMass(model, data)).norm(), 1e-12);
  }
}

TEST_F(LegIkTest, WholeBodyIkPutsTheComAndAnklesWhereAsked) {
  WholeBodyIk ik(model);
  const Eigen::VectorXd start = test::halfSitting();
  ik.setPosture(start);
  int reached = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd target = randomState();
    model::forwardKinematics(model, data, target);
    const Eigen::Isometry3d rightAnkle = data.framePlacements[model.frameIndex("RLEG_LINK5")];
    const Eigen::Isometry3d leftAnkle = data.framePlacements[model.frameIndex("LLEG_LINK5")];
    // A CoM a few centimetres from the random state's, the waist upright with a yaw.
    const Eigen::Vector3d com =
        model::centerOfMass(model, data) + Eigen::Vector3d(uniform(-0.02, 0.02), uniform(-0.02, 0.02), 0);
    const double yaw = target[5] + uniform(-0.2, 0.2);
    Eigen::VectorXd q = start;
    const WholeBodyIk::Result result = ik.solve(com, yaw, rightAnkle, leftAnkle, q);
    if (!result.reachable) continue;
    ++reached;
    EXPECT_LE(result.comError, 1e-9);
    model::forwardKinematics(model, data, q);
    EXPECT_LT((model::centerOfMass(model, data) - com).norm(), 2e-9);
    EXPECT_TRUE(data.framePlacements[model.frameIndex("RLEG_LINK5")].isApprox(rightAnkle, 1e-9));
    EXPECT_TRUE(data.framePlacements[model.frameIndex("LLEG_LINK5")].isApprox(leftAnkle, 1e-9));
    EXPECT_NEAR(q[3], 0, 1e-15);
    EXPECT_NEAR(q[4], 0, 1e-15);
    EXPECT_NEAR(q[5], yaw, 1e-15);
    EXPECT_EQ(q.tail<18>(), start.tail<18>());  // upper body held
  }
  EXPECT_GT(reached, 10);
}

}  // namespace
}  // namespace sot::pattern_generator
