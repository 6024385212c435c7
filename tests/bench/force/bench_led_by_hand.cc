// Led by the hand (tests/common/led_by_hand_run.hh), a plain harness: each lead's figures beside
// the goals they are held to (and, without --sweep, a timeline every 0.5 s); nothing asserted.
//
//   bench_led_by_hand [--only N] [--sweep K] [--later J] [SCRIPT-LINE ...]
//     --only N       only the Nth lead (1 to 4)
//     --sweep K      each lead K times, the person setting off 35 ms later each time: the figures
//                    of the worst of them (the lead's timing shifted against the grip and pg's looks)
//     --later J      the person sets off J × 35 ms later (alone: the run of that offset, timeline and all)
//     SCRIPT-LINE    lines run after led-by-hand.sot (e.g. "set lead.lead 0.8")
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <optional>
#include <string>

#include "led_by_hand_run.hh"

namespace {

constexpr double kLater = 0.035;  // s between two runs of a sweep

std::string stopText(const sot::testing::Outcome& o) {
  if (o.stillAt < 0) return "the lead never stopped asking (goal: it stops, then at most 1 step)";
  return std::to_string(o.stepsAfterStill) + " after the lead stopped asking (goal: at most 1)";
}

void print(const char* what, const sot::testing::Outcome& o) {
  std::printf(
      "  %s: fell %s; walk over %s; walked %.3f m; feet %.3f m and %.1f deg from where led (goal: 0.15 m, 10 deg); "
      "pull at most %.1f N at %.2f s (goal: under 40 N); max tilt %.3f rad at %.2f s; %d steps, %s\n",
      what, o.fell ? "YES" : "no", o.stopped ? "yes" : "no", o.distance, o.positionError, o.yawErrorDegrees, o.maxForce,
      o.maxForceTime, o.maxTilt, o.maxTiltTime, o.steps, stopText(o).c_str());
}

// A whole number from `text`, at least `least`, or nothing.
std::optional<int> wholeNumber(const char* text, int least) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || errno != 0 || value < least || value > 100000) return std::nullopt;
  return static_cast<int>(value);
}

int usage(const std::string& why) {
  std::fprintf(stderr,
               "bench_led_by_hand: %s\nusage: bench_led_by_hand [--only N (1-4)] [--sweep K (>= 1)] [--later J (>= 0)] "
               "[SCRIPT-LINE ...]\n",
               why.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const sot::testing::Lead leads[] = {{"a quick lead: 1.0 m in 6 s, then 30 deg", 1.0, 6, 30},
                                      {"a slower lead: 1.0 m in 10 s, then 30 deg", 1.0, 10, 30},
                                      {"slower still: 1.0 m in 15 s, then 30 deg", 1.0, 15, 30},
                                      {"a gentler lead: 0.6 m in 6 s, no turn", 0.6, 6, 0}};
  const int leadCount = static_cast<int>(std::size(leads));
  std::string extra;
  int only = 0, sweep = 1, later = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--only" || argument == "--sweep" || argument == "--later") {
      if (i + 1 == argc) return usage("missing value for " + argument);
      const std::optional<int> value = wholeNumber(argv[++i], argument == "--later" ? 0 : 1);
      if (!value || (argument == "--only" && *value > leadCount)) {
        return usage("bad value for " + argument + ": '" + argv[i] + "'");
      }
      (argument == "--only" ? only : argument == "--sweep" ? sweep : later) = *value;
      continue;
    }
    if (argument.rfind("--", 0) == 0) return usage("unknown option " + argument);
    extra += argument + "\n";
  }
  for (int index = 1; const sot::testing::Lead& lead : leads) {
    if (index++ != only && only != 0) continue;
    std::printf("== %s\n", lead.name);
    if (sweep == 1) {
      sot::testing::Lead run = lead;
      run.walkStart += kLater * later;
      print("figures", sot::testing::ledByHand(run, extra, true));
      continue;
    }
    sot::testing::Outcome worst;
    double worstPullLater = 0, worstTiltLater = 0;
    for (int k = 0; k < sweep; ++k) {
      sot::testing::Lead delayed = lead;
      const double setOff = kLater * (k + later);
      delayed.walkStart += setOff;
      const sot::testing::Outcome o = sot::testing::ledByHand(delayed, extra);
      std::printf(
          "  setting off %3.0f ms later: fell %s, walked %.3f m, %.3f m from where led, %.1f deg, %.1f N, tilt %.3f "
          "rad "
          "at %.2f s, %s%s\n",
          1e3 * setOff, o.fell ? "YES" : "no", o.distance, o.positionError, o.yawErrorDegrees, o.maxForce, o.maxTilt,
          o.maxTiltTime, stopText(o).c_str(), o.stopped ? "" : ", still walking at the end");
      std::fflush(stdout);
      worst.fell = worst.fell || o.fell;
      worst.stopped = k == 0 ? o.stopped : worst.stopped && o.stopped;
      worst.distance = k == 0 ? o.distance : std::min(worst.distance, o.distance);  // the shortest walk
      worst.positionError = std::max(worst.positionError, o.positionError);
      worst.yawErrorDegrees = std::max(worst.yawErrorDegrees, o.yawErrorDegrees);
      if (o.maxForce > worst.maxForce) {
        worst.maxForce = o.maxForce;
        worst.maxForceTime = o.maxForceTime;
        worstPullLater = setOff;
      }
      if (o.maxTilt > worst.maxTilt) {
        worst.maxTilt = o.maxTilt;
        worst.maxTiltTime = o.maxTiltTime;
        worstTiltLater = setOff;
      }
      worst.steps = std::max(worst.steps, o.steps);
      // A run whose lead never stopped asking makes the worst one so too.
      worst.stillAt = k == 0 ? o.stillAt : std::min(worst.stillAt, o.stillAt);
      worst.stepsAfterStill = std::max(worst.stepsAfterStill, o.stepsAfterStill);
    }
    print(("the worst of " + std::to_string(sweep)).c_str(), worst);
    std::printf(
        "  (the largest pull in the run setting off %.0f ms later, the largest tilt in the one %.0f ms later)\n",
        1e3 * worstPullLater, 1e3 * worstTiltLater);
  }
}
