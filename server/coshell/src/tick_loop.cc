#include <sot/coshell/tick_loop.hh>
#include <sot/graph/value_text.hh>

#include <algorithm>
#include <cmath>
#include <memory>
#include <pthread.h>
#include <sched.h>

namespace sot::coshell {
namespace {

class LoopEntity final : public graph::Entity {
 public:
  explicit LoopEntity(TickLoop& loop) : graph::Entity("loop") {
    addCommand(
        "stats", {}, "print the tick periods measured since the last reset (microseconds)",
        [&loop](const graph::CommandArgs&) { return formatStatistics(loop.statistics()); }, graph::Effect::Reads);
    addCommand("resetStats", {}, "start a new measurement of the tick periods", [&loop](const graph::CommandArgs&) {
      loop.resetStatistics();
      return std::string();
    });
  }
};

}  // namespace

std::string formatStatistics(const TickStatistics& s) {
  auto us = [](double seconds) { return graph::formatNumber(std::round(seconds * 1e7) / 10); };
  return "periods " + std::to_string(s.ticks) + "\nmean " + us(s.meanPeriod) + "\np50 " + us(s.p50Period) + "\np99 " +
         us(s.p99Period) + "\nmax " + us(s.maxPeriod) + "\njobWakeups " + std::to_string(s.jobWakeups) + "\nrealtime " +
         (s.realtime ? "yes" : "no") + "\n";
}

TickLoop::TickLoop(graph::Engine& engine, int realtimePriority)
    : engine_(engine), realtimePriority_(realtimePriority), periods_(kPeriods, 0) {
  sem_init(&wakeups_, 0, 0);
  engine_.execute([this] {
    engine_.pool().add(std::make_unique<LoopEntity>(*this), "TickLoop");
    return std::string();
  });
}

TickLoop::~TickLoop() {
  stop();
  engine_.execute([this] {
    if (engine_.pool().find("loop")) engine_.pool().destroy("loop");
    return std::string();
  });
  sem_destroy(&wakeups_);
}

void TickLoop::start() {
  if (thread_.joinable()) return;
  stopping_ = false;
  // Taken here so that jobs posted right after start() already wait for the loop.
  auto ownership = std::make_unique<graph::Engine::LoopOwnership>(engine_);
  thread_ = std::thread([this, ownership = std::move(ownership)]() mutable {
    run();
    ownership.reset();
  });
}

void TickLoop::stop() {
  if (!thread_.joinable()) return;
  stopping_ = true;
  sem_post(&wakeups_);
  thread_.join();
}

void TickLoop::wake() { sem_post(&wakeups_); }

void TickLoop::run() {
  if (realtimePriority_ > 0) {
    sched_param param{};
    param.sched_priority = std::min(realtimePriority_, sched_get_priority_max(SCHED_FIFO));
    realtime_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
  }
  Clock::time_point next = Clock::now();
  while (true) {
    const auto sinceEpoch = std::chrono::duration_cast<std::chrono::nanoseconds>(next.time_since_epoch());
    const timespec deadline{static_cast<time_t>(sinceEpoch.count() / 1000000000),
                            static_cast<long>(sinceEpoch.count() % 1000000000)};
    const bool woken = sem_clockwait(&wakeups_, CLOCK_MONOTONIC, &deadline) == 0;
    if (stopping_) return;
    const Clock::time_point now = Clock::now();
    if (now < next) {
      if (woken) {
        // One pass runs every job queued so far, whatever the number of wake-ups they sent.
        while (sem_trywait(&wakeups_) == 0) {
        }
        ++jobWakeups_;
        engine_.runPending();
      }
      continue;
    }
    if (hasLastTick_) recordPeriod(now - lastTick_);
    lastTick_ = now;
    hasLastTick_ = true;
    engine_.tick();
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(engine_.dt()));
    next += period;
    // After a stall longer than a period, keep the rhythm from now instead of catching up.
    if (next <= Clock::now()) next = Clock::now() + period;
  }
}

void TickLoop::recordPeriod(Clock::duration period) {
  periods_[periodCount_ % kPeriods] = std::chrono::duration_cast<std::chrono::nanoseconds>(period).count();
  ++periodCount_;
}

TickStatistics TickLoop::statistics() const {
  TickStatistics s;
  s.ticks = periodCount_;
  s.jobWakeups = jobWakeups_;
  s.realtime = realtime_;
  const std::size_t n = std::min<std::uint64_t>(periodCount_, kPeriods);
  if (n == 0) return s;
  std::vector<std::int64_t> sorted(periods_.begin(), periods_.begin() + static_cast<std::ptrdiff_t>(n));
  std::sort(sorted.begin(), sorted.end());
  double sum = 0;
  for (std::int64_t p : sorted) sum += static_cast<double>(p);
  auto at = [&](double q) {
    return static_cast<double>(sorted[std::min(n - 1, static_cast<std::size_t>(q * static_cast<double>(n)))]) * 1e-9;
  };
  s.meanPeriod = sum / static_cast<double>(n) * 1e-9;
  s.p50Period = at(0.5);
  s.p99Period = at(0.99);
  s.maxPeriod = static_cast<double>(sorted.back()) * 1e-9;
  return s;
}

void TickLoop::resetStatistics() {
  periodCount_ = 0;
  jobWakeups_ = 0;
  hasLastTick_ = false;
}

}  // namespace sot::coshell
