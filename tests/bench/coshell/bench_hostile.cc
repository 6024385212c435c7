// Hostile clients and the control loop, in figures (issue 13).
//
// 1. Each hostile command of tests/integration/coshell/hostile_client_test.cc, sent over CORBA to
//    a coshell whose engine ticks every 5 ms in a TickLoop, as sot-server runs them: the loop's
//    longest period and p99 over the command and the 300 ms after it, beside the same loop's
//    figures over a window of the same length with no command. The two windows alternate in
//    order (hostile first, then idle first), so that neither always follows the other.
// 2. Queued-job throughput: 16 threads posting `set` jobs to Engine::post of an in-process engine
//    ticking every 5 ms, with the job budget at its default 1000 us beside 1 s (no budget), in
//    alternating windows; with the loop's longest period in each (what the budget buys) and the
//    longest queue seen.
//
// The coshell lives in a child process: within one process the ORB would shortcut the calls.
// Figures are medians over the pairs of windows (the worst window and the longest queue: the
// largest); nothing is asserted on timing.
#include <sot/coshell/coshell_server.hh>
#include <sot/coshell/orb.hh>
#include <sot/coshell/orb_arguments.hh>
#include <sot/coshell/shutdown_signals.hh>
#include <sot/coshell/tick_loop.hh>
#include <sot/graph/access_policy.hh>

#include "SOT_Server_Command.hh"

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using Command = CorbaServer::SOT_Server_Command;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// As sot-server's loop: SCHED_FIFO 20 when the system allows it.
constexpr int kRealtimePriority = 20;
// What hostile_client_test waits after each command: some 60 periods, counted too.
constexpr auto kAfterCommand = 300ms;
constexpr int kFloodClients = 8;
constexpr auto kFloodDuration = 1s;
constexpr int kPosters = 16;
constexpr auto kThroughputWindow = 500ms;
constexpr std::chrono::microseconds kDefaultBudget{1000};
constexpr std::chrono::microseconds kNoBudget{1000000};

Command::_var_type coshell;

Command::CharSeq charSeqOf(const std::string& text) {
  Command::CharSeq seq(static_cast<CORBA::ULong>(text.size()));
  seq.length(static_cast<CORBA::ULong>(text.size()));
  std::copy(text.begin(), text.end(), seq.get_buffer());
  return seq;
}

std::string runAndRead(const std::string& command) {
  Command::StringStreamer_var output;
  coshell->runAndRead(charSeqOf(command), output.out());
  return std::string(reinterpret_cast<const char*>(output->get_buffer()), output->length());
}

double median(std::vector<double> samples) {
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2), samples.end());
  return samples[samples.size() / 2];
}

double largest(const std::vector<double>& samples) { return *std::max_element(samples.begin(), samples.end()); }

