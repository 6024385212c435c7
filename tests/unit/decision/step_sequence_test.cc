// The :stepseq arguments the decision server writes from a plan's numbers: read back by the
// pattern generator's own parser to the same values, a plan it accepts, refusals naming the
// planner, the step and the bound, and text that can only ever hold numbers.
#include <sot/decision/context.hh>
#include <sot/decision/step_sequence.hh>

#include <sot/graph/entity.hh>
#include <sot/pattern_generator/footstep_plan.hh>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace sot::decision {
namespace {

const std::string kPlanner = "sot/planner";

// What `pg.parsecmd :stepseq` makes of the text: words split at spaces, each read by the
// script's number parser, three to a step.
std::vector<PlannedStep> readAsThePatternGenerator(const std::string& text) {
  std::istringstream words(text);
  std::vector<double> numbers;
  for (std::string word; words >> word;) numbers.push_back(graph::parseNumber(word, "stepseq"));
  EXPECT_EQ(numbers.size() % 3, 0u) << text;
  std::vector<PlannedStep> steps;
  for (std::size_t i = 0; i + 2 < numbers.size(); i += 3) steps.push_back({numbers[i], numbers[i + 1], numbers[i + 2]});
  return steps;
}

std::string refusal(const std::vector<PlannedStep>& steps) {
  try {
    stepseqArguments(steps, kPlanner);
  } catch (const Failure& failure) {
    return failure.what();
  }
  ADD_FAILURE() << "the plan was not refused";
  return {};
}

// Standing, then four steps 0.7/3 m long turning 12.5° and back, then the feet side by side.
const std::vector<PlannedStep> kFourSteps{
    {0.0095, -0.095, 0}, {0.7 / 3, 0.19, 12.5}, {0.7 / 3, -0.19, -12.5}, {0.7 / 3, 0.19, 0}, {0, -0.19, -0.0}};

TEST(DecisionStepSequenceTest, AFourStepPlanReadsBackExactlyAsThePatternGeneratorReadsIt) {
  const std::string text = stepseqArguments(kFourSteps, kPlanner);
  EXPECT_EQ(text,
            "0.0095 -0.095 0 0.2333333333333333 0.19 12.5 0.2333333333333333 -0.19 -12.5 "
            "0.2333333333333333 0.19 0 0 -0.19 0");
  const std::vector<PlannedStep> read = readAsThePatternGenerator(text);
  ASSERT_EQ(read.size(), kFourSteps.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].dx, kFourSteps[i].dx) << i;
    EXPECT_EQ(read[i].dy, kFourSteps[i].dy) << i;
    EXPECT_EQ(read[i].dthetaDegrees, kFourSteps[i].dthetaDegrees) << i;
  }

  // The pattern generator plans footprints from them: the support foot, then one per step.
  std::vector<pattern_generator::RelativeStep> relative;
  for (const PlannedStep& step : read) relative.push_back({step.dx, step.dy, step.dthetaDegrees});
  const pattern_generator::Footprint right{pattern_generator::Foot::Right, {0.0095, -0.095}, 0};
  const pattern_generator::Footprint left{pattern_generator::Foot::Left, {0.0095, 0.095}, 0};
  const std::vector<pattern_generator::Footprint> prints =
      pattern_generator::planFootprints(Eigen::Vector3d::Zero(), right, left, relative, {});
  ASSERT_EQ(prints.size(), 5u);
  EXPECT_NEAR(prints.back().yaw, 0, 1e-12);
}

TEST(DecisionStepSequenceTest, NoStepIsNoText) { EXPECT_EQ(stepseqArguments({}, kPlanner), ""); }

TEST(DecisionStepSequenceTest, ANumberThatIsNotFiniteIsRefusedNamingTheStep) {
  std::vector<PlannedStep> steps = kFourSteps;
  steps[2].dy = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(steps), "the planner sot/planner sent step 3 with dy = nan: not a finite number");
  steps = kFourSteps;
  steps[0].dx = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(steps), "the planner sot/planner sent step 1 with dx = inf: not a finite number");
  steps = kFourSteps;
  steps[4].dthetaDegrees = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(steps), "the planner sot/planner sent step 5 with dtheta = -inf: not a finite number");
}

