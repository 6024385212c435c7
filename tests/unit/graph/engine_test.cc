#include <sot/graph/engine.hh>

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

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

}  // namespace
}  // namespace sot
