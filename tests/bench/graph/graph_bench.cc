// Engine overhead: cached reads, recompute dispatch, a 40-entity tick, allocations per tick.
// The paper reports 300 ns of graph overhead per control iteration on HRP-2's computer.
#include <sot/graph/engine.hh>

#include <benchmark/benchmark.h>

#include "allocation_counter.hh"

namespace sot {
namespace {

// y = x + 1 on a small vector: the work is negligible, so the time is the graph's.
class Stage final : public graph::Entity {
 public:
  explicit Stage(const std::string& name) : graph::Entity(name) {
    out.computeWith([this](graph::Vector& y, graph::Time t) { y.array() = in(t).array() + 1.0; }).dependsOn(in);
  }
  graph::Input<graph::Vector> in{this, "in", ""};
  graph::Output<graph::Vector> out{this, "out", ""};
};

class Sink final : public graph::Entity {
 public:
  explicit Sink(const std::string& name) : graph::Entity(name) {}
  int tickPriority() const override { return 0; }
  void onTick(graph::Time t) override { last = in(t)[0]; }
  graph::Input<graph::Vector> in{this, "in", ""};
  double last = 0;
};

struct Chain {
  explicit Chain(int length) {
    Stage* previous = nullptr;
    for (int i = 0; i < length; ++i) {
      auto& s = static_cast<Stage&>(engine.pool().add(std::make_unique<Stage>("s" + std::to_string(i)), "Stage"));
      if (previous) {
        s.in.plug(previous->out);
      } else {
        s.in.set(graph::Vector::Zero(6));
      }
      stages.push_back(&s);
      previous = &s;
    }
    sink = &static_cast<Sink&>(engine.pool().add(std::make_unique<Sink>("sink"), "Sink"));
    sink->in.plug(previous->out);
  }
  graph::Engine engine;
  std::vector<Stage*> stages;
  Sink* sink = nullptr;
};

void BM_CachedRead(benchmark::State& state) {
  Chain chain(1);
  graph::Output<graph::Vector>& out = chain.stages[0]->out;
  out(1);
  for (auto _ : state) benchmark::DoNotOptimize(out(1).data());
}
BENCHMARK(BM_CachedRead);

void BM_RecomputeDispatch(benchmark::State& state) {
  Chain chain(1);
  graph::Output<graph::Vector>& out = chain.stages[0]->out;
  graph::Time t = 0;
  for (auto _ : state) benchmark::DoNotOptimize(out(++t).data());
}
BENCHMARK(BM_RecomputeDispatch);

// The same work as one tick of the 40-entity chain, without the graph: the reference.
void BM_Tick40_Handwritten(benchmark::State& state) {
  std::vector<graph::Vector> values(41, graph::Vector::Zero(6));
  for (auto _ : state) {
    for (int i = 1; i <= 40; ++i) values[i].array() = values[i - 1].array() + 1.0;
    benchmark::DoNotOptimize(values[40].data());
  }
}
BENCHMARK(BM_Tick40_Handwritten);

void BM_Tick40_Graph(benchmark::State& state) {
  Chain chain(40);
  chain.engine.tick();
  const test::AllocationScope scope;
  for (auto _ : state) chain.engine.tick();
  const double perTick = double(scope.allocations()) / double(state.iterations());
  state.counters["allocs_per_tick"] = perTick;
  if (chain.sink->last != 40.0) state.SkipWithError("wrong value at the end of the chain");
}
BENCHMARK(BM_Tick40_Graph);

// The same tick with `engine.profile on`: the profile's cost is this minus BM_Tick40_Graph, for
// 41 entities that each do next to nothing (the worst case: a real entity computes for longer).
void BM_Tick40_GraphProfiled(benchmark::State& state) {
  Chain chain(40);
  chain.engine.pool().get("engine").runCommand("profile", std::vector<std::string>{"on"});
  chain.engine.tick();
  const test::AllocationScope scope;
  for (auto _ : state) chain.engine.tick();
  state.counters["allocs_per_tick"] = double(scope.allocations()) / double(state.iterations());
  if (chain.sink->last != 40.0) state.SkipWithError("wrong value at the end of the chain");
}
BENCHMARK(BM_Tick40_GraphProfiled);

}  // namespace
}  // namespace sot

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::printf(
      "reference: the paper's graph overhead per control iteration is 300 ns (HRP-2, 2009);\n"
      "           graph overhead here = BM_Tick40_Graph - BM_Tick40_Handwritten (same run);\n"
      "           the profile's cost per tick = BM_Tick40_GraphProfiled - BM_Tick40_Graph\n");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
