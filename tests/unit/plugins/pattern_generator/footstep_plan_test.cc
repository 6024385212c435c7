#include <sot/pattern_generator/footstep_plan.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sot::pattern_generator {
namespace {

const Footprint kRight{Foot::Right, {0.0095, -0.095}, 0};
const Footprint kLeft{Foot::Left, {0.0095, 0.095}, 0};
const Eigen::Vector3d kWaist(0, 0, 0);

std::string refusal(std::vector<RelativeStep> steps) {
  try {
    planFootprints(kWaist, kRight, kLeft, steps, StepLimits{});
  } catch (const StepError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(FootstepPlan, ForwardStepsAlternateFeetFromTheSupportFoot) {
  const std::vector<RelativeStep> steps{{0, -0.095, 0}, {0.2, 0.19, 0}, {0.2, -0.19, 0}, {0.2, 0.19, 0}};
  const std::vector<Footprint> prints = planFootprints(kWaist, kRight, kLeft, steps, StepLimits{});
  ASSERT_EQ(prints.size(), 4u);
  EXPECT_EQ(prints[0].foot, Foot::Right);
  EXPECT_EQ(prints[0].position, kRight.position);  // where the foot really is
  EXPECT_EQ(prints[1].foot, Foot::Left);
  EXPECT_EQ(prints[2].foot, Foot::Right);
  EXPECT_NEAR(prints[3].position.x(), 0.0095 + 0.6, 1e-12);
  EXPECT_NEAR(prints[3].position.y(), 0.095, 1e-12);
}

TEST(FootstepPlan, TurningStepsRotateTheFollowingOnes) {
  // Left first (support right), 10° a step: each step is in the previous footprint's frame.
  const std::vector<RelativeStep> steps{{0, -0.095, 0}, {0, 0.19, 10}, {0, -0.19, 10}};
  const std::vector<Footprint> prints = planFootprints(kWaist, kRight, kLeft, steps, StepLimits{});
  const double a = 10 * std::numbers::pi / 180;
  EXPECT_NEAR(prints[1].yaw, a, 1e-12);
  EXPECT_NEAR(prints[1].position.x(), 0.0095, 1e-12);
  EXPECT_NEAR(prints[1].position.y(), 0.095, 1e-12);
  EXPECT_NEAR(prints[2].yaw, 2 * a, 1e-12);
  // (0, −0.19) turned by 10° from the left footprint.
  EXPECT_NEAR(prints[2].position.x(), 0.0095 + 0.19 * std::sin(a), 1e-12);
  EXPECT_NEAR(prints[2].position.y(), 0.095 - 0.19 * std::cos(a), 1e-12);
}

TEST(FootstepPlan, RefusesWhatHrp2CannotDoAndSaysWhy) {
  EXPECT_EQ(refusal({{0, -0.095, 0}, {0.2, 0.05, 0}}),
            "step 2 refused: the feet would cross: the left foot would land 0.05 m to the left of the right foot "
            "(at least 0.13 m)");
  EXPECT_EQ(refusal({{0, -0.095, 0}, {0.2, -0.19, 0}}),
            "step 2 refused: the feet would cross: the left foot would land -0.19 m to the left of the right foot "
            "(at least 0.13 m)");
  EXPECT_EQ(refusal({{0, -0.095, 0}, {0.35, 0.19, 0}}), "step 2 refused: stride of 0.35 m (at most 0.3 m)");
  EXPECT_EQ(refusal({{0, -0.095, 0}, {0.2, 0.19, 0}, {0.2, -0.19, 35}}),
            "step 3 refused: turn of 35° (at most 30° a step)");
  EXPECT_EQ(refusal({{0, 0, 0}, {0.2, 0.19, 0}}),
            "step 1: its dy must name the support foot (negative: right, positive: left), got 0");
  EXPECT_NE(refusal({{0.2, -0.095, 0}, {0.2, 0.19, 0}}).find("step 1: the right foot stands 0.19"), std::string::npos);
  EXPECT_EQ(refusal({{0, -0.095, 0}, {0.3, 0.19, 30}}), "(accepted)");  // the limits themselves are allowed
  EXPECT_EQ(refusal({{0, -0.095, 0}, {0, 0.29, 0}}), "(accepted)");     // 0.1 m sideways
}

TEST(FootstepPlan, StepFeasibilityIsMirroredForTheOtherFoot) {
  const StepLimits limits;
  EXPECT_EQ(stepInfeasibility({0.2, -0.19, 0}, Foot::Left, limits), "");
  EXPECT_NE(stepInfeasibility({0.2, 0.19, 0}, Foot::Left, limits), "");
  EXPECT_NE(stepInfeasibility({0.0, -0.19 - 0.31, 0}, Foot::Left, limits).find("stride"), std::string::npos);
}

}  // namespace
}  // namespace sot::pattern_generator
