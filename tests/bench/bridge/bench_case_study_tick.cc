// The SoT's control period over the case study (tests/common/case_study_run.hh: the demo's scene,
// scripts/case-study.sot, the planner's steps, scripts/interact.sot after the walk, in one
// process), input + control + output per 5 ms period, by phase: the walk (2-5 s: single and
// double support) and the interaction (from the switch + 0.3 s), hot (periods back to back,
// only the physics in between) and cold (each period lasting 5 ms of wall time, as on the robot,
// the rest slept). Then the five costliest entities of a profiled hot run (engine.profile).
//   bench_case_study_tick [SECONDS]     (default 12: the walk and 4 s of interaction)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "case_study_run.hh"

namespace {

using sot::testing::CaseStudyRun;

struct Percentiles {
  double p50 = 0, p99 = 0, max = 0;
  std::size_t periods = 0;
};

Percentiles phase(const CaseStudyRun& run, double from, double to) {
  std::vector<double> us;
  for (const auto& p : run.periods) {
    if (p.time >= from && p.time < to) us.push_back(p.controllerMicroseconds);
  }
  Percentiles result;
  if (us.empty()) return result;
  std::sort(us.begin(), us.end());
  result.p50 = us[us.size() / 2];
  result.p99 = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  result.max = us.back();
  result.periods = us.size();
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 12.0;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  sot::testing::CaseStudyOptions hot;
  hot.seconds = seconds;
  sot::testing::CaseStudyOptions cold = hot;
  cold.periodSeconds = 0.005;
  sot::testing::CaseStudyOptions profiled = hot;
  profiled.profile = true;
  const CaseStudyRun hotRun = sot::testing::runCaseStudy(hot);
  const CaseStudyRun coldRun = sot::testing::runCaseStudy(cold);
  const CaseStudyRun profiledRun = sot::testing::runCaseStudy(profiled);
  std::printf("the case study's control period, input + control + output, us (%.0f s of robot time)\n", seconds);
  std::printf("%-34s %9s %9s %9s %8s\n", "", "p50", "p99", "max", "periods");
  const auto row = [](const char* what, const Percentiles& p) {
    std::printf("%-34s %9.1f %9.1f %9.1f %8zu\n", what, p.p50, p.p99, p.max, p.periods);
  };
  row("walk 2-5 s, hot", phase(hotRun, 2, 5));
  row("walk 2-5 s, cold (5 ms periods)", phase(coldRun, 2, 5));
  row("interaction, hot", phase(hotRun, hotRun.switchTime + 0.3, seconds));
  row("interaction, cold (5 ms periods)", phase(coldRun, coldRun.switchTime + 0.3, seconds));
  row("profiled run, whole (hot)", phase(profiledRun, 0, seconds));
  std::printf("goal, quoted (issue 16, not measured): p99 <= 50 us in both phases, cold\n");
  std::printf("the five costliest entities of the profiled run (engine.profile, the last 1000 ticks):\n");
  std::istringstream table(profiledRun.profile);
  std::string line;
  for (int shown = 0; shown < 7 && std::getline(table, line); ++shown) std::printf("  %s\n", line.c_str());
  return 0;
}