// The child: the coshell over an engine ticking every 5 ms, its clients allowed to read and
// write `folder`, until SIGTERM. Writes its IOR on a line to `out`.
int serve(int out, const std::filesystem::path& folder) {
  sot::coshell::ShutdownSignals shutdown;
  // One line per refused `run` during the flood: kept out of the figures, in the folder's log.
  const int log = open((folder / "server.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (log < 0 || dup2(log, STDERR_FILENO) < 0) return 1;
  const auto args = sot::coshell::splitOrbArguments({"bench-hostile-server"}, sot::coshell::OrbRole::Server);
  sot::graph::Engine engine;
  sot::script::Interpreter interpreter(engine);
  std::string setup = "loadPlugin sot-test-entities\n";
  for (int c = 0; c < kFloodClients; ++c) setup += "new AllTypes flood" + std::to_string(c) + "\n";
  interpreter.runText(setup);
  sot::graph::AccessPolicy policy = sot::graph::AccessPolicy::clientDefaults(std::filesystem::current_path());
  policy.allowRead(folder);
  policy.allowWrite(folder);
  engine.setAccessPolicy(std::move(policy));
  sot::coshell::TickLoop loop(engine, kRealtimePriority);
  loop.start();
  sot::coshell::CoshellServer server(
      engine, interpreter,
      {.orbArguments = args.orb, .namePath = {}, .observerNamePath = {}, .wake = [&loop] { loop.wake(); }});
  server.start();
  const std::string line = server.ior() + "\n";
  if (write(out, line.data(), line.size()) != static_cast<ssize_t>(line.size())) return 1;
  close(out);
  shutdown.wait();
  loop.stop();
  server.stop();
  sot::coshell::initOrb(args.orb)->destroy();
  return 0;
}

struct LoopFigures {
  double maxUs = 0;
  double p99Us = 0;
};

// The figures of `loop.stats` ("periods N\nmean …\np99 …\nmax …").
LoopFigures loopFigures(const std::string& stats) {
  LoopFigures figures;
  std::istringstream lines(stats);
  for (std::string name, value; lines >> name >> value;) {
    if (name == "max") figures.maxUs = std::stod(value);
    if (name == "p99") figures.p99Us = std::stod(value);
  }
  return figures;
}

struct Window {
  LoopFigures loop;
  Clock::duration length{};
};

// Resets the loop's statistics, runs `during`, then reads them after `after` more.
Window measureWindow(const std::function<void()>& during, Clock::duration after) {
  runAndRead("loop.resetStats");
  const auto started = Clock::now();
  during();
  std::this_thread::sleep_for(after);
  const LoopFigures figures = loopFigures(runAndRead("loop.stats"));
  return {figures, Clock::now() - started};
}

// What a hostile command met: `refused` false means the figures are not those of a refusal.
struct Outcome {
  bool refused = false;
  std::string detail;
  std::map<std::string, double> counters;
};

Outcome expectRefusal(const std::string& command) {
  try {
    runAndRead(command);
  } catch (const CorbaServer::CommandFailed& failed) {
    return {true, std::string(failed.message.in()).substr(0, 200), {}};
  }
  return {false, "the command was accepted", {}};
}

// 8 clients send `run` with scripts of 200 lines, as hostile_client_test does, for a second: past
// the queue's bound, as the loop applies 1 ms of jobs a tick. Then waits until it has drained.
Outcome flood() {
  std::atomic<int> accepted{0}, refused{0}, failed{0};
  std::vector<std::thread> clients;
  const auto until = Clock::now() + kFloodDuration;
  for (int c = 0; c < kFloodClients; ++c) {
    clients.emplace_back([&, c] {
      for (int i = 1; Clock::now() < until; ++i) {
        std::string script;
        for (int line = 0; line < 200; ++line) {
          script += "set flood" + std::to_string(c) + ".intIn " + std::to_string(i) + "\n";
        }
        try {
          coshell->run(charSeqOf(script));
          ++accepted;
        } catch (const CORBA::IMP_LIMIT&) {
          ++refused;  // the coshell's refusal of a `run`
        } catch (const CORBA::SystemException&) {
          ++failed;
        }
      }
    });
  }
  for (std::thread& client : clients) client.join();
  Outcome outcome{refused > 0 && failed == 0,
                  std::to_string(refused) + " refused, " + std::to_string(failed) + " failed otherwise",
                  {{"accepted", static_cast<double>(accepted)}, {"refused", static_cast<double>(refused)}}};
  for (const auto deadline = Clock::now() + 60s;;) {
    try {
      runAndRead("engine.time");
      return outcome;
    } catch (const CorbaServer::CommandFailed& busy) {
      if (Clock::now() > deadline) return {false, "the queue never drained: " + std::string(busy.message.in()), {}};
      std::this_thread::sleep_for(10ms);
    }
  }
}

struct HostileCase {
  const char* name;
  std::function<Outcome()> send;
  int pairs;  // of windows: each pair of the flood takes seconds
};

// Pairs of windows: the hostile command, and as long with no command, their order alternating.
void BM_Hostile(benchmark::State& state, const HostileCase& hostile) {
  std::vector<double> maxUs, p99Us, idleMaxUs, idleP99Us;
  std::map<std::string, std::vector<double>> outcomeCounters;
  Clock::duration lastLength = kAfterCommand;
  bool idleFirst = false;
  const auto idleWindow = [&](Clock::duration length) {
    const Window idle = measureWindow([] {}, length);
    idleMaxUs.push_back(idle.loop.maxUs);
    idleP99Us.push_back(idle.loop.p99Us);
  };
  for (auto _ : state) {
    if (idleFirst) idleWindow(lastLength);
    Outcome outcome;
    const Window window = measureWindow([&] { outcome = hostile.send(); }, kAfterCommand);
    if (!outcome.refused) {
      state.SkipWithError((std::string(hostile.name) + ": " + outcome.detail).c_str());
      break;
    }
    maxUs.push_back(window.loop.maxUs);
    p99Us.push_back(window.loop.p99Us);
    for (const auto& [name, value] : outcome.counters) outcomeCounters[name].push_back(value);
    if (!idleFirst) idleWindow(window.length);
    lastLength = window.length;
    idleFirst = !idleFirst;
  }
  if (maxUs.empty() || idleMaxUs.size() != maxUs.size()) return;
  state.counters["max_us"] = median(maxUs);
  state.counters["idle_max_us"] = median(idleMaxUs);
  state.counters["max_ratio"] = median(maxUs) / median(idleMaxUs);
  state.counters["p99_us"] = median(p99Us);
  state.counters["idle_p99_us"] = median(idleP99Us);
  state.counters["p99_ratio"] = median(p99Us) / median(idleP99Us);
  state.counters["worst_max_us"] = largest(maxUs);
  state.counters["worst_idle_max_us"] = largest(idleMaxUs);
  state.counters["window_ms"] = std::chrono::duration<double, std::milli>(lastLength).count();
  for (const auto& [name, values] : outcomeCounters) state.counters[name] = median(values);
}

// How the jobs reach the engine: as CommandServant::run posts (the loop not woken, nobody
// waiting; told busy, the poster tries again 1 ms later), or as runAndRead does (the loop woken,
// the poster waiting for the result).
enum class PostingStyle { Run, RunAndRead };

struct ThroughputWindow {
  double appliedPerSecond = 0;
  LoopFigures loop;
  double longestQueue = 0;
};

// An engine of its own, ticking every 5 ms, with a VectorSource for each poster.
class ThroughputRig {
 public:
  ThroughputRig() : interpreter_(engine_), loop_(engine_, kRealtimePriority) {
    std::string setup = "loadPlugin sot-test-entities\n";
    for (int p = 0; p < kPosters; ++p) setup += "new VectorSource poster" + std::to_string(p) + "\n";
    interpreter_.runText(setup);
    loop_.start();
  }

  ThroughputWindow measure(PostingStyle style, std::chrono::microseconds budget) {
    engine_.setJobBudget(budget);
    onGraph([this] { loop_.resetStatistics(); });
    std::atomic<bool> stopping{false};
    std::atomic<std::uint64_t> applied{0};
    std::vector<std::thread> posters;
    const auto started = Clock::now();
    for (int p = 0; p < kPosters; ++p) {
      posters.emplace_back([&, p] {
        const std::string prefix = "set poster" + std::to_string(p) + ".value [2](";
        for (std::uint64_t i = 1; !stopping.load(std::memory_order_relaxed); ++i) {
          std::string command = prefix + std::to_string(i) + ",0)";
          const std::size_t bytes = command.size();
          sot::graph::Engine::Job job = [this, &applied, command = std::move(command)] {
            interpreter_.runText(command);
            applied.fetch_add(1, std::memory_order_relaxed);
            return std::string();
          };
          if (style == PostingStyle::RunAndRead) {
            std::future<std::string> result = engine_.post(std::move(job), bytes);
            loop_.wake();
            result.get();
            continue;
          }
          try {
            engine_.post(std::move(job), bytes);
          } catch (const sot::graph::GraphError&) {
            std::this_thread::sleep_for(1ms);
          }
        }
      });
    }
    // The queue's length, sampled: Engine::kMaxQueuedJobs is the bound it should keep.
    std::size_t longestQueue = 0;
    while (Clock::now() - started < kThroughputWindow) {
      longestQueue = std::max(longestQueue, engine_.queuedJobs());
      std::this_thread::sleep_for(1ms);
    }
    const std::uint64_t appliedInWindow = applied.load();
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    stopping = true;
    for (std::thread& poster : posters) poster.join();
    // Queued behind the jobs left, so it returns once all of them have been applied.
    sot::coshell::TickStatistics stats;
    onGraph([&] { stats = loop_.statistics(); });
    return {static_cast<double>(appliedInWindow) / seconds,
            {stats.maxPeriod * 1e6, stats.p99Period * 1e6},
            static_cast<double>(longestQueue)};
  }

 private:
  // Told busy (the posters' jobs fill the queue), tries again until the job is taken.
  void onGraph(const std::function<void()>& action) {
    while (true) {
      try {
        std::future<std::string> done = engine_.post([&action] {
          action();
          return std::string();
        });
        loop_.wake();
        done.get();
        return;
      } catch (const sot::graph::GraphError&) {
        std::this_thread::sleep_for(10ms);
      }
    }
  }

  sot::graph::Engine engine_;
  sot::script::Interpreter interpreter_;
  sot::coshell::TickLoop loop_;
};

void BM_Throughput(benchmark::State& state, PostingStyle style) {
  ThroughputRig rig;
  std::vector<double> budgetPerSecond, unboundedPerSecond, budgetMaxUs, unboundedMaxUs, budgetQueue, unboundedQueue;
  bool budgetFirst = true;
  for (auto _ : state) {
    for (const bool withBudget : {budgetFirst, !budgetFirst}) {
      const ThroughputWindow window = rig.measure(style, withBudget ? kDefaultBudget : kNoBudget);
      (withBudget ? budgetPerSecond : unboundedPerSecond).push_back(window.appliedPerSecond);
      (withBudget ? budgetMaxUs : unboundedMaxUs).push_back(window.loop.maxUs);
      (withBudget ? budgetQueue : unboundedQueue).push_back(window.longestQueue);
    }
    budgetFirst = !budgetFirst;
  }
  state.counters["budget_per_s"] = median(budgetPerSecond);
  state.counters["unbounded_per_s"] = median(unboundedPerSecond);
  state.counters["ratio"] = median(budgetPerSecond) / median(unboundedPerSecond);
  state.counters["budget_max_us"] = median(budgetMaxUs);
  state.counters["unbounded_max_us"] = median(unboundedMaxUs);
  state.counters["budget_queue_max"] = largest(budgetQueue);
  state.counters["unbounded_queue_max"] = largest(unboundedQueue);
}

void printFigure(const std::string& what, double value, const char* unit, const char* reference,
                 double referenceValue) {
  std::printf("FIGURE: %s: %.0f %s (reference: %s %.0f %s, ratio %.2f)\n", what.c_str(), value, unit, reference,
              referenceValue, unit, value / referenceValue);
}

// After the usual table, the FIGURE lines of each benchmark, from its counters (the median
// aggregate when repetitions are asked for).
class FigureReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred || (!run.aggregate_name.empty() && run.aggregate_name != "median")) continue;
      const std::string name = run.run_name.function_name;
      auto found =
          std::find_if(figures_.begin(), figures_.end(), [&](const auto& entry) { return entry.first == name; });
      if (found == figures_.end()) found = figures_.insert(figures_.end(), {name, {}});
      found->second.clear();
      for (const auto& [counterName, counter] : run.counters) found->second[counterName] = counter.value;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\n");
    for (const auto& [name, c] : figures_) {
      if (c.contains("idle_max_us")) {
        printFigure(name + " longest period", c.at("max_us"), "us", "idle", c.at("idle_max_us"));
        std::printf("  worst window %.0f us (idle %.0f us)", c.at("worst_max_us"), c.at("worst_idle_max_us"));
        if (c.contains("refused"))
          std::printf("; %.0f run refused as busy, %.0f accepted", c.at("refused"), c.at("accepted"));
        std::printf("\n");
        printFigure(name + " p99 period", c.at("p99_us"), "us", "idle", c.at("idle_p99_us"));
      } else if (c.contains("budget_per_s")) {
        printFigure(name + " applied, budget 1000 us", c.at("budget_per_s"), "commands/s", "budget 1 s",
                    c.at("unbounded_per_s"));
        printFigure(name + " longest period, budget 1000 us", c.at("budget_max_us"), "us", "budget 1 s",
                    c.at("unbounded_max_us"));
        printFigure(name + " longest queue, budget 1000 us", c.at("budget_queue_max"), "jobs", "budget 1 s",
                    c.at("unbounded_queue_max"));
      }
    }
    std::printf("(the queue's bound: %zu jobs)\n", sot::graph::Engine::kMaxQueuedJobs);
  }

 private:
  // In the order the benchmarks ran.
  std::vector<std::pair<std::string, std::map<std::string, double>>> figures_;
};