TEST(DecisionStepSequenceTest, AnOversizedStepIsRefusedNamingTheStepAndTheBound) {
  std::vector<PlannedStep> steps = kFourSteps;
  steps[1].dx = 0.8;
  EXPECT_EQ(refusal(steps), "the planner sot/planner sent step 2 with dx = 0.8 m, beyond the bound of 0.5 m");
  steps = kFourSteps;
  steps[3].dy = -0.5000001;
  EXPECT_EQ(refusal(steps), "the planner sot/planner sent step 4 with dy = -0.5000001 m, beyond the bound of 0.5 m");
  steps = kFourSteps;
  steps[2].dthetaDegrees = 90;
  EXPECT_EQ(refusal(steps), "the planner sot/planner sent step 3 with dtheta = 90°, beyond the bound of 60°");
  steps = kFourSteps;
  steps[1].dx = 1e300;
  EXPECT_EQ(refusal(steps), "the planner sot/planner sent step 2 with dx = 1e+300 m, beyond the bound of 0.5 m");
}

TEST(DecisionStepSequenceTest, TooManyStepsAreRefusedNamingTheFirstOneBeyondTheBound) {
  std::vector<PlannedStep> steps(200, {0.1, 0.19, 0});
  EXPECT_NO_THROW(stepseqArguments(steps, kPlanner));
  steps.push_back({0.1, -0.19, 0});
  EXPECT_EQ(refusal(steps), "the planner sot/planner sent 201 steps: step 201 is beyond the bound of 200 steps");
}

TEST(DecisionStepSequenceTest, TheBoundsLetThroughEveryStepThePatternGeneratorAccepts) {
  const pattern_generator::StepLimits limits;
  const PlanBounds bounds;
  EXPECT_GE(bounds.maxShiftMetres, limits.maxStride);                        // dx
  EXPECT_GE(bounds.maxShiftMetres, limits.nominalWidth + limits.maxStride);  // dy
  EXPECT_GE(bounds.maxTurnDegrees, limits.maxTurnDegrees);
  // The widest steps the pattern generator accepts, each way.
  const std::vector<PlannedStep> widest{{0.0095, -0.095, 0},
                                        {limits.maxStride, limits.nominalWidth, limits.maxTurnDegrees},
                                        {-limits.maxStride, -limits.nominalWidth, -limits.maxTurnDegrees},
                                        {0, limits.nominalWidth + limits.maxStride, 0}};
  for (std::size_t i = 1; i < widest.size(); ++i) {
    const pattern_generator::Foot support = i % 2 ? pattern_generator::Foot::Right : pattern_generator::Foot::Left;
    const PlannedStep& step = widest[i];
    EXPECT_EQ(pattern_generator::stepInfeasibility({step.dx, step.dy, step.dthetaDegrees}, support, limits), "") << i;
  }
  EXPECT_NO_THROW(stepseqArguments(widest, kPlanner));
}

// Whatever the doubles a planner sends, the text is numbers and single spaces, or nothing is sent.
TEST(DecisionStepSequenceTest, NoPlanCanPutAnythingButNumbersIntoTheCommand) {
  std::mt19937_64 random(20240611);
  std::uniform_real_distribution<double> withinBounds(-0.5, 0.5), turn(-60, 60);
  std::uniform_int_distribution<int> kind(0, 3), exponent(-330, 0);
  auto number = [&](double bound) {
    switch (kind(random)) {
      case 0: return std::bit_cast<double>(random());  // any bit pattern: NaNs, infinities, huge, subnormal
      case 1: return std::ldexp(withinBounds(random), exponent(random));
      case 2: return bound * (withinBounds(random) > 0 ? 1.0 : -1.0);
      default: return bound == 0.5 ? withinBounds(random) : turn(random);
    }
  };
  int sent = 0, refused = 0;
  for (int plan = 0; plan < 20000; ++plan) {
    std::vector<PlannedStep> steps(1 + plan % 6);
    for (PlannedStep& step : steps) step = {number(0.5), number(0.5), number(60)};
    std::string text;
    try {
      text = stepseqArguments(steps, kPlanner);
    } catch (const Failure&) {
      ++refused;
      continue;
    }
    ++sent;
    ASSERT_EQ(text.find_first_not_of("0123456789-.e "), std::string::npos) << text;
    ASSERT_EQ(text.find("  "), std::string::npos) << text;
    ASSERT_NE(text.front(), ' ') << text;
    ASSERT_NE(text.back(), ' ') << text;
    const std::vector<PlannedStep> read = readAsThePatternGenerator(text);
    ASSERT_EQ(read.size(), steps.size()) << text;
    for (std::size_t i = 0; i < read.size(); ++i) {
      ASSERT_EQ(read[i].dx, steps[i].dx) << text;
      ASSERT_EQ(read[i].dy, steps[i].dy) << text;
      ASSERT_EQ(read[i].dthetaDegrees, steps[i].dthetaDegrees) << text;
    }
  }
  // Both ways were taken often enough for the claim to mean something.
  EXPECT_GT(sent, 1000);
  EXPECT_GT(refused, 1000);
}

}  // namespace
}  // namespace sot::decision
