// Led by the hand (tests/common/led_by_hand_run.hh), a plain harness: for each lead a timeline
// every 0.5 s, then its figures beside the goals they are held to; nothing asserted.
//
//   bench_led_by_hand [--only N] [SCRIPT-LINE ...]
//     --only N       only the Nth lead (from 1)
//     --sweep K      each lead K times, the person setting off 35 ms later each time: the figures
//                    of the worst of them (a lead met at other phases of the robot's sway)
//     --later J      the person sets off J × 35 ms later (alone: the run of that offset, timeline and all)
//     SCRIPT-LINE    lines run after led-by-hand.sot (e.g. "set lead.lead 0.8")
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "led_by_hand_run.hh"

namespace {

void print(const char* what, const sot::testing::Outcome& o) {
  std::printf(
      "  %s: fell %s; walk over %s; walked %.3f m; feet %.3f m and %.1f deg from where led (goal: 0.15 m, 10 deg); "
      "pull at most "
      "%.1f N at %.2f s (goal: under 40 N); max tilt %.3f rad at %.2f s; %d steps, %d after the lead stopped asking "
      "(goal: "
      "at most 1)\n",
      what, o.fell ? "YES" : "no", o.stopped ? "yes" : "no", o.distance, o.positionError, o.yawErrorDegrees, o.maxForce,
      o.maxForceTime, o.maxTilt, o.maxTiltTime, o.steps, o.stepsAfterStill);
}

}  // namespace

int main(int argc, char** argv) {
  std::string extra;
  int only = 0, sweep = 1, later = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if ((argument == "--only" || argument == "--sweep") && i + 1 < argc) {
      (argument == "--only" ? only : sweep) = std::max(1, std::atoi(argv[++i]));
      continue;
    }
    if (argument == "--later" && i + 1 < argc) {
      later = std::max(0, std::atoi(argv[++i]));
      continue;
    }
    extra += argument + "\n";
  }
  const sot::testing::Lead leads[] = {{"a quick lead: 1.0 m in 6 s, then 30 deg", 1.0, 6, 30},
                                      {"a slower lead: 1.0 m in 10 s, then 30 deg", 1.0, 10, 30},
                                      {"slower still: 1.0 m in 15 s, then 30 deg", 1.0, 15, 30},
                                      {"a gentler lead: 0.6 m in 6 s, no turn", 0.6, 6, 0}};
  for (int index = 1; const sot::testing::Lead& lead : leads) {
    if (index++ != only && only != 0) continue;
    std::printf("== %s\n", lead.name);
    if (sweep == 1) {
      sot::testing::Lead run = lead;
      run.walkStart += 0.035 * later;
      print("figures", sot::testing::ledByHand(run, extra, true));
      continue;
    }
    sot::testing::Outcome worst;
    for (int k = 0; k < sweep; ++k) {
      sot::testing::Lead delayed = lead;
      delayed.walkStart += 0.035 * (k + later);
      const sot::testing::Outcome o = sot::testing::ledByHand(delayed, extra);
      std::printf(
          "  setting off %3.0f ms later: fell %s, walked %.3f m, %.3f m from where led, %.1f deg, %.1f N, tilt %.3f "
          "rad at %.2f s, %d after stop%s\n",
          35.0 * (k + later), o.fell ? "YES" : "no", o.distance, o.positionError, o.yawErrorDegrees, o.maxForce,
          o.maxTilt, o.maxTiltTime, o.stepsAfterStill, o.stopped ? "" : ", still walking at the end");
      std::fflush(stdout);
      worst.fell = worst.fell || o.fell;
      worst.stopped = k == 0 ? o.stopped : worst.stopped && o.stopped;
      worst.distance = k == 0 ? o.distance : std::min(worst.distance, o.distance);  // the shortest walk
      worst.positionError = std::max(worst.positionError, o.positionError);
      worst.yawErrorDegrees = std::max(worst.yawErrorDegrees, o.yawErrorDegrees);
      if (o.maxForce > worst.maxForce) {
        worst.maxForce = o.maxForce;
        worst.maxForceTime = o.maxForceTime;
      }
      if (o.maxTilt > worst.maxTilt) {
        worst.maxTilt = o.maxTilt;
        worst.maxTiltTime = o.maxTiltTime;
      }
      worst.steps = std::max(worst.steps, o.steps);
      worst.stepsAfterStill = std::max(worst.stepsAfterStill, o.stepsAfterStill);
    }
    print(("the worst of " + std::to_string(sweep)).c_str(), worst);
  }
}
