// µs per control law of the HRP-2 stack (tests/unit/plugins/core/hrp2_stack.hh: feet 12 rows,
// CoM 3, wrist 6, posture 30, 36 DoF) through the SOT entity: the fast HierarchicalSolver
// beside the ReferenceSolver (SVD per level, eq. 8–9 literally), in the same run.
//
//   ControlLaw/fast, ControlLaw/reference   sot.control recomputed, the tasks cached
//   Tick/fast                               new tick: features, tasks and control recomputed
//   Solver/fast, Solver/reference           the solvers alone on the same levels (no entity)
//
// And the time the Tracer's `dump` command takes from the control loop with a full buffer
// (20000 ticks of 60 values), beside copying those rows once, which is what a dump cost the loop
// before it wrote straight from the ring:
//   Tracer/dump, Tracer/copyOfTheRows
#include "hrp2_stack.hh"

#include <sot/core/tools/tracer.hh>

#include <sot/solver/hierarchical_solver.hh>
#include <sot/solver/reference_solver.hh>

#include <benchmark/benchmark.h>

#include <vector>

namespace sot::core::test {
namespace {

graph::Vector benchState() {
  graph::Vector q = halfSitting();
  q[6 + 14] = 0.3;   // right shoulder forward, away from the symmetric posture
  q[6 + 17] = -0.8;  // right elbow
  return q;
}

void controlLaw(benchmark::State& state, StackOfTasks::SolverKind solverKind) {
  graph::Engine engine;
  Hrp2Stack stack(engine, benchState());
  stack.sot.useSolver(solverKind);
  const graph::Time t = 1;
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
  graph::Engine engine;
  Hrp2Stack stack(engine, benchState());
  graph::Time t = 0;
  for (auto _ : state) {
    const graph::Vector& qdot = stack.sot.control(++t);
    benchmark::DoNotOptimize(qdot.data());
  }
}

template <class Solver> void BM_Solver(benchmark::State& state) {
  graph::Engine engine;
  Hrp2Stack stack(engine, benchState());
  std::vector<solver::TaskLevel> levels;
  for (Task* task : {&stack.taskFeet, &stack.taskCom, &stack.taskWrist, &stack.taskPosture}) {
    levels.push_back(solver::TaskLevel{task->jacobian(1), task->task(1)});
  }
  Solver solver;
  solver.reserve(36, 30, 4);
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(levels, 0.0).data());
}

constexpr long kTracerRows = 20000;
constexpr int kTracerValues = 60;

void BM_TracerDump(benchmark::State& state) {
  graph::Engine engine;
  engine.plugins().load("sot-core");
  engine.pool()
      .create("VectorConstant", "values")
      .runCommand("resize", std::vector<std::string>{std::to_string(kTracerValues)});
  auto& tracer = dynamic_cast<Tracer&>(engine.pool().create("Tracer", "tracer"));
  tracer.runCommand("add", std::vector<std::string>{"values.sout", "v"});
  tracer.runCommand("start", {});
  for (long k = 0; k < kTracerRows; ++k) engine.tick();
  for (auto _ : state) {
    tracer.startDump("/dev/null");
    state.PauseTiming();
    tracer.waitForDump();
    state.ResumeTiming();
  }
}

void BM_TracerCopyOfTheRows(benchmark::State& state) {
  const graph::Matrix ring = graph::Matrix::Random(kTracerValues + 1, kTracerRows);
  graph::Matrix copy = graph::Matrix::Zero(kTracerValues + 1, kTracerRows);
  for (auto _ : state) {
    copy = ring;
    benchmark::DoNotOptimize(copy.data());
  }
}

BENCHMARK(BM_ControlLawFast)->Name("ControlLaw/fast")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlLawReference)->Name("ControlLaw/reference")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickFast)->Name("Tick/fast")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Solver<solver::HierarchicalSolver>)->Name("Solver/fast")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Solver<solver::ReferenceSolver>)->Name("Solver/reference")->Unit(benchmark::kMicrosecond);
// Each dump formats 1.2 million numbers in the background before the next: a few iterations.
BENCHMARK(BM_TracerDump)->Name("Tracer/dump")->Unit(benchmark::kMicrosecond)->Iterations(10);
BENCHMARK(BM_TracerCopyOfTheRows)->Name("Tracer/copyOfTheRows")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sot::core::test

BENCHMARK_MAIN();
