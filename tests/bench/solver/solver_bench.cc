// µs per control law (eq. 8–9) on HRP-2-shaped stacks of 36 DoF: the hierarchical solver
// beside the literal SVD implementation, measured in the same run, with their ratio. Neither
// allocates once it has solved the stack (tests/unit/solver/allocation_test.cc), so the ratio
// is the algorithms' and not the allocator's.

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "sample_stacks.hh"
#include <sot/solver/hierarchical_solver.hh>
#include <sot/solver/reference_solver.hh>

namespace {

using sot::solver::HierarchicalSolver;
using sot::solver::ReferenceSolver;
using sot::solver::test::SampleStack;

// W given to the fast solver: none, W itself (factored in the solve), or its upper factor U
// (W = U Uᵀ, factored once a tick elsewhere: Dynamic's inertiaCholesky). The reference solver
// always takes W.
enum class Weight { None, Matrix, Factor };

struct Case {
  std::string name;
  SampleStack stack;
  double damping;
  Weight weight = Weight::None;
  Eigen::MatrixXd weightMatrix{};  // W, when weighted
  Eigen::MatrixXd weightFactor{};  // its upper factor U
};

Case weightedCase(std::string name, const SampleStack& stack, Weight weight, const Eigen::MatrixXd& weightMatrix) {
  Eigen::MatrixXd factor = Eigen::LLT<Eigen::MatrixXd>(Eigen::MatrixXd(weightMatrix.reverse())).matrixL();
  factor.reverseInPlace();
  return {std::move(name), stack, 1e-3, weight, weightMatrix, std::move(factor)};
}

std::vector<Case> cases() {
  std::mt19937 rng(2009);
  std::vector<Case> result;
  result.push_back({"interaction, damped", sot::solver::test::hrp2InteractionStack(rng), 1e-3});
  result.push_back({"interaction, undamped", sot::solver::test::hrp2InteractionStack(rng), 0.0});
  const SampleStack weighted = sot::solver::test::hrp2InteractionStack(rng);
  // W = A, a matrix with the sparsity of HRP-2's inertia (its factor keeps the tree's zeros), as
  // the SOT weights the interaction; then a dense W's factor, which has no zero to skip.
  std::mt19937 weightRng(7);
  const Eigen::MatrixXd inertia = sot::solver::test::hrp2ShapedInertia(weightRng);
  const Eigen::MatrixXd dense = sot::solver::test::symmetricPositiveDefinite(36, weightRng);
  result.push_back(weightedCase("interaction, weighted", weighted, Weight::Matrix, inertia));
  result.push_back(weightedCase("interaction, W's factor", weighted, Weight::Factor, inertia));
  result.push_back(weightedCase("interaction, dense factor", weighted, Weight::Factor, dense));
  result.push_back({"walking, damped", sot::solver::test::hrp2WalkingStack(rng), 1e-3});
  return result;
}

template <typename Solver> void solve(benchmark::State& state, const Case& sample) {
  const auto levels = sample.stack.levels();
  Solver solver;
  solver.reserve(36, 36, static_cast<int>(levels.size()));
  const Eigen::MatrixXd* w = sample.weight == Weight::None ? nullptr : &sample.weightMatrix;
  for (auto _ : state) {
    const Eigen::VectorXd* velocity = nullptr;
    if constexpr (std::is_same_v<Solver, HierarchicalSolver>) {
      velocity = sample.weight == Weight::Factor ? &solver.solveFactored(levels, sample.damping, sample.weightFactor)
                                                 : &solver.solve(levels, sample.damping, w);
    } else {
      velocity = &solver.solve(levels, sample.damping, w);
    }
    benchmark::DoNotOptimize(velocity->data());
    benchmark::ClobberMemory();
  }
}

constexpr int kRepetitions = 5;

struct Timing {
  double real = 0;
  double cpu = 0;
};

// Prints as usual and keeps each benchmark's median over the repetitions (µs) for the summary:
// on a shared machine single repetitions measure the neighbours too.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median" && !run.error_occurred)
        timings[run.run_name.function_name] = {run.GetAdjustedRealTime(), run.GetAdjustedCPUTime()};
  }
  std::map<std::string, Timing> timings;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const std::vector<Case> samples = cases();
  for (const Case& sample : samples) {
    benchmark::RegisterBenchmark((sample.name + "/fast").c_str(), solve<HierarchicalSolver>, sample)
        ->Unit(benchmark::kMicrosecond)
        ->Repetitions(kRepetitions);
    benchmark::RegisterBenchmark((sample.name + "/reference").c_str(), solve<ReferenceSolver>, sample)
        ->Unit(benchmark::kMicrosecond)
        ->Repetitions(kRepetitions);
  }
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  // On a shared machine the CPU time is the figure to read: wall time includes waiting.
  std::printf("\ncontrol law on 36 DoF, median  fast cpu (wall)     reference cpu (wall)   ratio\n");
  for (const Case& sample : samples) {
    const auto fast = reporter.timings.find(sample.name + "/fast");
    const auto reference = reporter.timings.find(sample.name + "/reference");
    if (fast == reporter.timings.end() || reference == reporter.timings.end()) continue;
    std::printf("%-26s %8.1f us (%6.1f) %10.1f us (%7.1f) %6.1fx\n", sample.name.c_str(), fast->second.cpu,
                fast->second.real, reference->second.cpu, reference->second.real,
                reference->second.cpu / fast->second.cpu);
  }
  std::printf("reference: eq. 8-9 literally (an SVD per level), its workspaces preallocated\n");
  std::printf("goal: fast <= 20 us and >= 20x the reference; paper: about 3000 us on HRP-2\n");
  benchmark::Shutdown();
  return 0;
}
