// What the simulated sensors read over the case study, run in one process five times with
// different starts and sensor-noise seeds (tests/common/case_study_run.hh): the ankle forces and
// the measured ZMP quiet while the person holds the wrists, every contact solve converged; and
// OpenHRP.robotState, the waist as leg odometry estimates it, against the simulator's truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "case_study_run.hh"

namespace sot::testing {
namespace {

// The stack's own change at the switch rocks the robot for about 0.2 s (the same with either
// solver): the quiet phase starts after it. The person's last waypoint is 6 s after it takes hold
// (about 10 s).
constexpr double kAfterSwitch = 0.3;
constexpr double kInteractionEnd = 16.0;

TEST(CaseStudyContacts, FiveRunsInARowKeepTheAnkleSensorsQuietDuringTheInteraction) {
  for (int run = 0; run < 5; ++run) {
    CaseStudyOptions options;
    options.seconds = kInteractionEnd + 0.5;
    options.walkStart = 0.05 + 0.013 * run;  // the decision server's first tick varies
    options.adjust = [run](simulator::Scene& scene) { scene.sensorModel.seed = 1 + static_cast<unsigned>(run); };
    const CaseStudyRun result = runCaseStudy(options);
    ASSERT_FALSE(result.fell) << "run " << run;
    ASSERT_GT(result.switchTime, 7.0) << "run " << run;
    const double from = result.switchTime + kAfterSwitch;
    const double right = sampleToSampleRms(result, 0, 2, from, kInteractionEnd);
    const double left = sampleToSampleRms(result, 1, 2, from, kInteractionEnd);
    const double swing = zmpSwing(result, from, kInteractionEnd);
    int unconverged = 0;
    double residual = 0;
    for (const CaseStudyPeriod& period : result.periods) {
      unconverged += period.unconverged;
      residual = std::max(residual, period.residual);
    }
    std::printf(
        "run %d: switch at %.3f s; ankle fz change rms %.3f N (right), %.3f N (left); ZMP swing %.2f mm; "
        "largest residual %.1e m/s\n",
        run, result.switchTime, right, left, 1e3 * swing, residual);
    EXPECT_LT(right, 2.0) << "run " << run;
    EXPECT_LT(left, 2.0) << "run " << run;
    EXPECT_LT(swing, 0.01) << "run " << run;
    EXPECT_EQ(unconverged, 0) << "run " << run;
    EXPECT_LT(residual, 1e-9) << "run " << run;
  }
}

double positionError(const CaseStudyPeriod& p) {
  return std::sqrt(std::pow(p.estimated[0] - p.waist[0], 2) + std::pow(p.estimated[1] - p.waist[1], 2) +
                   std::pow(p.estimated[2] - p.waist[2], 2));
}

double attitudeError(const CaseStudyPeriod& p) {
  double largest = 0;
  for (int k = 3; k < 6; ++k) largest = std::max(largest, std::abs(p.estimated[k] - p.waist[k]));
  return largest;
}

// The physics alone (no sensor noise): standing 10 s, the odometry stays on the truth.
TEST(CaseStudyContacts, RobotStateStaysOnTheTruthStanding) {
  CaseStudyOptions options;
  options.seconds = 10.0;
  options.walkStart = -1;
  options.adjust = [](simulator::Scene& scene) { scene.sensorModel = {}; };
  const CaseStudyRun result = runCaseStudy(options);
  const CaseStudyPeriod& last = result.periods.back();
  std::printf("standing 10 s: robotState %.3f mm and %.3f mrad from the truth\n", 1e3 * positionError(last),
              1e3 * attitudeError(last));
  EXPECT_LT(positionError(last), 1e-3);
  EXPECT_LT(attitudeError(last), 1e-3);
}

// The walk with the case study's sensors: how far the odometry drifts over the 0.7 m walk.
TEST(CaseStudyContacts, RobotStateDriftOverTheWalkIsSmall) {
  const CaseStudyRun result = runCaseStudy(9.0);
  double worst = 0;
  for (const CaseStudyPeriod& period : result.periods) worst = std::max(worst, positionError(period));
  const CaseStudyPeriod& last = result.periods.back();
  std::printf("walk: robotState %.2f mm from the truth at %.1f s (worst %.2f mm), attitude %.2f mrad\n",
              1e3 * positionError(last), last.time, 1e3 * worst, 1e3 * attitudeError(last));
  EXPECT_LT(positionError(last), 0.003);
  EXPECT_LT(worst, 0.01);
}

}  // namespace
}  // namespace sot::testing
