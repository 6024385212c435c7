#include <sot/graph/engine.hh>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <thread>
#include <vector>

namespace sot {
namespace {

// Records the jobs applied, and whether any ran during a tick.
class Recorder final : public graph::Entity {
 public:
  explicit Recorder(const std::string& name) : graph::Entity(name) {}
  int tickPriority() const override { return 0; }
  void onTick(graph::Time) override {
    inTick = true;
    ++ticks;
    inTick = false;
  }
  std::atomic<bool> inTick{false};
  int ticks = 0;
};

TEST(EngineTest, TickAdvancesTimeAndTicksEntitiesInPriorityOrder) {
  graph::Engine engine;
  auto& r = static_cast<Recorder&>(engine.pool().add(std::make_unique<Recorder>("r"), "Recorder"));
  EXPECT_EQ(engine.time(), 0);
  for (int i = 0; i < 10; ++i) engine.tick();
  EXPECT_EQ(engine.time(), 10);
  EXPECT_EQ(r.ticks, 10);
  engine.pool().destroy("r");
  engine.tick();
  EXPECT_EQ(engine.time(), 11);
}

TEST(EngineTest, PostRunsAtOnceWhenNoLoopOwnsTheEngine) {
  graph::Engine engine;
  EXPECT_EQ(engine.execute([] { return std::string("done"); }), "done");
  auto failing = engine.post([]() -> std::string { throw graph::GraphError("broken"); });
  EXPECT_THROW(failing.get(), graph::GraphError);
}

TEST(EngineTest, ThreadsPostingWhileTheLoopTicksLoseNothingAndKeepTheirOrder) {
  graph::Engine engine;
  auto& recorder = static_cast<Recorder&>(engine.pool().add(std::make_unique<Recorder>("r"), "Recorder"));
  constexpr int kThreads = 8;
  constexpr int kPerThread = 500;
  std::vector<std::vector<int>> applied(kThreads);
  std::atomic<bool> duringTick{false};
  std::atomic<bool> stop{false};
  std::atomic<int> ready{0};

  std::thread loop([&] {
    graph::Engine::LoopOwnership owner(engine);
    ready = 1;
    while (!stop) {
      engine.tick();
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  while (!ready) std::this_thread::yield();

  std::vector<std::thread> clients;
  for (int c = 0; c < kThreads; ++c) {
    clients.emplace_back([&, c] {
      std::vector<std::future<std::string>> pending;
      for (int i = 0; i < kPerThread; ++i) {
        pending.push_back(engine.post([&, c, i] {
          if (recorder.inTick) duringTick = true;
          applied[c].push_back(i);
          return std::to_string(i);
        }));
        if (i % 50 == 0) pending.back().wait();
      }
      for (int i = 0; i < kPerThread; ++i) EXPECT_EQ(pending[i].get(), std::to_string(i));
    });
  }
  for (auto& t : clients) t.join();
  stop = true;
  loop.join();

  EXPECT_FALSE(duringTick) << "a command was applied in the middle of a tick";
  for (int c = 0; c < kThreads; ++c) {
    ASSERT_EQ(applied[c].size(), static_cast<std::size_t>(kPerThread));
    for (int i = 0; i < kPerThread; ++i) EXPECT_EQ(applied[c][i], i);
  }
  EXPECT_GT(recorder.ticks, 0);
}

// A tick looks at the queue without its lock when it counts none queued: a job whose post had
// returned before the tick began must still be taken by that tick; and a copy of a value taken
// after a tick is current only while nothing ran since (changes() == tickChanges()).
TEST(EngineTest, AJobPostedBeforeATickBeginsRunsInThatTick) {
  graph::Engine engine;
  constexpr int kRounds = 2000;
  std::atomic<int> posted{0}, ran{0};
  std::atomic<bool> stop{false};
  std::thread poster;
  {
    graph::Engine::LoopOwnership owner(engine);
    poster = std::thread([&] {
      for (int i = 0; i < kRounds && !stop; ++i) {
        engine.post([&] {
          ran.fetch_add(1);
          return std::string();
        });
        posted.store(i + 1);
        while (ran.load() <= i && !stop) std::this_thread::yield();
      }
    });
    int late = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (ran.load() < kRounds && std::chrono::steady_clock::now() < deadline) {
      const int before = posted.load();
      engine.tick();
      if (ran.load() < before) ++late;
    }
    stop = true;
    EXPECT_EQ(late, 0) << "a job posted before a tick began was left for a later tick";
    EXPECT_EQ(ran.load(), kRounds);
  }
  poster.join();
  engine.tick();
  EXPECT_EQ(engine.changes(), engine.tickChanges()) << "nothing posted since the tick began";
  engine.execute([] { return std::string(); });
  EXPECT_NE(engine.changes(), engine.tickChanges()) << "a job ran after the tick: a copy of it is stale";
}

TEST(EngineTest, EngineEntityTicksAndSetsDt) {
  graph::Engine engine;
  graph::Entity& e = engine.pool().get("engine");
  const std::vector<std::string> three{"3"};
  e.runCommand("tick", three);
  EXPECT_EQ(engine.time(), 3);
  const std::vector<std::string> dt{"0.001"};
  EXPECT_EQ(e.runCommand("dt", dt), "0.001\n");
  EXPECT_DOUBLE_EQ(engine.dt(), 0.001);
  const std::vector<std::string> bad{"-1"};
  EXPECT_THROW(e.runCommand("dt", bad), graph::GraphError);
  EXPECT_DOUBLE_EQ(engine.dt(), 0.001);
}

TEST(EngineTest, TickErrorsAreCountedNotThrown) {
  class Failing final : public graph::Entity {
   public:
    using graph::Entity::Entity;
    int tickPriority() const override { return 0; }
    void onTick(graph::Time) override { throw graph::GraphError("sensor lost"); }
  };
  graph::Engine engine;
  engine.pool().add(std::make_unique<Failing>("f"), "Failing");
  engine.tick();
  engine.tick();
  EXPECT_EQ(engine.tickErrors(), 2u);
  EXPECT_EQ(engine.lastTickError(), "f at tick 2: sensor lost");
}

TEST(EngineTest, AnExceptionOfAnyTypeFromATickIsCountedNotThrown) {
  class ThrowsAnInt final : public graph::Entity {
   public:
    using graph::Entity::Entity;
    int tickPriority() const override { return 0; }
    void onTick(graph::Time) override { throw 42; }
  };
  graph::Engine engine;
  engine.pool().add(std::make_unique<ThrowsAnInt>("odd"), "ThrowsAnInt");
  EXPECT_NO_THROW(engine.tick());
  EXPECT_EQ(engine.tickErrors(), 1u);
  EXPECT_EQ(engine.lastTickError(), "odd at tick 1: an exception that is not a std::exception");
}

TEST(EngineTest, DtIsFixedWhileALoopOwnsTheEngine) {
  graph::Engine engine;
  engine.setDt(0.005);
  {
    graph::Engine::LoopOwnership owner(engine);
    try {
      engine.setDt(0.05);
      ADD_FAILURE() << "dt changed under a loop";
    } catch (const graph::GraphError& error) {
      EXPECT_STREQ(error.what(), "dt is fixed at 0.005 s while a control loop ticks this engine");
    }
    EXPECT_NO_THROW(engine.setDt(0.005));  // the value it has: accepted
    EXPECT_DOUBLE_EQ(engine.dt(), 0.005);
  }
  engine.setDt(0.001);
  EXPECT_DOUBLE_EQ(engine.dt(), 0.001);
  for (double bad : {0.0, 1e-300, 5e-5, 2.0, std::nan(""), -1.0}) EXPECT_THROW(engine.setDt(bad), graph::GraphError);
  EXPECT_DOUBLE_EQ(engine.dt(), 0.001);
}

TEST(EngineTest, TheLoopsQueueIsBoundedAndSaysSo) {
  graph::Engine engine;
  std::vector<std::future<std::string>> queued;
  graph::Engine::LoopOwnership owner(engine);
  for (std::size_t i = 0; i < graph::Engine::kMaxQueuedJobs; ++i) {
    queued.push_back(engine.post([] { return std::string("ok"); }));
  }
  EXPECT_EQ(engine.queuedJobs(), graph::Engine::kMaxQueuedJobs);
  try {
    engine.post([] { return std::string("one too many"); });
    ADD_FAILURE() << "the queue took more than its bound";
  } catch (const graph::GraphError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("busy: 1024 jobs (0 bytes) wait for the control loop", 0), 0u)
        << error.what();
  }
  engine.setJobBudget(std::chrono::microseconds(1000000));
  engine.tick();
  for (auto& result : queued) EXPECT_EQ(result.get(), "ok");
  // Bytes: one job declaring more than the bound is refused even into an empty queue.
  EXPECT_THROW(engine.post([] { return std::string(); }, graph::Engine::kMaxQueuedBytes + 1), graph::GraphError);
  EXPECT_EQ(engine.queuedJobs(), 0u);
}

// The jobs a tick is running still count: a client cannot queue another full bound behind them
// while they run (the budget may leave most of them for the next tick).
TEST(EngineTest, TheJobsBeingAppliedCountAgainstTheQueuesBound) {
  graph::Engine engine;
  graph::Engine::LoopOwnership owner(engine);
  std::string whileDraining;
  engine.post([&] {
    try {
      engine.post([] { return std::string(); });
      whileDraining = "accepted";
    } catch (const graph::GraphError& error) {
      whileDraining = error.what();
    }
    return std::string();
  });
  for (std::size_t i = 1; i < graph::Engine::kMaxQueuedJobs; ++i) engine.post([] { return std::string(); });
  engine.setJobBudget(std::chrono::microseconds(0));  // one job a tick: the first
  engine.tick();
  EXPECT_EQ(whileDraining.rfind("busy: 1024 jobs", 0), 0u) << whileDraining;
  EXPECT_EQ(engine.queuedJobs(), graph::Engine::kMaxQueuedJobs - 1);
  EXPECT_NO_THROW(engine.post([] { return std::string(); }));  // room for one again
}

TEST(EngineTest, ATickSpendsItsJobBudgetAndLeavesTheRestInOrder) {
  graph::Engine engine;
  std::vector<int> ran;
  const auto post = [&](int i, std::chrono::milliseconds takes) {
    engine.post([&ran, i, takes] {
      std::this_thread::sleep_for(takes);
      ran.push_back(i);
      return std::string();
    });
  };
  {
    graph::Engine::LoopOwnership owner(engine);
    // Jobs longer than the budget: one a tick (a job always runs whole, and at least one runs,
    // so the queue is never starved), the others wait in the order they were posted.
    engine.setJobBudget(std::chrono::microseconds(1000));
    for (int i = 0; i < 5; ++i) post(i, std::chrono::milliseconds(2));
    engine.tick();
    EXPECT_EQ(ran, (std::vector<int>{0}));
    EXPECT_EQ(engine.queuedJobs(), 4u);
    post(5, std::chrono::milliseconds(0));  // posted later: after those left
    engine.tick();
    EXPECT_EQ(ran, (std::vector<int>{0, 1}));
    // Quick jobs in a large budget: all of them in one tick.
    engine.setJobBudget(std::chrono::microseconds(1000000));
    engine.tick();
    EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(engine.queuedJobs(), 0u);
    engine.setJobBudget(std::chrono::microseconds(0));
    for (int i = 6; i < 9; ++i) post(i, std::chrono::milliseconds(0));
  }
  // The loop let go: whatever the budget, what was left ran, in order.
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(engine.time(), 3);
}

// What a description printed holds while structureChanges() keeps its value: every job counts
// (it may change anything), a tick does not, nor does a post refused as busy, and a loop letting
// go of the engine does (scripts may then change the graph without a job).
TEST(EngineTest, StructureChangesCountTheJobsAndTheLoopLettingGoButNotTheTicks) {
  graph::Engine engine;
  const std::uint64_t start = engine.structureChanges();
  engine.tick();
  engine.tick();
  EXPECT_EQ(engine.structureChanges(), start);
  std::uint64_t seenByTheJob = 0;
  engine.execute([&] {
    seenByTheJob = engine.structureChanges();
    return std::string();
  });
  EXPECT_EQ(seenByTheJob, start + 1) << "a job run at once is counted before it runs";
  {
    graph::Engine::LoopOwnership owner(engine);
    for (std::size_t i = 0; i < graph::Engine::kMaxQueuedJobs; ++i) engine.post([] { return std::string(); });
    EXPECT_THROW(engine.post([] { return std::string(); }), graph::GraphError);
    EXPECT_EQ(engine.structureChanges(), start + 1 + graph::Engine::kMaxQueuedJobs);
    engine.tick();
    EXPECT_EQ(engine.structureChanges(), start + 1 + graph::Engine::kMaxQueuedJobs);
  }
  EXPECT_EQ(engine.structureChanges(), start + 2 + graph::Engine::kMaxQueuedJobs);
}

TEST(EngineTest, APinnedEntityCannotBeDestroyedUntilUnpinned) {
  graph::Engine engine;
  engine.pool().add(std::make_unique<Recorder>("device"), "Recorder");
  engine.pool().pin("device", "the robot's control loop");
  try {
    engine.pool().destroy("device");
    ADD_FAILURE() << "a pinned entity was destroyed";
  } catch (const graph::GraphError& error) {
    EXPECT_STREQ(error.what(), "entity 'device' cannot be destroyed: the robot's control loop uses it");
  }
  EXPECT_NE(engine.pool().find("device"), nullptr);
  EXPECT_THROW(engine.pool().pin("nobody", "x"), graph::GraphError);
  engine.pool().unpin("device");
  engine.pool().destroy("device");
  EXPECT_EQ(engine.pool().find("device"), nullptr);
}

}  // namespace
}  // namespace sot
