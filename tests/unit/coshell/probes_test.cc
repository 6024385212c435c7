// readVector's probes on the coshell entity, in-process: a copy taken at the end of each tick,
// used only while nothing happened since, never allocating in the tick, and safe against the
// signal's entity going away.
#include <sot/coshell/coshell_entity.hh>
#include <sot/graph/engine.hh>

#include <allocation_counter.hh>

#include <gtest/gtest.h>

namespace sot::coshell {
namespace {

// out = in * tick number: a value that changes every tick.
class Ramp final : public graph::Entity {
 public:
  explicit Ramp(const std::string& name) : graph::Entity(name) {
    out.computeWith([this](graph::Vector& y, graph::Time t) { y = in(t) * static_cast<double>(t); }).dependsOn(in);
  }
  graph::Input<graph::Vector> in{this, "in", ""};
  graph::Output<graph::Vector> out{this, "out", ""};
};

class ProbesTest : public ::testing::Test {
 protected:
  ProbesTest() {
    shell = &static_cast<CoshellEntity&>(engine.pool().add(std::make_unique<CoshellEntity>(), "Coshell"));
    addRamp();
  }
  Ramp& addRamp() {
    auto& ramp = static_cast<Ramp&>(engine.pool().add(std::make_unique<Ramp>("ramp"), "Ramp"));
    ramp.in.set(graph::Vector::Constant(36, 0.5));
    return ramp;
  }
  Ramp& ramp() { return static_cast<Ramp&>(engine.pool().get("ramp")); }
  bool readCopy(graph::Vector& out) { return shell->probes()->read("ramp.out", engine, out); }

  graph::Engine engine;
  CoshellEntity* shell = nullptr;
};

TEST_F(ProbesTest, ACopyIsUsedOnlyUntilAJobIsPostedOrATickBegins) {
  graph::Vector copy;
  EXPECT_FALSE(readCopy(copy)) << "nothing is copied before the first read through the loop";
  engine.tick();
  shell->watch(ramp().out);
  EXPECT_FALSE(readCopy(copy)) << "watched, but not yet copied by a tick";
  engine.tick();
  ASSERT_TRUE(readCopy(copy));
  EXPECT_EQ(copy, graph::Vector::Constant(36, 0.5 * 2));
  ASSERT_TRUE(readCopy(copy)) << "still current: nothing happened";

  engine.post([] { return std::string(); }).get();  // a job: it could have changed anything
  EXPECT_FALSE(readCopy(copy));
  engine.tick();
  ASSERT_TRUE(readCopy(copy));
  EXPECT_EQ(copy, graph::Vector::Constant(36, 0.5 * 3));

  const std::string probes = shell->runCommand("probes", {});
  EXPECT_NE(probes.find("ramp.out (probe0): 3 reads answered from the copy, 3 through the loop"), std::string::npos)
      << probes;
}

// A job that ticks the engine (engine.tick with no loop) then changes the graph: the copies of
// that tick are not used, since the rest of the job is not counted.
TEST_F(ProbesTest, ACopyTakenByATickInsideAJobIsNotUsed) {
  shell->watch(ramp().out);
  engine.tick();
  graph::Vector copy;
  ASSERT_TRUE(readCopy(copy));
  engine
      .post([&] {
        engine.tick();
        ramp().in.set(graph::Vector::Constant(36, 7.0));
        return std::string();
      })
      .get();
  EXPECT_FALSE(readCopy(copy));
  engine.tick();
  ASSERT_TRUE(readCopy(copy));
  EXPECT_EQ(copy, graph::Vector::Constant(36, 7.0 * static_cast<double>(engine.time())));
}

TEST_F(ProbesTest, CopyingInTheTickAllocatesNothing) {
  shell->watch(ramp().out);
  for (int k = 0; k < 3; ++k) engine.tick();
  graph::Vector copy;
  long allocations = 0;
  for (int k = 0; k < 100; ++k) {
    sot::test::AllocationScope scope;
    engine.tick();
    allocations += scope.allocations();
    ASSERT_TRUE(readCopy(copy));
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(copy, graph::Vector::Constant(36, 0.5 * static_cast<double>(engine.time())));
}

TEST_F(ProbesTest, AProbeWhoseSignalIsDestroyedIsNotUsedAndAWatchPlugsItAgain) {
  shell->watch(ramp().out);
  engine.tick();
  graph::Vector copy;
  ASSERT_TRUE(readCopy(copy));
  engine.pool().destroy("ramp");
  engine.tick();
  EXPECT_FALSE(readCopy(copy)) << "no copy of a signal that is gone";
  EXPECT_EQ(engine.tickErrors(), 0u);

  Ramp& again = addRamp();  // same name: readVector("ramp.out") finds the new one
  shell->watch(again.out);
  engine.tick();
  ASSERT_TRUE(readCopy(copy));
  EXPECT_EQ(copy, graph::Vector::Constant(36, 0.5 * static_cast<double>(engine.time())));
}

TEST_F(ProbesTest, AProbeUnpluggedOrRepluggedByAScriptIsNotUsed) {
  shell->watch(ramp().out);
  engine.tick();
  graph::Vector copy;
  ASSERT_TRUE(readCopy(copy));
  engine.pool().signal("coshell.probe0").unplug();  // it would hold the value frozen
  engine.tick();
  EXPECT_FALSE(readCopy(copy));
  auto& other = static_cast<Ramp&>(engine.pool().add(std::make_unique<Ramp>("other"), "Ramp"));
  other.in.set(graph::Vector::Constant(36, -1.0));
  engine.pool().signal("coshell.probe0").plug(other.out);
  engine.tick();
  EXPECT_FALSE(readCopy(copy)) << "not ramp.out any more";
  shell->watch(ramp().out);  // the next read through the loop plugs it back
  engine.tick();
  ASSERT_TRUE(readCopy(copy));
  EXPECT_EQ(copy, graph::Vector::Constant(36, 0.5 * static_cast<double>(engine.time())));
}

TEST_F(ProbesTest, AProbeTakesANameNoClientSignalHas) {
  shell->createInputVectorSignal("probe0");
  shell->watch(ramp().out);
  const std::string probes = shell->runCommand("probes", {});
  EXPECT_NE(probes.find("ramp.out (probe1)"), std::string::npos) << probes;
}

TEST_F(ProbesTest, AProbeNobodyReadsStopsBeingCopied) {
  shell->watch(ramp().out);
  for (graph::Time k = 0; k <= VectorProbes::kIdleTicks; ++k) engine.tick();
  graph::Vector copy;
  EXPECT_FALSE(readCopy(copy));
  EXPECT_NE(shell->runCommand("probes", {}).find("not copied now"), std::string::npos);
}

}  // namespace
}  // namespace sot::coshell
