// Only what some signal reads is computed, and forward kinematics runs once per tick for all
// the kinematic outputs; a steady-state tick allocates nothing.
#include <sot/graph/factory.hh>

#include <limits>

#include "allocation_counter.hh"
#include "dynamic_fixture.hh"

namespace sot::dynamic::test {
namespace {

constexpr Time kNever = std::numeric_limits<Time>::min();

TEST_F(DynamicTest, ReadingComComputesNeitherInertiaNorGravityNorZmp) {
  input("position").set(halfSitting());
  output<Vector>("com")(1);
  EXPECT_EQ(computations("com"), 1);
  EXPECT_EQ(computations("kinematics"), 1);
  EXPECT_EQ(computations("Jcom"), 0);
  EXPECT_EQ(computations("inertia"), 0);
  EXPECT_EQ(computations("gravity"), 0);
  EXPECT_EQ(computations("zmp"), 0);
  EXPECT_EQ(output<Matrix>("inertia").lastComputed(), kNever);
  EXPECT_EQ(output<Vector>("zmp").lastComputed(), kNever);
}

TEST_F(DynamicTest, ReadingInertiaDoesNotRunTheSharedKinematics) {
  input("position").set(halfSitting());
  output<Matrix>("inertia")(1);
  EXPECT_EQ(computations("inertia"), 1);
  EXPECT_EQ(computations("kinematics"), 0);
  EXPECT_EQ(computations("com"), 0);
}

TEST_F(DynamicTest, ForwardKinematicsRunsOncePerTickForEveryKinematicOutput) {
  command("createOpPoint", {"rleg", "6"});
  command("createOpPoint", {"lleg", "12"});
  input("position").set(halfSitting());
  for (Time t = 1; t <= 3; ++t) {
    for (int repeat = 0; repeat < 2; ++repeat) {
      output<Vector>("com")(t);
      output<Matrix>("Jcom")(t);
      output<Homogeneous>("rleg")(t);
      output<Matrix>("Jrleg")(t);
      output<Homogeneous>("lleg")(t);
      output<Matrix>("Jlleg")(t);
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
  const Homogeneous before = output<Homogeneous>("rleg")(1);
  Vector q = halfSitting();
  q[2] += 0.1;
  input("position").set(q);
  EXPECT_NEAR(output<Homogeneous>("rleg")(1)(2, 3) - before(2, 3), 0.1, 1e-12);
  EXPECT_EQ(computations("kinematics"), 2);
}

// Reads every output each tick, as a controller would.
class Reader final : public Entity {
 public:
  explicit Reader(const std::string& name) : Entity(name) {}
  int tickPriority() const override { return 0; }
  void onTick(Time t) override {
    total = com(t).sum() + Jcom(t).sum() + zmp(t).sum() + inertia(t).sum() + gravity(t).sum() + rleg(t).sum() +
            Jrleg(t).sum();
  }
  Input<Vector> com{this, "com", ""};
  Input<Matrix> Jcom{this, "Jcom", ""};
  Input<Vector> zmp{this, "zmp", ""};
  Input<Matrix> inertia{this, "inertia", ""};
  Input<Vector> gravity{this, "gravity", ""};
  Input<Homogeneous> rleg{this, "rleg", ""};
  Input<Matrix> Jrleg{this, "Jrleg", ""};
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
