#include <sot/graph/engine.hh>

#include <gtest/gtest.h>

namespace sot {
namespace {

// A node y = f(x) with an input, an output and a compute counter.
class Node final : public graph::Entity {
 public:
  explicit Node(const std::string& name, double gain = 1.0) : graph::Entity(name) {
    out.computeWith([this, gain](graph::Vector& y, graph::Time t) {
         ++computations;
         y = gain * in(t);
       })
        .dependsOn(in);
  }
  graph::Input<graph::Vector> in{this, "in", "x"};
  graph::Output<graph::Vector> out{this, "out", "gain * x"};
  int computations = 0;
};

// Two outputs that read each other without declaring it: only evaluation can see the cycle.
class HiddenCycle final : public graph::Entity {
 public:
  explicit HiddenCycle(const std::string& name) : graph::Entity(name) {
    a.computeWith([this](double& v, graph::Time t) { v = b(t) + 1; });
    b.computeWith([this](double& v, graph::Time t) { v = a(t) + 1; });
  }
  graph::Output<double> a{this, "a", ""};
  graph::Output<double> b{this, "b", ""};
};

class SignalTest : public ::testing::Test {
 protected:
  Node& node(const std::string& name, double gain = 1.0) {
    return static_cast<Node&>(engine.pool().add(std::make_unique<Node>(name, gain), "Node"));
  }
  graph::Engine engine;
};

TEST_F(SignalTest, OutputIsComputedOncePerTickHoweverOftenRead) {
  Node& n = node("n");
  n.in.set(graph::Vector::Constant(3, 2.0));
  for (graph::Time t = 1; t <= 5; ++t) {
    for (int reads = 0; reads < 10; ++reads) EXPECT_DOUBLE_EQ(n.out(t)[1], 2.0);
    EXPECT_EQ(n.computations, t);
  }
  n.out(3);  // an older time is served from the cache
  EXPECT_EQ(n.computations, 5);
}

TEST_F(SignalTest, SetAndPlugUpstreamForceRecomputationWithinTheSameTick) {
  Node& a = node("a", 2.0);
  Node& b = node("b", 3.0);
  a.in.set(graph::Vector::Ones(2));
  b.in.plug(a.out);
  EXPECT_DOUBLE_EQ(b.out(1)[0], 6.0);
  a.in.set(graph::Vector::Constant(2, 10.0));
  EXPECT_DOUBLE_EQ(b.out(1)[0], 60.0);
  EXPECT_EQ(b.computations, 2);

  Node& c = node("c", 5.0);
  c.in.set(graph::Vector::Ones(2));
  b.in.plug(c.out);
  EXPECT_DOUBLE_EQ(b.out(1)[0], 15.0);
  EXPECT_EQ(b.computations, 3);
}

TEST_F(SignalTest, DiamondComputesTheSharedNodeOnce) {
  Node& top = node("top");
  Node& left = node("left", 2.0);
  Node& right = node("right", 3.0);
  top.in.set(graph::Vector::Ones(1));
  left.in.plug(top.out);
  right.in.plug(top.out);
  for (graph::Time t = 1; t <= 3; ++t) EXPECT_DOUBLE_EQ(left.out(t)[0] + right.out(t)[0], 5.0);
  EXPECT_EQ(top.computations, 3);
}

TEST_F(SignalTest, LongChainPropagates) {
  std::vector<Node*> chain{&node("n0", 1.0)};
  chain[0]->in.set(graph::Vector::Ones(1));
  for (int i = 1; i < 100; ++i) {
    chain.push_back(&node("n" + std::to_string(i), 1.01));
    chain[i]->in.plug(chain[i - 1]->out);
  }
  EXPECT_NEAR(chain.back()->out(1)[0], std::pow(1.01, 99), 1e-12);
}

TEST_F(SignalTest, PlugThatClosesACycleIsRefusedAndNamesBothEnds) {
  Node& a = node("a");
  Node& b = node("b");
  b.in.plug(a.out);
  try {
    a.in.plug(b.out);
    FAIL() << "the plug should have been refused";
  } catch (const graph::GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("b.out"), std::string::npos) << e.what();
  }
  EXPECT_EQ(a.in.source(), nullptr);
}

TEST_F(SignalTest, UndeclaredCycleIsAnErrorNamingTheSignalsNotAStackOverflow) {
  auto& h = static_cast<HiddenCycle&>(engine.pool().add(std::make_unique<HiddenCycle>("h"), "HiddenCycle"));
  try {
    h.a(1);
    FAIL() << "a cycle must be reported";
  } catch (const graph::GraphError& e) {
    EXPECT_STREQ(e.what(), "dependency cycle: h.a -> h.b -> h.a");
  }
  // The failed evaluation left nothing half-done: the error repeats, identically.
  EXPECT_THROW(h.b(2), graph::GraphError);
}

TEST_F(SignalTest, PlugOfAnotherTypeIsRefusedAndPlugsNothing) {
  Node& n = node("n");
  graph::Output<double> scalar{&n, "scalar", ""};
  try {
    n.in.plug(scalar);
    FAIL();
  } catch (const graph::GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("the types differ"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("n.scalar (double)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(n.in.source(), nullptr);
  EXPECT_TRUE(scalar.dependents().empty());
}

TEST_F(SignalTest, ReadingAnUnsetInputSaysSo) {
  Node& n = node("n");
  try {
    n.out(1);
    FAIL();
  } catch (const graph::GraphError& e) {
    EXPECT_STREQ(e.what(), "n.in has no value: it is not plugged and was never set");
  }
}

TEST_F(SignalTest, DestroyUnplugsEveryInputPluggedToTheEntity) {
  Node& a = node("a");
  Node& b = node("b");
  a.in.set(graph::Vector::Ones(1));
  b.in.plug(a.out);
  EXPECT_DOUBLE_EQ(b.out(1)[0], 1.0);
  engine.pool().destroy("a");
  EXPECT_EQ(b.in.source(), nullptr);
  try {
    b.out(2);
    FAIL();
  } catch (const graph::GraphError& e) {
    EXPECT_STREQ(e.what(), "b.in has no value: it was plugged into a.out, which no longer exists");
  }
  b.in.set(graph::Vector::Constant(1, 4.0));
  EXPECT_DOUBLE_EQ(b.out(3)[0], 4.0);
}

TEST_F(SignalTest, PublishedOutputServesDependentsAndRepublishingInvalidates) {
  Node& n = node("n");
  graph::Output<graph::Vector> sensor{&n, "sensor", ""};
  Node& m = node("m", 2.0);
  m.in.plug(sensor);
  EXPECT_THROW(m.out(1), graph::GraphError);
  sensor.publish(graph::Vector::Ones(2), 1);
  EXPECT_DOUBLE_EQ(m.out(1)[0], 2.0);
  sensor.publish(graph::Vector::Constant(2, 3.0), 1);
  EXPECT_DOUBLE_EQ(m.out(1)[0], 6.0);
}

TEST_F(SignalTest, UnplugKeepsTheValueOfTheCurrentTick) {
  Node& a = node("a", 2.0);
  Node& b = node("b");
  a.in.set(graph::Vector::Ones(2));
  b.in.plug(a.out);
  b.in.unplug();
  EXPECT_EQ(b.in.source(), nullptr);
  a.in.set(graph::Vector::Constant(2, 5.0));
  EXPECT_DOUBLE_EQ(b.out(1)[0], 2.0);  // frozen: a's later change does not reach it

  Node& c = node("c");
  Node& d = node("d");
  d.in.plug(c.out);  // c has no value: neither has d after unplug
  d.in.unplug();
  EXPECT_FALSE(d.in.hasValue());
}

TEST_F(SignalTest, AssignChecksTheType) {
  Node& n = node("n");
  EXPECT_THROW(n.in.assign(graph::Value(1.0)), graph::GraphError);
  EXPECT_FALSE(n.in.hasValue());
  n.in.assign(graph::Value(graph::Vector(graph::Vector::Ones(2))));
  EXPECT_TRUE(n.in.hasValue());
  EXPECT_THROW(n.out.assign(graph::Value(graph::Vector(graph::Vector::Ones(2)))), graph::GraphError);
}

}  // namespace
}  // namespace sot
