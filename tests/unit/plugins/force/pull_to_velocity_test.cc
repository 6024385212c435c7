// PullToVelocity: the pair of hands' planar move from its rest in the carrier's frame, and the
// walking velocity it asks for, against values worked out by hand.
#include <sot/force/pull_to_velocity.hh>

#include <sot/graph/engine.hh>
#include <sot/graph/pool.hh>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace sot::force {
namespace {

graph::Homogeneous placed(const Eigen::Vector3d& at, double yaw = 0) {
  graph::Homogeneous M = graph::Homogeneous::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  M.topRightCorner<3, 1>() = at;
  return M;
}

struct Lead {
  graph::Engine engine;
  PullToVelocity& lead;
  // The carrier turned 90° left at (1, 2, 0.6): its forward is the world's +y, its left the world's -x.
  const double yaw = std::numbers::pi / 2;
  const Eigen::Vector3d waist{1, 2, 0.6};
  Lead() : lead(create(engine)) {
    lead.carrier.set(placed(waist, yaw));
    hands(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  }
  static PullToVelocity& create(graph::Engine& engine) {
    engine.plugins().load("sot-force");
    return dynamic_cast<PullToVelocity&>(engine.pool().create("PullToVelocity", "lead"));
  }
  // Each hand moved by (forward, leftward) in the carrier's frame from (0.3, ∓0.3, 0) in it.
  void hands(const Eigen::Vector2d& right, const Eigen::Vector2d& left) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    lead.rightHand.set(placed(waist + R * Eigen::Vector3d(0.3 + right.x(), -0.3 + right.y(), 0)));
    lead.leftHand.set(placed(waist + R * Eigen::Vector3d(0.3 + left.x(), 0.3 + left.y(), 0)));
  }
};

TEST(PullToVelocity, TheRestIsWhereTheHandsWereAndAPullIsMeasuredInTheCarriersFrame) {
  Lead l;
  EXPECT_EQ(graph::Vector(l.lead.displacement(1)), graph::Vector(Eigen::Vector3d::Zero()));
  l.hands({0.05, 0.01}, {0.05, -0.03});
  const graph::Vector& d = l.lead.displacement(2);
  EXPECT_NEAR(d[0], 0.05, 1e-12);
  EXPECT_NEAR(d[1], -0.01, 1e-12);
  EXPECT_NEAR(d[2], 0.0, 1e-12);
  l.lead.takeRest(3);  // here is the rest now
  EXPECT_LT(graph::Vector(l.lead.displacement(3)).norm(), 1e-12);
}

TEST(PullToVelocity, BeyondTheDeadBandTimesTheGainBoundedAndSmoothed) {
  Lead l;
  l.lead.smoothing.set(0.0);
  l.lead.displacement(1);
  l.hands({0.05, 0}, {0.05, 0});  // 5 cm forward: 2/s × (5 − 2) cm = 0.06 m/s
  EXPECT_NEAR(l.lead.velocity(2)[0], 0.06, 1e-12);
  l.hands({0.5, -0.5}, {0.5, -0.5});  // far: bounded at 0.25 m/s and 0.1 m/s
  EXPECT_NEAR(l.lead.velocity(3)[0], 0.25, 1e-12);
  EXPECT_NEAR(l.lead.velocity(3)[1], -0.1, 1e-12);

  // Smoothed over 0.3 s: one tick of 5 ms takes dt/τ of the way, a second tick the same again.
  l.lead.smoothing.set(0.3);
  l.hands({0, 0}, {0, 0});
  const double dt = l.engine.dt();
  EXPECT_NEAR(l.lead.velocity(4)[0], 0.25 * (1 - dt / 0.3), 1e-12);
  EXPECT_NEAR(l.lead.velocity(4)[0], 0.25 * (1 - dt / 0.3), 1e-12);  // recomputed: the same
  EXPECT_NEAR(l.lead.velocity(5)[0], 0.25 * (1 - dt / 0.3) * (1 - dt / 0.3), 1e-12);
}

TEST(PullToVelocity, APairTurnedAboutTheCarrierTurnsInPlaceAndAboutAPointAheadWalksRoundIt) {
  Lead l;
  l.lead.smoothing.set(0.0);
  l.lead.displacement(1);
  const double angle = 10 * std::numbers::pi / 180;
  const Eigen::Rotation2Dd turn(angle);
  // Both hands turned 10° left about the carrier's origin: 1/s × (10 − 2)° = 8 °/s, nothing else.
  const auto turnedAbout = [&](const Eigen::Vector2d& centre) {
    const Eigen::Vector2d right(0.3, -0.3), left(0.3, 0.3);
    l.hands(centre + turn * (right - centre) - right, centre + turn * (left - centre) - left);
  };
  turnedAbout(Eigen::Vector2d::Zero());
  const graph::Vector& inPlace = l.lead.velocity(2);
  EXPECT_NEAR(graph::Vector(l.lead.displacement(2))[2], 10, 1e-9);
  EXPECT_NEAR(inPlace[0], 0, 1e-12);
  EXPECT_NEAR(inPlace[1], 0, 1e-12);
  EXPECT_NEAR(inPlace[2], 8, 1e-9);
  // About a point 0.6 m ahead: the robot is to go to where that turn takes its origin, 0.6 (1 −
  // cos 10°) forward (within the band) and 0.6 sin 10° to the right (1/s beyond the band).
  turnedAbout(Eigen::Vector2d(0.6, 0));
  const graph::Vector& round = l.lead.velocity(3);
  EXPECT_NEAR(graph::Vector(l.lead.displacement(3))[0], 0.6 * (1 - std::cos(angle)), 1e-12);
  EXPECT_NEAR(round[0], 0, 1e-12);
  EXPECT_NEAR(round[1], -(0.6 * std::sin(angle) - 0.02), 1e-12);
  EXPECT_NEAR(round[2], 8, 1e-9);
}

TEST(PullToVelocity, TheLeadAddsTheDisplacementsRate) {
  Lead l;
  l.lead.smoothing.set(0.0);
  l.lead.lead.set(0.5);
  const double dt = l.engine.dt();
  l.lead.takeRest(0);
  l.hands({0.01, 0}, {0.01, 0});
  EXPECT_NEAR(l.lead.velocity(1)[0], 0, 1e-12);  // a first tick has no rate: 1 cm, in the band
  // 1 mm a tick: 0.2 m/s, led by 0.5 s, adds 10 cm: 2/s × (1.1 + 10 − 2) cm.
  l.hands({0.011, 0}, {0.011, 0});
  EXPECT_NEAR(l.lead.velocity(2)[0], 2 * (0.011 + 0.5 * 0.001 / dt - 0.02), 1e-9);
  EXPECT_NEAR(l.lead.velocity(2)[0], 2 * (0.011 + 0.5 * 0.001 / dt - 0.02), 1e-9);  // recomputed
  EXPECT_NEAR(l.lead.velocity(3)[0], 0, 1e-12);  // still: the rate is gone, 1.1 cm is in the band
  l.hands({0.05, 0}, {0.05, 0});
  EXPECT_NEAR(l.lead.velocity(10)[0], 2 * (0.05 - 0.02), 1e-12);  // after a gap: no rate
}

TEST(PullToVelocity, BadParametersAndHandsAreErrorsNamingTheSignal) {
  Lead l;
  l.lead.gain.set(graph::Vector(Eigen::Vector2d(1, 1)));
  try {
    l.lead.velocity(1);
    ADD_FAILURE() << "a gain of 2 numbers was taken";
  } catch (const graph::GraphError& e) {
    EXPECT_EQ(std::string(e.what()), "lead.gain: expected 3 finite numbers >= 0, got [2](1,1)");
  }
  l.lead.gain.set(graph::Vector(Eigen::Vector3d(2, 1, 1)));
  graph::Homogeneous broken = placed(Eigen::Vector3d::Zero());
  broken(0, 3) = std::nan("");
  l.lead.rightHand.set(broken);
  EXPECT_THROW(l.lead.velocity(2), graph::GraphError);
}

}  // namespace
}  // namespace sot::force
