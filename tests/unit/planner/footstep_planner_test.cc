#include <sot/planner/footstep_planner.hh>

#include <sot/pattern_generator/footstep_plan.hh>
#include <sot/pattern_generator/walk_generator.hh>
#include "hrp2_half_sitting.hh"
#include "source_tree.hh"

#include <sot/model/load_urdf.hh>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

namespace sot::planner {
namespace {

namespace pg = sot::pattern_generator;

constexpr double kDegree = std::numbers::pi / 180;

double angleBetween(double a, double b) { return std::abs(wrapAngle(a - b)); }

// Where the pattern generator puts the feet for `steps`, with the feet standing as the planner
// assumes at `start`; throws pg::StepError for any step it refuses.
std::vector<pg::Footprint> pgFootprints(const Pose2d& start, const std::vector<Step>& steps) {
  const PlannerParameters standing;
  const Eigen::Rotation2Dd yaw(start.yaw);
  const Eigen::Vector2d waist(start.x, start.y);
  const pg::Footprint right{pg::Foot::Right,
                            waist + yaw * Eigen::Vector2d(standing.ankleForward, -standing.feetWidth / 2), start.yaw};
  const pg::Footprint left{pg::Foot::Left, waist + yaw * Eigen::Vector2d(standing.ankleForward, standing.feetWidth / 2),
                           start.yaw};
  std::vector<pg::RelativeStep> relative;
  for (const Step& s : steps) relative.push_back({s.dx, s.dy, s.dthetaDegrees});
  return pg::planFootprints(Eigen::Vector3d(start.x, start.y, start.yaw), right, left, relative, pg::StepLimits{});
}

struct Case {
  const char* name;
  Pose2d start, goal;
  std::optional<Foot> firstSwing;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

class PlannerReachTest : public ::testing::TestWithParam<Case> {};

TEST_P(PlannerReachTest, ReachesTheGoalWithinTheLimitsFeetApart) {
  const Case& c = GetParam();
  const std::vector<Step> steps = planFootsteps(c.start, c.goal, c.firstSwing);
  ASSERT_GE(steps.size(), 3u);
  if (c.firstSwing) {
    EXPECT_EQ(steps[0].dy < 0, *c.firstSwing == Foot::Left) << "the first triple names the support foot";
  }

  std::vector<pg::Footprint> prints;
  ASSERT_NO_THROW(prints = pgFootprints(c.start, steps)) << stepseqArguments(steps);
  ASSERT_EQ(prints.size(), steps.size());
  const pg::Footprint& a = prints[prints.size() - 2];
  const pg::Footprint& b = prints.back();
  const Pose2d reached = standingPose({Foot::Right, a.position.x(), a.position.y(), a.yaw},
                                      {Foot::Left, b.position.x(), b.position.y(), b.yaw});
  EXPECT_LT(std::hypot(reached.x - c.goal.x, reached.y - c.goal.y), 0.01) << stepseqArguments(steps);
  EXPECT_LT(angleBetween(reached.yaw, c.goal.yaw), 1 * kDegree);

  // Every step within the pattern generator's limits, the swing ankle on its own side of the
  // support one (the feet never cross), and the last one side by side with the one before.
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const double side = prints[i - 1].foot == pg::Foot::Right ? 1 : -1;
    EXPECT_GE(side * steps[i].dy, 0.13) << "step " << i + 1;
    EXPECT_LE(std::hypot(steps[i].dx, steps[i].dy - side * 0.19), 0.3 + 1e-9) << "step " << i + 1;
    EXPECT_LE(std::abs(steps[i].dthetaDegrees), 30 + 1e-9) << "step " << i + 1;
    const Eigen::Vector2d inSupport =
        Eigen::Rotation2Dd(-prints[i - 1].yaw) * (prints[i].position - prints[i - 1].position);
    EXPECT_GE(side * inSupport.y(), 0.13) << "step " << i + 1;
  }
  EXPECT_NEAR(steps.back().dx, 0, 1e-9);
  EXPECT_NEAR(std::abs(steps.back().dy), 0.19, 1e-9);
  EXPECT_NEAR(steps.back().dthetaDegrees, 0, 1e-9);

