#include <sot/pattern_generator/walk_generator.hh>
#include "hrp2_fixture.hh"
#include "support_polygon.hh"

#include <sot/model/center_of_mass.hh>
#include <sot/model/forward_kinematics.hh>
#include <sot/model/zmp.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sot::pattern_generator {
namespace {

std::vector<RelativeStep> forwardSteps(int count, double length) {
  std::vector<RelativeStep> steps{{0, -0.095, 0}};
  for (int i = 0; i < count; ++i) steps.push_back({length, i % 2 == 0 ? 0.19 : -0.19, 0});
  return steps;
}

class WalkGeneratorTest : public ::testing::Test {
 protected:
  model::Model model = model::loadUrdf(test::hrp2Urdf());
  model::Data data{model};
  WalkGenerator generator{model};
  int rightAnkle = model.frameIndex("RLEG_LINK5"), leftAnkle = model.frameIndex("LLEG_LINK5");

  // Largest distance from the reference of the CoM and ankles that forward kinematics of the
  // sample's q gives.
  double realisationError(const WalkSample& s) {
    model::forwardKinematics(model, data, s.q);
    const Eigen::Vector3d com = model::centerOfMass(model, data);
    return std::max({(com - s.com).norm(), (data.framePlacements[rightAnkle].translation() - s.right.position).norm(),
                     (data.framePlacements[leftAnkle].translation() - s.left.position).norm()});
  }
};

TEST_F(WalkGeneratorTest, SixForwardStepsLandWherePlannedAndJointrefRealisesTheReferences) {
  const Eigen::VectorXd q0 = test::halfSitting();
  generator.start(q0, forwardSteps(6, 0.2), WalkParameters{});
  const GaitSchedule& schedule = generator.schedule();
  ASSERT_EQ(schedule.footprints().size(), 8u);  // the support foot, 6 steps, the closing step
  const double x0 = 0.00949046, y0 = 0.095;     // ankles in half-sitting (the model's FK)
  for (int i = 1; i <= 7; ++i) {
    const WalkSample& s = generator.sample(schedule.landing(i));
    const Foot foot = schedule.footprints()[i].foot;
    const AnklePose& ankle = foot == Foot::Right ? s.right : s.left;
    const double expectedX = x0 + 0.2 * std::min(i, 6);
    const double expectedY = foot == Foot::Right ? -y0 : y0;
    EXPECT_NEAR(ankle.position.x(), expectedX, 1e-3) << "step " << i;
    EXPECT_NEAR(ankle.position.y(), expectedY, 1e-3) << "step " << i;
    EXPECT_NEAR(ankle.position.z(), 0.105, 1e-3) << "step " << i;
    model::forwardKinematics(model, data, s.q);
    const Eigen::Vector3d reached = data.framePlacements[foot == Foot::Right ? rightAnkle : leftAnkle].translation();
    EXPECT_NEAR(reached.x(), expectedX, 1e-3);
    EXPECT_NEAR(reached.y(), expectedY, 1e-3);
  }
  double worst = 0;
  for (int k = 0; k < generator.length(); ++k) worst = std::max(worst, realisationError(generator.sample(k)));
  EXPECT_LT(worst, 1e-6);
  const WalkSample& last = generator.sample(generator.length() - 1);
  EXPECT_NEAR(last.com.x(), x0 + 1.2, 2e-3);  // between the feet at the end
  EXPECT_NEAR(last.com.y(), 0, 2e-3);
}

TEST_F(WalkGeneratorTest, ZmpPlanStaysInsideTheSupportPolygonWithACentimetreMargin) {
  for (int passes : {0, 1, 2}) {
    WalkParameters parameters;
    parameters.zmpCorrectionPasses = passes;
    generator.start(test::halfSitting(), forwardSteps(6, 0.2), parameters);
    double worst = 1e9, squares = 0;
    for (int k = 0; k < generator.length(); ++k) {
      const WalkSample& s = generator.sample(k);
      worst = std::min(worst, test::insideMargin(test::supportPolygon(s.right, s.left, s.phase), s.zmpPlan.head<2>()));
      squares += (s.zmpPlan - s.zmpReference).squaredNorm();
    }
    EXPECT_GE(worst, 0.01) << passes << " correction passes";
    const double rms = std::sqrt(squares / generator.length());
    // docs/walking.md: the plan's multibody ZMP is 1.4–1.8 cm RMS from the cart-table reference;
    // the correction passes bring it closer.
    if (passes == 0) {
      EXPECT_GT(rms, 0.010);
      EXPECT_LT(rms, 0.025);
    } else {
      EXPECT_LT(rms, 0.008) << passes << " correction passes";
    }
  }
}

TEST_F(WalkGeneratorTest, ZmpPlanIsTheMultibodyZmpOfJointref) {
  generator.start(test::halfSitting(), forwardSteps(2, 0.2), WalkParameters{});
  const double T = generator.parameters().timing.samplingPeriod;
  for (int k : {150, 333, 420, 600}) {
    const Eigen::VectorXd before = generator.sample(k - 1).q, now = generator.sample(k).q,
                          after = generator.sample(k + 1).q;
    const Eigen::VectorXd v = (after - before) / (2 * T), a = (after - 2 * now + before) / (T * T);
    const Eigen::Vector3d expected = model::zmp(model, data, now, v, a);
    EXPECT_LT((generator.sample(k).zmpPlan - expected).head<2>().norm(), 1e-9);
  }
}

TEST_F(WalkGeneratorTest, ContactPhasesFollowTheSchedule) {
  generator.start(test::halfSitting(), forwardSteps(2, 0.2), WalkParameters{});
  const GaitSchedule& schedule = generator.schedule();
  const int middleOfFirst = (schedule.swingBegin(1) + schedule.landing(1)) / 2;
  EXPECT_EQ(generator.sample(0).phase, ContactPhase::Double);
  EXPECT_EQ(generator.sample(middleOfFirst).phase, ContactPhase::RightSupport);  // the left foot swings first
  EXPECT_GT(generator.sample(middleOfFirst).left.position.z(), 0.105 + 0.04);    // near the step height
  const int middleOfSecond = (schedule.swingBegin(2) + schedule.landing(2)) / 2;
  EXPECT_EQ(generator.sample(middleOfSecond).phase, ContactPhase::LeftSupport);
  EXPECT_EQ(generator.sample(generator.length() - 1).phase, ContactPhase::Double);
}

TEST_F(WalkGeneratorTest, TurningWalkEndsOnItsFootprints) {
  std::vector<RelativeStep> steps{{0, -0.095, 0}};
  for (int i = 0; i < 4; ++i) steps.push_back({0, i % 2 == 0 ? 0.19 : -0.19, 10});
  generator.start(test::halfSitting(), steps, WalkParameters{});
  const WalkSample& end = generator.sample(generator.length() - 1);
  const double a = 40 * std::numbers::pi / 180;
  EXPECT_NEAR(end.right.yaw, a, 1e-9);
  EXPECT_NEAR(end.left.yaw, a, 1e-9);
  EXPECT_NEAR(end.q[5], a, 1e-9);  // the waist follows the feet
  EXPECT_NEAR((end.left.position - end.right.position).head<2>().norm(), 0.19, 1e-9);
  double worst = 0;
  for (int k = 0; k < generator.length(); k += 7) worst = std::max(worst, realisationError(generator.sample(k)));
  EXPECT_LT(worst, 1e-6);
}

TEST_F(WalkGeneratorTest, AddedStepsKeepThePastAndExtendTheWalk) {
  generator.start(test::halfSitting(), forwardSteps(2, 0.2), WalkParameters{});
  const int now = generator.schedule().swingBegin(2) + 10;
  std::vector<Eigen::VectorXd> past;
  for (int k = 0; k <= now; ++k) past.push_back(generator.sample(k).q);
  const int before = generator.length();
  const RelativeStep more[2] = {{0.2, 0.19, 0}, {0.2, -0.19, 0}};
  generator.addSteps(now, more);
  EXPECT_EQ(generator.length(), before + 2 * (generator.schedule().landing(2) - generator.schedule().landing(1)));
  for (int k = 0; k <= now; ++k) EXPECT_EQ(generator.sample(k).q, past[k]);
  // Continuous through the re-plan, and the last footprint reached.
  const double jump = (generator.sample(now + 1).q - past[now]).cwiseAbs().maxCoeff();
  EXPECT_LT(jump, 0.01);
  const WalkSample& end = generator.sample(generator.length() - 1);
  EXPECT_NEAR(std::max(end.right.position.x(), end.left.position.x()), 0.00949046 + 0.8, 1e-6);
  const RelativeStep crossing{0.2, 0.0, 0};
  EXPECT_THROW(generator.addSteps(now, std::span(&crossing, 1)), StepError);
}

TEST_F(WalkGeneratorTest, StopEndsAtTheNextDoubleSupport) {
  generator.start(test::halfSitting(), forwardSteps(6, 0.2), WalkParameters{});
  const int now = generator.schedule().swingBegin(2) + 5;
  for (int k = 0; k <= now; ++k) generator.sample(k);
  ASSERT_TRUE(generator.stop(now));
  EXPECT_EQ(generator.schedule().stepCount(), 2);
  EXPECT_EQ(generator.length() - 1, generator.schedule().landing(2) + 500);  // the 2.5 s final hold
  const WalkSample& end = generator.sample(generator.length() - 1);
  EXPECT_NEAR(end.left.position.x(), 0.00949046 + 0.2, 1e-6);
  EXPECT_NEAR(end.right.position.x(), 0.00949046 + 0.4, 1e-6);
  EXPECT_NEAR(end.com.x(), 0.00949046 + 0.3, 3e-3);
  EXPECT_FALSE(generator.stop(now));
}

TEST_F(WalkGeneratorTest, RefusesInfeasibleWalks) {
  EXPECT_THROW(generator.start(test::halfSitting(), forwardSteps(2, 0.4), WalkParameters{}), StepError);
  const std::vector<RelativeStep> supportOnly{{0, -0.095, 0}};
  EXPECT_THROW(generator.start(test::halfSitting(), supportOnly, WalkParameters{}), StepError);
  EXPECT_FALSE(generator.planned());
}

}  // namespace
}  // namespace sot::pattern_generator