// The files the commands use: a chain of includes that doubles at each of its 30 levels (2^30
// lines if nothing stopped it), and a FIFO nobody reads.
void prepareFolder(const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  for (int level = 0; level < 30; ++level) {
    std::ofstream(folder / ("level" + std::to_string(level) + ".sot"))
        << "run level" << level + 1 << ".sot\nrun level" << level + 1 << ".sot\n";
  }
  std::ofstream(folder / "level30.sot") << "engine.time\n";
  mkfifo((folder / "graph.fifo").c_str(), 0600);
}

std::vector<HostileCase> hostileCases(const std::filesystem::path& folder) {
  std::string lines;
  for (int i = 0; i < 20001; ++i) lines += "engine.time\n";
  return {
      {"include_chain_2^30", [folder] { return expectRefusal("run " + (folder / "level0.sot").string()); }, 5},
      {"20001_lines", [lines] { return expectRefusal(lines); }, 5},
      {"unknown_name_200KB", [] { return expectRefusal(std::string(200000, 'x') + ".out"); }, 5},
      {"writegraph_fifo", [folder] { return expectRefusal("pool.writegraph " + (folder / "graph.fifo").string()); }, 5},
      {"engine.dt_0.05", [] { return expectRefusal("engine.dt 0.05"); }, 5},
      {"destroy_engine", [] { return expectRefusal("destroy engine"); }, 5},
      {"run_flood_8_clients", flood, 3},
  };
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("sot-bench-hostile-" + std::to_string(getpid()));
  prepareFolder(folder);
  int pipeFds[2];
  if (pipe(pipeFds) != 0) return 1;
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child == 0) {
    // Ends with this process, however it ends: it holds our standard output open.
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) _exit(1);
    close(pipeFds[0]);
    _exit(serve(pipeFds[1], folder));
  }
  close(pipeFds[1]);
  std::string ior;
  char buffer[4096];
  for (ssize_t n; (n = read(pipeFds[0], buffer, sizeof buffer)) > 0;) ior.append(buffer, static_cast<std::size_t>(n));
  if (ior.find('\n') == std::string::npos) {
    std::cerr << "bench_hostile: the server process did not start (see " << (folder / "server.log").string() << ")"
              << std::endl;
    return 1;
  }
  // omniORB opens at most 5 connections to a server by default: the 8 flooding clients each get
  // their own, as 8 client processes would.
  CORBA::ORB_var orb = sot::coshell::initOrb({"bench_hostile", "-ORBmaxGIOPConnectionPerServer", "16"});
  coshell = Command::_narrow(CORBA::Object_var(orb->string_to_object(ior.substr(0, ior.find('\n')).c_str())));

  const std::vector<HostileCase> cases = hostileCases(folder);
  for (const HostileCase& hostile : cases) {
    benchmark::RegisterBenchmark((std::string("hostile/") + hostile.name).c_str(), BM_Hostile, hostile)
        ->Iterations(hostile.pairs)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (const auto& [name, style] :
       {std::pair{"throughput/run", PostingStyle::Run}, std::pair{"throughput/runAndRead", PostingStyle::RunAndRead}}) {
    benchmark::RegisterBenchmark(name, BM_Throughput, style)
        ->Iterations(5)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  const std::string stats = runAndRead("loop.stats");
  std::printf("server loop, SCHED_FIFO %d asked: %s", kRealtimePriority, stats.substr(stats.find("realtime")).c_str());
  FigureReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  coshell = Command::_nil();
  orb->destroy();
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  std::filesystem::remove_all(folder);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
}
