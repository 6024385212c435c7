// TickProfile: how long each entity takes in a tick (`engine.profile on`, then `engine.profile`).
//
// Time is charged to the entity whose code runs: its onTick, and the computations of its
// signals, minus the computations of other entities' signals they pull (self time). A tick's
// time is the sum over its entities. Read with the processor's time-stamp counter (a few
// nanoseconds), converted to microseconds with the rate measured since profiling began.
//
// Nothing is allocated in a tick: the timings are made when profiling starts (or an entity is
// added while it runs), between ticks. Graph thread only.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sot::graph {

class Entity;
class Pool;

// One entity's times: its self time in each of the last kWindow ticks it ran in.
struct EntityTiming {
  static constexpr int kWindow = 1000;
  std::array<std::uint32_t, kWindow> cycles{};  // a ring, `kept` of them valid
  int next = 0;
  int kept = 0;
  std::uint64_t thisTick = 0;  // cycles so far in the running tick
  bool touched = false;        // ran in the running tick
  std::uint64_t calls = 0;     // onTick calls and computations since reset
  std::uint64_t totalCycles = 0;
  std::uint64_t ticks = 0;  // ticks it ran in since reset
  std::uint64_t maxCycles = 0;
};

class TickProfile {
 public:
  TickProfile();
  ~TickProfile();

  bool on() const { return on_; }
  // Between ticks: gives every entity its timing (allocates), then times each tick.
  void start(const Pool& pool);
  void stop();
  // Forgets what was measured (profiling stays on or off).
  void reset(const Pool& pool);
  // An entity added while profiling runs.
  void track(Entity& entity, std::size_t entityCount);

  // Around a tick and, inside it, around each entity's code.
  void beginTick();
  void endTick();
  void enter(Entity& entity);
  void leave();

  // The table of `engine.profile`, the costliest entity first.
  std::string table(const Pool& pool) const;
  // `entity`'s self time in the last tick it ran in, in microseconds (0 if none).
  double lastMicroseconds(const Entity& entity) const;

 private:
  static std::uint64_t now();
  double cyclesPerMicrosecond() const;
  // Adds the time since the last mark to `entity` (if any) and marks `at`.
  void charge(const Entity* entity, std::uint64_t at);

  bool on_ = false;
  std::array<Entity*, 520> stack_{};  // the entities whose code runs, innermost last
  int depth_ = 0;
  int untimedDepth_ = 0;
  std::uint64_t mark_ = 0;  // when the innermost entity's time last started
  std::vector<Entity*> touched_;
  EntityTiming tick_;  // the whole tick, as a row of its own
  std::uint64_t tickStart_ = 0;
  std::uint64_t startCycles_ = 0;
  std::int64_t startNanoseconds_ = 0;
};

}  // namespace sot::graph
