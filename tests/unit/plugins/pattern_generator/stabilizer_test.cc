#include <sot/pattern_generator/ankle_damping_control.hh>
#include "hrp2_fixture.hh"

#include <sot/graph/engine.hh>

#include <gtest/gtest.h>

#include <cmath>

namespace sot::pattern_generator {
namespace {

using Wrench = Eigen::Matrix<double, 6, 1>;

// Ground reaction of `fz` newtons with its centre of pressure at (x, y) from the sole point.
Wrench wrenchWithCop(double fz, double x, double y) {
  Wrench w;
  w << 0, 0, fz, y * fz, -x * fz, 0;
  return w;
}

// θ' = a·e·(1 − exp(−t/T_f)) − θ/T_d from θ = 0: the filtered step through the leaky integrator.
double leakyResponse(double ae, double Tf, double Td, double t) {
  const double C = ae * Td * Tf / (Td - Tf);
  return ae * Td + C * std::exp(-t / Tf) - (ae * Td + C) * std::exp(-t / Td);
}

TEST(AnkleDampingControl, FollowsTheFilteredLeakyIntegratorOfTheMomentError) {
  AnkleDampingControl control;
  const AnkleDampingControl::Parameters& p = control.parameters();
  const double dt = 0.0005, fz = 500, copX = 0.05;  // 5 cm ahead: 2 cm beyond the dead band
  AnkleDampingControl::FootMeasure right, left;
  right.wrench.setZero();
  control.update(dt, right, left);  // the filter starts from the first measure (zero)
  right.wrench = wrenchWithCop(fz, copX, 0);
  double t = 0;
  for (int i = 0; i < 1000; ++i) {
    control.update(dt, right, left);
    t += dt;
    // τ_y = −x·fz; beyond the dead band: −(x − 0.03)·fz once the filter has settled.
    const double ae = p.gain * (-(copX - p.deadBand) * fz) / (p.weight * p.leverArm);
    if (i > 100) {
      EXPECT_NEAR(control.rotation(0).y(), leakyResponse(ae, p.filterTime, p.leakTime, t),
                  2e-3 * std::abs(ae * p.leakTime))
          << "t = " << t;
    }
  }
  EXPECT_LT(control.rotation(0).y(), 0);  // toe up, away from the excess pressure
  EXPECT_NEAR(control.rotation(0).x(), 0, 1e-15);
  EXPECT_EQ(control.rotation(1), Eigen::Vector2d::Zero());
}

TEST(AnkleDampingControl, DeadBandAndTargetLeaveTheAnkleAlone) {
  AnkleDampingControl control;
  AnkleDampingControl::FootMeasure right, left;
  right.wrench = wrenchWithCop(500, 0.025, -0.02);  // inside the 3 cm dead band
  left.wrench = wrenchWithCop(300, 0.08, 0.06);     // far off centre, but where it is aimed
  left.aimAtTarget = true;
  left.copTarget << 0.08, 0.06;
  for (int i = 0; i < 200; ++i) control.update(0.005, right, left);
  EXPECT_EQ(control.rotation(0), Eigen::Vector2d::Zero());
  EXPECT_LT(control.rotation(1).norm(), 1e-12);
  // Off target by 5 cm to the left: the foot rolls (left edge up), then the leak brings it back.
  left.copTarget << 0.08, 0.01;
  for (int i = 0; i < 200; ++i) control.update(0.005, right, left);
  EXPECT_GT(control.rotation(1).x(), 0);
  const double held = control.rotation(1).x();
  left.copTarget << 0.08, 0.06;
  for (int i = 0; i < 200; ++i) control.update(0.005, right, left);
  EXPECT_LT(control.rotation(1).x(), held * std::exp(-0.5 / 0.1) * 1.5);
}

class StabilizerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    engine.plugins().load("sot-pattern-generator");
    stab = &engine.pool().create("Stabilizer", "stab");
    set<graph::Vector>("jointrefIN", test::halfSitting());
    set<graph::Vector>("forceRLEG", wrenchWithCop(275, 0.0, 0.0));
    set<graph::Vector>("forceLLEG", wrenchWithCop(275, 0.0, 0.0));
    set<graph::Vector>("zmpplan", Eigen::Vector3d(0.0095, 0, 0));
    graph::Homogeneous right = graph::Homogeneous::Identity(), left = graph::Homogeneous::Identity();
    right.topRightCorner<3, 1>() << 0.0095, -0.095, 0.105;
    left.topRightCorner<3, 1>() << 0.0095, 0.095, 0.105;
    set<graph::Homogeneous>("rightfootref", right);
    set<graph::Homogeneous>("leftfootref", left);
  }
  template <class T> void set(const char* name, const T& value) {
    static_cast<graph::Input<T>&>(stab->signal(name)).set(value);
  }
  const graph::Vector& jointref() {
    return static_cast<graph::Output<graph::Vector>&>(stab->signal("jointref"))(engine.time());
  }
  graph::Engine engine;
  graph::Entity* stab = nullptr;
};

TEST_F(StabilizerTest, OffPassesTheReferenceThrough) {
  set<graph::Vector>("forceRLEG", wrenchWithCop(275, 0.1, 0.05));
  for (int i = 0; i < 50; ++i) engine.tick();
  EXPECT_EQ(jointref(), test::halfSitting());
}

TEST_F(StabilizerTest, SupportFootAimsAtZmpplanAndOnlyTheAnklesMove) {
  stab->runCommand("on", {});
  set<int>("contactphase", 2);                                               // right support
  set<graph::Vector>("zmpplan", Eigen::Vector3d(0.0095 + 0.02, -0.095, 0));  // 2 cm ahead of the right ankle
  set<graph::Vector>("forceRLEG", wrenchWithCop(540, 0.02, 0.0));            // the pressure is there: nothing to do
  set<graph::Vector>("forceLLEG", wrenchWithCop(0, 0, 0));
  for (int i = 0; i < 100; ++i) {
    engine.tick();
    jointref();
  }
  EXPECT_LT((jointref() - test::halfSitting()).norm(), 1e-12);
  set<graph::Vector>("forceRLEG", wrenchWithCop(540, 0.08, 0.0));  // 6 cm ahead of the target
  for (int i = 0; i < 100; ++i) {
    engine.tick();
    jointref();
  }
  graph::Vector delta = jointref() - test::halfSitting();
  EXPECT_LT(delta[10], -1e-3);  // right ankle pitch: toe up
  delta[10] = 0;
  EXPECT_LT(delta.norm(), 1e-12);
  const graph::Vector& offsets =
      static_cast<graph::Output<graph::Vector>&>(stab->signal("ankleoffsets"))(engine.time());
  EXPECT_NEAR(offsets[0], jointref()[10] - test::halfSitting()[10], 1e-15);
  EXPECT_THROW(stab->runCommand("setLeakTime", std::vector<std::string>{"0"}), graph::GraphError);
}

}  // namespace
}  // namespace sot::pattern_generator