  // The planner composes the steps as the pattern generator does.
  const std::vector<Footprint> own = footprintsOf(c.start, steps);
  EXPECT_NEAR(own.back().x, b.position.x(), 1e-9);
  EXPECT_NEAR(own.back().y, b.position.y(), 1e-9);
}

const Pose2d kOrigin{0, 0, 0};

INSTANTIATE_TEST_SUITE_P(
    Goals, PlannerReachTest,
    ::testing::Values(
        Case{"ahead", kOrigin, {2.0, 0, 0}, std::nullopt},
        Case{"ahead_right_foot_first", kOrigin, {1.37, 0, 0}, Foot::Right},
        Case{"ahead_left_turned", kOrigin, {1.5, 0.8, 40 * kDegree}, std::nullopt},
        Case{"left_sideways", kOrigin, {0, 0.5, 0}, std::nullopt},
        Case{"right_sideways_left_foot_first", kOrigin, {0, -0.35, 0}, Foot::Left},
        Case{"behind", kOrigin, {-1.5, 0, 0}, std::nullopt},
        Case{"behind_facing_back", kOrigin, {-2.0, 0.7, 170 * kDegree}, std::nullopt},
        Case{"far_behind_right", kOrigin, {-3.0, -2.0, -90 * kDegree}, Foot::Right},
        Case{"turn_in_place_left", kOrigin, {0, 0, 90 * kDegree}, std::nullopt},
        Case{"half_turn_in_place", kOrigin, {0, 0, 180 * kDegree}, Foot::Left},
        Case{"turn_in_place_right", kOrigin, {0, 0, -135 * kDegree}, std::nullopt},
        Case{"a_few_millimetres", kOrigin, {0.004, -0.003, 0}, std::nullopt},
        Case{"from_elsewhere", {3.0, -1.0, 2.5}, {1.0, 2.0, -2.8}, std::nullopt},
        Case{"in_front_of_a_person", {0.5, 0.2, 0.3}, poseInFrontOf({2.5, 1.0, -150 * kDegree}, 0.5), std::nullopt}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(PlannerTest, StraightAheadIsEqualStridesThenTheFeetTogether) {
  const std::vector<Step> steps = planFootsteps(kOrigin, {0.9, 0, 0}, Foot::Left);
  EXPECT_EQ(stepseqArguments(steps), "0.0095 -0.095 0 0.3 0.19 0 0.3 -0.19 0 0.3 0.19 0 0 -0.19 0");
}

TEST(PlannerTest, TurningInPlaceIsThirtyDegreesAStep) {
  const std::vector<Step> steps = planFootsteps(kOrigin, {0, 0, 90 * kDegree}, std::nullopt);
  ASSERT_EQ(steps.size(), 5u);
  EXPECT_LT(steps[0].dy, 0) << "turning left, the left foot moves first";
  for (std::size_t i = 1; i < 4; ++i) EXPECT_NEAR(steps[i].dthetaDegrees, 30, 1e-9);
  EXPECT_NEAR(steps[4].dthetaDegrees, 0, 1e-9);
}

TEST(PlannerTest, AGoalBehindIsReachedInFewSteps) {
  // One metre straight back: backwards (4 strides) rather than turning round twice.
  const std::vector<Step> back = planFootsteps(kOrigin, {-1.0, 0, 0}, std::nullopt);
  EXPECT_EQ(back.size(), 6u);
  for (std::size_t i = 1; i + 1 < back.size(); ++i) EXPECT_NEAR(back[i].dx, -0.25, 1e-9);
  // Four metres back facing back: turn round (6 steps of 30°) and walk 14 strides.
  const std::vector<Step> far = planFootsteps(kOrigin, {-4.0, 0, 180 * kDegree}, std::nullopt);
  EXPECT_EQ(far.size(), 1u + 6 + 14 + 1);
}

TEST(PlannerTest, AGoalAtTheStartGivesNoSteps) {
  EXPECT_TRUE(planFootsteps(kOrigin, kOrigin, std::nullopt).empty());
  EXPECT_TRUE(planFootsteps({1, 2, 3}, {1.0005, 2, 3 + 0.05 * kDegree}, Foot::Right).empty());
  EXPECT_TRUE(planFootsteps({0, 0, std::numbers::pi}, {0, 0, -std::numbers::pi}, std::nullopt).empty());
  EXPECT_EQ(stepseqArguments({}), "");
}

std::string planningError(const Pose2d& start, const Pose2d& goal, const PlannerParameters& parameters = {}) {
  try {
    planFootsteps(start, goal, std::nullopt, parameters);
  } catch (const PlanningError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(PlannerTest, BadInputIsAClearError) {
  EXPECT_EQ(planningError({NAN, 0, 0}, kOrigin), "the start pose is not finite: (nan m, 0 m, 0°)");
  EXPECT_EQ(planningError(kOrigin, {1, INFINITY, 0}), "the goal pose is not finite: (1 m, inf m, 0°)");
  EXPECT_EQ(planningError(kOrigin, {100, 0, 0}),
            "the goal (100 m, 0 m, 0°) is 100 m from the start (0 m, 0 m, 0°): at least 336 steps, more than the 200 "
            "of a plan");
  EXPECT_EQ(planningError(kOrigin, {1, 0, 0}, {.maxStride = 0}),
            "planner parameters: the stride limit must be positive, got 0");
  EXPECT_EQ(planningError(kOrigin, {1, 0, 0}, {.maxTurnDegrees = 120}),
            "planner parameters: the turn limit must be in (0, 90] degrees, got 120");
  EXPECT_EQ(planningError(kOrigin, {1, 0, 0}, {.minLateralGap = 0.2}),
            "planner parameters: the feet width (0.19 m) must exceed the lateral gap (0.2 m)");
  EXPECT_THROW(checkParameters({.maxSteps = 2}), PlanningError);
  EXPECT_THROW(poseInFrontOf({0, 0, 0}, -0.5), PlanningError);
  EXPECT_THROW(poseInFrontOf({0, NAN, 0}, 0.5), PlanningError);
}

TEST(PlannerTest, InFrontOfAPersonFacingThem) {
  const Pose2d goal = poseInFrontOf({2.0, 1.0, std::numbers::pi}, 0.5);
  EXPECT_NEAR(goal.x, 1.5, 1e-12);
  EXPECT_NEAR(goal.y, 1.0, 1e-12);
  EXPECT_NEAR(angleBetween(goal.yaw, 0), 0, 1e-12);
  const Pose2d side = poseInFrontOf({0, 0, 90 * kDegree}, 0.6);
  EXPECT_NEAR(side.x, 0, 1e-12);
  EXPECT_NEAR(side.y, 0.6, 1e-12);
  EXPECT_NEAR(side.yaw, -90 * kDegree, 1e-12);
}

TEST(PlannerTest, StepseqArgumentsReadBackExactly) {
  const std::vector<Step> steps = planFootsteps(kOrigin, {1.0, 0.3, 0.4}, std::nullopt);
  std::istringstream in(stepseqArguments(steps));
  for (const Step& s : steps) {
    double dx, dy, dtheta;
    ASSERT_TRUE(in >> dx >> dy >> dtheta);
    EXPECT_EQ(dx, s.dx);
    EXPECT_EQ(dy, s.dy);
    EXPECT_EQ(dtheta, s.dthetaDegrees);
  }
}

TEST(PlannerTest, TheStanceIsHrp2sHalfSitting) {
  const model::Model model = model::loadUrdf(sot::test::hrp2UrdfPath());
  pg::WalkGenerator generator(model);
  Eigen::Isometry3d right, left;
  generator.ankles(sot::test::halfSitting(), right, left);
  const PlannerParameters standing;
  EXPECT_NEAR(right.translation().x(), standing.ankleForward, 1e-3);
  EXPECT_NEAR(left.translation().x(), standing.ankleForward, 1e-3);
  EXPECT_NEAR(left.translation().y() - right.translation().y(), standing.feetWidth, 1e-3);
}

}  // namespace
}  // namespace sot::planner
