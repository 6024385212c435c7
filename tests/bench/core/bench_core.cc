// µs per control law of the HRP-2 stack (tests/unit/plugins/core/hrp2_stack.hh: feet 12 rows,
// CoM 3, wrist 6, posture 30, 36 DoF) through the SOT entity: the fast HierarchicalSolver
// beside the ReferenceSolver (SVD per level, eq. 8–9 literally), in the same run.
//
//   ControlLaw/fast, ControlLaw/reference   sot.control recomputed, the tasks cached
//   Tick/fast                               new tick: features, tasks and control recomputed
#include "hrp2_stack.hh"

#include <benchmark/benchmark.h>

namespace sot::core::test {
namespace {

Vector benchState() {
  Vector q = halfSitting();
  q[6 + 14] = 0.3;   // right shoulder forward, away from the symmetric posture
  q[6 + 17] = -0.8;  // right elbow
  return q;
}

void controlLaw(benchmark::State& state, StackOfTasks::SolverKind solverKind) {
  Engine engine;
  Hrp2Stack stack(engine, benchState());
  stack.sot.useSolver(solverKind);
  const Time t = 1;
  stack.sot.control(t);
  if (stack.sot.failure() != "") state.SkipWithError(stack.sot.failure().c_str());
  for (auto _ : state) {
    stack.sot.control.recompute(t);
    benchmark::DoNotOptimize(stack.sot.control.cached().data());
  }
}

void BM_ControlLawFast(benchmark::State& state) { controlLaw(state, StackOfTasks::SolverKind::Fast); }
void BM_ControlLawReference(benchmark::State& state) { controlLaw(state, StackOfTasks::SolverKind::Reference); }

void BM_TickFast(benchmark::State& state) {
  Engine engine;
  Hrp2Stack stack(engine, benchState());
  Time t = 0;
  for (auto _ : state) {
    const Vector& qdot = stack.sot.control(++t);
    benchmark::DoNotOptimize(qdot.data());
  }
}

BENCHMARK(BM_ControlLawFast)->Name("ControlLaw/fast")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlLawReference)->Name("ControlLaw/reference")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickFast)->Name("Tick/fast")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sot::core::test

BENCHMARK_MAIN();
