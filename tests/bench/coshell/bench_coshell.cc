// Round trips to the coshell beside the same round trips to a bare omniORB echo servant.
//
// Both servants live in a child process: within one process the ORB would shortcut the call.
// The two are called in turns (see BM_Pair), so that both figures come from the same moments.
// The coshell side is what sot-server runs: an engine ticking every 5 ms in a TickLoop, each call
// a job applied between ticks.
//
// `help` and `pool.list` describe the graph: the coshell answers them again from the answer kept
// after the first call while no command was posted since (`_kept`). `_through_loop` posts an
// empty command before each call, untimed, so that each goes through the loop as it did before
// answers were kept.
//
// At the end, the server's tick periods (p50, p99, max) while the benchmarks called it, beside
// the same loop's periods over as many seconds with no call at all, measured first: what the
// clients cost the control loop's regularity.
#include "echo_servant.hh"

#include <sot/coshell/coshell_server.hh>
#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>
#include <sot/coshell/shutdown_signals.hh>
#include <sot/coshell/tick_loop.hh>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using Command = CorbaServer::SOT_Server_Command;

const char* const kShortCommand = "engine.dt";

Command::_var_type coshell;
Command::_var_type echo;

Command::CharSeq charSeqOf(const std::string& text) {
  Command::CharSeq seq(static_cast<CORBA::ULong>(text.size()));
  seq.length(static_cast<CORBA::ULong>(text.size()));
  std::copy(text.begin(), text.end(), seq.get_buffer());
  return seq;
}

// The child: both servants, until SIGTERM. Writes their IORs, one a line, to `out`.
int serve(int out) {
  sot::coshell::ShutdownSignals shutdown;
  const auto args = sot::coshell::splitOrbArguments({"bench-server"}, sot::coshell::OrbRole::Server);
  sot::graph::Engine engine;
  sot::script::Interpreter interpreter(engine);
  std::string vector = "[36](";
  for (int i = 0; i < 36; ++i) vector += (i ? "," : "") + std::to_string(0.5 * i);
  interpreter.runText("loadPlugin sot-test-entities\nnew VectorSource state\nset state.value " + vector + ")");
  sot::coshell::TickLoop loop(engine, 20);
  loop.start();
  sot::coshell::CoshellServer server(engine, interpreter,
                                     {.orbArguments = args.orb, .namePath = {}, .wake = [&loop] { loop.wake(); }});
  server.start();
  CORBA::ORB_var orb = sot::coshell::initOrb(args.orb);
  CORBA::Object_var rootObject = orb->resolve_initial_references("RootPOA");
  PortableServer::POA_var root = PortableServer::POA::_narrow(rootObject);
  auto* servant = new sot::bench::EchoServant;
  PortableServer::ObjectId_var id = root->activate_object(servant);
  servant->_remove_ref();
  root->the_POAManager()->activate();
  CORBA::Object_var echoObject = root->id_to_reference(id);
  CORBA::String_var echoIor = orb->object_to_string(echoObject);
  const std::string lines = server.ior() + "\n" + echoIor.in() + "\n";
  if (write(out, lines.data(), lines.size()) != static_cast<ssize_t>(lines.size())) return 1;
  close(out);
  shutdown.wait();
  server.stop();
  loop.stop();
  orb->destroy();
  return 0;
}

// One call of the operation measured; `call` makes it on a given servant.
using Call = void (*)(Command::_ptr_type target);

void callRun(Command::_ptr_type target) {
  static const Command::CharSeq cmd = charSeqOf(kShortCommand);
  target->run(cmd);
}

void callRunAndRead(Command::_ptr_type target) {
  static const Command::CharSeq cmd = charSeqOf(kShortCommand);
  Command::StringStreamer_var output;
  target->runAndRead(cmd, output.out());
  benchmark::DoNotOptimize(output->length());
}

// `get` of the same 36 values through runAndRead: answered from the tick's copy, as readVector.
void callRunAndReadGet(Command::_ptr_type target) {
  static const Command::CharSeq cmd = charSeqOf("get state.out");
  Command::StringStreamer_var output;
  target->runAndRead(cmd, output.out());
  benchmark::DoNotOptimize(output->length());
}

template <const char* kText> void callRunAndReadText(Command::_ptr_type target) {
  static const Command::CharSeq cmd = charSeqOf(kText);
  Command::StringStreamer_var output;
  target->runAndRead(cmd, output.out());
  benchmark::DoNotOptimize(output->length());
}
constexpr char kHelp[] = "help";
constexpr char kPoolList[] = "pool.list";

// A command posted (not waited for) between two calls: the answers kept are stale.
void postACommand(Command::_ptr_type target) {
  static const Command::CharSeq cmd = charSeqOf("");
  target->run(cmd);
}

void callReadVector(Command::_ptr_type target) {
  static const Command::CharSeq name = charSeqOf("state.out");
  Command::DoubleSeq_var value;
  target->readVector(name, value.out());
  if (value->length() != 36) throw std::runtime_error("readVector did not return 36 doubles");
}

double median(std::vector<double>& samples) {
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2), samples.end());
  return samples[samples.size() / 2];
}

