// The contact solve over the case study (tests/common/case_study_run.hh: the scene, the SoT and
// the decision logic of scripts/demo, in one process, unpaced): the converged solve (lcp) beside
// Bullet's projected Gauss-Seidel at 50 iterations (pgs, the solver before it), same run. For
// each: simulated seconds per wall and CPU second, the residual of each step's solve, the ankle
// fz change from one 5 ms sample to the next by phase, and the measured ZMP's swing about its
// 0.1 s average during the interaction.
// The sensor model of the scene (noise, filter, bias) is off for these; a third run, the converged
// solve with it as scripts/demo has it, gives its speed and what its ankle sensors read.
//   bench_contacts [SECONDS]     (default 20, the length of scripts/demo's run)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "case_study_run.hh"

namespace {

using sot::simulator::Scene;
using sot::testing::CaseStudyRun;

struct Figures {
  CaseStudyRun run;
  double residualMedian = 0, residualP99 = 0, residualMax = 0;
  int unconverged = 0;
};

// The physics alone (the sensor model off) unless `sensors`.
Figures measure(Scene::Solver solver, double seconds, bool sensors = false) {
  Figures figures;
  figures.run = sot::testing::runCaseStudy(seconds, [solver, sensors](Scene& scene) {
    scene.solver = solver;
    if (!sensors) scene.sensorModel = {};
  });
  std::vector<double> residuals;
  for (const auto& period : figures.run.periods) {
    residuals.push_back(period.residual);
    figures.unconverged += period.unconverged;
  }
  std::sort(residuals.begin(), residuals.end());
  figures.residualMedian = residuals[residuals.size() / 2];
  figures.residualP99 = residuals[residuals.size() * 99 / 100];
  figures.residualMax = residuals.back();
  return figures;
}

// The supporting foot's fz change over the periods where the same foot alone carries the robot
// in both samples (the other under 1 N).
double singleSupportRms(const CaseStudyRun& run) {
  double sum = 0;
  int count = 0;
  for (std::size_t i = 1; i < run.periods.size(); ++i) {
    for (int support = 0; support < 2; ++support) {
      const int swing = 1 - support;
      if (run.periods[i - 1].wrenches[swing][2] < 1.0 && run.periods[i].wrenches[swing][2] < 1.0) {
        const double change = run.periods[i].wrenches[support][2] - run.periods[i - 1].wrenches[support][2];
        sum += change * change;
        ++count;
      }
    }
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::printf("the case study, %.0f simulated s, SoT in process, unpaced\n", seconds);
  const Figures lcp = measure(Scene::Solver::kLcp, seconds);
  const Figures pgs = measure(Scene::Solver::kPgs, seconds);
  const Figures demo = measure(Scene::Solver::kLcp, seconds, true);
  std::printf("%-42s %14s %14s %8s\n", "", "lcp (new)", "pgs 50 (old)", "ratio");
  const auto row = [](const char* what, double a, double b, const char* format) {
    char left[32], right[32];
    std::snprintf(left, sizeof left, format, a);
    std::snprintf(right, sizeof right, format, b);
    std::printf("%-42s %14s %14s %8.2f\n", what, left, right, b != 0 ? a / b : 0.0);
  };
  row("simulated s per wall s", seconds / lcp.run.wallSeconds, seconds / pgs.run.wallSeconds, "%.2fx");
  row("simulated s per CPU s (all threads)", seconds / lcp.run.cpuSeconds, seconds / pgs.run.cpuSeconds, "%.2fx");
  row("residual per period, median (m/s)", lcp.residualMedian, pgs.residualMedian, "%.1e");
  row("residual per period, p99 (m/s)", lcp.residualP99, pgs.residualP99, "%.1e");
  std::printf("%-42s %14d %14s\n", "steps whose active set did not settle", lcp.unconverged, "-");
  for (const Figures* f : {&lcp, &pgs}) {
    if (f->run.switchTime < 0 || f->run.fell) std::printf("  a run did not reach the interaction or fell\n");
  }
  const double from = std::max(lcp.run.switchTime, pgs.run.switchTime), to = std::min(14.0, seconds);
  for (int foot = 0; foot < 2; ++foot) {
    const char* name = foot == 0 ? "right" : "left";
    char what[64];
    std::snprintf(what, sizeof what, "%s ankle fz change rms, standing 0.2-1.5 s", name);
    row(what, sot::testing::sampleToSampleRms(lcp.run, foot, 2, 0.2, 1.5),
        sot::testing::sampleToSampleRms(pgs.run, foot, 2, 0.2, 1.5), "%.3f N");
    std::snprintf(what, sizeof what, "%s ankle fz change rms, walk 2-5 s", name);
    row(what, sot::testing::sampleToSampleRms(lcp.run, foot, 2, 2, 5),
        sot::testing::sampleToSampleRms(pgs.run, foot, 2, 2, 5), "%.2f N");
    std::snprintf(what, sizeof what, "%s ankle fz change rms, interaction", name);
    row(what, sot::testing::sampleToSampleRms(lcp.run, foot, 2, from, to),
        sot::testing::sampleToSampleRms(pgs.run, foot, 2, from, to), "%.3f N");
  }
  row("support fz change rms, single support", singleSupportRms(lcp.run), singleSupportRms(pgs.run), "%.2f N");
  row("measured ZMP swing, interaction (mm)", 1e3 * sot::testing::zmpSwing(lcp.run, from, to),
      1e3 * sot::testing::zmpSwing(pgs.run, from, to), "%.2f");
  std::printf("interaction: from %.2f s (the later switch of the two runs) to %.1f s\n", from, to);
  std::printf(
      "with the case study's sensor model (lcp): %.2fx real time (wall), ankle fz change rms %.3f N and "
      "%.3f N in the interaction, %.2f N in single support\n",
      seconds / demo.run.wallSeconds, sot::testing::sampleToSampleRms(demo.run, 0, 2, from, to),
      sot::testing::sampleToSampleRms(demo.run, 1, 2, from, to), singleSupportRms(demo.run));
  return 0;
}
