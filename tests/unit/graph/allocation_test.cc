// A steady-state tick of a graph allocates nothing: counted with a replaced operator new.
#include <sot/graph/engine.hh>

#include <gtest/gtest.h>

#include "allocation_counter.hh"

namespace sot {
namespace {

class Stage final : public graph::Entity {
 public:
  explicit Stage(const std::string& name) : graph::Entity(name) {
    out.computeWith([this](graph::Vector& y, graph::Time t) { y.noalias() = gain(t) * in(t); }).dependsOn(in, gain);
  }
  graph::Input<graph::Vector> in{this, "in", ""};
  graph::Input<graph::Matrix> gain{this, "gain", ""};
  graph::Output<graph::Vector> out{this, "out", ""};
};

class Sink final : public graph::Entity {
 public:
  explicit Sink(const std::string& name) : graph::Entity(name) {}
  int tickPriority() const override { return 0; }
  void onTick(graph::Time t) override { total += in(t).sum(); }
  graph::Input<graph::Vector> in{this, "in", ""};
  double total = 0;
};

TEST(AllocationTest, SteadyStateTickAllocatesNothing) {
  graph::Engine engine;
  graph::Pool& pool = engine.pool();
  Stage* previous = nullptr;
  for (int i = 0; i < 40; ++i) {
    auto& s = static_cast<Stage&>(pool.add(std::make_unique<Stage>("s" + std::to_string(i)), "Stage"));
    s.gain.set(graph::Matrix::Identity(36, 36) * 0.999);
    if (previous) {
      s.in.plug(previous->out);
    } else {
      s.in.set(graph::Vector::Ones(36));
    }
    previous = &s;
  }
  auto& sink = static_cast<Sink&>(pool.add(std::make_unique<Sink>("sink"), "Sink"));
  sink.in.plug(previous->out);
  engine.tick();  // first tick sizes every buffer
  const test::AllocationScope scope;
  for (int i = 0; i < 100; ++i) engine.tick();
  EXPECT_EQ(scope.allocations(), 0);
  EXPECT_NEAR(sink.total, 101 * 36 * std::pow(0.999, 40), 1e-9);
}

}  // namespace
}  // namespace sot