// Each iteration makes the call once on each servant, in alternating order, so that both see the
// same machine (it is shared, its load changes from second to second). The medians of the two
// are reported with their ratio; the iteration time is the sum of both calls. `before`, if any,
// is called on each servant before its call, untimed.
void BM_Pair(benchmark::State& state, Call call, Call before) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> coshellTimes, echoTimes;
  bool echoFirst = true;
  for (auto _ : state) {
    Command::_ptr_type first = echoFirst ? echo.in() : coshell.in();
    Command::_ptr_type second = echoFirst ? coshell.in() : echo.in();
    if (before) before(first);
    const auto t0 = Clock::now();
    call(first);
    const auto t1 = Clock::now();
    if (before) before(second);
    const auto t2 = Clock::now();
    call(second);
    const auto t3 = Clock::now();
    const double a = std::chrono::duration<double, std::micro>(t1 - t0).count();
    const double b = std::chrono::duration<double, std::micro>(t3 - t2).count();
    (echoFirst ? echoTimes : coshellTimes).push_back(a);
    (echoFirst ? coshellTimes : echoTimes).push_back(b);
    echoFirst = !echoFirst;
  }
  const double c = median(coshellTimes);
  const double e = median(echoTimes);
  state.counters["coshell_us"] = c;
  state.counters["echo_us"] = e;
  state.counters["ratio"] = c / e;
}

// Prints, after the usual table, the medians of both servants side by side.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.aggregate_name != "median") continue;
      Row& row = rows_[run.run_name.function_name];
      row.coshell = run.counters.at("coshell_us");
      row.echo = run.counters.at("echo_us");
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nmedian round trip, us               coshell      echo    ratio   (goal: ratio <= 1.2)\n");
    for (const auto& [name, row] : rows_) {
      std::printf("%-34s %8.1f  %8.1f  %7.2f\n", name.c_str(), row.coshell, row.echo, row.coshell / row.echo);
    }
  }

 private:
  struct Row {
    double coshell = 0;
    double echo = 0;
  };
  std::map<std::string, Row> rows_;
};

}  // namespace

// The server's loop statistics ("periods N\nmean …\np50 …"), as a map of name to value.
std::map<std::string, double> loopStatistics() {
  Command::StringStreamer_var output;
  coshell->runAndRead(charSeqOf("loop.stats"), output.out());
  std::map<std::string, double> values;
  std::string text(reinterpret_cast<const char*>(output->get_buffer()), output->length());
  std::istringstream lines(text);
  std::string name, value;
  while (lines >> name >> value) {
    try {
      values[name] = std::stod(value);
    } catch (const std::exception&) {
      // "realtime yes": not a number, not a figure.
    }
  }
  return values;
}

void resetLoopStatistics() {
  Command::StringStreamer_var output;
  coshell->runAndRead(charSeqOf("loop.resetStats"), output.out());
}

int main(int argc, char** argv) {
  int pipeFds[2];
  if (pipe(pipeFds) != 0) return 1;
  const pid_t child = fork();
  if (child == 0) {
    close(pipeFds[0]);
    _exit(serve(pipeFds[1]));
  }
  close(pipeFds[1]);
  std::string iors;
  char buffer[4096];
  for (ssize_t n; (n = read(pipeFds[0], buffer, sizeof buffer)) > 0;) iors.append(buffer, static_cast<std::size_t>(n));
  const std::size_t newline = iors.find('\n');
  if (newline == std::string::npos) {
    std::cerr << "bench_coshell: the server process did not start" << std::endl;
    return 1;
  }
  CORBA::ORB_var orb = sot::coshell::initOrb({"bench_coshell"});
  coshell = Command::_narrow(CORBA::Object_var(orb->string_to_object(iors.substr(0, newline).c_str())));
  echo = Command::_narrow(CORBA::Object_var(
      orb->string_to_object(iors.substr(newline + 1, iors.find('\n', newline + 1) - newline - 1).c_str())));

  struct Operation {
    const char* name;
    Call call;
    Call before = nullptr;
  };
  const std::vector<Operation> operations{
      {"run", callRun},
      {"runAndRead", callRunAndRead},
      {"runAndRead_get_36", callRunAndReadGet},
      {"readVector_36", callReadVector},
      {"runAndRead_help_through_loop", callRunAndReadText<kHelp>, postACommand},
      {"runAndRead_help_kept", callRunAndReadText<kHelp>},
      {"runAndRead_pool.list_through_loop", callRunAndReadText<kPoolList>, postACommand},
      {"runAndRead_pool.list_kept", callRunAndReadText<kPoolList>},
  };
  constexpr int kRepetitions = 3;  // of at least 1 s each
  for (const Operation& operation : operations) {
    benchmark::RegisterBenchmark(operation.name, BM_Pair, operation.call, operation.before)
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime()
        ->MinTime(1.0)
        ->Repetitions(kRepetitions)
        ->ReportAggregatesOnly(true);
  }
  benchmark::Initialize(&argc, argv);
  // The idle reference: the loop alone for as long as the benchmarks will take.
  resetLoopStatistics();
  std::this_thread::sleep_for(std::chrono::seconds(kRepetitions * static_cast<int>(operations.size())));
  const std::map<std::string, double> idle = loopStatistics();
  resetLoopStatistics();
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const std::map<std::string, double> loaded = loopStatistics();
  std::printf("\nserver tick period, us   p50      p99      max   periods   (dt 5000)\n");
  for (const auto& [label, figures] : {std::pair{"no calls", idle}, std::pair{"under the calls", loaded}}) {
    std::printf("%-22s %7.0f  %7.0f  %7.0f  %8.0f\n", label, figures.at("p50"), figures.at("p99"), figures.at("max"),
                figures.at("periods"));
  }
  std::printf("p99 under the calls / p99 with no calls: %.3f\n", loaded.at("p99") / idle.at("p99"));
  benchmark::Shutdown();
  coshell = Command::_nil();
  echo = Command::_nil();
  orb->destroy();
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
}
