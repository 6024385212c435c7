// A control loop without a robot: a thread that owns the engine and ticks it every dt, and runs
// posted jobs as soon as wake() says one is there rather than at the next tick.
//
// It adds the entity `loop` to the pool: `loop.stats` prints the measured tick periods,
// `loop.resetStats` starts a new measurement.
#pragma once

#include <sot/graph/engine.hh>

#include <semaphore.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace sot::coshell {

struct TickStatistics {
  std::uint64_t ticks = 0;  // periods measured (one less than the ticks since the reset)
  double meanPeriod = 0;    // seconds
  double p50Period = 0;
  double p99Period = 0;
  double maxPeriod = 0;
  std::uint64_t jobWakeups = 0;  // times the loop woke between ticks to run posted jobs
  bool realtime = false;         // the loop thread runs under SCHED_FIFO
};

class TickLoop {
 public:
  // realtimePriority > 0: the loop thread asks for SCHED_FIFO at that priority (1-99), as a
  // robot's control loop does, and runs with ordinary scheduling when the system refuses.
  explicit TickLoop(graph::Engine& engine, int realtimePriority = 0);
  ~TickLoop();
  TickLoop(const TickLoop&) = delete;
  TickLoop& operator=(const TickLoop&) = delete;

  void start();
  void stop();
  // A job was posted to the engine: run it now. Takes no lock, so that a client thread
  // preempted here cannot hold the loop back.
  void wake();

  // Read them on the graph's thread (inside a job): the loop thread writes them.
  TickStatistics statistics() const;
  void resetStatistics();

 private:
  using Clock = std::chrono::steady_clock;
  void run();
  void recordPeriod(Clock::duration period);

  graph::Engine& engine_;
  int realtimePriority_;
  bool realtime_ = false;
  std::thread thread_;
  sem_t wakeups_;
  std::atomic<bool> stopping_{false};

  // The last kPeriods periods, in nanoseconds, as a ring.
  static constexpr std::size_t kPeriods = 1 << 16;
  std::vector<std::int64_t> periods_;
  std::uint64_t periodCount_ = 0;
  std::uint64_t jobWakeups_ = 0;
  Clock::time_point lastTick_{};
  bool hasLastTick_ = false;
};

std::string formatStatistics(const TickStatistics& stats);

}  // namespace sot::coshell
