#include <sot/graph/entity.hh>
#include <sot/graph/pool.hh>
#include <sot/graph/tick_profile.hh>

#include <algorithm>
#include <chrono>
#include <cstdio>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace sot::graph {
namespace {

std::int64_t steadyNanoseconds() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The p-th percentile of the kept samples (0 if none).
std::uint64_t percentile(const EntityTiming& timing, double p) {
  if (timing.kept == 0) return 0;
  std::vector<std::uint32_t> sorted(timing.cycles.begin(), timing.cycles.begin() + timing.kept);
  const auto k = static_cast<std::size_t>(p / 100.0 * static_cast<double>(sorted.size() - 1) + 0.5);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
  return sorted[k];
}

void record(EntityTiming& timing, std::uint64_t cycles) {
  const auto sample = static_cast<std::uint32_t>(std::min<std::uint64_t>(cycles, UINT32_MAX));
  timing.cycles[static_cast<std::size_t>(timing.next)] = sample;
  timing.next = (timing.next + 1) % EntityTiming::kWindow;
  timing.kept = std::min(timing.kept + 1, EntityTiming::kWindow);
  timing.totalCycles += cycles;
  timing.maxCycles = std::max(timing.maxCycles, cycles);
  ++timing.ticks;
}

}  // namespace

TickProfile::TickProfile() = default;
TickProfile::~TickProfile() = default;

std::uint64_t TickProfile::now() {
#if defined(__x86_64__) || defined(__i386__)
  return __rdtsc();
#else
  return static_cast<std::uint64_t>(steadyNanoseconds());
#endif
}

double TickProfile::cyclesPerMicrosecond() const {
  const double nanoseconds = static_cast<double>(steadyNanoseconds() - startNanoseconds_);
  if (nanoseconds <= 0) return 1e3;
  return static_cast<double>(now() - startCycles_) / nanoseconds * 1e3;
}

void TickProfile::start(const Pool& pool) {
  if (on_) return;
  const std::vector<Entity*> entities = pool.entities();
  for (Entity* entity : entities) track(*entity, entities.size());
  startCycles_ = now();
  startNanoseconds_ = steadyNanoseconds();
  on_ = true;
}

void TickProfile::stop() { on_ = false; }

void TickProfile::reset(const Pool& pool) {
  for (Entity* entity : pool.entities()) {
    if (entity->timing_) *entity->timing_ = EntityTiming{};
  }
  tick_ = EntityTiming{};
}

void TickProfile::track(Entity& entity, std::size_t entityCount) {
  if (!entity.timing_) entity.timing_ = std::make_unique<EntityTiming>();
  if (touched_.capacity() < entityCount + 16) touched_.reserve(2 * entityCount + 64);
}

void TickProfile::beginTick() {
  depth_ = 0;
  untimedDepth_ = 0;
  touched_.clear();
  tickStart_ = mark_ = now();
}

void TickProfile::endTick() {
  const std::uint64_t end = now();
  for (Entity* entity : touched_) {
    EntityTiming& timing = *entity->timing_;
    record(timing, timing.thisTick);
    timing.thisTick = 0;
    timing.touched = false;
  }
  record(tick_, end - tickStart_);
  ++tick_.calls;
}

void TickProfile::charge(const Entity* entity, std::uint64_t at) {
  if (entity && entity->timing_) entity->timing_->thisTick += at - mark_;
  mark_ = at;
}

void TickProfile::enter(Entity& entity) {
  if (depth_ == static_cast<int>(stack_.size())) {  // deeper than computations go: not timed
    ++untimedDepth_;
    return;
  }
  if (EntityTiming* timing = entity.timing_.get()) {
    ++timing->calls;
    if (!timing->touched) {
      timing->touched = true;
      if (touched_.size() < touched_.capacity()) touched_.push_back(&entity);
    }
  }
  Entity* running = depth_ > 0 ? stack_[static_cast<std::size_t>(depth_ - 1)] : nullptr;
  // The same entity going on: its time runs on, no clock read.
  if (running != &entity) charge(running, now());
  stack_[static_cast<std::size_t>(depth_++)] = &entity;
}

void TickProfile::leave() {
  if (untimedDepth_ > 0) {
    --untimedDepth_;
    return;
  }
  if (depth_ == 0) return;
  Entity* leaving = stack_[static_cast<std::size_t>(--depth_)];
  if (depth_ == 0 || stack_[static_cast<std::size_t>(depth_ - 1)] != leaving) charge(leaving, now());
}

double TickProfile::lastMicroseconds(const Entity& entity) const {
  const EntityTiming* timing = entity.timing_.get();
  if (!timing || timing->kept == 0) return 0;
  const int last = (timing->next + EntityTiming::kWindow - 1) % EntityTiming::kWindow;
  return timing->cycles[static_cast<std::size_t>(last)] / cyclesPerMicrosecond();
}

std::string TickProfile::table(const Pool& pool) const {
  if (tick_.ticks == 0) {
    return on_ ? "no tick profiled yet\n" : "profiling is off: 'engine.profile on' starts it\n";
  }
  const double rate = cyclesPerMicrosecond();
  struct Row {
    const Entity* entity;
    const EntityTiming* timing;
  };
  std::vector<Row> rows;
  for (const Entity* entity : pool.entities()) {
    if (entity->timing_ && entity->timing_->ticks > 0) rows.push_back({entity, entity->timing_.get()});
  }
  std::sort(rows.begin(), rows.end(),
            [](const Row& a, const Row& b) { return a.timing->totalCycles > b.timing->totalCycles; });
  const auto us = [rate](std::uint64_t cycles) { return static_cast<double>(cycles) / rate; };
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line, "%-24s %-22s %10s %9s %9s %9s %7s\n", "entity", "class", "calls/tick", "p50 us",
                "p99 us", "max us", "share");
  text += line;
  const auto ticks = static_cast<double>(tick_.ticks);
  for (const Row& row : rows) {
    std::snprintf(line, sizeof line, "%-24.24s %-22.22s %10.1f %9.2f %9.2f %9.2f %6.1f%%\n", row.entity->name().c_str(),
                  row.entity->className().c_str(), static_cast<double>(row.timing->calls) / ticks,
                  us(percentile(*row.timing, 50)), us(percentile(*row.timing, 99)), us(row.timing->maxCycles),
                  100.0 * static_cast<double>(row.timing->totalCycles) / static_cast<double>(tick_.totalCycles));
    text += line;
  }
  std::snprintf(line, sizeof line, "%-24s %-22s %10.0f %9.2f %9.2f %9.2f %6.1f%%\n", "(tick)", "", ticks,
                us(percentile(tick_, 50)), us(percentile(tick_, 99)), us(tick_.maxCycles), 100.0);
  text += line;
  return text + "over the last " + std::to_string(tick_.kept) + " ticks (p50, p99); max, calls and share since " +
         "'engine.profile reset'\n";
}

}  // namespace sot::graph
