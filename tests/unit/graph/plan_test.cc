// Roots' plans: a root read by a ticking entity brings its upstream outputs up to date in the
// order of its last computation, one call deep each, and gives the values of the lazy pull.
#include <sot/graph/engine.hh>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sot {
namespace {

// y = x + 1; notes the order in which computations start (the lazy pull starts the root first).
class Stage final : public graph::Entity {
 public:
  Stage(const std::string& name, std::vector<std::string>& starts) : graph::Entity(name) {
    out.computeWith([this, &starts](double& y, graph::Time t) {
         starts.push_back(this->name());
         y = in(t) + 1.0;
       })
        .dependsOn(in);
  }
  graph::Input<double> in{this, "in", ""};
  graph::Output<double> out{this, "out", ""};
};

// Reads `in` every tick, from outside any computation: what makes `in`'s source a root.
class Sink final : public graph::Entity {
 public:
  explicit Sink(const std::string& name) : graph::Entity(name) {}
  int tickPriority() const override { return 0; }
  void onTick(graph::Time t) override { last = in(t); }
  graph::Input<double> in{this, "in", ""};
  double last = 0;
};

// y = flag ? a : b, reading only the branch it takes.
class Choose final : public graph::Entity {
 public:
  explicit Choose(const std::string& name) : graph::Entity(name) {
    out.computeWith([this](double& y, graph::Time t) { y = flag(t) ? a(t) : b(t); }).dependsOn(flag, a, b);
  }
  graph::Input<bool> flag{this, "flag", ""};
  graph::Input<double> a{this, "a", ""};
  graph::Input<double> b{this, "b", ""};
  graph::Output<double> out{this, "out", ""};
};

// Refuses a negative input.
class NonNegative final : public graph::Entity {
 public:
  explicit NonNegative(const std::string& name) : graph::Entity(name) {
    out.computeWith([this](double& y, graph::Time t) {
         ++computations;
         y = in(t);
         if (y < 0) throw graph::GraphError(this->name() + ": negative input");
       })
        .dependsOn(in);
  }
  graph::Input<double> in{this, "in", ""};
  graph::Output<double> out{this, "out", ""};
  int computations = 0;
};

class PlanTest : public ::testing::Test {
 protected:
  template <class E, class... Args> E& add(const std::string& name, Args&... args) {
    return static_cast<E&>(engine.pool().add(std::make_unique<E>(name, args...), "E"));
  }
  // A chain of `length` stages from a constant 0 to a sink.
  void chain(int length) {
    for (int i = 0; i < length; ++i) {
      Stage& s = add<Stage>("s" + std::to_string(i), starts);
      if (stages.empty()) {
        s.in.set(0.0);
      } else {
        s.in.plug(stages.back()->out);
      }
      stages.push_back(&s);
    }
    sink = &add<Sink>("sink");
    sink->in.plug(stages.back()->out);
  }
  std::vector<std::string> names(int from, int to, int step) const {
    std::vector<std::string> list;
    for (int i = from; i != to + step; i += step) list.push_back("s" + std::to_string(i));
    return list;
  }
  graph::Engine engine;
  std::vector<std::string> starts;
  std::vector<Stage*> stages;
  Sink* sink = nullptr;
};

TEST_F(PlanTest, TheFirstTickPullsLazilyTheNextFollowTheRecordedOrder) {
  chain(40);
  engine.tick();
  EXPECT_EQ(sink->last, 40.0);
  EXPECT_EQ(starts, names(39, 0, -1));  // the root first, each stage from inside its reader
  for (int tick = 0; tick < 3; ++tick) {
    starts.clear();
    engine.tick();
    EXPECT_EQ(sink->last, 40.0);
    EXPECT_EQ(starts, names(0, 39, 1));  // upstream first: each reads a fresh value
  }
  EXPECT_EQ(engine.tickErrors(), 0u);
}

TEST_F(PlanTest, ANewConstantIsComputedThroughThePlan) {
  chain(10);
  engine.tick();
  stages[0]->in.set(5.0);
  starts.clear();
  engine.tick();
  EXPECT_EQ(sink->last, 15.0);
  EXPECT_EQ(starts, names(0, 9, 1));
}

TEST_F(PlanTest, APlugOrUnplugMakesANewPlan) {
  chain(10);
  engine.tick();
  stages[5]->in.set(100.0);  // unplugs s5 from s4: s0..s4 no longer feed the sink
  starts.clear();
  engine.tick();
  EXPECT_EQ(sink->last, 105.0);
  EXPECT_EQ(starts, names(9, 5, -1));  // recorded again, lazily, without the stages cut off
  starts.clear();
  engine.tick();
  EXPECT_EQ(starts, names(5, 9, 1));
  stages[5]->in.plug(stages[4]->out);
  starts.clear();
  engine.tick();
  EXPECT_EQ(sink->last, 10.0);
  EXPECT_EQ(starts, names(9, 0, -1));
}

TEST_F(PlanTest, ADestroyedEntityLeavesNoDanglingPlan) {
  chain(10);
  engine.tick();
  engine.pool().destroy("s3");  // s4.in loses its source, and says so when read
  starts.clear();
  engine.tick();
  EXPECT_EQ(starts, names(9, 4, -1));  // a lazy pull, not the old plan through s3
  EXPECT_EQ(engine.tickErrors(), 1u);
  EXPECT_NE(engine.lastTickError().find("s3.out, which no longer exists"), std::string::npos) << engine.lastTickError();
  stages[4]->in.set(4.0);
  engine.tick();
  EXPECT_EQ(sink->last, 10.0);
}

TEST_F(PlanTest, ABranchNoLongerTakenCannotMakeAnErrorOfItsOwn) {
  Choose& choose = add<Choose>("choose");
  NonNegative& guarded = add<NonNegative>("guarded");
  Sink& reader = add<Sink>("reader");
  reader.in.plug(choose.out);
  choose.a.set(7.0);
  guarded.in.set(3.0);
  choose.b.plug(guarded.out);
  choose.flag.set(false);
  engine.tick();
  EXPECT_EQ(reader.last, 3.0);
  EXPECT_EQ(guarded.computations, 1);

  // Values only, no plug: the plan still holds `guarded`, which now fails, but the root no
  // longer reads it.
  guarded.in.set(-1.0);
  choose.flag.set(true);
  engine.tick();
  EXPECT_EQ(reader.last, 7.0);
  EXPECT_EQ(engine.tickErrors(), 0u) << engine.lastTickError();
  EXPECT_EQ(guarded.computations, 2);  // tried once by the plan, which was then dropped
  engine.tick();
  EXPECT_EQ(reader.last, 7.0);
  EXPECT_EQ(guarded.computations, 2);  // the new plan does not hold it

  // Taken again, the branch's error is the tick's, as without plans.
  choose.flag.set(false);
  engine.tick();
  EXPECT_EQ(engine.tickErrors(), 1u);
  EXPECT_NE(engine.lastTickError().find("guarded: negative input"), std::string::npos) << engine.lastTickError();
}

TEST_F(PlanTest, AReadFromAScriptCommandIsARootToo) {
  chain(5);
  engine.tick();
  stages[0]->in.set(1.0);
  const auto read = [&] { return std::to_string(std::get<double>(stages[4]->out.read(engine.time()))); };
  EXPECT_EQ(engine.execute(read), "6.000000");  // recorded in the same tick
  stages[0]->in.set(2.0);
  EXPECT_EQ(engine.execute(read), "7.000000");  // and replayed
}

}  // namespace
}  // namespace sot
