// µs per control law (eq. 8–9) on HRP-2-shaped stacks of 36 DoF: the hierarchical solver
// beside the literal SVD implementation, measured in the same run, with their ratio.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "sample_stacks.hh"
#include "sot/solver/hierarchical_solver.hh"
#include "sot/solver/reference_solver.hh"

namespace {

using sot::solver::HierarchicalSolver;
using sot::solver::ReferenceSolver;
using sot::solver::test::SampleStack;

struct Case {
  std::string name;
  SampleStack stack;
  double damping;
  bool weighted;
};

std::vector<Case> cases() {
  std::mt19937 rng(2009);
  std::vector<Case> result;
  result.push_back({"interaction, damped", sot::solver::test::hrp2InteractionStack(rng), 1e-3,
                    false});
  result.push_back({"interaction, undamped", sot::solver::test::hrp2InteractionStack(rng), 0.0,
                    false});
  result.push_back({"interaction, weighted", sot::solver::test::hrp2InteractionStack(rng), 1e-3,
                    true});
  result.push_back({"walking, damped", sot::solver::test::hrp2WalkingStack(rng), 1e-3, false});
  return result;
}

template <typename Solver>
void solve(benchmark::State& state, const Case& sample, const Eigen::MatrixXd& weight) {
  const auto levels = sample.stack.levels();
  Solver solver;
  solver.reserve(36, 36, static_cast<int>(levels.size()));
  const Eigen::MatrixXd* w = sample.weighted ? &weight : nullptr;
  for (auto _ : state) {
    const Eigen::VectorXd& velocity = solver.solve(levels, sample.damping, w);
    benchmark::DoNotOptimize(velocity.data());
    benchmark::ClobberMemory();
  }
}

// Prints as usual and keeps each benchmark's time for the summary.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration && !run.error_occurred)
        microseconds[run.benchmark_name()] = run.GetAdjustedRealTime();
  }
  std::map<std::string, double> microseconds;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const std::vector<Case> samples = cases();
  std::mt19937 rng(7);
  const Eigen::MatrixXd weight = sot::solver::test::symmetricPositiveDefinite(36, rng);
  for (const Case& sample : samples) {
    benchmark::RegisterBenchmark((sample.name + "/fast").c_str(), solve<HierarchicalSolver>,
                                 sample, weight)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((sample.name + "/reference").c_str(), solve<ReferenceSolver>,
                                 sample, weight)
        ->Unit(benchmark::kMicrosecond);
  }
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\ncontrol law on 36 DoF           fast (us)  reference (us)   ratio\n");
  for (const Case& sample : samples) {
    const auto fast = reporter.microseconds.find(sample.name + "/fast");
    const auto reference = reporter.microseconds.find(sample.name + "/reference");
    if (fast == reporter.microseconds.end() || reference == reporter.microseconds.end()) continue;
    std::printf("%-30s %10.2f %15.1f %7.1fx\n", sample.name.c_str(), fast->second,
                reference->second, reference->second / fast->second);
  }
  std::printf("goal: fast <= 20 us and >= 20x the reference; paper: about 3000 us on HRP-2\n");
  benchmark::Shutdown();
  return 0;
}
