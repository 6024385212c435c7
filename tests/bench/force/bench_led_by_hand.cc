// Led by the hand (tests/common/led_by_hand_run.hh), a plain harness: for each lead a timeline
// every 0.5 s, then its figures beside the goals they are held to; nothing asserted.
//
//   bench_led_by_hand [SCRIPT-LINE ...]   lines run after led-by-hand.sot (e.g. "set lead.lead 0.8")
#include <cstdio>
#include <string>

#include "led_by_hand_run.hh"

int main(int argc, char** argv) {
  std::string extra;
  for (int i = 1; i < argc; ++i) extra += std::string(argv[i]) + "\n";
  const sot::testing::Lead leads[] = {{"a quick lead: 1.0 m in 6 s, then 30 deg", 1.0, 6, 30},
                                      {"a slower lead: 1.0 m in 10 s, then 30 deg", 1.0, 10, 30},
                                      {"slower still: 1.0 m in 15 s, then 30 deg", 1.0, 15, 30},
                                      {"a gentler lead: 0.6 m in 6 s, no turn", 0.6, 6, 0}};
  for (const sot::testing::Lead& lead : leads) {
    std::printf("== %s\n", lead.name);
    const sot::testing::Outcome o = sot::testing::ledByHand(lead, extra, true);
    std::printf(
        "  fell %s; walk over %s; feet %.3f m and %.1f deg from where led (goal: 0.15 m, 10 deg); pull at most "
        "%.1f N at %.2f s (goal: under 40 N); max tilt %.3f rad; %d steps, %d after the lead stopped asking (goal: "
        "at most 1)\n",
        o.fell ? "YES" : "no", o.stopped ? "yes" : "no", o.positionError, o.yawErrorDegrees, o.maxForce, o.maxForceTime,
        o.maxTilt, o.steps, o.stepsAfterStill);
  }
}
