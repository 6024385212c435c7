// Only what some signal reads is computed, and forward kinematics runs once per tick for all
// the kinematic outputs; a steady-state tick allocates nothing.
#include <sot/graph/factory.hh>

#include <limits>

#include "allocation_counter.hh"
#include "dynamic_fixture.hh"

namespace sot::dynamic::test {
namespace {

constexpr graph::Time kNever = std::numeric_limits<graph::Time>::min();

TEST_F(DynamicTest, ReadingComComputesNeitherInertiaNorGravityNorZmp) {
  input("position").set(halfSitting());
  output<graph::Vector>("com")(1);
  EXPECT_EQ(computations("com"), 1);
  EXPECT_EQ(computations("kinematics"), 1);
  EXPECT_EQ(computations("Jcom"), 0);
  EXPECT_EQ(computations("inertia"), 0);
  EXPECT_EQ(computations("gravity"), 0);
  EXPECT_EQ(computations("zmp"), 0);
  EXPECT_EQ(output<graph::Matrix>("inertia").lastComputed(), kNever);
  EXPECT_EQ(output<graph::Vector>("zmp").lastComputed(), kNever);
}

// The inertia is computed at the placements of the shared kinematics: with the op points and the
// CoM read in the same tick, one kinematic pass serves them all.
TEST_F(DynamicTest, TheInertiaSharesTheKinematicsOfTheOpPoints) {
  command("createOpPoint", {"rleg", "6"});
  input("position").set(halfSitting());
  for (graph::Time t = 1; t <= 3; ++t) {
    output<graph::Matrix>("inertia")(t);
    output<graph::Homogeneous>("rleg")(t);
    output<graph::Matrix>("Jrleg")(t);
    output<graph::Vector>("com")(t);
    EXPECT_EQ(computations("kinematics"), t);
    EXPECT_EQ(computations("inertia"), t);
  }
  EXPECT_EQ(computations("gravity"), 0);
  EXPECT_EQ(computations("zmp"), 0);
}

TEST_F(DynamicTest, ForwardKinematicsRunsOncePerTickForEveryKinematicOutput) {
  command("createOpPoint", {"rleg", "6"});
  command("createOpPoint", {"lleg", "12"});
  input("position").set(halfSitting());
  for (graph::Time t = 1; t <= 3; ++t) {
    for (int repeat = 0; repeat < 2; ++repeat) {
      output<graph::Vector>("com")(t);
      output<graph::Matrix>("Jcom")(t);
      output<graph::Homogeneous>("rleg")(t);
      output<graph::Matrix>("Jrleg")(t);
      output<graph::Homogeneous>("lleg")(t);
      output<graph::Matrix>("Jlleg")(t);
    }
    EXPECT_EQ(computations("kinematics"), t);
    EXPECT_EQ(output<int>("kinematics")(t), t);
    for (const char* what : {"com", "Jcom", "rleg", "Jrleg", "lleg", "Jlleg"}) EXPECT_EQ(computations(what), t) << what;
  }
  EXPECT_EQ(computations("inertia"), 0);
}

TEST_F(DynamicTest, SettingThePositionRecomputesWithinTheSameTick) {
  command("createOpPoint", {"rleg", "6"});
  input("position").set(halfSitting());
  const graph::Homogeneous before = output<graph::Homogeneous>("rleg")(1);
  graph::Vector q = halfSitting();
  q[2] += 0.1;
  input("position").set(q);
  EXPECT_NEAR(output<graph::Homogeneous>("rleg")(1)(2, 3) - before(2, 3), 0.1, 1e-12);
  EXPECT_EQ(computations("kinematics"), 2);
}

// Reads every output each tick, as a controller would.
class Reader final : public graph::Entity {
 public:
  explicit Reader(const std::string& name) : graph::Entity(name) {}
  int tickPriority() const override { return 0; }
  void onTick(graph::Time t) override {
    total = com(t).sum() + Jcom(t).sum() + zmp(t).sum() + inertia(t).sum() + gravity(t).sum() + rleg(t).sum() +
            Jrleg(t).sum();
  }
  graph::Input<graph::Vector> com{this, "com", ""};
  graph::Input<graph::Matrix> Jcom{this, "Jcom", ""};
  graph::Input<graph::Vector> zmp{this, "zmp", ""};
  graph::Input<graph::Matrix> inertia{this, "inertia", ""};
  graph::Input<graph::Vector> gravity{this, "gravity", ""};
  graph::Input<graph::Homogeneous> rleg{this, "rleg", ""};
  graph::Input<graph::Matrix> Jrleg{this, "Jrleg", ""};
  double total = 0;
};

TEST_F(DynamicTest, SteadyStateTickAllocatesNothing) {
  command("createOpPoint", {"rleg", "6"});
  input("position").set(randomState(1));
  input("velocity").set(randomVector(36, 2, 0.1));
  auto& reader = static_cast<Reader&>(engine.pool().add(std::make_unique<Reader>("reader"), "Reader"));
  for (const char* name : {"com", "Jcom", "zmp", "inertia", "gravity", "rleg", "Jrleg"}) {
    reader.signal(name).plug(dyn->signal(name));
  }
  engine.tick();
  const sot::test::AllocationScope scope;
  for (int i = 0; i < 50; ++i) engine.tick();
  EXPECT_EQ(scope.allocations(), 0);
  EXPECT_EQ(engine.tickErrors(), 0u) << engine.lastTickError();
  EXPECT_EQ(computations("inertia"), 51);
  EXPECT_TRUE(std::isfinite(reader.total));
}

}  // namespace
}  // namespace sot::dynamic::test
