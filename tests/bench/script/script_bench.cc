// Lines per second of the interpreter for a 10,000-line script of set/get on vectors, beside the
// same sets and gets made through the C++ API (parse, assign, read, format) with no script.
#include <sot/graph/engine.hh>
#include <sot/graph/value_text.hh>
#include <sot/script/interpreter.hh>

#include <benchmark/benchmark.h>

namespace {

constexpr int kLines = 10000;

// Line 2i sets a 6-vector, line 2i+1 gets it back through an output.
std::vector<std::string> vectorLiterals() {
  std::vector<std::string> literals;
  for (int i = 0; i < kLines / 2; ++i) {
    sot::graph::Vector v(6);
    for (int j = 0; j < 6; ++j) v[j] = 0.001 * i - 0.37 * j;
    literals.push_back(sot::graph::formatValue(v));
  }
  return literals;
}

void prepare(sot::graph::Engine& engine) {
  engine.plugins().load("sot-test-entities");
  engine.pool().create("VectorSource", "v");
}

void ScriptSetGet(benchmark::State& state) {
  sot::graph::Engine engine;
  prepare(engine);
  sot::script::Interpreter interpreter(engine);
  std::string script;
  for (const std::string& literal : vectorLiterals()) script += "set v.value " + literal + "\nget v.out\n";
  std::size_t printed = 0;
  for (auto _ : state) {
    const std::string out = interpreter.runText(script, "bench.sot");
    printed += out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["lines_per_s"] = benchmark::Counter(kLines, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["printed_bytes"] = static_cast<double>(printed) / static_cast<double>(state.iterations());
}

void DirectApiSetGet(benchmark::State& state) {
  sot::graph::Engine engine;
  prepare(engine);
  sot::graph::SignalBase& value = engine.pool().signal("v.value");
  sot::graph::SignalBase& out = engine.pool().signal("v.out");
  const std::vector<std::string> literals = vectorLiterals();
  std::size_t printed = 0;
  for (auto _ : state) {
    std::string text;
    for (const std::string& literal : literals) {
      value.assign(sot::graph::parseValue(value.type(), literal, &engine.pool()));
      text += sot::graph::formatValue(out.read(engine.time())) + "\n";
    }
    printed += text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["lines_per_s"] = benchmark::Counter(kLines, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["printed_bytes"] = static_cast<double>(printed) / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK(ScriptSetGet)->Unit(benchmark::kMillisecond);
BENCHMARK(DirectApiSetGet)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
