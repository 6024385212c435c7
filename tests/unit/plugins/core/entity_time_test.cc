// EntityTime: another entity's profiled time as a signal, recorded by the tracer: an entity that
// busy-waits 200 us reads 200 us, a cheap one near 0, and nothing while profiling is off.
#include <sot/core/tools/entity_time.hh>
#include <sot/core/tools/tracer.hh>
#include <sot/graph/engine.hh>
#include <sot/graph/pool.hh>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <unistd.h>

namespace sot::core::test {
namespace {

using Clock = std::chrono::steady_clock;

// Ticks and spends `cost` of its own each tick.
class Busy final : public graph::Entity {
 public:
  Busy(const std::string& name, std::chrono::microseconds cost) : graph::Entity(name), cost_(cost) {}
  int tickPriority() const override { return 0; }
  void onTick(graph::Time) override {
    const auto end = Clock::now() + cost_;
    while (Clock::now() < end) {
    }
  }

 private:
  std::chrono::microseconds cost_;
};

class EntityTimeTest : public ::testing::Test {
 protected:
  EntityTimeTest() {
    engine.pool().add(std::make_unique<Busy>("busy", std::chrono::microseconds(200)), "Busy");
    engine.pool().add(std::make_unique<Busy>("idle", std::chrono::microseconds(0)), "Busy");
    busyTime = &static_cast<EntityTime&>(engine.pool().add(std::make_unique<EntityTime>("busyTime"), "EntityTime"));
    idleTime = &static_cast<EntityTime&>(engine.pool().add(std::make_unique<EntityTime>("idleTime"), "EntityTime"));
    busyTime->watch("busy");
    command(*idleTime, "watch", {"idle"});
  }
  double read(EntityTime& probe) { return probe.microseconds(engine.time()); }
  static std::string command(graph::Entity& entity, const char* name, const std::vector<std::string>& args) {
    return entity.runCommand(name, args);
  }
  std::string profile(const std::vector<std::string>& args) {
    return engine.pool().get("engine").runCommand("profile", args);
  }

  graph::Engine engine;
  EntityTime* busyTime = nullptr;
  EntityTime* idleTime = nullptr;
};

TEST_F(EntityTimeTest, ReadsTheWatchedEntitysProfiledTime) {
  engine.tick();
  EXPECT_EQ(read(*busyTime), 0.0) << "profiling is off";
  profile({"on"});
  std::vector<double> busy, idle;
  for (int i = 0; i < 50; ++i) {
    engine.tick();
    busy.push_back(read(*busyTime));
    idle.push_back(read(*idleTime));
  }
  std::sort(busy.begin(), busy.end());
  std::sort(idle.begin(), idle.end());
  EXPECT_NEAR(busy[busy.size() / 2], 200.0, 20.0);
  EXPECT_LT(idle[idle.size() / 2], 5.0);
  EXPECT_EQ(command(*busyTime, "watch", {}), "busy\n");
}

TEST_F(EntityTimeTest, TheTracerRecordsIt) {
  profile({"on"});
  auto& tracer = static_cast<Tracer&>(engine.pool().add(std::make_unique<Tracer>("tracer"), "Tracer"));
  command(tracer, "add", {"busyTime.microseconds", "busy_us"});
  command(tracer, "start", {});
  for (int i = 0; i < 30; ++i) engine.tick();
  command(tracer, "stop", {});
  const std::string path =
      (std::filesystem::temp_directory_path() / ("sot_entity_time_" + std::to_string(::getpid()) + ".csv")).string();
  command(tracer, "dump", {path});
  command(tracer, "wait", {});
  std::ifstream file(path);
  std::string header, line;
  std::getline(file, header);
  EXPECT_NE(header.find("busy_us"), std::string::npos) << header;
  std::vector<double> values;
  while (std::getline(file, line)) values.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  std::filesystem::remove(path);
  ASSERT_GE(values.size(), 20u);
  std::sort(values.begin(), values.end());
  EXPECT_NEAR(values[values.size() / 2], 200.0, 20.0);
}

TEST_F(EntityTimeTest, AnUnknownOrDestroyedEntityIsClear) {
  EXPECT_THROW(busyTime->watch("nobody"), graph::GraphError);
  EXPECT_EQ(busyTime->watched(), "busy");
  profile({"on"});
  engine.tick();
  engine.pool().destroy("busy");
  engine.tick();
  EXPECT_EQ(read(*busyTime), 0.0);
}

}  // namespace
}  // namespace sot::core::test
