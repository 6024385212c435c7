// engine.profile: each entity's self time per tick, against entities whose cost is known (a
// busy wait of 200 us), with no allocation in a profiled tick and no change to what is computed.
#include <sot/graph/engine.hh>
#include <sot/graph/tick_profile.hh>

#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

#include "allocation_counter.hh"

namespace sot {
namespace {

using Clock = std::chrono::steady_clock;

void busyWait(std::chrono::microseconds duration) {
  const auto end = Clock::now() + duration;
  while (Clock::now() < end) {
  }
}

// An output that costs `cost` to compute, from an input.
class Costly final : public graph::Entity {
 public:
  Costly(const std::string& name, std::chrono::microseconds cost) : graph::Entity(name), cost_(cost) {
    out.computeWith([this](graph::Vector& y, graph::Time t) {
         busyWait(cost_);
         y = 2.0 * in(t);
       })
        .dependsOn(in);
  }
  graph::Input<graph::Vector> in{this, "in", ""};
  graph::Output<graph::Vector> out{this, "out", ""};

 private:
  std::chrono::microseconds cost_;
};

// Ticks, pulling its input, and spends `cost` of its own.
class Puller final : public graph::Entity {
 public:
  Puller(const std::string& name, std::chrono::microseconds cost) : graph::Entity(name), cost_(cost) {}
  int tickPriority() const override { return 0; }
  void onTick(graph::Time t) override {
    busyWait(cost_);
    last = in(t);
  }
  graph::Input<graph::Vector> in{this, "in", ""};
  graph::Vector last = graph::Vector::Zero(3);

 private:
  std::chrono::microseconds cost_;
};

// The row of `entity` in the table: p50, p99, max (us), share (%).
struct Row {
  double calls, p50, p99, max, share;
};
Row rowOf(const std::string& table, const std::string& entity) {
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string name, className;
    words >> name;
    if (name != entity) continue;
    if (name != "(tick)") words >> className;  // the tick's row has no class
    Row row{};
    std::string share;
    words >> row.calls >> row.p50 >> row.p99 >> row.max >> share;
    row.share = std::stod(share);
    return row;
  }
  ADD_FAILURE() << "no row for " << entity << " in:\n" << table;
  return {};
}

class ProfileTest : public ::testing::Test {
 protected:
  ProfileTest() {
    auto& costly = static_cast<Costly&>(
        engine.pool().add(std::make_unique<Costly>("costly", std::chrono::microseconds(200)), "Costly"));
    auto& cheap = static_cast<Costly&>(
        engine.pool().add(std::make_unique<Costly>("cheap", std::chrono::microseconds(0)), "Costly"));
    puller = &static_cast<Puller&>(
        engine.pool().add(std::make_unique<Puller>("puller", std::chrono::microseconds(50)), "Puller"));
    cheap.in.set(graph::Vector::Ones(3));
    costly.in.plug(cheap.out);
    puller->in.plug(costly.out);
  }
  std::string run(const std::string& command, const std::vector<std::string>& args = {}) {
    return engine.pool().get("engine").runCommand(command, args);
  }

  graph::Engine engine;
  Puller* puller = nullptr;
};

TEST_F(ProfileTest, EachEntityIsChargedItsOwnTime) {
  run("profile", {"on"});
  for (int i = 0; i < 200; ++i) engine.tick();
  const std::string table = run("profile");
  const Row costly = rowOf(table, "costly");
  const Row puller = rowOf(table, "puller");
  const Row cheap = rowOf(table, "cheap");
  // The busy waits last at least what they ask; a preempted one more (p50 is robust to that).
  EXPECT_NEAR(costly.p50, 200.0, 20.0) << table;
  EXPECT_NEAR(puller.p50, 50.0, 10.0) << table;
  EXPECT_LT(cheap.p50, 5.0) << table;
  EXPECT_DOUBLE_EQ(costly.calls, 1.0);
  EXPECT_DOUBLE_EQ(puller.calls, 1.0);
  EXPECT_NEAR(costly.share + puller.share + cheap.share, 100.0, 1.0) << table;
  // Shares add up the whole run, preempted ticks included: only their order is certain.
  EXPECT_GT(costly.share, puller.share) << table;
  EXPECT_GT(puller.share, cheap.share) << table;
  const Row tick = rowOf(table, "(tick)");
  EXPECT_NEAR(tick.p50, 250.0, 30.0) << table;
  // The last tick alone may have been preempted: at least the busy wait.
  EXPECT_GT(engine.profile().lastMicroseconds(engine.pool().get("costly")), 180.0);
}

TEST_F(ProfileTest, OnAndOffChangeNothingThatIsComputed) {
  engine.tick();
  const graph::Vector off = puller->last;
  run("profile", {"on"});
  engine.tick();
  EXPECT_EQ(puller->last, off);
  run("profile", {"off"});
  engine.tick();
  EXPECT_EQ(puller->last, off);
  EXPECT_EQ(off, graph::Vector::Constant(3, 4.0));
  EXPECT_EQ(run("profile", {"reset"}), "");
  EXPECT_NE(run("profile").find("profiling is off"), std::string::npos);
  EXPECT_THROW(run("profile", {"sideways"}), graph::GraphError);
}

TEST_F(ProfileTest, AProfiledTickAllocatesNothing) {
  run("profile", {"on"});
  engine.tick();
  const test::AllocationScope scope;
  for (int i = 0; i < 20; ++i) engine.tick();
  EXPECT_EQ(scope.allocations(), 0);
}

TEST_F(ProfileTest, AnEntityAddedWhileProfilingIsTimedToo) {
  run("profile", {"on"});
  engine.tick();
  auto& late = static_cast<Costly&>(
      engine.pool().add(std::make_unique<Costly>("late", std::chrono::microseconds(100)), "Costly"));
  late.in.set(graph::Vector::Ones(3));
  puller->in.plug(late.out);
  for (int i = 0; i < 50; ++i) engine.tick();
  EXPECT_NEAR(rowOf(run("profile"), "late").p50, 100.0, 15.0);
}

}  // namespace
}  // namespace sot
